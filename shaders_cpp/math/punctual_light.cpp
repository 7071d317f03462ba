#include "shaders_cpp/math/punctual_light.h"

#include <cmath>
#include <limits>
#include "shaders_cpp/math/transcendentals.h"

namespace xs::shaders {

float InverseSquareAttenuation(float distance_m) {
  const float d2 = distance_m * distance_m;
  return 1.0f / (d2 > kMinLightDistanceSquared ? d2 : kMinLightDistanceSquared);
}

float RangeWindow(float distance_m, float range_m) {
  if (!(range_m > 0.0f)) return 1.0f;
  const float ratio = distance_m / range_m;
  const float ratio2 = ratio * ratio;
  const float window = 1.0f - ratio2 * ratio2;
  return window < 0.0f ? 0.0f : (window > 1.0f ? 1.0f : window);
}

float DistanceAttenuationFactor(float distance_m, float range_m, DistanceAttenuation law) {
  const float inverse_square = InverseSquareAttenuation(distance_m);
  switch (law) {
    case DistanceAttenuation::kInverseSquare:
      return inverse_square;
    case DistanceAttenuation::kInverseSquareRangeWindow:
      return RangeWindow(distance_m, range_m) * inverse_square;
  }
  return inverse_square;
}

float SpotConeAttenuation(float cos_angle, float cos_inner, float cos_outer) {
  const float span = cos_inner - cos_outer;
  const float scale = 1.0f / (span > kMinSpotCosineSpan ? span : kMinSpotCosineSpan);
  const float offset = -cos_outer * scale;
  float t = cos_angle * scale + offset;
  t = t < 0.0f ? 0.0f : (t > 1.0f ? 1.0f : t);
  return t * t;
}

LightSample EvaluatePunctualLight(const PunctualLight& light, const glm::vec3& position,
                                  DistanceAttenuation law) {
  LightSample sample;
  const glm::vec3 radiant = light.color * light.intensity;
  if (light.kind == PunctualLightKind::kDirectional) {
    sample.to_light = -light.direction;
    sample.distance_m = std::numeric_limits<float>::infinity();
    sample.irradiance = radiant;
    return sample;
  }
  const glm::vec3 offset = light.position - position;
  const float distance = std::sqrt(glm::dot(offset, offset));
  sample.distance_m = distance;
  sample.to_light = distance > 0.0f ? offset / distance : glm::vec3(0.0f, 0.0f, 1.0f);
  float factor = DistanceAttenuationFactor(distance, light.range_m, law);
  if (light.kind == PunctualLightKind::kSpot) {
    const float cos_angle = glm::dot(light.direction, -sample.to_light);
    factor *= SpotConeAttenuation(cos_angle, Cos(light.inner_cone_rad), Cos(light.outer_cone_rad));
  }
  sample.irradiance = radiant * factor;
  return sample;
}

}  // namespace xs::shaders
