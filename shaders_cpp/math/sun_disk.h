// The sun's disk as a uniform spherical cap of given angular radius and luminance, to be added on top of a
// sky model (the sky models describe the sky without the disk). Owns: the disk's parameters and their
// documented defaults, its solid angle, the luminance ↔ normal-illuminance relation and the radiance for a
// direction. Does not own: how a disk smaller than a pixel is spread over pixels (sky_map.h integrates it),
// limb darkening, atmospheric reddening of the disk (the tint is a parameter), or the sun's position.
#pragma once

#include <cmath>
#include <numbers>

#include <glm/glm.hpp>

#include "shaders_cpp/math/sky_preetham.h"
#include "shaders_cpp/math/transcendentals_f64.h"

namespace xs::shaders {

// 16′ = 0.2667°: half the Sun's mean apparent diameter of about 32′ seen from 1 AU (31.6′…32.7′ over the
// year). The Sun's tabulated semi-diameter at 1 AU is 959.63″ = 0.26656°, which rounds the same.
inline constexpr double kSunMeanAngularRadiusDeg = 0.2667;
inline constexpr double kSunMeanAngularRadiusRad = kSunMeanAngularRadiusDeg * std::numbers::pi / 180.0;

// 1.6 × 10⁹ cd/m² = 1.6 × 10⁶ kcd/m²: "solar disk at noon" as commonly tabulated (Wikipedia, "Orders of
// magnitude (luminance)", after Mischler's lighting-design glossary). A default, not a model: the real value
// depends on air mass and turbidity. Cross-check: with the default radius it gives a normal illuminance of
// 1.6e9 · 6.81e−5 sr ≈ 109 klx, the "bright sunlight" of the same tables.
inline constexpr double kSunNoonLuminanceKcdM2 = 1.6e6;

struct SunDisk {
  double angular_radius_rad = kSunMeanAngularRadiusRad;
  double luminance_kcd_m2 = kSunNoonLuminanceKcdM2;
  // Linear Rec.709 colour of unit luminance (0.2126 R + 0.7152 G + 0.0722 B = 1), so the disk's luminance is
  // exactly luminance_kcd_m2. Default white (D65); a reddened sun is the caller's choice.
  glm::dvec3 rgb_tint{1.0, 1.0, 1.0};
};

// Solid angle of a cap of angular radius r: 2π(1 − cos r), written as 4π·sin²(r/2) to avoid the cancellation
// of 1 − cos r for small r (6.8069e−5 sr for the default radius).
inline double SunDiskSolidAngleSr(double angular_radius_rad) {
  const double s = SinD(0.5 * angular_radius_rad);
  return 4.0 * std::numbers::pi * s * s;
}

// A uniform disk of luminance L gives the normal illuminance E = L · Ω (small-cap limit of ∫L·cos). The
// inverse, L = E/Ω, sets the disk from a measured direct-normal illuminance (same units either way: lux with
// cd/m², klx with kcd/m²).
inline double SunDiskLuminanceForNormalIlluminance(double normal_illuminance, double angular_radius_rad) {
  return normal_illuminance / SunDiskSolidAngleSr(angular_radius_rad);
}

// True when the angle between view and sun is at most the disk's radius. Directions need not be unit length.
inline bool SunDiskContains(const SunDisk& disk, const glm::dvec3& view_direction,
                            const glm::dvec3& sun_direction) {
  return AngleBetweenRad(view_direction, sun_direction) <= disk.angular_radius_rad;
}

// The disk's linear Rec.709 radiance in kcd/m² along a view direction: luminance × tint inside, 0 outside
// (a hard edge; sky_map.h area-integrates it per pixel).
inline glm::dvec3 SunDiskRgbKcdM2(const SunDisk& disk, const glm::dvec3& view_direction,
                                  const glm::dvec3& sun_direction) {
  return SunDiskContains(disk, view_direction, sun_direction) ? disk.luminance_kcd_m2 * disk.rgb_tint
                                                              : glm::dvec3(0.0);
}

}  // namespace xs::shaders
