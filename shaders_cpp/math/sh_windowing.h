// Windowing of order-2 SH to reduce ringing: each band l is multiplied by a factor h_l, applied to the
// lighting coefficients before the cosine convolution or evaluation (Sloan, "Stupid Spherical Harmonics
// (SH) Tricks", GDC 2008 [SSHT]; docs/evidence/halo3.md §3.4). Owns: the Hanning, Lanczos and Sloan λ
// windows, the windowed squared Laplacian, the search for λ that meets a target, and applying a window.
// Does not own: deciding whether or how strongly to window (bake/ and the CLI choose).
// Every window has h_0 = 1, so the mean (L0) is never changed. The window widths are parameters because
// SSHT's own widths could not be checked (docs/evidence/halo3.md §3.4, §8); the defaults are our choice,
// stated below.
#pragma once

#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "shaders_cpp/math/sh_basis.h"
#include "shaders_cpp/math/transcendentals_f64.h"

namespace xs::shaders {

using ShBandWindow = std::array<double, 3>;  // h_0, h_1, h_2

// Hanning: h_l = (1 + cos(π·l/w))/2 for l < w, else 0. The default w = 3 = the band count is the smallest
// width that keeps band 2 (h = 1, 3/4, 1/4).
inline ShBandWindow HanningWindow(double width = 3.0) {
  ShBandWindow h{};
  for (int l = 0; l < 3; ++l) {
    const double x = static_cast<double>(l) / width;
    h[static_cast<std::size_t>(l)] = x < 1.0 ? 0.5 * (1.0 + CosD(std::numbers::pi * x)) : 0.0;
  }
  return h;
}

// Lanczos (sinc): h_l = sin(π·l/w)/(π·l/w), h_0 = 1. Default w = 3 = order + 1, as Patapom's GodComplex
// SH.cpp uses (docs/evidence/halo3.md §3.4): h = 1, 0.8270, 0.4135.
inline ShBandWindow LanczosWindow(double width = 3.0) {
  ShBandWindow h{1.0, 0.0, 0.0};
  for (int l = 1; l < 3; ++l) {
    const double x = std::numbers::pi * static_cast<double>(l) / width;
    h[static_cast<std::size_t>(l)] = SinD(x) / x;
  }
  return h;
}

// Sloan's λ window (SSHT, as Probulator's shApplyWindowing transcribes it): h_l = 1/(1 + λ·l²(l+1)²),
// λ >= 0; λ = 0 is no windowing and λ = +∞ keeps band 0 alone. l²(l+1)² is the squared eigenvalue of the
// spherical Laplacian on band l.
inline ShBandWindow SloanLambdaWindow(double lambda) {
  ShBandWindow h{1.0, 0.0, 0.0};
  for (int l = 1; l < 3; ++l) {
    const double eigen = static_cast<double>(l * l * (l + 1) * (l + 1));
    h[static_cast<std::size_t>(l)] = 1.0 / (1.0 + lambda * eigen);
  }
  return h;
}

// Σ_l l²(l+1)²·B_l·h_l² with B_l = Σ_m c_lm²: the integral of the squared Laplacian of the windowed
// function over the sphere — SSHT's measure of its "wiggliness".
inline double ShSquaredLaplacian(const ShCoefficients9& c, const ShBandWindow& h = {1.0, 1.0, 1.0}) {
  double sum = 0.0;
  for (int i = 1; i < 9; ++i) {
    const int l = ShBand(i);
    const double eigen = static_cast<double>(l * l * (l + 1) * (l + 1));
    const double windowed = c[static_cast<std::size_t>(i)] * h[static_cast<std::size_t>(l)];
    sum += eigen * (windowed * windowed);
  }
  return sum;
}

// The λ whose window brings ShSquaredLaplacian(c, SloanLambdaWindow(λ)) down to `target`, or 0 when the
// unwindowed value is already <= target. The windowed value g(λ) is convex and decreasing in λ, so Newton
// from λ = 0 increases monotonically to the root without overshooting; it stops when g is within 1e−12
// (relative) of the target or after 100 steps. For RGB, pass one channel-weighted set
// (ShWeightedChannelSum, e.g. luminance, as Probulator does) and apply the one window to all channels.
// A target of f·ShSquaredLaplacian(c) asks for the fraction f of the unwindowed value. A target <= 0 below a
// positive unwindowed value can only be met in the limit: the result is +∞.
inline double FindSloanWindowLambda(const ShCoefficients9& c, double target) {
  if (ShSquaredLaplacian(c) <= target) return 0.0;
  if (!(target > 0.0)) return std::numeric_limits<double>::infinity();
  double lambda = 0.0;
  for (int step = 0; step < 100; ++step) {
    double g = 0.0, dg = 0.0;
    for (int i = 1; i < 9; ++i) {
      const int l = ShBand(i);
      const double eigen = static_cast<double>(l * l * (l + 1) * (l + 1));
      const double b = c[static_cast<std::size_t>(i)] * c[static_cast<std::size_t>(i)];
      const double s = 1.0 + lambda * eigen;
      g += eigen * b / (s * s);
      dg += -2.0 * eigen * eigen * b / (s * s * s);
    }
    if (std::fabs(g - target) <= 1e-12 * std::fmax(target, 1e-300) || dg == 0.0) break;
    lambda -= (g - target) / dg;
  }
  return lambda;
}

// c_lm · h_l for every coefficient (one channel or RGB).
template <typename V>
Sh9<V> ApplyShWindow(const Sh9<V>& c, const ShBandWindow& h) {
  Sh9<V> out = c;
  for (int i = 0; i < 9; ++i)
    out[static_cast<std::size_t>(i)] *= ShScalar<V>(h[static_cast<std::size_t>(ShBand(i))]);
  return out;
}

}  // namespace xs::shaders
