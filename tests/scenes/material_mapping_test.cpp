// The glTF -> Halo material mapping (scenes/material_mapping.h) on hand-built SceneMaterial values:
// dielectric and metal factors, the roughness clamp, emissive strength, alpha modes, textures present, absent
// and broken, the baked Halo-layout material texture, texture sharing, and the mapped parameters under the
// layered shader.
#include "scenes/material_mapping.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

#include "shaders_cpp/pixel/layered_material_shader.h"

namespace xs::scenes {
namespace {

SceneImage Image2x2(std::vector<uint8_t> rgba) {
  SceneImage image;
  image.name = "img";
  image.pixels.width = 2;
  image.pixels.height = 2;
  image.pixels.pixels = std::move(rgba);
  return image;
}

Scene OneMaterial(const SceneMaterial& m) {
  Scene scene;
  scene.materials.push_back(m);
  return scene;
}

TEST(MaterialMapping, DielectricFactors) {
  SceneMaterial m;
  m.base_color_factor = {0.8f, 0.6f, 0.4f, 0.5f};
  m.metallic_factor = 0.0f;
  m.roughness_factor = 0.5f;
  m.alpha_mode = AlphaMode::kBlend;
  const MappedMaterial out = MapSceneMaterial(OneMaterial(m), 0);
  const shaders::MaterialParams& p = out.params;
  EXPECT_EQ(p.albedo, glm::vec3(0.8f, 0.6f, 0.4f));
  EXPECT_EQ(p.fresnel_color, glm::vec3(0.04f));
  EXPECT_EQ(p.albedo_blend, 0.0f);
  EXPECT_EQ(p.roughness, 0.25f);
  EXPECT_EQ(p.specular_coefficient, 0.25f);  // 1981 normalisation is 4× glTF's BRDF
  EXPECT_EQ(p.environment_contribution, 1.0f);
  EXPECT_EQ(p.material_texture_rule, shaders::MaterialTextureRule::kMetallicMultiply);
  EXPECT_EQ(shaders::ApplyMaterialTexture(p, shaders::MaterialSurface{}).diffuse_coefficient, 1.0f);
  EXPECT_EQ(p.albedo_texture, nullptr);
  EXPECT_EQ(p.material_texture, nullptr);
  EXPECT_EQ(p.normal_texture, nullptr);
  EXPECT_EQ(p.occlusion_texture, nullptr);
  EXPECT_EQ(p.emissive_texture, nullptr);
  EXPECT_TRUE(out.textures.empty());
  EXPECT_EQ(out.alpha, 0.5f);
  EXPECT_EQ(out.alpha_mode, AlphaMode::kBlend);
  EXPECT_TRUE(out.warnings.empty());
  MaterialMappingOptions halo_scale;
  halo_scale.specular_coefficient = 1.0f;
  EXPECT_EQ(MapSceneMaterial(OneMaterial(m), 0, halo_scale).params.specular_coefficient, 1.0f);
}

TEST(MaterialMapping, UnlitIsTheBaseColourAsEmissionAtTheStatedLuminance) {
  SceneMaterial m;
  m.base_color_factor = {0.5f, 0.25f, 1.0f, 1.0f};
  m.metallic_factor = 0.0f;
  m.unlit = true;
  const shaders::MaterialParams p = MapSceneMaterial(OneMaterial(m), 0).params;
  EXPECT_EQ(p.self_illum_color, glm::vec3(500.0f, 250.0f, 1000.0f));  // x 1000 cd/m^2
  EXPECT_EQ(p.self_illum_intensity, 1.0f);
  EXPECT_EQ(p.albedo, glm::vec3(0.0f));
  EXPECT_EQ(p.specular_coefficient, 0.0f);
  EXPECT_EQ(p.environment_contribution, 0.0f);
  EXPECT_EQ(shaders::ApplyMaterialTexture(p, shaders::MaterialSurface{}).diffuse_coefficient, 0.0f);
}

TEST(MaterialMapping, MetalHasNoDiffuseAndF0IsTheAlbedo) {
  SceneMaterial m;
  m.base_color_factor = {0.9f, 0.7f, 0.3f, 1.0f};
  m.metallic_factor = 1.0f;
  m.roughness_factor = 0.3f;
  const shaders::MaterialParams p = MapSceneMaterial(OneMaterial(m), 0).params;
  const shaders::EffectiveMaterialCoefficients k =
      shaders::ApplyMaterialTexture(p, shaders::MaterialSurface{});
  EXPECT_EQ(k.diffuse_coefficient, 0.0f);
  EXPECT_EQ(k.albedo_blend, 1.0f);  // F0 = lerp(0.04, albedo, 1) = albedo
  EXPECT_NEAR(p.roughness, 0.09f, 1e-7f);
  m.metallic_factor = 0.25f;  // half-way metal: diffuse 0.75
  EXPECT_EQ(shaders::ApplyMaterialTexture(MapSceneMaterial(OneMaterial(m), 0).params, {}).diffuse_coefficient,
            0.75f);
}

TEST(MaterialMapping, RoughnessClampAtTheHaloFloor) {
  EXPECT_EQ(BeckmannFromGltfRoughness(0.0f), 0.05f);
  EXPECT_EQ(BeckmannFromGltfRoughness(0.2f), 0.05f);  // 0.04 < 0.05
  EXPECT_NEAR(BeckmannFromGltfRoughness(0.25f), 0.0625f, 1e-8f);
  EXPECT_EQ(BeckmannFromGltfRoughness(1.0f), 1.0f);
  SceneMaterial m;
  m.roughness_factor = 0.1f;
  EXPECT_EQ(MapSceneMaterial(OneMaterial(m), 0).params.roughness, 0.05f);
}

TEST(MaterialMapping, EmissiveStrengthAndScale) {
  SceneMaterial m;
  m.emissive_factor = {1.0f, 0.5f, 0.25f};
  m.emissive_strength = 4.0f;
  shaders::MaterialParams p = MapSceneMaterial(OneMaterial(m), 0).params;
  EXPECT_EQ(p.self_illum_color, glm::vec3(4.0f, 2.0f, 1.0f));
  EXPECT_EQ(p.self_illum_intensity, 1.0f);
  MaterialMappingOptions o;
  o.emissive_scale = 2.0f;
  p = MapSceneMaterial(OneMaterial(m), 0, o).params;
  EXPECT_EQ(p.self_illum_color, glm::vec3(8.0f, 4.0f, 2.0f));
}

TEST(MaterialMapping, AlphaModesAndSidedness) {
  SceneMaterial m;
  m.base_color_factor.a = 0.3f;
  MappedMaterial out = MapSceneMaterial(OneMaterial(m), 0);
  EXPECT_EQ(out.alpha, 1.0f);  // OPAQUE
  EXPECT_FALSE(out.params.albedo_texture_alpha);
  EXPECT_FALSE(out.double_sided);
  m.alpha_mode = AlphaMode::kMask;
  m.alpha_cutoff = 0.7f;
  m.double_sided = true;
  out = MapSceneMaterial(OneMaterial(m), 0);
  EXPECT_EQ(out.alpha, 0.3f);
  EXPECT_TRUE(out.params.albedo_texture_alpha);
  EXPECT_EQ(out.alpha_cutoff, 0.7f);
  EXPECT_EQ(out.alpha_mode, AlphaMode::kMask);
  EXPECT_TRUE(out.double_sided);
}

// Every texture slot filled, with samplers, texcoord sets and a transform.
Scene TexturedScene() {
  Scene scene;
  scene.images.push_back(Image2x2({255, 128, 0, 255, 0, 0, 0, 128, 10, 20, 30, 40, 50, 60, 70, 80}));  // base
  // metallicRoughness: G = roughness, B = metallic (R, A unused)
  scene.images.push_back(Image2x2({9, 128, 255, 9, 9, 0, 0, 9, 9, 255, 64, 9, 9, 51, 200, 9}));
  scene.images.push_back(Image2x2({128, 128, 255, 255, 200, 128, 220, 255, 128, 60, 220, 255, 0, 0, 0, 0}));
  scene.images.push_back(Image2x2({0, 0, 0, 255, 255, 0, 0, 255, 100, 0, 0, 255, 200, 0, 0, 255}));  // occl.
  SceneSampler nearest_clamp;
  nearest_clamp.mag_filter = GltfFilter::kNearest;
  nearest_clamp.min_filter = GltfFilter::kNearest;
  nearest_clamp.wrap_s = GltfWrap::kClampToEdge;
  nearest_clamp.wrap_t = GltfWrap::kMirroredRepeat;
  scene.samplers.push_back(nearest_clamp);
  SceneMaterial m;
  m.name = "textured";
  m.metallic_factor = 0.5f;
  m.roughness_factor = 1.0f;
  m.base_color_texture.image = 0;
  m.base_color_texture.sampler = 0;
  m.metallic_roughness_texture.image = 1;
  m.metallic_roughness_texture.texcoord = 1;
  m.normal_texture.image = 2;
  m.normal_texture.scale = 0.75f;
  m.normal_texture.transform.offset = {0.5f, 0.25f};
  m.occlusion_texture.image = 3;
  m.occlusion_texture.scale = 0.6f;
  m.emissive_factor = {1.0f, 1.0f, 1.0f};
  m.emissive_texture.image = 0;
  scene.materials.push_back(m);
  return scene;
}

TEST(MaterialMapping, TexturesPresent) {
  const Scene scene = TexturedScene();
  std::vector<MappedMaterial> kept;
  kept.push_back(MapSceneMaterial(scene, 0));  // moved: the pointers must stay valid
  const MappedMaterial& out = kept.front();
  const shaders::MaterialParams& p = out.params;
  EXPECT_TRUE(out.warnings.empty());
  ASSERT_NE(p.albedo_texture, nullptr);
  ASSERT_NE(p.material_texture, nullptr);
  ASSERT_NE(p.normal_texture, nullptr);
  ASSERT_NE(p.occlusion_texture, nullptr);
  ASSERT_NE(p.emissive_texture, nullptr);
  EXPECT_EQ(p.albedo_texture, p.emissive_texture);  // same image, same sRGB role: shared
  EXPECT_EQ(out.textures.size(), 5u);
  // Base colour: PWL gamma on RGB, linear alpha, as the unlit path; normal and occlusion linear.
  EXPECT_EQ(p.albedo_texture->signs[0], raster::TextureSign::kGamma);
  EXPECT_EQ(p.albedo_texture->signs[2], raster::TextureSign::kGamma);
  EXPECT_EQ(p.albedo_texture->signs[3], raster::TextureSign::kUnsigned);
  EXPECT_EQ(p.normal_texture->signs[0], raster::TextureSign::kUnsigned);
  EXPECT_EQ(p.occlusion_texture->signs[0], raster::TextureSign::kUnsigned);
  EXPECT_GT(p.albedo_texture->LevelCount(), 1u);
  // Samplers, sets and transforms.
  EXPECT_EQ(p.albedo_sampler.mag_filter, raster::TextureFilter::kPoint);
  EXPECT_EQ(p.albedo_sampler.address_u, raster::AddressMode::kClampToEdge);
  EXPECT_EQ(p.albedo_sampler.address_v, raster::AddressMode::kMirroredRepeat);
  EXPECT_EQ(p.normal_sampler.mag_filter, raster::TextureFilter::kLinear);  // glTF default sampler
  EXPECT_EQ(p.material_uv.set, 1);
  EXPECT_EQ(p.albedo_uv.set, 0);
  const glm::vec3 moved = p.normal_uv.transform * glm::vec3(0.0f, 0.0f, 1.0f);
  EXPECT_EQ(moved, glm::vec3(0.5f, 0.25f, 1.0f));
  EXPECT_EQ(p.normal_scale, 0.75f);
  EXPECT_EQ(p.occlusion_strength, 0.6f);
  // With a material texture the params' channels are 1 (the texel carries metallic and m).
  EXPECT_EQ(p.albedo_blend, 1.0f);
  EXPECT_EQ(p.roughness, 1.0f);
  // The baked texels: (1, metallic_factor × B/255, 1, max((G/255)², 0.05)) as round(255 x) codes.
  const uint8_t g[4] = {128, 0, 255, 51}, b[4] = {255, 0, 64, 200};
  for (uint32_t i = 0; i < 4; ++i) {
    const std::array<float, 4> t = raster::FetchTexel(*p.material_texture, 0, 0, i % 2, i / 2, false);
    const double metal = 0.5 * b[i] / 255.0, rough = g[i] / 255.0;
    const double m = std::max(rough * rough, 0.05);
    EXPECT_EQ(t[0], 1.0f) << i;
    EXPECT_FLOAT_EQ(t[1], static_cast<float>(std::round(255.0 * metal) / 255.0)) << i;
    EXPECT_EQ(t[2], 1.0f) << i;
    EXPECT_FLOAT_EQ(t[3], static_cast<float>(std::round(255.0 * m) / 255.0)) << i;
  }
  EXPECT_EQ(shaders::ApplyMaterialTexture(p, shaders::MaterialSurface{}).diffuse_coefficient, 0.0f);
}

TEST(MaterialMapping, HaloMaterialTexel) {
  const glm::vec4 t = HaloMaterialTexel(51, 255, 0.5f, 1.0f);  // roughness 0.2 -> 0.04 -> floor 0.05
  EXPECT_EQ(t, glm::vec4(1.0f, 0.5f, 1.0f, 0.05f));
  const glm::vec4 u = HaloMaterialTexel(255, 0, 1.0f, 0.5f);  // roughness 0.5 -> 0.25
  EXPECT_EQ(u, glm::vec4(1.0f, 0.0f, 1.0f, 0.25f));
}

TEST(MaterialMapping, BrokenReferencesAreIgnoredWithAWarning) {
  Scene scene = TexturedScene();
  scene.materials[0].normal_texture.image = 9;        // out of range
  scene.images[1].pixels = core::ImageRgba8{};        // metallicRoughness image failed to decode
  scene.materials[0].occlusion_texture.texcoord = 2;  // unsupported set
  const MappedMaterial out = MapSceneMaterial(scene, 0);
  EXPECT_EQ(out.params.normal_texture, nullptr);
  EXPECT_EQ(out.params.material_texture, nullptr);
  EXPECT_EQ(out.params.albedo_blend, 0.5f);  // factors only
  EXPECT_EQ(out.params.roughness, 1.0f);
  EXPECT_NE(out.params.occlusion_texture, nullptr);
  EXPECT_EQ(out.params.occlusion_uv.set, 0);
  EXPECT_EQ(out.warnings.size(), 3u);
}

TEST(MaterialMapping, MaterialsShareImageTextures) {
  Scene scene = TexturedScene();
  scene.materials.push_back(scene.materials[0]);
  scene.materials[1].emissive_texture.image = -1;
  const std::vector<MappedMaterial> all = MapSceneMaterials(scene);
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[0].params.albedo_texture, all[1].params.albedo_texture);
  EXPECT_EQ(all[0].params.normal_texture, all[1].params.normal_texture);
  EXPECT_NE(all[0].params.material_texture, all[1].params.material_texture);  // baked per material
  EXPECT_EQ(all[1].params.emissive_texture, nullptr);
}

// Under constant radiance L with no tables, environment or lights, a dielectric reflects albedo · L (the
// white furnace, diffuse coefficient 1) and a metal nothing (no diffuse; its specular needs tables or
// lights).
TEST(MaterialMapping, MappedParamsUnderTheLayeredShader) {
  for (const float metallic : {0.0f, 1.0f}) {
    SceneMaterial m;
    m.base_color_factor = {0.5f, 0.25f, 1.0f, 1.0f};
    m.metallic_factor = metallic;
    const MappedMaterial mapped = MapSceneMaterial(OneMaterial(m), 0);
    shaders::MaterialLighting lighting;
    lighting.sh[0] = glm::vec3(static_cast<float>(2.0 * 2.0 * std::sqrt(std::numbers::pi)));  // L = 2
    shaders::MaterialSurface s;
    s.eye = glm::vec3(0.3f, 0.0f, 2.0f);
    const glm::vec3 c = shaders::EvaluateLayeredMaterial(mapped.params, lighting, s);
    const glm::vec3 expected = metallic == 0.0f ? 2.0f * glm::vec3(0.5f, 0.25f, 1.0f) : glm::vec3(0.0f);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(c[i], expected[i], 1e-6f) << metallic;
  }
}

}  // namespace
}  // namespace xs::scenes
