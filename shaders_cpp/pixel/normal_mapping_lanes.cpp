#include "shaders_cpp/pixel/normal_mapping_lanes.h"

#include <limits>

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "shaders_cpp/pixel/normal_mapping_lanes.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
#include "hwy/highway.h"
#include "shaders_cpp/lanes/float_lanes-inl.h"
#include "shaders_cpp/lanes/mask_lanes-inl.h"
#include "shaders_cpp/lanes/vec3_lanes-inl.h"

HWY_BEFORE_NAMESPACE();
namespace xs::shaders::lanes::HWY_NAMESPACE {
namespace normal_mapping {

// std::isfinite: |x| < ∞ (false for NaN).
HWY_INLINE LaneM IsFinite(const LaneF& x) { return Abs(x) < SplatF(std::numeric_limits<float>::infinity()); }

}  // namespace normal_mapping

void EncodeShadingNormalsBlock(const shaders::NormalMapBlock& b, bool normal_map, float normal_scale,
                               bool flip, float encoded[3][raster::kBlockLanes]) {
  using normal_mapping::IsFinite;
  const LaneF zero = SplatF(0.0f), one = SplatF(1.0f);
  const LaneV3 z_axis{zero, zero, one};
  const LaneV3 vn = Load3(b.vertex_normal);
  LaneV3 normal = flip ? Neg3(vn) : vn;
  if (normal_map) {
    // DecodeNormalTexel: normalize((2t − 1)·(scale, scale, 1)), (0, 0, 1) if zero.
    const LaneV3 raw = Load3(b.texel) * SplatF(2.0f) - LaneV3{one, one, one};
    const LaneV3 nt0 = raw * LaneV3{SplatF(normal_scale), SplatF(normal_scale), one};
    const LaneV3 nt = Select3(Dot(nt0, nt0) > zero, Normalize(nt0), z_axis);
    // QuadDerivedTangent(dp_dx, dp_dy, duv_dx, duv_dy, vn).
    const LaneV3 dpx = Load3(b.dp_dx), dpy = Load3(b.dp_dy);
    const LaneF dux = LoadF(b.duv_dx[0]), dvx = LoadF(b.duv_dx[1]);
    const LaneF duy = LoadF(b.duv_dy[0]), dvy = LoadF(b.duv_dy[1]);
    const LaneF det = dux * dvy - duy * dvx;
    const LaneV3 t = (dpx * dvy - dpy * dvx) / det;
    const LaneV3 bv = (dpy * dux - dpx * duy) / det;
    const LaneF t2 = Dot(t, t);
    const LaneM derived =
        !(det == zero) && IsFinite(det) && t2 > zero && IsFinite(t2) && IsFinite(Dot(bv, bv));
    const LaneF w_derived = Select(Dot(Cross(vn, t), Neg3(bv)) >= zero, one, -one);
    // The TANGENT varying when its w is not 0.
    const LaneF w_in = LoadF(b.tangent[3]);
    const LaneM given = !(w_in == zero);
    const LaneV3 tangent = Select3(given, Load3(b.tangent), t);
    const LaneF w = Select(given, w_in, w_derived);
    // PerturbNormal(vn, (tangent, w), nt).
    const LaneV3 n = Normalize(vn);
    const LaneV3 t_ortho = tangent - n * Dot(n, tangent);
    const LaneF len2 = Dot(t_ortho, t_ortho);
    const LaneM frame = len2 > SplatF(1e-12f) * Max(Dot(tangent, tangent), SplatF(1e-30f)) && IsFinite(len2);
    const LaneV3 tn = Normalize(t_ortho);
    const LaneV3 bn = Select(w < zero, -one, one) * Cross(n, tn);
    const LaneV3 p = (tn * nt.x + bn * nt.y) + n * nt.z;
    const LaneV3 perturbed = Select3(Dot(p, p) > zero, Normalize(p), n);
    const LaneV3 mapped = Select3(Dot(vn, vn) > zero, Select3(frame, perturbed, n), z_axis);
    normal = Select3(given || derived, flip ? Neg3(mapped) : mapped, normal);
  }
  // AlbedoNormalShader: EncodeGBufferNormal(n·n > 0 ? normalize(n) : (0, 0, 1)) = n·0.5 + 0.5.
  const LaneV3 unit = Select3(Dot(normal, normal) > zero, Normalize(normal), z_axis);
  const LaneF half = SplatF(0.5f);
  Store3(LaneV3{unit.x * half + half, unit.y * half + half, unit.z * half + half}, encoded);
}

}  // namespace xs::shaders::lanes::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace xs::shaders::lanes {
HWY_EXPORT(EncodeShadingNormalsBlock);
}  // namespace xs::shaders::lanes

namespace xs::shaders {

void EncodeShadingNormalsBlock(const NormalMapBlock& block, bool normal_map, float normal_scale, bool flip,
                               float encoded[3][raster::kBlockLanes]) {
  HWY_DYNAMIC_DISPATCH(lanes::EncodeShadingNormalsBlock)(block, normal_map, normal_scale, flip, encoded);
}

}  // namespace xs::shaders
#endif  // HWY_ONCE
