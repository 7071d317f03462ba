// Area (SH) specular as Halo 3 evaluates it: the lookup of the precomputed C and D tables and the
// per-pixel evaluation (docs/evidence/halo3.md §4.2, §4.3; talk slides "Light Integration in SH" and
// "Pre-integration"; Halo `sh_glossy_ct_3` in [H3SRC] sh_glossy.fx, restated there, nothing copied).
// Owns: the table container (plain float texels + metadata), the texel-centre convention, the bilinear
// lookup at u = sin θ_v + 1/(2N), v = max(m, 0.05), the local frame, the r·l factor and
// F0·ΣCλ + (1 − F0)·ΣDλ. Does not own: building the tables (bake/area_specular_tables.h), the BRDF
// (cook_torrance.h), the rotation rule (sh_rotation.h HaloRotateShToLocalFrame), the dominant direction
// (sh_dominant_light.h DominantLightDirection), AO, masks, the environment map.
//
// Definitions (docs/evidence/halo3.md §4.2). In the local frame z = N, x = normalize(V − (V·N)N), y = z × x,
// so that V = (sin θ_v, 0, cos θ_v), with R_m = D·G/(π (N·L)(N·V)) (cook_torrance.h, 1981 normalisation):
//   C_{m,i}(θ_v) = ∫ R_m · y_i(L) · (N·L) dω_L,   D_{m,i}(θ_v) = ∫ R_m · (1 − V·H)⁵ · y_i(L) · (N·L) dω_L,
// y_i the CS-phase basis of sh_basis.h. The lobe is mirror-symmetric about the x–z plane, so C and D vanish
// for i = 1, 4, 5 (odd in y): only i = 0, 2, 3, 6, 7, 8 are stored. D is stored ×100 (Halo's scale; the
// shader multiplies by 0.01).
//
// Texel layout. view_count N texels along u (view), roughness_count M along v (roughness). Texel (i, j) is
// centred at u = (i + 0.5)/N, v = (j + 0.5)/M and holds the integrals at sin θ_v = i/N and m = (j + 0.5)/M,
// so that the shader's u = sin θ_v + 1/(2N) lands on texel i's centre exactly (docs/evidence/halo3.md §4.2
// "Lookup"). Bilinear filtering with clamp-to-edge addressing, as a GPU sampler would do. (The bake
// integrates texels with m_j < 0.05 at m = 0.05, the floor of the shipped BRDF; see
// bake/area_specular_tables.h.)
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include <glm/glm.hpp>

#include "shaders_cpp/sh_basis.h"

namespace xs::shaders {

// The SH elements with non-zero tables, in storage order.
inline constexpr std::array<int, 6> kAreaSpecularStoredIndices = {0, 2, 3, 6, 7, 8};
inline constexpr int kAreaSpecularStoredCount = 6;
// Floats per texel: C0 C2 C3 C6 C7 C8, then 100·D0 100·D2 100·D3 100·D6 100·D7 100·D8.
inline constexpr int kAreaSpecularFloatsPerTexel = 12;
// D is stored ×100 (docs/evidence/halo3.md §4.2 "Packing"; §9 row 23) and used ×0.01.
inline constexpr float kAreaSpecularDStoredScale = 100.0f;
inline constexpr float kAreaSpecularDUseScale = 0.01f;
// r·l = 0.35 + 0.65·max(L_dom·R, 0), range [0.35, 1] (docs/evidence/halo3.md §4.3 step 2; §9 row 23).
inline constexpr float kAreaSpecularRDotLFloor = 0.35f;
inline constexpr float kAreaSpecularRDotLSlope = 0.65f;

struct AreaSpecularTables {
  int view_count = 0;       // N: texels along u, sin θ_v = i/N
  int roughness_count = 0;  // M: texels along v, m = (j + 0.5)/M
  // view_count·roughness_count texels, row-major by roughness: texel (i, j) starts at
  // (j·view_count + i)·kAreaSpecularFloatsPerTexel.
  std::vector<float> texels;

  bool Valid() const {
    return view_count > 0 && roughness_count > 0 &&
           texels.size() == static_cast<std::size_t>(view_count) * static_cast<std::size_t>(roughness_count) *
                                static_cast<std::size_t>(kAreaSpecularFloatsPerTexel);
  }
  // The sample point of texel i along u / j along v.
  double ViewSinTheta(int i) const { return static_cast<double>(i) / view_count; }
  double Roughness(int j) const { return (static_cast<double>(j) + 0.5) / roughness_count; }
  std::size_t TexelOffset(int i, int j) const {
    return (static_cast<std::size_t>(j) * static_cast<std::size_t>(view_count) +
            static_cast<std::size_t>(i)) *
           static_cast<std::size_t>(kAreaSpecularFloatsPerTexel);
  }
  float* Texel(int i, int j) { return texels.data() + TexelOffset(i, j); }
  const float* Texel(int i, int j) const { return texels.data() + TexelOffset(i, j); }
};

// The two table sums of one lookup, full 9-element CS sets (elements 1, 4, 5 are zero). d is *unscaled*
// (already ×0.01).
struct AreaSpecularCoefficients {
  ShCoefficients9f c{};
  ShCoefficients9f d{};
};

// Bilinear lookup at texture coordinates (u, v) with clamp-to-edge; no offsets added here.
AreaSpecularCoefficients SampleAreaSpecularTables(const AreaSpecularTables& tables, float u, float v);

// The shader's lookup: u = sin θ_v + 1/(2N), v = max(m, 0.05) (docs/evidence/halo3.md §4.3; Halo's `power` =
// 1).
AreaSpecularCoefficients LookupAreaSpecular(const AreaSpecularTables& tables, float sin_theta_v, float m);

// Halo's local frame: z = n, x = normalize(v − (v·n)n), y = z × x. When v is (numerically) parallel to n the
// tangent is undefined and the lobe is rotationally symmetric (C3, C7, C8 vanish at θ_v = 0, §9 row 17),
// so any perpendicular x gives the same result; we pick one deterministically. n, v unit.
struct AreaSpecularFrame {
  glm::vec3 x, y, z;
  float sin_theta_v;  // v·x, the lookup's u before the half-texel offset
};
AreaSpecularFrame AreaSpecularLocalFrame(const glm::vec3& n, const glm::vec3& v);

// r·l = 0.35 + 0.65·max(L_dom·R, 0), R = 2(n·v)n − v the reflected view (docs/evidence/halo3.md §4.3 step 2).
// In [0.35, 1].
float AreaSpecularRDotL(const glm::vec3& dominant_light, const glm::vec3& n, const glm::vec3& v);

struct AreaSpecularOptions {
  // Apply Halo's r·l scale to λ1…λ8 (λ0 untouched). Off gives the plain SH integral (tests, references).
  bool apply_r_dot_l = true;
  // L_dom, unit (e.g. DominantLightDirection of the world lighting). Used only when apply_r_dot_l.
  glm::vec3 dominant_light{0.0f, 0.0f, 1.0f};
};

// sh_glossy = F0·Σ C_i λ_i + (1 − F0)·0.01·Σ D_stored,i λ_i with λ the world CS lighting rotated into the
// local frame by HaloRotateShToLocalFrame (rows x, y, z) and, if enabled, λ1…λ8 scaled by r·l (
// docs/evidence/halo3.md §4.3 steps 1–3). Not clamped: Halo applies max(·, 0) when it combines the terms
// (step 4). n, v unit.
glm::vec3 AreaSpecularRadiance(const AreaSpecularTables& tables, const ShRgb9f& world_lighting_cs,
                               const glm::vec3& n, const glm::vec3& v, float m, const glm::vec3& f0,
                               const AreaSpecularOptions& options = {});

}  // namespace xs::shaders
