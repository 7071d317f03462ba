// Offline bake of Halo 3's area-specular C and D tables (docs/evidence/halo3.md §4.2; talk slides "Light
// Integration in SH" and "Pre-integration", Chen, GDC 2008). Owns: the resolution and
// quadrature options, the integral of one table entry at any (m, θ_v), the whole table (TBB-parallel,
// bit-identical for any thread count), and Halo's three packed images (cc0236, dd0236, c78d78) with an
// optional float EXR write. Does not own: the table container and the lookup
// (shaders_cpp/math/area_specular.h), the BRDF (shaders_cpp/math/cook_torrance.h), the basis
// (shaders_cpp/math/sh_basis.h).
//
// What is integrated (CS basis, Halo's 1981 normalisation, Schlick split; docs/evidence/halo3.md §4.2):
//   C_{m,i}(θ_v) = ∫_{Ω+} D·G/(π N·V) · y_i(L) dω_L,   D_{m,i}(θ_v) = ∫_{Ω+} D·G/(π N·V) · (1 − V·H)⁵ ·
//   y_i(L) dω_L
// in the local frame z = N, V = (sin θ_v, 0, cos θ_v); D the Beckmann distribution without 1/π, G the
// Cook–Torrance geometry term (cook_torrance.h CookTorranceGeometry).
//
// Quadrature (deterministic, documented). The integral is taken over the half vector H rather than L:
// dω_L = 4 (V·H) dω_H, and Halo's D satisfies D·(N·H) dω_H = ½ du dφ under the Beckmann-CDF change of
// variable u = 1 − exp(−tan²θ_h / m²) (derived: du/dθ = 2 tanθ sec²θ exp(−tan²θ/m²)/m² = 2 D cosθ sinθ).
// Hence
//   C_{m,i} = ∫₀¹∫₀^{2π} 2·G·(V·H)·y_i(L) / (π (N·V)(N·H)) du dφ,   L = 2(V·H)H − V, zero where N·L ≤ 0,
// and D_{m,i} the same with (1 − V·H)⁵. θ_h(u) has a log singularity at u = 1 that makes a midpoint rule in u
// converge only like O(h), so we substitute u = 1 − (1 − s)³ (du = 3(1 − s)² ds) and use a u_count ×
// phi_count midpoint grid in (s, φ). That follows the lobe at any m (a plain (θ, φ) grid needs ~1/m²
// samples) and converges like O(h²) in s (the G kink) and spectrally in φ. The φ grid is symmetric about
// φ = 0, so the y-odd elements 1, 4, 5 cancel to rounding. Each entry is summed serially in a fixed order
// (per s-row, then rows in order) in double precision.
// Convergence (measured in tests/bake/area_specular_test.cpp, m = 0.5, θ_v = 45°): 256² is within 2.3e−5
// absolute of the 2048² limit, 512² (the default) within 6e−6; the limit agrees with docs/evidence/halo3.md
// §9 rows 14–16 (5 printed digits) to within 1e−5.
#pragma once

#include <array>
#include <string>

#include "core/image_io.h"
#include "core/status.h"
#include "shaders_cpp/math/area_specular.h"
#include "shaders_cpp/math/sh_basis.h"

namespace xs::bake {

struct AreaSpecularTableResolution {
  int view_count = 32;  // N: samples at sin θ_v = i/N, i = 0…N−1 (the shader's 0.5/32 offset suggests 32)
  int roughness_count = 32;  // M: samples at m = (j + 0.5)/M, j = 0…M−1
};
// The talk's "16 m values, and 8 V directions is enough" (slide "Pre-integration").
inline constexpr AreaSpecularTableResolution kAreaSpecularTalkResolution{8, 16};
// Finer default.
inline constexpr AreaSpecularTableResolution kAreaSpecularDefaultResolution{32, 32};

struct AreaSpecularQuadrature {
  int u_count = 512;    // midpoints in the Beckmann CDF variable u
  int phi_count = 512;  // midpoints in the azimuth of H
};

// One entry, full 9-element CS sets, D *unscaled* (not ×100). m is used as given (no 0.05 clamp here);
// sin_theta_v in [0, 1). Elements 1, 4, 5 come out as quadrature noise (≈ 1e−17), not forced to zero.
struct AreaSpecularEntry {
  xs::shaders::ShCoefficients9 c{};
  xs::shaders::ShCoefficients9 d{};
};
AreaSpecularEntry IntegrateAreaSpecularEntry(double m, double sin_theta_v,
                                             const AreaSpecularQuadrature& quadrature = {});

// The tables at the sample points of `resolution` (see shaders_cpp/math/area_specular.h for the texel
// convention). Decision: texel j is integrated at max(m_j, 0.05), the roughness the shipped BRDF actually
// uses (cook_torrance.h ClampBeckmannRoughness), so that bilinear blends near the lookup's floor v = 0.05 see
// Halo's BRDF. Stored: C for i = 0, 2, 3, 6, 7, 8 and 100·D for the same i (float). Parallel over texels
// (TBB); the result does not depend on the thread count. Aborts on non-positive counts.
xs::shaders::AreaSpecularTables BakeAreaSpecularTables(const AreaSpecularTableResolution& resolution = {},
                                                       const AreaSpecularQuadrature& quadrature = {});

// Halo's packing as three RGBA images of view_count × roughness_count (x = view, y = roughness, top row j =
// 0): [0] cc0236 = (C0, C2, C3, C6), [1] dd0236 = (100·D0, 100·D2, 100·D3, 100·D6), [2] c78d78 = (C7, C8,
// 100·D7, 100·D8) (docs/evidence/halo3.md §4.2 "Packing").
std::array<core::ImageRgba32f, 3> AreaSpecularTableImages(const xs::shaders::AreaSpecularTables& tables);

// Writes the three images as float EXRs <prefix>_cc0236.exr, <prefix>_dd0236.exr, <prefix>_c78d78.exr.
core::Status WriteAreaSpecularTablesExr(const std::string& path_prefix,
                                        const xs::shaders::AreaSpecularTables& tables);

}  // namespace xs::bake
