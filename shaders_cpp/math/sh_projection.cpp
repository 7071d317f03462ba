#include "shaders_cpp/math/sh_projection.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <vector>
#include "shaders_cpp/math/transcendentals_f64.h"

namespace xs::shaders {
namespace {

void Check(bool ok, const char* condition, long long value = 0, long long limit = 0) {
  if (ok) return;
  std::fprintf(stderr, "shaders_cpp/sh_projection: check failed: %s (value %lld, limit %lld)\n", condition,
               value, limit);
  std::abort();
}

constexpr double kPi = std::numbers::pi;

// Adds w·y(d)·colour to every coefficient.
void Accumulate(ShRgb9& sum, const glm::dvec3& d, double solid_angle, const float* rgb) {
  const ShCoefficients9 y = ShBasis9(d);
  const glm::dvec3 colour(rgb[0], rgb[1], rgb[2]);
  for (std::size_t i = 0; i < 9; ++i) sum[i] += (y[i] * solid_angle) * colour;
}

// Face coordinate of texel edge k of n (k = 0 .. n): −1 + 2k/n.
double FaceEdge(int k, int n) { return -1.0 + 2.0 * static_cast<double>(k) / static_cast<double>(n); }

// Solid angle of the face rectangle [0, a] × [0, b] at unit distance from the centre (signed).
double CornerSolidAngle(double a, double b) { return Atan2D(a * b, std::sqrt(a * a + b * b + 1.0)); }

}  // namespace

glm::dvec3 EquirectTexelDirection(int width_px, int height_px, int col, int row) {
  Check(width_px >= 1 && height_px >= 1, "equirect size >= 1", width_px, height_px);
  Check(col >= 0 && col < width_px, "column inside the map", col, width_px);
  Check(row >= 0 && row < height_px, "row inside the map", row, height_px);
  const double latitude = kPi / 2.0 - kPi * (static_cast<double>(row) + 0.5) / static_cast<double>(height_px);
  const double longitude = kPi - 2.0 * kPi * (static_cast<double>(col) + 0.5) / static_cast<double>(width_px);
  const double cos_lat = CosD(latitude);
  return {SinD(longitude) * cos_lat, SinD(latitude), CosD(longitude) * cos_lat};
}

double EquirectTexelSolidAngle(int width_px, int height_px, int row) {
  Check(width_px >= 1 && height_px >= 1, "equirect size >= 1", width_px, height_px);
  Check(row >= 0 && row < height_px, "row inside the map", row, height_px);
  const double h = static_cast<double>(height_px);
  const double latitude_centre = kPi / 2.0 - kPi * (static_cast<double>(row) + 0.5) / h;
  const double delta_longitude = 2.0 * kPi / static_cast<double>(width_px);
  // sin φ0 − sin φ1 = 2 cos((φ0 + φ1)/2) sin((φ0 − φ1)/2), with φ0 − φ1 = π/H.
  return delta_longitude * (2.0 * CosD(latitude_centre) * SinD(kPi / (2.0 * h)));
}

ShRgb9 ProjectEquirectToSh(int width_px, int height_px, std::span<const float> rgb) {
  Check(width_px >= 1 && height_px >= 1, "equirect size >= 1", width_px, height_px);
  const auto w = static_cast<std::size_t>(width_px), h = static_cast<std::size_t>(height_px);
  Check(rgb.size() == 3 * w * h, "rgb.size() == 3 * width * height", static_cast<long long>(rgb.size()),
        static_cast<long long>(3 * w * h));
  ShRgb9 sum{};
  for (int row = 0; row < height_px; ++row) {
    const double solid_angle = EquirectTexelSolidAngle(width_px, height_px, row);
    for (int col = 0; col < width_px; ++col) {
      const std::size_t texel = static_cast<std::size_t>(row) * w + static_cast<std::size_t>(col);
      Accumulate(sum, EquirectTexelDirection(width_px, height_px, col, row), solid_angle, &rgb[3 * texel]);
    }
  }
  return sum;
}

glm::dvec3 CubeTexelDirection(raster::CubeFace face, int face_size_px, int col, int row) {
  Check(face_size_px >= 1, "cube face size >= 1", face_size_px);
  Check(col >= 0 && col < face_size_px, "column inside the face", col, face_size_px);
  Check(row >= 0 && row < face_size_px, "row inside the face", row, face_size_px);
  const double n = static_cast<double>(face_size_px);
  const double s = 2.0 * (static_cast<double>(col) + 0.5) / n - 1.0;
  const double t = 2.0 * (static_cast<double>(row) + 0.5) / n - 1.0;
  glm::dvec3 d(0.0);
  switch (face) {
    case raster::CubeFace::kPositiveX:
      d = {1.0, -t, -s};
      break;
    case raster::CubeFace::kNegativeX:
      d = {-1.0, -t, s};
      break;
    case raster::CubeFace::kPositiveY:
      d = {s, 1.0, t};
      break;
    case raster::CubeFace::kNegativeY:
      d = {s, -1.0, -t};
      break;
    case raster::CubeFace::kPositiveZ:
      d = {s, -t, 1.0};
      break;
    case raster::CubeFace::kNegativeZ:
      d = {-s, -t, -1.0};
      break;
  }
  return d / std::sqrt(glm::dot(d, d));
}

double CubeTexelSolidAngle(int face_size_px, int col, int row) {
  Check(face_size_px >= 1, "cube face size >= 1", face_size_px);
  Check(col >= 0 && col < face_size_px, "column inside the face", col, face_size_px);
  Check(row >= 0 && row < face_size_px, "row inside the face", row, face_size_px);
  const double a0 = FaceEdge(col, face_size_px), a1 = FaceEdge(col + 1, face_size_px);
  const double b0 = FaceEdge(row, face_size_px), b1 = FaceEdge(row + 1, face_size_px);
  return (CornerSolidAngle(a1, b1) - CornerSolidAngle(a0, b1)) -
         (CornerSolidAngle(a1, b0) - CornerSolidAngle(a0, b0));
}

ShRgb9 ProjectCubeToSh(int face_size_px, std::span<const float> rgb) {
  Check(face_size_px >= 1, "cube face size >= 1", face_size_px);
  const auto n = static_cast<std::size_t>(face_size_px);
  Check(rgb.size() == 6 * 3 * n * n, "rgb.size() == 6 * 3 * size * size", static_cast<long long>(rgb.size()),
        static_cast<long long>(6 * 3 * n * n));
  // The solid angle depends only on (col, row): one face's worth, shared by all six.
  std::vector<double> solid_angle(n * n);
  for (int row = 0; row < face_size_px; ++row)
    for (int col = 0; col < face_size_px; ++col)
      solid_angle[static_cast<std::size_t>(row) * n + static_cast<std::size_t>(col)] =
          CubeTexelSolidAngle(face_size_px, col, row);
  ShRgb9 sum{};
  for (int f = 0; f < 6; ++f) {
    const auto face = static_cast<raster::CubeFace>(f);
    for (int row = 0; row < face_size_px; ++row) {
      for (int col = 0; col < face_size_px; ++col) {
        const std::size_t in_face = static_cast<std::size_t>(row) * n + static_cast<std::size_t>(col);
        const std::size_t texel = static_cast<std::size_t>(f) * n * n + in_face;
        Accumulate(sum, CubeTexelDirection(face, face_size_px, col, row), solid_angle[in_face],
                   &rgb[3 * texel]);
      }
    }
  }
  return sum;
}

}  // namespace xs::shaders
