// The layered material on lanes (shaders_cpp/math/material_lanes.h) against the scalar
// EvaluateLayeredMaterial lane by lane, bit for bit, on every Highway target compiled in, over random and
// edge inputs (±0, denormals, huge, tiny, ±Inf, NaN): SH and zero SH, area tables (lanes path) or none, 0–3
// punctual lights of every kind and both distance laws, both texture rules, both Fresnel models, the clamp
// on and off, G-buffer normals decoded on lanes, shipped light-map texels. And the two shaders that use it
// (LayeredMaterialShader, LightOnlyShader) against the scalar per-lane evaluation they ran before, textures,
// G-buffer (images and their per-block copy) and float light-map pages included.
#include "shaders_cpp/math/material_lanes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "hwy/targets.h"
#include "raster/texture.h"
#include "shaders_cpp/pixel/gbuffer_view.h"
#include "shaders_cpp/pixel/layered_material_shader.h"
#include "shaders_cpp/pixel/light_only_shader.h"
#include "shaders_cpp/pixel/lightmap_sampling.h"
#include "tests/shaders_cpp/shader_input_gen.h"

namespace xs::shaders {
namespace {

using shader_test::Bits;
using shader_test::Gen;
using shader_test::RandomLight;

MaterialParams RandomParams(Gen& g) {
  MaterialParams p;
  p.albedo = g.Vec(0.0f, 1.0f);
  p.diffuse_coefficient = g.Value(0.0f, 1.0f);
  p.specular_coefficient = g.Coin() ? 0.0f : g.Value(0.0f, 1.0f);
  p.albedo_blend = g.Value(0.0f, 1.0f);
  p.environment_contribution = g.Value(0.0f, 1.0f);
  p.roughness = g.Value(0.0f, 1.0f);
  p.fresnel_color = g.Vec(0.0f, 1.0f);
  p.area_contribution = g.Value(0.0f, 2.0f);
  p.analytical_contribution = g.Value(0.0f, 2.0f);
  p.self_illum_color = g.Vec(0.0f, 4.0f);
  p.self_illum_intensity = g.Coin() ? 0.0f : g.Value(0.0f, 3.0f);
  p.material_texture_rule =
      g.Coin() ? MaterialTextureRule::kHaloReplace : MaterialTextureRule::kMetallicMultiply;
  p.cook_torrance.clamp_to_vertex_n_dot_l = g.Coin();
  p.cook_torrance.fresnel = g.Coin() ? FresnelModel::kDielectricFromF0 : FresnelModel::kSchlick;
  p.area_specular.apply_r_dot_l = g.Int(0, 3) != 0;
  const glm::vec3 d(g.Uniform(-1, 1), g.Uniform(-1, 1), g.Uniform(-1, 1));
  p.area_specular.dominant_light = glm::dot(d, d) > 1e-6f ? glm::normalize(d) : glm::vec3(0, 0, 1);
  p.exposure = g.Value(1e-4f, 4.0f);
  return p;
}

// One block's surfaces; lane 0 of some blocks sits on a light or on the eye, lane 1 has v ∥ n.
void RandomSurfaces(Gen& g, const MaterialLighting& lighting, MaterialSurface s[kMaterialLanes]) {
  const glm::vec3 eye = g.Vec(-6.0f, 6.0f);
  const bool has_texel = g.Coin();
  for (int lane = 0; lane < kMaterialLanes; ++lane) {
    MaterialSurface& x = s[lane];
    x.position = g.Vec(-4.0f, 4.0f);
    x.normal = g.Int(0, 20) == 0 ? glm::vec3(0.0f) : g.Vec(-1.0f, 1.0f);
    x.vertex_normal = g.Vec(-1.0f, 1.0f);
    x.eye = eye;
    x.albedo_texel = g.Vec(0.0f, 1.0f);
    if (g.Coin()) x.complete_albedo = g.Vec(0.0f, 1.0f);
    x.has_material_texel = has_texel;
    x.material_texel = glm::vec4(g.Vec(0.0f, 1.0f), g.Value(0.0f, 1.0f));
    x.occlusion = g.Value(0.0f, 1.0f);
    x.self_illum_texel = g.Vec(0.0f, 1.0f);
    x.prt_ratio = g.Value(-0.2f, 1.2f);
    x.specular_occlusion = g.Value(0.0f, 1.2f);
    x.light_visibility = g.Value(0.0f, 1.0f);
  }
  if (!lighting.lights.empty() && g.Int(0, 3) == 0) s[0].position = lighting.lights[0].position;
  if (g.Int(0, 3) == 0) s[2].position = eye;
  if (g.Int(0, 3) == 0) s[1].normal = s[1].eye - s[1].position;  // v parallel to n: the frame's helper axis
}

// A shipped light-map texel; one in eight has a zero linear band (the dominant direction's fallback).
MaterialLightmapTexel RandomLightmapTexel(Gen& g) {
  MaterialLightmapTexel t;
  const bool flat = g.Int(0, 7) == 0;
  for (size_t i = 0; i < 4; ++i) t.shipped.linear[i] = i > 0 && flat ? glm::vec3(0.0f) : g.Vec(-1.0f, 1.0f);
  t.shipped.dominant_intensity = g.Vec(0.0f, 2.0f);
  return t;
}

// Tables with random texels (the lanes evaluate whatever the tables hold).
AreaSpecularTables RandomTables(Gen& g) {
  AreaSpecularTables t;
  t.view_count = g.Int(1, 16);
  t.roughness_count = g.Int(1, 8);
  t.texels.resize(static_cast<size_t>(t.view_count * t.roughness_count * kAreaSpecularFloatsPerTexel));
  for (float& x : t.texels) x = g.Uniform(-1.0f, 2.0f);
  return t;
}

void ExpectSameBits(float want, float got, const char* what, int block, int lane, int c) {
  if (std::isnan(want) && std::isnan(got)) return;  // which NaN propagates is not specified
  ASSERT_EQ(Bits(want), Bits(got)) << what << " block " << block << " lane " << lane << " channel " << c
                                   << ": " << want << " vs " << got;
}

// A small mipmapped cube with random texels (the environment term stays per lane in scalar code).
raster::Texture RandomCube(Gen& g) {
  std::vector<float> face;
  for (int i = 0; i < 8 * 8; ++i)
    face.insert(face.end(), {g.Uniform(0, 4), g.Uniform(0, 4), g.Uniform(0, 4), g.Uniform(0, 1)});
  return raster::MakeCubeFromF32(raster::TextureFormat::k_32_32_32_32_FLOAT,
                                 {face, face, face, face, face, face}, 8, true);
}

void RunKernelCases(bool edges, uint32_t seed) {
  Gen cube_gen{std::mt19937(seed + 100)};
  const raster::Texture cube = RandomCube(cube_gen);
  const std::vector<int64_t> targets = hwy::SupportedAndGeneratedTargets();
  ASSERT_GE(targets.size(), 2u);
  for (const int64_t target : targets) {
    hwy::SetSupportedTargetsForTest(target);
    Gen g{std::mt19937(seed), edges};
    int nonzero = 0;
    for (int block = 0; block < 3000; ++block) {
      const MaterialParams p = RandomParams(g);
      MaterialLighting lighting;
      const AreaSpecularTables tables = RandomTables(g);
      if (g.Coin())
        for (glm::vec3& c : lighting.sh) c = g.Vec(-1.0f, 1.0f);
      if (g.Coin()) lighting.area_tables = &tables;
      if (g.Int(0, 3) == 0) {
        lighting.environment = &cube;
        lighting.environment_sampler.min_filter = raster::TextureFilter::kLinear;
        lighting.environment_sampler.mag_filter = raster::TextureFilter::kLinear;
        lighting.environment_sampler.mip_filter = raster::MipFilter::kLinear;
      }
      for (int i = g.Int(0, 3); i > 0; --i) lighting.lights.push_back(RandomLight(g));
      lighting.attenuation =
          g.Coin() ? DistanceAttenuation::kInverseSquareRangeWindow : DistanceAttenuation::kInverseSquare;
      MaterialSurface s[kMaterialLanes];
      RandomSurfaces(g, lighting, s);
      MaterialSurfaceBlock b;
      b.eye = s[0].eye;
      b.has_material_texel = s[0].has_material_texel;
      b.decode_gbuffer_normal = g.Int(0, 3) == 0;
      b.lightmap = g.Int(0, 2) == 0;  // shipped light-map texels replace the probe and the PRT terms
      if (b.lightmap)
        for (MaterialSurface& x : s) x.lightmap = RandomLightmapTexel(g);
      for (int lane = 0; lane < kMaterialLanes; ++lane) b.Set(lane, p, s[lane]);
      if (b.decode_gbuffer_normal) {  // the lanes decode; the reference gets the decoded normal
        for (int lane = 0; lane < kMaterialLanes; ++lane) {
          const glm::vec3 rgb = g.Vec(0.0f, 1.0f);
          for (int c = 0; c < 3; ++c) b.normal[c][lane] = rgb[c];
          s[lane].normal = DecodeGBufferNormal(rgb, s[lane].vertex_normal);
        }
      }
      const uint32_t lanes = g.Coin() ? 0xffffu : static_cast<uint32_t>(g.rng()) & 0xffffu;
      float rgb[3][kMaterialLanes];
      EvaluateLayeredMaterialBlock(p, MaterialLightingRef::Of(lighting), b, lanes, rgb);
      for (int lane = 0; lane < kMaterialLanes; ++lane) {
        if ((lanes & (1u << lane)) == 0) continue;
        const glm::vec3 want = EvaluateLayeredMaterial(p, lighting, s[lane]);
        nonzero += want != glm::vec3(0.0f);
        for (int c = 0; c < 3; ++c)
          ExpectSameBits(want[c], rgb[c][lane], hwy::TargetName(target), block, lane, c);
      }
    }
    EXPECT_GT(nonzero, 10000) << hwy::TargetName(target);  // the comparison is not of zeros
  }
  hwy::SetSupportedTargetsForTest(0);
}

TEST(MaterialLanes, EqualsTheScalarMaterialOnRandomInputsOnEveryTarget) { RunKernelCases(false, 21); }
TEST(MaterialLanes, EqualsTheScalarMaterialOnEdgeInputsOnEveryTarget) { RunKernelCases(true, 22); }

core::ImageRgba32f RandomImage(Gen& g, int w, int h) {
  core::ImageRgba32f image;
  image.width = w;
  image.height = h;
  for (int i = 0; i < w * h; ++i)
    image.pixels.insert(image.pixels.end(),
                        {g.Uniform(0, 1), g.Uniform(0, 1), g.Uniform(0, 1), g.Uniform(0, 1)});
  return image;
}

GBufferBlocks BlocksOf(const core::ImageRgba32f& albedo, const core::ImageRgba32f& normal) {
  GBufferBlocks blocks;
  InitGBufferBlocks(albedo, normal, blocks);
  FillGBufferBlockRows(albedo, normal, 0, blocks.blocks_y, blocks);
  return blocks;
}

raster::Texture RandomTexture(Gen& g) {
  std::vector<float> texels;
  for (int i = 0; i < 16 * 16; ++i)
    texels.insert(texels.end(), {g.Uniform(0, 1), g.Uniform(0, 1), g.Uniform(0, 1), g.Uniform(0.05f, 1)});
  return raster::MakeTexture2DFromF32(raster::TextureFormat::k_32_32_32_32_FLOAT, texels, 16, 16, true);
}

raster::PixelInputs RandomInputs(Gen& g, int i) {
  raster::PixelInputs in{};
  in.varying_count = kLayeredMaterialVaryingCount;
  for (int v = 0; v < kLayeredMaterialVaryingCount; ++v)
    for (int c = 0; c < 4; ++c)
      for (int lane = 0; lane < raster::kBlockLanes; ++lane) in.varyings[v][c][lane] = g.Uniform(-2.0f, 2.0f);
  for (int lane = 0; lane < raster::kBlockLanes; ++lane) {
    if (i % 3 == 0) in.varyings[kLayeredMaterialTangentVarying][3][lane] = 0.0f;  // derived tangent frame
    in.varyings[kLayeredMaterialUvVarying][0][lane] =
        0.3f + 0.02f * static_cast<float>(raster::LaneX(lane)) + g.Uniform(0, 0.01f);
    in.varyings[kLayeredMaterialUvVarying][1][lane] = 0.4f + 0.03f * static_cast<float>(raster::LaneY(lane));
    in.x_px[lane] = static_cast<float>(raster::LaneX(lane) + 4 * (i % 2)) + 0.5f;
    in.y_px[lane] = static_cast<float>(raster::LaneY(lane) + 4 * (i / 2 % 2)) + 0.5f;
  }
  in.live_mask = i % 5 == 0 ? 0xffffu : static_cast<uint32_t>(g.rng()) & 0xffffu;
  in.front_facing = g.Coin();
  return in;
}

// LayeredMaterialShader::Shade as it was before the lanes (one lane at a time), for the live lanes.
glm::vec3 ScalarLayeredLane(const LayeredMaterialShader& sh, const raster::PixelInputs& in, int lane,
                            float* alpha) {
  QuadTextureSet set;
  set.albedo = sh.gbuffer.albedo == nullptr;
  set.normal = sh.gbuffer.normal == nullptr;
  bool sh_zero = true;
  for (const glm::vec3& c : sh.lighting.sh) sh_zero = sh_zero && c == glm::vec3(0.0f);
  set.occlusion = !sh_zero || sh.lighting.area_tables != nullptr || sh.lighting.environment != nullptr ||
                  sh.lightmap != nullptr;
  set.emissive = sh.params.self_illum_intensity != 0.0f;
  MaterialSurface surfaces[4];
  float albedo_alpha[4];
  LayeredMaterialQuadSurfaces(sh.params, in, lane / 4, sh.eye, sh.two_sided, set, surfaces, albedo_alpha);
  MaterialSurface& s = surfaces[lane % 4];
  if (sh.gbuffer.albedo)
    s.complete_albedo = glm::vec3(GBufferTexel(*sh.gbuffer.albedo, in.x_px[lane], in.y_px[lane]));
  if (sh.gbuffer.normal)
    s.normal = DecodeGBufferNormal(glm::vec3(GBufferTexel(*sh.gbuffer.normal, in.x_px[lane], in.y_px[lane])),
                                   s.vertex_normal);
  if (sh.lightmap != nullptr) {
    const auto& uv = in.varyings[kLayeredMaterialUvVarying];
    s.lightmap = sh.lightmap->Sample(uv[2][lane], uv[3][lane]);
  }
  *alpha = sh.alpha * albedo_alpha[lane % 4];
  return EvaluateLayeredMaterial(sh.params, sh.lighting, s);
}

// A float light-map page with random texels (shipped layout), and a source that samples it through
// LightmapPageSource's default SampleBlock (per lane).
FloatLightmapPage RandomLightmapPage(Gen& g) {
  FloatLightmapPage page;
  page.width = static_cast<uint32_t>(g.Int(1, 9));
  page.height = static_cast<uint32_t>(g.Int(1, 9));
  for (size_t k = 0; k < page.shipped.size(); ++k) {
    page.shipped[k].resize(size_t{page.width} * page.height);
    for (float& x : page.shipped[k]) x = k < 12 ? g.Value(-1.0f, 1.0f) : g.Value(0.0f, 2.0f);
  }
  return page;
}
class PerLaneLightmapSource final : public LightmapPageSource {
 public:
  explicit PerLaneLightmapSource(const FloatLightmapPage& page) : page_(page) {}
  MaterialLightmapTexel Sample(float u, float v) const override { return page_.Sample(u, v); }

 private:
  const FloatLightmapPage& page_;
};

TEST(MaterialLanes, LayeredMaterialShaderLiveLanesEqualTheScalarShaderOnEveryTarget) {
  Gen g{std::mt19937(23)};
  const core::ImageRgba32f gb_albedo = RandomImage(g, 8, 8), gb_normal = RandomImage(g, 8, 8);
  const GBufferBlocks gb_blocks = BlocksOf(gb_albedo, gb_normal);
  const raster::Texture albedo = RandomTexture(g), normal = RandomTexture(g), material = RandomTexture(g);
  const raster::Texture occlusion = RandomTexture(g), emissive = RandomTexture(g);
  const AreaSpecularTables tables = RandomTables(g);
  const std::vector<int64_t> targets = hwy::SupportedAndGeneratedTargets();
  for (const int64_t target : targets) {
    hwy::SetSupportedTargetsForTest(target);
    int compared = 0;
    for (int i = 0; i < 600; ++i) {
      LayeredMaterialShader sh;
      sh.params = RandomParams(g);
      if (g.Coin()) sh.params.albedo_texture = &albedo;
      if (g.Coin()) sh.params.normal_texture = &normal;
      if (g.Coin()) sh.params.material_texture = &material;
      if (g.Coin()) sh.params.occlusion_texture = &occlusion;
      if (g.Coin()) sh.params.emissive_texture = &emissive;
      sh.params.albedo_texture_alpha = g.Coin();
      if (g.Coin())
        for (glm::vec3& c : sh.lighting.sh) c = g.Vec(-1.0f, 1.0f);
      if (g.Coin()) sh.lighting.area_tables = &tables;
      for (int k = g.Int(0, 2); k > 0; --k) sh.lighting.lights.push_back(RandomLight(g));
      if (g.Int(0, 3) == 0) sh.gbuffer.albedo = &gb_albedo;
      if (g.Int(0, 3) == 0) sh.gbuffer.normal = &gb_normal;
      if (i % 4 < 2) sh.gbuffer.blocks = &gb_blocks;  // read when both images are (same bits)
      sh.eye = g.Vec(-6.0f, 6.0f);
      sh.two_sided = g.Coin();
      sh.alpha = g.Uniform(0, 1);
      sh.color_outputs = g.Int(1, 2);
      raster::PixelInputs in = RandomInputs(g, i);
      // One in three light-mapped (as the static pass draws them: G-buffer, no lights), through the float
      // page's own SampleBlock or the default per-lane one; uv1 mostly on the page.
      Gen lm_gen{std::mt19937(static_cast<uint32_t>(1000 + i)), i % 2 == 1};
      const FloatLightmapPage page = RandomLightmapPage(lm_gen);
      const PerLaneLightmapSource per_lane(page);
      if (i % 3 == 0) {
        sh.lightmap = i % 6 == 0 ? static_cast<const LightmapPageSource*>(&page) : &per_lane;
        for (int lane = 0; lane < raster::kBlockLanes; ++lane)
          for (int c = 2; c < 4; ++c)
            in.varyings[kLayeredMaterialUvVarying][c][lane] = lm_gen.Value(-0.2f, 1.2f);
      }
      raster::PixelOutputs out{};
      sh.Shade(in, out);
      for (int lane = 0; lane < raster::kBlockLanes; ++lane) {
        if ((in.live_mask & (1u << lane)) == 0) continue;
        float a = 0.0f;
        const glm::vec3 want = ScalarLayeredLane(sh, in, lane, &a);
        for (int t = 0; t < sh.color_outputs; ++t) {
          for (int c = 0; c < 3; ++c) ExpectSameBits(want[c], out.color[t][c][lane], "layered", i, lane, c);
          ExpectSameBits(a, out.color[t][3][lane], "layered alpha", i, lane, 3);
        }
        ++compared;
      }
    }
    EXPECT_GT(compared, 3000) << hwy::TargetName(target);
  }
  hwy::SetSupportedTargetsForTest(0);
}

TEST(MaterialLanes, LightOnlyShaderLiveLanesEqualLightOnlyRadianceOnEveryTarget) {
  Gen g{std::mt19937(24)};
  const core::ImageRgba32f gb_albedo = RandomImage(g, 8, 8), gb_normal = RandomImage(g, 8, 8);
  const GBufferBlocks gb_blocks = BlocksOf(gb_albedo, gb_normal);
  const raster::Texture material = RandomTexture(g);
  for (const int64_t target : hwy::SupportedAndGeneratedTargets()) {
    hwy::SetSupportedTargetsForTest(target);
    for (int i = 0; i < 600; ++i) {
      LightOnlyShader sh;
      sh.params = RandomParams(g);
      sh.params.self_illum_intensity = 0.0f;
      if (g.Coin()) sh.params.material_texture = &material;
      sh.light = RandomLight(g);
      sh.attenuation =
          g.Coin() ? DistanceAttenuation::kInverseSquareRangeWindow : DistanceAttenuation::kInverseSquare;
      sh.gbuffer = {&gb_albedo, &gb_normal, i % 4 < 2 ? &gb_blocks : nullptr};  // the blocks: same bits
      sh.eye = g.Vec(-6.0f, 6.0f);
      sh.two_sided = g.Coin();
      sh.alpha = g.Uniform(0, 1);
      const raster::PixelInputs in = RandomInputs(g, i);
      raster::PixelOutputs out{};
      sh.Shade(in, out);
      QuadTextureSet set;
      set.albedo = set.normal = set.occlusion = set.emissive = false;
      for (int lane = 0; lane < raster::kBlockLanes; ++lane) {
        if ((in.live_mask & (1u << lane)) == 0) {
          for (int c = 0; c < 4; ++c) ASSERT_EQ(Bits(out.color[0][c][lane]), 0u);  // the header's promise
          continue;
        }
        MaterialSurface surfaces[4];
        float albedo_alpha[4];
        LayeredMaterialQuadSurfaces(sh.params, in, lane / 4, sh.eye, sh.two_sided, set, surfaces,
                                    albedo_alpha);
        MaterialSurface& s = surfaces[lane % 4];
        s.complete_albedo = glm::vec3(GBufferTexel(gb_albedo, in.x_px[lane], in.y_px[lane]));
        s.normal = DecodeGBufferNormal(glm::vec3(GBufferTexel(gb_normal, in.x_px[lane], in.y_px[lane])),
                                       s.vertex_normal);
        const glm::vec3 want = LightOnlyRadiance(sh.params, sh.light, sh.attenuation, s);
        if (LightMissesLanes(sh.light, sh.attenuation, in.varyings[kLayeredMaterialPositionVarying],
                             in.live_mask)) {  // out of reach: +0 for the full term's ±0 or NaN
          for (int c = 0; c < 3; ++c) {
            ASSERT_EQ(Bits(out.color[0][c][lane]), 0u) << i << " " << lane;
            ASSERT_TRUE(std::isnan(want[c]) || want[c] == 0.0f) << i << " " << lane << ": " << want[c];
          }
        } else {
          for (int c = 0; c < 3; ++c)
            ExpectSameBits(want[c], out.color[0][c][lane], "light-only", i, lane, c);
        }
        ExpectSameBits(sh.alpha, out.color[0][3][lane], "light-only alpha", i, lane, 3);
      }
    }
  }
  hwy::SetSupportedTargetsForTest(0);
}

}  // namespace
}  // namespace xs::shaders
