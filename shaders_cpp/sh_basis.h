// Order-2 real spherical harmonics (bands l = 0, 1, 2; 9 coefficients): the one basis xenoscope uses.
// Owns: the coefficient types, the index rule i = l(l+1)+m, the basis constants, evaluation of the 9 basis
// functions with the Condon–Shortley (CS) phase — the convention of Halo, D3DX and Sloan — and the explicit
// converters to and from the Ramamoorthi–Hanrahan (RH) sign convention (docs/evidence/halo3.md §2.1).
// Does not own: projection of maps (sh_projection.h), irradiance (sh_irradiance.h), rotation
// (sh_rotation.h), windowing (sh_windowing.h), directional lights (sh_dominant_light.h).
//
// Precision: every rule is a template on T. Bakes, projections and tests use T = double (ShCoefficients9,
// ShRgb9); pixel shaders use T = float (ShCoefficients9f, ShRgb9f) and get the fixed sequence of binary32
// operations written here (the module builds with -ffp-contract=off). Templates whose coefficient type is V
// accept V = T (one channel) or V = glm::vec<3, T> (RGB) with the same code.
// Directions are unit vectors (x, y, z) of a right-handed frame; nothing here normalises them.
#pragma once

#include <array>
#include <concepts>
#include <cstddef>

#include <glm/glm.hpp>

namespace xs::shaders {

template <typename T>
using ShVec3T = glm::vec<3, T, glm::defaultp>;

// Coefficient i of band l and order m is element l(l+1)+m.
template <typename V>
using Sh9 = std::array<V, 9>;
template <typename V>
using Sh4 = std::array<V, 4>;  // "linear SH": bands 0 and 1 only (Halo's shipped light maps, §7)

template <typename T>
using ShCoefficients9T = Sh9<T>;
using ShCoefficients9 = ShCoefficients9T<double>;  // bakes, projections, tests
using ShCoefficients9f = ShCoefficients9T<float>;  // shaders
template <typename T>
using ShRgb9T = Sh9<ShVec3T<T>>;
using ShRgb9 = ShRgb9T<double>;
using ShRgb9f = ShRgb9T<float>;
template <typename T>
using ShCoefficients4T = Sh4<T>;
template <typename T>
using ShRgb4T = Sh4<ShVec3T<T>>;
using ShRgb4 = ShRgb4T<double>;
using ShRgb4f = ShRgb4T<float>;

// V is a coefficient value over the scalar T: one channel or RGB.
template <typename V, typename T>
concept ShValue = std::same_as<V, T> || std::same_as<V, ShVec3T<T>>;

// The scalar of a coefficient value: ShScalar<float> = ShScalar<glm::vec3> = float.
template <typename V>
struct ShScalarOf {
  using type = V;
};
template <typename T>
struct ShScalarOf<ShVec3T<T>> {
  using type = T;
};
template <typename V>
using ShScalar = typename ShScalarOf<V>::type;

constexpr int ShIndex(int l, int m) { return l * (l + 1) + m; }
constexpr int ShBand(int i) { return i < 1 ? 0 : (i < 4 ? 1 : 2); }
constexpr int ShOrder(int i) { return i - ShIndex(ShBand(i), 0); }  // m of element i

// --- Constants
// ------------------------------------------------------------------------------------------------
// Normalisation of the real basis, K_lm = sqrt((2l+1)/(4π) · (l−|m|)!/(l+|m|)!) with the √2 of m ≠ 0 folded
// in (docs/evidence/halo3.md §2.1; §9 row 1). 17 significant digits; the tests rebuild them from std::sqrt
// and π.
inline constexpr double kShK0 = 0.28209479177387814;   // 1/(2√π)
inline constexpr double kShK1 = 0.48860251190291992;   // √3/(2√π)
inline constexpr double kShK2 = 1.0925484305920792;    // √15/(2√π), for xy, yz, xz
inline constexpr double kShK20 = 0.31539156525252005;  // √5/(4√π), for 3z²−1
inline constexpr double kShK22 = 0.54627421529603959;  // √15/(4√π), for x²−y²

// Rec.709 / sRGB luminance weights, as Halo weights the channels when it reduces RGB SH to one direction
// ([H3SRC] lightmap_sampling.fx, docs/evidence/halo3.md §3.1). Their sum is 0.9999996 as printed there.
inline constexpr double kHaloLuminanceR = 0.212656;
inline constexpr double kHaloLuminanceG = 0.715158;
inline constexpr double kHaloLuminanceB = 0.0721856;
template <typename T>
ShVec3T<T> HaloLuminanceWeights() {
  return ShVec3T<T>(T(kHaloLuminanceR), T(kHaloLuminanceG), T(kHaloLuminanceB));
}

// --- Evaluation (CS phase)
// ------------------------------------------------------------------------------------------------
//   i (l, m)   y_i(x, y, z)             i (l, m)   y_i(x, y, z)
//   0 (0, 0)   K0                       5 (2,−1)   −K2·yz
//   1 (1,−1)   −K1·y                    6 (2, 0)   K20·(3z² − 1)
//   2 (1, 0)   K1·z                     7 (2, 1)   −K2·xz
//   3 (1, 1)   −K1·x                    8 (2, 2)   K22·(x² − y²)
//   4 (2,−2)   K2·xy
// The CS phase is the factor (−1)^m; since l(l+1) is even, it is (−1)^i: the odd elements 1, 3, 5, 7.
template <typename T>
ShCoefficients9T<T> ShBasis9(const ShVec3T<T>& d) {
  const T x = d.x, y = d.y, z = d.z;
  return {T(kShK0),
          -T(kShK1) * y,
          T(kShK1) * z,
          -T(kShK1) * x,
          T(kShK2) * (x * y),
          -T(kShK2) * (y * z),
          T(kShK20) * (T(3) * (z * z) - T(1)),
          -T(kShK2) * (x * z),
          T(kShK22) * (x * x - y * y)};
}

// The first 4 basis functions (bands 0 and 1).
template <typename T>
ShCoefficients4T<T> ShBasis4(const ShVec3T<T>& d) {
  return {T(kShK0), -T(kShK1) * d.y, T(kShK1) * d.z, -T(kShK1) * d.x};
}

// f(d) = Σ c_i y_i(d): the function that the coefficients represent, at d (for RGB, per channel).
template <typename T, ShValue<T> V, std::size_t N>
V ShEvaluate(const std::array<V, N>& c, const ShVec3T<T>& d) {
  static_assert(N == 4 || N == 9);
  if constexpr (N == 9) {
    const ShCoefficients9T<T> y = ShBasis9(d);
    V sum = c[0] * y[0];
    for (std::size_t i = 1; i < 9; ++i) sum += c[i] * y[i];
    return sum;
  } else {
    const ShCoefficients4T<T> y = ShBasis4(d);
    return ((c[0] * y[0] + c[1] * y[1]) + c[2] * y[2]) + c[3] * y[3];
  }
}

// --- Ramamoorthi–Hanrahan sign convention
// ------------------------------------------------------------------------------------------------
// RH01 writes the same functions without the CS phase: y_rh,i = (−1)^i · y_cs,i (docs/evidence/halo3.md §2.1
// table), so a function's RH coefficients are its CS coefficients with elements 1, 3, 5, 7 negated. Each
// converter is its own inverse; both names exist so that a call says which way it goes.
inline constexpr std::array<int, 9> kShCsToRhSign = {+1, -1, +1, -1, +1, -1, +1, -1, +1};

template <typename V, std::size_t N>
constexpr std::array<V, N> ShRhFromCs(const std::array<V, N>& cs) {
  static_assert(N == 4 || N == 9);
  std::array<V, N> rh = cs;
  for (std::size_t i = 1; i < N; i += 2) rh[i] = -rh[i];
  return rh;
}
template <typename V, std::size_t N>
constexpr std::array<V, N> ShCsFromRh(const std::array<V, N>& rh) {
  return ShRhFromCs(rh);
}

// --- Small helpers
// ------------------------------------------------------------------------------------------------

// Bands 0 and 1 of a 9-coefficient set.
template <typename V>
constexpr Sh4<V> ShLinearPart(const Sh9<V>& c) {
  return {c[0], c[1], c[2], c[3]};
}

// One channel (0 = R, 1 = G, 2 = B) of an RGB set.
template <typename T, std::size_t N>
std::array<T, N> ShChannel(const std::array<ShVec3T<T>, N>& rgb, int channel) {
  std::array<T, N> out{};
  for (std::size_t i = 0; i < N; ++i) out[i] = rgb[i][channel];
  return out;
}

// Σ_c w_c · rgb_c per coefficient, e.g. the luminance SH with w = HaloLuminanceWeights().
template <typename T, std::size_t N>
std::array<T, N> ShWeightedChannelSum(const std::array<ShVec3T<T>, N>& rgb, const ShVec3T<T>& weights) {
  std::array<T, N> out{};
  for (std::size_t i = 0; i < N; ++i) out[i] = glm::dot(rgb[i], weights);
  return out;
}

// Element-wise precision change (double bakes -> float shader constants).
template <typename U, typename T, std::size_t N>
std::array<U, N> ShCast(const std::array<T, N>& c) {
  std::array<U, N> out{};
  for (std::size_t i = 0; i < N; ++i) out[i] = static_cast<U>(c[i]);
  return out;
}
template <typename U, typename T, std::size_t N>
std::array<ShVec3T<U>, N> ShCast(const std::array<ShVec3T<T>, N>& c) {
  std::array<ShVec3T<U>, N> out{};
  for (std::size_t i = 0; i < N; ++i) out[i] = ShVec3T<U>(c[i]);
  return out;
}

// "l=1 m=-1: -K1*y" style label of element i (0..8), for reports and the teaching CLI.
const char* ShBasisLabel(int i);

}  // namespace xs::shaders
