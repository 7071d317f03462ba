// Area (SH) specular evaluation (docs/evidence/halo3.md §4.2, §4.3). See area_specular.h.
#include "shaders_cpp/area_specular.h"

#include <algorithm>
#include <cmath>

#include "shaders_cpp/cook_torrance.h"
#include "shaders_cpp/sh_rotation.h"

namespace xs::shaders {
namespace {

// Texel-space coordinate of a texture coordinate: texel k is centred at (k + 0.5)/count, so x = t·count −
// 0.5; clamp-to-edge gives the two texels and the weight of the upper one.
struct Tap {
  int lo, hi;
  float w;
};
Tap ClampedTap(float t, int count) {
  float x = t * static_cast<float>(count) - 0.5f;
  if (!(x > 0.0f)) x = 0.0f;  // NaN clamps to the first texel
  const float last = static_cast<float>(count - 1);
  if (x > last) x = last;
  const int lo = static_cast<int>(x);
  const int hi = std::min(lo + 1, count - 1);
  return {lo, hi, x - static_cast<float>(lo)};
}

}  // namespace

AreaSpecularCoefficients SampleAreaSpecularTables(const AreaSpecularTables& tables, float u, float v) {
  AreaSpecularCoefficients out;
  if (!tables.Valid()) return out;
  const Tap tu = ClampedTap(u, tables.view_count);
  const Tap tv = ClampedTap(v, tables.roughness_count);
  const float* t00 = tables.Texel(tu.lo, tv.lo);
  const float* t10 = tables.Texel(tu.hi, tv.lo);
  const float* t01 = tables.Texel(tu.lo, tv.hi);
  const float* t11 = tables.Texel(tu.hi, tv.hi);
  for (int k = 0; k < kAreaSpecularFloatsPerTexel; ++k) {
    const float a = t00[k] + tu.w * (t10[k] - t00[k]);
    const float b = t01[k] + tu.w * (t11[k] - t01[k]);
    const float value = a + tv.w * (b - a);
    const auto index = static_cast<std::size_t>(
        kAreaSpecularStoredIndices[static_cast<std::size_t>(k % kAreaSpecularStoredCount)]);
    if (k < kAreaSpecularStoredCount)
      out.c[index] = value;
    else
      out.d[index] = value * kAreaSpecularDUseScale;
  }
  return out;
}

AreaSpecularCoefficients LookupAreaSpecular(const AreaSpecularTables& tables, float sin_theta_v, float m) {
  const float half_texel = 0.5f / static_cast<float>(std::max(tables.view_count, 1));
  return SampleAreaSpecularTables(tables, sin_theta_v + half_texel, ClampBeckmannRoughness(m));
}

AreaSpecularFrame AreaSpecularLocalFrame(const glm::vec3& n, const glm::vec3& v) {
  AreaSpecularFrame frame;
  frame.z = n;
  const glm::vec3 tangent = v - glm::dot(v, n) * n;
  const float length2 = glm::dot(tangent, tangent);
  if (length2 > 1e-12f) {
    frame.x = tangent / std::sqrt(length2);
  } else {
    // v parallel to n: any perpendicular axis (the lobe is symmetric about n there).
    const glm::vec3 helper =
        std::fabs(n.x) < 0.9f ? glm::vec3(1.0f, 0.0f, 0.0f) : glm::vec3(0.0f, 1.0f, 0.0f);
    frame.x = glm::normalize(helper - glm::dot(helper, n) * n);
  }
  frame.y = glm::cross(frame.z, frame.x);
  frame.sin_theta_v = glm::dot(v, frame.x);
  return frame;
}

float AreaSpecularRDotL(const glm::vec3& dominant_light, const glm::vec3& n, const glm::vec3& v) {
  const glm::vec3 r = (2.0f * glm::dot(n, v)) * n - v;
  return kAreaSpecularRDotLFloor + kAreaSpecularRDotLSlope * std::max(glm::dot(dominant_light, r), 0.0f);
}

glm::vec3 AreaSpecularRadiance(const AreaSpecularTables& tables, const ShRgb9f& world_lighting_cs,
                               const glm::vec3& n, const glm::vec3& v, float m, const glm::vec3& f0,
                               const AreaSpecularOptions& options) {
  const AreaSpecularFrame frame = AreaSpecularLocalFrame(n, v);
  ShRgb9f lambda = HaloRotateShToLocalFrame<float>(world_lighting_cs, frame.x, frame.y, frame.z);
  if (options.apply_r_dot_l) {
    const float r_dot_l = AreaSpecularRDotL(options.dominant_light, n, v);
    for (std::size_t i = 1; i < 9; ++i) lambda[i] *= r_dot_l;
  }
  const AreaSpecularCoefficients table = LookupAreaSpecular(tables, frame.sin_theta_v, m);
  glm::vec3 specular_part(0.0f), schlick_part(0.0f);
  for (const int index : kAreaSpecularStoredIndices) {
    const auto i = static_cast<std::size_t>(index);
    specular_part += table.c[i] * lambda[i];
    schlick_part += table.d[i] * lambda[i];
  }
  return f0 * specular_part + (glm::vec3(1.0f) - f0) * schlick_part;
}

}  // namespace xs::shaders
