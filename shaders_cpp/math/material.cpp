#include "shaders_cpp/math/material.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include "shaders_cpp/math/sh_dominant_light.h"
#include "shaders_cpp/math/sh_irradiance.h"
#include "shaders_cpp/math/transcendentals.h"

namespace xs::shaders {
namespace {

glm::vec3 SafeNormalize(const glm::vec3& a, const glm::vec3& fallback) {
  const float len2 = glm::dot(a, a);
  return len2 > 0.0f ? glm::normalize(a) : fallback;
}

}  // namespace

EffectiveMaterialCoefficients ApplyMaterialTexture(const MaterialParams& params,
                                                   const MaterialSurface& surface) {
  EffectiveMaterialCoefficients k{params.diffuse_coefficient, params.specular_coefficient,
                                  params.albedo_blend, params.environment_contribution, params.roughness};
  const glm::vec4& t = surface.material_texel;
  switch (params.material_texture_rule) {
    case MaterialTextureRule::kHaloReplace:
      if (surface.has_material_texel) {  // §4.1 channels replace; §4.3 step 4: diffuse = 1 − spec_coeff
        k.specular_coefficient = t.r;
        k.albedo_blend = t.g;
        k.environment_contribution = t.b;
        k.roughness = t.a;
        k.diffuse_coefficient = 1.0f - t.r;
      }
      break;
    case MaterialTextureRule::kMetallicMultiply:
      if (surface.has_material_texel) {
        k.specular_coefficient *= t.r;
        k.albedo_blend *= t.g;
        k.environment_contribution *= t.b;
        k.roughness *= t.a;
      }
      k.diffuse_coefficient *= 1.0f - k.albedo_blend;
      break;
  }
  return k;
}

glm::vec3 SimpleLightSpecular(const glm::vec3& n, const glm::vec3& v, const LightSample& light, float m) {
  const glm::vec3 r = 2.0f * glm::dot(n, v) * n - v;
  const float r_dot_l = std::max(glm::dot(r, light.to_light), 0.0f);
  const float p = SimpleLightSpecularPower(m);
  return light.irradiance * (p * Pow(r_dot_l, p));
}

MaterialTerms EvaluateLayeredMaterialTerms(const MaterialParams& params, const MaterialLighting& lighting,
                                           const MaterialSurface& surface) {
  MaterialTerms terms;
  const glm::vec3 n = SafeNormalize(surface.normal, glm::vec3(0.0f, 0.0f, 1.0f));
  const glm::vec3 vertex_n = SafeNormalize(surface.vertex_normal, n);
  const glm::vec3 v = SafeNormalize(surface.eye - surface.position, n);
  const glm::vec3 albedo =
      surface.complete_albedo ? *surface.complete_albedo : params.albedo * surface.albedo_texel;
  const EffectiveMaterialCoefficients k = ApplyMaterialTexture(params, surface);
  const glm::vec3 f0 = params.fresnel_color + (albedo - params.fresnel_color) * k.albedo_blend;
  const float inv_pi = static_cast<float>(std::numbers::inv_pi);
  const bool specular_on = k.specular_coefficient != 0.0f;

  // Light-mapped pixels (MaterialLightmapTexel, lightmap_sampling.h): the texel replaces the probe, the PRT
  // terms and the r·l direction; the shipped layout adds its dominant light to the analytic lights below.
  const ShRgb9f* sh = &lighting.sh;
  float prt_ratio = surface.prt_ratio, specular_occlusion = surface.specular_occlusion;
  glm::vec3 dominant_light = params.area_specular.dominant_light;
  ShRgb9f lightmap_sh{};
  std::optional<LightSample> lightmap_light;
  glm::vec3 lightmap_diffuse(0.0f);
  if (surface.lightmap) {
    prt_ratio = specular_occlusion = 1.0f;
    if (surface.lightmap->full) {
      sh = &surface.lightmap->sh9;
      dominant_light = DominantLightDirection(surface.lightmap->sh9);
    } else {
      const LightmapTexelLinearDominantf& t = surface.lightmap->shipped;
      const glm::vec3 d = LightmapDominantDirection(t);
      lightmap_diffuse = glm::max(
          HaloLinearShWithDominantLightExitRadiance(t.linear, d, t.dominant_intensity, n), glm::vec3(0.0f));
      const glm::vec3 k1_i = static_cast<float>(kHaloShK1) * t.dominant_intensity;
      lightmap_sh[0] = t.linear[0] - static_cast<float>(kHaloShK0) * t.dominant_intensity;
      lightmap_sh[1] = t.linear[1] + d.y * k1_i;
      lightmap_sh[2] = t.linear[2] - d.z * k1_i;
      lightmap_sh[3] = t.linear[3] + d.x * k1_i;
      sh = &lightmap_sh;
      dominant_light = d;
      lightmap_light = LightSample{d, std::numeric_limits<float>::infinity(), t.dominant_intensity};
    }
  }

  // Diffuse (§2.2 E(n)/π, §6 × PRT ratio, × occlusion), choice (a): E floored at 0.
  const glm::vec3 indirect_diffuse =
      (surface.lightmap && !surface.lightmap->full
           ? lightmap_diffuse
           : LambertianExitRadiance(glm::max(IrradianceZonal<float, glm::vec3>(*sh, n), glm::vec3(0.0f)))) *
      (prt_ratio * surface.occlusion);

  // Punctual lights: Cook–Torrance (§4.1) or the simple-light lobe, and, choice (c), Lambert diffuse; all
  // times light_visibility.
  glm::vec3 direct_diffuse(0.0f), analytic(0.0f);
  for (const PunctualLight& light : lighting.lights) {
    const LightSample sample = EvaluatePunctualLight(light, surface.position, lighting.attenuation);
    direct_diffuse += sample.irradiance * (std::max(glm::dot(n, sample.to_light), 0.0f) * inv_pi);
    if (!specular_on) continue;
    if (params.punctual_specular == PunctualSpecularModel::kSimpleLightPhong)
      analytic += f0 * SimpleLightSpecular(n, v, sample, k.roughness);
    else
      analytic += CookTorranceLightRadiance(n, vertex_n, v, sample, k.roughness, f0, params.cook_torrance);
  }
  terms.diffuse =
      (k.diffuse_coefficient * albedo) * (indirect_diffuse + direct_diffuse * surface.light_visibility);
  // The shipped light map's dominant light: specular only (its diffuse is in indirect_diffuse), unshadowed
  // here (baked), with the other analytic lights' contribution factor.
  glm::vec3 lightmap_analytic(0.0f);
  if (lightmap_light && specular_on) {
    lightmap_analytic = params.punctual_specular == PunctualSpecularModel::kSimpleLightPhong
                            ? f0 * SimpleLightSpecular(n, v, *lightmap_light, k.roughness)
                            : CookTorranceLightRadiance(n, vertex_n, v, *lightmap_light, k.roughness, f0,
                                                        params.cook_torrance);
  }

  // Area specular (§4.2, §4.3): max(sh_glossy, 0).
  const bool has_tables = lighting.area_tables != nullptr && lighting.area_tables->Valid();
  glm::vec3 sh_glossy(0.0f);
  if (has_tables && specular_on) {
    AreaSpecularOptions area = params.area_specular;
    area.dominant_light = dominant_light;
    sh_glossy = glm::max(AreaSpecularRadiance(*lighting.area_tables, *sh, n, v, k.roughness, f0, area),
                         glm::vec3(0.0f));
  }
  if (specular_on) {
    // The light map's term is added only where there is one, so that a pixel without a light map computes
    // exactly the expression it did before light maps (no 0 × contribution, which is NaN for an infinite
    // contribution, and no −0 + 0).
    glm::vec3 analytic_sum = analytic * (surface.light_visibility * params.analytical_contribution);
    if (lightmap_light) analytic_sum = analytic_sum + lightmap_analytic * params.analytical_contribution;
    terms.specular = k.specular_coefficient *
                     (analytic_sum + sh_glossy * (surface.occlusion * params.area_contribution)) *
                     specular_occlusion;
  }

  // Environment (§4.4): the cube supplies the shape, the SH glossy level (or F0, choice (d)) the level.
  if (lighting.environment != nullptr && k.environment_contribution != 0.0f && specular_on) {
    EnvmapSampleOptions options = params.environment;
    options.sh_glossy_level = has_tables ? sh_glossy * specular_occlusion : f0 * specular_occlusion;
    terms.environment =
        (k.specular_coefficient * k.environment_contribution * surface.occlusion) *
        SampleEnvmap(*lighting.environment, lighting.environment_sampler, n, v, k.roughness, options);
  }

  terms.self_illum = params.self_illum_color * surface.self_illum_texel * params.self_illum_intensity;  // (e)
  terms.total = params.exposure * (((terms.diffuse + terms.specular) + terms.environment) + terms.self_illum);
  return terms;
}

glm::vec3 EvaluateLayeredMaterial(const MaterialParams& params, const MaterialLighting& lighting,
                                  const MaterialSurface& surface) {
  return EvaluateLayeredMaterialTerms(params, lighting, surface).total;
}

}  // namespace xs::shaders
