// The CIE clear sky: the relative luminance L/L_z of a cloudless sky (Kittler's formula as standardised by
// the CIE in 1973; CIE S 011/E:2003 sky type 12 in its general form), docs/evidence/halo3.md §5.2. Owns: the
// gradation and indicatrix functions, their ratio and the luminance for a given zenith luminance, for angles
// and for directions (glTF axes, +Y up). Does not own: a zenith-luminance model (the caller passes L_z;
// sky_map.h defaults it to Preetham's Y_z), colour (the CIE sky is a luminance distribution only; sky_map.h
// renders it as D65 grey), or the sun's disk (sun_disk.h).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>

#include <glm/glm.hpp>

#include "shaders_cpp/math/sky_preetham.h"
#include "shaders_cpp/math/transcendentals_f64.h"

namespace xs::shaders {

// Which constant the indicatrix starts with. General CIE form: f(χ) = 1 + c·(e^{dχ} − e^{dπ/2}) + e·cos²χ
// with c = 10, d = −3, e = 0.45, whose constant term 1 − 10·e^{−3π/2} = 0.910167…; the 1973 formula prints it
// as 0.91. docs/evidence/halo3.md §9 row 20 (0.518854) uses 0.91.
enum class CieClearSkyForm : uint8_t {
  kCie1973,       // 0.91 + 10·e^{−3χ} + 0.45·cos²χ (default)
  kCieS011Type12  // 1 + 10·(e^{−3χ} − e^{−3π/2}) + 0.45·cos²χ
};

// Scattering indicatrix f(χ), χ the angle to the sun (or the sun's zenith angle, for the denominator).
inline double CieClearSkyIndicatrix(double chi_rad, CieClearSkyForm form = CieClearSkyForm::kCie1973) {
  const double cos_chi = CosD(chi_rad);
  const double constant =
      form == CieClearSkyForm::kCie1973 ? 0.91 : 1.0 - 10.0 * ExpD(-1.5 * std::numbers::pi);
  return constant + 10.0 * ExpD(-3.0 * chi_rad) + 0.45 * cos_chi * cos_chi;
}

// Gradation φ(θ) = 1 − e^{−0.32/cos θ} (general form 1 + a·e^{b/cos θ}, a = −1, b = −0.32). At and below the
// horizon (cos θ ≤ 0) it returns 1, its limit as θ → π/2 from above the horizon, so no θ clamp is needed.
inline double CieClearSkyGradation(double theta_rad) {
  const double cos_theta = CosD(theta_rad);
  return cos_theta > 0.0 ? 1.0 - ExpD(-0.32 / cos_theta) : 1.0;
}

// L(θ, γ)/L_z = f(γ)·φ(θ) / (f(θ_s)·φ(0)): θ the view's zenith angle, γ the view–sun angle, θ_s the sun's
// zenith angle. The pure form: angles need not belong to one real direction. θ = 0, γ = θ_s gives exactly 1.
inline double CieClearSkyRatio(double theta_rad, double gamma_rad, double theta_sun_rad,
                               CieClearSkyForm form = CieClearSkyForm::kCie1973) {
  return CieClearSkyIndicatrix(gamma_rad, form) * CieClearSkyGradation(theta_rad) /
         (CieClearSkyIndicatrix(theta_sun_rad, form) * CieClearSkyGradation(0.0));
}

// L = L_z · ratio, in whatever unit L_z is given (sky_map.h uses kcd/m², like Preetham).
inline double CieClearSkyLuminance(double zenith_luminance, double theta_rad, double gamma_rad,
                                   double theta_sun_rad, CieClearSkyForm form = CieClearSkyForm::kCie1973) {
  return zenith_luminance * CieClearSkyRatio(theta_rad, gamma_rad, theta_sun_rad, form);
}

// For directions (need not be unit length). The sun's zenith angle is clamped to [0, π/2], as for Preetham:
// the formula describes a sky lit by a sun above the horizon.
inline double CieClearSkyLuminance(double zenith_luminance, const glm::dvec3& view_direction,
                                   const glm::dvec3& sun_direction,
                                   CieClearSkyForm form = CieClearSkyForm::kCie1973) {
  const double theta_sun = std::min(ZenithAngleRad(sun_direction), std::numbers::pi / 2);
  return CieClearSkyLuminance(zenith_luminance, ZenithAngleRad(view_direction),
                              AngleBetweenRad(view_direction, sun_direction), theta_sun, form);
}

}  // namespace xs::shaders
