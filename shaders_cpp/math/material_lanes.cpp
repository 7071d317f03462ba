#include "shaders_cpp/math/material_lanes.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

#include "shaders_cpp/math/sh_dominant_light.h"
#include "shaders_cpp/math/transcendentals.h"

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "shaders_cpp/math/material_lanes.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
#include "hwy/highway.h"
#include "shaders_cpp/lanes/float_lanes-inl.h"
#include "shaders_cpp/lanes/mask_lanes-inl.h"
#include "shaders_cpp/lanes/transcendentals-inl.h"
#include "shaders_cpp/lanes/vec3_lanes-inl.h"
#include "shaders_cpp/math/area_specular_lanes-inl.h"

HWY_BEFORE_NAMESPACE();
namespace xs::shaders::lanes::HWY_NAMESPACE {
namespace material {

using shaders::kMaterialLanes;

// cook_torrance.cpp's Saturate: x > 0 ? (x < 1 ? x : 1) : 0 (NaN -> 0).
HWY_INLINE LaneF Saturate(const LaneF& x) {
  const LaneF zero = SplatF(0.0f), one = SplatF(1.0f);
  return Select(x > zero, Select(x < one, x, one), zero);
}

// punctual_light.cpp's EvaluatePunctualLight.
struct Sample {
  LaneV3 to_light, irradiance;
};
HWY_INLINE Sample PunctualSample(const shaders::PunctualLight& light, const LaneV3& position,
                                 shaders::DistanceAttenuation law) {
  const glm::vec3 radiant = light.color * light.intensity;
  if (light.kind == shaders::PunctualLightKind::kDirectional)
    return {Splat3(-light.direction), Splat3(radiant)};
  const LaneF zero = SplatF(0.0f), one = SplatF(1.0f);
  const LaneV3 offset = Splat3(light.position) - position;
  const LaneF distance = Sqrt(Dot(offset, offset));
  Sample s;
  s.to_light = Select3(distance > zero, offset / distance, LaneV3{zero, zero, one});
  const LaneF d2 = distance * distance;
  const LaneF min_d2 = SplatF(shaders::kMinLightDistanceSquared);
  LaneF factor = one / Select(d2 > min_d2, d2, min_d2);
  if (law == shaders::DistanceAttenuation::kInverseSquareRangeWindow) {
    LaneF window = one;
    if (light.range_m > 0.0f) {
      const LaneF ratio = distance / SplatF(light.range_m);
      const LaneF ratio2 = ratio * ratio;
      const LaneF w = one - ratio2 * ratio2;
      window = Select(w < zero, zero, Select(w > one, one, w));
    }
    factor = window * factor;
  }
  if (light.kind == shaders::PunctualLightKind::kSpot) {
    const LaneF cos_angle = Dot(Splat3(light.direction), LaneV3{-s.to_light.x, -s.to_light.y, -s.to_light.z});
    const float cos_inner = shaders::Cos(light.inner_cone_rad),
                cos_outer = shaders::Cos(light.outer_cone_rad);
    const float span = cos_inner - cos_outer;
    const float scale = 1.0f / (span > shaders::kMinSpotCosineSpan ? span : shaders::kMinSpotCosineSpan);
    const float offset_t = -cos_outer * scale;
    LaneF t = cos_angle * SplatF(scale) + SplatF(offset_t);
    t = Select(t < zero, zero, Select(t > one, one, t));
    factor = factor * (t * t);
  }
  s.irradiance = Splat3(radiant) * factor;
  return s;
}

// cook_torrance.cpp's FresnelDielectricFromF0 for one channel.
HWY_INLINE LaneF FresnelDielectric(const LaneF& f0, const LaneF& c) {
  const LaneF zero = SplatF(0.0f), one = SplatF(1.0f), max_f0 = SplatF(shaders::kFresnelMaxF0);
  const LaneM positive = f0 > zero;
  const LaneF clamped = Select(positive, Select(f0 < max_f0, f0, max_f0), zero);
  const LaneF s = Sqrt(clamped);
  const LaneF n = (one + s) / (one - s);
  const LaneF g = Sqrt((n * n + c * c) - one);
  const LaneF ratio = (g - c) / (g + c);
  const LaneF polar = (c * (g + c) - one) / (c * (g - c) + one);
  return Select(positive, ((SplatF(0.5f) * ratio) * ratio) * (one + polar * polar), zero);
}
// cook_torrance.cpp's FresnelSchlick for one channel.
HWY_INLINE LaneF FresnelSchlick(const LaneF& f0, const LaneF& c) {
  const LaneF one = SplatF(1.0f);
  const LaneF k = one - c;
  const LaneF k2 = k * k;
  return f0 + (one - f0) * ((k2 * k2) * k);
}

// cook_torrance.cpp's CookTorranceLightRadiance.
HWY_INLINE LaneV3 CookTorrance(const LaneV3& n, const LaneV3& vertex_n, const LaneV3& v, const Sample& light,
                               const LaneF& m, const LaneV3& f0,
                               const shaders::CookTorranceOptions& options) {
  const LaneF zero = SplatF(0.0f), one = SplatF(1.0f);
  const LaneV3& l = light.to_light;
  const LaneF vertex_n_dot_l = Dot(vertex_n, l);
  const LaneF n_dot_v = Dot(n, v), n_dot_l = Dot(n, l);
  const LaneM lit = n_dot_v > zero && n_dot_l > zero;
  const LaneV3 h = Normalize(v + l);
  const LaneF n_dot_h = Dot(n, h), v_dot_h = Dot(v, h);
  // BeckmannDistributionHalo
  const LaneF min_m = SplatF(shaders::kBeckmannMinRoughness);
  const LaneF mc = Select(m > min_m, m, min_m);
  const LaneF m2 = mc * mc, c2 = n_dot_h * n_dot_h;
  const LaneF d = Select(n_dot_h > zero, Exp((c2 - one) / (m2 * c2)) / (m2 * (c2 * c2)), zero);
  // CookTorranceGeometry
  const LaneF nearer = Select(n_dot_v < n_dot_l, n_dot_v, n_dot_l);
  const LaneF g_raw = ((SplatF(2.0f) * n_dot_h) * nearer) / v_dot_h;
  const LaneF g = Select(v_dot_h > zero, Select(g_raw < one, g_raw, one), zero);
  const LaneF dg = d * g;
  const LaneF c = Saturate(v_dot_h);
  LaneV3 f;
  if (options.fresnel == shaders::FresnelModel::kSchlick) {
    f = {FresnelSchlick(f0.x, c), FresnelSchlick(f0.y, c), FresnelSchlick(f0.z, c)};
  } else {
    f = {FresnelDielectric(f0.x, c), FresnelDielectric(f0.y, c), FresnelDielectric(f0.z, c)};
  }
  LaneV3 radiance = (f * (dg / SplatF(3.14159265358979323846f))) / n_dot_v;
  if (options.clamp_to_vertex_n_dot_l) radiance = Min3(radiance, vertex_n_dot_l + one);
  return Select3(lit, radiance, LaneV3{zero, zero, zero}) * light.irradiance;
}

// sh_irradiance.h's IrradianceZonal<float, glm::vec3> (basis of sh_basis.h's ShBasis9).
HWY_INLINE LaneV3 IrradianceZonal(const shaders::ShRgb9f& cs, const LaneV3& n) {
  const LaneF& x = n.x;
  const LaneF& y = n.y;
  const LaneF& z = n.z;
  const LaneF basis[9] = {
      SplatF(static_cast<float>(shaders::kShK0)),
      SplatF(-static_cast<float>(shaders::kShK1)) * y,
      SplatF(static_cast<float>(shaders::kShK1)) * z,
      SplatF(-static_cast<float>(shaders::kShK1)) * x,
      SplatF(static_cast<float>(shaders::kShK2)) * (x * y),
      SplatF(-static_cast<float>(shaders::kShK2)) * (y * z),
      SplatF(static_cast<float>(shaders::kShK20)) * (SplatF(3.0f) * (z * z) - SplatF(1.0f)),
      SplatF(-static_cast<float>(shaders::kShK2)) * (x * z),
      SplatF(static_cast<float>(shaders::kShK22)) * (x * x - y * y)};
  const LaneF a[3] = {SplatF(static_cast<float>(shaders::kShCosineA0)),
                      SplatF(static_cast<float>(shaders::kShCosineA1)),
                      SplatF(static_cast<float>(shaders::kShCosineA2))};
  LaneV3 sum = Splat3(cs[0]) * (a[0] * basis[0]);
  for (int i = 1; i < 9; ++i) sum = sum + Splat3(cs[i]) * (a[i < 4 ? 1 : 2] * basis[i]);
  return sum;
}

// Whether every coefficient is +0 (the bit pattern: −0 would give −0 terms).
HWY_INLINE bool ShIsPositiveZero(const shaders::ShRgb9f& cs) {
  for (const glm::vec3& c : cs)
    for (int k = 0; k < 3; ++k)
      if (std::bit_cast<uint32_t>(c[k]) != 0u) return false;
  return true;
}

// The shipped light-map texel of every lane and what material.cpp derives from it.
struct LightmapLanes {
  LaneV3 d;             // LightmapDominantDirection (sh_dominant_light.h DominantLightDirection)
  LaneV3 intensity;     // I
  LaneV3 remainder[4];  // λ − I·(K0, K1·d) with Halo's constants (lightmap_sh 0..3; band 2 zero)
};
HWY_INLINE LightmapLanes LoadLightmap(const shaders::MaterialSurfaceBlock& s) {
  const LaneF zero = SplatF(0.0f), one = SplatF(1.0f);
  LightmapLanes t;
  LaneV3 linear[4];
  for (int i = 0; i < 4; ++i) linear[i] = Load3(s.lightmap_linear[i]);
  t.intensity = Load3(s.lightmap_intensity);
  // DominantLightDirection: v = (−c3·w, −c1·w, c2·w), (0, 0, 1) unless |v|² > 0, else v / sqrt(|v|²).
  const LaneV3 w = Splat3(shaders::HaloLuminanceWeights<float>());
  const LaneV3 dv{-Dot(linear[3], w), -Dot(linear[1], w), Dot(linear[2], w)};
  const LaneF length2 = Dot(dv, dv);
  t.d = Select3(length2 > zero, dv / Sqrt(length2), LaneV3{zero, zero, one});
  // HaloLinearShWithDominantLightExitRadiance's remainder (material.cpp's lightmap_sh is the same).
  const LaneV3 k1_i = SplatF(static_cast<float>(shaders::kHaloShK1)) * t.intensity;
  t.remainder[0] = linear[0] - SplatF(static_cast<float>(shaders::kHaloShK0)) * t.intensity;
  t.remainder[1] = linear[1] + t.d.y * k1_i;
  t.remainder[2] = linear[2] - t.d.z * k1_i;
  t.remainder[3] = linear[3] + t.d.x * k1_i;
  return t;
}
// sh_dominant_light.h's HaloLinearShWithDominantLightExitRadiance(λ, d, I, n) from the remainder.
HWY_INLINE LaneV3 LightmapExitRadiance(const LightmapLanes& t, const LaneV3& n) {
  const LaneF zero = SplatF(0.0f);
  // IrradianceLinearZonal (basis ShBasis4), then LambertianExitRadiance.
  const float a0_y0 = static_cast<float>(shaders::kShCosineA0) * static_cast<float>(shaders::kShK0);
  const LaneF a1 = SplatF(static_cast<float>(shaders::kShCosineA1));
  const LaneF y1 = SplatF(-static_cast<float>(shaders::kShK1)) * n.y;
  const LaneF y2 = SplatF(static_cast<float>(shaders::kShK1)) * n.z;
  const LaneF y3 = SplatF(-static_cast<float>(shaders::kShK1)) * n.x;
  const LaneV3 irradiance =
      SplatF(a0_y0) * t.remainder[0] +
      (((a1 * y1) * t.remainder[1] + (a1 * y2) * t.remainder[2]) + (a1 * y3) * t.remainder[3]);
  const LaneF cosine = Max(Dot(n, t.d), zero);
  return irradiance * SplatF(static_cast<float>(std::numbers::inv_pi)) +
         (cosine * SplatF(static_cast<float>(shaders::kHaloDominantCosineScale))) * t.intensity;
}

}  // namespace material

namespace material {

// material.cpp's EvaluateLayeredMaterialTerms(...).total, Cook–Torrance lobe, with a shipped light map
// (kLightmapped, s.lightmap) or none; one instance each so that the probe path has no light-map code.
// kZeroSh: the SH is +0 only (ShIsPositiveZero; the light-only pass), an instance of its own so that the
// probe path's code is the former one.
template <bool kLightmapped, bool kZeroSh = false>
HWY_INLINE void EvaluateBlock(const shaders::MaterialParams& params,
                              const shaders::MaterialLightingRef& lighting,
                              const shaders::MaterialSurfaceBlock& s, uint32_t lanes,
                              float rgb[3][shaders::kMaterialLanes]) {
  using shaders::kMaterialLanes;
  const LaneF zero = SplatF(0.0f), one = SplatF(1.0f);
  const LaneV3 zero3{zero, zero, zero};
  const LaneV3 position = Load3(s.position), vertex_normal_in = Load3(s.vertex_normal);
  LaneV3 normal_in = Load3(s.normal);
  if (s.decode_gbuffer_normal) {  // gbuffer_view.cpp's DecodeGBufferNormal(rgb, vertex_normal)
    const LaneV3 t = normal_in * SplatF(2.0f) - LaneV3{one, one, one};
    normal_in = Select3(Dot(t, t) > zero, Normalize(t), vertex_normal_in);
  }
  const LaneV3 n = SafeNormalize(normal_in, LaneV3{zero, zero, one});
  const LaneV3 vertex_n = SafeNormalize(vertex_normal_in, n);
  const LaneV3 v = SafeNormalize(Splat3(s.eye) - position, n);
  const LaneV3 albedo = Load3(s.albedo);

  // ApplyMaterialTexture
  LaneF kd = SplatF(params.diffuse_coefficient), ks = SplatF(params.specular_coefficient);
  LaneF blend = SplatF(params.albedo_blend), ke = SplatF(params.environment_contribution);
  LaneF m = SplatF(params.roughness);
  switch (params.material_texture_rule) {
    case shaders::MaterialTextureRule::kHaloReplace:
      if (s.has_material_texel) {
        ks = LoadF(s.material_texel[0]);
        blend = LoadF(s.material_texel[1]);
        ke = LoadF(s.material_texel[2]);
        m = LoadF(s.material_texel[3]);
        kd = one - ks;
      }
      break;
    case shaders::MaterialTextureRule::kMetallicMultiply:
      if (s.has_material_texel) {
        ks = ks * LoadF(s.material_texel[0]);
        blend = blend * LoadF(s.material_texel[1]);
        ke = ke * LoadF(s.material_texel[2]);
        m = m * LoadF(s.material_texel[3]);
      }
      kd = kd * (one - blend);
      break;
  }
  const LaneV3 fresnel = Splat3(params.fresnel_color);
  const LaneV3 f0 = fresnel + (albedo - fresnel) * blend;
  const LaneF inv_pi = SplatF(static_cast<float>(std::numbers::inv_pi));
  const LaneM specular_on = !(ks == zero);
  const LaneF occlusion = LoadF(s.occlusion), light_visibility = LoadF(s.light_visibility);
  // A light map replaces the PRT terms by 1, the probe by its remainder SH and the r·l direction by d.
  constexpr bool lightmapped = kLightmapped;
  const LaneF specular_occlusion = lightmapped ? one : LoadF(s.specular_occlusion);
  const LaneF prt_ratio = lightmapped ? one : LoadF(s.prt_ratio);
  LightmapLanes lightmap;
  if constexpr (lightmapped) lightmap = LoadLightmap(s);

  LaneV3 indirect_diffuse;
  if constexpr (kZeroSh) {
    // SH of +0 only and a finite n on every lane asked for: each term is +0 · (finite) = ±0, their sum +0
    // (round to nearest), so max(+0, 0) / π = +0, the value not computed.
    if ((ToBits(n.x - n.x == zero && n.y - n.y == zero && n.z - n.z == zero) & lanes) == lanes)
      indirect_diffuse = zero3 * (prt_ratio * occlusion);
    else
      indirect_diffuse = Max3(IrradianceZonal(*lighting.sh, n), zero) * inv_pi * (prt_ratio * occlusion);
  } else {
    indirect_diffuse = (lightmapped ? Max3(LightmapExitRadiance(lightmap, n), zero)
                                    : Max3(IrradianceZonal(*lighting.sh, n), zero) * inv_pi) *
                       (prt_ratio * occlusion);
  }
  LaneV3 direct_diffuse = zero3, analytic = zero3;
  for (const shaders::PunctualLight& light : lighting.lights) {
    const Sample sample = PunctualSample(light, position, lighting.attenuation);
    direct_diffuse = direct_diffuse + sample.irradiance * (Max(Dot(n, sample.to_light), zero) * inv_pi);
    analytic = Select3(
        specular_on, analytic + CookTorrance(n, vertex_n, v, sample, m, f0, params.cook_torrance), analytic);
  }
  const LaneV3 diffuse = (kd * albedo) * (indirect_diffuse + direct_diffuse * light_visibility);
  // The light map's dominant light: Cook–Torrance only, unshadowed (material.cpp).
  LaneV3 lightmap_analytic = zero3;
  if constexpr (lightmapped) {
    const Sample sample{lightmap.d, lightmap.intensity};
    lightmap_analytic = CookTorrance(n, vertex_n, v, sample, m, f0, params.cook_torrance);
  }

  // Area specular (§4.2, §4.3) on lanes when the tables allow it, else per lane; max(sh_glossy, 0).
  const uint32_t spec_lanes = ToBits(specular_on) & lanes;
  const bool has_tables = lighting.area_tables != nullptr && lighting.area_tables->Valid();
  const bool tables_on_lanes = has_tables && area::TablesFitLanes(*lighting.area_tables);
  const bool has_env = lighting.environment != nullptr;
  LaneV3 sh_glossy = zero3;
  if (spec_lanes != 0 && tables_on_lanes) {
    if constexpr (lightmapped) {  // the remainder SH (band 2 zero) and the r·l direction d, per lane
      const area::ShLanes sh_lanes{lightmap.remainder[0],
                                   Neg3(lightmap.remainder[3]),
                                   Neg3(lightmap.remainder[1]),
                                   lightmap.remainder[2],
                                   shaders::ShBand2Form(shaders::ShRgb9f{}),
                                   lightmap.d};
      sh_glossy =
          Max3(area::AreaSpecularRadiance(*lighting.area_tables, sh_lanes, n, v, m, f0, params.area_specular),
               zero);
    } else {
      sh_glossy = Max3(
          area::AreaSpecularRadiance(*lighting.area_tables, *lighting.sh, n, v, m, f0, params.area_specular),
          zero);
    }
  }
  // The environment map (and area tables too large for lanes) per lane in scalar code.
  LaneV3 environment = zero3;
  if (spec_lanes != 0 && (has_env || (has_tables && !tables_on_lanes))) {
    alignas(64) float n_a[3][kMaterialLanes], v_a[3][kMaterialLanes], f0_a[3][kMaterialLanes];
    alignas(64) float m_a[kMaterialLanes], ks_a[kMaterialLanes], ke_a[kMaterialLanes];
    alignas(64) float occ_a[kMaterialLanes], so_a[kMaterialLanes];
    alignas(64) float sh_glossy_a[3][kMaterialLanes], env_a[3][kMaterialLanes] = {};
    alignas(64) float lm_a[5][3][kMaterialLanes];  // the light map's remainder SH 0..3 and d
    Store3(n, n_a), Store3(v, v_a), Store3(f0, f0_a), Store3(sh_glossy, sh_glossy_a);
    if (lightmapped) {
      for (int i = 0; i < 4; ++i) Store3(lightmap.remainder[i], lm_a[i]);
      Store3(lightmap.d, lm_a[4]);
    }
    StoreF(m, m_a), StoreF(ks, ks_a), StoreF(ke, ke_a), StoreF(occlusion, occ_a);
    StoreF(specular_occlusion, so_a);
    for (int lane = 0; lane < kMaterialLanes; ++lane) {
      if ((spec_lanes & (1u << lane)) == 0) continue;
      const glm::vec3 ln(n_a[0][lane], n_a[1][lane], n_a[2][lane]);
      const glm::vec3 lv(v_a[0][lane], v_a[1][lane], v_a[2][lane]);
      const glm::vec3 lf0(f0_a[0][lane], f0_a[1][lane], f0_a[2][lane]);
      glm::vec3 lane_glossy(sh_glossy_a[0][lane], sh_glossy_a[1][lane], sh_glossy_a[2][lane]);
      if (has_tables && !tables_on_lanes) {
        shaders::AreaSpecularOptions area_options = params.area_specular;
        shaders::ShRgb9f lane_sh{};
        if (lightmapped) {
          for (int i = 0; i < 4; ++i) lane_sh[i] = {lm_a[i][0][lane], lm_a[i][1][lane], lm_a[i][2][lane]};
          area_options.dominant_light = {lm_a[4][0][lane], lm_a[4][1][lane], lm_a[4][2][lane]};
        }
        lane_glossy = glm::max(
            shaders::AreaSpecularRadiance(*lighting.area_tables, lightmapped ? lane_sh : *lighting.sh, ln, lv,
                                          m_a[lane], lf0, area_options),
            glm::vec3(0.0f));
        for (int c = 0; c < 3; ++c) sh_glossy_a[c][lane] = lane_glossy[c];
      }
      if (has_env && ke_a[lane] != 0.0f) {  // material.cpp's environment term
        shaders::EnvmapSampleOptions options = params.environment;
        options.sh_glossy_level = has_tables ? lane_glossy * so_a[lane] : lf0 * so_a[lane];
        const glm::vec3 e = (ks_a[lane] * ke_a[lane] * occ_a[lane]) *
                            shaders::SampleEnvmap(*lighting.environment, *lighting.environment_sampler, ln,
                                                  lv, m_a[lane], options);
        for (int c = 0; c < 3; ++c) env_a[c][lane] = e[c];
      }
    }
    sh_glossy = Load3(sh_glossy_a);
    environment = Load3(env_a);
  }
  LaneV3 analytic_sum = analytic * (light_visibility * SplatF(params.analytical_contribution));
  if constexpr (lightmapped)
    analytic_sum = analytic_sum + lightmap_analytic * SplatF(params.analytical_contribution);
  const LaneV3 specular = Select3(
      specular_on,
      (ks * (analytic_sum + sh_glossy * (occlusion * SplatF(params.area_contribution)))) * specular_occlusion,
      zero3);
  const LaneV3 self_illum =
      (Splat3(params.self_illum_color) * Load3(s.self_illum_texel)) * SplatF(params.self_illum_intensity);
  Store3(SplatF(params.exposure) * (((diffuse + specular) + environment) + self_illum), rgb);
}

}  // namespace material

void EvaluateLayeredMaterialBlock(const shaders::MaterialParams& params,
                                  const shaders::MaterialLightingRef& lighting,
                                  const shaders::MaterialSurfaceBlock& s, uint32_t lanes,
                                  float rgb[3][shaders::kMaterialLanes]) {
  if (s.lightmap)
    material::EvaluateBlock<true>(params, lighting, s, lanes, rgb);
  else if (material::ShIsPositiveZero(*lighting.sh))
    material::EvaluateBlock<false, true>(params, lighting, s, lanes, rgb);
  else
    material::EvaluateBlock<false>(params, lighting, s, lanes, rgb);
}

}  // namespace xs::shaders::lanes::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace xs::shaders::lanes {
HWY_EXPORT(EvaluateLayeredMaterialBlock);
}  // namespace xs::shaders::lanes

namespace xs::shaders {

void MaterialSurfaceBlock::Set(int lane, const MaterialParams& params, const MaterialSurface& s) {
  const glm::vec3 a = s.complete_albedo ? *s.complete_albedo : params.albedo * s.albedo_texel;
  for (int c = 0; c < 3; ++c) {
    position[c][lane] = s.position[c];
    normal[c][lane] = s.normal[c];
    vertex_normal[c][lane] = s.vertex_normal[c];
    albedo[c][lane] = a[c];
    self_illum_texel[c][lane] = s.self_illum_texel[c];
  }
  for (int c = 0; c < 4; ++c) material_texel[c][lane] = s.material_texel[c];
  occlusion[lane] = s.occlusion;
  prt_ratio[lane] = s.prt_ratio;
  specular_occlusion[lane] = s.specular_occlusion;
  light_visibility[lane] = s.light_visibility;
  if (s.lightmap) SetLightmap(lane, s.lightmap->shipped);
}

void MaterialSurfaceBlock::SetLightmap(int lane, const LightmapTexelLinearDominantf& texel) {
  for (int c = 0; c < 3; ++c) {
    for (int i = 0; i < 4; ++i) lightmap_linear[i][c][lane] = texel.linear[static_cast<size_t>(i)][c];
    lightmap_intensity[c][lane] = texel.dominant_intensity[c];
  }
}

void EvaluateLayeredMaterialBlock(const MaterialParams& params, const MaterialLightingRef& lighting,
                                  const MaterialSurfaceBlock& block, uint32_t lanes,
                                  float rgb[3][kMaterialLanes]) {
  HWY_DYNAMIC_DISPATCH(lanes::EvaluateLayeredMaterialBlock)(params, lighting, block, lanes, rgb);
}

}  // namespace xs::shaders
#endif  // HWY_ONCE
