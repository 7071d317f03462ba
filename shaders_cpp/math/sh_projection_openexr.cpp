#include "shaders_cpp/math/sh_projection_openexr.h"

#include <algorithm>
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
  std::fprintf(stderr, "shaders_cpp/sh_projection_openexr: check failed: %s (value %lld, limit %lld)\n",
               condition, value, limit);
  std::abort();
}

constexpr double kPi = std::numbers::pi;

// ImfEnvmap's texel position along an axis of n texels: 2i/(n − 1) − 1, or 0 for a single texel.
double PointParameter(int i, int n) {
  if (n <= 1) return 0.0;
  return 2.0 * static_cast<double>(i) / static_cast<double>(n - 1) - 1.0;
}

struct Interval {
  double lo;
  double hi;
};

// The part of [−1, 1] texel i stands for: its point ± half the spacing, clipped.
Interval PointInterval(int i, int n) {
  if (n <= 1) return {-1.0, 1.0};
  const double half = 1.0 / static_cast<double>(n - 1);
  const double c = PointParameter(i, n);
  return {std::max(-1.0, c - half), std::min(1.0, c + half)};
}

// Solid angle of the face rectangle [0, a] × [0, b] at unit distance (signed), as in sh_projection.cpp.
double CornerSolidAngle(double a, double b) { return Atan2D(a * b, std::sqrt(a * a + b * b + 1.0)); }

void Accumulate(ShRgb9& sum, const glm::dvec3& d, double solid_angle, const float* rgb) {
  const ShCoefficients9 y = ShBasis9(d);
  const glm::dvec3 colour(rgb[0], rgb[1], rgb[2]);
  for (std::size_t i = 0; i < 9; ++i) sum[i] += (y[i] * solid_angle) * colour;
}

}  // namespace

glm::dvec3 OpenExrCubeTexelDirection(raster::CubeFace face, int face_size_px, int col, int row) {
  Check(face_size_px >= 1, "cube face size >= 1", face_size_px);
  Check(col >= 0 && col < face_size_px, "column inside the face", col, face_size_px);
  Check(row >= 0 && row < face_size_px, "row inside the face", row, face_size_px);
  const double a = PointParameter(col, face_size_px);
  const double b = PointParameter(row, face_size_px);
  glm::dvec3 d(0.0);
  switch (face) {
    case raster::CubeFace::kPositiveX:
      d = {1.0, -b, a};
      break;
    case raster::CubeFace::kNegativeX:
      d = {-1.0, -b, -a};
      break;
    case raster::CubeFace::kPositiveY:
      d = {a, 1.0, -b};
      break;
    case raster::CubeFace::kNegativeY:
      d = {a, -1.0, b};
      break;
    case raster::CubeFace::kPositiveZ:
      d = {-a, -b, 1.0};
      break;
    case raster::CubeFace::kNegativeZ:
      d = {a, -b, -1.0};
      break;
  }
  return d / std::sqrt(glm::dot(d, d));
}

double OpenExrCubeTexelSolidAngle(int face_size_px, int col, int row) {
  Check(face_size_px >= 1, "cube face size >= 1", face_size_px);
  Check(col >= 0 && col < face_size_px, "column inside the face", col, face_size_px);
  Check(row >= 0 && row < face_size_px, "row inside the face", row, face_size_px);
  const Interval a = PointInterval(col, face_size_px), b = PointInterval(row, face_size_px);
  return (CornerSolidAngle(a.hi, b.hi) - CornerSolidAngle(a.lo, b.hi)) -
         (CornerSolidAngle(a.hi, b.lo) - CornerSolidAngle(a.lo, b.lo));
}

ShRgb9 ProjectOpenExrCubeToSh(int face_size_px, std::span<const float> rgb) {
  Check(face_size_px >= 1, "cube face size >= 1", face_size_px);
  const auto n = static_cast<std::size_t>(face_size_px);
  Check(rgb.size() == 6 * 3 * n * n, "rgb.size() == 6 * 3 * size * size", static_cast<long long>(rgb.size()),
        static_cast<long long>(6 * 3 * n * n));
  std::vector<double> solid_angle(n * n);
  for (int row = 0; row < face_size_px; ++row) {
    for (int col = 0; col < face_size_px; ++col) {
      solid_angle[static_cast<std::size_t>(row) * n + static_cast<std::size_t>(col)] =
          OpenExrCubeTexelSolidAngle(face_size_px, col, row);
    }
  }
  ShRgb9 sum{};
  for (int face = 0; face < 6; ++face) {
    for (int row = 0; row < face_size_px; ++row) {
      for (int col = 0; col < face_size_px; ++col) {
        const std::size_t in_face = static_cast<std::size_t>(row) * n + static_cast<std::size_t>(col);
        const std::size_t texel = static_cast<std::size_t>(face) * n * n + in_face;
        Accumulate(sum,
                   OpenExrCubeTexelDirection(static_cast<raster::CubeFace>(face), face_size_px, col, row),
                   solid_angle[in_face], &rgb[3 * texel]);
      }
    }
  }
  return sum;
}

glm::dvec3 OpenExrLatLongTexelDirection(int width_px, int height_px, int col, int row) {
  Check(width_px >= 1 && height_px >= 1, "lat-long size >= 1", width_px, height_px);
  Check(col >= 0 && col < width_px, "column inside the map", col, width_px);
  Check(row >= 0 && row < height_px, "row inside the map", row, height_px);
  const double latitude = -(kPi / 2.0) * PointParameter(row, height_px);
  const double longitude = -kPi * PointParameter(col, width_px);
  const double cos_lat = CosD(latitude);
  return {SinD(longitude) * cos_lat, SinD(latitude), CosD(longitude) * cos_lat};
}

double OpenExrLatLongTexelSolidAngle(int width_px, int height_px, int col, int row) {
  Check(width_px >= 1 && height_px >= 1, "lat-long size >= 1", width_px, height_px);
  Check(col >= 0 && col < width_px, "column inside the map", col, width_px);
  Check(row >= 0 && row < height_px, "row inside the map", row, height_px);
  const Interval u = PointInterval(col, width_px), v = PointInterval(row, height_px);
  const double delta_longitude = kPi * (u.hi - u.lo);
  // Latitude runs from +π/2 (v = −1) to −π/2 (v = +1): sin φ_top − sin φ_bottom = sin(−π/2·v.lo) − ...
  return delta_longitude * (SinD(-(kPi / 2.0) * v.lo) - SinD(-(kPi / 2.0) * v.hi));
}

ShRgb9 ProjectOpenExrLatLongToSh(int width_px, int height_px, std::span<const float> rgb) {
  Check(width_px >= 1 && height_px >= 1, "lat-long size >= 1", width_px, height_px);
  const auto w = static_cast<std::size_t>(width_px), h = static_cast<std::size_t>(height_px);
  Check(rgb.size() == 3 * w * h, "rgb.size() == 3 * width * height", static_cast<long long>(rgb.size()),
        static_cast<long long>(3 * w * h));
  ShRgb9 sum{};
  for (int row = 0; row < height_px; ++row) {
    for (int col = 0; col < width_px; ++col) {
      const std::size_t texel = static_cast<std::size_t>(row) * w + static_cast<std::size_t>(col);
      Accumulate(sum, OpenExrLatLongTexelDirection(width_px, height_px, col, row),
                 OpenExrLatLongTexelSolidAngle(width_px, height_px, col, row), &rgb[3 * texel]);
    }
  }
  return sum;
}

}  // namespace xs::shaders
