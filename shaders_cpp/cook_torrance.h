// Cook-Torrance specular as Halo 3 ships it for point, spot and directional lights (docs/evidence/halo3.md
// §4.1; talk slide "Cook Torrance BRDF", [CookTorrance81]). Owns: the Beckmann distribution without 1/pi, the
// Cook-Torrance geometry term, the exact dielectric Fresnel recovered from F0 (and Schlick's approximation),
// the BRDF in the 1981 normalisation, the specular radiance per unit light with Halo's clamps, one light's
// contribution, and the simple-light Phong power p(m). Does not own: light attenuation (punctual_light.h),
// the SH area-specular tables, diffuse terms, the material-texture mapping.
//
// Normalisation. f = F D G / (pi (N.L)(N.V)) with D = exp(-tan^2 a / m^2) / (m^2 cos^4 a). Since the
// integral of D cos a over the hemisphere is pi (not 1), f is 4x the modern microfacet BRDF
// F D_n G / (4 (N.L)(N.V)) with D_n = D / pi. Halo's artists' specular_coefficient absorbs the factor; we
// keep it for fidelity (docs/evidence/halo3.md §4.1).
//
// White-furnace bound (F = 1): the directional albedo rho(V) = integral of f (N.L) dw_L is <= 4 for every V
// and m. Proof: with dw_L = 4 (V.H) dw_H, rho = (4 / N.V) * integral of D_n G (V.H) dw_H. G <= G1(V, H) =
// min(1, 2 (N.H)(N.V) / (V.H)), the V-cavity masking of one facet, and the V-cavity microsurface keeps its
// projected area: integral of D_n G1 (V.H)+ dw_H = N.V (Heitz 2014, "Understanding the Masking-Shadowing
// Function", V-cavity section; also checked numerically in brdf_test). Hence rho <= 4. Without that identity,
// G <= 2 (N.H)(N.V)/(V.H) alone gives the cruder rho <= 8.
#pragma once

#include <glm/glm.hpp>

#include "shaders_cpp/punctual_light.h"

namespace xs::shaders {

// Smallest roughness the shipped shader lets through (docs/evidence/halo3.md §4.1: "m is clamped to >=
// 0.05").
inline constexpr float kBeckmannMinRoughness = 0.05f;
// Largest F0 the dielectric inversion accepts (n = (1 + sqrt F0)/(1 - sqrt F0) diverges at 1;
// docs/evidence/halo3.md §4.1).
inline constexpr float kFresnelMaxF0 = 0.999f;
// Simple-light Phong lobe p(m) = 0.27291 m^-2.1973 (docs/evidence/halo3.md §4.1 "Dynamic simple lights", §9
// row 18).
inline constexpr float kSimpleLightPowerScale = 0.27291f;
inline constexpr float kSimpleLightPowerExponent = -2.1973f;

// Which Fresnel the analytic path uses. The shipped analytic path recovers an index of refraction from F0
// and evaluates the full unpolarised dielectric Fresnel; the talk's area-specular slides use Schlick
// [Schlick94].
enum class FresnelModel {
  kDielectricFromF0,  // shipped default (docs/evidence/halo3.md §4.1)
  kSchlick,           // the talk's "F ~ F0 + (1 - F0)(1 - L.H)^5"
};

struct CookTorranceOptions {
  FresnelModel fresnel = FresnelModel::kDielectricFromF0;
  // Halo clamps the per-unit-light result to (vertex N.L + 1); off only for analytic tests of the BRDF.
  bool clamp_to_vertex_n_dot_l = true;
};

// m as the shader uses it: max(m, 0.05). NaN becomes 0.05.
constexpr float ClampBeckmannRoughness(float m) {
  return m > kBeckmannMinRoughness ? m : kBeckmannMinRoughness;
}

// Beckmann distribution without the 1/pi, Halo's form exp((c^2 - 1)/(m^2 c^2)) / (m^2 c^4) with c = N.H
// [CookTorrance81, docs/evidence/halo3.md §4.1]. m is clamped as above; c <= 0 gives 0. D(1) = 1/m^2.
float BeckmannDistributionHalo(float n_dot_h, float m);

// Cook-Torrance masking-shadowing G = min(1, 2 (N.H) min(N.V, N.L) / (V.H)) [CookTorrance81];
// V.H <= 0 gives 0.
float CookTorranceGeometry(float n_dot_h, float n_dot_v, float n_dot_l, float v_dot_h);

// Index of refraction n = (1 + sqrt F0) / (1 - sqrt F0) whose normal-incidence reflectance is F0, with F0
// clamped to [0, 0.999] (docs/evidence/halo3.md §4.1).
float IorFromF0(float f0);

// Unpolarised dielectric Fresnel from F0 [CookTorrance81]: g = sqrt(n^2 + c^2 - 1),
// F = 1/2 (g - c)^2/(g + c)^2 [1 + ((c (g + c) - 1)/(c (g - c) + 1))^2], c = V.H clamped to [0, 1].
// F(c = 1) = F0; F(c = 0) = 1; F0 <= 0 gives 0.
float FresnelDielectricFromF0(float f0, float v_dot_h);
glm::vec3 FresnelDielectricFromF0(const glm::vec3& f0, float v_dot_h);

// Schlick's approximation F0 + (1 - F0)(1 - c)^5, c clamped to [0, 1] [Schlick94].
float FresnelSchlick(float f0, float v_dot_h);
glm::vec3 FresnelSchlick(const glm::vec3& f0, float v_dot_h);

glm::vec3 Fresnel(const glm::vec3& f0, float v_dot_h, FresnelModel model);

// The BRDF f(V, L) = F D G / (pi (N.L)(N.V)) in the 1981 normalisation (talk slide "Cook Torrance BRDF",
// R_m = D G / (pi (N.L)(N.V)) times F). Unit vectors; 0 unless N.L > 0 and N.V > 0. Symmetric in V and L.
glm::vec3 CookTorranceBrdfHalo(const glm::vec3& n, const glm::vec3& v, const glm::vec3& l, float m,
                               const glm::vec3& f0, FresnelModel fresnel = FresnelModel::kDielectricFromF0);

// Specular radiance per unit light (irradiance E_L = 1 at normal incidence): f (N.L) = F D G / (pi N.V),
// then, if the option is on, min(., vertex_n_dot_l + 1) per channel (docs/evidence/halo3.md §4.1; §9 row 13).
glm::vec3 CookTorranceSpecularPerUnitLight(const glm::vec3& n, const glm::vec3& v, const glm::vec3& l,
                                           float m, const glm::vec3& f0, float vertex_n_dot_l,
                                           const CookTorranceOptions& options = {});

// One light's specular radiance: the per-unit-light value times the light's irradiance at normal incidence.
// `n` is the (bumped) shading normal, `vertex_normal` the interpolated vertex normal used by the clamp.
glm::vec3 CookTorranceLightRadiance(const glm::vec3& n, const glm::vec3& vertex_normal, const glm::vec3& v,
                                    const LightSample& light, float m, const glm::vec3& f0,
                                    const CookTorranceOptions& options = {});

// Phong power of Halo's dynamic "simple lights": p(m) = 0.27291 m^-2.1973 (docs/evidence/halo3.md §4.1, §9
// row 18). The source shows no clamp; we apply the Beckmann floor m >= 0.05 so that p stays finite (p(0.05) ~
// 195.9).
float SimpleLightSpecularPower(float m);

}  // namespace xs::shaders
