#include "bake/dxt/references/reference_encoders.h"

#include <squish.h>

#include <algorithm>
#include <array>
#include <cstring>  // stb_dxt.h uses memcpy without including it

#define STB_DXT_STATIC
#define STB_DXT_IMPLEMENTATION
#include <stb_dxt.h>

namespace xs::bake {
namespace {

// Calls `encode(rgba64, out16)` for every 4x4 block, edge texels repeated as EncodeBc3Image does.
template <typename Encode>
std::vector<uint8_t> ForEachBlock(std::span<const formats::Rgba8> texels, int width, int height,
                                  Encode encode) {
  const int blocks_x = (width + 3) / 4, blocks_y = (height + 3) / 4;
  std::vector<uint8_t> out(static_cast<std::size_t>(blocks_x) * blocks_y * 16);
  for (int by = 0; by < blocks_y; ++by) {
    for (int bx = 0; bx < blocks_x; ++bx) {
      std::array<uint8_t, 64> rgba{};
      for (int i = 0; i < 16; ++i) {
        const int x = std::min(bx * 4 + i % 4, width - 1), y = std::min(by * 4 + i / 4, height - 1);
        const formats::Rgba8& t = texels[static_cast<std::size_t>(y) * width + x];
        rgba[4 * i] = t.r, rgba[4 * i + 1] = t.g, rgba[4 * i + 2] = t.b, rgba[4 * i + 3] = t.a;
      }
      encode(rgba.data(), out.data() + (static_cast<std::size_t>(by) * blocks_x + bx) * 16);
    }
  }
  return out;
}

}  // namespace

std::vector<uint8_t> EncodeBc3ImageSquishClusterFit(std::span<const formats::Rgba8> texels, int width,
                                                    int height) {
  float uniform[3] = {1.0f, 1.0f, 1.0f};
  return ForEachBlock(texels, width, height, [&](const uint8_t* rgba, uint8_t* block) {
    squish::Compress(rgba, block, squish::kDxt5 | squish::kColourClusterFit, uniform);
  });
}

std::vector<uint8_t> EncodeBc3ImageStbHighQuality(std::span<const formats::Rgba8> texels, int width,
                                                  int height) {
  return ForEachBlock(texels, width, height, [](const uint8_t* rgba, uint8_t* block) {
    stb_compress_dxt_block(block, rgba, 1, STB_DXT_HIGHQUAL);
  });
}

}  // namespace xs::bake
