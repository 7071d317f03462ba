// The output merger's read-modify-write of one colour target: colour exponent bias, optional source
// quantisation, the blend rule of blend_rule.h on the decoded destination, encode, and the per-channel write
// mask on the packed bits; per sample and in structure-of-arrays form for 16 lanes. Owns: those functions.
// Does not own: the blend arithmetic (blend_rule.h), where the bits live (edram_storage.h) or which pixels
// (block_execute.h, block_reference.h, edram_merge.h).
// Sources: docs/evidence/xenos.md §1.4 (Xenia ROV: blend in f32, clamp, re-encode after every draw), §9.3;
// Xenia render_target_cache.cc GetPSIColorFormatInfo.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>

#include "raster/blend_rule.h"
#include "raster/state.h"
#include "xenos_formats/format_traits.h"
#include "xenos_formats/hardware_unknowns.h"
#include "xenos_formats/rt_pixel_codec.h"

namespace xs::raster {

// What to do when a draw blends into a format the hardware cannot blend (fp16, fp32).
enum class FloatBlendPolicy : uint8_t {
  kRefuse,  // default: the draw is rejected with an error, as the hardware cannot do it
  kHost,    // what-if: blend in binary32 anyway, as a PC GPU would
};

// Keep the bits of channels whose write-mask bit is 0 from `old_bits`.
formats::PackedPixel MergeWriteMask(formats::ColorFormat format, uint8_t write_mask,
                                    formats::PackedPixel new_bits, formats::PackedPixel old_bits);

// The whole read-modify-write of one sample: exp bias, optional source quantisation (XenosUnknowns), blend,
// encode, write mask. `dst_bits` is the stored sample.
formats::PackedPixel OutputMergeSample(formats::ColorFormat format, const BlendState& blend,
                                       int color_exp_bias, const formats::Float4& src,
                                       formats::PackedPixel dst_bits, const formats::Float4& constant,
                                       const formats::XenosUnknowns& unknowns);

// 2^bias as a binary32 (exact for the 6-bit signed field, -32..31).
inline float ExpBiasScale(int bias) { return std::ldexp(1.0f, bias); }

}  // namespace xs::raster

namespace xs::raster {

// Structure-of-arrays forms of the same rules for a block of 16 lanes (the fast path). Each lane's result is
// bit-identical to the per-pixel functions above (same operations in the same order); tests compare them.
using BlockColor = float[4][kBlockLanes];

void EncodeBlock(formats::ColorFormat format, const BlockColor& color, uint32_t lo[kBlockLanes],
                 uint32_t hi[kBlockLanes], const formats::XenosUnknowns& unknowns);
void DecodeBlock(formats::ColorFormat format, const uint32_t lo[kBlockLanes], const uint32_t hi[kBlockLanes],
                 BlockColor& out);
// src <- blend(src, dst) for every lane.
void BlendBlock(formats::ColorFormat format, const BlendState& blend, BlockColor& src, const BlockColor& dst,
                const formats::Float4& constant);

}  // namespace xs::raster

namespace xs::raster {

// The fused fast path of a blended (or write-masked) merge of one block: decode the destination, blend,
// encode and apply the write mask in registers, four lanes at a time. Returns false when it does not apply
// (no SSE2, a NaN policy other than kZero, or source quantisation) and the caller uses
// EncodeBlock/DecodeBlock/BlendBlock. Bit-identical to OutputMergeSample for every lane (tests compare the
// fast and reference renderers).
bool BlendMergeBlockFused(formats::ColorFormat format, const BlendState& blend, const BlockColor& src,
                          const uint32_t old_lo[kBlockLanes], const uint32_t old_hi[kBlockLanes],
                          const formats::Float4& constant, const formats::XenosUnknowns& unknowns,
                          uint32_t lo[kBlockLanes], uint32_t hi[kBlockLanes]);

}  // namespace xs::raster
