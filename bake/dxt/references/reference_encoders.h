// Other people's DXT5 (BC3) encoders, as references for the project's encoder in tests and in
// `xenoscope bench bc3_encode` only — never in a product path. Owns: one call per reference that turns
// row-major RGBA8 texels into blocks of bake/dxt/bc3_encoder.h's layout. Does not own: judging them.
//   libsquish 1.15 (Debian libsquish-dev): kDxt5 | kColourClusterFit, uniform channel weights.
//   stb_dxt v1.12 (Debian libstb-dev): stb_compress_dxt_block with alpha, STB_DXT_HIGHQUAL.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "xenos_formats/texture_blocks.h"

namespace xs::bake {

std::vector<uint8_t> EncodeBc3ImageSquishClusterFit(std::span<const formats::Rgba8> texels, int width,
                                                    int height);
std::vector<uint8_t> EncodeBc3ImageStbHighQuality(std::span<const formats::Rgba8> texels, int width,
                                                  int height);

}  // namespace xs::bake
