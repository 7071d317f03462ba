// Fuzzes the environment-map reader: the bytes as an image file through OpenImageIO (core/image_io.h and
// core/image_header.h, the first byte picking the reader tried first: EXR, HDR or PNG), then, for small maps,
// the layout rules of `xenoscope sh` (scenes/environment_map_layout.h) and the SH projection of the layout
// chosen.
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "core/image_header.h"
#include "core/image_io.h"
#include "scenes/environment_map_layout.h"
#include "shaders_cpp/math/sh_projection.h"
#include "shaders_cpp/math/sh_projection_openexr.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  static const std::array<const char*, 3> kNames = {"map.exr", "map.hdr", "map.png"};
  const std::string name = kNames[data[0] % 3];
  const std::span<const uint8_t> bytes(data + 1, size - 1);
  const xs::core::Expected<xs::core::ImageHeader> header = xs::core::ReadImageHeaderFromMemory(bytes, name);
  const xs::core::Expected<xs::core::ImageRgba32f> image = xs::core::ReadImageFromMemory(bytes, name);
  if (!image || image->width * int64_t{image->height} > 4096) return 0;
  for (const char* requested : {"auto", "equirect", "cube-strip", "cube-cross", "exr-cube", "exr-latlong"}) {
    std::string why;
    const auto layout =
        xs::scenes::ChooseEnvLayout(requested, header ? header->envmap : xs::core::EnvmapAttribute::kNone,
                                    image->width, image->height, why);
    if (!layout) continue;
    const int face = xs::scenes::EnvLayoutFaceSize(*layout, image->width, image->height);
    const std::vector<float> rgb = xs::scenes::GatherEnvRgb(*image, *layout, face);
    switch (*layout) {
      case xs::scenes::EnvLayout::kEquirect:
        (void)xs::shaders::ProjectEquirectToSh(image->width, image->height, rgb);
        break;
      case xs::scenes::EnvLayout::kExrLatLong:
        (void)xs::shaders::ProjectOpenExrLatLongToSh(image->width, image->height, rgb);
        break;
      case xs::scenes::EnvLayout::kExrCube:
        (void)xs::shaders::ProjectOpenExrCubeToSh(face, rgb);
        break;
      case xs::scenes::EnvLayout::kCubeStrip:
      case xs::scenes::EnvLayout::kCubeCross:
        (void)xs::shaders::ProjectCubeToSh(face, rgb);
        break;
    }
  }
  return 0;
}
