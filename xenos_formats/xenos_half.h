// The Xenos 16-bit float of k_16_16_FLOAT (= 6) and k_16_16_16_16_FLOAT (= 7). It is NOT IEEE binary16:
// there are no Inf or NaN codes, exponent 31 is an ordinary binade (docs/evidence/xenos.md §2.3), so an IEEE
// half library (Imath::half, _cvtss_sh) would decode 0x7C00.. wrongly. Owns: the value type, decode, and the
// encoder with its range and rounding settings. Does not own: blending (the hardware has none for fp16).
//
//   bit 15 | 14..10 | 9..0      sign, exponent e (bias 15), mantissa m
//   e == 0 : (-1)^s * m * 2^-24                 (denormals; 0x0001 = 2^-24)
//   e >= 1 : (-1)^s * 2^(e-15) * (1 + m/1024)   (0x3C00 = 1.0; 0x7BFF = 65504; 0x7FFF = 131008 = max)
// Source: Xenia render_target_cache.h / GetPSIColorFormatInfo ("No NaNs on the Xbox 360 GPU"), TODOs
// "Xenos extended-range float16" in dxbc_shader_translator_fetch.cc and spirv_shader_translator_rb.cc.
#pragma once

#include <cstdint>

#include "xenos_formats/f32_bits.h"
#include "xenos_formats/hardware_unknowns.h"

namespace xs::formats {

class XenosHalf {
 public:
  static constexpr uint32_t kCodeCount = 65536;
  static constexpr float kIeeeMax = 65504.0f;       // 0x7BFF
  static constexpr float kExtendedMax = 131008.0f;  // 0x7FFF

  constexpr XenosHalf() = default;
  static constexpr XenosHalf FromBits(uint32_t bits) { return XenosHalf(static_cast<uint16_t>(bits)); }
  constexpr uint32_t Bits() const { return bits_; }

  // Exact for every code; no code is special.
  constexpr float ToFloat() const {
    const uint32_t sign = (bits_ & 0x8000u) << 16;
    const uint32_t exponent = (bits_ >> 10) & 0x1Fu;
    const uint32_t mantissa = bits_ & 0x3FFu;
    if (exponent == 0) {
      const float magnitude = static_cast<float>(mantissa) * (1.0f / 16777216.0f);  // exact
      return F32FromBits(F32Bits(magnitude) | sign);
    }
    return F32FromBits(sign | ((exponent + 112u) << 23) | (mantissa << 13));
  }

  static constexpr float RangeMax(Fp16Range range) {
    return range == Fp16Range::kIeee65504 ? kIeeeMax : kExtendedMax;
  }

  // Clamp the magnitude to the range maximum (+-Inf -> +-max), then round the binary32 value to the nearest
  // fp16 (ties to even) or toward zero. NaN -> +0 (0x0000): the format cannot hold it. The sign is kept, so
  // -0.0 -> 0x8000 and a negative value that rounds to zero gives 0x8000. Binary32 denormals -> signed zero.
  static constexpr XenosHalf Encode(float value, Fp16Range range, Fp16Rounding rounding) {
    if (F32IsNan(value)) return XenosHalf(0);
    const uint32_t sign16 = (F32Bits(value) >> 16) & 0x8000u;
    uint32_t u = F32Bits(value) & ~kF32SignBit;
    const uint32_t max_bits = F32Bits(RangeMax(range));
    if (u > max_bits) u = max_bits;
    const uint32_t f32_exponent = u >> 23;
    if (f32_exponent == 0) return XenosHalf(static_cast<uint16_t>(sign16));
    const bool nearest_even = rounding == Fp16Rounding::kNearestEven;
    if (f32_exponent >= 113u) {  // >= 2^-14: fp16 normal. Re-bias 127 -> 15 and drop 13 mantissa bits.
      uint32_t t = u - (112u << 23);
      if (nearest_even) t += 0x0FFFu + ((t >> 13) & 1u);  // no overflow past max: u <= max was clamped
      return XenosHalf(static_cast<uint16_t>(sign16 | (t >> 13)));
    }
    // fp16 denormal: code = value * 2^24 = significand >> (126 - f32_exponent), rounded with sticky bits.
    const uint64_t significand = (u & kF32MantissaMask) | 0x00800000u;
    const uint32_t shift = 126u - f32_exponent;  // >= 14
    if (shift >= 26u) return XenosHalf(static_cast<uint16_t>(sign16));
    uint64_t quotient = significand >> shift;
    if (nearest_even) {
      const uint64_t remainder = significand & ((uint64_t{1} << shift) - 1u);
      const uint64_t half = uint64_t{1} << (shift - 1u);
      if (remainder > half || (remainder == half && (quotient & 1u) != 0)) ++quotient;  // may carry to 0x0400
    }
    return XenosHalf(static_cast<uint16_t>(sign16 | static_cast<uint32_t>(quotient)));
  }

  friend constexpr bool operator==(XenosHalf, XenosHalf) = default;

 private:
  constexpr explicit XenosHalf(uint16_t bits) : bits_(bits) {}
  uint16_t bits_ = 0;
};

}  // namespace xs::formats
