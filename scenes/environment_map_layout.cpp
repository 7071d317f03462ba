#include "scenes/environment_map_layout.h"

#include <array>
#include <cstddef>
#include <cstdint>

namespace xs::scenes {
namespace {

// Cell (column, row) of each face in the cross, in D3D face order +X, −X, +Y, −Y, +Z, −Z.
constexpr std::array<std::array<int, 2>, 6> kCrossCell = {{{2, 1}, {0, 1}, {1, 0}, {1, 2}, {1, 1}, {3, 1}}};

std::string SizeText(int width, int height) {
  return std::to_string(width) + "x" + std::to_string(height) + " px";
}

}  // namespace

const char* EnvLayoutName(EnvLayout layout) {
  switch (layout) {
    case EnvLayout::kEquirect:
      return "equirect";
    case EnvLayout::kCubeStrip:
      return "cube-strip";
    case EnvLayout::kCubeCross:
      return "cube-cross";
    case EnvLayout::kExrCube:
      return "exr-cube";
    case EnvLayout::kExrLatLong:
      return "exr-latlong";
  }
  return "?";
}

std::optional<EnvLayout> ChooseEnvLayout(const std::string& requested, core::EnvmapAttribute envmap,
                                         int width, int height, std::string& why) {
  const int64_t w = width, h = height;
  if (requested == "equirect") {
    if (w == 2 * h) return EnvLayout::kEquirect;
    why = SizeText(width, height) + " is not 2:1 (equirect needs width = 2 x height)";
  } else if (requested == "cube-strip") {
    if (w == 6 * h) return EnvLayout::kCubeStrip;
    why = SizeText(width, height) + " is not 6:1 (cube-strip needs width = 6 x height)";
  } else if (requested == "cube-cross") {
    if (3 * w == 4 * h && w % 4 == 0) return EnvLayout::kCubeCross;
    why = SizeText(width, height) + " is not 4:3 (cube-cross needs width = 4N and height = 3N)";
  } else if (requested == "exr-cube") {
    if (h == 6 * w) return EnvLayout::kExrCube;
    why = SizeText(width, height) + " is not 1:6 (exr-cube needs height = 6 x width)";
  } else if (requested == "exr-latlong") {
    return EnvLayout::kExrLatLong;
  } else if (envmap == core::EnvmapAttribute::kCube) {
    if (h == 6 * w) return EnvLayout::kExrCube;
    why = "the envmap attribute says cube but " + SizeText(width, height) +
          " is not 1:6 (OpenEXR cube maps are width N, height 6N)";
  } else if (envmap == core::EnvmapAttribute::kLatLong) {
    return EnvLayout::kExrLatLong;
  } else {
    if (w == 2 * h) return EnvLayout::kEquirect;
    if (w == 6 * h) return EnvLayout::kCubeStrip;
    if (3 * w == 4 * h && w % 4 == 0) return EnvLayout::kCubeCross;
    if (h == 6 * w) return EnvLayout::kExrCube;
    why = SizeText(width, height) +
          " matches no layout (equirect 2:1, cube-strip 6:1, cube-cross 4:3, exr-cube 1:6)";
  }
  return std::nullopt;
}

bool EnvLayoutHasFaces(EnvLayout layout) {
  return layout != EnvLayout::kEquirect && layout != EnvLayout::kExrLatLong;
}

bool EnvPixelUsed(EnvLayout layout, int face_size, int x, int y) {
  if (layout != EnvLayout::kCubeCross) return true;
  const int cx = x / face_size, cy = y / face_size;
  for (const auto& cell : kCrossCell) {
    if (cell[0] == cx && cell[1] == cy) return true;
  }
  return false;
}

int EnvLayoutFaceSize(EnvLayout layout, int width, int height) {
  switch (layout) {
    case EnvLayout::kCubeCross:
      return width / 4;
    case EnvLayout::kExrCube:
      return width;
    case EnvLayout::kCubeStrip:
      return height;
    case EnvLayout::kEquirect:
    case EnvLayout::kExrLatLong:
      return 0;
  }
  return 0;
}

std::vector<float> GatherEnvRgb(const core::ImageRgba32f& image, EnvLayout layout, int face_size) {
  std::vector<float> rgb;
  rgb.reserve(static_cast<size_t>(image.width) * static_cast<size_t>(image.height) * 3);
  auto append = [&](int x, int y) {
    const size_t base =
        (static_cast<size_t>(y) * static_cast<size_t>(image.width) + static_cast<size_t>(x)) * 4;
    rgb.insert(rgb.end(), image.pixels.begin() + static_cast<std::ptrdiff_t>(base),
               image.pixels.begin() + static_cast<std::ptrdiff_t>(base + 3));
  };
  if (layout == EnvLayout::kEquirect || layout == EnvLayout::kExrCube || layout == EnvLayout::kExrLatLong) {
    for (int y = 0; y < image.height; ++y) {
      for (int x = 0; x < image.width; ++x) append(x, y);
    }
    return rgb;
  }
  for (int face = 0; face < 6; ++face) {
    const int x0 = layout == EnvLayout::kCubeStrip ? face * face_size : kCrossCell[face][0] * face_size;
    const int y0 = layout == EnvLayout::kCubeStrip ? 0 : kCrossCell[face][1] * face_size;
    for (int y = 0; y < face_size; ++y) {
      for (int x = 0; x < face_size; ++x) append(x0 + x, y0 + y);
    }
  }
  return rgb;
}

}  // namespace xs::scenes
