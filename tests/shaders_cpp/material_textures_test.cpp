// The layered material's textures (shaders_cpp/layered_material_shader.h, material.h): normal maps in given
// and quad-derived tangent frames, the albedo texture, the Halo material texture, occlusion, emissive, the
// environment term and the simple-light lobe. Expected values are analytic or re-derived literally here.
#include <cmath>
#include <cstring>
#include <numbers>
#include <random>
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

}  // namespace
}  // namespace xs::shaders
