// Three-component vectors of 16 binary32 lanes (x, y, z as LaneF) with glm's operation order, for the
// shaders on lanes. Owns: LaneV3 and its exact operations. Does not own the lane types (float_lanes-inl.h,
// mask_lanes-inl.h).
//
// Each operation is glm's, written the same way (glm without SIMD intrinsics, the project's build): dot is
// (x·x' + y·y') + z·z', normalize is a · (1/sqrt(dot(a, a))), a vector over a scalar divides each component,
// min/max are glm's (y < x ? y : x, x < y ? y : x). So each lane's result has the scalar glm expression's
// bits.
//
// Highway "-inl" header (see float_lanes-inl.h).
#if defined(XS_SHADERS_LANES_VEC3_LANES_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef XS_SHADERS_LANES_VEC3_LANES_INL_H_
#undef XS_SHADERS_LANES_VEC3_LANES_INL_H_
#else
#define XS_SHADERS_LANES_VEC3_LANES_INL_H_
#endif

#include <glm/glm.hpp>

#include "hwy/highway.h"
#include "shaders_cpp/lanes/float_lanes-inl.h"
#include "shaders_cpp/lanes/lane_count.h"
#include "shaders_cpp/lanes/mask_lanes-inl.h"

HWY_BEFORE_NAMESPACE();
namespace xs::shaders::lanes::HWY_NAMESPACE {

struct LaneV3 {
  LaneF x, y, z;
};

HWY_INLINE LaneV3 Load3(const float (*p)[kLanes]) { return {LoadF(p[0]), LoadF(p[1]), LoadF(p[2])}; }
HWY_INLINE LaneV3 Splat3(const glm::vec3& a) { return {SplatF(a.x), SplatF(a.y), SplatF(a.z)}; }
HWY_INLINE LaneV3 operator+(const LaneV3& a, const LaneV3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
HWY_INLINE LaneV3 operator-(const LaneV3& a, const LaneV3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
HWY_INLINE LaneV3 operator*(const LaneV3& a, const LaneV3& b) { return {a.x * b.x, a.y * b.y, a.z * b.z}; }
HWY_INLINE LaneV3 operator*(const LaneV3& a, const LaneF& s) { return {a.x * s, a.y * s, a.z * s}; }
HWY_INLINE LaneV3 operator*(const LaneF& s, const LaneV3& a) { return {s * a.x, s * a.y, s * a.z}; }
HWY_INLINE LaneV3 operator/(const LaneV3& a, const LaneF& s) { return {a.x / s, a.y / s, a.z / s}; }
HWY_INLINE LaneV3 Select3(const LaneM& m, const LaneV3& a, const LaneV3& b) {
  return {Select(m, a.x, b.x), Select(m, a.y, b.y), Select(m, a.z, b.z)};
}
HWY_INLINE LaneV3 Max3(const LaneV3& a, const LaneF& b) { return {Max(a.x, b), Max(a.y, b), Max(a.z, b)}; }
HWY_INLINE LaneV3 Min3(const LaneV3& a, const LaneF& b) { return {Min(a.x, b), Min(a.y, b), Min(a.z, b)}; }
// glm::dot: (x·x' + y·y') + z·z'.
HWY_INLINE LaneF Dot(const LaneV3& a, const LaneV3& b) { return (a.x * b.x + a.y * b.y) + a.z * b.z; }
// glm::normalize: a · (1/sqrt(dot(a, a))).
HWY_INLINE LaneV3 Normalize(const LaneV3& a) { return a * (SplatF(1.0f) / Sqrt(Dot(a, a))); }
// material.cpp's SafeNormalize.
HWY_INLINE LaneV3 SafeNormalize(const LaneV3& a, const LaneV3& fallback) {
  return Select3(Dot(a, a) > SplatF(0.0f), Normalize(a), fallback);
}
HWY_INLINE void Store3(const LaneV3& a, float (*p)[kLanes]) {
  StoreF(a.x, p[0]), StoreF(a.y, p[1]), StoreF(a.z, p[2]);
}

HWY_INLINE LaneV3 Neg3(const LaneV3& a) { return {-a.x, -a.y, -a.z}; }
// glm::cross.
HWY_INLINE LaneV3 Cross(const LaneV3& a, const LaneV3& b) {
  return {a.y * b.z - b.y * a.z, a.z * b.x - b.z * a.x, a.x * b.y - b.x * a.y};
}

}  // namespace xs::shaders::lanes::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // per-target include guard
