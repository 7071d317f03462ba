// SH irradiance (shaders_cpp/sh_irradiance.h): docs/evidence/halo3.md §9 rows 1–5 and 7; the RH matrix,
// the RH polynomial and the zonal sum agree; constant radiance gives π for every normal.
#include <array>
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

// E(n) of CS coefficients by all three forms; expects them equal and returns the zonal one.
double IrradianceAllForms(const ShCoefficients9& cs, const glm::dvec3& n) {
  const ShCoefficients9 rh = ShRhFromCs(cs);
  const double zonal = IrradianceZonal(cs, n);
  const double matrix = IrradianceFromMatrix(IrradianceMatrixRh(rh), n);
  const double polynomial = IrradianceRhPolynomial(rh, n);
  EXPECT_NEAR(matrix, zonal, 1e-13 * (1.0 + std::fabs(zonal)));
  EXPECT_NEAR(polynomial, zonal, 1e-13 * (1.0 + std::fabs(zonal)));
  return zonal;
}

TEST(ShIrradiance, Row1RhConstantsRebuiltFromCosineLobeAndBasis) {
  EXPECT_DOUBLE_EQ(kShCosineA0, kPi);
  EXPECT_DOUBLE_EQ(kShCosineA1, 2.0 * kPi / 3.0);
  EXPECT_DOUBLE_EQ(kShCosineA2, kPi / 4.0);
  // Â_l = 2π ∫₀¹ P_l(μ) μ dμ in closed form: P0 = 1, P1 = μ, P2 = (3μ² − 1)/2.
  EXPECT_DOUBLE_EQ(kShCosineA0, 2.0 * kPi * 0.5);
  EXPECT_DOUBLE_EQ(kShCosineA1, 2.0 * kPi / 3.0);
  EXPECT_NEAR(kShCosineA2, 2.0 * kPi * (3.0 / 4.0 - 1.0 / 2.0) / 2.0, 1e-15);
  // c1 = Â2K22 = Â2K2/2, c4 = Â0K0 = √π/2.
  EXPECT_DOUBLE_EQ(kRhC1, kShCosineA2 * kShK2 / 2.0);
  EXPECT_DOUBLE_EQ(kRhC4, std::sqrt(kPi) / 2.0);
  // RH01's printed values: c1, c4, c5 within their last digit's rounding; c2 and c3 as printed are high
  // by 6.5e-7 and 1.1e-6 (documented in sh_irradiance.h).
  ExpectTable(kRhC1, 0.429043, 6);
  ExpectTable(kRhC4, 0.886227, 6);
  ExpectTable(kRhC5, 0.247708, 6);
  EXPECT_NEAR(0.511664 - kRhC2, 6.5e-7, 0.2e-7);
  EXPECT_NEAR(0.743125 - kRhC3, 1.13e-6, 0.02e-6);
  // That is 1.3e-6 and 1.5e-6 relative: beyond §9's 1e-6 for closed forms, so row 1 is pinned to the
  // products.
  EXPECT_NEAR(kRhC2, 0.511664, 1.5e-6 * 0.511664);
  EXPECT_NEAR(kRhC3, 0.743125, 1.6e-6 * 0.743125);
}

TEST(ShIrradiance, Row2ConstantRadianceGivesPiForEveryNormalInEveryForm) {
  ShCoefficients9 cs{};
  cs[0] = 2.0 * std::sqrt(kPi);
  ExpectTable(cs[0], 3.544908, 6);
  std::mt19937_64 rng(21);
  for (int k = 0; k < 500; ++k) {
    const glm::dvec3 n = sh_test::RandomDirection(rng);
    ExpectClosedForm(IrradianceAllForms(cs, n), kPi);
    EXPECT_NEAR(LambertianExitRadiance(IrradianceZonal(cs, n)), 1.0, 1e-15);  // the white furnace
  }
  // Float shader path.
  const ShCoefficients9f csf = ShCast<float>(cs);
  EXPECT_NEAR(IrradianceZonal(csf, glm::vec3(0.48f, -0.6f, 0.64f)), kPi, 1e-6 * kPi);
  EXPECT_NEAR(IrradianceRhPolynomial(ShRhFromCs(csf), glm::vec3(0.48f, -0.6f, 0.64f)), kPi, 1e-6 * kPi);
}

TEST(ShIrradiance, Row3DeltaLightAlongZ) {
  const ShCoefficients9 cs = ShProjectDirectionalLight(glm::dvec3(0, 0, 1), 1.0);
  ExpectTable(cs[0], 0.282095, 6);
  ExpectTable(cs[2], 0.488603, 6);
  ExpectTable(cs[6], 0.630783, 6);
  // Quadratic: 0.25 + 0.5μ + (5/32)(3μ² − 1); the table prints 1.0625, 0.460938, 0.09375, −0.039063, 0.0625.
  const std::array<double, 5> mu = {1.0, 0.5, 0.0, -0.5, -1.0};
  const std::array<double, 5> expected = {17.0 / 16.0, 59.0 / 128.0, 3.0 / 32.0, -5.0 / 128.0, 1.0 / 16.0};
  const std::array<double, 5> printed = {1.0625, 0.460938, 0.09375, -0.039063, 0.0625};
  for (std::size_t k = 0; k < mu.size(); ++k) {
    const glm::dvec3 n(std::sqrt(1.0 - mu[k] * mu[k]), 0.0, mu[k]);
    const double e = IrradianceAllForms(cs, n);
    ExpectClosedForm(e, expected[k]);
    ExpectTable(e, printed[k], 6);
    // The azimuth of n does not matter for a zonal light.
    const glm::dvec3 n_rotated(0.0, std::sqrt(1.0 - mu[k] * mu[k]), mu[k]);
    EXPECT_NEAR(IrradianceZonal(cs, n_rotated), e, 1e-15);
  }
  // Linear only: 0.75, 0.25, −0.25 at μ = 1, 0, −1.
  const Sh4<double> linear = ShLinearPart(cs);
  ExpectClosedForm(IrradianceLinearZonal(linear, glm::dvec3(0, 0, 1)), 0.75);
  ExpectClosedForm(IrradianceLinearZonal(linear, glm::dvec3(1, 0, 0)), 0.25);
  ExpectClosedForm(IrradianceLinearZonal(linear, glm::dvec3(0, 0, -1)), -0.25);
}

TEST(ShIrradiance, Row4D3dxNormalisedLight) {
  ExpectTable(kD3dxDirectionalScaleQuadratic, 2.956793, 6);
  const ShCoefficients9 cs = ShProjectDirectionalLightD3dx(glm::dvec3(0, 0, 1), 1.0);
  ExpectClosedForm(LambertianExitRadiance(IrradianceAllForms(cs, glm::dvec3(0, 0, 1))), 1.0);
  ExpectClosedForm(LambertianExitRadiance(IrradianceAllForms(cs, glm::dvec3(1, 0, 0))), 1.5 / 17.0);
  ExpectClosedForm(LambertianExitRadiance(IrradianceAllForms(cs, glm::dvec3(0, 0, -1))), 1.0 / 17.0);
  ExpectTable(LambertianExitRadiance(IrradianceZonal(cs, glm::dvec3(1, 0, 0))), 0.088235, 6);
  ExpectTable(LambertianExitRadiance(IrradianceZonal(cs, glm::dvec3(0, 0, -1))), 0.058824, 6);
  // E/π = (4/17)(0.375 + 2μ + 1.875μ²) for any μ (docs/evidence/halo3.md §3.2).
  for (double mu = -1.0; mu <= 1.0; mu += 0.125) {
    const glm::dvec3 n(0.0, std::sqrt(1.0 - mu * mu), mu);
    ExpectClosedForm(LambertianExitRadiance(IrradianceZonal(cs, n)),
                     4.0 / 17.0 * (0.375 + 2.0 * mu + 1.875 * mu * mu));
  }
  // The linear normalisation 4π/3 peaks at 1 too.
  const Sh4<double> linear = ShProjectDirectionalLightD3dxLinear(glm::dvec3(0, 0, 1), 1.0);
  ExpectClosedForm(LambertianExitRadiance(IrradianceLinearZonal(linear, glm::dvec3(0, 0, 1))), 1.0);
}

// RH01's Grace Cathedral coefficients (docs/evidence/halo3.md §2.3), RH basis, L00 … L22 in RH order i =
// 0..8.
ShRgb9 GraceCathedralRh() {
  return {glm::dvec3(.79, .44, .54),    glm::dvec3(.39, .35, .60),    glm::dvec3(-.34, -.18, -.27),
          glm::dvec3(-.29, -.06, .01),  glm::dvec3(-.11, -.05, -.12), glm::dvec3(-.26, -.22, -.47),
          glm::dvec3(-.16, -.09, -.15), glm::dvec3(.56, .21, .14),    glm::dvec3(.21, -.05, -.30)};
}

TEST(ShIrradiance, Row5GraceCathedral) {
  const ShRgb9 rh = GraceCathedralRh();
  const ShRgb9 cs = ShCsFromRh(rh);
  struct Case {
    glm::dvec3 n;
    glm::dvec3 e;
  };
  const std::array<Case, 6> cases = {{{{0, 0, 1}, {0.27292, 0.16115, 0.12795}},
                                      {{0, 0, -1}, {0.96878, 0.52955, 0.68055}},
                                      {{1, 0, 0}, {0.53309, 0.32938, 0.39724}},
                                      {{0, 1, 0}, {1.04875, 0.79185, 1.25843}},
                                      {{-1, 0, 0}, {1.12662, 0.45218, 0.37677}},
                                      {{0, -1, 0}, {0.25056, 0.07552, 0.03044}}}};
  for (const Case& c : cases) {
    const glm::dvec3 polynomial = IrradianceRhPolynomial(rh, c.n);
    const glm::dvec3 zonal = IrradianceZonal(cs, c.n);
    for (int ch = 0; ch < 3; ++ch) {
      ExpectTable(polynomial[ch], c.e[ch], 5);
      ExpectTable(zonal[ch], c.e[ch], 5);
      const double matrix = IrradianceFromMatrix(IrradianceMatrixRh(ShChannel(rh, ch)), c.n);
      ExpectTable(matrix, c.e[ch], 5);
    }
  }
}

TEST(ShIrradiance, Row7HaloLocalFrameConstants) {
  EXPECT_NEAR(kHaloLocalIrradianceL0, std::sqrt(kPi) / 2.0, 5e-10);
  EXPECT_NEAR(kHaloLocalIrradianceL2, std::sqrt(kPi / 3.0), 5e-10);
  EXPECT_NEAR(kHaloLocalIrradianceL6, std::sqrt(5.0 * kPi) / 8.0, 5e-10);
  EXPECT_NEAR(kHaloLocalIrradianceL0, kShCosineA0 * kShK0, 5e-10);
  EXPECT_NEAR(kHaloLocalIrradianceL2, kShCosineA1 * kShK1, 5e-10);
  EXPECT_NEAR(kHaloLocalIrradianceL6, 2.0 * kShCosineA2 * kShK20, 5e-10);
  // With z = N, the shortcut is the zonal sum at +z.
  std::mt19937_64 rng(27);
  for (int k = 0; k < 50; ++k) {
    const ShRgb9 cs = sh_test::RandomRgb(rng);
    const glm::dvec3 shortcut = HaloLocalFrameIrradiance(cs);
    const glm::dvec3 zonal = IrradianceZonal(cs, glm::dvec3(0, 0, 1));
    for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(shortcut[ch], zonal[ch], 2e-9);
  }
}

TEST(ShIrradiance, MatrixPolynomialAndZonalFormsAgree) {
  std::mt19937_64 rng(22);
  for (int k = 0; k < 300; ++k)
    IrradianceAllForms(sh_test::RandomCoefficients(rng), sh_test::RandomDirection(rng));
  // RGB polynomial = per-channel matrix, and the float forms follow the double ones.
  for (int k = 0; k < 50; ++k) {
    const ShRgb9 cs = sh_test::RandomRgb(rng);
    const glm::dvec3 n = sh_test::RandomDirection(rng);
    const glm::dvec3 zonal = IrradianceZonal(cs, n);
    const glm::dvec3 polynomial = IrradianceRhPolynomial(ShRhFromCs(cs), n);
    const ShRgb9f csf = ShCast<float>(cs);
    const glm::vec3 nf(n);
    const glm::vec3 zonal_f = IrradianceZonal(csf, nf);
    for (int ch = 0; ch < 3; ++ch) {
      EXPECT_NEAR(polynomial[ch], zonal[ch], 1e-13);
      const double matrix = IrradianceFromMatrix(IrradianceMatrixRh(ShChannel(ShRhFromCs(cs), ch)), n);
      EXPECT_NEAR(matrix, zonal[ch], 1e-13);
      EXPECT_NEAR(zonal_f[ch], zonal[ch], 1e-5);
      const float matrix_f = IrradianceFromMatrix(IrradianceMatrixRh(ShChannel(ShRhFromCs(csf), ch)), nf);
      EXPECT_NEAR(matrix_f, zonal[ch], 1e-5);
    }
  }
}

TEST(ShIrradiance, ConvolutionLinearTruncationAndExitRadiance) {
  std::mt19937_64 rng(23);
  for (int k = 0; k < 50; ++k) {
    ShCoefficients9 cs = sh_test::RandomCoefficients(rng);
    const glm::dvec3 n = sh_test::RandomDirection(rng);
    const double e = IrradianceZonal(cs, n);
    EXPECT_NEAR(ShEvaluate(ShConvolveClampedCosine(cs), n), e, 1e-14);
    EXPECT_NEAR(LambertianExitRadiance(e), e / kPi, 1e-15);
    // The linear form is the zonal sum with band 2 removed.
    const double linear = IrradianceLinearZonal(ShLinearPart(cs), n);
    for (std::size_t i = 4; i < 9; ++i) cs[i] = 0.0;
    EXPECT_NEAR(linear, IrradianceZonal(cs, n), 1e-14);
  }
  // A non-zonal light: E of y(d) at n is Σ_l Â_l (2l+1)/(4π) P_l(n·d) by the addition theorem.
  const glm::dvec3 d = glm::normalize(glm::dvec3(0.3, -0.5, 0.8));
  const glm::dvec3 n = glm::normalize(glm::dvec3(-0.2, 0.9, 0.4));
  const double mu = glm::dot(n, d);
  const double expected = (kPi / (4.0 * kPi)) + (2.0 * kPi / 3.0) * 3.0 / (4.0 * kPi) * mu +
                          (kPi / 4.0) * 5.0 / (4.0 * kPi) * 0.5 * (3.0 * mu * mu - 1.0);
  ExpectClosedForm(IrradianceAllForms(ShProjectDirectionalLight(d, 1.0), n), expected);
}

}  // namespace
}  // namespace xs::shaders
