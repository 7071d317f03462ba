// 16 int32 lanes matching LaneF (float_lanes-inl.h): texel addresses, packed colour words, bit patterns of
// floats. Owns: LaneI, wrap-around integer arithmetic, bit operations, shifts, the exact conversions between
// int and float lanes. Does not own: the float operations.
//
// Conversions: ToFloat rounds to nearest even (exact below 2^24 in magnitude), TruncToInt truncates toward
// zero and is defined only for |x| < 2^31 (NaN and out-of-range lanes differ between targets — the callers
// clamp first); BitsOf / FromBits reinterpret bits.
#if defined(XS_SHADERS_LANES_INT_LANES_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef XS_SHADERS_LANES_INT_LANES_INL_H_
#undef XS_SHADERS_LANES_INT_LANES_INL_H_
#else
#define XS_SHADERS_LANES_INT_LANES_INL_H_
#endif

#include <cstdint>

#include "hwy/highway.h"
#include "shaders_cpp/lanes/float_lanes-inl.h"

HWY_BEFORE_NAMESPACE();
namespace xs::shaders::lanes::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

using DI = hn::RebindToSigned<DF>;

struct LaneI {
  hn::Vec<DI> v[kFloatVecs];
};

template <class Op>
HWY_INLINE LaneI ZipI(const LaneI& a, const LaneI& b, const Op& op) {
  LaneI r;
  for (size_t i = 0; i < kFloatVecs; ++i) r.v[i] = op(a.v[i], b.v[i]);
  return r;
}

HWY_INLINE LaneI SplatI(int32_t x) {
  LaneI r;
  for (auto& v : r.v) v = hn::Set(DI(), x);
  return r;
}
HWY_INLINE LaneI LoadI(const int32_t* HWY_RESTRICT p) {
  LaneI r;
  for (size_t i = 0; i < kFloatVecs; ++i) r.v[i] = hn::LoadU(DI(), p + i * kFloatsPerVec);
  return r;
}
HWY_INLINE void StoreI(const LaneI& a, int32_t* HWY_RESTRICT p) {
  for (size_t i = 0; i < kFloatVecs; ++i) hn::StoreU(a.v[i], DI(), p + i * kFloatsPerVec);
}

HWY_INLINE LaneI operator+(const LaneI& a, const LaneI& b) {
  return ZipI(a, b, [](auto x, auto y) { return hn::Add(x, y); });
}
HWY_INLINE LaneI operator-(const LaneI& a, const LaneI& b) {
  return ZipI(a, b, [](auto x, auto y) { return hn::Sub(x, y); });
}
HWY_INLINE LaneI operator&(const LaneI& a, const LaneI& b) {
  return ZipI(a, b, [](auto x, auto y) { return hn::And(x, y); });
}
HWY_INLINE LaneI operator|(const LaneI& a, const LaneI& b) {
  return ZipI(a, b, [](auto x, auto y) { return hn::Or(x, y); });
}
HWY_INLINE LaneI operator^(const LaneI& a, const LaneI& b) {
  return ZipI(a, b, [](auto x, auto y) { return hn::Xor(x, y); });
}
template <int kBits>
HWY_INLINE LaneI ShiftLeft(const LaneI& a) {
  LaneI r;
  for (size_t i = 0; i < kFloatVecs; ++i) r.v[i] = hn::ShiftLeft<kBits>(a.v[i]);
  return r;
}
// Logical (zero-filling) right shift of the 32-bit pattern.
template <int kBits>
HWY_INLINE LaneI ShiftRightLogical(const LaneI& a) {
  const hn::RebindToUnsigned<DI> du;
  LaneI r;
  for (size_t i = 0; i < kFloatVecs; ++i)
    r.v[i] = hn::BitCast(DI(), hn::ShiftRight<kBits>(hn::BitCast(du, a.v[i])));
  return r;
}

HWY_INLINE LaneF ToFloat(const LaneI& a) {
  LaneF r;
  for (size_t i = 0; i < kFloatVecs; ++i) r.v[i] = hn::ConvertTo(DF(), a.v[i]);
  return r;
}
HWY_INLINE LaneI TruncToInt(const LaneF& a) {
  LaneI r;
  for (size_t i = 0; i < kFloatVecs; ++i) r.v[i] = hn::ConvertTo(DI(), a.v[i]);
  return r;
}
HWY_INLINE LaneI BitsOf(const LaneF& a) {
  LaneI r;
  for (size_t i = 0; i < kFloatVecs; ++i) r.v[i] = hn::BitCast(DI(), a.v[i]);
  return r;
}
HWY_INLINE LaneF FromBits(const LaneI& a) {
  LaneF r;
  for (size_t i = 0; i < kFloatVecs; ++i) r.v[i] = hn::BitCast(DF(), a.v[i]);
  return r;
}

}  // namespace xs::shaders::lanes::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // per-target include guard
