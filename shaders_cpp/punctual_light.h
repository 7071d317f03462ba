// Punctual lights (directional, point, spot) as seen from one surface point: the unit direction towards the
// light and the irradiance E_L it delivers at normal incidence, which the BRDF evaluations multiply
// (cook_torrance.h). Owns: the light description in shaders_cpp's terms and the distance and cone attenuation
// laws. Does not own: the glTF mapping (scenes/), shadows, any BRDF or cosine factor.
//
// Units follow KHR_lights_punctual: point and spot intensity in candela (lm/sr), directional in lux, so
// E_L = colour * intensity * distance attenuation * cone attenuation is in lux (per colour channel).
// Distance law. Halo 3's own falloff for dynamic lights is authored per light and evaluated on data we do not
// have (docs/evidence/halo3.md has nothing on it), so the laws here are not Halo's:
//   kInverseSquare (default)   1 / max(d^2, kMinLightDistanceSquared): a point source's physical falloff;
//                              the range is ignored.
//   kInverseSquareRangeWindow  the KHR_lights_punctual README's recommended form,
//                              max(min(1 - (d / range)^4, 1), 0) / max(d^2, kMinLightDistanceSquared),
//                              for range > 0; range 0 (glTF: undefined = infinite) is plain inverse square.
// Cone (spot lights, both laws): the KHR_lights_punctual README's sample,
//   t = saturate((cos a - cos outer) / max(1e-3, cos inner - cos outer)), attenuation t^2,
// where a is the angle between the spot axis and the direction from the light to the point.
#pragma once

#include <glm/glm.hpp>

namespace xs::shaders {

// Lower bound on d^2 (1 cm squared) so that a point on the light gets a finite value (our choice).
inline constexpr float kMinLightDistanceSquared = 1.0e-4f;
// KHR_lights_punctual's lower bound on cos inner - cos outer in the cone ramp.
inline constexpr float kMinSpotCosineSpan = 1.0e-3f;

enum class PunctualLightKind { kDirectional, kPoint, kSpot };
enum class DistanceAttenuation { kInverseSquare, kInverseSquareRangeWindow };

struct PunctualLight {
  PunctualLightKind kind = PunctualLightKind::kPoint;
  glm::vec3 color{1.0f, 1.0f, 1.0f};  // linear RGB
  float intensity = 1.0f;             // point and spot: candela; directional: lux
  glm::vec3 position{0.0f, 0.0f, 0.0f};
  glm::vec3 direction{0.0f, 0.0f, -1.0f};  // unit: where the light shines (directional and spot)
  float range_m = 0.0f;                    // 0 = infinite
  float inner_cone_rad = 0.0f;             // spot
  float outer_cone_rad = 0.78539816f;      // spot (glTF default pi/4)
};

struct LightSample {
  glm::vec3 to_light{0.0f, 0.0f, 1.0f};  // unit, from the surface point towards the light
  float distance_m = 0.0f;               // +inf for directional lights
  glm::vec3 irradiance{0.0f};            // E_L at normal incidence (lux per channel)
};

// 1 / max(d^2, kMinLightDistanceSquared).
float InverseSquareAttenuation(float distance_m);

// KHR_lights_punctual's range window max(min(1 - (d/range)^4, 1), 0); 1 when range <= 0 (infinite).
float RangeWindow(float distance_m, float range_m);

// The distance factor of the chosen law (above).
float DistanceAttenuationFactor(float distance_m, float range_m, DistanceAttenuation law);

// KHR_lights_punctual's cone factor t^2 for cos a = `cos_angle` (see the header comment).
float SpotConeAttenuation(float cos_angle, float cos_inner, float cos_outer);

// The light as seen from `position`. A point exactly at a point light's position gets to_light = +z.
LightSample EvaluatePunctualLight(const PunctualLight& light, const glm::vec3& position,
                                  DistanceAttenuation law = DistanceAttenuation::kInverseSquare);

}  // namespace xs::shaders
