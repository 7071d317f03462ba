#include "scenes/environment_map.h"

#include <algorithm>
#include <cmath>

#include "scenes/environment_map_layout.h"

namespace xs::scenes {

bool IsCubeLayout(EnvironmentMapLayout layout) {
  return layout == EnvironmentMapLayout::kCube || layout == EnvironmentMapLayout::kOpenExrCube;
}

uint32_t EnvironmentMapFaceSize(const EnvironmentMapImage& map) {
  return IsCubeLayout(map.layout) ? map.width_px : std::max(1u, map.width_px / 4);
}

core::Expected<EnvironmentMapImage> EnvironmentMapFromImage(const core::ImageRgba32f& image,
                                                            const std::string& name,
                                                            core::EnvmapAttribute envmap) {
  const int64_t w = image.width, h = image.height;
  const std::string size = std::to_string(w) + "x" + std::to_string(h) + " px";
  if (w <= 0 || h <= 0 || image.pixels.size() != static_cast<size_t>(w * h * 4))
    return core::MakeError("environment map '" + name + "': empty or malformed image (" + size + ")");
  std::string why;
  const std::optional<EnvLayout> layout = ChooseEnvLayout("auto", envmap, image.width, image.height, why);
  if (!layout) return core::MakeError("environment map '" + name + "': " + why);
  const int face = EnvLayoutFaceSize(*layout, image.width, image.height);
  // The first non-finite used pixel, in image coordinates (row-major), as `xenoscope sh` reports it.
  for (int64_t y = 0; y < h; ++y) {
    for (int64_t x = 0; x < w; ++x) {
      const float* p = image.pixels.data() + (y * w + x) * 4;
      if (std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2])) continue;
      if (!EnvPixelUsed(*layout, face, static_cast<int>(x), static_cast<int>(y))) continue;
      return core::MakeError("environment map '" + name + "': NaN or Inf in R, G or B at (x, y) = (" +
                             std::to_string(x) + ", " + std::to_string(y) + ")");
    }
  }
  EnvironmentMapImage map;
  map.source = name;
  map.rgb = GatherEnvRgb(image, *layout, face);
  switch (*layout) {
    case EnvLayout::kEquirect:
      map.layout = EnvironmentMapLayout::kEquirect;
      break;
    case EnvLayout::kExrLatLong:
      map.layout = EnvironmentMapLayout::kOpenExrLatLong;
      break;
    case EnvLayout::kCubeStrip:
    case EnvLayout::kCubeCross:
      map.layout = EnvironmentMapLayout::kCube;
      break;
    case EnvLayout::kExrCube:
      map.layout = EnvironmentMapLayout::kOpenExrCube;
      break;
  }
  if (IsCubeLayout(map.layout)) {
    map.width_px = map.height_px = static_cast<uint32_t>(face);
  } else {
    map.width_px = static_cast<uint32_t>(w);
    map.height_px = static_cast<uint32_t>(h);
  }
  return map;
}

core::Expected<EnvironmentMapImage> ReadEnvironmentMap(const std::string& path) {
  core::Expected<core::ImageHeader> header = core::ReadImageHeader(path);
  if (!header) return core::MakeError("environment map: " + header.error().message);
  core::Expected<core::ImageRgba32f> image = core::ReadImage(path);
  if (!image) return core::MakeError("environment map: " + image.error().message);
  return EnvironmentMapFromImage(*image, path, header->envmap);
}

}  // namespace xs::scenes
