// Halo 3's layered material as one pure function (research halo3_math.md §4, with §2.2 and §6): SH diffuse,
// SH area specular, the prefiltered environment map, analytic punctual lights and self-illumination, summed
// in linear radiance and multiplied by an exposure. Owns: the material parameters, the per-pixel surface
// inputs, the way the terms are combined and every choice the research leaves open (listed below). Does not
// own: any of the terms themselves (sh_irradiance.h, prt.h, area_specular.h, envmap_sample.h,
// cook_torrance.h, punctual_light.h), texture sampling (the pixel shader samples and passes texels in), the
// tone curve, the HDR render-target encoding.
//
// The sum (all colours linear RGB, products per channel):
//   F0       = lerp(fresnel_color, albedo, albedo_blend)                                   (§4.1)
//   diffuse  = diffuse_coefficient · albedo · [max(E(n), 0)/π · prt_ratio                  (§2.2, §6, §4.3.4)
//              + Σ_lights max(n·l, 0) · E_L / π]                                            (our choice, (c))
//   sh_gloss = max(AreaSpecular(tables, λ, n, v, m, F0), 0)                                (§4.2, §4.3)
//   specular = specular_coefficient · [Σ_lights CookTorranceLightRadiance(...)·analytical_contribution
//              + sh_gloss·area_contribution] · specular_occlusion                          (§4.1, §4.3.4)
//   env      = specular_coefficient · environment_contribution · cube(R, LOD = 4 m scale)
//              · max(sh_gloss · specular_occlusion, 0.001)   (with tables; F0 · specular_occlusion without)
//                                                                                          (§4.4)
//   self     = self_illum_color · self_illum_intensity                                     (our choice, (e))
//   result   = exposure · (((diffuse + specular) + env) + self)
// Choices where the research is silent:
//   (a) max(E, 0): order-2 SH of real skies can ring negative; a negative diffuse radiance is unphysical, so
//       the irradiance is floored at 0 per channel before E/π. The white furnace is unaffected.
//   (b) No diffuse/specular energy trade (no (1 − F) on the diffuse): Halo adds the terms (§4.3 step 4).
//       The diffuse coefficient is the caller's (Halo: diffuse_coefficient, or 1 − specular_coefficient
//       with a material texture; a material texture is not modelled here).
//   (c) The punctual lights also light the diffuse layer with Lambert's law. §4.3 names only the simple
//       lights' diffuse; a dynamic light that lit only the specular would be visibly wrong.
//   (d) Without area tables the environment map has no SH level to multiply; we use F0 · specular_occlusion
//       (the "specular reflectance" of §4.4) instead, so that the term still scales with the Fresnel colour.
//   (e) Self-illumination is colour × intensity added after lighting and before exposure (Halo's
//       self_illum_* options are not in the research); it is not shadowed or occluded.
//   (f) The view vector is normalize(eye − position); the normals are normalised here (glm::normalize). A
//   zero-length
//       view (eye on the surface) uses v = n.
//   (g) Point-light falloff is punctual_light.h's default law (inverse square), not Halo's (unknown).
#pragma once
#include <vector>

#include <glm/glm.hpp>

#include "raster/sampler.h"
#include "raster/texture.h"
#include "shaders_cpp/area_specular.h"
#include "shaders_cpp/cook_torrance.h"
#include "shaders_cpp/envmap_sample.h"
#include "shaders_cpp/punctual_light.h"
#include "shaders_cpp/sh_basis.h"

namespace xs::shaders {

struct MaterialParams {
  glm::vec3 albedo{1.0f, 1.0f, 1.0f};  // diffuse albedo; multiplied by the albedo texture's rgb if any
  // Optional textures, sampled by the pixel shader (LayeredMaterialShader) at varying uv with
  // albedo_sampler. nullptr = none. The normal map is not modelled yet (documented in the shader header).
  const raster::Texture* albedo_texture = nullptr;
  raster::SamplerState albedo_sampler{};
  float diffuse_coefficient = 1.0f;
  float specular_coefficient = 0.0f;      // §4.1 material channel r; 0 disables every specular layer
  float albedo_blend = 0.0f;              // §4.1 channel g: F0 = lerp(fresnel_color, albedo, albedo_blend)
  float environment_contribution = 0.0f;  // §4.1 channel b
  float roughness = 0.3f;                 // Beckmann m (§4.1 channel a); clamped to >= 0.05 by the BRDF
  glm::vec3 fresnel_color{0.04f, 0.04f, 0.04f};
  float area_contribution = 1.0f;        // §4.3 step 4
  float analytical_contribution = 1.0f;  // §4.3 step 4
  glm::vec3 self_illum_color{0.0f};
  float self_illum_intensity = 0.0f;
  CookTorranceOptions cook_torrance{};
  AreaSpecularOptions area_specular{};  // r·l hack on by default (dominant_light set by the caller)
  EnvmapSampleOptions environment{};    // scale and encoding; sh_glossy_level is set here, not by the caller
  float exposure = 1.0f;                // multiplies the whole sum (exposed linear radiance)
};

// The scene lighting the material sees. Pointers may be null (term off); they must outlive the evaluation.
struct MaterialLighting {
  ShRgb9f sh{};                                     // world CS radiance coefficients (sh_basis.h)
  const AreaSpecularTables* area_tables = nullptr;  // null: no area specular
  const raster::Texture* environment = nullptr;     // prefiltered cube (bake/envmap_prefilter.h); null: none
  raster::SamplerState environment_sampler{};
  std::vector<PunctualLight> lights;
  DistanceAttenuation attenuation = DistanceAttenuation::kInverseSquare;
};

// One pixel's inputs.
struct MaterialSurface {
  glm::vec3 position{0.0f};                   // world
  glm::vec3 normal{0.0f, 0.0f, 1.0f};         // shading normal, any length > 0 (normalised here)
  glm::vec3 vertex_normal{0.0f, 0.0f, 1.0f};  // for the Cook–Torrance clamp (normalised here)
  glm::vec3 eye{0.0f, 0.0f, 1.0f};            // world camera position
  glm::vec3 albedo_texel{1.0f, 1.0f, 1.0f};   // the albedo texture's sample (1 without a texture)
  float prt_ratio = 1.0f;                     // §6 PRT/unshadowed; 1 = unshadowed
  float specular_occlusion = 1.0f;            // §6 T0/0.28209479; 1 = unoccluded
};

// The individual layers, before exposure (for tests and debugging); `total` is the exposed sum.
struct MaterialTerms {
  glm::vec3 diffuse{0.0f}, specular{0.0f}, environment{0.0f}, self_illum{0.0f}, total{0.0f};
};

MaterialTerms EvaluateLayeredMaterialTerms(const MaterialParams& params, const MaterialLighting& lighting,
                                           const MaterialSurface& surface);
// Exposed linear radiance: EvaluateLayeredMaterialTerms(...).total.
glm::vec3 EvaluateLayeredMaterial(const MaterialParams& params, const MaterialLighting& lighting,
                                  const MaterialSurface& surface);

}  // namespace xs::shaders
