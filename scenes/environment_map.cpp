#include "scenes/environment_map.h"

#include <array>
#include <cmath>

namespace xs {

namespace {

// Cell (column, row) of each face in the 4:3 cross, in D3D face order +X, -X, +Y, -Y, +Z, -Z (the same
// cells as `xenoscope sh`'s cube-cross).
constexpr std::array<std::array<int, 2>, 6> kCrossCell = {{{2, 1}, {0, 1}, {1, 0}, {1, 2}, {1, 1}, {3, 1}}};

}  // namespace

Expected<EnvironmentMapImage> EnvironmentMapFromImage(const ImageRgba32f& image, const std::string& name) {
  const int64_t w = image.width, h = image.height;
  const std::string size = std::to_string(w) + "x" + std::to_string(h) + " px";
  if (w <= 0 || h <= 0 || image.pixels.size() != static_cast<size_t>(w * h * 4))
    return MakeError("environment map '" + name + "': empty or malformed image (" + size + ")");
  EnvironmentMapImage map;
  map.source = name;
  // (x0, y0) of each face in the image; unused for the equirect.
  std::array<std::array<int64_t, 2>, 6> origin{};
  int64_t face = 0;
  if (w == 2 * h) {
    map.layout = EnvironmentMapLayout::kEquirect;
    map.width_px = static_cast<uint32_t>(w);
    map.height_px = static_cast<uint32_t>(h);
  } else if (w == 6 * h) {
    face = h;
    for (int f = 0; f < 6; ++f) origin[static_cast<size_t>(f)] = {f * face, 0};
  } else if (3 * w == 4 * h && w % 4 == 0) {
    face = w / 4;
    for (size_t f = 0; f < 6; ++f) origin[f] = {kCrossCell[f][0] * face, kCrossCell[f][1] * face};
  } else {
    return MakeError("environment map '" + name + "': " + size +
                     " matches no layout (equirect 2:1, cube strip 6:1, cube cross 4:3)");
  }
  auto pixel = [&](int64_t x, int64_t y) { return image.pixels.data() + (y * w + x) * 4; };
  auto append = [&](int64_t x, int64_t y) -> bool {
    const float* p = pixel(x, y);
    for (int c = 0; c < 3; ++c) {
      if (!std::isfinite(p[c])) return false;
      map.rgb.push_back(p[c]);
    }
    return true;
  };
  auto non_finite = [&](int64_t x, int64_t y) {
    return MakeError("environment map '" + name + "': NaN or Inf in R, G or B at (x, y) = (" +
                     std::to_string(x) + ", " + std::to_string(y) + ")");
  };
  if (face == 0) {
    map.rgb.reserve(static_cast<size_t>(w * h * 3));
    for (int64_t y = 0; y < h; ++y)
      for (int64_t x = 0; x < w; ++x)
        if (!append(x, y)) return non_finite(x, y);
    return map;
  }
  map.layout = EnvironmentMapLayout::kCube;
  map.width_px = map.height_px = static_cast<uint32_t>(face);
  map.rgb.reserve(static_cast<size_t>(6 * face * face * 3));
  for (const auto& o : origin)
    for (int64_t y = 0; y < face; ++y)
      for (int64_t x = 0; x < face; ++x)
        if (!append(o[0] + x, o[1] + y)) return non_finite(o[0] + x, o[1] + y);
  return map;
}

Expected<EnvironmentMapImage> ReadEnvironmentMap(const std::string& path) {
  Expected<ImageRgba32f> image = ReadImage(path);
  if (!image) return MakeError("environment map: " + image.error().message);
  return EnvironmentMapFromImage(*image, path);
}

}  // namespace xs
