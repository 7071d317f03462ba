// The light-only shader (shaders_cpp/pixel/light_only_shader.h) against the whole layered material under the
// same single light (material.h, layered_material_shader.h), which is what the dynamic-light pass ran before:
// bit for bit on random and edge inputs, as a pure function and as a pixel shader on the G-buffer; blocks
// the light cannot reach (LightMissesLanes) give +0 where the full term is ±0 or NaN, the same after every
// scheme's HDR split (what the frame writes).
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "shaders_cpp/math/material.h"
#include "shaders_cpp/pixel/hdr_split_shader.h"
#include "shaders_cpp/pixel/layered_material_shader.h"
#include "shaders_cpp/pixel/light_only_shader.h"
#include "tests/shaders_cpp/shader_input_gen.h"

namespace xs::shaders {
namespace {

// Edge cases one in ten (tests/shaders_cpp/shader_input_gen.h).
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
  p.punctual_specular =
      g.Coin() ? PunctualSpecularModel::kCookTorrance : PunctualSpecularModel::kSimpleLightPhong;
  p.material_texture_rule =
      g.Coin() ? MaterialTextureRule::kHaloReplace : MaterialTextureRule::kMetallicMultiply;
  p.cook_torrance.clamp_to_vertex_n_dot_l = g.Coin();
  p.cook_torrance.fresnel = g.Coin() ? FresnelModel::kDielectricFromF0 : FresnelModel::kSchlick;
  p.exposure = g.Value(1e-4f, 4.0f);
  return p;
}

MaterialSurface RandomSurface(Gen& g) {
  MaterialSurface s;
  s.position = g.Vec(-4.0f, 4.0f);
  s.normal = g.Vec(-1.0f, 1.0f);
  s.vertex_normal = g.Vec(-1.0f, 1.0f);
  s.eye = g.Vec(-6.0f, 6.0f);
  s.albedo_texel = g.Vec(0.0f, 1.0f);
  if (g.Coin()) s.complete_albedo = g.Vec(0.0f, 1.0f);
  s.has_material_texel = g.Coin();
  s.material_texel = glm::vec4(g.Vec(0.0f, 1.0f), g.Value(0.0f, 1.0f));
  s.occlusion = g.Value(0.0f, 1.0f);
  s.self_illum_texel = g.Vec(0.0f, 1.0f);
  s.prt_ratio = g.Value(-0.2f, 1.2f);  // PRT noise can make it negative
  s.specular_occlusion = g.Value(0.0f, 1.2f);
  s.light_visibility = g.Value(0.0f, 1.0f);
  return s;
}

void ExpectSameBits(const glm::vec3& a, const glm::vec3& b, int i) {
  for (int c = 0; c < 3; ++c) {
    // Which NaN propagates (its sign and payload) is not specified: IEEE 754 leaves the choice open and
    // the compiler may commute the operands of a product or sum. NaN for NaN is required.
    if (std::isnan(a[c]) && std::isnan(b[c])) continue;
    ASSERT_EQ(Bits(a[c]), Bits(b[c])) << "case " << i << " channel " << c << ": " << a[c] << " vs " << b[c];
  }
}

glm::vec3 FullMaterial(const MaterialParams& params, const PunctualLight& light, DistanceAttenuation law,
                       const MaterialSurface& s) {
  MaterialLighting lighting;  // what frame/dynamic_lights_pass.cpp used to build
  lighting.lights = {light};
  lighting.attenuation = law;
  return EvaluateLayeredMaterial(params, lighting, s);
}

TEST(LightOnlyRadiance, EqualsTheWholeMaterialUnderOneLightBitForBit) {
  Gen g{std::mt19937(11), false, 10};
  int nonzero = 0;
  for (int i = 0; i < 200000; ++i) {
    const MaterialParams p = RandomParams(g);
    const PunctualLight l = RandomLight(g);
    const MaterialSurface s = RandomSurface(g);
    const DistanceAttenuation law =
        g.Coin() ? DistanceAttenuation::kInverseSquareRangeWindow : DistanceAttenuation::kInverseSquare;
    const glm::vec3 expected = FullMaterial(p, l, law, s);
    nonzero += expected != glm::vec3(0.0f);
    ExpectSameBits(LightOnlyRadiance(p, l, law, s), expected, i);
  }
  EXPECT_GT(nonzero, 100000);  // the comparison is not of zeros
}

TEST(LightOnlyRadiance, EqualsTheWholeMaterialOnEdgeInputs) {
  Gen g{std::mt19937(12), true, 10};
  for (int i = 0; i < 200000; ++i) {
    const MaterialParams p = RandomParams(g);
    const PunctualLight l = RandomLight(g);
    const MaterialSurface s = RandomSurface(g);
    ExpectSameBits(LightOnlyRadiance(p, l, DistanceAttenuation::kInverseSquareRangeWindow, s),
                   FullMaterial(p, l, DistanceAttenuation::kInverseSquareRangeWindow, s), i);
  }
}

// A w×h float image with random rgb in [lo, hi).
core::ImageRgba32f RandomImage(Gen& g, int w, int h, float lo, float hi) {
  core::ImageRgba32f image;
  image.width = w;
  image.height = h;
  for (int i = 0; i < w * h; ++i)
    image.pixels.insert(image.pixels.end(), {g.Uniform(lo, hi), g.Uniform(lo, hi), g.Uniform(lo, hi), 1.0f});
  return image;
}

void RunShaderCases(bool near_range, uint32_t seed) {
  Gen g{std::mt19937(seed), false, 10};
  const core::ImageRgba32f albedo = RandomImage(g, 8, 8, 0.0f, 1.0f);
  const core::ImageRgba32f normal = RandomImage(g, 8, 8, 0.0f, 1.0f);
  // A material texture with varied texels, so the quad sampling (and its LOD) matters.
  std::vector<float> texels;
  for (int i = 0; i < 16 * 16; ++i)
    texels.insert(texels.end(), {g.Uniform(0, 1), g.Uniform(0, 1), g.Uniform(0, 1), g.Uniform(0.05f, 1)});
  const raster::Texture material =
      raster::MakeTexture2DFromF32(raster::TextureFormat::k_32_32_32_32_FLOAT, texels, 16, 16, true);
  int compared = 0, missed_blocks = 0;
  for (int i = 0; i < 400; ++i) {
    MaterialParams p = RandomParams(g);
    p.self_illum_intensity = 0.0f;  // the pass's setting
    if (g.Coin()) p.material_texture = &material;
    PunctualLight light = RandomLight(g);
    raster::PixelInputs in{};
    in.varying_count = kLayeredMaterialVaryingCount;
    for (int v = 0; v < kLayeredMaterialVaryingCount; ++v)
      for (int c = 0; c < 4; ++c)
        for (int lane = 0; lane < raster::kBlockLanes; ++lane)
          in.varyings[v][c][lane] = g.Uniform(-2.0f, 2.0f);
    for (int lane = 0; lane < raster::kBlockLanes; ++lane) {
      in.varyings[kLayeredMaterialPrtVarying][2][lane] = 1.0f;  // VisibilityVarying::kOne
      in.varyings[kLayeredMaterialUvVarying][0][lane] =
          0.3f + 0.02f * static_cast<float>(raster::LaneX(lane)) + g.Uniform(0, 0.01f);
      in.varyings[kLayeredMaterialUvVarying][1][lane] =
          0.4f + 0.03f * static_cast<float>(raster::LaneY(lane));
      in.x_px[lane] = static_cast<float>(raster::LaneX(lane) + 4 * (i % 2)) + 0.5f;
      in.y_px[lane] = static_cast<float>(raster::LaneY(lane) + 4 * (i / 2 % 2)) + 0.5f;
    }
    in.live_mask = i % 5 == 0 ? 0xffffu : static_cast<uint32_t>(g.rng()) & 0xffffu;
    in.front_facing = g.Coin();
    const bool two_sided = g.Coin();
    const glm::vec3 eye = g.Vec(-6.0f, 6.0f);
    if (near_range && light.kind != PunctualLightKind::kDirectional) {
      // A range about the distance to one live lane: blocks on both sides of the window's edge.
      const int lane = std::countr_zero(in.live_mask | 0x10000u) & 15;
      const auto& pos = in.varyings[kLayeredMaterialPositionVarying];
      const glm::vec3 offset = light.position - glm::vec3(pos[0][lane], pos[1][lane], pos[2][lane]);
      light.range_m =
          std::sqrt(glm::dot(offset, offset)) * g.Uniform(0.99f, 1.01f) * (i % 3 == 0 ? 0.5f : 1.0f);
    }
    const bool missed = LightMissesLanes(light, DistanceAttenuation::kInverseSquareRangeWindow,
                                         in.varyings[kLayeredMaterialPositionVarying], in.live_mask);
    missed_blocks += missed ? 1 : 0;

    LayeredMaterialShader full;
    full.params = p;
    full.lighting.lights = {light};
    full.lighting.attenuation = DistanceAttenuation::kInverseSquareRangeWindow;
    full.eye = eye;
    full.alpha = 0.75f;
    full.two_sided = two_sided;
    full.gbuffer = {&albedo, &normal};
    LightOnlyShader fast;
    fast.params = p;
    fast.light = light;
    fast.eye = eye;
    fast.alpha = 0.75f;
    fast.two_sided = two_sided;
    fast.gbuffer = {&albedo, &normal};
    raster::PixelOutputs a{}, b{};
    full.Shade(in, a);
    fast.Shade(in, b);
    for (int lane = 0; lane < raster::kBlockLanes; ++lane) {
      if ((in.live_mask >> lane & 1u) == 0) continue;
      ++compared;
      for (int c = 0; c < 4; ++c) {
        if (missed && c < 3) {  // out of reach: +0 here, ±0 or NaN in the full term
          ASSERT_EQ(Bits(b.color[0][c][lane]), 0u) << "block " << i << " lane " << lane;
          const float v = a.color[0][c][lane];
          ASSERT_TRUE(std::isnan(v) || v == 0.0f) << "block " << i << " lane " << lane << ": " << v;
          continue;
        }
        ASSERT_EQ(Bits(a.color[0][c][lane]), Bits(b.color[0][c][lane]))
            << "block " << i << " lane " << lane << " channel " << c;
      }
    }
    // What the frame writes: every scheme's split of the two, bit for bit, on every live lane.
    for (const formats::HdrScheme& scheme : formats::AllHdrSchemes()) {
      const HdrSplitShader split_full(&full, scheme), split_fast(&fast, scheme);
      raster::PixelOutputs sa{}, sb{};
      split_full.Shade(in, sa);
      split_fast.Shade(in, sb);
      for (int t = 0; t < split_full.ColorOutputs(); ++t)
        for (int lane = 0; lane < raster::kBlockLanes; ++lane) {
          if ((in.live_mask >> lane & 1u) == 0) continue;
          for (int c = 0; c < 4; ++c)
            ASSERT_EQ(Bits(sa.color[t][c][lane]), Bits(sb.color[t][c][lane]))
                << "split block " << i << " target " << t << " lane " << lane << " channel " << c;
        }
    }
  }
  EXPECT_GT(compared, 2000);
  if (near_range) {
    EXPECT_GT(missed_blocks, 40);
  }
}

TEST(LightOnlyShader, LiveLanesEqualTheLayeredMaterialShaderOnTheGBuffer) { RunShaderCases(false, 13); }
// Ranges at the edge of the block: out-of-reach blocks and blocks just inside.
TEST(LightOnlyShader, BlocksOutOfReachGiveTheSplitOfTheFullTerm) { RunShaderCases(true, 14); }

}  // namespace
}  // namespace xs::shaders
