// Light-mapped shading (shaders_cpp/pixel/lightmap_sampling.h, material.h MaterialLightmapTexel): the float
// page's bilinear rule against a double reference, the material's light-map diffuse against Halo's formula
// written out by hand (docs/evidence/halo3.md §3.3), the 9-coefficient texel against the same SH given as the
// probe, the pixel shader sampling the page at uv1, and SampleBlock against Sample.
#include "shaders_cpp/pixel/lightmap_sampling.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "shaders_cpp/math/material.h"
#include "shaders_cpp/math/sh_basis.h"

namespace xs::shaders {
namespace {

FloatLightmapPage RandomPage(uint32_t w, uint32_t h, bool full, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> value(-2.0f, 5.0f);
  FloatLightmapPage page;
  page.width = w;
  page.height = h;
  page.full = full;
  for (auto& c : page.shipped) {
    c.resize(static_cast<size_t>(w) * h);
    for (float& v : c) v = value(rng);
  }
  for (auto& c : page.sh9) {
    c.resize(static_cast<size_t>(w) * h);
    for (float& v : c) v = value(rng);
  }
  return page;
}

// Spec-literal bilinear in double: texel centres at (i + 0.5)/size, clamp-to-edge.
double ReferenceBilinear(const std::vector<float>& c, uint32_t w, uint32_t h, double u, double v) {
  const double s = u * w - 0.5, t = v * h - 0.5;
  const double x0 = std::floor(s), y0 = std::floor(t);
  const auto at = [&](double x, double y) {
    const auto xi = static_cast<size_t>(std::clamp(x, 0.0, w - 1.0));
    const auto yi = static_cast<size_t>(std::clamp(y, 0.0, h - 1.0));
    return double{c[yi * w + xi]};
  };
  const double fx = s - x0, fy = t - y0;
  return (at(x0, y0) * (1 - fx) + at(x0 + 1, y0) * fx) * (1 - fy) +
         (at(x0, y0 + 1) * (1 - fx) + at(x0 + 1, y0 + 1) * fx) * fy;
}

TEST(LightmapSampling, TexelCentresAreExactAndBilinearMatchesTheReference) {
  const FloatLightmapPage page = RandomPage(8, 4, false, 7);
  for (uint32_t y = 0; y < 4; ++y)
    for (uint32_t x = 0; x < 8; ++x) {
      const MaterialLightmapTexel t =
          page.Sample((static_cast<float>(x) + 0.5f) / 8.0f, (static_cast<float>(y) + 0.5f) / 4.0f);
      ASSERT_EQ(t.shipped.linear[2].g, page.shipped[7][y * 8 + x]);
      ASSERT_EQ(t.shipped.dominant_intensity.b, page.shipped[14][y * 8 + x]);
    }
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> uv(-0.2f, 1.2f);  // outside [0, 1]: clamp to edge
  for (int i = 0; i < 500; ++i) {
    const float u = uv(rng), v = uv(rng);
    const MaterialLightmapTexel t = page.Sample(u, v);
    for (size_t k = 0; k < 4; ++k)
      for (int c = 0; c < 3; ++c)
        ASSERT_NEAR(t.shipped.linear[k][c], ReferenceBilinear(page.shipped[3 * k + c], 8, 4, u, v), 2e-6)
            << u << "," << v;
  }
  const FloatLightmapPage full = RandomPage(5, 3, true, 9);
  const MaterialLightmapTexel t = full.Sample(0.37f, 0.61f);
  ASSERT_TRUE(t.full);
  for (size_t k = 0; k < 9; ++k)
    EXPECT_NEAR(t.sh9[k].r, ReferenceBilinear(full.sh9[3 * k], 5, 3, 0.37f, 0.61f), 2e-6);
}

MaterialParams DiffuseOnly() {
  MaterialParams p;
  p.albedo = glm::vec3(1.0f);
  p.specular_coefficient = 0.0f;
  return p;
}

// The shipped texel's diffuse is Halo's ravi_order_2_with_dominant_light, written out here in double from
// docs/evidence/halo3.md §3.1 and §3.3: d from the luminance-weighted band-1 vectors, the light subtracted
// with 0.2820948 / 0.4886025, the remainder's l ≤ 1 irradiance / π, plus 0.281·max(n·d, 0)·I.
// SampleBlock (the float page's own and the base class's per-lane one) gives Sample's bits on the live lanes
// and zeros elsewhere, at random, off-page and non-finite uv.
TEST(LightmapSampling, SampleBlockEqualsSamplePerLane) {
  struct PerLane final : LightmapPageSource {
    const FloatLightmapPage* page = nullptr;
    MaterialLightmapTexel Sample(float u, float v) const override { return page->Sample(u, v); }
  };
  std::mt19937 rng(17);
  std::uniform_real_distribution<float> coord(-0.3f, 1.3f);
  const float kEdges[] = {0.0f, -0.0f, 1.0f, 1e30f, -1e30f, 1e-40f, INFINITY, -INFINITY, NAN};
  for (const auto& [w, h] : {std::pair{1u, 1u}, std::pair{5u, 3u}, std::pair{16u, 9u}, std::pair{0u, 4u}}) {
    const FloatLightmapPage page = RandomPage(w, h, false, w * 31 + h);
    PerLane per_lane;
    per_lane.page = &page;
    for (int block = 0; block < 200; ++block) {
      float u[kMaterialLanes], v[kMaterialLanes];
      for (int lane = 0; lane < kMaterialLanes; ++lane) {
        u[lane] = rng() % 8 == 0 ? kEdges[rng() % 9] : coord(rng);
        v[lane] = rng() % 8 == 0 ? kEdges[rng() % 9] : coord(rng);
      }
      const uint32_t live = block % 4 == 0 ? 0xffffu : static_cast<uint32_t>(rng()) & 0xffffu;
      for (const LightmapPageSource* source : {static_cast<const LightmapPageSource*>(&page),
                                               static_cast<const LightmapPageSource*>(&per_lane)}) {
        MaterialSurfaceBlock b;
        source->SampleBlock(u, v, live, b);
        for (int lane = 0; lane < kMaterialLanes; ++lane) {
          const LightmapTexelLinearDominantf want =
              (live >> lane) & 1u ? page.Sample(u[lane], v[lane]).shipped : LightmapTexelLinearDominantf{};
          for (int c = 0; c < 3; ++c) {
            for (size_t i = 0; i < 4; ++i)
              ASSERT_EQ(std::bit_cast<uint32_t>(want.linear[i][c]),
                        std::bit_cast<uint32_t>(b.lightmap_linear[i][c][lane]))
                  << w << "x" << h << " lane " << lane;
            ASSERT_EQ(std::bit_cast<uint32_t>(want.dominant_intensity[c]),
                      std::bit_cast<uint32_t>(b.lightmap_intensity[c][lane]))
                << w << "x" << h << " lane " << lane;
          }
        }
      }
    }
  }
}

TEST(LightmapMaterial, ShippedDiffuseIsHalosFormulaAndReplacesProbeAndPrt) {
  LightmapTexelLinearDominantf texel;
  texel.linear = {glm::vec3(3.0f, 2.5f, 2.0f), glm::vec3(0.4f, 0.3f, 0.1f), glm::vec3(1.1f, 0.9f, 0.7f),
                  glm::vec3(-0.5f, -0.2f, 0.0f)};
  texel.dominant_intensity = glm::vec3(1.5f, 1.2f, 0.9f);
  const glm::dvec3 w(0.212656, 0.715158, 0.0721856);
  const auto dot3 = [&](const glm::vec3& a) { return glm::dot(glm::dvec3(a), w); };
  const glm::dvec3 d =
      glm::normalize(glm::dvec3(-dot3(texel.linear[3]), -dot3(texel.linear[1]), dot3(texel.linear[2])));
  const double pi = std::numbers::pi, k0 = 0.5 / std::sqrt(pi), k1 = std::sqrt(3.0 / (4.0 * pi));
  MaterialLighting lighting;
  lighting.sh[0] = glm::vec3(1e4f);  // a bright probe, which must not be used
  MaterialSurface s;
  s.prt_ratio = 0.1f;  // must not be used either
  s.lightmap = MaterialLightmapTexel{false, texel, {}};
  for (const glm::vec3 n : {glm::vec3(0, 0, 1), glm::normalize(glm::vec3(0.3f, 0.5f, 0.8f)),
                            glm::normalize(glm::vec3(-0.7f, 0.1f, 0.2f))}) {
    s.normal = s.vertex_normal = n;
    s.position = glm::vec3(0.0f);
    s.eye = n;
    const glm::vec3 got = EvaluateLayeredMaterialTerms(DiffuseOnly(), lighting, s).diffuse;
    for (int c = 0; c < 3; ++c) {
      const double i = texel.dominant_intensity[c];
      const double l0 = texel.linear[0][c] - 0.2820948 * i;
      // CS band 1 as a vector (−L11, −L1−1, L10) (§3.1), minus the light's K1·I·d.
      const glm::dvec3 band =
          glm::dvec3(-texel.linear[3][c], -texel.linear[1][c], texel.linear[2][c]) - 0.4886025 * i * d;
      const double e = k0 * l0 + (2.0 / 3.0) * k1 * glm::dot(band, glm::dvec3(n)) +
                       0.281 * std::max(glm::dot(glm::dvec3(n), d), 0.0) * i;
      EXPECT_NEAR(got[c], std::max(e, 0.0), 1e-5 * std::max(1.0, e))
          << "n " << n.x << "," << n.y << "," << n.z;
    }
  }
}

// A 9-coefficient texel is exactly the probe path with that SH as the probe and PRT off: bit for bit, for
// every term (specular and environment included), since the same SH reaches the same code.
TEST(LightmapMaterial, FullTexelEqualsTheSameShAsTheProbe) {
  ShRgb9f sh{};
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> value(-1.0f, 4.0f);
  for (glm::vec3& c : sh) c = glm::vec3(value(rng), value(rng), value(rng));
  sh[0] += glm::vec3(10.0f);
  MaterialParams params;
  params.albedo = glm::vec3(0.6f, 0.5f, 0.4f);
  params.specular_coefficient = 0.5f;
  MaterialLighting probe;
  probe.sh = sh;
  MaterialSurface direct;
  direct.normal = direct.vertex_normal = glm::normalize(glm::vec3(0.2f, 0.3f, 0.9f));
  direct.eye = glm::vec3(0.0f, 1.0f, 3.0f);
  MaterialSurface mapped = direct;
  mapped.prt_ratio = 0.3f;
  mapped.specular_occlusion = 0.4f;
  mapped.lightmap = MaterialLightmapTexel{true, {}, sh};
  params.area_specular.dominant_light = DominantLightDirection(sh);
  const MaterialTerms a = EvaluateLayeredMaterialTerms(params, probe, direct);
  const MaterialTerms b = EvaluateLayeredMaterialTerms(params, MaterialLighting{}, mapped);
  EXPECT_EQ(a.diffuse, b.diffuse);
  EXPECT_EQ(a.specular, b.specular);
  EXPECT_EQ(a.total, b.total);
}

}  // namespace
}  // namespace xs::shaders
