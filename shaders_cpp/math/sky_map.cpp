#include "shaders_cpp/math/sky_map.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include "shaders_cpp/math/transcendentals_f64.h"

namespace xs::shaders {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr uint32_t kMaxSidePx = 16384;

[[noreturn]] void Fail(const char* what, double a, double b) {
  std::fprintf(stderr, "xs::shaders sky_map: check failed: %s (%.17g, %.17g)\n", what, a, b);
  std::abort();
}

void CheckSize(uint32_t width_px, uint32_t height_px) {
  if (width_px < 1 || height_px < 1 || width_px > kMaxSidePx || height_px > kMaxSidePx) {
    Fail("image sides in [1, 16384]", width_px, height_px);
  }
}

glm::dvec3 CheckedUnit(const glm::dvec3& direction) {
  const double length = glm::length(direction);
  if (!(length > 0.0) || !std::isfinite(length))
    Fail("direction is finite and non-zero", direction.x, direction.y);
  return direction / length;
}

void CheckDisk(const SunDisk& disk, double scale) {
  if (!(disk.angular_radius_rad > 0.0 && disk.angular_radius_rad < kPi / 2)) {
    Fail("sun disk radius in (0, pi/2)", disk.angular_radius_rad, kPi / 2);
  }
  if (!(scale >= 0.0) || !std::isfinite(scale)) Fail("radiance scale finite and >= 0", scale, 0.0);
}

// Unnormalised point on the cube for face coordinates (s, t) ∈ [−1, 1]² (the table in sky_map.h).
glm::dvec3 CubePoint(raster::CubeFace face, double s, double t) {
  switch (face) {
    case raster::CubeFace::kPositiveX:
      return {1.0, -t, -s};
    case raster::CubeFace::kNegativeX:
      return {-1.0, -t, s};
    case raster::CubeFace::kPositiveY:
      return {s, 1.0, t};
    case raster::CubeFace::kNegativeY:
      return {s, -1.0, -t};
    case raster::CubeFace::kPositiveZ:
      return {s, -t, 1.0};
    case raster::CubeFace::kNegativeZ:
      return {-s, -t, -1.0};
  }
  return {0.0, 0.0, 0.0};
}

// A rectangle in a layout's parameters: (λ, φ) for the equirect image, (s, t) for a cube face.
struct ParamRect {
  double a0, a1, b0, b1;
};

// Equirect cells in (λ, φ). Bound on the angle from the centre to any point: walk the meridian (≤ Δφ/2), then
// the parallel, whose arc (≤ Δλ/2 · cos φ) is at least the great-circle distance.
struct EquirectParams {
  glm::dvec3 Direction(double lon, double lat) const {
    return {SinD(lon) * CosD(lat), SinD(lat), CosD(lon) * CosD(lat)};
  }
  double SolidAngle(const ParamRect& r) const {  // Δλ · (sin φ1 − sin φ0), cancellation-free
    return (r.a1 - r.a0) * 2.0 * CosD(0.5 * (r.b0 + r.b1)) * SinD(0.5 * (r.b1 - r.b0));
  }
  // Angular extents along λ (at the widest latitude) and along φ.
  glm::dvec2 Extents(const ParamRect& r) const {
    const double widest_cos = r.b0 <= 0.0 && r.b1 >= 0.0 ? 1.0 : std::max(CosD(r.b0), CosD(r.b1));
    return {(r.a1 - r.a0) * widest_cos, r.b1 - r.b0};
  }
  double RadiusBound(const ParamRect& r) const {
    const glm::dvec2 e = Extents(r);
    return 0.5 * (e.x + e.y);
  }
};

// Cube texels in (s, t). The gnomonic projection onto a face only stretches, so the angle from the centre to
// any point is at most the planar half-diagonal.
struct CubeParams {
  raster::CubeFace face;
  glm::dvec3 Direction(double s, double t) const { return glm::normalize(CubePoint(face, s, t)); }
  double SolidAngle(const ParamRect& r) const {
    const auto area = [](double s, double t) { return Atan2D(s * t, std::sqrt(s * s + t * t + 1.0)); };
    return area(r.a0, r.b0) - area(r.a0, r.b1) - area(r.a1, r.b0) + area(r.a1, r.b1);
  }
  glm::dvec2 Extents(const ParamRect& r) const { return {r.a1 - r.a0, r.b1 - r.b0}; }  // planar, ≥ angular
  double RadiusBound(const ParamRect& r) const { return 0.5 * HypotD(r.a1 - r.a0, r.b1 - r.b0); }
};

// Solid angle of the disk (centre `sun`, radius r) within `rect`, above the horizon: a quadtree. A node whose
// bound puts it wholly inside the disk and wholly above the horizon counts its exact solid angle, one wholly
// outside either counts 0; others split (in four, or in two across the long side of a sliver) until their
// bound is at most r/256, where the leaf counts its solid angle times a linear edge ramp of the leaf's width
// at its centre (and 0 if the centre is below). Halving r/256 → r/64 would raise the error to ~1e−3.
template <class Params>
double DiskSolidAngleIn(const Params& params, const ParamRect& rect, const glm::dvec3& sun, double radius_rad,
                        int depth) {
  const double a = 0.5 * (rect.a0 + rect.a1), b = 0.5 * (rect.b0 + rect.b1);
  const glm::dvec3 centre = params.Direction(a, b);
  const double distance = AngleBetweenRad(centre, sun), reach = params.RadiusBound(rect);
  if (distance - reach >= radius_rad) return 0.0;
  // y of the unnormalised point is monotonic (equirect) or affine (cube) in the parameters: corners decide.
  const double corner_y[4] = {params.Direction(rect.a0, rect.b0).y, params.Direction(rect.a0, rect.b1).y,
                              params.Direction(rect.a1, rect.b0).y, params.Direction(rect.a1, rect.b1).y};
  const double lowest = std::min(std::min(corner_y[0], corner_y[1]), std::min(corner_y[2], corner_y[3]));
  const double highest = std::max(std::max(corner_y[0], corner_y[1]), std::max(corner_y[2], corner_y[3]));
  if (highest < 0.0) return 0.0;
  if (distance + reach <= radius_rad && lowest >= 0.0) return params.SolidAngle(rect);
  if (reach <= radius_rad / 256.0 || depth >= 48) {
    if (centre.y < 0.0) return 0.0;
    const double omega = params.SolidAngle(rect);
    return omega * std::clamp(0.5 + (radius_rad - distance) / std::sqrt(omega), 0.0, 1.0);
  }
  // Split the long side only while the node is more than twice as long one way, so leaves stay near square
  // (equirect cells near the poles are slivers) and the ramp's width fits them.
  const glm::dvec2 extents = params.Extents(rect);
  if (extents.x > 2.0 * extents.y) {
    return DiskSolidAngleIn(params, ParamRect{rect.a0, a, rect.b0, rect.b1}, sun, radius_rad, depth + 1) +
           DiskSolidAngleIn(params, ParamRect{a, rect.a1, rect.b0, rect.b1}, sun, radius_rad, depth + 1);
  }
  if (extents.y > 2.0 * extents.x) {
    return DiskSolidAngleIn(params, ParamRect{rect.a0, rect.a1, rect.b0, b}, sun, radius_rad, depth + 1) +
           DiskSolidAngleIn(params, ParamRect{rect.a0, rect.a1, b, rect.b1}, sun, radius_rad, depth + 1);
  }
  double sum = 0.0;
  for (const ParamRect& child : {ParamRect{rect.a0, a, rect.b0, b}, ParamRect{a, rect.a1, rect.b0, b},
                                 ParamRect{rect.a0, a, b, rect.b1}, ParamRect{a, rect.a1, b, rect.b1}}) {
    sum += DiskSolidAngleIn(params, child, sun, radius_rad, depth + 1);
  }
  return sum;
}

void AddToPixel(float* pixel, const glm::dvec3& rgb) {
  for (int c = 0; c < 3; ++c) pixel[c] = static_cast<float>(static_cast<double>(pixel[c]) + rgb[c]);
}

}  // namespace

// --- Layouts ---------------------------------------------------------------------------------------------

glm::dvec3 EquirectDirection(double u, double v) {
  const double lon = kPi * (1.0 - 2.0 * u), lat = kPi * (0.5 - v);
  const double cos_lat = CosD(lat);
  return {SinD(lon) * cos_lat, SinD(lat), CosD(lon) * cos_lat};
}

glm::dvec2 EquirectUv(const glm::dvec3& direction) {
  const bool on_axis = direction.x == 0.0 && direction.z == 0.0;
  const double lon = on_axis ? 0.0 : Atan2D(direction.x, direction.z);
  const double lat = Atan2D(direction.y, HypotD(direction.x, direction.z));
  return {0.5 - lon / (2.0 * kPi), 0.5 - lat / kPi};
}

glm::dvec3 EquirectPixelDirection(uint32_t x, uint32_t y, uint32_t width_px, uint32_t height_px) {
  return EquirectDirection((x + 0.5) / width_px, (y + 0.5) / height_px);
}

glm::uvec2 EquirectPixelOf(const glm::dvec3& direction, uint32_t width_px, uint32_t height_px) {
  const glm::dvec2 uv = EquirectUv(direction);
  const auto cell = [](double t, uint32_t size) {
    const double index = std::floor(t * size);
    return index >= 0.0 ? static_cast<uint32_t>(std::min(index, size - 1.0)) : 0u;  // NaN -> 0
  };
  return {cell(uv.x, width_px), cell(uv.y, height_px)};
}

double EquirectPixelSolidAngleSr(uint32_t y, uint32_t width_px, uint32_t height_px) {
  // cos a − cos b = 2 · sin((a + b)/2) · sin((b − a)/2), free of cancellation near the poles.
  const double a = kPi * y / height_px, b = kPi * (y + 1.0) / height_px;
  return 2.0 * kPi / width_px * 2.0 * SinD(0.5 * (a + b)) * SinD(0.5 * (b - a));
}

glm::dvec3 CubeFaceDirection(raster::CubeFace face, double u, double v) {
  return glm::normalize(CubePoint(face, 2.0 * u - 1.0, 2.0 * v - 1.0));
}

glm::dvec3 CubePixelDirection(raster::CubeFace face, uint32_t x, uint32_t y, uint32_t face_size_px) {
  return glm::normalize(
      CubePoint(face, (2.0 * x + 1.0) / face_size_px - 1.0, (2.0 * y + 1.0) / face_size_px - 1.0));
}

double CubePixelSolidAngleSr(uint32_t x, uint32_t y, uint32_t face_size_px) {
  const auto area = [](double s, double t) { return Atan2D(s * t, std::sqrt(s * s + t * t + 1.0)); };
  const double s0 = 2.0 * x / face_size_px - 1.0, s1 = 2.0 * (x + 1.0) / face_size_px - 1.0;
  const double t0 = 2.0 * y / face_size_px - 1.0, t1 = 2.0 * (y + 1.0) / face_size_px - 1.0;
  return area(s0, t0) - area(s0, t1) - area(s1, t0) + area(s1, t1);
}

// --- The sky ---------------------------------------------------------------------------------------------

SkyEvaluator::SkyEvaluator(const SkyMapParams& params) : params_(params) {
  params_.sun_direction = CheckedUnit(params.sun_direction);
  const double scale = params.scene_radiance_per_kcd_m2;
  if (!(scale >= 0.0) || !std::isfinite(scale)) Fail("radiance scale finite and >= 0", scale, 0.0);
  preetham_ = MakePreethamSky(params.turbidity, params_.sun_direction, params.preetham_precision);
  cie_zenith_kcd_m2_ = params.cie_zenith_luminance_kcd_m2.value_or(preetham_.zenith.luminance);
}

glm::dvec3 SkyEvaluator::RadianceRgb(const glm::dvec3& direction) const {
  glm::dvec3 rgb_kcd_m2;
  if (direction.y < 0.0) {
    rgb_kcd_m2 = params_.ground_rgb_kcd_m2;
  } else if (params_.model == SkyModel::kPreetham) {
    rgb_kcd_m2 = PreethamSkyRgbKcdM2(preetham_, direction);
  } else {
    const double l =
        CieClearSkyLuminance(cie_zenith_kcd_m2_, direction, params_.sun_direction, params_.cie_form);
    rgb_kcd_m2 = glm::dvec3(std::max(l, 0.0));
  }
  return rgb_kcd_m2 * params_.scene_radiance_per_kcd_m2;
}

SkyImageRgb32f RenderSkyEquirect(const SkyMapParams& params, uint32_t width_px, uint32_t height_px) {
  CheckSize(width_px, height_px);
  const SkyEvaluator sky(params);
  SkyImageRgb32f image{width_px, height_px,
                       std::vector<float>(static_cast<size_t>(width_px) * height_px * 3)};
  for (uint32_t y = 0; y < height_px; ++y) {
    for (uint32_t x = 0; x < width_px; ++x) {
      const glm::dvec3 rgb = sky.RadianceRgb(EquirectPixelDirection(x, y, width_px, height_px));
      float* pixel = &image.rgb[(static_cast<size_t>(y) * width_px + x) * 3];
      for (int c = 0; c < 3; ++c) pixel[c] = static_cast<float>(rgb[c]);
    }
  }
  if (params.sun_disk) {
    AddSunDiskEquirect(image, sky.Params().sun_direction, *params.sun_disk, params.scene_radiance_per_kcd_m2);
  }
  return image;
}

SkyCubeRgb32f RenderSkyCube(const SkyMapParams& params, uint32_t face_size_px) {
  CheckSize(face_size_px, face_size_px);
  const SkyEvaluator sky(params);
  SkyCubeRgb32f cube{face_size_px, std::vector<float>(static_cast<size_t>(face_size_px) * face_size_px * 18)};
  for (uint32_t f = 0; f < 6; ++f) {
    const auto face = static_cast<raster::CubeFace>(f);
    for (uint32_t y = 0; y < face_size_px; ++y) {
      for (uint32_t x = 0; x < face_size_px; ++x) {
        const glm::dvec3 rgb = sky.RadianceRgb(CubePixelDirection(face, x, y, face_size_px));
        float* pixel = &cube.rgb[cube.FaceOffset(f) + (static_cast<size_t>(y) * face_size_px + x) * 3];
        for (int c = 0; c < 3; ++c) pixel[c] = static_cast<float>(rgb[c]);
      }
    }
  }
  if (params.sun_disk) {
    AddSunDiskCube(cube, sky.Params().sun_direction, *params.sun_disk, params.scene_radiance_per_kcd_m2);
  }
  return cube;
}

// --- The sun's disk --------------------------------------------------------------------------------------

void AddSunDiskEquirect(SkyImageRgb32f& image, const glm::dvec3& sun_direction, const SunDisk& disk,
                        double scene_radiance_per_kcd_m2) {
  CheckSize(image.width_px, image.height_px);
  if (image.rgb.size() != static_cast<size_t>(image.width_px) * image.height_px * 3) {
    Fail("rgb holds width * height * 3 floats", static_cast<double>(image.rgb.size()), image.width_px);
  }
  CheckDisk(disk, scene_radiance_per_kcd_m2);
  const glm::dvec3 sun = CheckedUnit(sun_direction);
  const double r = disk.angular_radius_rad;
  const uint32_t w = image.width_px, h = image.height_px;
  const glm::dvec3 radiance = disk.luminance_kcd_m2 * disk.rgb_tint * scene_radiance_per_kcd_m2;

  // Rows: the cap spans latitudes [φ_s − r, φ_s + r] exactly; one row of margin each way for rounding.
  const double lat_sun = kPi / 2 - ZenithAngleRad(sun);
  const double v_top = 0.5 - std::min(lat_sun + r, kPi / 2) / kPi;
  const double v_bottom = 0.5 - std::max(lat_sun - r, -kPi / 2) / kPi;
  const auto row = [h](double v) { return std::clamp(std::floor(v * h), 0.0, h - 1.0); };
  const uint32_t y_first = static_cast<uint32_t>(std::max(row(v_top) - 1.0, 0.0));
  const uint32_t y_last = static_cast<uint32_t>(std::min(row(v_bottom) + 1.0, h - 1.0));

  // Columns: a cap not containing a pole spans longitudes λ_s ± asin(sin r / cos φ_s); else all of them.
  bool all_columns = lat_sun + r >= kPi / 2 || lat_sun - r <= -kPi / 2;
  int64_t x_first = 0, x_last = static_cast<int64_t>(w) - 1;
  if (!all_columns) {
    const double half_width = AsinD(std::min(1.0, SinD(r) / CosD(lat_sun)));
    const double u_centre = EquirectUv(sun).x, du = half_width / (2.0 * kPi);
    x_first = static_cast<int64_t>(std::floor((u_centre - du) * w)) - 1;
    x_last = static_cast<int64_t>(std::floor((u_centre + du) * w)) + 1;
    if (x_last - x_first + 1 >= static_cast<int64_t>(w)) all_columns = true;
  }
  if (all_columns) x_first = 0, x_last = static_cast<int64_t>(w) - 1;

  for (uint32_t y = y_first; y <= y_last; ++y) {
    for (int64_t column = x_first; column <= x_last; ++column) {
      const auto x = static_cast<uint32_t>(((column % w) + w) % w);
      const ParamRect cell{kPi * (1.0 - 2.0 * (x + 1.0) / w), kPi * (1.0 - 2.0 * x / w),
                           kPi * (0.5 - (y + 1.0) / h), kPi * (0.5 - static_cast<double>(y) / h)};
      const double fraction =
          DiskSolidAngleIn(EquirectParams{}, cell, sun, r, 0) / EquirectPixelSolidAngleSr(y, w, h);
      if (fraction > 0.0) AddToPixel(&image.rgb[(static_cast<size_t>(y) * w + x) * 3], radiance * fraction);
    }
  }
}

void AddSunDiskCube(SkyCubeRgb32f& cube, const glm::dvec3& sun_direction, const SunDisk& disk,
                    double scene_radiance_per_kcd_m2) {
  const uint32_t n = cube.face_size_px;
  CheckSize(n, n);
  if (cube.rgb.size() != static_cast<size_t>(n) * n * 18) {
    Fail("rgb holds 6 * face_size_px^2 * 3 floats", static_cast<double>(cube.rgb.size()), n);
  }
  CheckDisk(disk, scene_radiance_per_kcd_m2);
  const glm::dvec3 sun = CheckedUnit(sun_direction);
  const double r = disk.angular_radius_rad;
  const glm::dvec3 radiance = disk.luminance_kcd_m2 * disk.rgb_tint * scene_radiance_per_kcd_m2;
  // Angular distance from a texel centre to any point of the texel is at most its planar half-diagonal √2/N
  // (the gnomonic projection onto a face only stretches); 1e-9 of margin for rounding.
  const double reach_rad = r + std::sqrt(2.0) / n + 1e-9;
  for (uint32_t f = 0; f < 6; ++f) {
    const auto face = static_cast<raster::CubeFace>(f);
    for (uint32_t y = 0; y < n; ++y) {
      for (uint32_t x = 0; x < n; ++x) {
        if (AngleBetweenRad(CubePixelDirection(face, x, y, n), sun) > reach_rad) continue;
        const ParamRect texel{2.0 * x / n - 1.0, 2.0 * (x + 1.0) / n - 1.0, 2.0 * y / n - 1.0,
                              2.0 * (y + 1.0) / n - 1.0};
        const double fraction =
            DiskSolidAngleIn(CubeParams{face}, texel, sun, r, 0) / CubePixelSolidAngleSr(x, y, n);
        if (fraction > 0.0) {
          AddToPixel(&cube.rgb[cube.FaceOffset(f) + (static_cast<size_t>(y) * n + x) * 3],
                     radiance * fraction);
        }
      }
    }
  }
}

}  // namespace xs::shaders
