// Projection of equirectangular and cube maps (shaders_cpp/math/sh_projection.h): the layouts' directions
// (the cube's checked against raster::SelectCubeFace), exact solid angles summing to 4π, the data layout, the
// orthonormality of the basis, and convergence to the analytic coefficients of a known function.
#include <cmath>
#include <cstdio>
#include <functional>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "raster/sampler.h"
#include "shaders_cpp/math/sh_projection.h"
#include "tests/shaders_cpp/math/sh_test_util.h"

namespace xs::shaders {
namespace {

using sh_test::kPi;
using Radiance = std::function<glm::dvec3(const glm::dvec3&)>;

std::vector<float> SampleEquirect(int w, int h, const Radiance& f) {
  std::vector<float> rgb(3 * static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
  for (int row = 0; row < h; ++row) {
    for (int col = 0; col < w; ++col) {
      const glm::dvec3 c = f(EquirectTexelDirection(w, h, col, row));
      const std::size_t texel = static_cast<std::size_t>(row) * static_cast<std::size_t>(w) + col;
      for (int ch = 0; ch < 3; ++ch) rgb[3 * texel + ch] = static_cast<float>(c[ch]);
    }
  }
  return rgb;
}

std::vector<float> SampleCube(int n, const Radiance& f) {
  const auto size = static_cast<std::size_t>(n);
  std::vector<float> rgb(6 * 3 * size * size);
  for (int face = 0; face < 6; ++face) {
    for (int row = 0; row < n; ++row) {
      for (int col = 0; col < n; ++col) {
        const glm::dvec3 c = f(CubeTexelDirection(static_cast<raster::CubeFace>(face), n, col, row));
        const std::size_t texel = (static_cast<std::size_t>(face) * size + row) * size + col;
        for (int ch = 0; ch < 3; ++ch) rgb[3 * texel + ch] = static_cast<float>(c[ch]);
      }
    }
  }
  return rgb;
}

// R = 1 + 0.5z + 0.3xy + 0.4xyz, G = 2 − 0.7x + 0.25(x² − y²), B = 0.5 + 0.2y + 0.6yz − 0.3(3z² − 1).
// xyz is a pure band-3 harmonic, so it must not leak into the 9 coefficients.
glm::dvec3 AnalyticRadiance(const glm::dvec3& d) {
  const double x = d.x, y = d.y, z = d.z;
  return {1.0 + 0.5 * z + 0.3 * x * y + 0.4 * x * y * z, 2.0 - 0.7 * x + 0.25 * (x * x - y * y),
          0.5 + 0.2 * y + 0.6 * y * z - 0.3 * (3.0 * z * z - 1.0)};
}
// Its CS coefficients, by hand: 1 = 2√π·y0, z = y2/K1, x = −y3/K1, y = −y1/K1, xy = y4/K2, yz = −y5/K2,
// 3z² − 1 = y6/K20, x² − y² = y8/K22.
ShRgb9 AnalyticCoefficients() {
  const double c0 = 2.0 * std::sqrt(kPi);
  ShRgb9 c{};
  c[0] = {c0, 2.0 * c0, 0.5 * c0};
  c[1] = {0.0, 0.0, -0.2 / kShK1};
  c[2] = {0.5 / kShK1, 0.0, 0.0};
  c[3] = {0.0, 0.7 / kShK1, 0.0};
  c[4] = {0.3 / kShK2, 0.0, 0.0};
  c[5] = {0.0, 0.0, -0.6 / kShK2};
  c[6] = {0.0, 0.0, -0.3 / kShK20};
  c[8] = {0.0, 0.25 / kShK22, 0.0};
  return c;
}

double MaxError(const ShRgb9& a, const ShRgb9& b) {
  double worst = 0.0;
  for (std::size_t i = 0; i < 9; ++i)
    for (int ch = 0; ch < 3; ++ch) worst = std::fmax(worst, std::fabs(a[i][ch] - b[i][ch]));
  return worst;
}

TEST(ShProjection, EquirectDirectionsFollowImfEnvmapAxes) {
  const double r = std::sqrt(0.5);
  auto expect_dir = [](const glm::dvec3& actual, const glm::dvec3& expected) {
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(actual[k], expected[k], 1e-15) << "component " << k;
  };
  expect_dir(EquirectTexelDirection(2, 1, 0, 0), {1, 0, 0});      // longitude +π/2: +X, left half
  expect_dir(EquirectTexelDirection(2, 1, 1, 0), {-1, 0, 0});     // longitude −π/2: −X
  expect_dir(EquirectTexelDirection(3, 1, 1, 0), {0, 0, 1});      // image centre: +Z
  expect_dir(EquirectTexelDirection(4, 2, 1, 0), {0.5, r, 0.5});  // top row: +Y side
  expect_dir(EquirectTexelDirection(4, 2, 2, 1), {-0.5, -r, 0.5});
  // The inverse of ImfEnvmap's latLong(direction) — latitude asin(y), longitude atan2(x, z) — lands on the
  // texel centre under the cell rule.
  const int w = 64, h = 32;
  for (int row = 0; row < h; row += 3) {
    for (int col = 0; col < w; col += 5) {
      const glm::dvec3 d = EquirectTexelDirection(w, h, col, row);
      EXPECT_NEAR(glm::length(d), 1.0, 1e-15);
      const double latitude = std::asin(d.y), longitude = std::atan2(d.x, d.z);
      EXPECT_NEAR((kPi - longitude) / (2.0 * kPi) * w - 0.5, col, 1e-9);
      EXPECT_NEAR((kPi / 2.0 - latitude) / kPi * h - 0.5, row, 1e-9);
    }
  }
}

TEST(ShProjection, EquirectSolidAnglesAreExactAndSumToFourPi) {
  for (const auto& [w, h] : {std::pair{1, 1}, std::pair{7, 3}, std::pair{64, 32}, std::pair{1000, 500}}) {
    double sum = 0.0;
    for (int row = 0; row < h; ++row) {
      const double omega = EquirectTexelSolidAngle(w, h, row);
      const double top = kPi / 2.0 - kPi * row / h, bottom = kPi / 2.0 - kPi * (row + 1) / h;
      EXPECT_NEAR(omega, 2.0 * kPi / w * (std::sin(top) - std::sin(bottom)), 1e-12 * omega);
      sum += omega * w;
    }
    EXPECT_NEAR(sum, 4.0 * kPi, 1e-13 * 4.0 * kPi) << w << "x" << h;
  }
}

TEST(ShProjection, CubeDirectionsRoundTripThroughTheTextureUnitsFaceSelection) {
  const int n = 8;
  for (int face = 0; face < 6; ++face) {
    for (int row = 0; row < n; ++row) {
      for (int col = 0; col < n; ++col) {
        const glm::dvec3 d = CubeTexelDirection(static_cast<raster::CubeFace>(face), n, col, row);
        EXPECT_NEAR(glm::length(d), 1.0, 1e-15);
        const raster::CubeFaceCoord coord =
            raster::SelectCubeFace(static_cast<float>(d.x), static_cast<float>(d.y), static_cast<float>(d.z));
        EXPECT_EQ(static_cast<int>(coord.face), face);
        EXPECT_NEAR(coord.u, (col + 0.5) / n, 1e-6) << "face " << face << " col " << col;
        EXPECT_NEAR(coord.v, (row + 0.5) / n, 1e-6) << "face " << face << " row " << row;
      }
    }
  }
  // Face centres are the axes.
  const glm::dvec3 axes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (int face = 0; face < 6; ++face) {
    const glm::dvec3 d = CubeTexelDirection(static_cast<raster::CubeFace>(face), 1, 0, 0);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(d[k], axes[face][k]);
  }
}

TEST(ShProjection, CubeSolidAnglesAreExactAndSumToFourPi) {
  EXPECT_NEAR(CubeTexelSolidAngle(1, 0, 0), 4.0 * kPi / 6.0, 1e-15);
  for (int n : {1, 3, 64, 512}) {
    double sum = 0.0;
    for (int row = 0; row < n; ++row)
      for (int col = 0; col < n; ++col) sum += 6.0 * CubeTexelSolidAngle(n, col, row);
    EXPECT_NEAR(sum, 4.0 * kPi, 1e-12 * 4.0 * kPi) << "face size " << n;
  }
  // Against the integral of the Jacobian ds dt / (1 + s² + t²)^(3/2) over a corner texel of a 5×5 face
  // (2000² midpoint samples).
  const int n = 5, col = 4, row = 0, samples = 2000;
  const double a0 = -1.0 + 2.0 * col / n, b0 = -1.0 + 2.0 * row / n, step = 2.0 / n / samples;
  double integral = 0.0;
  for (int j = 0; j < samples; ++j) {
    for (int i = 0; i < samples; ++i) {
      const double s = a0 + (i + 0.5) * step, t = b0 + (j + 0.5) * step;
      integral += step * step / std::pow(1.0 + s * s + t * t, 1.5);
    }
  }
  EXPECT_NEAR(CubeTexelSolidAngle(n, col, row), integral, 1e-7 * integral);
}

TEST(ShProjection, OneLitTexelGivesItsBasisTimesSolidAngle) {
  const int w = 16, h = 8, col = 5, row = 2;
  std::vector<float> rgb(3 * w * h, 0.0f);
  const std::size_t texel = static_cast<std::size_t>(row) * w + col;
  rgb[3 * texel + 0] = 1.0f;
  rgb[3 * texel + 1] = 2.0f;
  rgb[3 * texel + 2] = -0.5f;
  const ShRgb9 c = ProjectEquirectToSh(w, h, rgb);
  const ShCoefficients9 y = ShBasis9(EquirectTexelDirection(w, h, col, row));
  const double omega = EquirectTexelSolidAngle(w, h, row);
  for (std::size_t i = 0; i < 9; ++i) {
    EXPECT_DOUBLE_EQ(c[i].x, y[i] * omega);
    EXPECT_DOUBLE_EQ(c[i].y, y[i] * omega * 2.0);
    EXPECT_DOUBLE_EQ(c[i].z, y[i] * omega * -0.5);
  }
  // Cube: face −Y, texel (1, 2) of a 4×4 face.
  const int n = 4, face = 3;
  std::vector<float> cube(6 * 3 * n * n, 0.0f);
  cube[3 * ((static_cast<std::size_t>(face) * n + 2) * n + 1) + 1] = 1.0f;
  const ShRgb9 cc = ProjectCubeToSh(n, cube);
  const ShCoefficients9 yc = ShBasis9(CubeTexelDirection(raster::CubeFace::kNegativeY, n, 1, 2));
  for (std::size_t i = 0; i < 9; ++i) {
    EXPECT_EQ(cc[i].x, 0.0);
    EXPECT_DOUBLE_EQ(cc[i].y, yc[i] * CubeTexelSolidAngle(n, 1, 2));
  }
}

TEST(ShProjection, ConstantMapProjectsExactly) {
  const Radiance constant = [](const glm::dvec3&) { return glm::dvec3(1.0, 0.25, 3.0); };
  const ShRgb9 e = ProjectEquirectToSh(24, 12, SampleEquirect(24, 12, constant));
  const ShRgb9 c = ProjectCubeToSh(5, SampleCube(5, constant));
  const double c0 = 2.0 * std::sqrt(kPi);
  for (int ch = 0; ch < 3; ++ch) {
    EXPECT_NEAR(e[0][ch], c0 * constant(glm::dvec3(0))[ch], 1e-13);
    EXPECT_NEAR(c[0][ch], c0 * constant(glm::dvec3(0))[ch], 1e-13);
  }
  // The cube grid is symmetric under every axis permutation and sign flip, so all of bands 1 and 2 cancel.
  // The equirect grid has the mirror symmetries only: elements 1, 2, 3, 4, 5, 7 cancel, while 6 and 8 carry
  // the O(1/H²) midpoint error of evaluating y at texel centres (the solid angles themselves are exact).
  for (std::size_t i = 1; i < 9; ++i) {
    EXPECT_NEAR(glm::length(c[i]), 0.0, 1e-13) << "i = " << i;
    if (i != 6 && i != 8) {
      EXPECT_NEAR(glm::length(e[i]), 0.0, 1e-13) << "i = " << i;
    } else {
      EXPECT_LT(glm::length(e[i]), 0.1) << "i = " << i;
    }
  }
}

TEST(ShProjection, BasisIsOrthonormalUnderProjection) {
  for (std::size_t j = 0; j < 9; ++j) {
    const Radiance basis_j = [j](const glm::dvec3& d) { return glm::dvec3(ShBasis9(d)[j]); };
    const ShRgb9 e = ProjectEquirectToSh(256, 128, SampleEquirect(256, 128, basis_j));
    const ShRgb9 c = ProjectCubeToSh(64, SampleCube(64, basis_j));
    for (std::size_t i = 0; i < 9; ++i) {
      EXPECT_NEAR(e[i].x, i == j ? 1.0 : 0.0, 1e-4) << "equirect <y" << i << ", y" << j << ">";
      EXPECT_NEAR(c[i].x, i == j ? 1.0 : 0.0, 1e-4) << "cube <y" << i << ", y" << j << ">";
    }
  }
}

// The measured errors (max |ΔL_i| over the 27 values; the coefficients are O(1)) are printed; the bounds
// are those values rounded up, and each 4× step in resolution must cut the error ≥ 12× (second order).
TEST(ShProjection, AnalyticFunctionConvergesFromEquirectAndCube) {
  const ShRgb9 expected = AnalyticCoefficients();
  struct Step {
    int size;
    double bound;
  };
  double previous = 0.0;
  for (const Step& s : {Step{8, 1e-1}, Step{32, 6e-3}, Step{128, 4e-4}, Step{512, 2.5e-5}}) {
    const int w = 2 * s.size, h = s.size;
    const double error =
        MaxError(ProjectEquirectToSh(w, h, SampleEquirect(w, h, AnalyticRadiance)), expected);
    std::printf("  equirect %4d x %4d: max coefficient error %.3e\n", w, h, error);
    EXPECT_LT(error, s.bound);
    if (previous > 0.0) {
      EXPECT_GT(previous / error, 12.0);
    }
    previous = error;
  }
  previous = 0.0;
  for (const Step& s : {Step{4, 3e-2}, Step{16, 2e-3}, Step{64, 1.2e-4}, Step{256, 8e-6}}) {
    const double error = MaxError(ProjectCubeToSh(s.size, SampleCube(s.size, AnalyticRadiance)), expected);
    std::printf("  cube 6 x %3d^2:      max coefficient error %.3e\n", s.size, error);
    EXPECT_LT(error, s.bound);
    if (previous > 0.0) {
      EXPECT_GT(previous / error, 12.0);
    }
    previous = error;
  }
}

TEST(ShProjectionDeathTest, RejectsAMismatchedBuffer) {
  std::vector<float> rgb(3 * 8 * 4 - 1, 0.0f);
  EXPECT_DEATH(ProjectEquirectToSh(8, 4, rgb), "rgb.size");
  EXPECT_DEATH(ProjectCubeToSh(2, rgb), "rgb.size");
}

}  // namespace
}  // namespace xs::shaders
