// The layered material (shaders_cpp/math/material.h) and its pixel shader (layered_material_shader.h): the
// white furnace, the 1981-normalisation energy bound of cook_torrance.h through the area-specular path, one
// point light against Cook–Torrance called directly, light visibility, the shader's lanes against the pure
// function, the shader's independence from the other quads of a block, the G-buffer read-back and the
// G-buffer shader.
#include "shaders_cpp/math/material.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <numbers>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "raster/renderer.h"
#include "shaders_cpp/pixel/albedo_normal_shader.h"
#include "shaders_cpp/pixel/gbuffer_view.h"
#include "shaders_cpp/pixel/layered_material_shader.h"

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
      in.varyings[3][c][lane] = 0.6f + 0.4f * u(rng);  // prt ratio, specular occlusion, light visibility
      in.varyings[4][c][lane] = 0.0f;                  // no tangent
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
    s.prt_ratio = in.varyings[3][0][lane];
    s.specular_occlusion = in.varyings[3][1][lane];
    s.light_visibility = in.varyings[3][2][lane];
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

// light_visibility scales the punctual lights (diffuse and specular) and nothing else.
TEST(Material, LightVisibilityScalesOnlyThePunctualLights) {
  MaterialParams p;
  p.albedo = glm::vec3(0.6f, 0.5f, 0.4f);
  p.specular_coefficient = 1.0f;
  p.roughness = 0.3f;
  p.self_illum_color = glm::vec3(0.25f);
  p.self_illum_intensity = 1.0f;
  MaterialLighting lights_only;
  PunctualLight light;
  light.position = glm::vec3(0.3f, 0.2f, 1.0f);
  light.intensity = 3.0f;
  lights_only.lights.push_back(light);
  MaterialLighting sh_only;
  sh_only.sh = ConstantRadiance(2.0f);
  MaterialSurface s;
  s.eye = glm::vec3(-0.2f, 0.1f, 2.0f);
  const MaterialTerms lit = EvaluateLayeredMaterialTerms(p, lights_only, s);
  const MaterialTerms sh_lit = EvaluateLayeredMaterialTerms(p, sh_only, s);
  ASSERT_GT(lit.specular.r, 0.0f);
  ASSERT_GT(lit.diffuse.r, 0.0f);
  s.light_visibility = 0.25f;
  const MaterialTerms shadowed = EvaluateLayeredMaterialTerms(p, lights_only, s);
  const MaterialTerms sh_shadowed = EvaluateLayeredMaterialTerms(p, sh_only, s);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(shadowed.diffuse[c], 0.25f * lit.diffuse[c], 1e-6f * lit.diffuse[c]);
    EXPECT_NEAR(shadowed.specular[c], 0.25f * lit.specular[c], 1e-6f * lit.specular[c]);
    EXPECT_EQ(shadowed.self_illum[c], 0.25f);
    EXPECT_EQ(sh_shadowed.diffuse[c], sh_lit.diffuse[c]);  // SH diffuse: 0.6/0.5/0.4 · 2 (white furnace)
    EXPECT_NEAR(sh_lit.diffuse[c], 2.0f * p.albedo[c], 1e-6f);
  }
}

// A 5×3 image whose pixel (x, y) holds (x, y, x + 10 y, 1) scaled into [0, 1).
core::ImageRgba32f CoordinateImage() {
  core::ImageRgba32f img;
  img.width = 5;
  img.height = 3;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const float fx = static_cast<float>(x), fy = static_cast<float>(y);
      img.pixels.insert(img.pixels.end(),
                        {0.1f + 0.15f * fx, 0.2f + 0.3f * fy, 0.01f * (fx + 10.0f * fy), 1.0f});
    }
  return img;
}

TEST(GBuffer, TexelIsTheFlooredClampedPixel) {
  const core::ImageRgba32f img = CoordinateImage();
  const auto at = [&](int x, int y) {
    const size_t i = (static_cast<size_t>(y) * 5u + static_cast<size_t>(x)) * 4u;
    return glm::vec4(img.pixels[i], img.pixels[i + 1], img.pixels[i + 2], img.pixels[i + 3]);
  };
  EXPECT_EQ(GBufferTexel(img, 0.5f, 0.5f), at(0, 0));
  EXPECT_EQ(GBufferTexel(img, 3.5f, 1.5f), at(3, 1));   // D3D9 centre of pixel (3, 1)
  EXPECT_EQ(GBufferTexel(img, 3.99f, 2.0f), at(3, 2));  // floor, not round
  EXPECT_EQ(GBufferTexel(img, 9.5f, -4.5f), at(4, 0));  // clamped
  EXPECT_EQ(GBufferTexel(img, -0.5f, 7.5f), at(0, 2));
}

TEST(GBuffer, NormalEncodingRoundTrips) {
  const glm::vec3 n(0.6f, -0.8f, 0.0f);
  const glm::vec3 e = EncodeGBufferNormal(n);
  EXPECT_NEAR(e.x, 0.8f, 1e-7f);
  EXPECT_NEAR(e.y, 0.1f, 1e-7f);
  EXPECT_EQ(e.z, 0.5f);
  const glm::vec3 d = DecodeGBufferNormal(e, glm::vec3(0, 0, 1));
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(d[c], n[c], 1e-6f);
  EXPECT_EQ(DecodeGBufferNormal(glm::vec3(0.5f), glm::vec3(0, 1, 0)), glm::vec3(0, 1, 0));
}

TEST(LayeredMaterialShader, ReadsAlbedoAndNormalFromTheGBuffer) {
  double rho = 0.0;
  const AreaSpecularTables tables = NormalViewTable(0.4f, &rho);
  LayeredMaterialShader shader = MakeShader(&tables);
  const core::ImageRgba32f albedo = CoordinateImage();
  core::ImageRgba32f normal = CoordinateImage();
  for (size_t i = 0; i < normal.pixels.size(); i += 4) normal.pixels[i + 2] = 0.9f;  // mostly +z, varied x, y
  std::mt19937 rng(21);
  raster::PixelInputs in{};
  FillRandom(in, rng);
  for (int lane = 0; lane < raster::kBlockLanes; ++lane) {  // a 4×4 block at (3, 1): columns 5, 6 clamp to 4
    in.x_px[lane] = static_cast<float>(3 + raster::LaneX(lane)) + 0.5f;
    in.y_px[lane] = static_cast<float>(1 + raster::LaneY(lane)) + 0.5f;
  }
  raster::PixelOutputs plain{};
  shader.Shade(in, plain);
  shader.gbuffer.albedo = &albedo;
  shader.gbuffer.normal = &normal;
  raster::PixelOutputs out{};
  shader.Shade(in, out);
  int differs = 0;
  for (int lane = 0; lane < raster::kBlockLanes; ++lane) {
    const int x = std::min(3 + raster::LaneX(lane), 4), y = std::min(1 + raster::LaneY(lane), 2);
    const float fx = static_cast<float>(x), fy = static_cast<float>(y);
    MaterialSurface s = shader.LaneSurface(in, lane);
    s.complete_albedo = glm::vec3(0.1f + 0.15f * fx, 0.2f + 0.3f * fy, 0.01f * (fx + 10.0f * fy));
    s.normal = glm::normalize(glm::vec3(0.1f + 0.15f * fx, 0.2f + 0.3f * fy, 0.9f) * 2.0f - 1.0f);
    const glm::vec3 expected = EvaluateLayeredMaterial(shader.params, shader.lighting, s);
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(out.color[0][c][lane], expected[c], 1e-6f * std::abs(expected[c]) + 1e-7f) << lane;
      if (out.color[0][c][lane] != plain.color[0][c][lane]) ++differs;
    }
  }
  EXPECT_GT(differs, 40);
}

// A 2×2 RGBA8 texture (no mips) with every texel `rgba` codes.
raster::Texture ConstantTexture(uint8_t r, uint8_t g, uint8_t b, uint8_t a) {
  const std::vector<uint8_t> px = {r, g, b, a, r, g, b, a, r, g, b, a, r, g, b, a};
  return raster::MakeTexture2DFromRgba8(px, 2, 2, false);
}

TEST(LayeredMaterialShader, AlphaIsAlphaTimesAlbedoTextureAlpha) {
  LayeredMaterialShader shader = MakeShader(nullptr);
  const raster::Texture tex = ConstantTexture(255, 255, 255, 102);  // a = 0.4
  shader.params.albedo_texture = &tex;
  shader.alpha = 0.5f;
  std::mt19937 rng(2);
  raster::PixelInputs in{};
  FillRandom(in, rng);
  raster::PixelOutputs out{};
  shader.Shade(in, out);
  for (int lane = 0; lane < raster::kBlockLanes; ++lane) EXPECT_FLOAT_EQ(out.color[0][3][lane], 0.2f);
  shader.params.albedo_texture_alpha = false;  // glTF OPAQUE: the texture's alpha is ignored
  shader.Shade(in, out);
  for (int lane = 0; lane < raster::kBlockLanes; ++lane) EXPECT_EQ(out.color[0][3][lane], 0.5f);
}

TEST(AlbedoNormalShader, WritesAlbedoTimesTextureAndTheEncodedNormal) {
  AlbedoNormalShader shader;
  EXPECT_EQ(shader.ColorOutputs(), 2);
  shader.params.albedo = glm::vec3(0.5f, 0.25f, 1.0f);
  const raster::Texture tex = ConstantTexture(255, 51, 102, 204);  // (1, 0.2, 0.4, 0.8)
  shader.params.albedo_texture = &tex;
  shader.alpha = 0.5f;
  std::mt19937 rng(4);
  raster::PixelInputs in{};
  FillRandom(in, rng);
  raster::PixelOutputs out{};
  shader.Shade(in, out);
  for (int lane = 0; lane < raster::kBlockLanes; ++lane) {
    EXPECT_FLOAT_EQ(out.color[0][0][lane], 0.5f);
    EXPECT_FLOAT_EQ(out.color[0][1][lane], 0.05f);
    EXPECT_FLOAT_EQ(out.color[0][2][lane], 0.4f);
    EXPECT_FLOAT_EQ(out.color[0][3][lane], 0.4f);
    const glm::vec3 n = glm::normalize(glm::vec3(in.varyings[1][0][lane], in.varyings[1][1][lane], 1.0f));
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(out.color[1][c][lane], n[c] * 0.5f + 0.5f, 1e-6f);
    EXPECT_EQ(out.color[1][3][lane], 1.0f);
  }
}

// Two-sided lighting: a back face is shaded with the negated normal (here: lit from below).
TEST(LayeredMaterialShader, TwoSidedNegatesTheNormalOnBackFaces) {
  LayeredMaterialShader shader;
  shader.params.albedo = glm::vec3(1.0f);
  PunctualLight light;
  light.kind = PunctualLightKind::kDirectional;
  light.direction = glm::vec3(0.0f, 0.0f, 1.0f);  // shines up: lights -z facing surfaces
  light.intensity = static_cast<float>(kPi);
  shader.lighting.lights.push_back(light);
  std::mt19937 rng(6);
  raster::PixelInputs in{};
  FillRandom(in, rng);
  for (int lane = 0; lane < raster::kBlockLanes; ++lane) {
    in.varyings[1][0][lane] = in.varyings[1][1][lane] = 0.0f;  // n = +z
    in.varyings[3][2][lane] = 1.0f;
  }
  in.front_facing = false;
  raster::PixelOutputs out{};
  shader.Shade(in, out);
  EXPECT_EQ(out.color[0][0][0], 0.0f);  // one-sided: the back face's +z normal faces away
  shader.two_sided = true;
  shader.Shade(in, out);
  for (int lane = 0; lane < raster::kBlockLanes; ++lane) EXPECT_NEAR(out.color[0][0][lane], 1.0f, 1e-6f);
}

// Through the Renderer: a full-screen draw into k_32_32_FLOAT (r and g stored exactly), lit by one light
// straight along the normal (diffuse = albedo · π · 1/π), reads at pixel (i, j) the G-buffer albedo of
// pixel (i, j): the D3D9 centre x_px = i + 1/2 floors to i.
TEST(LayeredMaterialShader, ThroughTheRendererEachPixelReadsItsOwnGBufferTexel) {
  constexpr uint32_t kW = 13, kH = 7;
  core::ImageRgba32f albedo;
  albedo.width = static_cast<int>(kW);
  albedo.height = static_cast<int>(kH);
  for (uint32_t y = 0; y < kH; ++y)
    for (uint32_t x = 0; x < kW; ++x)
      albedo.pixels.insert(albedo.pixels.end(), {0.01f + static_cast<float>(x) / kW,
                                                 0.01f + static_cast<float>(y) / kH, 0.5f, 1.0f});
  LayeredMaterialShader shader;
  shader.gbuffer.albedo = &albedo;
  PunctualLight light;
  light.kind = PunctualLightKind::kDirectional;
  light.direction = glm::vec3(0.0f, 0.0f, -1.0f);
  light.intensity = static_cast<float>(kPi);
  shader.lighting.lights.push_back(light);
  raster::Renderer renderer;
  raster::TargetSetup setup;
  setup.width_px = kW;
  setup.height_px = kH;
  setup.colors.push_back({formats::ColorFormat::k_32_32_FLOAT, 0});
  ASSERT_TRUE(renderer.BeginPass(setup).has_value());
  const std::vector<raster::Vec4> clip = {
      {-1.0f, 1.0f, 0.5f, 1.0f}, {3.0f, 1.0f, 0.5f, 1.0f}, {-1.0f, -3.0f, 0.5f, 1.0f}};
  raster::DrawCall draw;
  draw.vertex_count = 3;
  draw.varying_count = kLayeredMaterialVaryingCount;
  draw.vertex_stage = [&clip](uint32_t i, raster::VertexOutput& out) {
    out.position = clip[i];
    out.varyings[kLayeredMaterialPositionVarying] = {0.0f, 0.0f, 0.0f, 1.0f};
    out.varyings[kLayeredMaterialNormalVarying] = {0.0f, 0.0f, 1.0f, 0.0f};
    out.varyings[kLayeredMaterialUvVarying] = {0.0f, 0.0f, 0.0f, 0.0f};
    out.varyings[kLayeredMaterialPrtVarying] = {1.0f, 1.0f, 1.0f, 0.0f};
    out.varyings[kLayeredMaterialTangentVarying] = {0.0f, 0.0f, 0.0f, 0.0f};
  };
  draw.pixel_shader = &shader;
  ASSERT_TRUE(renderer.Draw(draw).has_value());
  const raster::PassOutput frame = renderer.EndPass();
  const raster::SurfaceImage& image = frame.colors[0];
  for (uint32_t y = 0; y < kH; ++y)
    for (uint32_t x = 0; x < kW; ++x) {
      const uint32_t w = image.WordIndex(x, y, 0);
      const float r = std::bit_cast<float>(image.words[w]), g = std::bit_cast<float>(image.words[w + 1]);
      ASSERT_NEAR(r, 0.01f + static_cast<float>(x) / kW, 1e-6f) << x << "," << y;
      ASSERT_NEAR(g, 0.01f + static_cast<float>(y) / kH, 1e-6f) << x << "," << y;
    }
}

}  // namespace
}  // namespace xs::shaders
