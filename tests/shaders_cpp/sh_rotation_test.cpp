// SH rotation (shaders_cpp/sh_rotation.h): identity, composition, orthogonality, the independent
// evaluate-and-solve reference, y(R·v) = D·y(v), rotation invariance of irradiance, and Halo's local-frame
// subset (docs/evidence/halo3.md §3.5).
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "shaders_cpp/sh_irradiance.h"
#include "shaders_cpp/sh_rotation.h"
#include "tests/shaders_cpp/sh_test_util.h"

namespace xs::shaders {
namespace {

using sh_test::kPi;

ShRotation9 Multiply(const ShRotation9& a, const ShRotation9& b) {
  ShRotation9 c{};
  for (std::size_t i = 0; i < 9; ++i)
    for (std::size_t j = 0; j < 9; ++j)
      for (std::size_t k = 0; k < 9; ++k) c[i][j] += a[i][k] * b[k][j];
  return c;
}

void ExpectMatrixNear(const ShRotation9& a, const ShRotation9& b, double tolerance) {
  for (std::size_t i = 0; i < 9; ++i)
    for (std::size_t j = 0; j < 9; ++j)
      EXPECT_NEAR(a[i][j], b[i][j], tolerance) << "[" << i << "][" << j << "]";
}

ShRotation9 Identity9() {
  ShRotation9 d{};
  for (std::size_t i = 0; i < 9; ++i) d[i][i] = 1.0;
  return d;
}

TEST(ShRotation, IdentityGivesTheIdentity) {
  const ShRotation9 d = ShRotationMatrix9(glm::dmat3(1.0));
  ExpectMatrixNear(d, Identity9(), 1e-15);
  ExpectMatrixNear(ReferenceShRotationMatrix9(glm::dmat3(1.0)), Identity9(), 1e-12);
  std::mt19937_64 rng(31);
  const ShCoefficients9 c = sh_test::RandomCoefficients(rng);
  const ShCoefficients9 rotated = RotateSh(glm::dmat3(1.0), c);
  for (std::size_t i = 0; i < 9; ++i) EXPECT_NEAR(rotated[i], c[i], 1e-15);
}

TEST(ShRotation, MatchesTheEvaluateAndSolveReference) {
  std::mt19937_64 rng(32);
  for (int k = 0; k < 50; ++k) {
    const glm::dmat3 r = sh_test::RandomRotation(rng);
    ExpectMatrixNear(ShRotationMatrix9(r), ReferenceShRotationMatrix9(r), 1e-12);
  }
}

TEST(ShRotation, IsBlockDiagonalAndOrthogonal) {
  std::mt19937_64 rng(33);
  for (int k = 0; k < 20; ++k) {
    const ShRotation9 d = ShRotationMatrix9(sh_test::RandomRotation(rng));
    for (std::size_t i = 0; i < 9; ++i)
      for (std::size_t j = 0; j < 9; ++j) {
        if (ShBand(static_cast<int>(i)) != ShBand(static_cast<int>(j))) {
          EXPECT_EQ(d[i][j], 0.0);
        }
      }
    ShRotation9 dt{};
    for (std::size_t i = 0; i < 9; ++i)
      for (std::size_t j = 0; j < 9; ++j) dt[i][j] = d[j][i];
    ExpectMatrixNear(Multiply(dt, d), Identity9(), 1e-13);
  }
}

TEST(ShRotation, ComposedRotationsMultiply) {
  std::mt19937_64 rng(34);
  for (int k = 0; k < 20; ++k) {
    const glm::dmat3 r1 = sh_test::RandomRotation(rng), r2 = sh_test::RandomRotation(rng);
    ExpectMatrixNear(ShRotationMatrix9(r1 * r2), Multiply(ShRotationMatrix9(r1), ShRotationMatrix9(r2)),
                     1e-13);
    // Rotating twice equals rotating once by the product.
    const ShRgb9 c = sh_test::RandomRgb(rng);
    const ShRgb9 twice = RotateSh(r1, RotateSh(r2, c));
    const ShRgb9 once = RotateSh(r1 * r2, c);
    for (std::size_t i = 0; i < 9; ++i)
      for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(twice[i][ch], once[i][ch], 1e-13);
  }
  // Four quarter turns about any axis are the identity.
  const glm::dmat3 quarter = sh_test::AxisAngle(glm::dvec3(1, 2, -1), kPi / 2.0);
  const ShRotation9 q = ShRotationMatrix9(quarter);
  ExpectMatrixNear(Multiply(Multiply(q, q), Multiply(q, q)), Identity9(), 1e-13);
}

// y(R·v) = D·y(v): rotating a delta light at v gives the delta light at R·v; and f'(R·n) = f(n).
TEST(ShRotation, RotatedFunctionAtRotatedDirectionIsTheOriginal) {
  std::mt19937_64 rng(35);
  for (int k = 0; k < 100; ++k) {
    const glm::dmat3 r = sh_test::RandomRotation(rng);
    const glm::dvec3 v = sh_test::RandomDirection(rng);
    const ShCoefficients9 moved = RotateSh(r, ShBasis9(v));
    const ShCoefficients9 expected = ShBasis9(glm::dvec3(r * v));
    for (std::size_t i = 0; i < 9; ++i) EXPECT_NEAR(moved[i], expected[i], 1e-14) << "i = " << i;
    const ShCoefficients9 c = sh_test::RandomCoefficients(rng);
    EXPECT_NEAR(ShEvaluate(RotateSh(ShRotationMatrix9(r), c), glm::dvec3(r * v)), ShEvaluate(c, v), 1e-13);
  }
}

// A concrete case: a quarter turn about +z takes x to y, so the function x becomes y.
TEST(ShRotation, QuarterTurnAboutZ) {
  const glm::dmat3 r = sh_test::AxisAngle(glm::dvec3(0, 0, 1), kPi / 2.0);
  ShCoefficients9 x_function{};
  x_function[3] = -1.0 / kShK1;  // x = −y_3/K1
  const ShCoefficients9 rotated = RotateSh(r, x_function);
  EXPECT_NEAR(rotated[1], -1.0 / kShK1, 1e-15);  // y = −y_1/K1
  EXPECT_NEAR(rotated[3], 0.0, 1e-15);
  // xy becomes (−x)·... : (Rᵀv) = (y, −x, z), so xy ↦ −xy, and x² − y² ↦ y² − x².
  ShCoefficients9 quadratic{};
  quadratic[4] = 1.0;
  quadratic[8] = 1.0;
  const ShCoefficients9 q = RotateSh(r, quadratic);
  EXPECT_NEAR(q[4], -1.0, 1e-15);
  EXPECT_NEAR(q[8], -1.0, 1e-15);
}

TEST(ShRotation, IrradianceIsInvariantWhenLightingAndNormalRotateTogether) {
  std::mt19937_64 rng(36);
  for (int k = 0; k < 100; ++k) {
    const glm::dmat3 r = sh_test::RandomRotation(rng);
    const ShRgb9 c = sh_test::RandomRgb(rng);
    const glm::dvec3 n = sh_test::RandomDirection(rng);
    const glm::dvec3 before = IrradianceZonal(c, n);
    const glm::dvec3 after = IrradianceZonal(RotateSh(ShRotationMatrix9(r), c), glm::dvec3(r * n));
    const glm::dvec3 after_rh = IrradianceRhPolynomial(ShRhFromCs(RotateSh(r, c)), glm::dvec3(r * n));
    for (int ch = 0; ch < 3; ++ch) {
      EXPECT_NEAR(after[ch], before[ch], 1e-13);
      EXPECT_NEAR(after_rh[ch], before[ch], 1e-13);
    }
  }
}

TEST(ShRotation, ReflectionsFollowTheSameRule) {
  const glm::dmat3 mirror_x(glm::dvec3(-1, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(0, 0, 1));
  std::mt19937_64 rng(37);
  const glm::dvec3 v = sh_test::RandomDirection(rng);
  const ShCoefficients9 moved = RotateSh(ShRotationMatrix9(mirror_x), ShBasis9(v));
  const ShCoefficients9 expected = ShBasis9(glm::dvec3(mirror_x * v));
  for (std::size_t i = 0; i < 9; ++i) EXPECT_NEAR(moved[i], expected[i], 1e-15);
}

TEST(ShRotation, FloatMatrixFollowsTheDoubleOne) {
  std::mt19937_64 rng(38);
  const glm::dmat3 r = sh_test::RandomRotation(rng);
  const ShRotation9T<float> df = ShRotationMatrix9(glm::mat3(r));
  const ShRotation9 d = ShRotationMatrix9(r);
  for (std::size_t i = 0; i < 9; ++i)
    for (std::size_t j = 0; j < 9; ++j) EXPECT_NEAR(df[i][j], d[i][j], 2e-6);
}

TEST(ShRotationDeathTest, RejectsAMatrixThatIsNotOrthogonal) {
  EXPECT_DEATH(ShRotationMatrix9(glm::dmat3(2.0)), "R is orthogonal");
}

// Halo's shaders compute only local coefficients 0, 2, 3, 6, 7, 8 from the frame's rows.
TEST(ShRotation, HaloLocalFrameSubsetMatchesTheFullRotation) {
  std::mt19937_64 rng(39);
  for (int k = 0; k < 100; ++k) {
    const glm::dmat3 frame = sh_test::RandomRotation(rng);
    // Rows of world→local: t, b, n; glm stores columns, so world→local = transpose(mat(t, b, n)).
    const glm::dvec3 t = frame[0], b = frame[1], n = frame[2];
    const glm::dmat3 world_to_local = glm::transpose(glm::dmat3(t, b, n));
    const ShRgb9 world = sh_test::RandomRgb(rng);
    const ShRgb9 full = RotateSh(world_to_local, world);
    const ShRgb9 halo = HaloRotateShToLocalFrame(world, t, b, n);
    for (std::size_t i : {0u, 2u, 3u, 6u, 7u, 8u})
      for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(halo[i][ch], full[i][ch], 1e-13) << "i = " << i;
    for (std::size_t i : {1u, 4u, 5u}) EXPECT_EQ(halo[i], glm::dvec3(0.0));
    // In the local frame the normal is +z: Halo's zonal shortcut gives the world irradiance at n.
    const glm::dvec3 shortcut = HaloLocalFrameIrradiance(halo);
    const glm::dvec3 world_e = IrradianceZonal(world, n);
    for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(shortcut[ch], world_e[ch], 2e-8);
  }
  // Float shader path.
  const glm::vec3 t(1, 0, 0), b(0, 0, -1), n(0, 1, 0);
  ShCoefficients9f world{};
  world[1] = -1.0f;  // the function K1·y: brightest along +y = n
  const ShCoefficients9f local = HaloRotateShToLocalFrame(world, t, b, n);
  EXPECT_NEAR(local[2], 1.0f, 1e-7f);  // K1·z in the local frame
  EXPECT_NEAR(local[3], 0.0f, 1e-7f);
}

}  // namespace
}  // namespace xs::shaders
