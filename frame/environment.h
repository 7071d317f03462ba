// The environment-map environment (SceneEnvironment kind kMap): its radiance along a world direction, the
// cube the prepare step bakes from it (SH probe and prefiltered reflections) and the background shader that
// draws it behind the geometry. Owns: the cube resampling and the background shader. Does
// not own: reading the file (scenes/environment_map.h), the directions of the layouts
// (shaders_cpp/math/sky_map.h), prefiltering (bake/envmap_prefilter.h).
//
// Radiance along a direction: scenes/environment_sampling.h (shared with the light-map bake).
#pragma once

#include <cstdint>

#include <glm/glm.hpp>

#include "raster/shader.h"
#include "scenes/environment_sampling.h"
#include "scenes/scene.h"
#include "shaders_cpp/math/sky_map.h"

namespace xs::frame {

using ::xs::scenes::EnvironmentMapRadiance;
using ::xs::scenes::SampleEnvironmentMap;

// A face_px cube of the environment: each texel the mean of s x s EnvironmentMapRadiance samples at stratum
// centres, s = ceil(source face size / face_px) clamped to [1, 8] (source face size: N, or W/4 for an
// equirect), so a large map is averaged rather than point-sampled.
shaders::SkyCubeRgb32f RenderEnvironmentMapCube(const scenes::SceneEnvironment& env, uint32_t face_px);

// The background: per pixel the ray of shaders_cpp/pixel/sky_background_shader.h (same reconstruction) and
// EnvironmentMapRadiance along it, rounded to binary32, times exposure.
class EnvironmentMapBackgroundShader final : public raster::PixelShader {
 public:
  EnvironmentMapBackgroundShader(const scenes::SceneEnvironment& env, const glm::dmat4& world_from_clip,
                                 uint32_t width_px, uint32_t height_px);
  float exposure = 1.0f;
  bool orthographic = false;
  double pixel_center_offset_px = 0.5;  // as SkyBackgroundShader's (D3D9 centres)
  glm::dvec3 forward{0.0, 0.0, -1.0};   // orthographic only

  glm::vec3 PixelRadiance(float x_px, float y_px) const;
  void Shade(const raster::PixelInputs& in, raster::PixelOutputs& out) const override;

 private:
  const scenes::SceneEnvironment& env_;
  glm::dmat4 world_from_clip_;
  double width_px_, height_px_;
};

}  // namespace xs::frame
