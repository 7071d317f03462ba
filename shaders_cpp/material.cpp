#include "shaders_cpp/material.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "shaders_cpp/sh_irradiance.h"

namespace xs::shaders {
namespace {

glm::vec3 SafeNormalize(const glm::vec3& a, const glm::vec3& fallback) {
  const float len2 = glm::dot(a, a);
  return len2 > 0.0f ? glm::normalize(a) : fallback;
}

}  // namespace

MaterialTerms EvaluateLayeredMaterialTerms(const MaterialParams& params, const MaterialLighting& lighting,
                                           const MaterialSurface& surface) {
  MaterialTerms terms;
  const glm::vec3 n = SafeNormalize(surface.normal, glm::vec3(0.0f, 0.0f, 1.0f));
  const glm::vec3 vertex_n = SafeNormalize(surface.vertex_normal, n);
  const glm::vec3 v = SafeNormalize(surface.eye - surface.position, n);
  const glm::vec3 albedo = params.albedo * surface.albedo_texel;
  const glm::vec3 f0 = params.fresnel_color + (albedo - params.fresnel_color) * params.albedo_blend;
  const float inv_pi = static_cast<float>(std::numbers::inv_pi);

  // Diffuse (§2.2 E(n)/π, §6 × PRT ratio), choice (a): E floored at 0.
  const glm::vec3 irradiance = glm::max(IrradianceZonal<float, glm::vec3>(lighting.sh, n), glm::vec3(0.0f));
  glm::vec3 diffuse_radiance = LambertianExitRadiance(irradiance) * surface.prt_ratio;

  // Punctual lights: Cook–Torrance specular (§4.1) and, choice (c), Lambert diffuse.
  glm::vec3 analytic(0.0f);
  for (const PunctualLight& light : lighting.lights) {
    const LightSample sample = EvaluatePunctualLight(light, surface.position, lighting.attenuation);
    diffuse_radiance += sample.irradiance * (std::max(glm::dot(n, sample.to_light), 0.0f) * inv_pi);
    if (params.specular_coefficient != 0.0f)
      analytic +=
          CookTorranceLightRadiance(n, vertex_n, v, sample, params.roughness, f0, params.cook_torrance);
  }
  terms.diffuse = (params.diffuse_coefficient * albedo) * diffuse_radiance;

  // Area specular (§4.2, §4.3): max(sh_glossy, 0).
  const bool has_tables = lighting.area_tables != nullptr && lighting.area_tables->Valid();
  glm::vec3 sh_glossy(0.0f);
  if (has_tables && params.specular_coefficient != 0.0f) {
    sh_glossy = glm::max(AreaSpecularRadiance(*lighting.area_tables, lighting.sh, n, v, params.roughness, f0,
                                              params.area_specular),
                         glm::vec3(0.0f));
  }
  if (params.specular_coefficient != 0.0f) {
    terms.specular = params.specular_coefficient *
                     (analytic * params.analytical_contribution + sh_glossy * params.area_contribution) *
                     surface.specular_occlusion;
  }

  // Environment (§4.4): the cube supplies the shape, the SH glossy level (or F0, choice (d)) the level.
  if (lighting.environment != nullptr && params.environment_contribution != 0.0f &&
      params.specular_coefficient != 0.0f) {
    EnvmapSampleOptions options = params.environment;
    options.sh_glossy_level =
        has_tables ? sh_glossy * surface.specular_occlusion : f0 * surface.specular_occlusion;
    terms.environment =
        (params.specular_coefficient * params.environment_contribution) *
        SampleEnvmap(*lighting.environment, lighting.environment_sampler, n, v, params.roughness, options);
  }

  terms.self_illum = params.self_illum_color * params.self_illum_intensity;  // choice (e)
  terms.total = params.exposure * (((terms.diffuse + terms.specular) + terms.environment) + terms.self_illum);
  return terms;
}

glm::vec3 EvaluateLayeredMaterial(const MaterialParams& params, const MaterialLighting& lighting,
                                  const MaterialSurface& surface) {
  return EvaluateLayeredMaterialTerms(params, lighting, surface).total;
}

}  // namespace xs::shaders
