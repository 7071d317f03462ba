// The project's transcendentals on 16 binary32 lanes: Exp2, Exp, Log2, Log, Pow, Sin, Cos, Tan, Atan2, Atan,
// Asin, Acos, Cbrt, Hypot with exactly the bits of the scalar functions of shaders_cpp/math/transcendentals.h
// for every input (NaN, ±Inf, −0, denormals included; every NaN result is the canonical quiet NaN) on every
// Highway target: each widens to binary64 lanes, runs the scalar algorithm's operations
// (transcendental_kernels-inl.h) and rounds once to binary32. Their accuracy is therefore the scalar
// functions' (0 ulp from long-double libm rounded, measured; ≤ 1 ulp guaranteed). Tested bit for bit against
// the scalar functions on every compiled target in tests/shaders_cpp/lanes/lanes_test.cpp. Owns: the binary32
// lane entry points. Does not own: the kernels.
#if defined(XS_SHADERS_LANES_TRANSCENDENTALS_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef XS_SHADERS_LANES_TRANSCENDENTALS_INL_H_
#undef XS_SHADERS_LANES_TRANSCENDENTALS_INL_H_
#else
#define XS_SHADERS_LANES_TRANSCENDENTALS_INL_H_
#endif

#include <limits>

#include "hwy/highway.h"
#include "shaders_cpp/lanes/double_lanes-inl.h"
#include "shaders_cpp/lanes/float_lanes-inl.h"
#include "shaders_cpp/lanes/mask_lanes-inl.h"
#include "shaders_cpp/lanes/transcendental_kernels-inl.h"

HWY_BEFORE_NAMESPACE();
namespace xs::shaders::lanes::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

namespace kernel {
// Every NaN result is the canonical quiet NaN, as the scalar ToFloat makes it.
HWY_INLINE LaneF CanonicalNaN(const LaneF& r) {
  return Select(IsNaN(r), SplatF(std::numeric_limits<float>::quiet_NaN()), r);
}
template <class Op>
HWY_INLINE LaneF Unary(const LaneF& x, const Op& op) {
  LaneD d = Widen(x);
  for (auto& v : d.v) v = op(v);
  return CanonicalNaN(Narrow(d));
}
template <class Op>
HWY_INLINE LaneF Binary(const LaneF& a, const LaneF& b, const Op& op) {
  LaneD da = Widen(a);
  const LaneD db = Widen(b);
  for (size_t i = 0; i < kDoubleVecs; ++i) da.v[i] = op(da.v[i], db.v[i]);
  return CanonicalNaN(Narrow(da));
}
}  // namespace kernel

HWY_INLINE LaneF Exp2(const LaneF& x) {
  return kernel::Unary(x, [](VD v) { return kernel::Exp2d(v); });
}
HWY_INLINE LaneF Exp(const LaneF& x) {
  return kernel::Unary(x, [](VD v) { return kernel::Exp2d(hn::Mul(v, kernel::C(kernel::td::kLog2E))); });
}
HWY_INLINE LaneF Log2(const LaneF& x) {
  return kernel::Unary(x, [](VD v) { return kernel::Log2d(v); });
}
HWY_INLINE LaneF Log(const LaneF& x) {
  return kernel::Unary(x, [](VD v) { return hn::Mul(kernel::Log2d(v), kernel::C(kernel::td::kLn2)); });
}

// The scalar Pow's special cases: 1 where y = ±0 or x = 1, NaN where x or y is NaN or x < 0.
HWY_INLINE LaneF Pow(const LaneF& x, const LaneF& y) {
  const LaneF r =
      kernel::Binary(x, y, [](VD xd, VD yd) { return kernel::Exp2d(hn::Mul(yd, kernel::Log2d(xd))); });
  const LaneM nan = IsNaN(x) || IsNaN(y) || x < SplatF(0.0f);
  const LaneM one = y == SplatF(0.0f) || x == SplatF(1.0f);
  return Select(one, SplatF(1.0f), Select(nan, SplatF(std::numeric_limits<float>::quiet_NaN()), r));
}

HWY_INLINE LaneF Sin(const LaneF& x) {
  return kernel::Unary(x, [](VD v) {
    VD s, c;
    kernel::SinCosd(v, s, c);
    return s;
  });
}
HWY_INLINE LaneF Cos(const LaneF& x) {
  return kernel::Unary(x, [](VD v) {
    VD s, c;
    kernel::SinCosd(v, s, c);
    return c;
  });
}
HWY_INLINE LaneF Tan(const LaneF& x) {
  return kernel::Unary(x, [](VD v) {
    VD s, c;
    kernel::SinCosd(v, s, c);
    return hn::Div(s, c);
  });
}
HWY_INLINE LaneF Atan2(const LaneF& y, const LaneF& x) {
  return kernel::Binary(y, x, [](VD yd, VD xd) { return kernel::Atan2d(yd, xd); });
}
HWY_INLINE LaneF Atan(const LaneF& x) {
  return kernel::Unary(x, [](VD v) { return kernel::Atan2d(v, kernel::C(1.0)); });
}

// asin x = atan2(x, √((1 − x)(1 + x))), acos x = atan2(√((1 − x)(1 + x)), x); NaN where !(|x| ≤ 1).
HWY_INLINE LaneF Asin(const LaneF& x) {
  const LaneF r = kernel::Unary(x, [](VD d) {
    const VD one = kernel::C(1.0);
    return kernel::Atan2d(d, hn::Sqrt(hn::Mul(hn::Sub(one, d), hn::Add(one, d))));
  });
  return Select(Abs(x) <= SplatF(1.0f), r, SplatF(std::numeric_limits<float>::quiet_NaN()));
}
HWY_INLINE LaneF Acos(const LaneF& x) {
  const LaneF r = kernel::Unary(x, [](VD d) {
    const VD one = kernel::C(1.0);
    return kernel::Atan2d(hn::Sqrt(hn::Mul(hn::Sub(one, d), hn::Add(one, d))), d);
  });
  return Select(Abs(x) <= SplatF(1.0f), r, SplatF(std::numeric_limits<float>::quiet_NaN()));
}

// sign(x)·2^(log2|x| / 3); ±0 and ±Inf return themselves, NaN the canonical NaN.
HWY_INLINE LaneF Cbrt(const LaneF& x) {
  const LaneF r = kernel::Unary(x, [](VD d) {
    const VD magnitude = kernel::Exp2d(hn::Div(kernel::Log2Positive(hn::Abs(d)), kernel::C(3.0)));
    return hn::IfThenElse(hn::Lt(d, kernel::C(0.0)), hn::Neg(magnitude), magnitude);
  });
  const LaneM itself = x == SplatF(0.0f) || Abs(x) == SplatF(std::numeric_limits<float>::infinity());
  return Select(IsNaN(x), SplatF(std::numeric_limits<float>::quiet_NaN()), Select(itself, x, r));
}

// √(x² + y²) in binary64; +Inf where either is infinite (even with a NaN).
HWY_INLINE LaneF Hypot(const LaneF& x, const LaneF& y) {
  const LaneF r =
      kernel::Binary(x, y, [](VD a, VD b) { return hn::Sqrt(hn::Add(hn::Mul(a, a), hn::Mul(b, b))); });
  const LaneF inf = SplatF(std::numeric_limits<float>::infinity());
  return Select(Abs(x) == inf || Abs(y) == inf, inf, r);
}

}  // namespace xs::shaders::lanes::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // per-target include guard
