// The Xenos 7e3 float: the 10-bit RGB channel of k_2_10_10_10_FLOAT (= 3) and
// k_2_10_10_10_FLOAT_AS_16_16_16_16 (= 12). Owns: the value type, its decode and both encoders.
// Does not own: the 2-bit alpha (unorm.h), the packing of a pixel (rt_pixel_codec.h), blending.
//
//   bit  9 8 7 | 6 5 4 3 2 1 0
//        e e e | m m m m m m m      no sign, exponent bias 3, denormals, no Inf/NaN codes
//
//   e == 0 : value = m / 512                 (denormal; 0x000 = 0, 0x001 = 2^-9, 0x07F = 0.248046875)
//   e >= 1 : value = 2^(e-3) * (1 + m/128)   (0x080 = 0.25, 0x180 = 1.0, 0x3FF = 31.875 = max)
// Source: docs/evidence/xenos.md §1.1–1.3; Xenia src/xenia/gpu/xenos.h ColorRenderTargetFormat ("7e3 [0, 32)
// RGB, unorm alpha", citing Doggett, eg05-xenos-doggett.pdf); decode as Xenia's
// DxbcShaderTranslator::Float7e3To32 (mantissa at f32 bit 16; NOT xenos::Float7e3To32, which has a shift bug,
// docs/evidence/xenos.md §1.2).
#pragma once

#include <cstdint>

#include "xenos_formats/f32_bits.h"

namespace xs::formats {

class Float7e3 {
 public:
  static constexpr uint32_t kCodeCount = 1024;
  static constexpr uint32_t kMaxBits = 0x3FF;
  static constexpr float kMaxValue = 31.875f;          // 0x3FF
  static constexpr float kMinNormal = 0.25f;           // 0x080
  static constexpr float kMinDenormal = 0.001953125f;  // 0x001 = 2^-9
  static constexpr float kMaxDenormal = 0.248046875f;  // 0x07F = 127/512

  constexpr Float7e3() = default;
  static constexpr Float7e3 FromBits(uint32_t bits) {
    return Float7e3(static_cast<uint16_t>(bits & kMaxBits));
  }
  constexpr uint32_t Bits() const { return bits_; }

  // Exact: every 7e3 value is representable in binary32.
  constexpr float ToFloat() const {
    const uint32_t exponent = bits_ >> 7;
    const uint32_t mantissa = bits_ & 0x7Fu;
    if (exponent == 0) return static_cast<float>(mantissa) / 512.0f;  // exact: power-of-two divisor
    return F32FromBits(((exponent + 124u) << 23) | (mantissa << 16));
  }

  // The hardware-model encoder (Xenia's UnclampedFloat32To7e3/PreClampedFloat32To7e3, adapted by Xenia from
  // DirectXTex; docs/evidence/xenos.md §1.3). Clamp to [0, 31.875] with NaN, -0.0 and every negative -> 0 and
  // +Inf -> 0x3FF; then round to nearest even at bit 16 of the re-biased binary32 pattern. Below 0.25 (the
  // 7e3 denormals) the mantissa is shifted right BEFORE rounding, so the bits shifted out do not act as
  // sticky bits: a value a hair above a tie rounds as the tie (to even). Example: 2^-10 * (1 + 2^-20) ->
  // 0x000, where exact RNE gives 0x001. Normal range: true round-to-nearest-even.
  static constexpr Float7e3 EncodeXeniaShiftThenRne(float value) {
    const uint32_t u = F32Bits(ClampNanToLow(value, 0.0f, kMaxValue));
    uint32_t t;
    if (u < 0x3E800000u) {  // below 0.25: denormal path
      const uint32_t shift = 125u - (u >> 23) < 24u ? 125u - (u >> 23) : 24u;
      t = ((u & kF32MantissaMask) | 0x00800000u) >> shift;
    } else {
      t = u - (124u << 23);  // re-bias the exponent from 127 to 3
    }
    t += 0x7FFFu + ((t >> 16) & 1u);
    return FromBits((t >> 16) & kMaxBits);
  }

  // Exact round-to-nearest-even of the clamped value to the nearest 7e3 value (ties to even code); the
  // named alternative to the hardware model. Equal to EncodeXeniaShiftThenRne everywhere except where the
  // latter's denormal shift discards bits that decide the rounding.
  static constexpr Float7e3 EncodeExactRne(float value) {
    const uint32_t u = F32Bits(ClampNanToLow(value, 0.0f, kMaxValue));
    if (u >= 0x3E800000u) return EncodeXeniaShiftThenRne(value);  // normal path loses no bits
    if ((u >> 23) == 0) return FromBits(0);                       // f32 denormal or zero: < 2^-126
    // value = significand * 2^(exponent - 150); 7e3 denormal code = value * 2^9 = significand >> (141 -
    // exponent)
    const uint64_t significand = (u & kF32MantissaMask) | 0x00800000u;
    const uint32_t shift = 141u - (u >> 23);  // >= 17 because exponent <= 124
    if (shift >= 26u) return FromBits(0);     // value < 2^-11: below half of the smallest denormal step
    const uint64_t quotient = significand >> shift;
    const uint64_t remainder = significand & ((uint64_t{1} << shift) - 1u);
    const uint64_t half = uint64_t{1} << (shift - 1u);
    const bool round_up = remainder > half || (remainder == half && (quotient & 1u) != 0);
    return FromBits(static_cast<uint32_t>(quotient + (round_up ? 1u : 0u)));  // 0x07F + 1 = 0x080 carries
  }

  friend constexpr bool operator==(Float7e3, Float7e3) = default;

 private:
  constexpr explicit Float7e3(uint16_t bits) : bits_(bits) {}
  uint16_t bits_ = 0;
};

}  // namespace xs::formats
