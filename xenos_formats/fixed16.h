// The Xenos 16-bit signed fixed-point channel of k_16_16 (= 4) and k_16_16_16_16 (= 5): range [-32, 32].
// Owns: the channel encode/decode. Does not own: the resolve-side "-1 clamp" quirk of Xenia's
// XeUnpackR16G16Edram (docs/evidence/xenos.md §2.2, a leftover SNORM clamp), which belongs to resolve.
//
//   bit 15..0: two's complement n; value = n * 32 / 32767. 0x7FFF = +32, 0x8001 = -32, 0x0400 = 1.0000305
//   (1.0 is not exact), 0x8000 = -32.000977 (never produced by the encoder).
// Source: docs/evidence/xenos.md §2.2; Xenia draw_util.cc GetResolveInfo comment (0x7FFF = 32, 0x8001 = -32),
// dxbc_shader_translator_om.cc ROV_PackPreClampedColor; the range comes from the Inferred Lighting paper
// quoted in Xenia's pixel_formats.xesli ("fixed point with a range of -32 to 32").
#pragma once

#include <cstdint>

#include "xenos_formats/f32_bits.h"

namespace xs::formats {

class Fixed16 {
 public:
  static constexpr float kMaxValue = 32.0f;
  static constexpr float kScale = 1023.96875f;  // 32767 / 32, exact in binary32

  constexpr Fixed16() = default;
  static constexpr Fixed16 FromBits(uint32_t bits) { return Fixed16(static_cast<uint16_t>(bits)); }
  constexpr uint32_t Bits() const { return bits_; }
  constexpr int32_t Code() const { return static_cast<int16_t>(bits_); }

  // n * 32 / 32767 as one correctly rounded binary32 division (n * 32 is exact).
  constexpr float ToFloat() const { return static_cast<float>(Code() * 32) / 32767.0f; }

  // Clamp to [-32, 32] (NaN -> 0), scale by 32767/32 in binary32 (RNE), add +-0.5 by sign in binary32,
  // truncate: round half away from zero, as Xenia's ROV pack. -0.0 -> 0x0000.
  static constexpr Fixed16 EncodeRoundHalfAway(float value) {
    if (F32IsNan(value)) return Fixed16(0);
    const float clamped = value < -kMaxValue ? -kMaxValue : (value > kMaxValue ? kMaxValue : value);
    const float scaled = clamped * kScale;
    const float biased = scaled < 0.0f ? scaled - 0.5f : scaled + 0.5f;
    return Fixed16(static_cast<uint16_t>(static_cast<int16_t>(static_cast<int32_t>(biased))));
  }

  friend constexpr bool operator==(Fixed16, Fixed16) = default;

 private:
  constexpr explicit Fixed16(uint16_t bits) : bits_(bits) {}
  uint16_t bits_ = 0;
};

}  // namespace xs::formats
