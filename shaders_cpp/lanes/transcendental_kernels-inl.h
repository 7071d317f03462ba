// The binary64 kernels of the lane transcendentals: the same Cody–Waite reductions and Horner polynomials as
// shaders_cpp/math/transcendentals.h (transcendental_detail), operation for operation, on one Highway vector
// of doubles. Branches of the scalar code become both sides computed and an exact select, so every lane sees
// exactly the scalar sequence of correctly rounded operations and gets the scalar bits. Owns: the kernels.
// Does not own: the binary32 entry points (transcendentals-inl.h), the constants (taken from the scalar
// header so that the two cannot drift).
//
// Every kernel takes binary64 values widened from binary32, so they are never binary64-subnormal; the scalar
// Log2Positive's subnormal branch is therefore not needed here.
#if defined(XS_SHADERS_LANES_TRANSCENDENTAL_KERNELS_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef XS_SHADERS_LANES_TRANSCENDENTAL_KERNELS_INL_H_
#undef XS_SHADERS_LANES_TRANSCENDENTAL_KERNELS_INL_H_
#else
#define XS_SHADERS_LANES_TRANSCENDENTAL_KERNELS_INL_H_
#endif

#include <cstdint>
#include <limits>

#include "hwy/highway.h"
#include "shaders_cpp/lanes/double_lanes-inl.h"
#include "shaders_cpp/math/transcendentals.h"

HWY_BEFORE_NAMESPACE();
namespace xs::shaders::lanes::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;
namespace kernel {
namespace td = ::xs::shaders::transcendental_detail;

HWY_INLINE VD C(double x) { return hn::Set(DD(), x); }
HWY_INLINE VD Horner(VD p, VD x, double c) { return hn::Add(hn::Mul(p, x), C(c)); }

HWY_INLINE VD ExpSmall(VD u) {
  VD p = C(1.0 / 6227020800.0);
  p = Horner(p, u, 1.0 / 479001600.0);
  p = Horner(p, u, 1.0 / 39916800.0);
  p = Horner(p, u, 1.0 / 3628800.0);
  p = Horner(p, u, 1.0 / 362880.0);
  p = Horner(p, u, 1.0 / 40320.0);
  p = Horner(p, u, 1.0 / 5040.0);
  p = Horner(p, u, 1.0 / 720.0);
  p = Horner(p, u, 1.0 / 120.0);
  p = Horner(p, u, 1.0 / 24.0);
  p = Horner(p, u, 1.0 / 6.0);
  p = Horner(p, u, 0.5);
  p = Horner(p, u, 1.0);
  return Horner(p, u, 1.0);
}

// 2^k for integral k in [−1022, 1023]: k + 1023 lands in the low significand bits of 2^52 + (k + 1023)
// (exact), and shifted into the exponent field it is the scalar TwoToThe's bit pattern.
HWY_INLINE VD TwoToThe(VD k) {
  const hn::RebindToUnsigned<DD> du;
  const VD magic = C(0x1p52);
  const auto biased = hn::Sub(hn::BitCast(du, hn::Add(hn::Add(k, C(1023.0)), magic)), hn::BitCast(du, magic));
  return hn::BitCast(DD(), hn::ShiftLeft<52>(biased));
}

HWY_INLINE VD Exp2d(VD t) {
  const auto nan = hn::IsNaN(t);
  VD c = hn::IfThenElse(hn::Gt(t, C(1100.0)), C(1100.0), t);
  c = hn::IfThenElse(hn::Lt(c, C(-1100.0)), C(-1100.0), c);
  const VD k = hn::Floor(hn::Add(c, C(0.5)));
  const VD f = hn::Sub(c, k);
  const VD k1 = hn::Trunc(hn::Mul(k, C(0.5)));  // the scalar ki / 2 (truncating)
  const VD k2 = hn::Sub(k, k1);
  const VD r = hn::Mul(hn::Mul(ExpSmall(hn::Mul(f, C(td::kLn2))), TwoToThe(k1)), TwoToThe(k2));
  return hn::IfThenElse(nan, t, r);
}

// log2 of a finite, positive, binary64-normal x.
HWY_INLINE VD Log2Positive(VD x) {
  const hn::RebindToUnsigned<DD> du;
  const auto bits = hn::BitCast(du, x);
  const VD magic = C(0x1p52);
  const auto exponent_field = hn::And(hn::ShiftRight<52>(bits), hn::Set(du, 0x7FFull));
  VD e =
      hn::Sub(hn::Sub(hn::BitCast(DD(), hn::Or(exponent_field, hn::BitCast(du, magic))), magic), C(1023.0));
  VD m = hn::BitCast(
      DD(), hn::Or(hn::And(bits, hn::Set(du, 0x000FFFFFFFFFFFFFull)), hn::Set(du, 0x3FF0000000000000ull)));
  const auto big = hn::Gt(m, C(td::kSqrt2));
  m = hn::IfThenElse(big, hn::Mul(m, C(0.5)), m);
  e = hn::IfThenElse(big, hn::Add(e, C(1.0)), e);
  const VD s = hn::Div(hn::Sub(m, C(1.0)), hn::Add(m, C(1.0)));
  const VD s2 = hn::Mul(s, s);
  VD p = C(1.0 / 19.0);
  p = Horner(p, s2, 1.0 / 17.0);
  p = Horner(p, s2, 1.0 / 15.0);
  p = Horner(p, s2, 1.0 / 13.0);
  p = Horner(p, s2, 1.0 / 11.0);
  p = Horner(p, s2, 1.0 / 9.0);
  p = Horner(p, s2, 1.0 / 7.0);
  p = Horner(p, s2, 1.0 / 5.0);
  p = Horner(p, s2, 1.0 / 3.0);
  p = Horner(p, s2, 1.0);
  const VD ln_m = hn::Mul(hn::Mul(C(2.0), s), p);
  return hn::Add(e, hn::Mul(ln_m, C(td::kLog2E)));
}

HWY_INLINE VD Log2d(VD x) {
  const VD inf = C(std::numeric_limits<double>::infinity());
  VD r = Log2Positive(x);
  r = hn::IfThenElse(hn::Eq(x, inf), x, r);
  r = hn::IfThenElse(hn::Eq(x, C(0.0)), hn::Neg(inf), r);
  return hn::IfThenElse(hn::Or(hn::IsNaN(x), hn::Lt(x, C(0.0))), C(std::numeric_limits<double>::quiet_NaN()),
                        r);
}

HWY_INLINE VD SinSmall(VD r) {
  const VD r2 = hn::Mul(r, r);
  VD p = C(-1.0 / 355687428096000.0);
  p = Horner(p, r2, 1.0 / 1307674368000.0);
  p = Horner(p, r2, -1.0 / 6227020800.0);
  p = Horner(p, r2, 1.0 / 39916800.0);
  p = Horner(p, r2, -1.0 / 362880.0);
  p = Horner(p, r2, 1.0 / 5040.0);
  p = Horner(p, r2, -1.0 / 120.0);
  p = Horner(p, r2, 1.0 / 6.0);
  return hn::Sub(r, hn::Mul(hn::Mul(r, r2), p));
}
HWY_INLINE VD CosSmall(VD r) {
  const VD r2 = hn::Mul(r, r);
  VD p = C(1.0 / 6402373705728000.0);
  p = Horner(p, r2, -1.0 / 20922789888000.0);
  p = Horner(p, r2, 1.0 / 87178291200.0);
  p = Horner(p, r2, -1.0 / 479001600.0);
  p = Horner(p, r2, 1.0 / 3628800.0);
  p = Horner(p, r2, -1.0 / 40320.0);
  p = Horner(p, r2, 1.0 / 720.0);
  p = Horner(p, r2, -1.0 / 24.0);
  p = Horner(p, r2, 0.5);
  return hn::Sub(C(1.0), hn::Mul(r2, p));
}

HWY_INLINE void SinCosd(VD x, VD& sin_out, VD& cos_out) {
  const VD inf = C(std::numeric_limits<double>::infinity());
  const VD nan = C(std::numeric_limits<double>::quiet_NaN());
  const auto special = hn::Or(hn::IsNaN(x), hn::Eq(hn::Abs(x), inf));
  const auto zero = hn::Eq(x, C(0.0));
  const VD xr = hn::IfThenElse(hn::Gt(hn::Abs(x), C(0x1p+50)), C(0.0), x);
  const VD k = hn::Floor(hn::Add(hn::Mul(xr, C(td::kTwoOverPi)), C(0.5)));
  const VD r = hn::Sub(hn::Sub(hn::Sub(xr, hn::Mul(k, C(td::kHalfPiPart1))), hn::Mul(k, C(td::kHalfPiPart2))),
                       hn::Mul(k, C(td::kHalfPiPart3)));
  const VD quadrant = hn::Sub(k, hn::Mul(C(4.0), hn::Floor(hn::Mul(k, C(0.25)))));  // k mod 4, exact
  const VD s = SinSmall(r), c = CosSmall(r);
  const auto q1 = hn::Eq(quadrant, C(1.0)), q2 = hn::Eq(quadrant, C(2.0)), q3 = hn::Eq(quadrant, C(3.0));
  VD so = hn::IfThenElse(q1, c, s), co = hn::IfThenElse(q1, hn::Neg(s), c);
  so = hn::IfThenElse(q2, hn::Neg(s), so), co = hn::IfThenElse(q2, hn::Neg(c), co);
  so = hn::IfThenElse(q3, hn::Neg(c), so), co = hn::IfThenElse(q3, s, co);
  so = hn::IfThenElse(zero, x, so), co = hn::IfThenElse(zero, C(1.0), co);
  sin_out = hn::IfThenElse(special, nan, so);
  cos_out = hn::IfThenElse(special, nan, co);
}

HWY_INLINE VD AtanSmall(VD z) {
  const VD z2 = hn::Mul(z, z);
  VD p = C(0.0);
  for (int n = 19; n >= 0; --n) {
    const double term = 1.0 / static_cast<double>(2 * n + 1);
    p = Horner(p, z2, (n % 2 == 0) ? term : -term);
  }
  return hn::Mul(z, p);
}

HWY_INLINE VD AtanUnit(VD a) {
  const auto big = hn::Gt(a, C(td::kTanPiOver8));
  const VD p = AtanSmall(hn::IfThenElse(big, hn::Div(hn::Sub(a, C(1.0)), hn::Add(a, C(1.0))), a));
  return hn::IfThenElse(big, hn::Add(C(td::kQuarterPi), p), p);
}

HWY_INLINE auto SignBit(VD x) {
  const hn::RebindToUnsigned<DD> du;
  return hn::RebindMask(DD(), hn::TestBit(hn::BitCast(du, x), hn::Set(du, 0x8000000000000000ull)));
}

HWY_INLINE VD Atan2d(VD y, VD x) {
  const VD inf = C(std::numeric_limits<double>::infinity());
  const VD ax = hn::Abs(x), ay = hn::Abs(y);
  const auto le = hn::Le(ay, ax);
  const VD u = AtanUnit(hn::IfThenElse(le, hn::Div(ay, ax), hn::Div(ax, ay)));
  VD angle = hn::IfThenElse(le, u, hn::Sub(C(td::kHalfPi), u));
  // The scalar if-else chain, applied from its last case to its first so that the first match wins.
  angle = hn::IfThenElse(hn::Or(hn::Eq(ax, C(0.0)), hn::Eq(ay, inf)), C(td::kHalfPi), angle);
  angle = hn::IfThenElse(hn::Or(hn::Eq(ay, C(0.0)), hn::Eq(ax, inf)), C(0.0), angle);
  angle = hn::IfThenElse(hn::And(hn::Eq(ax, inf), hn::Eq(ay, inf)), C(td::kQuarterPi), angle);
  angle = hn::IfThenElse(SignBit(x), hn::Sub(C(td::kPi), angle), angle);
  angle = hn::IfThenElse(SignBit(y), hn::Neg(angle), angle);
  return hn::IfThenElse(hn::Or(hn::IsNaN(x), hn::IsNaN(y)), C(std::numeric_limits<double>::quiet_NaN()),
                        angle);
}

}  // namespace kernel
}  // namespace xs::shaders::lanes::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // per-target include guard
