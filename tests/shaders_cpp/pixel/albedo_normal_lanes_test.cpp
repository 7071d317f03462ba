// AlbedoNormalShader::Shade (live quads, the normal on lanes: normal_mapping_lanes.h) against ShadeScalar
// (every lane through LayeredMaterialQuadSurfaces) on every live lane, bit for bit, on every Highway target
// compiled in: random and edge varyings (±0, denormals, huge, tiny, ±Inf, NaN), given and derived tangent
// frames (w = 0), degenerate quads (equal uv or positions: no frame), with and without albedo and normal
// textures, both faces of two-sided materials, random normal scales.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "hwy/targets.h"
#include "raster/texture.h"
#include "shaders_cpp/pixel/albedo_normal_shader.h"
#include "shaders_cpp/pixel/layered_material_shader.h"
#include "tests/shaders_cpp/shader_input_gen.h"

namespace xs::shaders {
namespace {

using shader_test::Bits;
using shader_test::Gen;

raster::Texture RandomTexture(Gen& g, int size) {
  std::vector<float> texels;
  for (int i = 0; i < size * size; ++i)
    texels.insert(texels.end(), {g.Uniform(0, 1), g.Uniform(0, 1), g.Uniform(0, 1), g.Uniform(0, 1)});
  return raster::MakeTexture2DFromF32(raster::TextureFormat::k_32_32_32_32_FLOAT, texels, size, size, true);
}

raster::PixelInputs RandomInputs(Gen& g, int i) {
  raster::PixelInputs in{};
  in.varying_count = kLayeredMaterialVaryingCount;
  for (int v = 0; v < kLayeredMaterialVaryingCount; ++v)
    for (int c = 0; c < 4; ++c)
      for (int lane = 0; lane < raster::kBlockLanes; ++lane) in.varyings[v][c][lane] = g.Value(-2.0f, 2.0f);
  const int kind = i % 6;
  for (int lane = 0; lane < raster::kBlockLanes; ++lane) {
    auto& uv = in.varyings[kLayeredMaterialUvVarying];
    auto& pos = in.varyings[kLayeredMaterialPositionVarying];
    if (kind <= 2) in.varyings[kLayeredMaterialTangentVarying][3][lane] = 0.0f;  // derived frames
    if (kind <= 1) {  // a smooth uv ramp (a regular frame), mostly
      uv[0][lane] = 0.3f + 0.02f * static_cast<float>(raster::LaneX(lane)) + g.Uniform(0, 0.01f);
      uv[1][lane] = 0.4f + 0.03f * static_cast<float>(raster::LaneY(lane));
    }
    if (kind == 2) uv[0][lane] = uv[1][lane] = 0.5f;                   // singular uv Jacobian
    if (kind == 3) pos[0][lane] = pos[1][lane] = pos[2][lane] = 1.0f;  // zero position differences
  }
  in.live_mask = i % 5 == 0 ? 0xffffu : static_cast<uint32_t>(g.rng()) & 0xffffu;
  in.front_facing = g.Coin();
  return in;
}

void ExpectSameBits(float want, float got, const char* target, int block, int t, int c, int lane) {
  if (std::isnan(want) && std::isnan(got)) return;  // which NaN propagates is not specified
  ASSERT_EQ(Bits(want), Bits(got)) << target << " block " << block << " target " << t << " channel " << c
                                   << " lane " << lane << ": " << want << " vs " << got;
}

void RunShaderCases(bool edges, uint32_t seed) {
  Gen tex_gen{std::mt19937(seed + 1)};
  const raster::Texture albedo = RandomTexture(tex_gen, 16), normal = RandomTexture(tex_gen, 8);
  const std::vector<int64_t> targets = hwy::SupportedAndGeneratedTargets();
  ASSERT_GE(targets.size(), 2u);
  for (const int64_t target : targets) {
    hwy::SetSupportedTargetsForTest(target);
    Gen g{std::mt19937(seed), edges};
    int compared = 0, mapped = 0;
    for (int i = 0; i < 1500; ++i) {
      AlbedoNormalShader sh;
      sh.params.albedo = g.Vec(0.0f, 1.0f);
      if (g.Int(0, 3) != 0) sh.params.albedo_texture = &albedo;
      if (g.Int(0, 4) != 0) sh.params.normal_texture = &normal;
      sh.params.albedo_texture_alpha = g.Coin();
      sh.params.normal_scale = g.Value(-1.5f, 2.0f);
      sh.params.normal_uv.set = g.Int(0, 1);
      sh.alpha = g.Value(0.0f, 1.0f);
      sh.two_sided = g.Coin();
      const raster::PixelInputs in = RandomInputs(g, i);
      raster::PixelOutputs want{}, got{};
      sh.ShadeScalar(in, want);
      sh.Shade(in, got);
      for (int lane = 0; lane < raster::kBlockLanes; ++lane) {
        if ((in.live_mask & (1u << lane)) == 0) continue;
        for (int t = 0; t < 2; ++t)
          for (int c = 0; c < 4; ++c)
            ExpectSameBits(want.color[t][c][lane], got.color[t][c][lane], hwy::TargetName(target), i, t, c,
                           lane);
        ++compared;
        mapped += sh.params.normal_texture != nullptr;
      }
    }
    EXPECT_GT(compared, 8000) << hwy::TargetName(target);
    EXPECT_GT(mapped, 5000) << hwy::TargetName(target);
  }
  hwy::SetSupportedTargetsForTest(0);
}

TEST(AlbedoNormalLanes, LiveLanesEqualTheScalarShaderOnRandomInputsOnEveryTarget) {
  RunShaderCases(false, 31);
}
TEST(AlbedoNormalLanes, LiveLanesEqualTheScalarShaderOnEdgeInputsOnEveryTarget) { RunShaderCases(true, 32); }

}  // namespace
}  // namespace xs::shaders
