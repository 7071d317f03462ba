// glTF 2.0 metallic-roughness materials (SceneMaterial as stored) -> Halo 3 layered-material parameters
// (shaders_cpp/math/material.h MaterialParams), with the textures that mapping needs. Owns: the documented
// mapping below and the raster::Texture objects it creates (kept alive by MappedMaterial). Does not own:
// render states (the caller picks culling, blending and alpha test from the reported alpha mode and
// double-sidedness), the lighting (MaterialLighting), the vertex layout (layered_material_shader.h), image
// decoding (gltf_loader.h).
//
// Mapping (Halo terms from docs/evidence/halo3.md §4.1 and §4.3; `base` = baseColorFactor.rgb):
//  - albedo = base × base colour texture rgb; the texture keeps the file's sRGB codes and decodes them
//    with the Xenos PWL gamma (TextureSign::kGamma on R, G, B), exactly like unlit_draw.h's
//    UnlitBaseColorTexture. Its alpha (unsigned) multiplies the shader alpha for MASK and BLEND; OPAQUE
//    ignores it (alpha 1).
//  - F0 = lerp(0.04, albedo, metallic): fresnel_color = 0.04 (glTF's dielectric, IOR 1.5),
//    albedo_blend = metallic. Diffuse = (1 − metallic)·albedo through MaterialTextureRule::
//    kMetallicMultiply (diffuse coefficient 1 × (1 − albedo_blend'), per texel when metallic comes from
//    a texture).
//  - specular_coefficient = options.specular_coefficient, default 0.25: Halo's Cook–Torrance is in the
//    1981 normalisation, 4× the modern microfacet BRDF glTF specifies (§4.1, cook_torrance.h), so 0.25
//    gives glTF's specular level; 1 keeps Halo's artists' scale. environment_contribution = 1.
//  - Beckmann m = max(roughness², 0.05): glTF's roughness is perceptual and its GGX α = roughness²;
//    Beckmann m and GGX α are both the RMS-slope width parameter (Walter et al. 2007, "Microfacet Models
//    for Refraction", compare the two at equal α), with lobes of about the same width at equal values
//    (GGX has longer tails), and 0.05 is the shipped floor (§4.1, kBeckmannMinRoughness). Without the
//    floor a glTF roughness below 0.22 would be raised by the BRDF anyway, but not by the environment LOD.
//  - metallicRoughnessTexture: baked into a Halo-layout material texture (§4.1 channels), per texel
//    r = 1, g = metallic_factor × B, b = 1, a = max((roughness_factor × G)², 0.05), 8-bit codes
//    round(255 x), box-filtered mips; the params' four channels are then 1 (multiply rule). Without it:
//    albedo_blend = metallic_factor, roughness = max(roughness_factor², 0.05), no material texture.
//  - normalTexture -> normal_texture (unsigned RGBA8, mips) with normal_scale = its scale.
//  - occlusionTexture -> occlusion_texture (R read) with occlusion_strength = its strength: indirect
//    light only.
//  - emissive: self_illum_color = emissiveFactor × emissive_strength × options.emissive_scale,
//    self_illum_intensity = 1, × the emissive texture (sRGB codes, PWL-gamma decoded like base colour).
//  - every texture: its glTF sampler (unlit_draw.h UnlitSampler), texCoord set (0 or 1; others: 0 and a
//    warning) and KHR_texture_transform (UvTransformMatrix), applied per pixel by the shader.
//  - alpha = baseColorFactor.a for MASK and BLEND, 1 for OPAQUE; alpha_mode, alpha_cutoff and
//    double_sided are copied for the caller.
//  - KHR_materials_unlit: self_illum_color = baseColorFactor.rgb × kUnlitLuminanceCdM2 × the base colour
//    texture (as the emissive texture, same sampler and uv), albedo 0, diffuse, specular and environment
//    coefficients 0, no material texture:
//    the base colour is drawn as emitted radiance, a white base colour at kUnlitLuminanceCdM2 (the studio
//    default's level, scenes/studio_environment.h), lit by nothing.
// A texture reference to a missing or empty image is treated as absent, with a warning.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "raster/texture.h"
#include "scenes/scene.h"
#include "shaders_cpp/math/material.h"

namespace xs::scenes {

inline constexpr float kUnlitLuminanceCdM2 = 1000.0f;  // white KHR_materials_unlit base colour, cd/m^2

struct MaterialMappingOptions {
  float specular_coefficient = 0.25f;  // see the header comment
  float emissive_scale = 1.0f;         // multiplies the emissive colour (glTF leaves its units open)
};

struct MappedMaterial {
  shaders::MaterialParams params;  // its texture pointers point into `textures`
  float alpha = 1.0f;              // for LayeredMaterialShader::alpha / AlbedoNormalShader::alpha
  AlphaMode alpha_mode = AlphaMode::kOpaque;
  float alpha_cutoff = 0.5f;
  bool double_sided = false;                                     // also the shaders' `two_sided`
  std::vector<std::shared_ptr<const raster::Texture>> textures;  // owns every texture `params` refers to
  std::vector<std::string> warnings;
};

// Shares the textures made from one image for one role between materials (base colour, emissive, normal and
// occlusion; the baked material texture is per material). Bound to one Scene.
class MaterialTextureCache {
 public:
  enum class Role { kSrgbColor, kLinear };
  std::shared_ptr<const raster::Texture> Get(const SceneImage& image, int image_index, Role role);

 private:
  std::vector<std::shared_ptr<const raster::Texture>> srgb_, linear_;
};

// The Halo-layout material texel of one metallicRoughness texel (codes G = roughness, B = metallic) and the
// factors: (1, metallic_factor × B/255, 1, max((roughness_factor × G/255)², 0.05)).
glm::vec4 HaloMaterialTexel(uint8_t roughness_code, uint8_t metallic_code, float metallic_factor,
                            float roughness_factor);

// Beckmann m of a glTF roughness: max(roughness², 0.05).
float BeckmannFromGltfRoughness(float roughness);

// The mapping of Scene::materials[index] (must be valid). `cache` may be null (no sharing).
MappedMaterial MapSceneMaterial(const Scene& scene, int index, const MaterialMappingOptions& options = {},
                                MaterialTextureCache* cache = nullptr);

// Every material of the scene, in order, sharing textures between them.
std::vector<MappedMaterial> MapSceneMaterials(const Scene& scene, const MaterialMappingOptions& options = {});

}  // namespace xs::scenes
