// The Preetham daylight model: Preetham, Shirley & Smits, "A Practical Analytic Model for Daylight",
// SIGGRAPH 1999 [PSS99] (cited by Chen, "Lighting and Material of Halo 3", for the sky). Owns: the Perez
// distribution, its coefficients linear in turbidity T in the two published precisions, the zenith luminance
// and chromaticity, and the sky's colour for a view and sun direction as CIE xyY, XYZ and linear Rec.709 RGB,
// in the paper's unit kcd/m² plus the named scale to scene radiance. Does not own: the CIE clear sky
// (sky_cie_clear.h), the sun's disk (sun_disk.h), images (sky_map.h), the paper's spectral route
// (S0 + M1·S1 + M2·S2), aerial perspective, or the sun's position from date, time and place.
// Axes are glTF's (+Y up; scenes/scene.h); angles in radians. All arithmetic is double: the sky is baked
// offline, and docs/evidence/halo3.md §9 row 19's vectors are double computations.
#pragma once

#include <cstdint>
#include <numbers>

#include <glm/glm.hpp>

namespace xs::shaders {

// --- Units -----------------------------------------------------------------------------------------------

// Scene radiance is linear Rec.709 RGB whose luminance (0.2126 R + 0.7152 G + 0.0722 B) is in cd/m²: the unit
// that glTF's photometric lights imply (KHR_lights_punctual: directional lights in lux, point and spot lights
// in candela, so a white Lambertian surface under E lux has luminance E/π cd/m²). Exposure
// (docs/evidence/halo3.md §1.6) later maps it to display white = 1. The sky models speak kcd/m², hence this
// factor.
inline constexpr double kSceneRadiancePerKcdM2 = 1000.0;

// --- Coefficients ----------------------------------------------------------------------------------------

enum class PreethamPrecision : uint8_t {
  // The paper's appendix table: Perez coefficients to 4 decimals, with the paper's zenith-chromaticity
  // matrices (docs/evidence/halo3.md §5.1). Default: it is the published, citable source the Halo 3 talk
  // points to, and the one docs/evidence/halo3.md §9 row 19's test vectors are computed with.
  kPaper4Decimals,
  // Preetham's reference code as carried by Mitsuba 0.x `src/luminaires/sky.cpp` (constants only): Perez
  // coefficients to 5 decimals and a zenith-chromaticity copy differing in the 5th decimal of 8 entries
  // (x: 0.00165, −0.00374, 0.00208, −0.02902, 0.25885; y: 0.00316, 0.00515, 0.06669). For comparison with
  // renderers built on that code; sky values move by well under 1 % (sky_test measures it).
  kReferenceCode5Decimals,
};

// One Perez distribution's five coefficients (Perez, Seals & Michalsky 1993, as used in [PSS99]).
struct PerezCoefficients {
  double a = 0, b = 0, c = 0, d = 0, e = 0;
};

// The three distributions of [PSS99]: luminance Y and chromaticities x, y.
struct PreethamCoefficients {
  PerezCoefficients luminance, x, y;
};

// [PSS99] appendix: every coefficient is (slope · T + offset), T the turbidity.
PreethamCoefficients PreethamPerezCoefficients(
    double turbidity, PreethamPrecision precision = PreethamPrecision::kPaper4Decimals);

// --- The Perez function ----------------------------------------------------------------------------------

// F(θ, γ) = (1 + A·e^{B/cos θ}) · (1 + C·e^{D·γ} + E·cos²γ) [PSS99] (docs/evidence/halo3.md §5.1). θ is the
// view's zenith angle, γ the angle between view and sun. The pure form: no clamp, so θ must be below π/2.
double PerezF(const PerezCoefficients& k, double theta_rad, double gamma_rad);

// --- Zenith ----------------------------------------------------------------------------------------------

// CIE 1931 chromaticity (x, y) and luminance Y. For the sky models Y is in kcd/m².
struct Xyy {
  double x = 0, y = 0, luminance = 0;
};

// Y_z = (4.0453 T − 4.9710) · tan χ − 0.2155 T + 2.4192 in kcd/m², χ = (4/9 − T/120)(π − 2θ_s) [PSS99].
// The same in both precisions.
double PreethamZenithLuminanceKcdM2(double turbidity, double theta_sun_rad);

// x_z = [T², T, 1] · M_x · [θ_s³, θ_s², θ_s, 1]ᵀ, likewise y_z with M_y [PSS99]; matrices per `precision`.
double PreethamZenithChromaticityX(double turbidity, double theta_sun_rad,
                                   PreethamPrecision precision = PreethamPrecision::kPaper4Decimals);
double PreethamZenithChromaticityY(double turbidity, double theta_sun_rad,
                                   PreethamPrecision precision = PreethamPrecision::kPaper4Decimals);

Xyy PreethamZenith(double turbidity, double theta_sun_rad,
                   PreethamPrecision precision = PreethamPrecision::kPaper4Decimals);

// --- The sky from angles (pure form) ---------------------------------------------------------------------

// Each of Y, x, y is its zenith value times F(θ, γ) / F(0, θ_s) [PSS99]. No clamp and no geometric check:
// (θ, γ) need not be a direction that exists for this θ_s (§9 row 19 uses θ = 80°, γ = 10°, θ_s = 45°).
// At θ = 0, γ = θ_s it returns `zenith` exactly (numerator and denominator are the same computation).
Xyy PreethamSkyXyyFromAngles(const PreethamCoefficients& coefficients, const Xyy& zenith, double theta_rad,
                             double gamma_rad, double theta_sun_rad);

// --- The sky for directions ------------------------------------------------------------------------------

// View zenith angles are clamped to at most π/2 − 0.001 before F is evaluated, as the reference code does
// (docs/evidence/halo3.md §5.1): F has cos θ in a denominator, and for T below about 1.2 the luminance B is
// positive so e^{B/cos θ} grows without bound at the horizon. γ is taken from the unclamped directions. Below
// the horizon this extends the horizon's value downwards; sky_map.h puts ground there instead.
inline constexpr double kPreethamMaxViewZenithRad = std::numbers::pi / 2 - 0.001;

// The sun's zenith angle is clamped to [0, π/2]: the model was fitted for a sun above the horizon, and for
// θ_s > π/2 tan χ turns negative and so does Y_z. Turbidity must lie in [1, 30] (the reference port's range;
// the fit is best for 2…6), else the call aborts with a message.
struct PreethamSky {
  double turbidity = 3;
  glm::dvec3 sun_direction{0, 1, 0};  // unit, towards the sun
  double theta_sun_rad = 0;           // acos(sun_direction.y), clamped to [0, π/2]
  PreethamCoefficients coefficients;
  Xyy zenith;
};

// Aborts on a zero, infinite or NaN sun direction; normalises it otherwise.
PreethamSky MakePreethamSky(double turbidity, const glm::dvec3& sun_direction,
                            PreethamPrecision precision = PreethamPrecision::kPaper4Decimals);

// Zenith angle of a direction (y-up), and the angle between two directions, both by atan2 (accurate near
// 0 and π, unlike acos). Neither argument needs unit length; zero vectors give 0.
double ZenithAngleRad(const glm::dvec3& direction);
double AngleBetweenRad(const glm::dvec3& a, const glm::dvec3& b);

// The model's raw values: xyY and XYZ are not clamped (Y ≥ 0 for T in range; x, y are near 0.2…0.4).
Xyy PreethamSkyXyy(const PreethamSky& sky, const glm::dvec3& view_direction);
glm::dvec3 PreethamSkyXyzKcdM2(const PreethamSky& sky, const glm::dvec3& view_direction);

// Linear Rec.709 RGB in kcd/m², each channel clamped to ≥ 0: the model's colours near the horizon and for
// high T can leave the Rec.709 gamut, and the reference code clamps its spectrum the same way.
glm::dvec3 PreethamSkyRgbKcdM2(const PreethamSky& sky, const glm::dvec3& view_direction);

// --- Colour ----------------------------------------------------------------------------------------------

// X = x·Y/y, Z = (1 − x − y)·Y/y. y ≤ 0 (no valid chromaticity) gives (0, 0, 0).
glm::dvec3 XyyToXyz(const Xyy& xyy);

// XYZ → linear Rec.709 / sRGB primaries, D65 white (IEC 61966-2-1; the matrix as tabulated by B. Lindbloom,
// docs/evidence/halo3.md §5.1). Not clamped. D65 white of luminance Y maps to (Y, Y, Y) to about 1e−4.
glm::dvec3 XyzToLinearRec709(const glm::dvec3& xyz);

// Rec.709 luminance weights (the Y row of the inverse matrix, rounded as Rec. ITU-R BT.709 prints them).
inline double Rec709Luminance(const glm::dvec3& rgb) {
  return 0.2126 * rgb.x + 0.7152 * rgb.y + 0.0722 * rgb.z;
}

}  // namespace xs::shaders
