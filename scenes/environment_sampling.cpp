#include "scenes/environment_sampling.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>

#include "shaders_cpp/math/sky_map.h"
#include "shaders_cpp/math/transcendentals_f64.h"

namespace xs::scenes {

namespace {

// Bilinear between texel centres of a w x h grid at continuous texel coordinates (px, py) (texel x covers
// [x, x + 1)); x wraps when `wrap_x`, otherwise both axes clamp.
glm::dvec3 Bilinear(const float* rgb, int64_t w, int64_t h, double px, double py, bool wrap_x) {
  const double fx = px - 0.5, fy = py - 0.5;
  const double x0f = std::floor(fx), y0f = std::floor(fy);
  const double ax = fx - x0f, ay = fy - y0f;
  auto cx = [&](int64_t x) {
    if (wrap_x) return ((x % w) + w) % w;
    return std::clamp<int64_t>(x, 0, w - 1);
  };
  auto cy = [&](int64_t y) { return std::clamp<int64_t>(y, 0, h - 1); };
  const int64_t x0 = static_cast<int64_t>(x0f), y0 = static_cast<int64_t>(y0f);
  auto at = [&](int64_t x, int64_t y) {
    const float* p = rgb + (cy(y) * w + cx(x)) * 3;
    return glm::dvec3(p[0], p[1], p[2]);
  };
  return (at(x0, y0) * (1.0 - ax) + at(x0 + 1, y0) * ax) * (1.0 - ay) +
         (at(x0, y0 + 1) * (1.0 - ax) + at(x0 + 1, y0 + 1) * ax) * ay;
}

// ImfEnvmap.h's maps keep their point texels: texel i of n sits at parameter 2i/(n - 1) - 1 (0 for n = 1), so
// parameter c in [-1, 1] is the continuous texel coordinate (c + 1)/2 * (n - 1), shifted by +1/2 for
// Bilinear's centre convention.
double PointTexelCoordinate(double c, int64_t n) {
  return (c + 1.0) * 0.5 * static_cast<double>(n - 1) + 0.5;
}

// The inverse of sh_projection_openexr.h's OpenExrCubeTexelDirection table (ImfEnvmap.cpp CubeMap):
// +X (1, -b, a), -X (-1, -b, -a), +Y (a, 1, -b), -Y (a, -1, b), +Z (-a, -b, 1), -Z (a, -b, -1). Ties go
// to x, then y, as the D3D branch below.
glm::dvec3 SampleOpenExrCube(const EnvironmentMapImage& map, const glm::dvec3& m) {
  const double ax = std::fabs(m.x), ay = std::fabs(m.y), az = std::fabs(m.z);
  int face = 0;
  double a = 0.0, b = 0.0;
  if (ax >= ay && ax >= az && ax > 0.0) {
    face = m.x > 0.0 ? 0 : 1;
    a = (m.x > 0.0 ? m.z : -m.z) / ax;
    b = -m.y / ax;
  } else if (ay >= az && ay > 0.0) {
    face = m.y > 0.0 ? 2 : 3;
    a = m.x / ay;
    b = (m.y > 0.0 ? -m.z : m.z) / ay;
  } else if (az > 0.0) {
    face = m.z > 0.0 ? 4 : 5;
    a = (m.z > 0.0 ? -m.x : m.x) / az;
    b = -m.y / az;
  }
  const int64_t n = map.width_px;
  const float* rgb = map.rgb.data() + static_cast<size_t>(face) * static_cast<size_t>(n * n * 3);
  return Bilinear(rgb, n, n, PointTexelCoordinate(a, n), PointTexelCoordinate(b, n), false);
}

// ImfEnvmap.cpp LatLongMap: column (pi - longitude) / 2pi * (W - 1), row (pi/2 - latitude) / pi * (H - 1);
// the first and last columns both hold the seam, so both axes clamp. atan2 is the project's (no libm).
glm::dvec3 SampleOpenExrLatLong(const EnvironmentMapImage& map, const glm::dvec3& m) {
  const int64_t w = map.width_px, h = map.height_px;
  const double longitude = shaders::Atan2D(m.x, m.z);
  const double latitude = shaders::Atan2D(m.y, std::sqrt(m.x * m.x + m.z * m.z));
  constexpr double pi = std::numbers::pi;
  return Bilinear(map.rgb.data(), w, h, PointTexelCoordinate(-longitude / pi, w),
                  PointTexelCoordinate(-latitude / (pi / 2.0), h), false);
}

}  // namespace

glm::dvec3 SampleEnvironmentMap(const EnvironmentMapImage& map, const glm::dvec3& m) {
  const int64_t w = map.width_px, h = map.height_px;
  if (w == 0 || h == 0) return glm::dvec3(0.0);
  if (map.layout == EnvironmentMapLayout::kOpenExrCube) return SampleOpenExrCube(map, m);
  if (map.layout == EnvironmentMapLayout::kOpenExrLatLong) return SampleOpenExrLatLong(map, m);
  if (map.layout == EnvironmentMapLayout::kEquirect) {
    const glm::dvec2 uv = shaders::EquirectUv(m);
    return Bilinear(map.rgb.data(), w, h, uv.x * static_cast<double>(w), uv.y * static_cast<double>(h), true);
  }
  // The face and (s, t) of sky_map.h's table, inverted: +X (1, -t, -s), -X (-1, -t, s), +Y (s, 1, t),
  // -Y (s, -1, -t), +Z (s, -t, 1), -Z (-s, -t, -1). Ties go to x, then y (as SelectCubeFace's order).
  const double ax = std::fabs(m.x), ay = std::fabs(m.y), az = std::fabs(m.z);
  int face = 0;
  double s = 0.0, t = 0.0;
  if (ax >= ay && ax >= az && ax > 0.0) {
    face = m.x > 0.0 ? 0 : 1;
    s = (m.x > 0.0 ? -m.z : m.z) / ax;
    t = -m.y / ax;
  } else if (ay >= az && ay > 0.0) {
    face = m.y > 0.0 ? 2 : 3;
    s = m.x / ay;
    t = (m.y > 0.0 ? m.z : -m.z) / ay;
  } else if (az > 0.0) {
    face = m.z > 0.0 ? 4 : 5;
    s = (m.z > 0.0 ? m.x : -m.x) / az;
    t = -m.y / az;
  }
  const double n = static_cast<double>(w);
  const float* rgb = map.rgb.data() + static_cast<size_t>(face) * static_cast<size_t>(w * w * 3);
  return Bilinear(rgb, w, w, (s + 1.0) * 0.5 * n, (t + 1.0) * 0.5 * n, false);
}

glm::dvec3 EnvironmentMapRadiance(const SceneEnvironment& env, const glm::dvec3& d) {
  if (!env.map) return glm::dvec3(0.0);
  // m = Ry(-a) d: Ry(a) maps (x, z) to (x cos a + z sin a, -x sin a + z cos a).
  const double c = shaders::CosD(env.map_rotation_rad), s = shaders::SinD(env.map_rotation_rad);
  const glm::dvec3 m(d.x * c - d.z * s, d.y, d.x * s + d.z * c);
  return SampleEnvironmentMap(*env.map, m) * static_cast<double>(env.radiance_scale);
}

}  // namespace xs::scenes
