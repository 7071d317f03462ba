// glTF/scene lights as the shaders' punctual lights. Owns: the one field-for-field mapping from SceneLight
// (scenes/scene.h, KHR_lights_punctual units) to shaders::PunctualLight (shaders_cpp/math/punctual_light.h),
// used by the frame's dynamic lights and by the light-map bake's static lights alike. Does not own: either
// type.
#pragma once

#include "scenes/scene.h"
#include "shaders_cpp/math/punctual_light.h"

namespace xs::scenes {

inline shaders::PunctualLight ToPunctualLight(const SceneLight& light) {
  shaders::PunctualLight p;
  p.kind = light.type == LightType::kDirectional ? shaders::PunctualLightKind::kDirectional
           : light.type == LightType::kSpot      ? shaders::PunctualLightKind::kSpot
                                                 : shaders::PunctualLightKind::kPoint;
  p.color = light.color;
  p.intensity = light.intensity;
  p.position = light.position;
  p.direction = light.direction;
  p.range_m = light.range_m;
  p.inner_cone_rad = light.inner_cone_rad;
  p.outer_cone_rad = light.outer_cone_rad;
  return p;
}

}  // namespace xs::scenes
