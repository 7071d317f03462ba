// Unsigned normalised integers as the Xenos render-target path stores them: 2-bit alpha, 8-bit, 10-bit
// and the 24-bit depth of D24S8. Owns: the per-channel encode/decode rules and their rounding.
// Does not own: PWL gamma (pwl_gamma.h) or the packing of a pixel (rt_pixel_codec.h).
#pragma once

#include <cstdint>

#include "xenos_formats/f32_bits.h"

namespace xs::formats {

constexpr uint32_t UnormMaxCode(int bits) { return (uint32_t{1} << bits) - 1u; }

// Render-target unorm pack, as Xenia's ROV/FSI output merger (shaders/pixel_formats.xesli XePack*,
// docs/evidence/xenos.md §2 table and §1.5): n = trunc(sat(x) * (2^n - 1) + 0.5), evaluated as binary32
// operations in that order (multiply rounded to nearest even, then the add rounded to nearest even, then
// truncation). NaN and x <= 0 (including -0.0) give 0; x >= 1 and +Inf give the max code.
// Because the product is rounded before the +0.5, a product within half an f32 ulp below k + 0.5 becomes
// k + 1 where exact arithmetic would give k; that is what an f32 shader computes, so it is kept.
constexpr uint32_t EncodeUnormF32MulAddTrunc(float value, int bits) {
  const float scale = static_cast<float>(UnormMaxCode(bits));
  const float scaled = SaturateNanToZero(value) * scale;
  // scaled + 0.5 is in [0.5, 2^24]: the signed conversion (CVTTPS2DQ) truncates identically and vectorises.
  return static_cast<uint32_t>(static_cast<int32_t>(scaled + 0.5f));
}

// n / (2^n - 1) as one correctly rounded binary32 division (both operands are exact integers). For 8 and
// 10 bits, EncodeUnormF32MulAddTrunc(DecodeUnormF32Div(n)) == n for every n (tested exhaustively).
constexpr float DecodeUnormF32Div(uint32_t code, int bits) {
  return static_cast<float>(code & UnormMaxCode(bits)) / static_cast<float>(UnormMaxCode(bits));
}

// D24S8 depth (docs/evidence/xenos.md §3.1, [X-verified]): d = round-half-to-even(z * 16777215) on saturated
// z, the product formed in binary32 first as Xenia's ROV_DepthTo24Bit does (for z >= 0.5 the f32 product
// already has an ulp of 1, so its own RNE decides). Halo 3 clear shaders need the ties-to-even rule (0.5 ->
// 0x800000).
constexpr uint32_t EncodeUnorm24F32MulRne(float depth) {
  const float product = SaturateNanToZero(depth) * 16777215.0f;
  return static_cast<uint32_t>(RoundHalfToEven(static_cast<double>(product)));
}

// Xenia's host convention for reading D24 (xenos.h UNorm24To32): (n + (n >> 23)) / 2^24, exact in binary32;
// 0xFFFFFF -> 1.0 exactly, ~n/16777215 but not identical (0x800000 -> 0x3F000001).
constexpr float DecodeUnorm24(uint32_t code) {
  const uint32_t n = code & 0xFFFFFFu;
  return static_cast<float>(n + (n >> 23)) * (1.0f / 16777216.0f);
}

}  // namespace xs::formats
