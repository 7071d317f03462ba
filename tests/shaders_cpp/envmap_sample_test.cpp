// Tests for shaders_cpp/envmap_sample.h (docs/evidence/halo3.md §4.4): LOD = 4·roughness·scale and its
// monotonicity, the reflected view, the RGBM ×256 decode through raster's texture unit, SH-level scaling.
#include "shaders_cpp/envmap_sample.h"

#include <array>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace xs::shaders {
namespace {

raster::Texture ConstantFloatCube(uint32_t n, const std::array<float, 4>& rgba) {
  std::vector<float> face(static_cast<size_t>(n) * n * 4);
  for (size_t i = 0; i < face.size(); ++i) face[i] = rgba[i % 4];
  const std::span<const float> s(face);
  return raster::MakeCubeFromF32(raster::TextureFormat::k_32_32_32_32_FLOAT, {s, s, s, s, s, s}, n, true);
}

raster::SamplerState Trilinear() {
  raster::SamplerState sampler;
  sampler.mag_filter = raster::TextureFilter::kLinear;
  sampler.min_filter = raster::TextureFilter::kLinear;
  sampler.mip_filter = raster::MipFilter::kLinear;
  sampler.address_u = sampler.address_v = raster::AddressMode::kClampToEdge;
  return sampler;
}

TEST(EnvmapSample, LodIsFourRoughnessScaleAndMonotonic) {
  EXPECT_FLOAT_EQ(EnvmapLod(0.25f, 1.0f), 1.0f);
  EXPECT_FLOAT_EQ(EnvmapLod(0.5f, 2.0f), 4.0f);
  EXPECT_EQ(EnvmapLod(-0.1f, 1.0f), 0.0f);
  EXPECT_EQ(EnvmapLod(std::nanf(""), 1.0f), 0.0f);
  for (const float scale : {0.25f, 1.0f, 3.0f}) {
    float previous = -1.0f;
    for (int i = 0; i <= 1000; ++i) {
      const float lod = EnvmapLod(static_cast<float>(i) / 1000.0f, scale);
      EXPECT_GE(lod, previous);
      previous = lod;
    }
  }
}

TEST(EnvmapSample, ReflectMirrorsAboutNormal) {
  const glm::vec3 n(0, 0, 1);
  const glm::vec3 v = glm::normalize(glm::vec3(1, 0, 1));
  const glm::vec3 r = EnvmapReflect(n, v);
  EXPECT_NEAR(r.x, -v.x, 1e-6f);
  EXPECT_NEAR(r.z, v.z, 1e-6f);
  EXPECT_NEAR(glm::length(r), 1.0f, 1e-6f);
}

TEST(EnvmapSample, ConstantCubeAndShLevel) {
  const raster::Texture cube = ConstantFloatCube(8, {2.0f, 0.5f, 0.25f, 1.0f});
  const glm::vec3 n = glm::normalize(glm::vec3(0.3f, 0.8f, -0.5f));
  const glm::vec3 v = glm::normalize(glm::vec3(-0.2f, 0.4f, 0.9f));
  for (const float m : {0.0f, 0.1f, 0.37f, 0.8f, 1.0f}) {
    const glm::vec3 c = SampleEnvmap(cube, Trilinear(), n, v, m);
    EXPECT_FLOAT_EQ(c.x, 2.0f);
    EXPECT_FLOAT_EQ(c.y, 0.5f);
    EXPECT_FLOAT_EQ(c.z, 0.25f);
  }
  EnvmapSampleOptions options;
  options.sh_glossy_level = glm::vec3(0.5f, 0.0f, -1.0f);  // floored at 0.001
  const glm::vec3 c = SampleEnvmap(cube, Trilinear(), n, v, 0.3f, options);
  EXPECT_FLOAT_EQ(c.x, 1.0f);
  EXPECT_FLOAT_EQ(c.y, 0.5f * kEnvmapMinLowFrequencySpecular);
  EXPECT_FLOAT_EQ(c.z, 0.25f * kEnvmapMinLowFrequencySpecular);
}

TEST(EnvmapSample, Rgbm256DecodesThroughRgba8Cube) {
  // Codes (r, g, b, a) = (255, 128, 0, 64): decoded rgb = code/255 · 64/255 · 256.
  const std::vector<uint8_t> face = [] {
    std::vector<uint8_t> f;
    for (int i = 0; i < 16; ++i) f.insert(f.end(), {255, 128, 0, 64});
    return f;
  }();
  std::vector<std::vector<raster::TextureLevel>> faces(6);
  for (auto& f : faces) f.push_back({4, 4, face});
  const raster::Texture cube = raster::MakeCubeFromLevels(raster::TextureFormat::k_8_8_8_8, std::move(faces));
  EnvmapSampleOptions options;
  options.encoding = EnvmapEncoding::kRgbm256;
  const glm::vec3 c = SampleEnvmap(cube, Trilinear(), glm::vec3(0, 1, 0), glm::vec3(0, 1, 0), 0.5f, options);
  const float a = 64.0f / 255.0f * 256.0f;
  EXPECT_NEAR(c.x, 1.0f * a, 1e-5f);
  EXPECT_NEAR(c.y, 128.0f / 255.0f * a, 1e-5f);
  EXPECT_NEAR(c.z, 0.0f, 1e-6f);
}

}  // namespace
}  // namespace xs::shaders
