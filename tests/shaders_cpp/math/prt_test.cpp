// PRT transfer vectors and Halo's ratio trick (shaders_cpp/math/prt.h): docs/evidence/halo3.md §9 row 21
// against a transfer vector integrated numerically here, the unoccluded ratio, the ambient special case and
// an occluded vertex.
#include "shaders_cpp/math/prt.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "sh_test_util.h"

namespace xs::shaders {
namespace {

using sh_test::kPi;
using sh_test::RandomDirection;

// T_i = (1/π)∫ y_i(s)·V(s)·max(n·s, 0) ds by the midpoint rule in (z = cos θ, φ), for which ds = dz dφ.
template <typename Visibility>
ShCoefficients9 IntegrateTransfer(const glm::dvec3& n, Visibility visible, int steps) {
  ShCoefficients9 t{};
  const double dz = 2.0 / steps, dphi = 2.0 * kPi / steps;
  for (int i = 0; i < steps; ++i) {
    const double z = -1.0 + (i + 0.5) * dz;
    const double r = std::sqrt(1.0 - z * z);
    for (int j = 0; j < steps; ++j) {
      const double phi = (j + 0.5) * dphi;
      const glm::dvec3 s(r * std::cos(phi), r * std::sin(phi), z);
      const double cosine = glm::dot(n, s);
      if (cosine <= 0.0 || !visible(s)) continue;
      const ShCoefficients9 y = ShBasis9(s);
      for (std::size_t k = 0; k < 9; ++k) t[k] += y[k] * cosine;
    }
  }
  for (double& v : t) v *= dz * dphi / kPi;
  return t;
}

const auto kUnoccluded = [](const glm::dvec3&) { return true; };

TEST(Prt, EvidenceRow21UnshadowedTransferAtZ) {
  const PrtQuadratic t = UnshadowedTransfer<9>(glm::dvec3(0, 0, 1));
  const double printed[9] = {0.282095, 0, 0.325735, 0, 0, 0, 0.157696, 0, 0};
  for (std::size_t i = 0; i < 9; ++i) sh_test::ExpectTable(t.t[i], printed[i], 6);

  // Against the cosine lobe projected into SH numerically.
  const ShCoefficients9 integrated = IntegrateTransfer(glm::dvec3(0, 0, 1), kUnoccluded, 1200);
  for (std::size_t i = 0; i < 9; ++i) EXPECT_NEAR(integrated[i], t.t[i], 2e-6) << i;

  // Exit radiance under constant radiance 1 (L00 = 2√π) and the ambient occlusion of an open vertex.
  sh_test::ExpectClosedForm(t.t[0] * 2.0 * std::sqrt(kPi), 1.0);
  sh_test::ExpectClosedForm(t.t[0] * kPi / 0.886227, 1.0);
  ShCoefficients9 constant{};
  constant[0] = 2.0 * std::sqrt(kPi);
  sh_test::ExpectClosedForm(PrtExitRadiance(t, constant), 1.0);
  // Halo's PRT_C0_DEFAULT is this T0.
  EXPECT_NEAR(t.t[0], kHaloPrtC0, 5e-9);
}

TEST(Prt, UnshadowedTransferMatchesIntegrationAtAnyNormal) {
  std::mt19937_64 rng(21);
  for (int trial = 0; trial < 3; ++trial) {
    const glm::dvec3 n = RandomDirection(rng);
    const PrtQuadratic t = UnshadowedTransfer<9>(n);
    const ShCoefficients9 integrated = IntegrateTransfer(n, kUnoccluded, 1200);
    for (std::size_t i = 0; i < 9; ++i) EXPECT_NEAR(integrated[i], t.t[i], 2e-5) << i;
    // The linear and ambient variants are prefixes.
    const PrtLinear linear = UnshadowedTransfer<4>(n);
    for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(linear.t[i], t.t[i]);
    EXPECT_EQ(UnshadowedTransfer<1>(n).t[0], t.t[0]);
  }
}

TEST(Prt, UnoccludedRatioIsOneForEveryNormalUnderAnyLighting) {
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 200; ++trial) {
    const ShCoefficients9 lighting = sh_test::RandomCoefficients(rng);
    const glm::dvec3 n = RandomDirection(rng);
    const glm::dvec3 light = RandomDirection(rng);
    const PrtVertexOutput quadratic = PrtVertex(UnshadowedTransfer<9>(n), lighting, n, light);
    const PrtVertexOutput linear = PrtVertex(UnshadowedTransfer<4>(n), lighting, n, light);
    const PrtVertexOutput ambient = PrtVertexAmbient(UnshadowedTransfer<1>(n), lighting, n, light);
    EXPECT_NEAR(quadratic.ratio, 1.0, 1e-9);
    EXPECT_NEAR(linear.ratio, 1.0, 1e-9);
    EXPECT_NEAR(ambient.ratio, 1.0, 1e-7);  // T0 / 0.28209479 (8 digits)
    EXPECT_NEAR(quadratic.specular_occlusion, 1.0, 1e-7);
    EXPECT_NEAR(linear.specular_occlusion, 1.0, 1e-7);
  }
  // Float, as the vertex shader runs.
  for (int trial = 0; trial < 200; ++trial) {
    const ShCoefficients9f lighting = ShCast<float>(sh_test::RandomCoefficients(rng));
    const glm::vec3 n(RandomDirection(rng));
    const PrtVertexOutputf out = PrtVertex(UnshadowedTransfer<9>(n), lighting, n, n);
    // Both halves are the same sum in a different order; near the 0.01 floor the relative error grows.
    EXPECT_NEAR(out.ratio, 1.0f, 2e-4f);
  }
}

TEST(Prt, ClampsBothHalvesToOneHundredth) {
  const glm::dvec3 n(0, 0, 1);
  const ShCoefficients9 dark{};  // no light: 0.01 / 0.01
  EXPECT_EQ(PrtVertex(UnshadowedTransfer<9>(n), dark, n, n).ratio, 1.0);
  // Light only from below: the unshadowed half clamps to 0.01 while a (made-up) transfer sees 0.05.
  ShCoefficients9 below = ShBasis9(glm::dvec3(0, 0, -1));
  // E(+z)/π = 0.1 · 0.0625/π (docs/evidence/halo3.md §9 row 3), below the floor
  for (double& v : below) v *= 0.1;
  PrtQuadratic t{};
  t.t[0] = 0.05 / below[0];
  const PrtVertexOutput out = PrtVertex(t, below, n, n);
  const double irradiance = IrradianceZonal(below, n);
  ASSERT_LT(irradiance / kPi, 0.01);
  EXPECT_NEAR(out.ratio, 0.05 / 0.01, 1e-12);
}

TEST(Prt, HalfOccludedVertex) {
  // n = ẑ with the half-space x < 0 blocked: by symmetry T0 is half the open value, so under constant
  // lighting the ratio and the specular occlusion are both 1/2.
  const glm::dvec3 n(0, 0, 1);
  const ShCoefficients9 integrated = IntegrateTransfer(
      n, [](const glm::dvec3& s) { return s.x >= 0.0; }, 1200);
  PrtQuadratic t;
  t.t = integrated;
  ShCoefficients9 constant{};
  constant[0] = 2.0 * std::sqrt(kPi);
  const PrtVertexOutput out = PrtVertex(t, constant, n, n);
  EXPECT_NEAR(out.ratio, 0.5, 1e-5);
  EXPECT_NEAR(out.specular_occlusion, 0.5, 1e-5);
  // Light concentrated on the open side is kept better than light on the blocked side.
  ShCoefficients9 from_open = constant, from_blocked = constant;
  from_open[3] = -1.0;    // band 1 along +x (CS: c3 = −K1·x)
  from_blocked[3] = 1.0;  // along −x
  EXPECT_GT(PrtVertex(t, from_open, n, n).ratio, 0.5);
  EXPECT_LT(PrtVertex(t, from_blocked, n, n).ratio, 0.5);
}

TEST(Prt, AmbientVariantIsLightingIndependent) {
  std::mt19937_64 rng(5);
  const PrtAmbient t{{0.6 * kHaloPrtC0}};
  for (int trial = 0; trial < 20; ++trial) {
    const ShCoefficients9 lighting = sh_test::RandomCoefficients(rng);
    const glm::dvec3 n = RandomDirection(rng);
    const PrtVertexOutput out = PrtVertexAmbient(t, lighting, n, n);
    EXPECT_NEAR(out.ratio, 0.6, 1e-12);
    EXPECT_EQ(out.specular_occlusion, out.ratio);
  }
}

TEST(Prt, DominantWeightIsMinOfCosineAndPrt) {
  const glm::dvec3 n(0, 0, 1);
  ShCoefficients9 constant{};
  constant[0] = 2.0 * std::sqrt(kPi);  // prt = 1 for an open vertex
  const PrtQuadratic open = UnshadowedTransfer<9>(n);
  EXPECT_NEAR(PrtVertex(open, constant, n, glm::dvec3(0, 0, 1)).dominant_weight, 1.0, 1e-12);
  const glm::dvec3 grazing = glm::normalize(glm::dvec3(1, 0, 1));
  EXPECT_NEAR(PrtVertex(open, constant, n, grazing).dominant_weight, std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(PrtVertex(open, constant, n, glm::dvec3(0, 0, -1)).dominant_weight, -1.0, 1e-12);
  PrtQuadratic dim = open;
  for (double& v : dim.t) v *= 0.25;  // prt = 0.25
  EXPECT_NEAR(PrtVertex(dim, constant, n, glm::dvec3(0, 0, 1)).dominant_weight, 0.25, 1e-12);
}

TEST(Prt, PixelDiffuseIsUnshadowedTimesRatio) {
  std::mt19937_64 rng(6);
  const ShRgb9 lighting = sh_test::RandomRgb(rng);
  for (int trial = 0; trial < 20; ++trial) {
    const glm::dvec3 n = RandomDirection(rng);
    const glm::dvec3 diffuse = PrtPixelDiffuse(lighting, n, 0.75);
    const glm::dvec3 expected = IrradianceZonal(lighting, n) / kPi * 0.75;
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(diffuse[c], expected[c], 1e-12);
    const glm::dvec3 linear = PrtPixelDiffuse(ShLinearPart(lighting), n, 0.5);
    const glm::dvec3 expected_linear = IrradianceLinearZonal(ShLinearPart(lighting), n) / kPi * 0.5;
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(linear[c], expected_linear[c], 1e-12);
  }
  // The vertex shader's monochrome lighting is the channel average.
  const ShCoefficients9 mono = PrtMonochromeLighting(lighting);
  for (std::size_t i = 0; i < 9; ++i) {
    EXPECT_NEAR(mono[i], (lighting[i].r + lighting[i].g + lighting[i].b) / 3.0, 1e-15);
  }
}

}  // namespace
}  // namespace xs::shaders
