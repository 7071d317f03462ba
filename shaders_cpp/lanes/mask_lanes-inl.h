// 16 lane masks matching LaneF (float_lanes-inl.h): the results of lane comparisons and the selection between
// two lane values. Owns: LaneM, the comparisons, And/Or/AndNot/Not, Select, the conversion to raster's 16-bit
// lane mask. Does not own: the values compared.
//
// Comparisons follow IEEE and C++ (ordered: any NaN operand makes Lt/Le/Gt/Ge/Eq false). Selection is exact.
#if defined(XS_SHADERS_LANES_MASK_LANES_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef XS_SHADERS_LANES_MASK_LANES_INL_H_
#undef XS_SHADERS_LANES_MASK_LANES_INL_H_
#else
#define XS_SHADERS_LANES_MASK_LANES_INL_H_
#endif

#include <cstdint>

#include "hwy/highway.h"
#include "shaders_cpp/lanes/float_lanes-inl.h"

HWY_BEFORE_NAMESPACE();
namespace xs::shaders::lanes::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

struct LaneM {
  hn::Mask<DF> m[kFloatVecs];
};

template <class Op>
HWY_INLINE LaneM CompareF(const LaneF& a, const LaneF& b, const Op& op) {
  LaneM r;
  for (size_t i = 0; i < kFloatVecs; ++i) r.m[i] = op(a.v[i], b.v[i]);
  return r;
}
HWY_INLINE LaneM operator<(const LaneF& a, const LaneF& b) {
  return CompareF(a, b, [](auto x, auto y) { return hn::Lt(x, y); });
}
HWY_INLINE LaneM operator<=(const LaneF& a, const LaneF& b) {
  return CompareF(a, b, [](auto x, auto y) { return hn::Le(x, y); });
}
HWY_INLINE LaneM operator>(const LaneF& a, const LaneF& b) {
  return CompareF(a, b, [](auto x, auto y) { return hn::Gt(x, y); });
}
HWY_INLINE LaneM operator>=(const LaneF& a, const LaneF& b) {
  return CompareF(a, b, [](auto x, auto y) { return hn::Ge(x, y); });
}
HWY_INLINE LaneM operator==(const LaneF& a, const LaneF& b) {
  return CompareF(a, b, [](auto x, auto y) { return hn::Eq(x, y); });
}
HWY_INLINE LaneM IsNaN(const LaneF& a) {
  LaneM r;
  for (size_t i = 0; i < kFloatVecs; ++i) r.m[i] = hn::IsNaN(a.v[i]);
  return r;
}

HWY_INLINE LaneM operator&&(const LaneM& a, const LaneM& b) {
  LaneM r;
  for (size_t i = 0; i < kFloatVecs; ++i) r.m[i] = hn::And(a.m[i], b.m[i]);
  return r;
}
HWY_INLINE LaneM operator||(const LaneM& a, const LaneM& b) {
  LaneM r;
  for (size_t i = 0; i < kFloatVecs; ++i) r.m[i] = hn::Or(a.m[i], b.m[i]);
  return r;
}
HWY_INLINE LaneM operator!(const LaneM& a) {
  LaneM r;
  for (size_t i = 0; i < kFloatVecs; ++i) r.m[i] = hn::Not(a.m[i]);
  return r;
}

// mask ? yes : no, lane by lane.
HWY_INLINE LaneF Select(const LaneM& mask, const LaneF& yes, const LaneF& no) {
  LaneF r;
  for (size_t i = 0; i < kFloatVecs; ++i) r.v[i] = hn::IfThenElse(mask.m[i], yes.v[i], no.v[i]);
  return r;
}

// Bit `lane` set where the mask is true (raster's live_mask / discard_mask layout).
HWY_INLINE uint32_t ToBits(const LaneM& mask) {
  uint32_t bits = 0;
  for (size_t i = 0; i < kFloatVecs; ++i) {
    uint8_t packed[8] = {};
    hn::StoreMaskBits(DF(), mask.m[i], packed);
    uint32_t word = 0;
    for (size_t b = 0; b < (kFloatsPerVec + 7) / 8; ++b) word |= static_cast<uint32_t>(packed[b]) << (8 * b);
    if (kFloatsPerVec < 32) word &= (1u << kFloatsPerVec) - 1u;
    bits |= word << (i * kFloatsPerVec);
  }
  return bits;
}

}  // namespace xs::shaders::lanes::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // per-target include guard
