#include "shaders_cpp/math/cook_torrance.h"

#include <cmath>
#include "shaders_cpp/math/transcendentals.h"

namespace xs::shaders {
namespace {

constexpr float kPi = 3.14159265358979323846f;

constexpr float Saturate(float x) { return x > 0.0f ? (x < 1.0f ? x : 1.0f) : 0.0f; }  // NaN -> 0

}  // namespace

float BeckmannDistributionHalo(float n_dot_h, float m) {
  if (!(n_dot_h > 0.0f)) return 0.0f;
  const float mc = ClampBeckmannRoughness(m);
  const float m2 = mc * mc;
  const float c2 = n_dot_h * n_dot_h;
  return Exp((c2 - 1.0f) / (m2 * c2)) / (m2 * (c2 * c2));
}

float CookTorranceGeometry(float n_dot_h, float n_dot_v, float n_dot_l, float v_dot_h) {
  if (!(v_dot_h > 0.0f)) return 0.0f;
  const float nearer = n_dot_v < n_dot_l ? n_dot_v : n_dot_l;
  const float g = 2.0f * n_dot_h * nearer / v_dot_h;
  return g < 1.0f ? g : 1.0f;
}

float IorFromF0(float f0) {
  const float clamped = f0 > 0.0f ? (f0 < kFresnelMaxF0 ? f0 : kFresnelMaxF0) : 0.0f;
  const float s = std::sqrt(clamped);
  return (1.0f + s) / (1.0f - s);
}

float FresnelDielectricFromF0(float f0, float v_dot_h) {
  if (!(f0 > 0.0f)) return 0.0f;
  const float n = IorFromF0(f0);
  const float c = Saturate(v_dot_h);
  const float g = std::sqrt(n * n + c * c - 1.0f);
  const float ratio = (g - c) / (g + c);
  const float polar = (c * (g + c) - 1.0f) / (c * (g - c) + 1.0f);
  return 0.5f * ratio * ratio * (1.0f + polar * polar);
}

glm::vec3 FresnelDielectricFromF0(const glm::vec3& f0, float v_dot_h) {
  return {FresnelDielectricFromF0(f0.x, v_dot_h), FresnelDielectricFromF0(f0.y, v_dot_h),
          FresnelDielectricFromF0(f0.z, v_dot_h)};
}

float FresnelSchlick(float f0, float v_dot_h) {
  const float k = 1.0f - Saturate(v_dot_h);
  const float k2 = k * k;
  return f0 + (1.0f - f0) * (k2 * k2 * k);
}

glm::vec3 FresnelSchlick(const glm::vec3& f0, float v_dot_h) {
  return {FresnelSchlick(f0.x, v_dot_h), FresnelSchlick(f0.y, v_dot_h), FresnelSchlick(f0.z, v_dot_h)};
}

glm::vec3 Fresnel(const glm::vec3& f0, float v_dot_h, FresnelModel model) {
  switch (model) {
    case FresnelModel::kDielectricFromF0:
      return FresnelDielectricFromF0(f0, v_dot_h);
    case FresnelModel::kSchlick:
      return FresnelSchlick(f0, v_dot_h);
  }
  return FresnelDielectricFromF0(f0, v_dot_h);
}

namespace {

// F D G / pi, the numerator shared by the BRDF and the per-unit-light radiance, for N.L > 0 and N.V > 0.
glm::vec3 FresnelDistributionGeometryOverPi(const glm::vec3& n, const glm::vec3& v, const glm::vec3& l,
                                            float n_dot_v, float n_dot_l, float m, const glm::vec3& f0,
                                            FresnelModel fresnel) {
  const glm::vec3 h = glm::normalize(v + l);
  const float n_dot_h = glm::dot(n, h);
  const float v_dot_h = glm::dot(v, h);
  const float dg =
      BeckmannDistributionHalo(n_dot_h, m) * CookTorranceGeometry(n_dot_h, n_dot_v, n_dot_l, v_dot_h);
  return Fresnel(f0, v_dot_h, fresnel) * (dg / kPi);
}

}  // namespace

glm::vec3 CookTorranceBrdfHalo(const glm::vec3& n, const glm::vec3& v, const glm::vec3& l, float m,
                               const glm::vec3& f0, FresnelModel fresnel) {
  const float n_dot_v = glm::dot(n, v);
  const float n_dot_l = glm::dot(n, l);
  if (!(n_dot_v > 0.0f && n_dot_l > 0.0f)) return glm::vec3(0.0f);
  return FresnelDistributionGeometryOverPi(n, v, l, n_dot_v, n_dot_l, m, f0, fresnel) / (n_dot_l * n_dot_v);
}

glm::vec3 CookTorranceSpecularPerUnitLight(const glm::vec3& n, const glm::vec3& v, const glm::vec3& l,
                                           float m, const glm::vec3& f0, float vertex_n_dot_l,
                                           const CookTorranceOptions& options) {
  const float n_dot_v = glm::dot(n, v);
  const float n_dot_l = glm::dot(n, l);
  if (!(n_dot_v > 0.0f && n_dot_l > 0.0f)) return glm::vec3(0.0f);
  glm::vec3 radiance =
      FresnelDistributionGeometryOverPi(n, v, l, n_dot_v, n_dot_l, m, f0, options.fresnel) / n_dot_v;
  if (options.clamp_to_vertex_n_dot_l) radiance = glm::min(radiance, glm::vec3(vertex_n_dot_l + 1.0f));
  return radiance;
}

glm::vec3 CookTorranceLightRadiance(const glm::vec3& n, const glm::vec3& vertex_normal, const glm::vec3& v,
                                    const LightSample& light, float m, const glm::vec3& f0,
                                    const CookTorranceOptions& options) {
  const float vertex_n_dot_l = glm::dot(vertex_normal, light.to_light);
  return CookTorranceSpecularPerUnitLight(n, v, light.to_light, m, f0, vertex_n_dot_l, options) *
         light.irradiance;
}

float SimpleLightSpecularPower(float m) {
  return kSimpleLightPowerScale * Pow(ClampBeckmannRoughness(m), kSimpleLightPowerExponent);
}

}  // namespace xs::shaders
