// The output merger's arithmetic for one pixel of one colour target: colour exponent bias, the D3D9 blend
// (factors, ops, separate alpha) as the hardware's read-modify-write — decode the destination, blend in
// binary32, clamp by the format's rules, encode — and the per-channel write mask on the packed bits.
// Owns: those pure functions. Does not own: where the bits live (edram_storage.h) or which pixels (execute).
// Sources: research xenos.md §1.4 (Xenia ROV: blend in f32, clamp, re-encode after every draw), §2 (which
// formats clamp sources and factors: fixed-point ones; 7e3 RGB clamps the result only; 7e3 alpha is
// fixed-point), §9.3; Xenia render_target_cache.cc GetPSIColorFormatInfo.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>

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

// Per-channel clamp ranges of the blender for a format (sources and factors; result).
struct BlendClamp {
  bool clamp_inputs = false;  // sources and factors clamped to [input_min, input_max] (fixed-point channels)
  float input_min = 0.0f, input_max = 0.0f;
  bool clamp_result = false;
  float result_min = 0.0f, result_max = 0.0f;
};

constexpr BlendClamp BlendClampFor(ChannelKind kind) {
  switch (kind) {
    case ChannelKind::kUnorm:
    case ChannelKind::kPwlGamma8:
      return {true, 0.0f, 1.0f, true, 0.0f, 1.0f};
    case ChannelKind::kFixed16:
      return {true, -32.0f, 32.0f, true, -32.0f, 32.0f};
    case ChannelKind::kFloat7e3:
      return {false, 0.0f, 0.0f, true, 0.0f, 31.875f};
    case ChannelKind::kXenosHalf:
    case ChannelKind::kFloat32:
    case ChannelKind::kNone:
      return {};
  }
  return {};
}

// Clamp with NaN -> lo (the blender's NaN rule is [unknown]; this matches the codecs' NaN -> low end).
// Written as max-then-min so that it vectorises to MAXPS/MINPS with identical results.
constexpr float Clamp(float v, float lo, float hi) {
  const float t = v > lo ? v : lo;
  return t < hi ? t : hi;
}

// A blend factor for colour channel `c` (0..2) or alpha (c = 3); src, dst, constant already clamped.
constexpr float BlendFactorValue(BlendFactor factor, int c, const Float4& src, const Float4& dst,
                                 const Float4& constant) {
  switch (factor) {
    case BlendFactor::kZero:
      return 0.0f;
    case BlendFactor::kOne:
      return 1.0f;
    case BlendFactor::kSrcColor:
      return src[c];
    case BlendFactor::kInvSrcColor:
      return 1.0f - src[c];
    case BlendFactor::kSrcAlpha:
      return src[3];
    case BlendFactor::kInvSrcAlpha:
      return 1.0f - src[3];
    case BlendFactor::kDestColor:
      return dst[c];
    case BlendFactor::kInvDestColor:
      return 1.0f - dst[c];
    case BlendFactor::kDestAlpha:
      return dst[3];
    case BlendFactor::kInvDestAlpha:
      return 1.0f - dst[3];
    case BlendFactor::kConstantColor:
      return constant[c];
    case BlendFactor::kInvConstantColor:
      return 1.0f - constant[c];
    case BlendFactor::kConstantAlpha:
      return constant[3];
    case BlendFactor::kInvConstantAlpha:
      return 1.0f - constant[3];
    case BlendFactor::kSrcAlphaSaturate: {
      if (c == 3) return 1.0f;
      const float inv_dst_alpha = 1.0f - dst[3];
      return src[3] < inv_dst_alpha ? src[3] : inv_dst_alpha;
    }
  }
  return 0.0f;
}

// result = src*sf (op) dst*df, each product and the sum/difference rounded to binary32 in that order.
constexpr float BlendEquation(BlendOp op, float src, float src_factor, float dst, float dst_factor) {
  switch (op) {
    case BlendOp::kAdd:
      return src * src_factor + dst * dst_factor;
    case BlendOp::kSubtract:
      return src * src_factor - dst * dst_factor;
    case BlendOp::kReverseSubtract:
      return dst * dst_factor - src * src_factor;
    case BlendOp::kMin:
      return src < dst ? src : dst;  // factors are ignored (D3D9)
    case BlendOp::kMax:
      return src > dst ? src : dst;
  }
  return 0.0f;
}

// Blend `src` (already multiplied by 2^color_exp_bias) over the decoded destination `dst` for format
// `format`.
Float4 BlendPixel(ColorFormat format, const BlendState& blend, const Float4& src, const Float4& dst,
                  const Float4& constant);

// Keep the bits of channels whose write-mask bit is 0 from `old_bits`.
PackedPixel MergeWriteMask(ColorFormat format, uint8_t write_mask, PackedPixel new_bits,
                           PackedPixel old_bits);

// The whole read-modify-write of one sample: exp bias, optional source quantisation (XenosUnknowns), blend,
// encode, write mask. `dst_bits` is the stored sample.
PackedPixel OutputMergeSample(ColorFormat format, const BlendState& blend, int color_exp_bias,
                              const Float4& src, PackedPixel dst_bits, const Float4& constant,
                              const XenosUnknowns& unknowns);

// 2^bias as a binary32 (exact for the 6-bit signed field, -32..31).
inline float ExpBiasScale(int bias) { return std::ldexp(1.0f, bias); }

}  // namespace xs::raster

namespace xs::raster {

// Structure-of-arrays forms of the same rules for a block of 16 lanes (the fast path). Each lane's result is
// bit-identical to the per-pixel functions above (same operations in the same order); tests compare them.
using BlockColor = float[4][kBlockLanes];

void EncodeBlock(ColorFormat format, const BlockColor& color, uint32_t lo[kBlockLanes],
                 uint32_t hi[kBlockLanes], const XenosUnknowns& unknowns);
void DecodeBlock(ColorFormat format, const uint32_t lo[kBlockLanes], const uint32_t hi[kBlockLanes],
                 BlockColor& out);
// src <- blend(src, dst) for every lane.
void BlendBlock(ColorFormat format, const BlendState& blend, BlockColor& src, const BlockColor& dst,
                const Float4& constant);

}  // namespace xs::raster

namespace xs::raster {

// The fused fast path of a blended (or write-masked) merge of one block: decode the destination, blend,
// encode and apply the write mask in registers, four lanes at a time. Returns false when it does not apply
// (no SSE2, a NaN policy other than kZero, or source quantisation) and the caller uses
// EncodeBlock/DecodeBlock/BlendBlock. Bit-identical to OutputMergeSample for every lane (tests compare the
// fast and reference renderers).
bool BlendMergeBlockFused(ColorFormat format, const BlendState& blend, const BlockColor& src,
                          const uint32_t old_lo[kBlockLanes], const uint32_t old_hi[kBlockLanes],
                          const Float4& constant, const XenosUnknowns& unknowns, uint32_t lo[kBlockLanes],
                          uint32_t hi[kBlockLanes]);

}  // namespace xs::raster
