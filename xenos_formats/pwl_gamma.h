// The piecewise-linear (PWL) gamma of k_8_8_8_8_GAMMA (= 1): the console's approximation of a 2.2 curve.
// Owns: the integer rule between an 8-bit gamma code G and a 10-bit linear code Lq (linear = Lq / 1023),
// and the float entry points built on it. Does not own: sRGB (never substitute it: up to 18 codes apart).
//
//   gamma G     linear Lq                       slope (Lq per G)
//   [0, 64)     G                                1
//   [64, 96)    2G - 64                          2
//   [96, 192)   b = 4G - 256;  b + floor(b/256)  4   (+1 for G >= 128)
//   [192, 256)  b = 8G - 1024; b + floor(b/128)  8   (adds 4..7; G = 255 -> 1023 exactly)
// Encode truncates inside each piece (x = linear * 1023): x < 64 -> x; < 128 -> 32 + x/2; < 512 -> 64 + x/4;
// else 128 + x/8. Sources: docs/evidence/xenos.md §2.1; Valve source-sdk-2013 mathlib/color_conversion.cpp
// X360GammaToLinear / X360LinearToGamma ("the XBox 360's exact piecewise linear algorithm"); Xenia
// dxbc_shader_translator.cc PreSaturatedLinearToPWLGamma (truncation found in games' D3D9 code).
#pragma once

#include <array>
#include <cstdint>

#include "xenos_formats/f32_bits.h"

namespace xs::formats {

// 8-bit gamma code -> 10-bit linear code (pure integer rule above).
constexpr uint32_t PwlGammaToLinear10(uint32_t gamma_code) {
  const uint32_t g = gamma_code & 0xFFu;
  if (g < 64u) return g;
  if (g < 96u) return 2u * g - 64u;
  if (g < 192u) {
    const uint32_t b = 4u * g - 256u;
    return b + b / 256u;
  }
  const uint32_t b = 8u * g - 1024u;
  return b + b / 128u;
}

// The truncating encode on a real-valued x = linear * 1023 in [0, 1023]. Each division by a power of two
// is exact in binary32, so the truncation acts on the exact quotient.
constexpr uint32_t PwlGammaFromScaledLinear(float x) {
  if (x < 64.0f) return static_cast<uint32_t>(x);
  if (x < 128.0f) return 32u + static_cast<uint32_t>(x * 0.5f);
  if (x < 512.0f) return 64u + static_cast<uint32_t>(x * 0.25f);
  return 128u + static_cast<uint32_t>(x * 0.125f);
}

// 10-bit linear code -> 8-bit gamma code (the encode applied to x = Lq exactly).
constexpr uint32_t Linear10ToPwlGamma(uint32_t linear_code) {
  return PwlGammaFromScaledLinear(static_cast<float>(linear_code > 1023u ? 1023u : linear_code));
}

// Linear float -> gamma code: x = sat(linear) * 1023 as one binary32 multiply (RNE), then the truncating
// integer rule. NaN and negatives -> 0. Chosen over Xenia's shader form (which multiplies by a rounded
// 1/1023 and loses a code for e.g. G = 17, docs/evidence/xenos.md §2.1 "Pitfall"): with a correctly rounded
// decode (DecodePwlGammaToLinearF32) the round trip is exact for all 256 codes (tested).
constexpr uint32_t EncodeLinearToPwlGammaF32(float linear) {
  return PwlGammaFromScaledLinear(SaturateNanToZero(linear) * 1023.0f);
}

// Gamma code -> linear float: Lq / 1023 as one correctly rounded binary32 division.
constexpr float DecodePwlGammaToLinearF32(uint32_t gamma_code) {
  return static_cast<float>(PwlGammaToLinear10(gamma_code)) / 1023.0f;
}

// The 256-entry decode table, for callers that want a lookup (raster's output merger).
constexpr std::array<uint16_t, 256> MakePwlGammaToLinear10Table() {
  std::array<uint16_t, 256> table{};
  for (uint32_t g = 0; g < 256u; ++g) table[g] = static_cast<uint16_t>(PwlGammaToLinear10(g));
  return table;
}
inline constexpr std::array<uint16_t, 256> kPwlGammaToLinear10 = MakePwlGammaToLinear10Table();

static_assert(PwlGammaToLinear10(255) == 1023u && PwlGammaToLinear10(128) == 257u);

}  // namespace xs::formats
