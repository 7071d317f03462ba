// Irradiance from order-2 SH lighting: Ramamoorthi & Hanrahan, "An Efficient Representation for Irradiance
// Environment Maps", SIGGRAPH 2001 [RH01] (the talk's "SH Irradiance Env Map, E(n) = nᵀMn").
// Owns: the clamped-cosine zonal factors Â_l, RH01's c1..c5, E(n) in three equal forms — the RH matrix
// ñᵀMñ, the RH polynomial Halo's `ravi_order_3` evaluates, and the zonal sum Σ Â_l L_i y_i(n) — plus the
// linear (l <= 1) truncation, Halo's local-frame shortcut and the Lambertian exit radiance E/π.
// Does not own: the basis (sh_basis.h), rotation into a local frame (sh_rotation.h), directional-light
// splitting (sh_dominant_light.h).
// The matrix and polynomial forms take RH-convention coefficients (ShRhFromCs); everything else takes the
// CS coefficients of sh_basis.h. Normals are unit vectors.
#pragma once

#include <numbers>

#include "shaders_cpp/sh_basis.h"

namespace xs::shaders {

// --- Constants
// ------------------------------------------------------------------------------------------------
// Â_l = 2π ∫₀¹ P_l(μ) μ dμ, the SH coefficients of the clamped cosine max(μ, 0) up to the factor
// sqrt(4π/(2l+1)) (RH01 eq. 8; docs/evidence/halo3.md §2.2). Â_3 = 0 and Â_4 = −π/24 are beyond order 2.
inline constexpr double kShCosineA0 = std::numbers::pi;              // π
inline constexpr double kShCosineA1 = 2.0 * std::numbers::pi / 3.0;  // 2π/3
inline constexpr double kShCosineA2 = std::numbers::pi / 4.0;        // π/4
constexpr double ShCosineLobe(int band) {
  return band == 0 ? kShCosineA0 : (band == 1 ? kShCosineA1 : kShCosineA2);
}

// RH01's c1..c5 with the basis constants folded in (docs/evidence/halo3.md §2.2, §9 row 1), rebuilt here as
// the exact products. RH01 prints 0.429043, 0.511664, 0.743125, 0.886227, 0.247708; the products are
// 0.4290428, 0.5116634, 0.7431239, 0.8862269, 0.2477080, so the printed c2 and c3 are 6.5e−7 and 1.1e−6 high
// (1.3e−6 and 1.5e−6 relative) — more than the rounding of their last digit. We use the products (tests pin
// both).
inline constexpr double kRhC1 = kShCosineA2 * kShK22;        // Â2·K22 = Â2·K2/2
inline constexpr double kRhC2 = kShCosineA1 * kShK1 / 2.0;   // Â1·K1/2
inline constexpr double kRhC3 = 3.0 * kShCosineA2 * kShK20;  // 3·Â2·K20
inline constexpr double kRhC4 = kShCosineA0 * kShK0;         // Â0·K0 = √π/2
inline constexpr double kRhC5 = kShCosineA2 * kShK20;        // Â2·K20

// Halo's local-frame constants (z = N, so only the zonal terms survive), as printed in [H3SRC]
// cook_torrance.fx / sh_glossy.fx (docs/evidence/halo3.md §2.2, §9 row 7): √π/2 = Â0K0, √(π/3) = Â1K1,
// √(5π)/8 = 2Â2K20.
inline constexpr double kHaloLocalIrradianceL0 = 0.886226925;
inline constexpr double kHaloLocalIrradianceL2 = 1.023326708;
inline constexpr double kHaloLocalIrradianceL6 = 0.495415912;

// --- Zonal form (CS coefficients)
// ------------------------------------------------------------------------------------------------

// Â_l·L_i: the SH coefficients of E itself (the cosine convolution), so ShEvaluate of the result is E(n).
template <typename V>
Sh9<V> ShConvolveClampedCosine(const Sh9<V>& cs) {
  Sh9<V> e = cs;
  for (int i = 0; i < 9; ++i) e[static_cast<std::size_t>(i)] *= ShScalar<V>(ShCosineLobe(ShBand(i)));
  return e;
}

// E(n) = Σ_i Â_l(i)·L_i·y_i(n)  (RH01 eq. 11).
template <typename T, ShValue<T> V>
V IrradianceZonal(const Sh9<V>& cs, const ShVec3T<T>& n) {
  const ShCoefficients9T<T> y = ShBasis9(n);
  const T a0 = T(kShCosineA0), a1 = T(kShCosineA1), a2 = T(kShCosineA2);
  V sum = (a0 * y[0]) * cs[0];
  for (std::size_t i = 1; i < 4; ++i) sum += (a1 * y[i]) * cs[i];
  for (std::size_t i = 4; i < 9; ++i) sum += (a2 * y[i]) * cs[i];
  return sum;
}

// Linear SH only (docs/evidence/halo3.md §3.6): E(n) = Â0·K0·L0 + Â1·K1·(l·n) with l = (−L3, −L1, L2). Can go
// negative.
template <typename T, ShValue<T> V>
V IrradianceLinearZonal(const Sh4<V>& cs, const ShVec3T<T>& n) {
  const ShCoefficients4T<T> y = ShBasis4(n);
  const T a1 = T(kShCosineA1);
  return (T(kShCosineA0) * y[0]) * cs[0] +
         (((a1 * y[1]) * cs[1] + (a1 * y[2]) * cs[2]) + (a1 * y[3]) * cs[3]);
}

// Halo's shortcut for lighting already rotated into the frame whose z is the normal: E(+z) =
// 0.886226925·L0 + 1.023326708·L2 + 0.495415912·L6 with Halo's printed constants (docs/evidence/halo3.md
// §2.2).
template <typename V>
V HaloLocalFrameIrradiance(const Sh9<V>& local_cs) {
  using T = ShScalar<V>;
  return (T(kHaloLocalIrradianceL0) * local_cs[0] + T(kHaloLocalIrradianceL2) * local_cs[2]) +
         T(kHaloLocalIrradianceL6) * local_cs[6];
}

// --- RH forms (RH coefficients)
// ------------------------------------------------------------------------------------------------
// RH01 eq. 12, ñ = (x, y, z, 1):
//   M = | c1 L22   c1 L2−2  c1 L21   c2 L11          |
//       | c1 L2−2 −c1 L22   c1 L2−1  c2 L1−1         |
//       | c1 L21   c1 L2−1  c3 L20   c2 L10          |
//       | c2 L11   c2 L1−1  c2 L10   c4 L00 − c5 L20 |
// (symmetric, so glm's column-major storage does not matter).
template <typename T>
glm::mat<4, 4, T, glm::defaultp> IrradianceMatrixRh(const ShCoefficients9T<T>& rh);

// E(n) = ñᵀ M ñ.
template <typename T>
T IrradianceFromMatrix(const glm::mat<4, 4, T, glm::defaultp>& m, const ShVec3T<T>& n) {
  const glm::vec<4, T, glm::defaultp> n4(n, T(1));
  return glm::dot(n4, m * n4);
}

// RH01 eq. 13, the matrix form multiplied out — the polynomial Halo's `ravi_order_3` evaluates:
//   E = c1 L22 (x² − y²) + c3 L20 z² + c4 L00 − c5 L20 + 2c1 (L2−2 xy + L21 xz + L2−1 yz)
//       + 2c2 (L11 x + L1−1 y + L10 z).
template <typename T, ShValue<T> V>
V IrradianceRhPolynomial(const Sh9<V>& rh, const ShVec3T<T>& n) {
  const T x = n.x, y = n.y, z = n.z;
  const T c1 = T(kRhC1), c2 = T(kRhC2), c3 = T(kRhC3), c4 = T(kRhC4), c5 = T(kRhC5);
  const V quadratic = (c1 * (x * x - y * y)) * rh[8] + (c3 * (z * z)) * rh[6] +
                      (T(2) * c1) * ((x * y) * rh[4] + (x * z) * rh[7] + (y * z) * rh[5]);
  const V linear = (T(2) * c2) * (x * rh[3] + y * rh[1] + z * rh[2]);
  return (quadratic + linear) + (c4 * rh[0] - c5 * rh[6]);
}

// --- Exit radiance
// ------------------------------------------------------------------------------------------------
// A Lambertian surface of albedo ρ under irradiance E leaves radiance ρ·E/π. Halo's "diffuse radiance"
// is this with ρ = 1 (`ravi_order_3` divides by π; docs/evidence/halo3.md §2.2). Evaluated as E · (1/π
// rounded to the scalar type), one multiplication.
template <typename V>
V LambertianExitRadiance(const V& irradiance) {
  return irradiance * ShScalar<V>(std::numbers::inv_pi);
}

}  // namespace xs::shaders
