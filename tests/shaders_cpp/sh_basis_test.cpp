// The order-2 SH basis (shaders_cpp/sh_basis.h): docs/evidence/halo3.md §9 row 1 (constants), the sign of
// every basis function against closed forms written out here, and the CS <-> RH converters (§2.1).
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "shaders_cpp/sh_basis.h"
#include "tests/shaders_cpp/sh_test_util.h"

namespace xs::shaders {
namespace {

using sh_test::kPi;

TEST(ShBasis, Row1ConstantsAreTheClosedForms) {
  const double sqrt_pi = std::sqrt(kPi);
  EXPECT_DOUBLE_EQ(kShK0, 1.0 / (2.0 * sqrt_pi));
  EXPECT_DOUBLE_EQ(kShK1, std::sqrt(3.0) / (2.0 * sqrt_pi));
  EXPECT_DOUBLE_EQ(kShK2, std::sqrt(15.0) / (2.0 * sqrt_pi));
  EXPECT_DOUBLE_EQ(kShK20, std::sqrt(5.0) / (4.0 * sqrt_pi));
  EXPECT_DOUBLE_EQ(kShK22, std::sqrt(15.0) / (4.0 * sqrt_pi));
  // §9 row 1 as printed (7 decimals).
  sh_test::ExpectTable(kShK0, 0.2820948, 7);
  sh_test::ExpectTable(kShK1, 0.4886025, 7);
  sh_test::ExpectTable(kShK2, 1.0925484, 7);
  sh_test::ExpectTable(kShK20, 0.3153916, 7);
  sh_test::ExpectTable(kShK22, 0.5462742, 7);
}

TEST(ShBasis, IndexRule) {
  EXPECT_EQ(ShIndex(0, 0), 0);
  EXPECT_EQ(ShIndex(1, -1), 1);
  EXPECT_EQ(ShIndex(1, 1), 3);
  EXPECT_EQ(ShIndex(2, -2), 4);
  EXPECT_EQ(ShIndex(2, 2), 8);
  for (int l = 0; l < 3; ++l) {
    for (int m = -l; m <= l; ++m) {
      EXPECT_EQ(ShBand(ShIndex(l, m)), l);
      EXPECT_EQ(ShOrder(ShIndex(l, m)), m);
    }
  }
}

// The CS-phase closed forms, written out independently of the header's table (Sloan / D3DX / Halo).
ShCoefficients9 ClosedFormCs(const glm::dvec3& d) {
  const double x = d.x, y = d.y, z = d.z;
  const double sqrt_pi = std::sqrt(kPi);
  const double k0 = 0.5 / sqrt_pi, k1 = std::sqrt(3.0) / (2.0 * sqrt_pi),
               k2 = std::sqrt(15.0) / (2.0 * sqrt_pi);
  const double k20 = std::sqrt(5.0) / (4.0 * sqrt_pi), k22 = std::sqrt(15.0) / (4.0 * sqrt_pi);
  return {k0,
          -k1 * y,
          k1 * z,
          -k1 * x,
          k2 * x * y,
          -k2 * y * z,
          k20 * (3.0 * z * z - 1.0),
          -k2 * x * z,
          k22 * (x * x - y * y)};
}
// Ramamoorthi–Hanrahan's closed forms (RH01 eq. 3, no CS phase).
ShCoefficients9 ClosedFormRh(const glm::dvec3& d) {
  const double x = d.x, y = d.y, z = d.z;
  return {0.282095,
          0.488603 * y,
          0.488603 * z,
          0.488603 * x,
          1.092548 * x * y,
          1.092548 * y * z,
          0.315392 * (3.0 * z * z - 1.0),
          1.092548 * x * z,
          0.546274 * (x * x - y * y)};
}

TEST(ShBasis, EveryFunctionMatchesItsClosedFormWithTheCsSign) {
  std::mt19937_64 rng(11);
  for (int k = 0; k < 200; ++k) {
    const glm::dvec3 d = sh_test::RandomDirection(rng);
    const ShCoefficients9 y = ShBasis9(d);
    const ShCoefficients9 expected = ClosedFormCs(d);
    for (std::size_t i = 0; i < 9; ++i) EXPECT_NEAR(y[i], expected[i], 1e-15) << "i = " << i;
  }
}

// One direction per function where the sign alone decides a swapped convention.
TEST(ShBasis, SignsAtSpecificDirections) {
  const double r2 = 1.0 / std::sqrt(2.0);
  const glm::dvec3 px(1, 0, 0), py(0, 1, 0), pz(0, 0, 1);
  EXPECT_GT(ShBasis9(px)[0], 0.0);
  EXPECT_DOUBLE_EQ(ShBasis9(py)[1], -kShK1);  // -K1·y: negative toward +y
  EXPECT_DOUBLE_EQ(ShBasis9(pz)[2], kShK1);   // +K1·z
  EXPECT_DOUBLE_EQ(ShBasis9(px)[3], -kShK1);  // -K1·x: negative toward +x
  const ShCoefficients9 xy = ShBasis9(glm::dvec3(r2, r2, 0));
  const ShCoefficients9 yz = ShBasis9(glm::dvec3(0, r2, r2));
  const ShCoefficients9 xz = ShBasis9(glm::dvec3(r2, 0, r2));
  EXPECT_NEAR(xy[4], kShK2 / 2.0, 1e-15);   // +K2·xy
  EXPECT_NEAR(yz[5], -kShK2 / 2.0, 1e-15);  // -K2·yz
  EXPECT_NEAR(xz[7], -kShK2 / 2.0, 1e-15);  // -K2·xz
  EXPECT_DOUBLE_EQ(ShBasis9(pz)[6], 2.0 * kShK20);
  EXPECT_DOUBLE_EQ(ShBasis9(px)[6], -kShK20);
  EXPECT_DOUBLE_EQ(ShBasis9(px)[8], kShK22);
  EXPECT_DOUBLE_EQ(ShBasis9(py)[8], -kShK22);
  // The mirrored directions flip exactly the odd functions of each axis.
  EXPECT_DOUBLE_EQ(ShBasis9(-py)[1], kShK1);
  EXPECT_DOUBLE_EQ(ShBasis9(-px)[3], kShK1);
  EXPECT_NEAR(ShBasis9(glm::dvec3(-r2, r2, 0))[4], -kShK2 / 2.0, 1e-15);
}

TEST(ShBasis, LinearBasisIsTheFirstFour) {
  std::mt19937_64 rng(12);
  for (int k = 0; k < 20; ++k) {
    const glm::dvec3 d = sh_test::RandomDirection(rng);
    const ShCoefficients9 y = ShBasis9(d);
    const ShCoefficients4T<double> y4 = ShBasis4(d);
    for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(y4[i], y[i]);
  }
}

TEST(ShBasis, FloatBasisIsTheDoubleBasisRounded) {
  std::mt19937_64 rng(13);
  for (int k = 0; k < 100; ++k) {
    const glm::dvec3 d = sh_test::RandomDirection(rng);
    const ShCoefficients9f yf = ShBasis9(glm::vec3(d));
    const ShCoefficients9 y = ShBasis9(glm::dvec3(glm::vec3(d)));
    for (std::size_t i = 0; i < 9; ++i) EXPECT_NEAR(yf[i], y[i], 4e-7) << "i = " << i;
  }
}

TEST(ShBasis, RhConverterMatchesRhClosedForms) {
  std::mt19937_64 rng(14);
  for (int k = 0; k < 50; ++k) {
    const glm::dvec3 d = sh_test::RandomDirection(rng);
    const ShCoefficients9 rh = ShRhFromCs(ShBasis9(d));
    const ShCoefficients9 expected = ClosedFormRh(d);  // RH01's 6-digit constants
    for (std::size_t i = 0; i < 9; ++i) EXPECT_NEAR(rh[i], expected[i], 2e-6) << "i = " << i;
  }
}

TEST(ShBasis, RhConvertersFlipExactlyTheOddElementsAndAreInverses) {
  const ShCoefficients9 cs = {1, 2, 3, 4, 5, 6, 7, 8, 9};
  const ShCoefficients9 rh = ShRhFromCs(cs);
  const ShCoefficients9 expected = {1, -2, 3, -4, 5, -6, 7, -8, 9};  // i = 1, 3, 5, 7 have m = ±1
  EXPECT_EQ(rh, expected);
  EXPECT_EQ(ShCsFromRh(rh), cs);
  EXPECT_EQ(ShRhFromCs(ShCsFromRh(cs)), cs);
  for (std::size_t i = 0; i < 9; ++i) EXPECT_EQ(rh[i], kShCsToRhSign[i] * cs[i]);
  // Linear and RGB forms.
  const Sh4<double> lin = ShRhFromCs(Sh4<double>{1, 2, 3, 4});
  EXPECT_EQ(lin, (Sh4<double>{1, -2, 3, -4}));
  ShRgb9 rgb{};
  for (std::size_t i = 0; i < 9; ++i) rgb[i] = glm::dvec3(cs[i], 10.0 * cs[i], -cs[i]);
  const ShRgb9 rgb_rh = ShRhFromCs(rgb);
  for (std::size_t i = 0; i < 9; ++i) EXPECT_EQ(rgb_rh[i], double(kShCsToRhSign[i]) * rgb[i]);
  EXPECT_EQ(ShCsFromRh(rgb_rh), rgb);
}

// A function has the same value whichever convention its coefficients and basis share.
TEST(ShBasis, EvaluationIsConventionIndependent) {
  std::mt19937_64 rng(15);
  for (int k = 0; k < 50; ++k) {
    const ShCoefficients9 cs = sh_test::RandomCoefficients(rng);
    const glm::dvec3 d = sh_test::RandomDirection(rng);
    const ShCoefficients9 rh_basis = ShRhFromCs(ShBasis9(d));
    const ShCoefficients9 rh = ShRhFromCs(cs);
    double rh_value = 0.0;
    for (std::size_t i = 0; i < 9; ++i) rh_value += rh[i] * rh_basis[i];
    EXPECT_NEAR(ShEvaluate(cs, d), rh_value, 1e-14);
  }
}

TEST(ShBasis, HelpersSplitAndWeightChannels) {
  std::mt19937_64 rng(16);
  const ShRgb9 rgb = sh_test::RandomRgb(rng);
  const glm::dvec3 w = HaloLuminanceWeights<double>();
  const ShCoefficients9 lum = ShWeightedChannelSum(rgb, w);
  const ShCoefficients9 r = ShChannel(rgb, 0), g = ShChannel(rgb, 1), b = ShChannel(rgb, 2);
  for (std::size_t i = 0; i < 9; ++i) {
    EXPECT_EQ(r[i], rgb[i].x);
    EXPECT_EQ(b[i], rgb[i].z);
    EXPECT_NEAR(lum[i], w.x * r[i] + w.y * g[i] + w.z * b[i], 1e-15);
  }
  const glm::dvec3 d = sh_test::RandomDirection(rng);
  const glm::dvec3 value = ShEvaluate(rgb, d);
  EXPECT_NEAR(value.y, ShEvaluate(g, d), 1e-14);
  const ShRgb9f rgb_f = ShCast<float>(rgb);
  EXPECT_EQ(rgb_f[3].y, static_cast<float>(rgb[3].y));
  EXPECT_EQ(ShLinearPart(rgb)[3], rgb[3]);
  EXPECT_STREQ(ShBasisLabel(5), "l=2 m=-1: -K2*y*z");
}

}  // namespace
}  // namespace xs::shaders
