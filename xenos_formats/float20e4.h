// The 24-bit "20e4" float of D24FS8 depth (RB_DEPTH_INFO.depth_format = 1). Owns: the value type, decode,
// and the RNE and truncating encoders. Does not own: stencil packing (depth_stencil.h), the depth test.
//
//   bit 23..20 | 19..0        exponent E (bias 15), mantissa M; no sign, denormals, no Inf/NaN; range [0, 2)
//   E == 0 : M * 2^-34                  (0x000001 = 2^-34; 0x0FFFFF = 2^-14 - 2^-34)
//   E >= 1 : 2^(E-15) * (1 + M/2^20)    (0x100000 = 2^-14; 0xF00000 = 1.0; 0xFFFFFF = 2 - 2^-20 = max)
// Source: docs/evidence/xenos.md §3.2; Xenia xenos.cc Float32To20e4 / Float20e4To32 (based on d3dref9
// CFloat24 and DirectXTex's 6e4 code), shaders/pixel_formats.xesli XeFloat32To20e4.
#pragma once

#include <cstdint>

#include "xenos_formats/f32_bits.h"

namespace xs::formats {

class Float20e4 {
 public:
  static constexpr uint32_t kCodeCount = 1u << 24;
  static constexpr uint32_t kMaxBits = 0xFFFFFFu;

  constexpr Float20e4() = default;
  static constexpr Float20e4 FromBits(uint32_t bits) { return Float20e4(bits & kMaxBits); }
  constexpr uint32_t Bits() const { return bits_; }

  // Exact for every code.
  constexpr float ToFloat() const {
    const uint32_t exponent = bits_ >> 20;
    const uint32_t mantissa = bits_ & 0xFFFFFu;
    if (exponent == 0) return static_cast<float>(mantissa) * 0x1p-34f;  // exact
    return F32FromBits(((exponent + 112u) << 23) | (mantissa << 3));
  }

  // Xenia's xenos.cc rule: NaN, -0.0 and x <= 0 -> 0; x >= 2 - 2^-20 (f32 bits 0x3FFFFFF8, incl. +Inf) ->
  // 0xFFFFFF; below 2^-14 the significand is shifted right before rounding (bits shifted out are lost, as
  // for 7e3); then round at bit 3, to nearest even (Encode...Rne) or by truncation (Encode...Truncate).
  static constexpr Float20e4 EncodeXeniaShiftThenRne(float value) { return Encode(value, true); }
  static constexpr Float20e4 EncodeXeniaShiftThenTruncate(float value) { return Encode(value, false); }

  friend constexpr bool operator==(Float20e4, Float20e4) = default;

 private:
  static constexpr Float20e4 Encode(float value, bool nearest_even) {
    if (!(value > 0.0f)) return Float20e4(0);
    const uint32_t u = F32Bits(value);
    if (u >= 0x3FFFFFF8u) return Float20e4(kMaxBits);
    uint32_t t;
    if (u < 0x38800000u) {  // below 2^-14: denormal path
      const uint32_t shift = 113u - (u >> 23) < 24u ? 113u - (u >> 23) : 24u;
      t = ((u & kF32MantissaMask) | 0x00800000u) >> shift;
    } else {
      t = u - (112u << 23);  // re-bias 127 -> 15
    }
    if (nearest_even) t += 3u + ((t >> 3) & 1u);
    return Float20e4((t >> 3) & kMaxBits);
  }

  constexpr explicit Float20e4(uint32_t bits) : bits_(bits) {}
  uint32_t bits_ = 0;
};

}  // namespace xs::formats
