// IEEE binary32 bit access for the codecs. Owns: bit casts and the few classification helpers every
// codec needs, all constexpr. Does not own any rounding rule: those live with their format.
#pragma once

#include <bit>
#include <cstdint>

namespace xs::formats {

constexpr uint32_t F32Bits(float value) { return std::bit_cast<uint32_t>(value); }
constexpr float F32FromBits(uint32_t bits) { return std::bit_cast<float>(bits); }

constexpr uint32_t kF32SignBit = 0x80000000u;
constexpr uint32_t kF32ExponentMask = 0x7F800000u;
constexpr uint32_t kF32MantissaMask = 0x007FFFFFu;
constexpr uint32_t kF32PositiveInfinityBits = 0x7F800000u;

constexpr bool F32IsNan(float value) { return (F32Bits(value) & ~kF32SignBit) > kF32PositiveInfinityBits; }
constexpr bool F32SignBit(float value) { return (F32Bits(value) & kF32SignBit) != 0; }

// Clamp to [lo, hi] with a total contract: NaN -> lo, -0.0 -> +0.0 when lo == 0.
// Written with `x > lo` rather than std::max so that neither NaN nor -0.0 can slip through
// (docs/evidence/xenos.md §1.3: std::max(-0.0f, 0.0f) returns -0.0, which 7e3 would encode as 2.0).
constexpr float ClampNanToLow(float value, float lo, float hi) {
  // Written so that it compiles to MAXSS/MINSS (whose NaN rule is exactly "return the second operand").
  const float at_least_lo = value > lo ? value : lo;
  return at_least_lo < hi ? at_least_lo : hi;
}

// Saturate to [0, 1]: NaN and every value <= 0 (including -0.0) give +0.0.
constexpr float SaturateNanToZero(float value) { return ClampNanToLow(value, 0.0f, 1.0f); }

// Truncation of a non-negative or negative finite float whose magnitude is below 2^31, toward zero.
constexpr int32_t TruncToInt(float value) { return static_cast<int32_t>(value); }

// Round a finite float of magnitude < 2^31 to the nearest integer, ties to even (IEEE roundTiesToEven;
// the DXBC `round_ne` instruction). Exact: the only inexact step is the choice between two integers.
constexpr int64_t RoundHalfToEven(double value) {
  const double floor_value = static_cast<double>(static_cast<int64_t>(value)) > value
                                 ? static_cast<double>(static_cast<int64_t>(value)) - 1.0
                                 : static_cast<double>(static_cast<int64_t>(value));
  const double fraction = value - floor_value;  // exact: |value| < 2^31 and double has 53 bits
  auto result = static_cast<int64_t>(floor_value);
  if (fraction > 0.5 || (fraction == 0.5 && (result & 1) != 0)) ++result;
  return result;
}

}  // namespace xs::formats
