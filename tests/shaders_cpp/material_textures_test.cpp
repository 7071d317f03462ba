// The layered material's textures (shaders_cpp/layered_material_shader.h, material.h): normal maps in given
// and quad-derived tangent frames, the albedo texture, the Halo material texture, occlusion, emissive, the
// environment term and the simple-light lobe. Expected values are analytic or re-derived literally here.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <numbers>
#include <random>
#include <span>
#include <vector>

#include <gtest/gtest.h>

#include "shaders_cpp/gbuffer.h"
#include "shaders_cpp/layered_material_shader.h"
#include "shaders_cpp/material.h"

namespace xs::shaders {
namespace {

// A uniform w×h float texture (exact values, no quantisation), no mips.
raster::Texture UniformF32(const glm::vec4& v, uint32_t w = 2, uint32_t h = 2) {
  std::vector<float> px;
  for (uint32_t i = 0; i < w * h; ++i) px.insert(px.end(), {v.x, v.y, v.z, v.w});
  return raster::MakeTexture2DFromF32(raster::TextureFormat::k_32_32_32_32_FLOAT, px, w, h, false);
}

// The texel that encodes tangent-space normal n (rgb = n·0.5 + 0.5).
glm::vec4 NormalTexel(const glm::vec3& n) { return glm::vec4(n * 0.5f + 0.5f, 1.0f); }

void ExpectVecNear(const glm::vec3& a, const glm::vec3& b, float tol, const char* what) {
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(a[c], b[c], tol) << what << " component " << c;
}

// A block with every lane on the plane z = 0, vertex normal +z, PRT terms 1, tangent `tangent`, and uv0 such
// that u grows along +x and glTF v along −y (image top = +y): pixel (x, y) of the block is at world
// (x, −y, 0)·0.1 with uv (x, y)·0.05 + 0.1 (screen y down = world −y = glTF v up).
raster::PixelInputs PlaneBlock(const glm::vec4& tangent, bool mirror_u = false) {
  raster::PixelInputs in{};
  in.varying_count = kLayeredMaterialVaryingCount;
  for (int lane = 0; lane < raster::kBlockLanes; ++lane) {
    const float x = static_cast<float>(raster::LaneX(lane)), y = static_cast<float>(raster::LaneY(lane));
    const float pos[4] = {0.1f * x, -0.1f * y, 0.0f, 1.0f};
    const float nrm[4] = {0.0f, 0.0f, 1.0f, 0.0f};
    const float uv[4] = {(mirror_u ? -0.05f : 0.05f) * x + 0.5f, 0.05f * y + 0.1f, 0.0f, 0.0f};
    const float prt[4] = {1.0f, 1.0f, 1.0f, 0.0f};
    const float tan[4] = {tangent.x, tangent.y, tangent.z, tangent.w};
    for (int c = 0; c < 4; ++c) {
      in.varyings[kLayeredMaterialPositionVarying][c][lane] = pos[c];
      in.varyings[kLayeredMaterialNormalVarying][c][lane] = nrm[c];
      in.varyings[kLayeredMaterialUvVarying][c][lane] = uv[c];
      in.varyings[kLayeredMaterialPrtVarying][c][lane] = prt[c];
      in.varyings[kLayeredMaterialTangentVarying][c][lane] = tan[c];
    }
    in.x_px[lane] = x + 0.5f;
    in.y_px[lane] = y + 0.5f;
  }
  in.live_mask = 0xffffu;
  return in;
}

// The shading normal of every lane, read from the G-buffer shader's target 1 (decoded).
std::vector<glm::vec3> ShadingNormals(const MaterialParams& params, const raster::PixelInputs& in) {
  AlbedoNormalShader shader;
  shader.params = params;
  raster::PixelOutputs out{};
  shader.Shade(in, out);
  std::vector<glm::vec3> n;
  for (int lane = 0; lane < raster::kBlockLanes; ++lane)
    n.push_back(glm::vec3(out.color[1][0][lane], out.color[1][1][lane], out.color[1][2][lane]) * 2.0f - 1.0f);
  return n;
}

TEST(NormalMap, DecodeFollowsGltf) {
  ExpectVecNear(DecodeNormalTexel(glm::vec3(0.5f, 0.5f, 1.0f), 1.0f), glm::vec3(0, 0, 1), 0.0f, "flat");
  // (0.8, 0.5, 0.9) -> (0.6, 0, 0.8), already unit; scale 2 -> normalize(1.2, 0, 0.8).
  ExpectVecNear(DecodeNormalTexel(glm::vec3(0.8f, 0.5f, 0.9f), 1.0f), glm::vec3(0.6f, 0.0f, 0.8f), 1e-6f,
                "s1");
  const float len = std::sqrt(1.44f + 0.64f);
  ExpectVecNear(DecodeNormalTexel(glm::vec3(0.8f, 0.5f, 0.9f), 2.0f), glm::vec3(1.2f / len, 0.0f, 0.8f / len),
                1e-6f, "s2");
  ExpectVecNear(DecodeNormalTexel(glm::vec3(0.5f, 0.5f, 0.5f), 1.0f), glm::vec3(0, 0, 1), 0.0f, "zero");
}

TEST(NormalMap, PerturbInTheTangentFrameBothHandednesses) {
  const glm::vec3 nx(0.6f, 0.0f, 0.8f), ny(0.0f, 0.6f, 0.8f);
  // N = +z, T = +x: B = w·cross(z, x) = w·(+y).
  ExpectVecNear(PerturbNormal(glm::vec3(0, 0, 2), glm::vec4(1, 0, 0, 1), nx), glm::vec3(0.6f, 0, 0.8f), 1e-6f,
                "x+");
  ExpectVecNear(PerturbNormal(glm::vec3(0, 0, 2), glm::vec4(1, 0, 0, 1), ny), glm::vec3(0, 0.6f, 0.8f), 1e-6f,
                "y+");
  ExpectVecNear(PerturbNormal(glm::vec3(0, 0, 2), glm::vec4(1, 0, 0, -1), ny), glm::vec3(0, -0.6f, 0.8f),
                1e-6f, "y-");
  ExpectVecNear(PerturbNormal(glm::vec3(0, 0, 2), glm::vec4(1, 0, 0, -1), nx), glm::vec3(0.6f, 0, 0.8f),
                1e-6f, "x-");
  // T not orthogonal to N and not unit: Gram–Schmidt gives T = +x again.
  ExpectVecNear(PerturbNormal(glm::vec3(0, 0, 1), glm::vec4(3, 0, 3, 1), nx), glm::vec3(0.6f, 0, 0.8f), 1e-6f,
                "gs");
  // Rotated frame: N = +y, T = +z, B = cross(y, z) = +x.
  ExpectVecNear(PerturbNormal(glm::vec3(0, 1, 0), glm::vec4(0, 0, 1, 1), ny), glm::vec3(0.6f, 0.8f, 0), 1e-6f,
                "rot");
  // Degenerate T (parallel to N): unperturbed.
  ExpectVecNear(PerturbNormal(glm::vec3(0, 0, 1), glm::vec4(0, 0, 5, 1), nx), glm::vec3(0, 0, 1), 0.0f,
                "degenerate");
}

TEST(NormalMap, FlatMapIsTheIdentityInTheShader) {
  MaterialParams p;
  const raster::Texture flat = UniformF32(glm::vec4(0.5f, 0.5f, 1.0f, 1.0f));
  p.normal_texture = &flat;
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  raster::PixelInputs in = PlaneBlock(glm::vec4(1, 0, 0, 1));
  for (int lane = 0; lane < raster::kBlockLanes; ++lane) {  // random normals and tangents, both signs
    for (int c = 0; c < 3; ++c) {
      in.varyings[kLayeredMaterialNormalVarying][c][lane] = u(rng) + (c == 2 ? 2.0f : 0.0f);
      in.varyings[kLayeredMaterialTangentVarying][c][lane] = u(rng) + (c == 0 ? 2.0f : 0.0f);
    }
    in.varyings[kLayeredMaterialTangentVarying][3][lane] = lane % 3 == 0 ? 0.0f : (lane % 2 ? 1.0f : -1.0f);
  }
  const std::vector<glm::vec3> n = ShadingNormals(p, in);
  for (int lane = 0; lane < raster::kBlockLanes; ++lane) {
    const glm::vec3 vn(in.varyings[1][0][lane], in.varyings[1][1][lane], in.varyings[1][2][lane]);
    ExpectVecNear(n[static_cast<size_t>(lane)], glm::normalize(vn), 1e-6f, "flat");
  }
}

TEST(NormalMap, TiltedTexelRotatesTheRightWayForBothSigns) {
  MaterialParams p;
  const raster::Texture tilt_y = UniformF32(NormalTexel(glm::vec3(0.0f, 0.6f, 0.8f)));
  const raster::Texture tilt_x = UniformF32(NormalTexel(glm::vec3(0.6f, 0.0f, 0.8f)));
  for (const float w : {1.0f, -1.0f}) {
    p.normal_texture = &tilt_y;
    for (const glm::vec3& n : ShadingNormals(p, PlaneBlock(glm::vec4(1, 0, 0, w))))
      ExpectVecNear(n, glm::vec3(0.0f, 0.6f * w, 0.8f), 1e-6f, "y tilt");
    p.normal_texture = &tilt_x;
    for (const glm::vec3& n : ShadingNormals(p, PlaneBlock(glm::vec4(1, 0, 0, w))))
      ExpectVecNear(n, glm::vec3(0.6f, 0.0f, 0.8f), 1e-6f, "x tilt");
  }
}

// Without TANGENT (w = 0) the frame comes from the quad: T = dP/du, B = −dP/dv (image up). On PlaneBlock
// u grows along +x and v along −y, so T = +x and B = +y; with u mirrored T = −x and B stays +y (w = −1).
TEST(NormalMap, DerivedFrameFromTheQuad) {
  MaterialParams p;
  const raster::Texture tilt_y = UniformF32(NormalTexel(glm::vec3(0.0f, 0.6f, 0.8f)));
  const raster::Texture tilt_x = UniformF32(NormalTexel(glm::vec3(0.6f, 0.0f, 0.8f)));
  for (const bool mirror : {false, true}) {
    p.normal_texture = &tilt_y;
    for (const glm::vec3& n : ShadingNormals(p, PlaneBlock(glm::vec4(0.0f), mirror)))
      ExpectVecNear(n, glm::vec3(0.0f, 0.6f, 0.8f), 1e-5f, "derived y");
    p.normal_texture = &tilt_x;
    for (const glm::vec3& n : ShadingNormals(p, PlaneBlock(glm::vec4(0.0f), mirror)))
      ExpectVecNear(n, glm::vec3(mirror ? -0.6f : 0.6f, 0.0f, 0.8f), 1e-5f, "derived x");
  }
  const std::optional<glm::vec4> t =
      QuadDerivedTangent(glm::vec3(0.1f, 0, 0), glm::vec3(0, -0.1f, 0), glm::vec2(0.05f, 0),
                         glm::vec2(0, 0.05f), glm::vec3(0, 0, 1));
  ASSERT_TRUE(t.has_value());
  ExpectVecNear(glm::vec3(*t), glm::vec3(2.0f, 0.0f, 0.0f), 1e-6f, "dP/du");
  EXPECT_EQ(t->w, 1.0f);
  // A constant uv over the quad has no frame: the normal map is skipped.
  EXPECT_FALSE(QuadDerivedTangent(glm::vec3(0.1f, 0, 0), glm::vec3(0, -0.1f, 0), glm::vec2(0.0f),
                                  glm::vec2(0.0f), glm::vec3(0, 0, 1))
                   .has_value());
  raster::PixelInputs in = PlaneBlock(glm::vec4(0.0f));
  for (int lane = 0; lane < raster::kBlockLanes; ++lane)
    in.varyings[kLayeredMaterialUvVarying][0][lane] = in.varyings[kLayeredMaterialUvVarying][1][lane] = 0.25f;
  for (const glm::vec3& n : ShadingNormals(p, in)) ExpectVecNear(n, glm::vec3(0, 0, 1), 0.0f, "no frame");
}

TEST(NormalMap, VertexNormalStaysForTheClampAndNormalScaleApplies) {
  MaterialParams p;
  const raster::Texture tilt_x = UniformF32(NormalTexel(glm::vec3(0.6f, 0.0f, 0.8f)));
  p.normal_texture = &tilt_x;
  p.normal_scale = 0.5f;  // (0.3, 0, 0.8) normalised
  const raster::PixelInputs in = PlaneBlock(glm::vec4(1, 0, 0, 1));
  MaterialSurface s[4];
  float alpha[4];
  LayeredMaterialQuadSurfaces(p, in, 2, glm::vec3(0, 0, 1), false, QuadTextureSet{}, s, alpha);
  const float len = std::sqrt(0.09f + 0.64f);
  for (int i = 0; i < 4; ++i) {
    ExpectVecNear(s[i].vertex_normal, glm::vec3(0, 0, 1), 0.0f, "vertex normal");
    ExpectVecNear(s[i].normal, glm::vec3(0.3f / len, 0.0f, 0.8f / len), 1e-6f, "scaled");
    EXPECT_EQ(alpha[i], 1.0f);
  }
}

// Every lane's output, normal map and derived frames included, depends on its own quad only.
TEST(NormalMap, OutputDoesNotDependOnOtherQuads) {
  std::vector<float> px;
  std::mt19937 rng(17);
  std::uniform_real_distribution<float> u01(0.0f, 1.0f);
  for (int i = 0; i < 8 * 8; ++i) px.insert(px.end(), {u01(rng), u01(rng), 0.6f + 0.4f * u01(rng), 1.0f});
  const raster::Texture bumps =
      raster::MakeTexture2DFromF32(raster::TextureFormat::k_32_32_32_32_FLOAT, px, 8, 8, true);
  LayeredMaterialShader shader;
  shader.params.normal_texture = &bumps;
  shader.params.normal_sampler.min_filter = raster::TextureFilter::kLinear;
  shader.params.normal_sampler.mag_filter = raster::TextureFilter::kLinear;
  shader.params.normal_sampler.mip_filter = raster::MipFilter::kLinear;
  shader.params.specular_coefficient = 1.0f;
  shader.params.roughness = 0.3f;
  PunctualLight light;
  light.position = glm::vec3(0.2f, 0.1f, 1.0f);
  shader.lighting.lights.push_back(light);
  shader.eye = glm::vec3(0.0f, 0.0f, 2.0f);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  const auto random_block = [&] {
    raster::PixelInputs in = PlaneBlock(glm::vec4(0.0f));
    for (int lane = 0; lane < raster::kBlockLanes; ++lane) {
      for (int c = 0; c < 2; ++c) {
        in.varyings[kLayeredMaterialPositionVarying][c][lane] += 0.02f * u(rng);
        in.varyings[kLayeredMaterialUvVarying][c][lane] += 0.3f * u(rng);
        in.varyings[kLayeredMaterialNormalVarying][c][lane] = 0.2f * u(rng);
      }
      in.varyings[kLayeredMaterialTangentVarying][0][lane] = 1.0f;
      in.varyings[kLayeredMaterialTangentVarying][3][lane] = (lane / 4) % 2 ? 0.0f : -1.0f;  // derived, given
    }
    return in;
  };
  const raster::PixelInputs base = random_block();
  raster::PixelOutputs base_out{};
  shader.Shade(base, base_out);
  for (int quad = 0; quad < 4; ++quad) {
    raster::PixelInputs other = random_block();
    for (int v = 0; v < kLayeredMaterialVaryingCount; ++v)
      for (int c = 0; c < 4; ++c)
        for (int i = 0; i < 4; ++i) other.varyings[v][c][quad * 4 + i] = base.varyings[v][c][quad * 4 + i];
    raster::PixelOutputs out{};
    shader.Shade(other, out);
    for (int i = 0; i < 4; ++i)
      for (int c = 0; c < 4; ++c) {
        const int lane = quad * 4 + i;
        EXPECT_EQ(std::memcmp(&out.color[0][c][lane], &base_out.color[0][c][lane], sizeof(float)), 0) << lane;
      }
  }
}

// ---- Albedo, material, occlusion, emissive textures; the environment term; simple lights ----------------

// Constant radiance `r` as CS SH: L0 = r·2√π.
ShRgb9f ConstantRadiance(float r) {
  ShRgb9f sh{};
  sh[0] = glm::vec3(static_cast<float>(r * 2.0 * std::sqrt(std::numbers::pi)));
  return sh;
}

// A 1×1 area table with constant C0 and stored D0 (synthetic values: enough to switch the term on).
AreaSpecularTables ConstantTable() {
  AreaSpecularTables t;
  t.view_count = 1;
  t.roughness_count = 1;
  t.texels.assign(kAreaSpecularFloatsPerTexel, 0.0f);
  t.texels[0] = 0.6f;
  t.texels[6] = 20.0f;
  return t;
}

// A cube whose six faces are uniform colours (so every LOD and filter returns the face's colour), with mips.
raster::Texture FaceColorCube(const glm::vec3 colors[6]) {
  std::vector<float> faces[6];
  std::array<std::span<const float>, 6> spans;
  for (int f = 0; f < 6; ++f) {
    for (int i = 0; i < 16; ++i)
      faces[f].insert(faces[f].end(), {colors[f].x, colors[f].y, colors[f].z, 1.0f});
    spans[static_cast<size_t>(f)] = faces[f];
  }
  return raster::MakeCubeFromF32(raster::TextureFormat::k_32_32_32_32_FLOAT, spans, 4, true);
}

// A shader with every layer on: SH, tables, environment cube, one point light, self-illumination.
struct FullSetup {
  AreaSpecularTables tables = ConstantTable();
  glm::vec3 face_colors[6] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}, {0.25f, 0.5f, 0.75f}, {1, 0, 1}};
  raster::Texture cube = FaceColorCube(face_colors);
  LayeredMaterialShader shader;
  FullSetup() {
    MaterialParams& p = shader.params;
    p.albedo = glm::vec3(0.8f, 0.6f, 0.4f);
    p.specular_coefficient = 0.7f;
    p.albedo_blend = 0.3f;
    p.environment_contribution = 0.9f;
    p.roughness = 0.35f;
    p.self_illum_color = glm::vec3(0.1f, 0.2f, 0.3f);
    p.self_illum_intensity = 2.0f;
    shader.lighting.sh = ConstantRadiance(1.5f);
    shader.lighting.area_tables = &tables;
    shader.lighting.environment = &cube;
    shader.lighting.environment_sampler.min_filter = raster::TextureFilter::kLinear;
    shader.lighting.environment_sampler.mag_filter = raster::TextureFilter::kLinear;
    shader.lighting.environment_sampler.mip_filter = raster::MipFilter::kLinear;
    PunctualLight light;
    light.position = glm::vec3(0.3f, 0.2f, 1.0f);
    light.intensity = 2.0f;
    shader.lighting.lights.push_back(light);
    shader.eye = glm::vec3(0.1f, -0.2f, 2.0f);
  }
};

std::vector<glm::vec4> ShadeBlock(const LayeredMaterialShader& shader, const raster::PixelInputs& in) {
  raster::PixelOutputs out{};
  shader.Shade(in, out);
  std::vector<glm::vec4> c;
  for (int lane = 0; lane < raster::kBlockLanes; ++lane)
    c.emplace_back(out.color[0][0][lane], out.color[0][1][lane], out.color[0][2][lane],
                   out.color[0][3][lane]);
  return c;
}

void ExpectBlocksNear(const std::vector<glm::vec4>& a, const std::vector<glm::vec4>& b, float rel,
                      const char* what) {
  for (size_t i = 0; i < a.size(); ++i)
    for (int c = 0; c < 4; ++c)
      EXPECT_NEAR(a[i][c], b[i][c], rel * std::abs(b[i][c]) + 1e-7f) << what << " " << i;
}

TEST(MaterialTextures, ConstantAlbedoTextureEqualsScaledAlbedo) {
  FullSetup f;
  const raster::PixelInputs in = PlaneBlock(glm::vec4(0.0f));
  const glm::vec3 tint(0.25f, 0.5f, 0.75f);
  const raster::Texture tex = UniformF32(glm::vec4(tint, 1.0f));
  LayeredMaterialShader scaled = f.shader;
  scaled.params.albedo *= tint;
  f.shader.params.albedo_texture = &tex;
  ExpectBlocksNear(ShadeBlock(f.shader, in), ShadeBlock(scaled, in), 1e-6f, "textured vs scaled");
  // Analytic: diffuse only under constant radiance 1.5 is the white furnace, 1.5 · albedo · tint.
  f.shader.params.specular_coefficient = 0.0f;
  f.shader.params.self_illum_intensity = 0.0f;
  f.shader.lighting.lights.clear();
  for (const glm::vec4& c : ShadeBlock(f.shader, in))
    ExpectVecNear(glm::vec3(c), 1.5f * glm::vec3(0.8f, 0.6f, 0.4f) * tint, 1e-6f, "furnace");
}

TEST(MaterialTextures, UvSetAndTransformPickTheTexel) {
  // 2×1 point-sampled texture: left texel red-ish 0.25, right 0.75. uv1 (zw) = (0.1, 0.5) selects the left
  // one; an offset of +0.5 in u moves it to the right one.
  const std::vector<float> px = {0.25f, 0.25f, 0.25f, 1.0f, 0.75f, 0.75f, 0.75f, 1.0f};
  const raster::Texture tex =
      raster::MakeTexture2DFromF32(raster::TextureFormat::k_32_32_32_32_FLOAT, px, 2, 1, false);
  AlbedoNormalShader shader;
  shader.params.albedo_texture = &tex;
  shader.params.albedo_uv.set = 1;
  raster::PixelInputs in = PlaneBlock(glm::vec4(0.0f));
  for (int lane = 0; lane < raster::kBlockLanes; ++lane) {
    in.varyings[kLayeredMaterialUvVarying][2][lane] = 0.1f;
    in.varyings[kLayeredMaterialUvVarying][3][lane] = 0.5f;
  }
  raster::PixelOutputs out{};
  shader.Shade(in, out);
  for (int lane = 0; lane < raster::kBlockLanes; ++lane) EXPECT_EQ(out.color[0][0][lane], 0.25f);
  shader.params.albedo_uv.transform = glm::mat3(1.0f);
  shader.params.albedo_uv.transform[2] = glm::vec3(0.5f, 0.0f, 1.0f);  // column 2: translate u by 0.5
  shader.Shade(in, out);
  for (int lane = 0; lane < raster::kBlockLanes; ++lane) EXPECT_EQ(out.color[0][0][lane], 0.75f);
}

// The environment term against SampleEnvmap called directly (material.h: env = ks · ke · occlusion ·
// cube(R, 4m) · max(level, 0.001), level = sh_gloss · specular_occlusion with tables, F0 · so without), and
// against the face colour it must be (uniform faces).
TEST(MaterialTextures, EnvironmentTermEqualsSampleEnvmapTimesTheFactors) {
  FullSetup f;
  const MaterialParams& p = f.shader.params;
  MaterialSurface s;
  s.position = glm::vec3(0.0f);
  s.normal = s.vertex_normal = glm::normalize(glm::vec3(0.2f, 0.1f, 1.0f));
  s.eye = glm::vec3(0.0f, 0.0f, 3.0f);
  s.specular_occlusion = 0.8f;
  s.occlusion = 0.6f;
  const glm::vec3 n = glm::normalize(s.normal), v = glm::normalize(s.eye - s.position);
  const glm::vec3 r = 2.0f * glm::dot(n, v) * n - v;
  ASSERT_GT(r.z, std::max(std::abs(r.x), std::abs(r.y)));  // R selects +Z
  const glm::vec3 face = f.face_colors[4];
  const glm::vec3 f0 = p.fresnel_color + (p.albedo - p.fresnel_color) * p.albedo_blend;
  const float k = p.specular_coefficient * p.environment_contribution * s.occlusion;

  // Without tables: level F0 · so.
  MaterialLighting no_tables = f.shader.lighting;
  no_tables.area_tables = nullptr;
  const MaterialTerms t0 = EvaluateLayeredMaterialTerms(p, no_tables, s);
  EnvmapSampleOptions o;
  o.sh_glossy_level = f0 * s.specular_occlusion;
  const glm::vec3 direct = SampleEnvmap(f.cube, no_tables.environment_sampler, n, v, p.roughness, o);
  ExpectVecNear(t0.environment, k * direct, 1e-6f, "SampleEnvmap, no tables");
  ExpectVecNear(t0.environment, k * face * glm::max(f0 * 0.8f, glm::vec3(0.001f)), 1e-6f, "face, no tables");

  // With tables: level sh_gloss · so, where sh_gloss = specular / (ks · occlusion · area · so) without
  // lights.
  MaterialLighting with_tables = f.shader.lighting;
  with_tables.lights.clear();
  const MaterialTerms t1 = EvaluateLayeredMaterialTerms(p, with_tables, s);
  ASSERT_GT(t1.specular.r, 0.0f);
  const glm::vec3 sh_gloss = t1.specular / (p.specular_coefficient * s.occlusion * s.specular_occlusion);
  ExpectVecNear(t1.environment, k * face * glm::max(sh_gloss * 0.8f, glm::vec3(0.001f)), 1e-6f, "tables");
  // environment_contribution 0 or specular 0 switch it off.
  MaterialParams off = p;
  off.environment_contribution = 0.0f;
  ExpectVecNear(EvaluateLayeredMaterialTerms(off, with_tables, s).environment, glm::vec3(0.0f), 0.0f,
                "ke = 0");
}

TEST(MaterialTextures, HaloMaterialTextureReplacesTheChannels) {
  FullSetup f;
  const raster::PixelInputs in = PlaneBlock(glm::vec4(0.0f));
  // r = 0: no specular layer at all; diffuse coefficient 1 − 0 = 1 (§4.3 step 4).
  const raster::Texture no_spec = UniformF32(glm::vec4(0.0f, 0.9f, 1.0f, 0.5f));
  f.shader.params.material_texture = &no_spec;
  f.shader.params.specular_coefficient = 1.0f;  // overridden by the texel
  f.shader.params.diffuse_coefficient = 0.25f;  // overridden by 1 − r
  LayeredMaterialShader diffuse_only = f.shader;
  diffuse_only.params.material_texture = nullptr;
  diffuse_only.params.specular_coefficient = 0.0f;
  diffuse_only.params.diffuse_coefficient = 1.0f;
  ExpectBlocksNear(ShadeBlock(f.shader, in), ShadeBlock(diffuse_only, in), 1e-6f, "r = 0");
  for (int lane = 0; lane < 16; ++lane) {
    MaterialSurface s[4];
    float a[4];
    LayeredMaterialQuadSurfaces(f.shader.params, in, lane / 4, f.shader.eye, false, QuadTextureSet{}, s, a);
    const MaterialTerms t = EvaluateLayeredMaterialTerms(f.shader.params, f.shader.lighting, s[lane % 4]);
    ExpectVecNear(t.specular + t.environment, glm::vec3(0.0f), 0.0f, "no specular");
  }
  // r = 0.6, g = 0.5, b = 0.4, a = 0.2: equal to those parameters without a texture, diffuse 0.4.
  const raster::Texture tex = UniformF32(glm::vec4(0.6f, 0.5f, 0.4f, 0.2f));
  f.shader.params.material_texture = &tex;
  LayeredMaterialShader by_params = f.shader;
  by_params.params.material_texture = nullptr;
  by_params.params.specular_coefficient = 0.6f;
  by_params.params.albedo_blend = 0.5f;
  by_params.params.environment_contribution = 0.4f;
  by_params.params.roughness = 0.2f;
  by_params.params.diffuse_coefficient = 1.0f - 0.6f;
  ExpectBlocksNear(ShadeBlock(f.shader, in), ShadeBlock(by_params, in), 1e-6f, "replace");
}

TEST(MaterialTextures, MetallicMultiplyRule) {
  MaterialParams p;
  p.material_texture_rule = MaterialTextureRule::kMetallicMultiply;
  p.diffuse_coefficient = 1.0f;
  p.specular_coefficient = 0.5f;
  p.albedo_blend = 1.0f;
  p.environment_contribution = 0.8f;
  p.roughness = 0.9f;
  MaterialSurface s;
  EffectiveMaterialCoefficients k = ApplyMaterialTexture(p, s);  // no texel: metal, no diffuse
  EXPECT_EQ(k.diffuse_coefficient, 0.0f);
  EXPECT_EQ(k.specular_coefficient, 0.5f);
  s.has_material_texel = true;
  s.material_texel = glm::vec4(1.0f, 0.25f, 0.5f, 0.5f);
  k = ApplyMaterialTexture(p, s);
  EXPECT_EQ(k.specular_coefficient, 0.5f);
  EXPECT_EQ(k.albedo_blend, 0.25f);
  EXPECT_EQ(k.environment_contribution, 0.4f);
  EXPECT_EQ(k.roughness, 0.45f);
  EXPECT_EQ(k.diffuse_coefficient, 0.75f);
  p.material_texture_rule = MaterialTextureRule::kHaloReplace;
  k = ApplyMaterialTexture(p, s);
  EXPECT_EQ(k.specular_coefficient, 1.0f);
  EXPECT_EQ(k.diffuse_coefficient, 0.0f);
  EXPECT_EQ(k.roughness, 0.5f);
}

// Occlusion 0 leaves only the punctual lights (diffuse and specular) and self-illumination.
TEST(MaterialTextures, OcclusionDarkensOnlyTheIndirectTerms) {
  FullSetup f;
  const raster::PixelInputs in = PlaneBlock(glm::vec4(0.0f));
  const raster::Texture black = UniformF32(glm::vec4(0.0f, 0.7f, 0.7f, 1.0f));  // only R is read
  LayeredMaterialShader direct_only = f.shader;
  direct_only.lighting.sh = ShRgb9f{};
  direct_only.lighting.area_tables = nullptr;
  direct_only.lighting.environment = nullptr;
  f.shader.params.occlusion_texture = &black;
  const std::vector<glm::vec4> occluded = ShadeBlock(f.shader, in);
  ExpectBlocksNear(occluded, ShadeBlock(direct_only, in), 1e-6f, "occlusion 0");
  // The indirect part is really there without occlusion, and strength 0.5 halves it (1 + 0.5 (0 − 1)).
  LayeredMaterialShader open = f.shader;
  open.params.occlusion_texture = nullptr;
  const std::vector<glm::vec4> full = ShadeBlock(open, in);
  f.shader.params.occlusion_strength = 0.5f;
  const std::vector<glm::vec4> half = ShadeBlock(f.shader, in);
  for (size_t i = 0; i < full.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      EXPECT_GT(full[i][c] - occluded[i][c], 0.05f) << i;
      EXPECT_NEAR(half[i][c] - occluded[i][c], 0.5f * (full[i][c] - occluded[i][c]), 1e-5f) << i;
    }
}

TEST(MaterialTextures, EmissiveTextureMultipliesSelfIllumination) {
  FullSetup f;
  const raster::PixelInputs in = PlaneBlock(glm::vec4(0.0f));
  const glm::vec3 texel(0.5f, 0.25f, 1.0f);
  const raster::Texture tex = UniformF32(glm::vec4(texel, 1.0f));
  LayeredMaterialShader dark = f.shader;
  dark.params.self_illum_intensity = 0.0f;
  f.shader.params.emissive_texture = &tex;
  const std::vector<glm::vec4> lit = ShadeBlock(f.shader, in), base = ShadeBlock(dark, in);
  const glm::vec3 expected = glm::vec3(0.1f, 0.2f, 0.3f) * texel * 2.0f;  // colour · texel · intensity
  for (size_t i = 0; i < lit.size(); ++i)
    ExpectVecNear(glm::vec3(lit[i] - base[i]), expected, 1e-6f, "emissive");
}

// Halo's simple-light lobe: F0 · p · E · max(L·R, 0)^p with p(0.3) = 3.84539 (docs/evidence/halo3.md §9 row
// 18).
TEST(MaterialTextures, SimpleLightPhongLobe) {
  MaterialParams p;
  p.albedo = glm::vec3(0.0f);
  p.specular_coefficient = 1.0f;
  p.fresnel_color = glm::vec3(0.5f, 0.25f, 1.0f);
  p.roughness = 0.3f;
  p.punctual_specular = PunctualSpecularModel::kSimpleLightPhong;
  MaterialSurface s;  // n = +z, at the origin
  s.eye = glm::normalize(glm::vec3(0.3f, 0.0f, 1.0f)) * 2.0f;
  MaterialLighting lighting;
  PunctualLight light;
  light.kind = PunctualLightKind::kDirectional;
  light.intensity = 2.0f;
  light.direction = -glm::normalize(glm::vec3(-0.3f, 0.0f, 1.0f));  // to_light = R exactly
  lighting.lights.push_back(light);
  const float p_m = 3.84539f;
  glm::vec3 spec = EvaluateLayeredMaterialTerms(p, lighting, s).specular;
  ExpectVecNear(spec, p.fresnel_color * (p_m * 2.0f), 2e-5f, "on the mirror direction");
  // 30 degrees off the mirror direction in the plane: cos^p.
  const glm::vec3 r = glm::normalize(glm::vec3(-0.3f, 0.0f, 1.0f));
  const float a = std::atan2(r.x, r.z) + static_cast<float>(std::numbers::pi / 6.0);
  lighting.lights[0].direction = -glm::vec3(std::sin(a), 0.0f, std::cos(a));
  spec = EvaluateLayeredMaterialTerms(p, lighting, s).specular;
  const float lobe = std::pow(std::cos(static_cast<float>(std::numbers::pi / 6.0)), p_m);
  ExpectVecNear(spec, p.fresnel_color * (p_m * 2.0f * lobe), 2e-5f, "30 degrees off");
  EXPECT_LT(lobe, 0.6f);
}

}  // namespace
}  // namespace xs::shaders
