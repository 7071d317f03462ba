// Halo 3's layered material as one pure function (docs/evidence/halo3.md §4, with §2.2 and §6): SH diffuse,
// SH area specular, the prefiltered environment map, analytic punctual lights and self-illumination, summed
// in linear radiance and multiplied by an exposure. Owns: the material parameters, the per-pixel surface
// inputs, the way the terms are combined and every choice the sources leave open (listed below). Does not
// own: any of the terms themselves (sh_irradiance.h, prt.h, area_specular.h, envmap_sample.h,
// cook_torrance.h, punctual_light.h), texture sampling (the pixel shader samples and passes texels in), the
// tone curve, the HDR render-target encoding.
//
// The sum (all colours linear RGB, products per channel):
//   albedo   = complete_albedo if set (a G-buffer's), else params.albedo · albedo_texel
//   kd, ks, blend, ke, m = ApplyMaterialTexture(params, surface)          (§4.1 channels, §4.3 step 4; rule)
//   F0       = lerp(fresnel_color, albedo, blend)                                          (§4.1)
//   diffuse  = kd · albedo · [max(E(n), 0)/π · prt_ratio · occlusion                       (§2.2, §6, §4.3.4)
//              + light_visibility · Σ_lights max(n·l, 0) · E_L / π]                        (our choice, (c))
//   sh_gloss = max(AreaSpecular(tables, λ, n, v, m, F0), 0)                                (§4.2, §4.3)
//   punct    = Σ_lights CookTorranceLightRadiance(...), or F0 · Σ SimpleLightSpecular(...) (§4.1, §4.3 step
//   4) specular = ks · [light_visibility · punct · analytical_contribution
//              + sh_gloss · occlusion · area_contribution] · specular_occlusion            (§4.1, §4.3.4)
//   env      = ks · ke · occlusion · cube(R, LOD = 4 m scale)
//              · max(sh_gloss · specular_occlusion, 0.001)   (with tables; F0 · specular_occlusion without)
//                                                                                          (§4.4)
//   self     = self_illum_color · self_illum_texel · self_illum_intensity                  (our choice, (e))
//   result   = exposure · (((diffuse + specular) + env) + self)
// occlusion (glTF-style ambient occlusion) darkens the indirect terms only; light_visibility (per-vertex sun
// shadowing) the punctual ones only; prt_ratio and specular_occlusion are §6's per-vertex PRT terms.
// Choices where the sources are silent:
//   (a) max(E, 0): order-2 SH of real skies can ring negative; a negative diffuse radiance is unphysical, so
//       the irradiance is floored at 0 per channel before E/π. The white furnace is unaffected.
//   (b) No diffuse/specular energy trade (no (1 − F) on the diffuse): Halo adds the terms (§4.3 step 4).
//       The diffuse coefficient follows MaterialTextureRule (Halo: diffuse_coefficient, or
//       1 − specular_coefficient with a material texture).
//   (c) The punctual lights also light the diffuse layer with Lambert's law. §4.3 names only the simple
//       lights' diffuse; a dynamic light that lit only the specular would be visibly wrong.
//   (d) Without area tables the environment map has no SH level to multiply; we use F0 · specular_occlusion
//       (the "specular reflectance" of §4.4) instead, so that the term still scales with the Fresnel colour.
//   (e) Self-illumination is colour × texel × intensity added after lighting and before exposure (Halo's
//       self_illum_* options are not in the sources); it is not shadowed or occluded.
//   (f) The view vector is normalize(eye − position); the normals are normalised here (glm::normalize). A
//       zero-length view (eye on the surface) uses v = n.
//   (g) Point-light falloff is punctual_light.h's default law (inverse square), not Halo's (unknown).
#pragma once
#include <cstdint>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "raster/sampler.h"
#include "raster/texture.h"
#include "shaders_cpp/math/area_specular.h"
#include "shaders_cpp/math/cook_torrance.h"
#include "shaders_cpp/math/envmap_sample.h"
#include "shaders_cpp/math/lightmap_decode.h"
#include "shaders_cpp/math/punctual_light.h"
#include "shaders_cpp/math/sh_basis.h"

namespace xs::shaders {

// How a material texture (§4.1: r = specular coefficient, g = albedo blend, b = environment contribution,
// a = roughness m) combines with the parameters, and where the diffuse coefficient comes from.
enum class MaterialTextureRule : uint8_t {
  // Halo 3 (§4.1, §4.3 step 4): the texel REPLACES specular_coefficient, albedo_blend,
  // environment_contribution and roughness, and the diffuse coefficient becomes 1 − specular_coefficient.
  // Without a material texture the parameters are used as they are (diffuse = diffuse_coefficient).
  kHaloReplace,
  // Metal/roughness workflow (scenes/material_mapping.h): the texel MULTIPLIES the four parameters (1 without
  // a texture), and the diffuse coefficient is diffuse_coefficient · (1 − albedo_blend'), with albedo_blend'
  // the multiplied blend, i.e. the metalness: metals have no diffuse layer. Our rule, not Halo's.
  kMetallicMultiply,
};

// Which specular lobe the punctual lights use.
enum class PunctualSpecularModel : uint8_t {
  // Cook–Torrance (§4.1, cook_torrance.h) per light: Halo's analytic point/spot/directional path.
  kCookTorrance,
  // Halo's dynamic "simple lights" (§4.1: Phong-like lobe, p = 0.27291·m^−2.1973; §4.3 step 4: their specular
  // is multiplied by F0): F0 · p · Σ E_L · max(L·R, 0)^p, R the reflected view. The factor p (the lobe's
  // normalisation) and R·L follow Halo Online's simple_lights.fx `calc_simple_lights_analytical` (a later
  // build of the same engine: "specularly_reflected_light *= specular_power"); the sources have only p(m).
  // That file also floors the diffuse cosine at 0.05 ("ambient 5%"); we do not (unconfirmed for Halo 3).
  kSimpleLightPhong,
};

// How texture coordinates reach one texture: which set of varying 2 (layered_material_shader.h) and an
// affine transform (KHR_texture_transform, scene.h UvTransformMatrix) applied per pixel: uv' = (M (u, v,
// 1)).xy. Affine maps commute with perspective-correct interpolation, so this equals transforming per vertex.
struct MaterialUv {
  int set = 0;                // 0 = varying 2 xy (TEXCOORD_0), 1 = zw (TEXCOORD_1)
  glm::mat3 transform{1.0f};  // identity = none
};

struct MaterialParams {
  glm::vec3 albedo{1.0f, 1.0f, 1.0f};  // diffuse albedo; multiplied by the albedo texture's rgb if any
  // Optional textures, sampled by the pixel shaders (layered_material_shader.h, albedo_normal_shader.h) per
  // 2×2 quad with SampleQuad. nullptr = none. Each must outlive every draw that uses these params.
  const raster::Texture* albedo_texture = nullptr;  // rgb × albedo, a × the shader's alpha
  raster::SamplerState albedo_sampler{};
  MaterialUv albedo_uv{};
  bool albedo_texture_alpha = true;  // false: the texture's alpha is ignored (glTF OPAQUE: alpha 1)
  // Tangent-space normal map (glTF convention: +x = +u, +y = up in the image, rgb = n·0.5 + 0.5, unsigned):
  // n_t = normalize((2t − 1)·(normal_scale, normal_scale, 1)) (glTF normalTexture.scale).
  const raster::Texture* normal_texture = nullptr;
  raster::SamplerState normal_sampler{};
  MaterialUv normal_uv{};
  float normal_scale = 1.0f;
  // Halo material texture (§4.1 channels, rule below); linear unorm.
  const raster::Texture* material_texture = nullptr;
  raster::SamplerState material_sampler{};
  MaterialUv material_uv{};
  MaterialTextureRule material_texture_rule = MaterialTextureRule::kHaloReplace;
  // Occlusion (glTF occlusionTexture): occlusion = 1 + occlusion_strength·(R − 1), multiplying the indirect
  // terms only (SH diffuse, area specular, environment), never the punctual lights or self-illumination.
  const raster::Texture* occlusion_texture = nullptr;
  raster::SamplerState occlusion_sampler{};
  MaterialUv occlusion_uv{};
  float occlusion_strength = 1.0f;
  // Self-illumination texture: rgb multiplies self_illum_color (linear values: decode sRGB in the texture's
  // signs, as scenes/material_mapping.h does).
  const raster::Texture* emissive_texture = nullptr;
  raster::SamplerState emissive_sampler{};
  MaterialUv emissive_uv{};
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
  PunctualSpecularModel punctual_specular = PunctualSpecularModel::kCookTorrance;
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

// The light-map texel of a light-mapped pixel (shaders_cpp/pixel/lightmap_sampling.h samples it at uv1).
// When MaterialSurface::lightmap is set it replaces, for that pixel, lighting.sh, the PRT terms (prt_ratio,
// specular_occlusion: the bake traced the scene's own occlusion) and params.area_specular.dominant_light,
// as Halo's light-mapped pixel shader does (docs/evidence/halo3.md §7, lightmap_sampling.fx; §3.3):
//  shipped (full == false), texel (linear SH λ, dominant intensity I), d = LightmapDominantDirection:
//   diffuse irradiance/π = max(HaloLinearShWithDominantLightExitRadiance(λ, d, I, n), 0)    (§3.3, kHalo)
//   area specular        = AreaSpecular of the remainder λ − I·(K0, K1·d) (band 2 zero), r·l about d
//   analytic specular    += the dominant light as a directional light of irradiance I along d (§3.3 "the
//                           same (d, I) drives the analytic specular"; E = I·cos is our reading of the
//                           raw-scale I, the exact form of Halo's 0.281 add-back), NOT times
//                           light_visibility (the bake traced its shadows)
//  full (the early 9-coefficient layout, lightmap_sampling_old.fx): sh9 replaces lighting.sh, nothing else.
struct MaterialLightmapTexel {
  bool full = false;
  LightmapTexelLinearDominantf shipped{};
  ShRgb9f sh9{};
};

// One pixel's inputs. The *_texel fields are the textures' samples (1 where there is no texture); the
// pixel shaders fill them.
struct MaterialSurface {
  glm::vec3 position{0.0f};                   // world
  glm::vec3 normal{0.0f, 0.0f, 1.0f};         // shading normal (after the normal map), any length > 0
  glm::vec3 vertex_normal{0.0f, 0.0f, 1.0f};  // for the Cook–Torrance clamp (normalised here)
  glm::vec3 eye{0.0f, 0.0f, 1.0f};            // world camera position
  glm::vec3 albedo_texel{1.0f, 1.0f, 1.0f};   // the albedo texture's sample (1 without a texture)
  // If set, the complete diffuse albedo (a G-buffer's, gbuffer_view.h): replaces params.albedo ×
  // albedo_texel.
  std::optional<glm::vec3> complete_albedo;
  glm::vec4 material_texel{1.0f, 1.0f, 1.0f, 1.0f};  // §4.1 channels; used only with a material texture
  bool has_material_texel = false;                   // whether material_texel is a texture's sample
  float occlusion = 1.0f;                            // indirect-light occlusion, strength applied (1 = none)
  glm::vec3 self_illum_texel{1.0f, 1.0f, 1.0f};      // multiplies self_illum_color
  float prt_ratio = 1.0f;                            // §6 PRT/unshadowed; 1 = unshadowed
  float specular_occlusion = 1.0f;                   // §6 T0/0.28209479; 1 = unoccluded
  float light_visibility = 1.0f;  // multiplies every punctual light (diffuse and specular): per-vertex sun
                                  // shadowing; 1 = lit
  std::optional<MaterialLightmapTexel> lightmap;  // light-mapped pixels only (MaterialLightmapTexel)
};

// The per-pixel parameters after the material texture rule (MaterialTextureRule).
struct EffectiveMaterialCoefficients {
  float diffuse_coefficient = 1.0f;
  float specular_coefficient = 0.0f;
  float albedo_blend = 0.0f;
  float environment_contribution = 0.0f;
  float roughness = 0.3f;
};
EffectiveMaterialCoefficients ApplyMaterialTexture(const MaterialParams& params,
                                                   const MaterialSurface& surface);

// Halo's simple-light specular per unit F0 for one light (PunctualSpecularModel::kSimpleLightPhong without
// the F0 factor): p · E_L · max(L·R, 0)^p with p = SimpleLightSpecularPower(m) and R = 2(n·v)n − v; unit n,
// v.
glm::vec3 SimpleLightSpecular(const glm::vec3& n, const glm::vec3& v, const LightSample& light, float m);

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
