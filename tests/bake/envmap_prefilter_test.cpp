// Tests for bake/envmap_prefilter.h (docs/evidence/halo3.md §4.4): constancy, energy and spread of both
// prefilters, the binomial ↔ Beckmann equivalence, RGBM ×256 round trip, and the raster texture conversion.
#include "bake/envmap_prefilter.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>

#include "shaders_cpp/math/sh_projection.h"
#include "shaders_cpp/math/sky_map.h"

namespace xs::bake {
namespace {

using shaders::SkyCubeRgb32f;

SkyCubeRgb32f ConstantCube(uint32_t n, const glm::dvec3& value) {
  SkyCubeRgb32f cube;
  cube.face_size_px = n;
  cube.rgb.resize(6u * n * n * 3u);
  for (size_t i = 0; i < cube.rgb.size(); i += 3) {
    cube.rgb[i] = static_cast<float>(value.x);
    cube.rgb[i + 1] = static_cast<float>(value.y);
    cube.rgb[i + 2] = static_cast<float>(value.z);
  }
  return cube;
}

// One texel of +Z set so that its energy L·Ω is 1 (all channels), the rest black.
SkyCubeRgb32f DeltaCube(uint32_t n, uint32_t x, uint32_t y) {
  SkyCubeRgb32f cube = ConstantCube(n, glm::dvec3(0.0));
  const double value = 1.0 / shaders::CubePixelSolidAngleSr(x, y, n);
  const size_t at = cube.FaceOffset(4) + (static_cast<size_t>(y) * n + x) * 3;
  for (size_t c = 0; c < 3; ++c) cube.rgb[at + c] = static_cast<float>(value);
  return cube;
}

// Root-mean-square angle (rad) of the red channel's energy about `centre`.
double RmsAngle(const SkyCubeRgb32f& cube, const glm::dvec3& centre) {
  const uint32_t n = cube.face_size_px;
  double e = 0.0, e2 = 0.0;
  for (uint32_t f = 0; f < 6; ++f) {
    for (uint32_t y = 0; y < n; ++y) {
      for (uint32_t x = 0; x < n; ++x) {
        const glm::dvec3 d = shaders::CubePixelDirection(static_cast<raster::CubeFace>(f), x, y, n);
        const double w = cube.rgb[cube.FaceOffset(f) + (static_cast<size_t>(y) * n + x) * 3] *
                         shaders::CubePixelSolidAngleSr(x, y, n);
        const double a = std::acos(std::clamp(glm::dot(d, centre), -1.0, 1.0));
        e += w;
        e2 += w * a * a;
      }
    }
  }
  return std::sqrt(e2 / e);
}

TEST(EnvmapPrefilter, ConstantCubeStaysConstantAtEveryLevel) {
  const glm::dvec3 value(1.5, 0.7, 0.2);
  const SkyCubeRgb32f cube = ConstantCube(8, value);
  for (const auto method :
       {EnvmapPrefilterMethod::kHaloBinomial, EnvmapPrefilterMethod::kBeckmannReference}) {
    const EnvmapMipChain chain = PrefilterEnvmap(cube, method);
    ASSERT_EQ(chain.levels.size(), 4u);
    for (size_t l = 0; l < chain.levels.size(); ++l) {
      EXPECT_EQ(chain.levels[l].face_size_px, 8u >> l);
      double worst = 0.0;
      for (size_t i = 0; i < chain.levels[l].rgb.size(); ++i) {
        worst = std::max(worst, std::abs(chain.levels[l].rgb[i] / value[static_cast<int>(i % 3)] - 1.0));
      }
      EXPECT_LT(worst, 1e-6) << "level " << l;
    }
  }
}

TEST(EnvmapPrefilter, DeltaSpreadsWithGrowingWidthAndKeepsEnergy) {
  constexpr uint32_t kN = 16;
  const SkyCubeRgb32f delta = DeltaCube(kN, 7, 7);
  const glm::dvec3 centre = shaders::CubePixelDirection(raster::CubeFace::kPositiveZ, 7, 7, kN);
  ASSERT_NEAR(CubeEnergy(delta).x, 1.0, 1e-6);
  for (const auto method :
       {EnvmapPrefilterMethod::kHaloBinomial, EnvmapPrefilterMethod::kBeckmannReference}) {
    const EnvmapMipChain chain = PrefilterEnvmap(delta, method);
    double previous = -1.0;
    double previous_energy = 1.0;
    for (size_t l = 0; l < chain.levels.size(); ++l) {
      const double width = RmsAngle(chain.levels[l], centre);
      const double energy = CubeEnergy(chain.levels[l]).x;
      std::printf("%s level %zu: size %u rms angle %.4f rad, energy %.5f\n",
                  method == EnvmapPrefilterMethod::kHaloBinomial ? "binomial" : "beckmann", l,
                  chain.levels[l].face_size_px, width, energy);
      if (l + 1 < chain.levels.size()) {  // 1x1: 6 texels, skip
        EXPECT_GT(width, previous) << "level " << l;
      }
      previous = width;
      // Binomial energy: within 3 % at level 1; for every level down to 2 x 2, the level-to-level ratio is
      // within 0.05 of the polar gather's cos^10(δ/2) (header). The Beckmann reference normalises per texel,
      // so its energy is a quadrature property (within 5 % down to 2 x 2, measured).
      if (method == EnvmapPrefilterMethod::kHaloBinomial && l >= 1 && chain.levels[l].face_size_px >= 2) {
        const double predicted =
            std::pow(std::cos(BinomialDeltaForLevel(kN, static_cast<uint32_t>(l)) / 2), 10);
        EXPECT_NEAR(energy / previous_energy, predicted, 0.05) << "level " << l;
        if (l == 1) {
          EXPECT_NEAR(energy, 1.0, 0.03);
        }
      }
      if (method == EnvmapPrefilterMethod::kBeckmannReference && chain.levels[l].face_size_px >= 2) {
        EXPECT_NEAR(energy, 1.0, 0.05) << "level " << l;
      }
      previous_energy = energy;
    }
  }
}

TEST(EnvmapPrefilter, BinomialMatchesBeckmannLobeForFittedRoughness) {
  constexpr uint32_t kN = 32;
  constexpr double kDelta = 0.06;
  const SkyCubeRgb32f delta = DeltaCube(kN, 15, 15);
  const SkyCubeRgb32f blurred = BinomialBlur(delta, kN, kDelta);
  // Compare on the +Z face (where all the energy of both lobes lies for these widths).
  const auto face_values = [&](auto&& at) {
    std::vector<double> v;
    for (uint32_t y = 0; y < kN; ++y) {
      for (uint32_t x = 0; x < kN; ++x) v.push_back(at(x, y));
    }
    return v;
  };
  const std::vector<double> binomial = face_values([&](uint32_t x, uint32_t y) {
    return static_cast<double>(blurred.rgb[blurred.FaceOffset(4) + (static_cast<size_t>(y) * kN + x) * 3]);
  });
  double norm = 0.0;
  for (const double b : binomial) norm += b * b;
  const double blurred_energy = CubeEnergy(blurred).x;
  std::printf("single blur at delta %.3f: energy %.5f\n", kDelta, blurred_energy);
  EXPECT_NEAR(blurred_energy, 1.0, 0.02);
  std::vector<glm::dvec3> directions;
  for (uint32_t y = 0; y < kN; ++y) {
    for (uint32_t x = 0; x < kN; ++x) {
      directions.push_back(shaders::CubePixelDirection(raster::CubeFace::kPositiveZ, x, y, kN));
    }
  }
  double best_m = 0.0, best_error = 1e30;
  for (double m = 0.04; m <= 0.1201; m += 0.0025) {
    const std::vector<glm::dvec3> values = BeckmannPrefilterDirections(delta, directions, m);
    std::vector<double> beckmann;
    for (const glm::dvec3& v : values) beckmann.push_back(v.x);
    double err = 0.0;
    for (size_t i = 0; i < binomial.size(); ++i)
      err += (beckmann[i] - binomial[i]) * (beckmann[i] - binomial[i]);
    err = std::sqrt(err / norm);
    if (err < best_error) best_error = err, best_m = m;
  }
  std::printf(
      "binomial delta = %.3f rad ~ Beckmann m = %.4f (m/delta = %.3f; small-angle theory sqrt(1.25) = "
      "1.118 without resampling blur), relative L2 error %.4f\n",
      kDelta, best_m, best_m / kDelta, best_error);
  EXPECT_GT(best_m / kDelta, 1.0);
  EXPECT_LT(best_m / kDelta, 1.5);
  EXPECT_LT(best_error, 0.15);
}

TEST(EnvmapPrefilter, RgbmRoundTripWithinBound) {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> log_value(-8.0, 8.0);
  double worst_ratio = 0.0;
  for (int i = 0; i < 20000; ++i) {
    const glm::dvec3 c(std::exp2(log_value(rng)), std::exp2(log_value(rng)), std::exp2(log_value(rng)));
    const glm::dvec3 d = DecodeRgbm256(EncodeRgbm256(c));
    const double bound = (std::max({c.x, c.y, c.z}) + 256.0 / 255.0) / 510.0;
    for (int k = 0; k < 3; ++k) worst_ratio = std::max(worst_ratio, std::abs(d[k] - c[k]) / bound);
  }
  std::printf("RGBM worst error / bound = %.4f\n", worst_ratio);
  EXPECT_LE(worst_ratio, 1.0 + 1e-9);
  EXPECT_EQ(DecodeRgbm256(EncodeRgbm256(glm::dvec3(0.0))), glm::dvec3(0.0));
  EXPECT_EQ(DecodeRgbm256(EncodeRgbm256(glm::dvec3(256.0, 0.0, 1000.0))), glm::dvec3(256.0, 0.0, 256.0));
}

TEST(EnvmapPrefilter, ChainConvertsToRasterCube) {
  const SkyCubeRgb32f delta = DeltaCube(8, 3, 4);
  const EnvmapMipChain chain = PrefilterEnvmap(delta, EnvmapPrefilterMethod::kHaloBinomial);
  const raster::Texture f32 = EnvmapChainToTextureF32(chain);
  const raster::Texture rgbm = EnvmapChainToTextureRgbm(chain);
  ASSERT_EQ(f32.LevelCount(), chain.levels.size());
  ASSERT_EQ(rgbm.LevelCount(), chain.levels.size());
  raster::SamplerState point;
  point.mip_filter = raster::MipFilter::kPoint;
  for (uint32_t l = 0; l < f32.LevelCount(); ++l) {
    const uint32_t n = chain.levels[l].face_size_px;
    for (uint32_t f = 0; f < 6; ++f) {
      for (uint32_t y = 0; y < n; ++y) {
        for (uint32_t x = 0; x < n; ++x) {
          const glm::dvec3 d = shaders::CubePixelDirection(static_cast<raster::CubeFace>(f), x, y, n);
          const auto dx = static_cast<float>(d.x), dy = static_cast<float>(d.y), dz = static_cast<float>(d.z);
          const xs::formats::Float4 a =
              raster::SampleCubeLevel(f32, point, dx, dy, dz, static_cast<float>(l));
          const float expected = chain.levels[l].rgb[chain.levels[l].FaceOffset(f) + (y * n + x) * 3];
          EXPECT_EQ(a[0], expected);
          const xs::formats::Float4 b =
              raster::SampleCubeLevel(rgbm, point, dx, dy, dz, static_cast<float>(l));
          const double decoded = static_cast<double>(b[0]) * b[3] * 256.0;
          EXPECT_NEAR(decoded, expected, (expected + 256.0 / 255.0) / 510.0 + 1e-4);
        }
      }
    }
  }
}

// cubemap_divide (our reading): a constant environment divided by its own SH is 1 at every texel of every
// level; a linear-gradient environment (exactly representable in order 2) also divides to ~1 at level 0;
// a texel where the SH is below the floor is divided by the floor, not by the (near-zero) SH.
TEST(EnvmapPrefilter, DivideByShNormalisesTheLowFrequencies) {
  SkyCubeRgb32f constant;
  constant.face_size_px = 8;
  constant.rgb.assign(6 * 8 * 8 * 3, 750.0f);
  const shaders::ShRgb9 sh = shaders::ProjectCubeToSh(8, constant.rgb);
  const EnvmapMipChain divided =
      DivideEnvmapBySh(PrefilterEnvmap(constant, EnvmapPrefilterMethod::kHaloBinomial), sh);
  for (const SkyCubeRgb32f& level : divided.levels)
    for (float v : level.rgb) ASSERT_NEAR(v, 1.0f, 1e-5f);

  // L(d) = 2 + d.y: bands 0 and 1 only, so its order-2 SH reconstruction is exact up to the cube's
  // quadrature (ProjectCubeToSh sums exact solid angles, not the integral of the texel-varying function).
  SkyCubeRgb32f gradient;
  gradient.face_size_px = 16;
  gradient.rgb.resize(6 * 16 * 16 * 3);
  for (uint32_t f = 0; f < 6; ++f)
    for (uint32_t y = 0; y < 16; ++y)
      for (uint32_t x = 0; x < 16; ++x) {
        const glm::dvec3 d = shaders::CubePixelDirection(static_cast<raster::CubeFace>(f), x, y, 16);
        for (uint32_t c = 0; c < 3; ++c)
          gradient.rgb[gradient.FaceOffset(f) + (y * 16 + x) * 3 + c] = static_cast<float>(2.0 + d.y);
      }
  const shaders::ShRgb9 gsh = shaders::ProjectCubeToSh(16, gradient.rgb);
  EnvmapMipChain one;
  one.levels.push_back(gradient);
  const EnvmapMipChain g = DivideEnvmapBySh(one, gsh);
  for (float v : g.levels[0].rgb) ASSERT_NEAR(v, 1.0f, 2e-2f);

  // Floor: SH of a zero environment except one bright texel; far from it the SH is tiny or negative and
  // the division uses floor_fraction x DC instead.
  SkyCubeRgb32f spot;
  spot.face_size_px = 8;
  spot.rgb.assign(6 * 8 * 8 * 3, 1.0f);
  spot.rgb[0] = spot.rgb[1] = spot.rgb[2] = 1.0e6f;
  const shaders::ShRgb9 ssh = shaders::ProjectCubeToSh(8, spot.rgb);
  EnvmapMipChain s1;
  s1.levels.push_back(spot);
  const EnvmapMipChain d = DivideEnvmapBySh(s1, ssh, 0.5);
  const double dc = ssh[0].x * shaders::kShK0;
  for (size_t i = 0; i < d.levels[0].rgb.size(); ++i)
    ASSERT_LE(d.levels[0].rgb[i], spot.rgb[i] / (0.5 * dc) * 1.0001);
}

}  // namespace
}  // namespace xs::bake
