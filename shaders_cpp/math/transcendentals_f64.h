// The project's transcendental functions for binary64 arguments and results, for the code that prepares
// shading inputs in double (sky maps, SH projection, the area-specular and PRT bakes, scene geometry), so
// that those inputs do not depend on the C library either. Owns: Exp2D, ExpD, Log2D, LogD, PowD, SinD, CosD,
// TanD, Atan2D, AtanD, AsinD, AcosD, CbrtD, HypotD. Does not own: the binary32 functions and the algorithms
// themselves (transcendentals.h; these are the same binary64 sequences without the final rounding to
// binary32).
//
// They are not correctly rounded binary64 functions: the polynomials' truncation is below 1e-16 relative and
// the reductions add a few ulp; measured against long-double libm (tests/shaders_cpp/
// transcendentals_f64_test.cpp, which allows 1e-13): below 1e-15 relative for exp2, log2, log, sin, cos, tan,
// atan2, asin, acos and hypot (sin/cos/tan and the inverse trigonometric functions checked with an absolute
// 1e-15 besides, near their zeros); up to 5e-14 for exp and 1.5e-14 for cbrt and pow, from rounding the
// scaled exponent y·log2 x (or x·log2 e) to binary64 before exp2 when it is large. Domains: sin/cos/tan
// accurate for |x| ≤ 2^17 (deterministic beyond); hypot for |x|, |y| ≤ 2^500 (the squares must not overflow);
// the rest over all finite binary64 arguments whose results are normal numbers (exp2 saturates to 0 and +Inf
// as the binary32 version; results below 2^-1022 come from the two-step scaling, deterministic but not
// accurate). Special values as the binary32 functions (C99 Annex F; pow of a negative base is NaN), except
// that NaN results keep whatever NaN the operations produce (no canonical NaN: binary64 results feed further
// arithmetic, not output bytes).
#pragma once

#include <cmath>
#include <limits>

#include "shaders_cpp/math/transcendentals.h"

namespace xs::shaders {

inline double Exp2D(double x) { return transcendental_detail::Exp2d(x); }
inline double ExpD(double x) { return transcendental_detail::Exp2d(x * transcendental_detail::kLog2E); }
inline double Log2D(double x) { return transcendental_detail::Log2d(x); }
inline double LogD(double x) { return transcendental_detail::Log2d(x) * transcendental_detail::kLn2; }

inline double PowD(double x, double y) {
  if (y == 0.0 || x == 1.0) return 1.0;
  if (x != x || y != y || x < 0.0) return std::numeric_limits<double>::quiet_NaN();
  return transcendental_detail::Exp2d(y * transcendental_detail::Log2d(x));
}

inline double SinD(double x) {
  double s, c;
  transcendental_detail::SinCosd(x, s, c);
  return s;
}
inline double CosD(double x) {
  double s, c;
  transcendental_detail::SinCosd(x, s, c);
  return c;
}
inline double TanD(double x) {
  double s, c;
  transcendental_detail::SinCosd(x, s, c);
  return s / c;
}
inline double Atan2D(double y, double x) { return transcendental_detail::Atan2d(y, x); }
inline double AtanD(double x) { return transcendental_detail::Atan2d(x, 1.0); }

inline double AsinD(double x) {
  if (!(std::fabs(x) <= 1.0)) return std::numeric_limits<double>::quiet_NaN();
  return transcendental_detail::Atan2d(x, std::sqrt((1.0 - x) * (1.0 + x)));
}
inline double AcosD(double x) {
  if (!(std::fabs(x) <= 1.0)) return std::numeric_limits<double>::quiet_NaN();
  return transcendental_detail::Atan2d(std::sqrt((1.0 - x) * (1.0 + x)), x);
}

inline double CbrtD(double x) {
  if (x != x || x == 0.0 || std::fabs(x) == std::numeric_limits<double>::infinity()) return x;
  const double magnitude =
      transcendental_detail::Exp2d(transcendental_detail::Log2Positive(std::fabs(x)) / 3.0);
  return x < 0.0 ? -magnitude : magnitude;
}

inline double HypotD(double x, double y) {
  const double inf = std::numeric_limits<double>::infinity();
  if (std::fabs(x) == inf || std::fabs(y) == inf) return inf;
  return std::sqrt(x * x + y * y);
}

}  // namespace xs::shaders
