#include "scenes/material_mapping.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <utility>

#include "raster/decoded_texels.h"
#include "scenes/unlit_draw.h"
#include "shaders_cpp/math/cook_torrance.h"

namespace xs::scenes {
namespace {

raster::Texture LinearTexture(const SceneImage& image) {
  raster::Texture texture =
      raster::MakeTexture2DFromRgba8(image.pixels.pixels, static_cast<uint32_t>(image.pixels.width),
                                     static_cast<uint32_t>(image.pixels.height), true);
  raster::PrepareDecodedTexels(texture);
  return texture;
}

bool ImageUsable(const Scene& scene, int index) {
  if (index < 0 || static_cast<size_t>(index) >= scene.images.size()) return false;
  const core::ImageRgba8& px = scene.images[static_cast<size_t>(index)].pixels;
  return px.width > 0 && px.height > 0 &&
         px.pixels.size() == static_cast<size_t>(px.width) * static_cast<size_t>(px.height) * 4u;
}

uint8_t Code(float x) {
  const float c = std::round(std::clamp(x, 0.0f, 1.0f) * 255.0f);
  return static_cast<uint8_t>(c);
}

}  // namespace

std::shared_ptr<const raster::Texture> MaterialTextureCache::Get(const SceneImage& image, int image_index,
                                                                 Role role) {
  auto& slots = role == Role::kSrgbColor ? srgb_ : linear_;
  const auto i = static_cast<size_t>(image_index);
  if (slots.size() <= i) slots.resize(i + 1);
  if (!slots[i])
    slots[i] = std::make_shared<const raster::Texture>(role == Role::kSrgbColor ? UnlitBaseColorTexture(image)
                                                                                : LinearTexture(image));
  return slots[i];
}

float BeckmannFromGltfRoughness(float roughness) {
  return std::max(roughness * roughness, shaders::kBeckmannMinRoughness);  // §4.1 floor
}

glm::vec4 HaloMaterialTexel(uint8_t roughness_code, uint8_t metallic_code, float metallic_factor,
                            float roughness_factor) {
  const float metallic = metallic_factor * (static_cast<float>(metallic_code) / 255.0f);
  const float roughness = roughness_factor * (static_cast<float>(roughness_code) / 255.0f);
  return glm::vec4(1.0f, metallic, 1.0f, BeckmannFromGltfRoughness(roughness));
}

MappedMaterial MapSceneMaterial(const Scene& scene, int index, const MaterialMappingOptions& options,
                                MaterialTextureCache* cache) {
  if (index < 0 || static_cast<size_t>(index) >= scene.materials.size()) {
    std::fprintf(stderr, "MapSceneMaterial: material %d of %zu\n", index, scene.materials.size());
    std::abort();
  }
  MaterialTextureCache local_cache;
  MaterialTextureCache& textures = cache != nullptr ? *cache : local_cache;
  const SceneMaterial& m = scene.materials[static_cast<size_t>(index)];
  MappedMaterial out;
  shaders::MaterialParams& p = out.params;
  out.alpha_mode = m.alpha_mode;
  out.alpha_cutoff = m.alpha_cutoff;
  out.double_sided = m.double_sided;
  out.alpha = m.alpha_mode == AlphaMode::kOpaque ? 1.0f : m.base_color_factor.a;

  // Resolves one reference: nullptr if absent (warning if it pointed at an unusable image).
  const auto use = [&](const SceneTextureRef& ref, const char* what, MaterialTextureCache::Role role,
                       raster::SamplerState& sampler,
                       shaders::MaterialUv& uv) -> std::shared_ptr<const raster::Texture> {
    if (!ref.present()) return nullptr;
    if (!ImageUsable(scene, ref.image)) {
      out.warnings.push_back("material '" + m.name + "': " + what + " refers to missing or empty image " +
                             std::to_string(ref.image) + "; ignored");
      return nullptr;
    }
    const SceneSampler* s = ref.sampler >= 0 && static_cast<size_t>(ref.sampler) < scene.samplers.size()
                                ? &scene.samplers[static_cast<size_t>(ref.sampler)]
                                : nullptr;
    sampler = UnlitSampler(s);
    uv.set = ref.texcoord == 1 ? 1 : 0;
    if (ref.texcoord != 0 && ref.texcoord != 1)
      out.warnings.push_back("material '" + m.name + "': " + what + " uses TEXCOORD_" +
                             std::to_string(ref.texcoord) + "; only 0 and 1 reach the shader, using 0");
    uv.transform = UvTransformMatrix(ref.transform);
    std::shared_ptr<const raster::Texture> t =
        textures.Get(scene.images[static_cast<size_t>(ref.image)], ref.image, role);
    out.textures.push_back(t);
    return t;
  };

  // Base colour and metalness (F0 = lerp(0.04, albedo, metallic)).
  p.albedo = glm::vec3(m.base_color_factor);
  p.albedo_texture = use(m.base_color_texture, "baseColorTexture", MaterialTextureCache::Role::kSrgbColor,
                         p.albedo_sampler, p.albedo_uv)
                         .get();
  p.albedo_texture_alpha = m.alpha_mode != AlphaMode::kOpaque;
  p.fresnel_color = glm::vec3(0.04f);
  p.material_texture_rule = shaders::MaterialTextureRule::kMetallicMultiply;
  p.diffuse_coefficient = 1.0f;
  p.specular_coefficient = options.specular_coefficient;
  p.environment_contribution = 1.0f;
  p.albedo_blend = m.metallic_factor;
  p.roughness = BeckmannFromGltfRoughness(m.roughness_factor);

  const SceneTextureRef& mr = m.metallic_roughness_texture;
  if (mr.present() && !ImageUsable(scene, mr.image)) {
    out.warnings.push_back("material '" + m.name +
                           "': metallicRoughnessTexture refers to missing or empty image " +
                           std::to_string(mr.image) + "; ignored");
  } else if (mr.present()) {
    const core::ImageRgba8& src = scene.images[static_cast<size_t>(mr.image)].pixels;
    std::vector<uint8_t> codes(src.pixels.size());
    for (size_t i = 0; i < src.pixels.size(); i += 4) {
      const glm::vec4 t =
          HaloMaterialTexel(src.pixels[i + 1], src.pixels[i + 2], m.metallic_factor, m.roughness_factor);
      for (int c = 0; c < 4; ++c) codes[i + static_cast<size_t>(c)] = Code(t[c]);
    }
    raster::Texture material = raster::MakeTexture2DFromRgba8(codes, static_cast<uint32_t>(src.width),
                                                              static_cast<uint32_t>(src.height), true);
    raster::PrepareDecodedTexels(material);
    auto tex = std::make_shared<const raster::Texture>(std::move(material));
    const SceneSampler* s = mr.sampler >= 0 && static_cast<size_t>(mr.sampler) < scene.samplers.size()
                                ? &scene.samplers[static_cast<size_t>(mr.sampler)]
                                : nullptr;
    p.material_sampler = UnlitSampler(s);
    p.material_uv.set = mr.texcoord == 1 ? 1 : 0;
    p.material_uv.transform = UvTransformMatrix(mr.transform);
    p.material_texture = tex.get();
    out.textures.push_back(std::move(tex));
    p.albedo_blend = 1.0f;  // the texel carries metallic_factor × B
    p.roughness = 1.0f;     // and m
  }

  p.normal_texture = use(m.normal_texture, "normalTexture", MaterialTextureCache::Role::kLinear,
                         p.normal_sampler, p.normal_uv)
                         .get();
  p.normal_scale = m.normal_texture.scale;
  p.occlusion_texture = use(m.occlusion_texture, "occlusionTexture", MaterialTextureCache::Role::kLinear,
                            p.occlusion_sampler, p.occlusion_uv)
                            .get();
  p.occlusion_strength = m.occlusion_texture.scale;
  p.emissive_texture = use(m.emissive_texture, "emissiveTexture", MaterialTextureCache::Role::kSrgbColor,
                           p.emissive_sampler, p.emissive_uv)
                           .get();
  p.self_illum_color = m.emissive_factor * (m.emissive_strength * options.emissive_scale);
  p.self_illum_intensity = 1.0f;
  if (m.unlit) {
    // KHR_materials_unlit: the base colour (factor x texture) as emitted radiance, nothing reflected.
    p.emissive_texture = p.albedo_texture;
    p.emissive_sampler = p.albedo_sampler;
    p.emissive_uv = p.albedo_uv;
    p.self_illum_color = glm::vec3(m.base_color_factor) * kUnlitLuminanceCdM2;
    p.albedo = glm::vec3(0.0f);
    p.diffuse_coefficient = 0.0f;
    p.specular_coefficient = 0.0f;
    p.environment_contribution = 0.0f;
    p.material_texture = nullptr;  // its texel would bring the specular coefficients back
  }
  return out;
}

std::vector<MappedMaterial> MapSceneMaterials(const Scene& scene, const MaterialMappingOptions& options) {
  MaterialTextureCache cache;
  std::vector<MappedMaterial> out;
  out.reserve(scene.materials.size());
  for (size_t i = 0; i < scene.materials.size(); ++i)
    out.push_back(MapSceneMaterial(scene, static_cast<int>(i), options, &cache));
  return out;
}

}  // namespace xs::scenes
