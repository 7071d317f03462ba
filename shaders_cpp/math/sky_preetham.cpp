#include "shaders_cpp/math/sky_preetham.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include "shaders_cpp/math/transcendentals_f64.h"

namespace xs::shaders {
namespace {

[[noreturn]] void Fail(const char* what, double a, double b, double c) {
  std::fprintf(stderr, "xs::shaders sky_preetham: check failed: %s (%.17g, %.17g, %.17g)\n", what, a, b, c);
  std::abort();
}

// (slope, offset) pairs in the order A, B, C, D, E of one distribution.
struct LinearInT {
  double slope, offset;
};
using PerezTable = LinearInT[5];

// [PSS99] appendix, 4 decimals (docs/evidence/halo3.md §5.1 table).
constexpr PerezTable kPaperLuminance = {
    {0.1787, -1.4630}, {-0.3554, 0.4275}, {-0.0227, 5.3251}, {0.1206, -2.5771}, {-0.0670, 0.3703}};
constexpr PerezTable kPaperX = {
    {-0.0193, -0.2592}, {-0.0665, 0.0008}, {-0.0004, 0.2125}, {-0.0641, -0.8989}, {-0.0033, 0.0452}};
constexpr PerezTable kPaperY = {
    {-0.0167, -0.2608}, {-0.0950, 0.0092}, {-0.0079, 0.2102}, {-0.0441, -1.6537}, {-0.0109, 0.0529}};

// Preetham's reference code, 5 decimals (docs/evidence/halo3.md §5.1; Mitsuba 0.x src/luminaires/sky.cpp).
constexpr PerezTable kCodeLuminance = {
    {0.17872, -1.46303}, {-0.35540, 0.42749}, {-0.02266, 5.32505}, {0.12064, -2.57705}, {-0.06696, 0.37027}};
constexpr PerezTable kCodeX = {{-0.01925, -0.25922},
                               {-0.06651, 0.00081},
                               {-0.00041, 0.21247},
                               {-0.06409, -0.89887},
                               {-0.00325, 0.04517}};
constexpr PerezTable kCodeY = {{-0.01669, -0.26078},
                               {-0.09495, 0.00921},
                               {-0.00792, 0.21023},
                               {-0.04405, -1.65369},
                               {-0.01092, 0.05291}};

// Zenith chromaticity matrices: rows multiply T², T, 1; columns θ_s³, θ_s², θ_s, 1.
using ZenithMatrix = double[3][4];
constexpr ZenithMatrix kPaperMx = {{0.00166, -0.00375, 0.00209, 0},
                                   {-0.02903, 0.06377, -0.03202, 0.00394},
                                   {0.11693, -0.21196, 0.06052, 0.25886}};
constexpr ZenithMatrix kPaperMy = {{0.00275, -0.00610, 0.00317, 0},
                                   {-0.04214, 0.08970, -0.04153, 0.00516},
                                   {0.15346, -0.26756, 0.06670, 0.26688}};
constexpr ZenithMatrix kCodeMx = {{0.00165, -0.00374, 0.00208, 0},
                                  {-0.02902, 0.06377, -0.03202, 0.00394},
                                  {0.11693, -0.21196, 0.06052, 0.25885}};
constexpr ZenithMatrix kCodeMy = {{0.00275, -0.00610, 0.00316, 0},
                                  {-0.04214, 0.08970, -0.04153, 0.00515},
                                  {0.15346, -0.26756, 0.06669, 0.26688}};

PerezCoefficients Evaluate(const PerezTable& table, double t) {
  return {table[0].slope * t + table[0].offset, table[1].slope * t + table[1].offset,
          table[2].slope * t + table[2].offset, table[3].slope * t + table[3].offset,
          table[4].slope * t + table[4].offset};
}

double ZenithChromaticity(const ZenithMatrix& m, double t, double theta_s) {
  const double powers_t[3] = {t * t, t, 1.0};
  const double powers_theta[4] = {theta_s * theta_s * theta_s, theta_s * theta_s, theta_s, 1.0};
  double sum = 0.0;
  for (int row = 0; row < 3; ++row) {
    double inner = 0.0;
    for (int col = 0; col < 4; ++col) inner += m[row][col] * powers_theta[col];
    sum += powers_t[row] * inner;
  }
  return sum;
}

bool IsPaper(PreethamPrecision precision) { return precision == PreethamPrecision::kPaper4Decimals; }

}  // namespace

PreethamCoefficients PreethamPerezCoefficients(double turbidity, PreethamPrecision precision) {
  const bool paper = IsPaper(precision);
  return {Evaluate(paper ? kPaperLuminance : kCodeLuminance, turbidity),
          Evaluate(paper ? kPaperX : kCodeX, turbidity), Evaluate(paper ? kPaperY : kCodeY, turbidity)};
}

double PerezF(const PerezCoefficients& k, double theta_rad, double gamma_rad) {
  const double cos_gamma = CosD(gamma_rad);
  const double gradation = 1.0 + k.a * ExpD(k.b / CosD(theta_rad));
  const double indicatrix = 1.0 + k.c * ExpD(k.d * gamma_rad) + k.e * cos_gamma * cos_gamma;
  return gradation * indicatrix;
}

double PreethamZenithLuminanceKcdM2(double turbidity, double theta_sun_rad) {
  const double chi = (4.0 / 9.0 - turbidity / 120.0) * (std::numbers::pi - 2.0 * theta_sun_rad);
  return (4.0453 * turbidity - 4.9710) * TanD(chi) - 0.2155 * turbidity + 2.4192;
}

double PreethamZenithChromaticityX(double turbidity, double theta_sun_rad, PreethamPrecision precision) {
  return ZenithChromaticity(IsPaper(precision) ? kPaperMx : kCodeMx, turbidity, theta_sun_rad);
}

double PreethamZenithChromaticityY(double turbidity, double theta_sun_rad, PreethamPrecision precision) {
  return ZenithChromaticity(IsPaper(precision) ? kPaperMy : kCodeMy, turbidity, theta_sun_rad);
}

Xyy PreethamZenith(double turbidity, double theta_sun_rad, PreethamPrecision precision) {
  return {PreethamZenithChromaticityX(turbidity, theta_sun_rad, precision),
          PreethamZenithChromaticityY(turbidity, theta_sun_rad, precision),
          PreethamZenithLuminanceKcdM2(turbidity, theta_sun_rad)};
}

Xyy PreethamSkyXyyFromAngles(const PreethamCoefficients& coefficients, const Xyy& zenith, double theta_rad,
                             double gamma_rad, double theta_sun_rad) {
  const auto ratio = [&](const PerezCoefficients& k) {
    return PerezF(k, theta_rad, gamma_rad) / PerezF(k, 0.0, theta_sun_rad);
  };
  return {zenith.x * ratio(coefficients.x), zenith.y * ratio(coefficients.y),
          zenith.luminance * ratio(coefficients.luminance)};
}

PreethamSky MakePreethamSky(double turbidity, const glm::dvec3& sun_direction, PreethamPrecision precision) {
  if (!(turbidity >= 1.0 && turbidity <= 30.0)) Fail("turbidity in [1, 30]", turbidity, 1.0, 30.0);
  const double length = glm::length(sun_direction);
  if (!(length > 0.0) || !std::isfinite(length)) {
    Fail("sun direction is finite and non-zero", sun_direction.x, sun_direction.y, sun_direction.z);
  }
  PreethamSky sky;
  sky.turbidity = turbidity;
  sky.sun_direction = sun_direction / length;
  sky.theta_sun_rad = std::min(ZenithAngleRad(sky.sun_direction), std::numbers::pi / 2);
  sky.coefficients = PreethamPerezCoefficients(turbidity, precision);
  sky.zenith = PreethamZenith(turbidity, sky.theta_sun_rad, precision);
  return sky;
}

double ZenithAngleRad(const glm::dvec3& direction) {
  return Atan2D(HypotD(direction.x, direction.z), direction.y);
}

double AngleBetweenRad(const glm::dvec3& a, const glm::dvec3& b) {
  return Atan2D(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

Xyy PreethamSkyXyy(const PreethamSky& sky, const glm::dvec3& view_direction) {
  const double theta = std::min(ZenithAngleRad(view_direction), kPreethamMaxViewZenithRad);
  const double gamma = AngleBetweenRad(view_direction, sky.sun_direction);
  return PreethamSkyXyyFromAngles(sky.coefficients, sky.zenith, theta, gamma, sky.theta_sun_rad);
}

glm::dvec3 PreethamSkyXyzKcdM2(const PreethamSky& sky, const glm::dvec3& view_direction) {
  return XyyToXyz(PreethamSkyXyy(sky, view_direction));
}

glm::dvec3 PreethamSkyRgbKcdM2(const PreethamSky& sky, const glm::dvec3& view_direction) {
  const glm::dvec3 rgb = XyzToLinearRec709(PreethamSkyXyzKcdM2(sky, view_direction));
  return glm::max(rgb, glm::dvec3(0.0));
}

glm::dvec3 XyyToXyz(const Xyy& xyy) {
  if (!(xyy.y > 0.0)) return glm::dvec3(0.0);
  const double scale = xyy.luminance / xyy.y;
  return {xyy.x * scale, xyy.luminance, (1.0 - xyy.x - xyy.y) * scale};
}

glm::dvec3 XyzToLinearRec709(const glm::dvec3& xyz) {
  return {3.2404542 * xyz.x - 1.5371385 * xyz.y - 0.4985314 * xyz.z,
          -0.9692660 * xyz.x + 1.8760108 * xyz.y + 0.0415560 * xyz.z,
          0.0556434 * xyz.x - 0.2040259 * xyz.y + 1.0572252 * xyz.z};
}

}  // namespace xs::shaders
