// The blend of a flat-colour draw into a 32bpp target whose channels blend independently, as one table per
// channel: with the source, the blend constant and the state fixed for the whole draw, each channel's result
// is a function of that channel's destination code alone (at most 10 bits: 8_8_8_8, 2_10_10_10 and the 7e3
// formats), so the table is that function evaluated by the per-sample rule (OutputMergeSample, the reference
// path's) on every code, and a blended pixel costs four lookups. Owns: the applicability rule and the table.
// Does not own the blend arithmetic (output_merger.h) or where the merge runs (edram_merge.cpp).
//
// Independence: a colour channel's factors may read the source, the constant and that channel's destination
// (kDestColor), not the destination alpha (kDestAlpha, kInvDestAlpha, kSrcAlphaSaturate); the alpha channel
// may read anything of its own. Every op (add, subtract, min, max) works per channel, and so do the write
// mask, the clamps and the encodes. tests/raster/uniform_blend_lut_test.cpp compares the table with
// OutputMergeSample on random whole words.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "raster/output_merger.h"
#include "raster/state.h"
#include "xenos_formats/color_format.h"
#include "xenos_formats/format_traits.h"
#include "xenos_formats/hardware_unknowns.h"

namespace xs::raster {

struct UniformBlendLut {
  std::array<formats::ChannelLayout, 4> channels{};
  std::array<std::vector<uint16_t>, 4> table;  // table[c][code of channel c in dst] = its code in the result
  // The same tables with every entry already shifted into its channel's place (what Apply reads).
  std::array<std::vector<uint32_t>, 4> placed;
  std::array<uint32_t, 4> shift{}, mask{};

  uint32_t Apply(uint32_t dst) const {
    return placed[0][(dst >> shift[0]) & mask[0]] | placed[1][(dst >> shift[1]) & mask[1]] |
           placed[2][(dst >> shift[2]) & mask[2]] | placed[3][(dst >> shift[3]) & mask[3]];
  }
};

// The table for a uniform `src` blended with `blend` into `format`, or null where it does not apply.
std::shared_ptr<const UniformBlendLut> MakeUniformBlendLut(formats::ColorFormat format,
                                                           const BlendState& blend, int color_exp_bias,
                                                           const formats::Float4& src,
                                                           const formats::Float4& constant,
                                                           const formats::XenosUnknowns& unknowns);

}  // namespace xs::raster
