// Precomputed radiance transfer for diffuse surfaces (Sloan, Kautz, Snyder, "Precomputed Radiance Transfer
// for Real-Time Rendering in Dynamic, Low-Frequency Lighting Environments", SIGGRAPH 2002 [SKS02]) as Halo 3
// uses it: per-vertex monochrome transfer vectors and the "VS: PRT / unshadowed, PS: unshadowed × ratio"
// trick ([H3SRC] entry_points.fx static_prt_*_vs; docs/evidence/halo3.md §6, §9 row 21).
// Owns: the three per-vertex transfer types (ambient T0, linear T0..T3, quadratic T0..T8), the unshadowed
// transfer Â_l·y_i(n)/π, transfer · lighting, the vertex-shader ratio / specular occlusion / dominant-light
// weight with Halo's clamps, the ambient special case, and the pixel-shader diffuse.
// Does not own: computing shadowed or interreflected transfer (bake/), rotating lighting into object space
// (sh_rotation.h), the SH math itself (sh_basis.h, sh_irradiance.h), vertex packing (4 ambient T0 per dword).
// Coefficients are CS-phase (sh_basis.h); lighting is given in the object's frame. Exit radiance is E/π.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <numbers>

#include <glm/glm.hpp>

#include "shaders_cpp/sh_basis.h"
#include "shaders_cpp/sh_irradiance.h"

namespace xs::shaders {

// --- Constants
// ------------------------------------------------------------------------------------------------
// Halo's PRT_C0_DEFAULT = 1/(2√π): T0 of an unoccluded vertex, as printed in [H3SRC] (docs/evidence/halo3.md
// §6).
inline constexpr double kHaloPrtC0 = 0.28209479;
// The floor both halves of the ratio are clamped to (docs/evidence/halo3.md §6: max(·, 0.01)).
inline constexpr double kHaloPrtMinimum = 0.01;

// --- Transfer vectors
// ------------------------------------------------------------------------------------------------
// T_i = (ρ/π)∫ y_i(s)·V(s)·max(N·s, 0) ds per vertex, monochrome (SKS02 eq. 5 with ρ = 1); exit radiance
// under lighting λ is Σ T_i λ_i. N = 1: ambient (T0 only), 4: linear, 9: quadratic.
template <typename T, std::size_t N>
struct PrtTransferT {
  static_assert(N == 1 || N == 4 || N == 9);
  std::array<T, N> t{};
};
template <typename T>
using PrtAmbientT = PrtTransferT<T, 1>;
template <typename T>
using PrtLinearT = PrtTransferT<T, 4>;
template <typename T>
using PrtQuadraticT = PrtTransferT<T, 9>;
using PrtAmbient = PrtAmbientT<double>;
using PrtLinear = PrtLinearT<double>;
using PrtQuadratic = PrtQuadraticT<double>;
using PrtAmbientf = PrtAmbientT<float>;
using PrtLinearf = PrtLinearT<float>;
using PrtQuadraticf = PrtQuadraticT<float>;

// The unshadowed transfer (V ≡ 1) at normal n: T_i = Â_l(i)·y_i(n)/π, the first N of them. At n = ẑ:
// (0.282095, 0, 0.325735, 0, 0, 0, 0.157696, 0, 0) (docs/evidence/halo3.md §9 row 21).
template <std::size_t N, typename T>
PrtTransferT<T, N> UnshadowedTransfer(const ShVec3T<T>& n) {
  const ShCoefficients9T<T> y = ShBasis9(n);
  PrtTransferT<T, N> out;
  for (std::size_t i = 0; i < N; ++i) {
    out.t[i] = (T(ShCosineLobe(ShBand(static_cast<int>(i)))) * y[i]) * T(std::numbers::inv_pi);
  }
  return out;
}

// Σ_i T_i λ_i over the transfer's N coefficients (lighting has at least N).
template <typename T, std::size_t N, std::size_t M>
T PrtExitRadiance(const PrtTransferT<T, N>& transfer, const std::array<T, M>& lighting) {
  static_assert(M >= N);
  T sum = transfer.t[0] * lighting[0];
  for (std::size_t i = 1; i < N; ++i) sum += transfer.t[i] * lighting[i];
  return sum;
}

// Halo's monochrome lighting for the vertex shader: the average of the RGB channels, (r + g + b)/3.
template <typename T, std::size_t M>
std::array<T, M> PrtMonochromeLighting(const std::array<ShVec3T<T>, M>& rgb) {
  std::array<T, M> out{};
  for (std::size_t i = 0; i < M; ++i) out[i] = ((rgb[i].r + rgb[i].g) + rgb[i].b) * T(1.0 / 3.0);
  return out;
}

// --- Vertex shader
// ------------------------------------------------------------------------------------------------
template <typename T>
struct PrtVertexOutputT {
  T ratio = 1;               // PRT / unshadowed: the per-vertex shadowing the pixel shader applies
  T specular_occlusion = 1;  // T0/0.28209479 (= T0·π/0.886227), 1 when unoccluded
  T dominant_weight = 0;     // min(N·L_dom, prt): kills back-facing and shadowed dominant-light specular
};
using PrtVertexOutput = PrtVertexOutputT<double>;
using PrtVertexOutputf = PrtVertexOutputT<float>;

// Linear and quadratic variants (docs/evidence/halo3.md §6): prt = max(Σ T_i λ_i, 0.01); unshadowed =
// max(RAVI(n)/π, 0.01) with RAVI of the same order as the transfer (l <= 1 for linear, l <= 2 for quadratic);
// ratio = prt/unshadowed. `lighting` is the monochrome object-space SH (PrtMonochromeLighting), `n` the unit
// vertex normal, `dominant_direction` the unit direction towards the dominant light.
template <typename T, std::size_t N>
PrtVertexOutputT<T> PrtVertex(const PrtTransferT<T, N>& transfer, const ShCoefficients9T<T>& lighting,
                              const ShVec3T<T>& n, const ShVec3T<T>& dominant_direction) {
  static_assert(N == 4 || N == 9, "the ambient variant is PrtVertexAmbient");
  const T minimum = T(kHaloPrtMinimum);
  const T prt = std::max(PrtExitRadiance(transfer, lighting), minimum);
  T irradiance;
  if constexpr (N == 9) {
    irradiance = IrradianceZonal(lighting, n);
  } else {
    irradiance = IrradianceLinearZonal(ShLinearPart(lighting), n);
  }
  const T unshadowed = std::max(LambertianExitRadiance(irradiance), minimum);
  PrtVertexOutputT<T> out;
  out.ratio = prt / unshadowed;
  out.specular_occlusion = transfer.t[0] / T(kHaloPrtC0);
  out.dominant_weight = std::min(glm::dot(n, dominant_direction), prt);
  return out;
}

// Ambient variant: prt = T0·λ0 and unshadowed = 0.886227·λ0/π, so the ratio needs no lighting: ratio =
// T0/0.28209479, equal to the specular occlusion. The dominant weight uses prt = max(T0·λ0, 0.01).
template <typename T>
PrtVertexOutputT<T> PrtVertexAmbient(const PrtAmbientT<T>& transfer, const ShCoefficients9T<T>& lighting,
                                     const ShVec3T<T>& n, const ShVec3T<T>& dominant_direction) {
  const T prt = std::max(transfer.t[0] * lighting[0], T(kHaloPrtMinimum));
  PrtVertexOutputT<T> out;
  out.ratio = transfer.t[0] / T(kHaloPrtC0);
  out.specular_occlusion = out.ratio;
  out.dominant_weight = std::min(glm::dot(n, dominant_direction), prt);
  return out;
}

// --- Pixel shader
// ------------------------------------------------------------------------------------------------

// diffuse = RAVI_RGB(bumped n)/π × ratio: full-colour, bump-mapped unshadowed exit radiance, shadowed by the
// interpolated per-vertex scalar (docs/evidence/halo3.md §6). Quadratic lighting; the Sh4 overload is the
// linear RAVI.
template <typename T>
ShVec3T<T> PrtPixelDiffuse(const ShRgb9T<T>& lighting, const ShVec3T<T>& bumped_normal, T ratio) {
  return LambertianExitRadiance(IrradianceZonal(lighting, bumped_normal)) * ratio;
}
template <typename T>
ShVec3T<T> PrtPixelDiffuse(const ShRgb4T<T>& lighting, const ShVec3T<T>& bumped_normal, T ratio) {
  return LambertianExitRadiance(IrradianceLinearZonal(lighting, bumped_normal)) * ratio;
}

}  // namespace xs::shaders
