// OpenEXR's environment-map texel conventions (sh_projection_openexr.h) against OpenEXR's own library:
// Imf::CubeMap::direction / pixelPosition and Imf::LatLongMap::direction are the independent oracle, texel
// for texel; the weights are checked to tile the sphere.
#include "shaders_cpp/math/sh_projection_openexr.h"

#include <gtest/gtest.h>

#include <OpenEXR/ImfEnvmap.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace xs::shaders {
namespace {

constexpr double kPi = std::numbers::pi;

glm::dvec3 Normalised(const Imath::V3f& v) {
  const glm::dvec3 d(v.x, v.y, v.z);
  return d / std::sqrt(glm::dot(d, d));
}

TEST(OpenExrCube, TexelDirectionsAreImfCubeMapsForEveryTexel) {
  for (int n : {1, 2, 3, 4, 7, 16}) {
    const Imath::Box2i dw(Imath::V2i(0, 0), Imath::V2i(n - 1, 6 * n - 1));
    ASSERT_EQ(Imf::CubeMap::sizeOfFace(dw), n);
    for (int face = 0; face < 6; ++face) {
      const auto imf_face = static_cast<Imf::CubeMapFace>(face);
      for (int j = 0; j < n; ++j) {
        for (int i = 0; i < n; ++i) {
          const Imath::V2f in_face(static_cast<float>(i), static_cast<float>(j));
          const Imath::V2f pixel = Imf::CubeMap::pixelPosition(imf_face, dw, in_face);
          const int x = static_cast<int>(pixel.x), y = static_cast<int>(pixel.y);
          ASSERT_EQ(static_cast<float>(x), pixel.x);
          ASSERT_EQ(y / n, face) << "face " << face << " pixel (" << x << ", " << y << ")";
          const glm::dvec3 expected = Normalised(Imf::CubeMap::direction(imf_face, dw, in_face));
          const glm::dvec3 got =
              OpenExrCubeTexelDirection(static_cast<raster::CubeFace>(face), n, x, y - face * n);
          for (int c = 0; c < 3; ++c) {
            EXPECT_NEAR(got[c], expected[c], 1e-6)
                << "n " << n << " face " << face << " (" << x << ", " << y << ")";
          }
        }
      }
    }
  }
}

TEST(OpenExrLatLong, TexelDirectionsAreImfLatLongMapsForEveryTexel) {
  for (const auto& [w, h] : std::vector<std::pair<int, int>>{{1, 1}, {2, 1}, {8, 4}, {5, 3}, {64, 32}}) {
    const Imath::Box2i dw(Imath::V2i(0, 0), Imath::V2i(w - 1, h - 1));
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        const glm::dvec3 expected = Normalised(
            Imf::LatLongMap::direction(dw, Imath::V2f(static_cast<float>(x), static_cast<float>(y))));
        const glm::dvec3 got = OpenExrLatLongTexelDirection(w, h, x, y);
        for (int c = 0; c < 3; ++c) {
          EXPECT_NEAR(got[c], expected[c], 1e-6) << w << "x" << h << " (" << x << ", " << y << ")";
        }
      }
    }
  }
}

TEST(OpenExrCube, WeightsTileTheSphere) {
  for (int n : {1, 2, 3, 5, 32}) {
    double face_sum = 0.0;
    for (int row = 0; row < n; ++row) {
      for (int col = 0; col < n; ++col) {
        const double omega = OpenExrCubeTexelSolidAngle(n, col, row);
        EXPECT_GT(omega, 0.0);
        face_sum += omega;
      }
    }
    EXPECT_NEAR(6.0 * face_sum, 4.0 * kPi, 1e-12) << n;
  }
  // Corner texels of a 3-texel face stand for a quarter of the corner cell, edge texels for half of theirs.
  const double corner = OpenExrCubeTexelSolidAngle(3, 0, 0), centre = OpenExrCubeTexelSolidAngle(3, 1, 1);
  EXPECT_LT(corner, centre / 4.0);  // a quarter cell, and further from the face centre
}

TEST(OpenExrLatLong, WeightsTileTheSphere) {
  for (const auto& [w, h] : std::vector<std::pair<int, int>>{{1, 1}, {2, 1}, {8, 4}, {5, 3}, {256, 128}}) {
    double sum = 0.0;
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) sum += OpenExrLatLongTexelSolidAngle(w, h, x, y);
    }
    EXPECT_NEAR(sum, 4.0 * kPi, 1e-12) << w << "x" << h;
  }
}

TEST(OpenExrProjection, ConstantMapsGiveL0Exactly) {
  const double l0 = 0.75 * 2.0 * std::sqrt(kPi);
  const int n = 5;
  const std::vector<float> cube(static_cast<size_t>(6 * n * n * 3), 0.75f);
  const std::vector<float> latlong(static_cast<size_t>(9 * 5 * 3), 0.75f);
  const ShRgb9 from_cube = ProjectOpenExrCubeToSh(n, cube);
  EXPECT_NEAR(from_cube[0].r, l0, 1e-12);
  // The cube's texels are symmetric under the cube's rotations: every higher coefficient cancels.
  for (size_t i = 1; i < 9; ++i) EXPECT_NEAR(from_cube[i].g, 0.0, 1e-12) << i;
  EXPECT_NEAR(ProjectOpenExrLatLongToSh(9, 5, latlong)[0].b, l0, 1e-12);
}

}  // namespace
}  // namespace xs::shaders
