// The binary64 lanes the lane transcendentals compute in (transcendentals-inl.h), as the scalar ones compute
// in binary64 (shaders_cpp/math/transcendentals.h). Owns: LaneD (16 doubles), the exact widening of LaneF to
// it and the rounding back to binary32 (round to nearest even, IEEE, overflow to ±Inf, NaN stays NaN — the
// same as static_cast<float>). Does not own: any function evaluated on them.
#if defined(XS_SHADERS_LANES_DOUBLE_LANES_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef XS_SHADERS_LANES_DOUBLE_LANES_INL_H_
#undef XS_SHADERS_LANES_DOUBLE_LANES_INL_H_
#else
#define XS_SHADERS_LANES_DOUBLE_LANES_INL_H_
#endif

#include <cstddef>

#include "hwy/highway.h"
#include "shaders_cpp/lanes/float_lanes-inl.h"

HWY_BEFORE_NAMESPACE();
namespace xs::shaders::lanes::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

using DD = hn::ScalableTag<double>;
using VD = hn::Vec<DD>;
inline constexpr size_t kDoublesPerVec = HWY_LANES(double);
inline constexpr size_t kDoubleVecs = kLanes / kDoublesPerVec;
static_assert(kDoubleVecs * kDoublesPerVec == kLanes, "16 lanes must fill whole vectors");

struct LaneD {
  VD v[kDoubleVecs];
};

HWY_INLINE LaneD Widen(const LaneF& a) {
  HWY_ALIGN float f[kLanes];
  StoreF(a, f);
  const hn::Rebind<float, DD> dh;
  LaneD r;
  for (size_t i = 0; i < kDoubleVecs; ++i)
    r.v[i] = hn::PromoteTo(DD(), hn::LoadU(dh, f + i * kDoublesPerVec));
  return r;
}

HWY_INLINE LaneF Narrow(const LaneD& a) {
  HWY_ALIGN float f[kLanes];
#if HWY_TARGET == HWY_EMU128 || HWY_TARGET == HWY_SCALAR
  // Highway's emulated DemoteTo saturates ±Inf to ±FLT_MAX; the language's conversion is the IEEE one.
  HWY_ALIGN double d[kLanes];
  for (size_t i = 0; i < kDoubleVecs; ++i) hn::StoreU(a.v[i], DD(), d + i * kDoublesPerVec);
  for (size_t l = 0; l < kLanes; ++l) f[l] = static_cast<float>(d[l]);
#else
  const hn::Rebind<float, DD> dh;
  for (size_t i = 0; i < kDoubleVecs; ++i) hn::StoreU(hn::DemoteTo(dh, a.v[i]), dh, f + i * kDoublesPerVec);
#endif
  return LoadF(f);
}

}  // namespace xs::shaders::lanes::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // per-target include guard
