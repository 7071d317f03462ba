#include "frame/environment.h"

#include "shaders_cpp/pixel/sky_background_shader.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace xs::frame {

shaders::SkyCubeRgb32f RenderEnvironmentMapCube(const scenes::SceneEnvironment& env, uint32_t face_px) {
  shaders::SkyCubeRgb32f cube;
  cube.face_size_px = face_px;
  cube.rgb.assign(static_cast<size_t>(6) * face_px * face_px * 3, 0.0f);
  if (!env.map || face_px == 0) return cube;
  const uint32_t source_face = scenes::EnvironmentMapFaceSize(*env.map);
  const uint32_t strata = std::clamp((source_face + face_px - 1) / face_px, 1u, 8u);
  const double n = static_cast<double>(face_px), inv = 1.0 / static_cast<double>(strata * strata);
  for (uint32_t f = 0; f < 6; ++f) {
    for (uint32_t y = 0; y < face_px; ++y) {
      for (uint32_t x = 0; x < face_px; ++x) {
        glm::dvec3 sum(0.0);
        for (uint32_t j = 0; j < strata; ++j) {
          for (uint32_t i = 0; i < strata; ++i) {
            const double u = (x + (i + 0.5) / strata) / n, v = (y + (j + 0.5) / strata) / n;
            sum += scenes::EnvironmentMapRadiance(
                env, shaders::CubeFaceDirection(static_cast<raster::CubeFace>(f), u, v));
          }
        }
        const size_t base = cube.FaceOffset(f) + (static_cast<size_t>(y) * face_px + x) * 3;
        for (int c = 0; c < 3; ++c)
          cube.rgb[base + static_cast<size_t>(c)] = static_cast<float>(sum[c] * inv);
      }
    }
  }
  return cube;
}

EnvironmentMapBackgroundShader::EnvironmentMapBackgroundShader(const scenes::SceneEnvironment& env,
                                                               const glm::dmat4& world_from_clip,
                                                               uint32_t width_px, uint32_t height_px)
    : env_(env),
      world_from_clip_(world_from_clip),
      width_px_(static_cast<double>(width_px)),
      height_px_(static_cast<double>(height_px)) {}

glm::vec3 EnvironmentMapBackgroundShader::PixelRadiance(float x_px, float y_px) const {
  const glm::dvec3 direction = shaders::BackgroundPixelRay(
      {world_from_clip_, width_px_, height_px_, pixel_center_offset_px, orthographic, forward}, x_px, y_px);
  if (direction == glm::dvec3(0.0)) return glm::vec3(0.0f);
  return glm::vec3(scenes::EnvironmentMapRadiance(env_, direction));
}

void EnvironmentMapBackgroundShader::Shade(const raster::PixelInputs& in, raster::PixelOutputs& out) const {
  for (int lane = 0; lane < raster::kBlockLanes; ++lane) {
    if (((in.live_mask >> lane) & 1u) == 0) {
      for (int c = 0; c < 4; ++c) out.color[0][c][lane] = 0.0f;
      continue;
    }
    const glm::vec3 c = PixelRadiance(in.x_px[lane], in.y_px[lane]) * exposure;
    out.color[0][0][lane] = c.r;
    out.color[0][1][lane] = c.g;
    out.color[0][2][lane] = c.b;
    out.color[0][3][lane] = 1.0f;
  }
}

}  // namespace xs::frame
