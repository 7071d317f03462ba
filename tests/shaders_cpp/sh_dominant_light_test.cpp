// Directional lights in SH (shaders_cpp/sh_dominant_light.h): docs/evidence/halo3.md §9 row 6, the
// luminance-weighted direction, the intensity estimates, the talk's "subtract c·Y(d)" split and Halo's
// linear SH + dominant light evaluation (§3.1–§3.3).
#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "shaders_cpp/sh_dominant_light.h"
#include "shaders_cpp/sh_irradiance.h"
#include "tests/shaders_cpp/sh_test_util.h"

namespace xs::shaders {
namespace {

using sh_test::ExpectClosedForm;
using sh_test::ExpectTable;
using sh_test::kPi;

const glm::dvec3 kRow6Direction = glm::normalize(glm::dvec3(0.3, -0.5, 0.8));

TEST(ShDominantLight, Row6SumsOfSquaredBasis) {
  ExpectTable(kShSumY2Band0, 0.0795775, 7);
  ExpectTable(kShSumY2Linear, 0.3183099, 7);
  ExpectTable(kShSumY2Quadratic, 0.7161972, 7);
  ExpectTable(kHaloDominantIntensityScale, kShSumY2Quadratic, 7);  // Halo's constant is 9/(4π)
  EXPECT_NEAR(kShCosineSumY2Linear, 1.0 / (4.0 * kPi) * (1.0 + 3.0 * 4.0 / 9.0), 1e-15);
  EXPECT_NEAR(kShCosineSumY2Quadratic, 1.0 / (4.0 * kPi) * (1.0 + 3.0 * 4.0 / 9.0 + 5.0 / 16.0), 1e-15);
  // The addition theorem, directly.
  std::mt19937_64 rng(61);
  for (int k = 0; k < 50; ++k) {
    const ShCoefficients9 y = ShBasis9(sh_test::RandomDirection(rng));
    double s1 = y[0] * y[0], s4 = s1, s9 = s1;
    for (std::size_t i = 1; i < 4; ++i) s4 += y[i] * y[i];
    for (std::size_t i = 1; i < 9; ++i) s9 += y[i] * y[i];
    EXPECT_NEAR(s1, kShSumY2Band0, 1e-15);
    EXPECT_NEAR(s4, kShSumY2Linear, 1e-14);
    EXPECT_NEAR(s9, kShSumY2Quadratic, 1e-14);
  }
}

TEST(ShDominantLight, Row6ExtractionFromAPureLight) {
  const ShCoefficients9 mono = ShProjectDirectionalLight(kRow6Direction, 2.5);
  const ShRgb9 rgb = ShProjectDirectionalLight(kRow6Direction, glm::dvec3(2.5));
  const glm::dvec3 d = DominantLightDirection(rgb);
  ExpectClosedForm(d.x, 0.303046);
  ExpectClosedForm(d.y, -0.505076);
  ExpectClosedForm(d.z, 0.808122);
  EXPECT_NEAR(glm::length(d - kRow6Direction), 0.0, 1e-15);
  EXPECT_NEAR(glm::length(DominantLightDirection(ShLinearPart(rgb)) - kRow6Direction), 0.0, 1e-15);
  // Intensity 2.5 by plain and cosine-weighted least squares, over 4 and 9 coefficients.
  ExpectClosedForm(DominantLightIntensityLeastSquares(mono, d), 2.5);
  ExpectClosedForm(DominantLightIntensityLeastSquares(ShLinearPart(mono), d), 2.5);
  ExpectClosedForm(DominantLightIntensityCosineWeighted(mono, d), 2.5);
  ExpectClosedForm(DominantLightIntensityCosineWeighted(ShLinearPart(mono), d), 2.5);
  const glm::dvec3 rgb_intensity = DominantLightIntensityLeastSquares(rgb, d);
  for (int ch = 0; ch < 3; ++ch) ExpectClosedForm(rgb_intensity[ch], 2.5);
  // Halo's rule multiplies by 9/(4π) what least squares divides by 1/π: 2.5·(1/π)·0.7161972.
  ExpectClosedForm(HaloDominantLightIntensity(ShLinearPart(mono), d), 2.5 / kPi * 0.7161972);
  // Float shader path.
  const ShCoefficients9f mono_f = ShCast<float>(mono);
  EXPECT_NEAR(DominantLightIntensityLeastSquares(mono_f, glm::vec3(d)), 2.5f, 2e-6f);
}

TEST(ShDominantLight, DirectionIsTheWeightedLinearBand) {
  // Each channel's light from a different direction: the result is the luminance-weighted sum of the
  // band-1 vectors, normalised.
  const glm::dvec3 dr(1, 0, 0), dg = glm::normalize(glm::dvec3(0, 1, 1)), db(0, 0, -1);
  ShRgb9 rgb{};
  const ShCoefficients9 yr = ShBasis9(dr), yg = ShBasis9(dg), yb = ShBasis9(db);
  for (std::size_t i = 0; i < 9; ++i) rgb[i] = glm::dvec3(yr[i], 2.0 * yg[i], 3.0 * yb[i]);
  const glm::dvec3 w = HaloLuminanceWeights<double>();
  const glm::dvec3 expected = glm::normalize(w.x * dr + 2.0 * w.y * dg + 3.0 * w.z * db);
  EXPECT_NEAR(glm::length(DominantLightDirection(rgb) - expected), 0.0, 1e-15);
  // MJP's weighting: (1, 1, 1).
  const glm::dvec3 unweighted = glm::normalize(dr + 2.0 * dg + 3.0 * db);
  EXPECT_NEAR(glm::length(DominantLightDirection(rgb, glm::dvec3(1.0)) - unweighted), 0.0, 1e-15);
  // The band-1 vector is (−c3, −c1, c2): K1 times the direction for a unit delta light.
  const glm::dvec3 v = ShLinearBandVector(ShBasis9(dg));
  EXPECT_NEAR(glm::length(v - kShK1 * dg), 0.0, 1e-15);
  // No linear band: +z by convention.
  ShRgb9 ambient{};
  ambient[0] = glm::dvec3(1.0);
  ambient[6] = glm::dvec3(0.3);
  EXPECT_EQ(DominantLightDirection(ambient), glm::dvec3(0, 0, 1));
}

TEST(ShDominantLight, CosineWeightedLeastSquaresMinimisesTheDiffuseError) {
  // c minimises Σ a_l² (λ_i − c y_i(d))²: the derivative there is zero, and nudging c raises the error.
  std::mt19937_64 rng(62);
  const ShCoefficients9 lambda = sh_test::RandomCoefficients(rng);
  const glm::dvec3 d = sh_test::RandomDirection(rng);
  const ShCoefficients9 y = ShBasis9(d);
  auto error = [&](double c) {
    double sum = 0.0;
    for (int i = 0; i < 9; ++i) {
      const double a = ShCosineLobe(ShBand(i)) / kPi;
      const double r = lambda[std::size_t(i)] - c * y[std::size_t(i)];
      sum += a * a * r * r;
    }
    return sum;
  };
  const double c = DominantLightIntensityCosineWeighted(lambda, d);
  EXPECT_LT(error(c), error(c + 1e-3));
  EXPECT_LT(error(c), error(c - 1e-3));
  EXPECT_NEAR((error(c + 1e-6) - error(c - 1e-6)) / 2e-6, 0.0, 1e-8);
}

TEST(ShDominantLight, SubtractingTheLeastSquaresLightLeavesAResidualOrthogonalToIt) {
  std::mt19937_64 rng(63);
  for (int k = 0; k < 30; ++k) {
    const ShRgb9 sh = sh_test::RandomRgb(rng);
    const DominantLightSplit split = SplitDominantLight(sh);
    const ShCoefficients9 y = ShBasis9(split.direction);
    glm::dvec3 projection(0.0);
    for (std::size_t i = 0; i < 9; ++i) projection += split.residual[i] * y[i];
    EXPECT_NEAR(glm::length(projection), 0.0, 1e-14);
    // residual + c·y(d) = sh
    for (std::size_t i = 0; i < 9; ++i)
      EXPECT_NEAR(glm::length(split.residual[i] + split.intensity * y[i] - sh[i]), 0.0, 1e-15);
  }
}

// The talk's optimisation removes the ringing of a delta light: the split evaluates to the exact clamped
// cosine c·max(n·d, 0)/π, where the 9-coefficient SH gives 0.0625·c/π at the back (row 3).
TEST(ShDominantLight, SplitOfAPureLightIsTheExactClampedCosine) {
  const glm::dvec3 colour(2.5, 1.0, 0.25);
  const ShRgb9 sh = ShProjectDirectionalLight(kRow6Direction, colour);
  const DominantLightSplit split = SplitDominantLight(sh);
  for (const glm::dvec3& r : split.residual) EXPECT_NEAR(glm::length(r), 0.0, 1e-15);
  std::mt19937_64 rng(64);
  for (int k = 0; k < 50; ++k) {
    const glm::dvec3 n = sh_test::RandomDirection(rng);
    const glm::dvec3 exit = DominantLightSplitExitRadiance(split, n);
    const glm::dvec3 expected = std::max(glm::dot(n, kRow6Direction), 0.0) * colour / kPi;
    for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(exit[ch], expected[ch], 1e-14);
  }
  const glm::dvec3 back = -kRow6Direction;
  EXPECT_NEAR(glm::length(DominantLightSplitExitRadiance(split, back)), 0.0, 1e-15);
  ExpectClosedForm(LambertianExitRadiance(IrradianceZonal(sh, back)).x, 0.0625 * 2.5 / kPi);
  // With an ambient term too, the split is residual irradiance + exact cosine.
  ShRgb9 lit = sh;
  lit[0] += glm::dvec3(0.4, 0.5, 0.6);
  const DominantLightSplit split2 = SplitDominantLight(lit);
  const glm::dvec3 n = glm::normalize(glm::dvec3(0.1, 0.2, -0.9));
  const glm::dvec3 expected = (IrradianceZonal(split2.residual, n) +
                               std::max(glm::dot(n, split2.direction), 0.0) * split2.intensity) /
                              kPi;
  EXPECT_NEAR(glm::length(DominantLightSplitExitRadiance(split2, n) - expected), 0.0, 1e-15);
}

TEST(ShDominantLight, HaloLinearShWithDominantLight) {
  const glm::dvec3 colour(2.5, 1.0, 0.25);
  const ShRgb4 linear = ShLinearPart(ShProjectDirectionalLight(kRow6Direction, colour));
  std::mt19937_64 rng(65);
  for (int k = 0; k < 50; ++k) {
    const glm::dvec3 n = sh_test::RandomDirection(rng);
    // The light subtracted with Halo's 7-digit K0, K1 leaves ~1e-8; the add-back is 0.281·max(n·d, 0)·I.
    const glm::dvec3 exit = HaloLinearShWithDominantLightExitRadiance(linear, kRow6Direction, colour, n);
    const glm::dvec3 expected = std::max(glm::dot(n, kRow6Direction), 0.0) * 0.281 * colour;
    for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(exit[ch], expected[ch], 1e-7);
  }
  // With no light it is the linear SH's exit radiance (Halo's `ravi_order_2`).
  const ShRgb4 ambient = ShLinearPart(sh_test::RandomRgb(rng));
  const glm::dvec3 n = sh_test::RandomDirection(rng);
  const glm::dvec3 plain =
      HaloLinearShWithDominantLightExitRadiance(ambient, kRow6Direction, glm::dvec3(0.0), n);
  const glm::dvec3 expected = LambertianExitRadiance(IrradianceLinearZonal(ambient, n));
  EXPECT_NEAR(glm::length(plain - expected), 0.0, 1e-15);
  // Float shader path, against double.
  const ShRgb4f linear_f = ShCast<float>(ambient);
  const glm::vec3 exit_f = HaloLinearShWithDominantLightExitRadiance(linear_f, glm::vec3(kRow6Direction),
                                                                     glm::vec3(colour), glm::vec3(n));
  const glm::dvec3 exit_d = HaloLinearShWithDominantLightExitRadiance(ambient, kRow6Direction, colour, n);
  for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(exit_f[ch], exit_d[ch], 1e-6);
}

}  // namespace
}  // namespace xs::shaders
