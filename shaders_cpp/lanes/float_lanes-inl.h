// 16 binary32 lanes, one per pixel of raster's 4x4 block (raster/shader.h: lane order, quads), on Google
// Highway vectors of the target being compiled. Owns: the float lane type LaneF and its exact operations.
// Does not own: masks (mask_lanes-inl.h), int lanes (int_lanes-inl.h), the transcendentals
// (transcendentals-inl.h).
//
// Exact on every target: only correctly rounded IEEE binary32 operations (+, −, ×, ÷, sqrt), exact ones
// (negation, abs, floor, comparisons, selection), and no fused multiply-add (Highway's MulAdd is FMA on AVX2
// and AVX-512 and not on SSE4, so it is never used here) and no approximate reciprocal or rsqrt. So a lane's
// result equals the scalar C++ expression written the same way, on every target.
// NaN payloads: where an operation meets two NaNs, which payload propagates is unspecified (the compiler
// may commute the scalar code's operands, and x86 passes on the first); the result is a NaN either way. A
// NaN produced from non-NaN operands is the target's default NaN on every x86 target.
// NaN rule of Min/Max: they are defined as std::min/std::max are — Min(a, b) = b < a ? b : a and
// Max(a, b) = a < b ? b : a — so a NaN in b returns a, a NaN in a returns a, and Min(−0, +0) = −0 (the
// first), identical to the scalar code's std::min/std::max.
//
// Highway "-inl" header: included once per target by foreach_target.h from a file that defines
// HWY_TARGET_INCLUDE; everything lives in xs::shaders::lanes::HWY_NAMESPACE.
#if defined(XS_SHADERS_LANES_FLOAT_LANES_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef XS_SHADERS_LANES_FLOAT_LANES_INL_H_
#undef XS_SHADERS_LANES_FLOAT_LANES_INL_H_
#else
#define XS_SHADERS_LANES_FLOAT_LANES_INL_H_
#endif

#include <cstddef>

#include "hwy/highway.h"
#include "shaders_cpp/lanes/lane_count.h"

HWY_BEFORE_NAMESPACE();
namespace xs::shaders::lanes::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

using DF = hn::ScalableTag<float>;
inline constexpr size_t kFloatsPerVec = HWY_LANES(float);
inline constexpr size_t kFloatVecs = kLanes / kFloatsPerVec;
static_assert(kFloatVecs * kFloatsPerVec == kLanes, "16 lanes must fill whole vectors");

struct LaneF {
  hn::Vec<DF> v[kFloatVecs];
};

// Applies `op` vector by vector (the compiler unrolls these fixed loops).
template <class Op>
HWY_INLINE LaneF MapF(const LaneF& a, const Op& op) {
  LaneF r;
  for (size_t i = 0; i < kFloatVecs; ++i) r.v[i] = op(a.v[i]);
  return r;
}
template <class Op>
HWY_INLINE LaneF ZipF(const LaneF& a, const LaneF& b, const Op& op) {
  LaneF r;
  for (size_t i = 0; i < kFloatVecs; ++i) r.v[i] = op(a.v[i], b.v[i]);
  return r;
}

HWY_INLINE LaneF SplatF(float x) {
  LaneF r;
  for (auto& v : r.v) v = hn::Set(DF(), x);
  return r;
}
// `p` holds kLanes floats (no alignment needed).
HWY_INLINE LaneF LoadF(const float* HWY_RESTRICT p) {
  LaneF r;
  for (size_t i = 0; i < kFloatVecs; ++i) r.v[i] = hn::LoadU(DF(), p + i * kFloatsPerVec);
  return r;
}
HWY_INLINE void StoreF(const LaneF& a, float* HWY_RESTRICT p) {
  for (size_t i = 0; i < kFloatVecs; ++i) hn::StoreU(a.v[i], DF(), p + i * kFloatsPerVec);
}

HWY_INLINE LaneF operator+(const LaneF& a, const LaneF& b) {
  return ZipF(a, b, [](auto x, auto y) { return hn::Add(x, y); });
}
HWY_INLINE LaneF operator-(const LaneF& a, const LaneF& b) {
  return ZipF(a, b, [](auto x, auto y) { return hn::Sub(x, y); });
}
HWY_INLINE LaneF operator*(const LaneF& a, const LaneF& b) {
  return ZipF(a, b, [](auto x, auto y) { return hn::Mul(x, y); });
}
HWY_INLINE LaneF operator/(const LaneF& a, const LaneF& b) {
  return ZipF(a, b, [](auto x, auto y) { return hn::Div(x, y); });
}
HWY_INLINE LaneF operator-(const LaneF& a) {
  return MapF(a, [](auto x) { return hn::Neg(x); });
}
HWY_INLINE LaneF Sqrt(const LaneF& a) {
  return MapF(a, [](auto x) { return hn::Sqrt(x); });
}
HWY_INLINE LaneF Abs(const LaneF& a) {
  return MapF(a, [](auto x) { return hn::Abs(x); });
}
// std::floor, keeping −0 (Highway's emulated Floor on targets without SSE4.1 returns +0 for −0).
HWY_INLINE LaneF Floor(const LaneF& a) {
  return MapF(a, [](auto x) { return hn::IfThenElse(hn::Eq(x, hn::Zero(DF())), x, hn::Floor(x)); });
}
// std::min / std::max semantics (see the NaN rule above).
HWY_INLINE LaneF Min(const LaneF& a, const LaneF& b) {
  return ZipF(a, b, [](auto x, auto y) { return hn::IfThenElse(hn::Lt(y, x), y, x); });
}
HWY_INLINE LaneF Max(const LaneF& a, const LaneF& b) {
  return ZipF(a, b, [](auto x, auto y) { return hn::IfThenElse(hn::Lt(x, y), y, x); });
}
// std::clamp(x, lo, hi) for lo ≤ hi: x < lo ? lo : (hi < x ? hi : x).
HWY_INLINE LaneF Clamp(const LaneF& x, const LaneF& lo, const LaneF& hi) {
  LaneF r;
  for (size_t i = 0; i < kFloatVecs; ++i) {
    r.v[i] = hn::IfThenElse(hn::Lt(x.v[i], lo.v[i]), lo.v[i],
                            hn::IfThenElse(hn::Lt(hi.v[i], x.v[i]), hi.v[i], x.v[i]));
  }
  return r;
}

}  // namespace xs::shaders::lanes::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // per-target include guard
