// The area specular (area_specular.h AreaSpecularRadiance) on 16 lanes: the local frame, Halo's rotation of
// the world SH into it (sh_rotation.h HaloRotateShToLocalFrame), the r·l scale, the bilinear table lookup
// (gathers) and F0·ΣCλ + (1 − F0)·ΣDλ. Owns nothing new: every step is area_specular.cpp's and
// sh_rotation.h's, written with the same operations in the same order, so each lane has the scalar
// function's bits (tests/shaders_cpp/math/material_lanes_test.cpp). The uniform parts (the band-2 form of
// the world SH, the linear band's vector, the half texel) are computed once in scalar code, as the scalar
// function computes them per call with the same operations.
//
// Highway "-inl" header (see shaders_cpp/lanes/float_lanes-inl.h).
#if defined(XS_SHADERS_MATH_AREA_SPECULAR_LANES_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef XS_SHADERS_MATH_AREA_SPECULAR_LANES_INL_H_
#undef XS_SHADERS_MATH_AREA_SPECULAR_LANES_INL_H_
#else
#define XS_SHADERS_MATH_AREA_SPECULAR_LANES_INL_H_
#endif

#include <algorithm>
#include <array>

#include "hwy/highway.h"
#include "shaders_cpp/lanes/float_lanes-inl.h"
#include "shaders_cpp/lanes/int_lanes-inl.h"
#include "shaders_cpp/lanes/mask_lanes-inl.h"
#include "shaders_cpp/lanes/vec3_lanes-inl.h"
#include "shaders_cpp/math/area_specular.h"
#include "shaders_cpp/math/cook_torrance.h"
#include "shaders_cpp/math/sh_rotation.h"

HWY_BEFORE_NAMESPACE();
namespace xs::shaders::lanes::HWY_NAMESPACE {
namespace area {

// The table texels must be addressable with binary32 integers (exact below 2^24).
inline bool TablesFitLanes(const shaders::AreaSpecularTables& tables) {
  return tables.Valid() && tables.texels.size() < (1u << 24);
}

// area_specular.cpp's ClampedTap on lanes: the texel-space coordinate clamped to [0, count − 1], the lower
// and upper texel (as exact floats) and the upper one's weight.
struct TapL {
  LaneF lo, hi, w;
};
HWY_INLINE TapL ClampedTap(const LaneF& t, int count) {
  const LaneF zero = SplatF(0.0f), last = SplatF(static_cast<float>(count - 1));
  LaneF x = t * SplatF(static_cast<float>(count)) - SplatF(0.5f);
  x = Select(x > zero, x, zero);  // NaN clamps to the first texel
  x = Select(x > last, last, x);
  const LaneF lo = ToFloat(TruncToInt(x));
  const LaneF hi = Min(lo + SplatF(1.0f), last);
  return {lo, hi, x - lo};
}

HWY_INLINE LaneF Gather(const float* base, const LaneI& index) {
  LaneF r;
  for (size_t i = 0; i < kFloatVecs; ++i) r.v[i] = hn::GatherIndex(DF(), base, index.v[i]);
  return r;
}

HWY_INLINE const LaneF& Channel(const LaneV3& a, int c) { return c == 0 ? a.x : (c == 1 ? a.y : a.z); }

// The lighting AreaSpecularRadiance reads, per lane: c0 and the linear band's vector l = (−c3, −c1, c2) (each
// over the R, G, B channels), band 2 as its quadratic form (ShBand2Form, the same for every lane), and the
// r·l direction.
struct ShLanes {
  LaneV3 c0, l0, l1, l2;
  std::array<glm::vec3, 6> band2_form;
  LaneV3 dominant;
  LaneF C0(int c) const { return Channel(c0, c); }
  LaneF L0(int c) const { return Channel(l0, c); }
  LaneF L1(int c) const { return Channel(l1, c); }
  LaneF L2(int c) const { return Channel(l2, c); }
  const std::array<glm::vec3, 6>& Form() const { return band2_form; }
  LaneV3 Dominant() const { return dominant; }
};
// The same for one world SH and dominant light on every lane (splatted where used).
struct UniformSh {
  const shaders::ShRgb9f& cs;
  std::array<glm::vec3, 6> band2_form;
  glm::vec3 dominant;
  LaneF C0(int c) const { return SplatF(cs[0][c]); }
  LaneF L0(int c) const { return SplatF(-cs[3][c]); }
  LaneF L1(int c) const { return SplatF(-cs[1][c]); }
  LaneF L2(int c) const { return SplatF(cs[2][c]); }
  const std::array<glm::vec3, 6>& Form() const { return band2_form; }
  LaneV3 Dominant() const { return Splat3(dominant); }
};

// AreaSpecularRadiance(tables, world_cs, n, v, m, f0, options) per lane, the lighting from `sh` (ShLanes or
// UniformSh; its dominant light is used only with options.apply_r_dot_l); tables as TablesFitLanes.
template <typename Sh>
HWY_INLINE LaneV3 AreaSpecularRadiance(const shaders::AreaSpecularTables& tables, const Sh& sh,
                                       const LaneV3& n, const LaneV3& v, const LaneF& m, const LaneV3& f0,
                                       const shaders::AreaSpecularOptions& options) {
  const LaneF zero = SplatF(0.0f), one = SplatF(1.0f);
  // AreaSpecularLocalFrame
  const LaneV3 tangent = v - Dot(v, n) * n;
  const LaneF length2 = Dot(tangent, tangent);
  const LaneM nx_small = Abs(n.x) < SplatF(0.9f);
  const LaneV3 helper{Select(nx_small, one, zero), Select(nx_small, zero, one), zero};
  const LaneV3 fx =
      Select3(length2 > SplatF(1e-12f), tangent / Sqrt(length2), Normalize(helper - Dot(helper, n) * n));
  const LaneV3 fy = Cross(n, fx);
  const LaneF sin_theta_v = Dot(v, fx);

  // HaloRotateShToLocalFrame<float>(cs, fx, fy, n).
  const std::array<glm::vec3, 6>& f = sh.Form();
  auto form = [&f](const LaneV3& u, const LaneV3& w, int c) {
    return (
        (((u.x * w.x) * SplatF(f[0][c]) + (u.y * w.y) * SplatF(f[1][c])) + (u.z * w.z) * SplatF(f[2][c])) +
        (((u.x * w.y + u.y * w.x) * SplatF(f[3][c]) + (u.x * w.z + u.z * w.x) * SplatF(f[4][c])) +
         (u.y * w.z + u.z * w.y) * SplatF(f[5][c])));
  };
  const LaneF k20 = SplatF(static_cast<float>(shaders::kShBand2FromFormK20));
  const LaneF k2 = SplatF(-static_cast<float>(shaders::kShBand2FromFormK2));
  const LaneF k22 = SplatF(static_cast<float>(shaders::kShBand2FromFormK22));
  // lambda[stored index k][channel], k over kAreaSpecularStoredIndices = 0, 2, 3, 6, 7, 8.
  LaneF lambda[6][3];
  for (int c = 0; c < 3; ++c) {
    const LaneF l0 = sh.L0(c), l1 = sh.L1(c), l2 = sh.L2(c);
    lambda[0][c] = sh.C0(c);
    lambda[1][c] = (n.x * l0 + n.y * l1) + n.z * l2;
    lambda[2][c] = -((fx.x * l0 + fx.y * l1) + fx.z * l2);
    lambda[3][c] = k20 * form(n, n, c);
    lambda[4][c] = k2 * form(fx, n, c);
    lambda[5][c] = k22 * (form(fx, fx, c) - form(fy, fy, c));
  }
  if (options.apply_r_dot_l) {  // AreaSpecularRDotL; λ1…λ8 (here the stored 2, 3, 6, 7, 8) times r·l
    const LaneV3 r = (SplatF(2.0f) * Dot(n, v)) * n - v;
    const LaneF r_dot_l = SplatF(shaders::kAreaSpecularRDotLFloor) +
                          SplatF(shaders::kAreaSpecularRDotLSlope) * Max(Dot(sh.Dominant(), r), zero);
    for (int k = 1; k < 6; ++k)
      for (int c = 0; c < 3; ++c) lambda[k][c] = lambda[k][c] * r_dot_l;
  }

  // LookupAreaSpecular: u = sin θ_v + 1/(2N), v = max(m, 0.05), bilinear with clamp-to-edge.
  const float half_texel = 0.5f / static_cast<float>(std::max(tables.view_count, 1));
  const LaneF min_m = SplatF(shaders::kBeckmannMinRoughness);
  const TapL tu = ClampedTap(sin_theta_v + SplatF(half_texel), tables.view_count);
  const TapL tv = ClampedTap(Select(m > min_m, m, min_m), tables.roughness_count);
  const LaneF count_u = SplatF(static_cast<float>(tables.view_count));
  const LaneF per_texel = SplatF(static_cast<float>(shaders::kAreaSpecularFloatsPerTexel));
  const LaneI i00 = TruncToInt((tv.lo * count_u + tu.lo) * per_texel);
  const LaneI i10 = TruncToInt((tv.lo * count_u + tu.hi) * per_texel);
  const LaneI i01 = TruncToInt((tv.hi * count_u + tu.lo) * per_texel);
  const LaneI i11 = TruncToInt((tv.hi * count_u + tu.hi) * per_texel);
  LaneV3 specular_part{zero, zero, zero}, schlick_part{zero, zero, zero};
  const float* texels = tables.texels.data();
  for (int k = 0; k < shaders::kAreaSpecularFloatsPerTexel; ++k) {
    const LaneF t00 = Gather(texels + k, i00), t10 = Gather(texels + k, i10);
    const LaneF t01 = Gather(texels + k, i01), t11 = Gather(texels + k, i11);
    const LaneF a = t00 + tu.w * (t10 - t00);
    const LaneF b = t01 + tu.w * (t11 - t01);
    const LaneF value = a + tv.w * (b - a);
    const int s = k % shaders::kAreaSpecularStoredCount;
    if (k < shaders::kAreaSpecularStoredCount) {
      specular_part =
          specular_part + LaneV3{value * lambda[s][0], value * lambda[s][1], value * lambda[s][2]};
    } else {
      const LaneF d = value * SplatF(shaders::kAreaSpecularDUseScale);
      schlick_part = schlick_part + LaneV3{d * lambda[s][0], d * lambda[s][1], d * lambda[s][2]};
    }
  }
  return f0 * specular_part + (LaneV3{one, one, one} - f0) * schlick_part;
}

// The same with one SH and dominant light for every lane (world_cs, options.dominant_light).
HWY_INLINE LaneV3 AreaSpecularRadiance(const shaders::AreaSpecularTables& tables, const shaders::ShRgb9f& cs,
                                       const LaneV3& n, const LaneV3& v, const LaneF& m, const LaneV3& f0,
                                       const shaders::AreaSpecularOptions& options) {
  return AreaSpecularRadiance(tables, UniformSh{cs, shaders::ShBand2Form(cs), options.dominant_light}, n, v,
                              m, f0, options);
}

}  // namespace area
}  // namespace xs::shaders::lanes::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // per-target include guard
