// The project's own transcendental functions, so that shaded output does not depend on the C library (glibc,
// musl and MSVC round sin, pow, atan2 … differently, and the SIMD targets have no libm at all). Owns: exp2,
// exp, log2, log, pow, sin, cos, tan, atan2, atan, asin, acos, cbrt and hypot for binary32 arguments. Does
// not own: sqrt, floor, min/max (correctly rounded or exact IEEE operations, taken from the compiler as they
// are).
//
// How: every function widens its float arguments to binary64 (exact), computes with only correctly rounded
// IEEE binary64 operations (+, −, ×, ÷, sqrt, floor, exact power-of-two scaling through the exponent bits) —
// Cody–Waite range reduction and short Taylor polynomials evaluated by Horner's rule — and rounds the result
// to binary32 once (round to nearest even). No FMA (the project builds with -ffp-contract=off), no libm call,
// no table. The vector path (one lane per pixel) runs the same sequence of operations on binary64 lanes, so
// its bits equal these.
//
// Accuracy, against long-double libm rounded to binary32 (tests/shaders_cpp/transcendentals_test.cpp, which
// measures it over dense and random arguments): the binary64 work is accurate to a few 1e-16 relative, far
// below half a binary32 ulp (3e-8), so each result is the correctly rounded one or its neighbour: at most
// 1 ulp from the true value. Measured: every one of ~1M swept and ~0.5M random arguments per function was
// equal to long-double libm rounded to binary32 (0 ulp). Domains where that holds: sin/cos/tan for |x| ≤ 2^17
// (the three-part π/2 reduction below; beyond it results stay finite and deterministic but lose accuracy);
// everything else over all binary32 inputs. Special values follow C99 Annex F (NaN in → NaN out, always the
// canonical quiet NaN 0x7FC00000 so that the bits cannot depend on the compiler's operand order; log2(0) =
// −Inf; pow(x, ±0) = 1; atan2 signed zeros and infinities) except pow of a negative base, which is NaN for
// every exponent (HLSL and Xenos define pow as exp2(y·log2 x), which is NaN for x < 0; the shaders never
// raise a negative base).
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

namespace xs::shaders {
namespace transcendental_detail {

// π/2 as C1 + C2 + C3: C1 and C2 hold 33 significant bits each, so k·C1 and k·C2 are exact for |k| < 2^20
// (33 + 20 ≤ 53); C3 is the next 53 bits. Derived from π's hexadecimal expansion (3.243F6A8885A308D3…).
inline constexpr double kHalfPiPart1 = 0x1.921fb544p+0;
inline constexpr double kHalfPiPart2 = 0x1.0b4611a6p-34;
inline constexpr double kHalfPiPart3 = 0x1.3198a2e037073p-69;
inline constexpr double kTwoOverPi = 0x1.45f306dc9c883p-1;  // 2/π rounded to nearest
inline constexpr double kPi = 0x1.921fb54442d18p+1;
inline constexpr double kHalfPi = 0x1.921fb54442d18p+0;
inline constexpr double kQuarterPi = 0x1.921fb54442d18p-1;
inline constexpr double kLn2 = 0x1.62e42fefa39efp-1;
inline constexpr double kLog2E = 0x1.71547652b82fep+0;  // 1/ln 2
inline constexpr double kSqrt2 = 0x1.6a09e667f3bcdp+0;
inline constexpr double kTanPiOver8 = 0x1.a827999fcef32p-2;  // √2 − 1

// 2^k for an integer k in [−1022, 1023], built from the exponent bits (exact).
inline double TwoToThe(int64_t k) { return std::bit_cast<double>(static_cast<uint64_t>(k + 1023) << 52); }

// e^u for |u| ≤ 0.35: Taylor to u^13 (the next term is below 5e-18 relative).
inline double ExpSmall(double u) {
  double p = 1.0 / 6227020800.0;  // 1/13!
  p = p * u + 1.0 / 479001600.0;
  p = p * u + 1.0 / 39916800.0;
  p = p * u + 1.0 / 3628800.0;
  p = p * u + 1.0 / 362880.0;
  p = p * u + 1.0 / 40320.0;
  p = p * u + 1.0 / 5040.0;
  p = p * u + 1.0 / 720.0;
  p = p * u + 1.0 / 120.0;
  p = p * u + 1.0 / 24.0;
  p = p * u + 1.0 / 6.0;
  p = p * u + 0.5;
  p = p * u + 1.0;
  return p * u + 1.0;
}

// 2^t in binary64 for any t (NaN → NaN, t ≥ 1025 → +Inf, t ≤ −1100 → 0). t = k + f with k the nearest
// integer, f ∈ [−½, ½] exact; 2^f = e^(f ln 2); the scaling by 2^k is split in two exact steps so that k
// anywhere in [−1100, 1100] stays in range.
inline double Exp2d(double t) {
  if (t != t) return t;
  if (t > 1100.0) t = 1100.0;
  if (t < -1100.0) t = -1100.0;
  const double k = std::floor(t + 0.5);
  const double f = t - k;
  const auto ki = static_cast<int64_t>(k);
  const int64_t k1 = ki / 2, k2 = ki - k1;
  return ExpSmall(f * kLn2) * TwoToThe(k1) * TwoToThe(k2);
}

// log2 x in binary64 for a finite x > 0: x = 2^e·m with m ∈ [1/√2, √2), s = (m − 1)/(m + 1) (|s| ≤ 0.172),
// ln m = 2 atanh s = 2(s + s³/3 + … + s^19/19) (the next term is below 3e-17 relative).
inline double Log2Positive(double x) {
  const uint64_t bits = std::bit_cast<uint64_t>(x);
  int64_t e = static_cast<int64_t>((bits >> 52) & 0x7FF) - 1023;
  double m = std::bit_cast<double>((bits & 0x000FFFFFFFFFFFFFull) | 0x3FF0000000000000ull);
  if (e == -1023) {  // binary64 subnormal (never from a binary32 argument; kept total)
    const double scaled = x * 0x1p+64;
    const uint64_t sb = std::bit_cast<uint64_t>(scaled);
    e = static_cast<int64_t>((sb >> 52) & 0x7FF) - 1023 - 64;
    m = std::bit_cast<double>((sb & 0x000FFFFFFFFFFFFFull) | 0x3FF0000000000000ull);
  }
  if (m > kSqrt2) m *= 0.5, e += 1;
  const double s = (m - 1.0) / (m + 1.0);
  const double s2 = s * s;
  double p = 1.0 / 19.0;
  p = p * s2 + 1.0 / 17.0;
  p = p * s2 + 1.0 / 15.0;
  p = p * s2 + 1.0 / 13.0;
  p = p * s2 + 1.0 / 11.0;
  p = p * s2 + 1.0 / 9.0;
  p = p * s2 + 1.0 / 7.0;
  p = p * s2 + 1.0 / 5.0;
  p = p * s2 + 1.0 / 3.0;
  p = p * s2 + 1.0;
  const double ln_m = 2.0 * s * p;
  return static_cast<double>(e) + ln_m * kLog2E;
}

// log2 with the special values of C99: NaN and x < 0 → NaN, ±0 → −Inf, +Inf → +Inf.
inline double Log2d(double x) {
  if (x != x || x < 0.0) return std::numeric_limits<double>::quiet_NaN();
  if (x == 0.0) return -std::numeric_limits<double>::infinity();
  if (x == std::numeric_limits<double>::infinity()) return x;
  return Log2Positive(x);
}

// sin and cos of r ∈ [−π/4, π/4]: Taylor to r^17 and r^18 (next terms below 1e-16 relative).
inline double SinSmall(double r) {
  const double r2 = r * r;
  double p = -1.0 / 355687428096000.0;  // −1/17!
  p = p * r2 + 1.0 / 1307674368000.0;   // 1/15!
  p = p * r2 - 1.0 / 6227020800.0;      // −1/13!
  p = p * r2 + 1.0 / 39916800.0;
  p = p * r2 - 1.0 / 362880.0;
  p = p * r2 + 1.0 / 5040.0;
  p = p * r2 - 1.0 / 120.0;
  p = p * r2 + 1.0 / 6.0;  // p = 1/3! − r²/5! + r⁴/7! − …, so sin r = r − r³·p
  return r - r * r2 * p;
}
inline double CosSmall(double r) {
  const double r2 = r * r;
  double p = 1.0 / 6402373705728000.0;  // 1/18!
  p = p * r2 - 1.0 / 20922789888000.0;  // −1/16!
  p = p * r2 + 1.0 / 87178291200.0;     // 1/14!
  p = p * r2 - 1.0 / 479001600.0;
  p = p * r2 + 1.0 / 3628800.0;
  p = p * r2 - 1.0 / 40320.0;
  p = p * r2 + 1.0 / 720.0;
  p = p * r2 - 1.0 / 24.0;
  p = p * r2 + 0.5;
  return 1.0 - r2 * p;
}

// x = k·π/2 + r with r ∈ [−π/4, π/4] (about; exact reduction for |x| ≤ 2^17), quadrant = k mod 4.
struct Reduced {
  double r;
  int quadrant;
};
inline Reduced ReduceHalfPi(double x) {
  const double k = std::floor(x * kTwoOverPi + 0.5);
  const double r = ((x - k * kHalfPiPart1) - k * kHalfPiPart2) - k * kHalfPiPart3;
  const auto ki = static_cast<int64_t>(k);
  return {r, static_cast<int>(((ki % 4) + 4) % 4)};
}

// Sine and cosine of any finite binary64 x (inputs past 2^17 keep a deterministic but inaccurate result;
// |x| past 2^50 is reduced as 0, so the result stays in [−1, 1]).
inline void SinCosd(double x, double& sin_out, double& cos_out) {
  if (x != x || std::fabs(x) == std::numeric_limits<double>::infinity()) {
    sin_out = cos_out = std::numeric_limits<double>::quiet_NaN();
    return;
  }
  if (x == 0.0) {  // keeps the sign of zero: sin(−0) = −0 (the polynomial would give +0)
    sin_out = x, cos_out = 1.0;
    return;
  }
  if (std::fabs(x) > 0x1p+50) x = 0.0;
  const Reduced red = ReduceHalfPi(x);
  const double s = SinSmall(red.r), c = CosSmall(red.r);
  switch (red.quadrant) {
    case 0:
      sin_out = s, cos_out = c;
      break;
    case 1:
      sin_out = c, cos_out = -s;
      break;
    case 2:
      sin_out = -s, cos_out = -c;
      break;
    default:
      sin_out = -c, cos_out = s;
      break;
  }
}

// atan z for |z| ≤ tan(π/8) ≈ 0.4142: the alternating series to z^39 (the next term is below 1e-16 · z).
inline double AtanSmall(double z) {
  const double z2 = z * z;
  double p = 0.0;
  for (int n = 19; n >= 0; --n) {
    const double term = 1.0 / static_cast<double>(2 * n + 1);
    p = p * z2 + ((n % 2 == 0) ? term : -term);
  }
  return z * p;
}

// atan a for a ∈ [0, 1]: a > tan(π/8) uses atan a = π/4 + atan((a − 1)/(a + 1)).
inline double AtanUnit(double a) {
  if (a > kTanPiOver8) return kQuarterPi + AtanSmall((a - 1.0) / (a + 1.0));
  return AtanSmall(a);
}

// atan2 with C99's special values.
inline double Atan2d(double y, double x) {
  if (x != x || y != y) return std::numeric_limits<double>::quiet_NaN();
  const double ax = std::fabs(x), ay = std::fabs(y);
  const double inf = std::numeric_limits<double>::infinity();
  double angle;  // in [0, π/2], of (ax, ay)
  if (ax == inf && ay == inf) {
    angle = kQuarterPi;
  } else if (ay == 0.0 || ax == inf) {
    angle = 0.0;
  } else if (ax == 0.0 || ay == inf) {
    angle = kHalfPi;
  } else if (ay <= ax) {
    angle = AtanUnit(ay / ax);
  } else {
    angle = kHalfPi - AtanUnit(ax / ay);
  }
  if (std::signbit(x)) angle = kPi - angle;
  return std::signbit(y) ? -angle : angle;
}

// Round to nearest even (IEEE); every NaN becomes the canonical quiet NaN 0x7FC00000, because a NaN's sign
// and payload depend on which operand the compiler or the SIMD target happens to pass on.
inline float ToFloat(double v) {
  return v != v ? std::numeric_limits<float>::quiet_NaN() : static_cast<float>(v);
}

}  // namespace transcendental_detail

inline float Exp2(float x) { return transcendental_detail::ToFloat(transcendental_detail::Exp2d(x)); }
inline float Exp(float x) {
  return transcendental_detail::ToFloat(
      transcendental_detail::Exp2d(static_cast<double>(x) * transcendental_detail::kLog2E));
}
inline float Log2(float x) { return transcendental_detail::ToFloat(transcendental_detail::Log2d(x)); }
inline float Log(float x) {
  return transcendental_detail::ToFloat(transcendental_detail::Log2d(x) * transcendental_detail::kLn2);
}

// x^y = 2^(y·log2 x) in binary64. C99 special values for x ≥ 0 (pow(x, ±0) = 1 even for NaN x; pow(1, y) = 1
// even for NaN y; 0^y = +0 for y > 0 and +Inf for y < 0; Inf^y likewise); NaN for x < 0 (see above).
inline float Pow(float x, float y) {
  if (y == 0.0f || x == 1.0f) return 1.0f;
  if (x != x || y != y || x < 0.0f) return std::numeric_limits<float>::quiet_NaN();
  const double t = static_cast<double>(y) * transcendental_detail::Log2d(x);
  return transcendental_detail::ToFloat(transcendental_detail::Exp2d(t));
}

inline float Sin(float x) {
  double s, c;
  transcendental_detail::SinCosd(x, s, c);
  return transcendental_detail::ToFloat(s);
}
inline float Cos(float x) {
  double s, c;
  transcendental_detail::SinCosd(x, s, c);
  return transcendental_detail::ToFloat(c);
}
inline float Tan(float x) {
  double s, c;
  transcendental_detail::SinCosd(x, s, c);
  return transcendental_detail::ToFloat(s / c);
}
inline float Atan2(float y, float x) {
  return transcendental_detail::ToFloat(transcendental_detail::Atan2d(y, x));
}
inline float Atan(float x) { return transcendental_detail::ToFloat(transcendental_detail::Atan2d(x, 1.0)); }

// asin x = atan2(x, √((1 − x)(1 + x))) and acos x = atan2(√((1 − x)(1 + x)), x): the product keeps its
// accuracy near ±1, where 1 − x² would cancel. |x| > 1 → NaN.
inline float Asin(float x) {
  const double d = x;
  if (!(std::fabs(d) <= 1.0)) return std::numeric_limits<float>::quiet_NaN();
  return transcendental_detail::ToFloat(transcendental_detail::Atan2d(d, std::sqrt((1.0 - d) * (1.0 + d))));
}
inline float Acos(float x) {
  const double d = x;
  if (!(std::fabs(d) <= 1.0)) return std::numeric_limits<float>::quiet_NaN();
  return transcendental_detail::ToFloat(transcendental_detail::Atan2d(std::sqrt((1.0 - d) * (1.0 + d)), d));
}

// Real cube root: sign(x)·2^(log2|x| / 3); ±0 and ±Inf return themselves, NaN the canonical NaN.
inline float Cbrt(float x) {
  if (x != x) return std::numeric_limits<float>::quiet_NaN();
  if (x == 0.0f || std::fabs(x) == std::numeric_limits<float>::infinity()) return x;
  const double magnitude = transcendental_detail::Exp2d(
      transcendental_detail::Log2Positive(std::fabs(static_cast<double>(x))) / 3.0);
  return transcendental_detail::ToFloat(x < 0.0f ? -magnitude : magnitude);
}

// √(x² + y²) in binary64 (no overflow or underflow for binary32 arguments); Inf wins over NaN as in C99.
inline float Hypot(float x, float y) {
  const double inf = std::numeric_limits<double>::infinity();
  if (std::fabs(static_cast<double>(x)) == inf || std::fabs(static_cast<double>(y)) == inf) {
    return std::numeric_limits<float>::infinity();
  }
  const double dx = x, dy = y;
  return transcendental_detail::ToFloat(std::sqrt(dx * dx + dy * dy));
}

}  // namespace xs::shaders
