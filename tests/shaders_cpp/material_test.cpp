// The layered material (shaders_cpp/material.h) and its pixel shader (layered_material_shader.h): the white
// furnace, the 1981-normalisation energy bound of cook_torrance.h through the area-specular path, one point
// light against Cook–Torrance called directly, the shader's lanes against the pure function, and the
// shader's independence from the other quads of a block.
#include "shaders_cpp/material.h"

#include <cmath>
#include <cstring>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "shaders_cpp/layered_material_shader.h"

namespace xs::shaders {
namespace {

constexpr double kPi = std::numbers::pi;

// Constant radiance `r` as CS SH: L0 = r·2√π (y0 = 1/(2√π)), all others 0.
ShRgb9f ConstantRadiance(float r) {
  ShRgb9f sh{};
  sh[0] = glm::vec3(static_cast<float>(r * 2.0 * std::sqrt(kPi)));
  return sh;
}

// A 1×1 area table (constant under clamp-to-edge bilinear) with C0 and D0 of normal view at roughness m,
// integrated here by the midpoint rule in (cos θ, φ) from CookTorranceBrdfHalo with Schlick Fresnel
// (F0 = 1 gives F ≡ 1 for C; F0 = 0 gives (1 − V·H)⁵ for D). Only element 0 is filled: enough for constant
// lighting, where λ1…λ8 vanish. Also returns the directional albedo ρ = ∫ f (N·L) dω with F ≡ 1.
AreaSpecularTables NormalViewTable(float m, double* albedo_out) {
  const glm::vec3 n(0, 0, 1), v(0, 0, 1);
  const int steps = 600;
  double c = 0.0, d = 0.0;
  const double dz = 1.0 / steps, dphi = 2.0 * kPi / steps;
  for (int i = 0; i < steps; ++i) {
    const double z = (i + 0.5) * dz, r = std::sqrt(1.0 - z * z);
    for (int j = 0; j < steps; ++j) {
      const double phi = (j + 0.5) * dphi;
      const glm::vec3 l(static_cast<float>(r * std::cos(phi)), static_cast<float>(r * std::sin(phi)),
                        static_cast<float>(z));
      c += CookTorranceBrdfHalo(n, v, l, m, glm::vec3(1.0f), FresnelModel::kSchlick).x * z * dz * dphi;
      d += CookTorranceBrdfHalo(n, v, l, m, glm::vec3(0.0f), FresnelModel::kSchlick).x * z * dz * dphi;
    }
  }
  *albedo_out = c;
  const double y0 = 0.5 / std::sqrt(kPi);
  AreaSpecularTables t;
  t.view_count = 1;
  t.roughness_count = 1;
  t.texels.assign(kAreaSpecularFloatsPerTexel, 0.0f);
  t.texels[0] = static_cast<float>(c * y0);
  t.texels[6] = static_cast<float>(d * y0 * kAreaSpecularDStoredScale);
  return t;
}

TEST(Material, WhiteFurnace) {
  MaterialParams p;
  p.albedo = glm::vec3(1.0f);
  p.specular_coefficient = 0.0f;
  MaterialLighting lighting;
  lighting.sh = ConstantRadiance(1.0f);
  std::mt19937 rng(7);
  std::normal_distribution<float> g;
  for (int k = 0; k < 64; ++k) {
    MaterialSurface s;
    s.normal = glm::vec3(g(rng), g(rng), g(rng));
    s.position = glm::vec3(g(rng), g(rng), g(rng));
    s.eye = s.position + glm::normalize(s.normal) * 2.0f;
    const glm::vec3 out = EvaluateLayeredMaterial(p, lighting, s);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(out[c], 1.0f, 1e-6f) << k;
  }
}

TEST(Material, ExposureAndSelfIllumination) {
  MaterialParams p;
  p.albedo = glm::vec3(1.0f);
  p.self_illum_color = glm::vec3(0.5f, 0.25f, 0.0f);
  p.self_illum_intensity = 2.0f;
  p.exposure = 0.5f;
  MaterialLighting lighting;
  lighting.sh = ConstantRadiance(1.0f);
  const glm::vec3 out = EvaluateLayeredMaterial(p, lighting, MaterialSurface{});
  EXPECT_NEAR(out.r, 1.0f, 1e-6f);
  EXPECT_NEAR(out.g, 0.75f, 1e-6f);
  EXPECT_NEAR(out.b, 0.5f, 1e-6f);
}

TEST(Material, SpecularEnergyWithinThe1981Bound) {
  for (const float m : {0.3f, 0.6f}) {
    double rho = 0.0;
    const AreaSpecularTables tables = NormalViewTable(m, &rho);
    ASSERT_GT(rho, 1.0);  // the 4× normalisation shows: more than a normalised BRDF's 1
    ASSERT_LE(rho, 4.0);  // cook_torrance.h: ρ(V) <= 4 with F = 1
    MaterialParams p;
    p.albedo = glm::vec3(0.0f);
    p.specular_coefficient = 1.0f;
    p.fresnel_color = glm::vec3(1.0f);
    p.roughness = m;
    MaterialLighting lighting;
    lighting.sh = ConstantRadiance(1.0f);
    lighting.area_tables = &tables;
    MaterialSurface s;  // normal view: n = +z, eye on +z
    const glm::vec3 spec = EvaluateLayeredMaterial(p, lighting, s);
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(spec[c], rho, 1e-5 * rho) << m;
      EXPECT_LE(spec[c], 4.0f) << m;
    }
    p.albedo = glm::vec3(1.0f);  // diffuse on: the sum stays within 1 + 4
    const glm::vec3 sum = EvaluateLayeredMaterial(p, lighting, s);
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(sum[c], 1.0 + rho, 1e-5 * (1.0 + rho));
      EXPECT_LE(sum[c], 5.0f);
    }
  }
}

TEST(Material, SinglePointLightEqualsCookTorrance) {
  MaterialParams p;
  p.albedo = glm::vec3(0.0f);
  p.specular_coefficient = 1.0f;
  p.fresnel_color = glm::vec3(0.9f, 0.6f, 0.3f);
  p.roughness = 0.35f;
  MaterialLighting lighting;  // SH zero, no tables, no environment
  PunctualLight light;
  light.position = glm::vec3(0.8f, 0.5f, 1.5f);
  light.color = glm::vec3(1.0f, 0.9f, 0.7f);
  light.intensity = 6.0f;
  lighting.lights.push_back(light);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  int lit = 0;
  for (int k = 0; k < 200; ++k) {
    MaterialSurface s;
    s.position = glm::vec3(u(rng), u(rng), 0.0f);
    s.normal = glm::normalize(glm::vec3(0.3f * u(rng), 0.3f * u(rng), 1.0f));
    s.vertex_normal = s.normal;
    s.eye = glm::vec3(0.0f, 0.0f, 3.0f);
    // The material normalises its inputs with glm::normalize (material.h choice (f)); so does the reference.
    const glm::vec3 n = glm::normalize(s.normal), v = glm::normalize(s.eye - s.position);
    const glm::vec3 direct =
        CookTorranceLightRadiance(n, glm::normalize(s.vertex_normal), v,
                                  EvaluatePunctualLight(light, s.position), p.roughness, p.fresnel_color);
    const glm::vec3 out = EvaluateLayeredMaterial(p, lighting, s);
    for (int c = 0; c < 3; ++c) EXPECT_EQ(out[c], direct[c]) << k;
    if (direct.r > 0.0f) ++lit;
  }
  EXPECT_GT(lit, 100);
}

// A shader with every layer but the environment on.
LayeredMaterialShader MakeShader(const AreaSpecularTables* tables) {
  LayeredMaterialShader shader;
  shader.params.albedo = glm::vec3(0.7f, 0.5f, 0.3f);
  shader.params.specular_coefficient = 0.8f;
  shader.params.albedo_blend = 0.25f;
  shader.params.roughness = 0.4f;
  shader.params.self_illum_color = glm::vec3(0.1f, 0.0f, 0.05f);
  shader.params.self_illum_intensity = 1.5f;
  shader.params.exposure = 0.75f;
  ShRgb9f sh{};
  for (int i = 0; i < 9; ++i) {
    const float fi = static_cast<float>(i);
    sh[static_cast<std::size_t>(i)] = glm::vec3(0.3f / (1.0f + fi), 0.2f, 0.1f * fi);
  }
  shader.lighting.sh = sh;
  shader.lighting.area_tables = tables;
  PunctualLight light;
  light.position = glm::vec3(0.5f, 0.5f, 1.0f);
  light.intensity = 4.0f;
  shader.lighting.lights.push_back(light);
  shader.eye = glm::vec3(0.0f, 0.0f, 3.0f);
  return shader;
}

void FillRandom(raster::PixelInputs& in, std::mt19937& rng) {
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  in.varying_count = kLayeredMaterialVaryingCount;
  for (int lane = 0; lane < raster::kBlockLanes; ++lane) {
    for (int c = 0; c < 4; ++c) {
      in.varyings[0][c][lane] = c < 2 ? u(rng) : 0.0f;
      in.varyings[1][c][lane] = c < 2 ? 0.4f * u(rng) : 1.0f;
      in.varyings[2][c][lane] = 0.5f + 0.5f * u(rng);
    }
    in.x_px[lane] = in.y_px[lane] = in.z[lane] = 0.0f;
  }
  in.live_mask = 0xffffu;
}

TEST(LayeredMaterialShader, LanesEqualThePureFunction) {
  double rho = 0.0;
  const AreaSpecularTables tables = NormalViewTable(0.4f, &rho);
  const LayeredMaterialShader shader = MakeShader(&tables);
  EXPECT_EQ(shader.ColorOutputs(), 1);
  std::mt19937 rng(11);
  raster::PixelInputs in{};
  FillRandom(in, rng);
  raster::PixelOutputs out{};
  shader.Shade(in, out);
  for (int lane = 0; lane < raster::kBlockLanes; ++lane) {
    MaterialSurface s;
    s.position = glm::vec3(in.varyings[0][0][lane], in.varyings[0][1][lane], in.varyings[0][2][lane]);
    s.normal = glm::vec3(in.varyings[1][0][lane], in.varyings[1][1][lane], in.varyings[1][2][lane]);
    s.vertex_normal = s.normal;
    s.eye = shader.eye;
    const glm::vec3 expected = EvaluateLayeredMaterial(shader.params, shader.lighting, s);
    for (int c = 0; c < 3; ++c) EXPECT_EQ(out.color[0][c][lane], expected[c]) << lane;
    EXPECT_EQ(out.color[0][3][lane], 1.0f);
  }
}

TEST(LayeredMaterialShader, OutputDoesNotDependOnOtherQuads) {
  double rho = 0.0;
  const AreaSpecularTables tables = NormalViewTable(0.4f, &rho);
  const LayeredMaterialShader shader = MakeShader(&tables);
  std::mt19937 rng(5);
  raster::PixelInputs base{};
  FillRandom(base, rng);
  raster::PixelOutputs base_out{};
  shader.Shade(base, base_out);
  for (int quad = 0; quad < raster::kBlockLanes / 4; ++quad) {
    raster::PixelInputs other{};
    FillRandom(other, rng);
    other.live_mask = 0xfu << (4 * quad);
    for (int v = 0; v < kLayeredMaterialVaryingCount; ++v)
      for (int c = 0; c < 4; ++c)
        for (int i = 0; i < 4; ++i) other.varyings[v][c][quad * 4 + i] = base.varyings[v][c][quad * 4 + i];
    raster::PixelOutputs out{};
    shader.Shade(other, out);
    for (int i = 0; i < 4; ++i)
      for (int c = 0; c < 4; ++c) {
        const int lane = quad * 4 + i;
        EXPECT_EQ(std::memcmp(&out.color[0][c][lane], &base_out.color[0][c][lane], sizeof(float)), 0)
            << quad << " " << lane;
      }
  }
}

TEST(LayeredMaterialShader, DualTargetHookWritesTheSameValue) {
  LayeredMaterialShader shader = MakeShader(nullptr);
  shader.color_outputs = 2;
  EXPECT_EQ(shader.ColorOutputs(), 2);
  std::mt19937 rng(9);
  raster::PixelInputs in{};
  FillRandom(in, rng);
  raster::PixelOutputs out{};
  shader.Shade(in, out);
  for (int c = 0; c < 4; ++c)
    for (int lane = 0; lane < raster::kBlockLanes; ++lane)
      EXPECT_EQ(out.color[1][c][lane], out.color[0][c][lane]);
}

}  // namespace
}  // namespace xs::shaders
