// Slow, spec-literal reference codecs for the Xenos number formats, transcribed from the rules in
// docs/evidence/ (docs/evidence/xenos.md §1–§3 and §7; docs/evidence/halo3.md §1.4) and NOT from the
// implementation's bit tricks. Owns: exact decoders (each value computed in double from the format's
// formula), nearest-value encoders (search over the sorted values of every code, ties decided by exact
// comparison), and literal transcriptions of the binary32 operation sequences the render-target contracts
// name. Does not own: anything the codecs under test use; nothing here is called by xenos_formats/.
// Every helper is exact or checked: a helper that could lose a bit aborts instead (Fail).
#pragma once

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "xenos_formats/hardware_unknowns.h"

namespace xs::ref {

[[noreturn]] inline void Fail(const char* what, double operand) {
  std::fprintf(stderr, "reference_codecs.h: %s (operand %.17g)\n", what, operand);
  std::abort();
}

inline uint32_t BitsOf(float value) { return std::bit_cast<uint32_t>(value); }
inline float FloatOf(uint32_t bits) { return std::bit_cast<float>(bits); }

// Exact power of two by repeated doubling/halving (no libm), for the small exponents used here.
constexpr double Pow2(int exponent) {
  double result = 1.0;
  for (int i = 0; i < exponent; ++i) result *= 2.0;
  for (int i = 0; i > exponent; --i) result *= 0.5;
  return result;
}

// A double that is exactly a binary32 value, converted without rounding (aborts if it would round).
inline float ExactF32(double value) {
  const auto f = static_cast<float>(value);
  if (static_cast<double>(f) != value) Fail("value is not exactly representable in binary32", value);
  return f;
}

// Round-half-to-even of an exact double (|x| < 2^52) to an integer: floor, then compare the exact fraction
// with one half.
inline double RoundHalfEvenToInteger(double x) {
  const double floor_x = std::floor(x);
  const double fraction = x - floor_x;  // exact
  if (fraction > 0.5) return floor_x + 1.0;
  if (fraction < 0.5) return floor_x;
  return std::fmod(floor_x, 2.0) == 0.0 ? floor_x : floor_x + 1.0;
}

// IEEE roundTiesToEven of an exact real (given as a double) to binary32: the binary32 values near |x| are
// the multiples of the quantum 2^(e-24) where 2^(e-1) <= |x| < 2^e (or 2^-149 for binary32 denormals);
// pick the nearest multiple, ties to the even multiple. Returns the result as a double (exactly a binary32).
inline double RoundToF32NearestEven(double x) {
  if (x == 0.0) return x;
  if (!std::isfinite(x)) Fail("RoundToF32NearestEven: non-finite", x);
  const double magnitude = std::fabs(x);
  int e = 0;
  (void)std::frexp(magnitude, &e);  // magnitude = f * 2^e, f in [0.5, 1)
  const int quantum_exponent = e - 24 < -149 ? -149 : e - 24;
  const double multiples = std::ldexp(magnitude, -quantum_exponent);  // exact: a power-of-two scaling
  const double rounded = std::ldexp(RoundHalfEvenToInteger(multiples), quantum_exponent);
  if (rounded > 3.4028234663852886e38) Fail("RoundToF32NearestEven: overflow", x);
  return x < 0.0 ? -rounded : rounded;
}

// The binary32 sum of two binary32 values, when their exact sum fits in a double. Exactness is checked with
// the Knuth two-sum error term (exact under round-to-nearest); callers guarantee it, see EncodeUnormF32.
inline double F32Add(double a, double b) {
  const double sum = a + b;
  const double b_part = sum - a;
  const double a_part = sum - b_part;
  if ((a - a_part) + (b - b_part) != 0.0) Fail("F32Add: the sum is not exact in double", sum);
  return RoundToF32NearestEven(sum);
}

// The binary32 nearest to num/den (ties to even) by integer arithmetic: the smallest k >= 0 with
// floor(|num|*2^k / den) >= 2^23 gives a 24-bit quotient q; round q with the remainder (2r vs den).
// Preconditions (checked): 0 < |num|/den < 2^24 and |num|*2^k < 2^63.
inline float RoundRationalToF32NearestEven(int64_t num, uint64_t den) {
  if (num == 0) return 0.0f;
  const uint64_t n = num < 0 ? static_cast<uint64_t>(-num) : static_cast<uint64_t>(num);
  if (n / den >= (uint64_t{1} << 24)) Fail("RoundRationalToF32NearestEven: quotient too large", 0.0);
  int k = 0;
  while ((n << k) / den < (uint64_t{1} << 23)) {
    ++k;
    if (static_cast<int>(std::bit_width(n)) + k > 63)
      Fail("RoundRationalToF32NearestEven: numerator overflow", 0.0);
  }
  uint64_t q = (n << k) / den;
  const uint64_t r = (n << k) % den;
  if (2 * r > den || (2 * r == den && (q & 1u) != 0)) ++q;
  const float magnitude = ExactF32(std::ldexp(static_cast<double>(q), -k));
  return num < 0 ? -magnitude : magnitude;
}

// sat(x) of docs/evidence/xenos.md §2 / §3: NaN and x <= 0 (including -0.0) -> 0; x >= 1 (including +Inf) ->
// 1.
inline double Saturate(float x) {
  if (std::isnan(x) || x <= 0.0f) return 0.0;
  if (x >= 1.0f) return 1.0;
  return static_cast<double>(x);
}

// ---------------------------------------------------------------------------------------------------------
// Nearest-value search over a format's codes 0 .. count-1 whose values value_of(code) strictly increase with
// the code (the tests check this for every format: it makes the code order the sorted order of the table).

// The largest code whose value is <= x, for value_of(0) <= x (binary search on the sorted values).
template <class ValueOf>
uint32_t FloorCode(double x, uint32_t count, ValueOf value_of) {
  if (!(x >= value_of(0))) Fail("FloorCode: below the smallest value", x);
  uint32_t lo = 0;      // value_of(lo) <= x
  uint32_t hi = count;  // hi == count or value_of(hi) > x
  while (hi - lo > 1) {
    const uint32_t mid = lo + (hi - lo) / 2;
    if (value_of(mid) <= x) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return lo;
}

// The code whose value is nearest to x, ties to the even code, for value_of(0) <= x <= value_of(count-1).
// 2x and lo + hi are exact in double (both values have at most 24 significant bits and are adjacent).
template <class ValueOf>
uint32_t NearestEvenCode(double x, uint32_t count, ValueOf value_of) {
  const uint32_t lo = FloorCode(x, count, value_of);
  if (value_of(lo) == x) return lo;
  if (lo + 1 == count) Fail("NearestEvenCode: above the largest value", x);
  const double twice = 2.0 * x;
  const double sum = value_of(lo) + value_of(lo + 1);
  if (twice < sum) return lo;
  if (twice > sum) return lo + 1;
  return (lo % 2 == 0) ? lo : lo + 1;
}

// The code whose value is exactly `value` (aborts if there is none).
template <class ValueOf>
uint32_t CodeOfValue(double value, uint32_t count, ValueOf value_of) {
  const uint32_t code = FloorCode(value, count, value_of);
  if (value_of(code) != value) Fail("CodeOfValue: not a value of the format", value);
  return code;
}

// ---------------------------------------------------------------------------------------------------------
// 7e3 (docs/evidence/xenos.md §1.1–§1.3). 10-bit code: exponent e = bits 7-9, mantissa m = bits 0-6, bias 3.

// §1.2: e == 0: m / 512; e >= 1: 2^(e-3) * (1 + m/128). Computed in double (exact).
inline double Float7e3Value(uint32_t code) {
  const uint32_t e = (code >> 7) & 7u;
  const uint32_t m = code & 0x7Fu;
  if (e == 0) return static_cast<double>(m) / 512.0;
  return Pow2(static_cast<int>(e) - 3) * (1.0 + static_cast<double>(m) / 128.0);
}
inline float DecodeFloat7e3(uint32_t code) { return ExactF32(Float7e3Value(code)); }

inline const std::array<double, 1024> kFloat7e3Values = [] {
  std::array<double, 1024> table{};
  for (uint32_t c = 0; c < 1024; ++c) table[c] = Float7e3Value(c);
  return table;
}();
inline double Float7e3TableValue(uint32_t code) { return kFloat7e3Values[code]; }

// §1.3 step 1: clamp to [0, 31.875]; NaN, -0.0 and negatives -> 0; +Inf and overflow -> 31.875.
inline double Clamp7e3(float x) {
  if (std::isnan(x) || x <= 0.0f) return 0.0;
  if (x >= 31.875f) return 31.875;
  return static_cast<double>(x);
}

// Exact round-to-nearest-even: the 7e3 value nearest to the clamped input, ties to the even code.
inline uint32_t EncodeFloat7e3ExactRne(float x) {
  return NearestEvenCode(Clamp7e3(x), 1024, Float7e3TableValue);
}

// Xenia's rule (§1.3 steps 2-3). For clamped x >= 0.25 it is exact round-to-nearest-even (the re-biased
// pattern keeps every input bit, and "+0x7FFF + lsb, >> 16" is RNE at bit 16). Below 0.25, the spec used here
// is: truncate x to a multiple of 2^-25, then round to the nearest multiple of 2^-9 with ties to even.
// Equivalence with the description in docs/evidence/xenos.md §1.3: x = sig * 2^(E-150) with sig = mantissa |
// 2^23 and E the binary32 biased exponent. With s = 125 - E <= 24, t = sig >> s = floor(sig * 2^(E-150) *
// 2^25) = floor(x*2^25), i.e. x truncated to a multiple of 2^-25, counted in units of 2^-25. When s is capped
// at 24 (E < 101, so x < 2^-26) and for binary32 denormals and zero (E = 0, where the OR'd "implicit" bit is
// spurious but sig < 2^24), t = sig >> 24 = 0 = floor(x*2^25) as well. Step 3, t' = t + 0x7FFF + ((t >> 16) &
// 1) then t' >> 16, adds a carry exactly when t mod 2^16 > 2^15, or == 2^15 with bit 16 set:
// round-half-to-even of t / 2^16, i.e. of x_truncated / 2^-9. A denormal 7e3 code m has value m * 2^-9, and n
// = 128 is code 0x080 (0.25), so the multiple found is always a code's value; the final "& 0x3FF" never
// matters (n <= 128).
inline uint32_t EncodeFloat7e3XeniaShiftThenRne(float x) {
  const double v = Clamp7e3(x);
  if (v >= 0.25) return NearestEvenCode(v, 1024, Float7e3TableValue);
  const double units_of_2m25 = std::floor(std::ldexp(v, 25));                       // exact
  const double multiples_of_2m9 = RoundHalfEvenToInteger(units_of_2m25 / 65536.0);  // exact division by 2^16
  return CodeOfValue(multiples_of_2m9 / 512.0, 1024, Float7e3TableValue);
}

// ---------------------------------------------------------------------------------------------------------
// Xenos fp16 (docs/evidence/xenos.md §2.3): IEEE-like layout, bias 15, NO Inf/NaN: exponent 31 is a normal
// binade.

// Magnitude of the 15 low bits: e == 0: m * 2^-24; e >= 1: 2^(e-15) * (1 + m/1024). Exact in double.
inline double XenosHalfMagnitude(uint32_t code15) {
  const uint32_t e = (code15 >> 10) & 0x1Fu;
  const uint32_t m = code15 & 0x3FFu;
  if (e == 0) return static_cast<double>(m) * Pow2(-24);
  return Pow2(static_cast<int>(e) - 15) * (1.0 + static_cast<double>(m) / 1024.0);
}
inline double XenosHalfValue(uint32_t code) {
  const double magnitude = XenosHalfMagnitude(code & 0x7FFFu);
  return (code & 0x8000u) != 0 ? -magnitude : magnitude;  // 0x8000 -> -0.0
}
inline float DecodeXenosHalf(uint32_t code) { return ExactF32(XenosHalfValue(code)); }

inline const std::vector<double> kXenosHalfMagnitudes = [] {
  std::vector<double> table(0x8000);
  for (uint32_t c = 0; c < 0x8000u; ++c) table[c] = XenosHalfMagnitude(c);
  return table;
}();
inline double XenosHalfTableMagnitude(uint32_t code15) { return kXenosHalfMagnitudes[code15]; }

// Range policy: IEEE maximum 65504 (0x7BFF, what Xenia clamps to) or the extended maximum 131008 (0x7FFF).
inline double XenosHalfRangeMax(formats::Fp16Range range) {
  return range == formats::Fp16Range::kIeee65504 ? 65504.0 : 131008.0;
}

// NaN -> +0 (0x0000). Otherwise keep the sign, clamp the magnitude to the range maximum (+-Inf -> +-max), and
// take the nearest fp16 magnitude (ties to the even code) or the largest one not above it (toward zero).
inline uint32_t EncodeXenosHalf(float x, formats::Fp16Range range, formats::Fp16Rounding rounding) {
  if (std::isnan(x)) return 0;
  const uint32_t sign = std::signbit(x) ? 0x8000u : 0u;
  double magnitude = std::fabs(static_cast<double>(x));
  if (magnitude > XenosHalfRangeMax(range)) magnitude = XenosHalfRangeMax(range);
  const uint32_t code15 = rounding == formats::Fp16Rounding::kNearestEven
                              ? NearestEvenCode(magnitude, 0x8000u, XenosHalfTableMagnitude)
                              : FloorCode(magnitude, 0x8000u, XenosHalfTableMagnitude);
  return sign | code15;
}

// ---------------------------------------------------------------------------------------------------------
// 20e4 (docs/evidence/xenos.md §3.2): 24-bit code, exponent E = bits 20-23, mantissa M = bits 0-19, bias 15.

// E == 0: M * 2^-34; E >= 1: 2^(E-15) * (1 + M/2^20). Exact in double. Used directly as the "table" of the
// search (2^24 entries would be 128 MiB): the search only needs value_of(code), and the tests check that it
// strictly increases over all 2^24 codes.
inline constexpr std::array<double, 16> kPow2OfExponentMinus15 = [] {
  std::array<double, 16> table{};
  for (int e = 0; e < 16; ++e) table[static_cast<std::size_t>(e)] = Pow2(e - 15);
  return table;
}();
inline double Float20e4Value(uint32_t code) {
  const uint32_t e = (code >> 20) & 0xFu;
  const uint32_t m = code & 0xFFFFFu;
  if (e == 0) return static_cast<double>(m) * Pow2(-34);
  return kPow2OfExponentMinus15[e] * (1.0 + static_cast<double>(m) / 1048576.0);
}
inline float DecodeFloat20e4(uint32_t code) { return ExactF32(Float20e4Value(code)); }

inline constexpr uint32_t kFloat20e4Count = 1u << 24;
inline constexpr double kFloat20e4Max = 2.0 - 1.0 / 1048576.0;  // 0xFFFFFF = 2 - 2^-20 (f32 0x3FFFFFF8)

// Xenia xenos.cc Float32To20e4, read as: NaN and x <= 0 (incl. -0.0) -> 0; x >= 2 - 2^-20 (incl. +Inf) ->
// 0xFFFFFF; below 2^-14 truncate x to a multiple of 2^-37, then round to the nearest multiple of 2^-34 with
// ties to even; at and above 2^-14 exact round-to-nearest-even. Check against docs/evidence/xenos.md §3.2:
// for u < 0x38800000, t = sig >> min(113 - E, 24) = floor(sig * 2^(E-150) * 2^37) = floor(x * 2^37) (the
// capped shift and binary32 denormals give 0, as for 7e3); "t += 3 + ((t >> 3) & 1); t >> 3" is
// round-half-to-even of t / 8, and a denormal code M has value M * 2^-34 (M = 2^20 is code 0x100000 = 2^-14).
// Above, t = u - (112 << 23) keeps every input bit, so the add is exact RNE at bit 3.
inline uint32_t EncodeFloat20e4XeniaRne(float x) {
  if (!(x > 0.0f)) return 0;
  const double v = static_cast<double>(x);
  if (v >= kFloat20e4Max) return 0xFFFFFFu;
  if (v >= Pow2(-14)) return NearestEvenCode(v, kFloat20e4Count, Float20e4Value);
  const double units_of_2m37 = std::floor(std::ldexp(v, 37));                    // exact
  const double multiples_of_2m34 = RoundHalfEvenToInteger(units_of_2m37 / 8.0);  // exact division by 8
  return CodeOfValue(multiples_of_2m34 * Pow2(-34), kFloat20e4Count, Float20e4Value);
}

// Exact round-to-nearest-even over the whole range with the same saturation: no implementation twin; the
// tests use it to show where Xenia's denormal shift changes the result (only below 2^-14, by one code
// downward).
inline uint32_t EncodeFloat20e4ExactRne(float x) {
  if (!(x > 0.0f)) return 0;
  const double v = static_cast<double>(x);
  if (v >= kFloat20e4Max) return 0xFFFFFFu;
  return NearestEvenCode(v, kFloat20e4Count, Float20e4Value);
}

// The truncating variant (docs/evidence/xenos.md §3.2 "skip the add"): same saturation, then the largest 20e4
// value not above x. The denormal shift needs no special case here: floor(floor(x * 2^37) / 8) = floor(x *
// 2^34).
inline uint32_t EncodeFloat20e4XeniaTruncate(float x) {
  if (!(x > 0.0f)) return 0;
  const double v = static_cast<double>(x);
  if (v >= kFloat20e4Max) return 0xFFFFFFu;
  return FloorCode(v, kFloat20e4Count, Float20e4Value);
}

// ---------------------------------------------------------------------------------------------------------
// Unorm channels (docs/evidence/xenos.md §2 table, §1.5, §4.4 "sat·(2^n−1)+0.5 trunc") and D24 (§3.1).

inline double UnormScale(int bits) { return static_cast<double>((uint64_t{1} << bits) - 1u); }

// n / (2^n - 1), correctly rounded to binary32 (one IEEE division of two exact integers).
inline float DecodeUnorm(uint32_t code, int bits) {
  const uint64_t den = (uint64_t{1} << bits) - 1u;
  return RoundRationalToF32NearestEven(static_cast<int64_t>(code & den), den);
}

// trunc(f32(f32(sat(x) * (2^n - 1)) + 0.5)), each operation one binary32 rounding. The exact product sat(x) *
// (2^n - 1) has at most 24 + 24 bits, so it is exact in double before its one rounding. The f32 sum p + 0.5:
// for p >= 2^-30 its exact value spans at most 53 bits (p < 0.5: from 2^-1 down to p's last bit >= 2^-53;
// p >= 0.5: 25 bits), so F32Add applies; for p < 2^-30 the sum lies below the midpoint 0.5 + 2^-25 between
// 0.5 and its successor 0.5 + 2^-24, so the binary32 sum is 0.5 itself.
inline uint32_t EncodeUnormF32(float x, int bits) {
  const double product = RoundToF32NearestEven(Saturate(x) * UnormScale(bits));
  const double sum = product < 0x1p-30 ? 0.5 : F32Add(product, 0.5);
  return static_cast<uint32_t>(std::floor(sum));  // truncation of a non-negative value
}

// D24 encode (§3.1, X-verified): round-half-to-even of z * 16777215 on saturated z, the product formed in
// binary32 first (as Xenia's ROV_DepthTo24Bit).
inline uint32_t EncodeUnorm24(float z) {
  const double product = RoundToF32NearestEven(Saturate(z) * 16777215.0);
  return static_cast<uint32_t>(RoundHalfEvenToInteger(product));
}

// D24 decode (§3.1, Xenia host convention): (n + (n >> 23)) / 2^24; exact (an integer <= 2^24 over 2^24).
inline float DecodeUnorm24(uint32_t code) {
  const uint32_t n = code & 0xFFFFFFu;
  return ExactF32(static_cast<double>(n + (n >> 23)) * Pow2(-24));
}

// ---------------------------------------------------------------------------------------------------------
// PWL gamma of k_8_8_8_8_GAMMA (docs/evidence/xenos.md §2.1), integer model G <-> Lq (linear = Lq / 1023).

// Decode: G < 64: G; 64 <= G < 96: 2G - 64; 96 <= G < 192: b = 4G - 256, b + floor(b/256);
// G >= 192: b = 8G - 1024, b + floor(b/128).
inline uint32_t PwlGammaToLinear10(uint32_t g) {
  if (g < 64) return g;
  if (g < 96) return 2 * g - 64;
  if (g < 192) {
    const uint32_t b = 4 * g - 256;
    return b + b / 256;
  }
  const uint32_t b = 8 * g - 1024;
  return b + b / 128;
}
inline float DecodePwlGamma(uint32_t g) {
  return RoundRationalToF32NearestEven(static_cast<int64_t>(PwlGammaToLinear10(g)), 1023);
}

// Encode on a real x in [0, 1023]: x < 64: trunc(x); < 128: 32 + trunc(x/2); < 512: 64 + trunc(x/4);
// else 128 + trunc(x/8). (x / 2^k is exact in double.)
inline uint32_t PwlGammaFromScaledLinear(double x) {
  if (x < 64.0) return static_cast<uint32_t>(std::floor(x));
  if (x < 128.0) return 32u + static_cast<uint32_t>(std::floor(x / 2.0));
  if (x < 512.0) return 64u + static_cast<uint32_t>(std::floor(x / 4.0));
  return 128u + static_cast<uint32_t>(std::floor(x / 8.0));
}
inline uint32_t Linear10ToPwlGamma(uint32_t lq) { return PwlGammaFromScaledLinear(static_cast<double>(lq)); }

// Float entry point under the pwl_gamma.h contract: x = sat(L) * 1023 as one binary32 multiply, then the
// integer rule. (docs/evidence/xenos.md §2.1 writes x as the real product; the two differ where the f32
// product rounds up onto a piece boundary, see the test PwlGamma.F32ProductVersusRealProduct.)
inline uint32_t EncodePwlGamma(float linear) {
  return PwlGammaFromScaledLinear(RoundToF32NearestEven(Saturate(linear) * 1023.0));
}

// ---------------------------------------------------------------------------------------------------------
// 16-bit fixed point of k_16_16 / k_16_16_16_16 (docs/evidence/xenos.md §2.2): value = n * 32 / 32767.

inline float DecodeFixed16(uint32_t code) {
  const int32_t n = static_cast<int16_t>(static_cast<uint16_t>(code));
  return RoundRationalToF32NearestEven(static_cast<int64_t>(n) * 32, 32767);
}

// Clamp to [-32, 32] (NaN -> 0); scale by 32767/32 (= 1023.96875, exact) in binary32; add +-0.5 by sign in
// binary32; truncate toward zero (round half away from zero). Exactness of the steps as in EncodeUnormF32.
inline uint32_t EncodeFixed16(float x) {
  if (std::isnan(x)) return 0;
  double clamped = static_cast<double>(x);
  if (clamped < -32.0) clamped = -32.0;
  if (clamped > 32.0) clamped = 32.0;
  const double scaled = RoundToF32NearestEven(clamped * (32767.0 / 32.0));
  if (std::fabs(scaled) < 0x1p-30) return 0;  // f32(scaled +- 0.5) = +-0.5, truncating to 0
  const double biased = scaled < 0.0 ? F32Add(scaled, -0.5) : F32Add(scaled, 0.5);
  const auto n = static_cast<int32_t>(std::trunc(biased));
  return static_cast<uint16_t>(static_cast<int16_t>(n));
}

}  // namespace xs::ref
