// Shared helpers of the SH tests: deterministic random directions, coefficients and rotations, and the
// evidence-table comparison. Test code only.
#pragma once

#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>
#include <glm/glm.hpp>

#include "shaders_cpp/sh_basis.h"

namespace xs::shaders::sh_test {

inline constexpr double kPi = std::numbers::pi;

// A value printed with `decimals` digits in an evidence table: half a unit of its last digit, plus the 1e-6
// relative tolerance docs/evidence/halo3.md §9 gives closed forms.
inline void ExpectTable(double actual, double printed, int decimals) {
  const double tolerance = 0.5 * std::pow(10.0, -decimals) + 1e-6 * std::fabs(printed);
  EXPECT_NEAR(actual, printed, tolerance);
}

// 1e-6 relative (docs/evidence/halo3.md §9, closed forms), with an absolute floor for values near 0.
inline void ExpectClosedForm(double actual, double expected) {
  EXPECT_NEAR(actual, expected, 1e-6 * std::fmax(std::fabs(expected), 1e-3)) << "expected " << expected;
}

// Uniform on the sphere: z uniform in [-1, 1], azimuth uniform.
inline glm::dvec3 RandomDirection(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double z = 2.0 * u(rng) - 1.0;
  const double phi = 2.0 * kPi * u(rng);
  const double r = std::sqrt(std::fmax(0.0, 1.0 - z * z));
  return {r * std::cos(phi), r * std::sin(phi), z};
}

inline ShCoefficients9 RandomCoefficients(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  ShCoefficients9 c{};
  for (double& v : c) v = u(rng);
  return c;
}

inline ShRgb9 RandomRgb(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  ShRgb9 c{};
  for (glm::dvec3& v : c) v = {u(rng), u(rng), u(rng)};
  return c;
}

// Rodrigues: rotation by `angle` about the unit `axis` (right-handed), as a glm matrix acting as R * v.
inline glm::dmat3 AxisAngle(const glm::dvec3& axis, double angle) {
  const glm::dvec3 k = glm::normalize(axis);
  const double c = std::cos(angle), s = std::sin(angle), t = 1.0 - c;
  // glm::dmat3(col0, col1, col2).
  return glm::dmat3(glm::dvec3(t * k.x * k.x + c, t * k.x * k.y + s * k.z, t * k.x * k.z - s * k.y),
                    glm::dvec3(t * k.x * k.y - s * k.z, t * k.y * k.y + c, t * k.y * k.z + s * k.x),
                    glm::dvec3(t * k.x * k.z + s * k.y, t * k.y * k.z - s * k.x, t * k.z * k.z + c));
}

inline glm::dmat3 RandomRotation(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  return AxisAngle(RandomDirection(rng), angle(rng));
}

}  // namespace xs::shaders::sh_test
