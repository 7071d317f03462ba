// Directional lights in order-2 SH: projecting one, and pulling the dominant one out of SH lighting — the
// talk's "Pull out dominant light. Store SH linear + dominant light." with c = Σλ_iY_i(d)/ΣY_i(d)²
// (Chen, "Lighting and Material of Halo 3", GDC 2008), after Sloan's "Stupid SH Tricks" [SSHT];
// docs/evidence/halo3.md §3.1–§3.3. Owns: directional-light projection (raw and D3DX-normalised), the
// dominant ("optimal linear") direction, the intensity estimates (least squares, cosine-weighted least
// squares, Halo's 0.7161972 scale), the subtraction of c·y(d), and the two evaluations built on it: the
// talk's residual + exact clamped cosine, and Halo's `ravi_order_2_with_dominant_light`.
// Does not own: light-map storage of the split (bake/, frame/), Halo's "anti-shadow" ambientness term and the
// Geomerics non-linear L1 fit (not implemented).
// Coefficients are CS-phase (sh_basis.h); templates on V take one channel or RGB.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>

#include "shaders_cpp/sh_basis.h"
#include "shaders_cpp/sh_irradiance.h"

namespace xs::shaders {

// --- Constants
// ------------------------------------------------------------------------------------------------
// Σ_i y_i(d)² for a unit d over the first 1, 4, 9 coefficients: (bands)²/(4π) by the addition theorem
// Σ_m y_lm(d)² = (2l+1)/(4π) (docs/evidence/halo3.md §3.2, §9 row 6). The quadratic one is 0.7161972.
inline constexpr double kShSumY2Band0 = 1.0 / (4.0 * std::numbers::pi);
inline constexpr double kShSumY2Linear = 1.0 / std::numbers::pi;
inline constexpr double kShSumY2Quadratic = 9.0 / (4.0 * std::numbers::pi);
// The same sums weighted by a_l² with a_l = Â_l/π = 1, 2/3, 1/4 (docs/evidence/halo3.md §3.2): 7/(12π) and
// 127/(192π).
inline constexpr double kShCosineSumY2Linear = 7.0 / (12.0 * std::numbers::pi);
inline constexpr double kShCosineSumY2Quadratic = 127.0 / (192.0 * std::numbers::pi);

// D3DX `SHEvalDirectionalLight` scales (docs/evidence/halo3.md §3.2, §9 row 4): a light of colour C projected
// as s·C·y(d) gives a white Lambertian surface facing it exit radiance E/π = C. 16π/17 for 9 coefficients
// (peak of the raw projection: Σ_l Â_l(2l+1)/(4π) = 17/16), 4π/3 for 4 (peak 3/4).
inline constexpr double kD3dxDirectionalScaleQuadratic = 16.0 * std::numbers::pi / 17.0;
inline constexpr double kD3dxDirectionalScaleLinear = 4.0 * std::numbers::pi / 3.0;

// Halo's printed constants ([H3SRC] lightmap_sampling.fx, spherical_harmonics.fx; docs/evidence/halo3.md
// §3.2, §3.3).
inline constexpr double kHaloDominantIntensityScale = 0.7161972;  // 2007 light maps: I = 0.7161972·Σ_{0..3}
inline constexpr double kHaloShK0 = 0.2820948;                    // K0 in the dominant-light subtraction
inline constexpr double kHaloShK1 = 0.4886025;                    // K1 in the dominant-light subtraction
inline constexpr double kHaloDominantCosineScale = 0.281;         // clamped-cosine add-back (exact: 1/π)

// --- Projecting a directional light
// ------------------------------------------------------------------------------------------------

// A delta light of intensity C from d: L(ω) = C·δ(ω, d), so L_i = C·y_i(d). Its irradiance is C·max(n·d, 0)
// before truncation.
template <typename T, ShValue<T> V>
Sh9<V> ShProjectDirectionalLight(const ShVec3T<T>& d, const V& colour) {
  const ShCoefficients9T<T> y = ShBasis9(d);
  Sh9<V> out{};
  for (std::size_t i = 0; i < 9; ++i) out[i] = y[i] * colour;
  return out;
}

// (16π/17)·C·y(d): the D3DX normalisation, peak exit radiance C.
template <typename T, ShValue<T> V>
Sh9<V> ShProjectDirectionalLightD3dx(const ShVec3T<T>& d, const V& colour) {
  return ShProjectDirectionalLight(d, T(kD3dxDirectionalScaleQuadratic) * colour);
}

// (4π/3)·C·y(d) over the first 4 coefficients: the D3DX normalisation for linear SH.
template <typename T, ShValue<T> V>
Sh4<V> ShProjectDirectionalLightD3dxLinear(const ShVec3T<T>& d, const V& colour) {
  const ShCoefficients4T<T> y = ShBasis4(d);
  const V scaled = T(kD3dxDirectionalScaleLinear) * colour;
  return {y[0] * scaled, y[1] * scaled, y[2] * scaled, y[3] * scaled};
}

// --- The dominant direction
// ------------------------------------------------------------------------------------------------

// The band-1 vector (−c3, −c1, c2): band 1 of the function is K1·(this · ω), so it points where band 1 is
// largest — Sloan's "optimal linear" direction, (L11, L1−1, L10) in RH terms (docs/evidence/halo3.md §3.1).
// Unnormalised.
template <typename T, std::size_t N>
ShVec3T<T> ShLinearBandVector(const std::array<T, N>& cs) {
  static_assert(N == 4 || N == 9);
  return ShVec3T<T>(-cs[3], -cs[1], cs[2]);
}

// The dominant light direction of RGB SH: the band-1 vectors of the channels summed with `weights`
// (Halo: Rec.709 luminance, the default; MJP's SHforHLSL: (1, 1, 1)), normalised. When that sum is the zero
// vector (no linear band, e.g. constant lighting) there is no dominant direction and the result is +z
// (our convention), for which the intensity estimates below still give the least-squares light.
template <typename T, std::size_t N>
ShVec3T<T> DominantLightDirection(const std::array<ShVec3T<T>, N>& cs,
                                  const ShVec3T<T>& weights = HaloLuminanceWeights<T>()) {
  static_assert(N == 4 || N == 9);
  const ShVec3T<T> v(-glm::dot(cs[3], weights), -glm::dot(cs[1], weights), glm::dot(cs[2], weights));
  const T length2 = glm::dot(v, v);
  if (!(length2 > T(0))) return ShVec3T<T>(T(0), T(0), T(1));
  return v / std::sqrt(length2);
}

// --- Intensity of the light along d (d unit)
// ------------------------------------------------------------------------------------------------

// Least squares over all 9 coefficients, the talk's formula: c = Σ λ_i y_i(d) / Σ y_i(d)², the denominator
// being 9/(4π) for unit d.
template <typename T, ShValue<T> V>
V DominantLightIntensityLeastSquares(const Sh9<V>& cs, const ShVec3T<T>& d) {
  return ShEvaluate(cs, d) * T(1.0 / kShSumY2Quadratic);
}
// The same over the linear SH (4 coefficients): denominator 1/π.
template <typename T, ShValue<T> V>
V DominantLightIntensityLeastSquares(const Sh4<V>& cs, const ShVec3T<T>& d) {
  return ShEvaluate(cs, d) * T(1.0 / kShSumY2Linear);
}

// Least squares after convolving both sides with the normalised cosine kernel a_l = 1, 2/3, 1/4, i.e. the
// light whose diffuse response best matches: c = Σ a_l² λ_i y_i(d) / Σ a_l² y_i(d)² (docs/evidence/halo3.md
// §3.2).
template <typename T, ShValue<T> V>
V DominantLightIntensityCosineWeighted(const Sh9<V>& cs, const ShVec3T<T>& d) {
  const ShCoefficients9T<T> y = ShBasis9(d);
  const T w1 = T(4.0 / 9.0), w2 = T(1.0 / 16.0);
  V sum = y[0] * cs[0];
  for (std::size_t i = 1; i < 4; ++i) sum += (w1 * y[i]) * cs[i];
  for (std::size_t i = 4; i < 9; ++i) sum += (w2 * y[i]) * cs[i];
  return sum * T(1.0 / kShCosineSumY2Quadratic);
}
template <typename T, ShValue<T> V>
V DominantLightIntensityCosineWeighted(const Sh4<V>& cs, const ShVec3T<T>& d) {
  const ShCoefficients4T<T> y = ShBasis4(d);
  const T w1 = T(4.0 / 9.0);
  const V sum = y[0] * cs[0] + (((w1 * y[1]) * cs[1] + (w1 * y[2]) * cs[2]) + (w1 * y[3]) * cs[3]);
  return sum * T(1.0 / kShCosineSumY2Linear);
}

// Halo's 2007 light-map rule: I = 0.7161972·Σ_{i=0..3} λ_i y_i(d). 0.7161972 = 9/(4π) is Σy² for 9
// coefficients and multiplies where least squares divides, so this is not a least-squares estimate;
// reproduce it only for Halo's behaviour (docs/evidence/halo3.md §3.2).
template <typename T, ShValue<T> V>
V HaloDominantLightIntensity(const Sh4<V>& cs, const ShVec3T<T>& d) {
  return ShEvaluate(cs, d) * T(kHaloDominantIntensityScale);
}

// --- Subtracting the light
// ------------------------------------------------------------------------------------------------

// λ − c·y(d), the talk's "sh[] − c * Y(d)".
template <typename T, ShValue<T> V, std::size_t N>
std::array<V, N> SubtractDirectionalLight(const std::array<V, N>& cs, const ShVec3T<T>& d,
                                          const V& intensity) {
  static_assert(N == 4 || N == 9);
  const ShCoefficients9T<T> y = ShBasis9(d);
  std::array<V, N> out = cs;
  for (std::size_t i = 0; i < N; ++i) out[i] -= y[i] * intensity;
  return out;
}

// The talk's optimisation: split SH lighting into a directional light (d, c) — d from the luminance band-1
// vector, c by least squares over 9 coefficients — and the residual λ − c·y(d).
template <typename T>
struct DominantLightSplitT {
  ShRgb9T<T> residual{};
  ShVec3T<T> direction{0, 0, 1};
  ShVec3T<T> intensity{0, 0, 0};
};
using DominantLightSplit = DominantLightSplitT<double>;

template <typename T>
DominantLightSplitT<T> SplitDominantLight(const ShRgb9T<T>& cs,
                                          const ShVec3T<T>& weights = HaloLuminanceWeights<T>());

// Its evaluation, white Lambertian exit radiance: the light's exact clamped cosine plus the residual's SH
// irradiance, [c·max(n·d, 0) + E_residual(n)]/π — the talk's "N·dot(L, N) + shirm(sh[] − c·Y(d), N)".
template <typename T>
ShVec3T<T> DominantLightSplitExitRadiance(const DominantLightSplitT<T>& split, const ShVec3T<T>& n) {
  const T cosine = std::max(glm::dot(n, split.direction), T(0));
  return LambertianExitRadiance(IrradianceZonal(split.residual, n) + cosine * split.intensity);
}

// Halo's `ravi_order_2_with_dominant_light` (docs/evidence/halo3.md §3.3), white Lambertian exit radiance
// from linear SH and a light (d, I): subtract the light with Halo's constants (L0 −= 0.2820948·I, band 1 −=
// 0.4886025·I·d with the CS signs), evaluate the remainder's l <= 1 irradiance divided by π, and add back
// max(n·d, 0)·I·0.281 (Halo's scale, where the exact one would be 1/π).
template <typename T, ShValue<T> V>
V HaloLinearShWithDominantLightExitRadiance(const Sh4<V>& cs, const ShVec3T<T>& d, const V& intensity,
                                            const ShVec3T<T>& n) {
  const V k1_intensity = T(kHaloShK1) * intensity;
  const Sh4<V> remainder = {cs[0] - T(kHaloShK0) * intensity, cs[1] + d.y * k1_intensity,
                            cs[2] - d.z * k1_intensity, cs[3] + d.x * k1_intensity};
  const T cosine = std::max(glm::dot(n, d), T(0));
  return LambertianExitRadiance(IrradianceLinearZonal(remainder, n)) +
         (cosine * T(kHaloDominantCosineScale)) * intensity;
}

}  // namespace xs::shaders
