#include "shaders_cpp/pixel/sky_background_shader.h"

namespace xs::shaders {

SkyBackgroundShader::SkyBackgroundShader(const SkyMapParams& sky, const glm::dmat4& world_from_clip,
                                         uint32_t width_px, uint32_t height_px)
    : sky_(sky),
      world_from_clip_(world_from_clip),
      width_px_(static_cast<double>(width_px)),
      height_px_(static_cast<double>(height_px)) {}

glm::dvec3 BackgroundPixelRay(const BackgroundRayParams& params, float x_px, float y_px) {
  glm::dvec3 direction = params.forward;
  if (!params.orthographic) {
    const double x =
        2.0 * (static_cast<double>(x_px) - params.pixel_center_offset_px) / params.width_px - 1.0;
    const double y =
        1.0 - 2.0 * (static_cast<double>(y_px) - params.pixel_center_offset_px) / params.height_px;
    // Two points of the pixel's ray, both through the matrix: the ray does not depend on how the matrix
    // rounded the eye (a binary32 clip_from_world rounds its translation by ~|eye| 2^-24, which the eye minus
    // a point 2 znear away turns into a ray error of |eye| 2^-24 / znear: 0.1 px at 1 km).
    const glm::dvec4 n = params.world_from_clip * glm::dvec4(x, y, 0.0, 1.0);
    const glm::dvec4 p = params.world_from_clip * glm::dvec4(x, y, 0.5, 1.0);
    direction = glm::dvec3(p) / p.w - glm::dvec3(n) / n.w;
  }
  const double length = glm::length(direction);
  if (!(length > 0.0)) return glm::dvec3(0.0);
  return direction / length;
}

glm::vec3 SkyBackgroundShader::PixelRadiance(float x_px, float y_px) const {
  const glm::dvec3 direction = BackgroundPixelRay(
      {world_from_clip_, width_px_, height_px_, pixel_center_offset_px, orthographic, forward}, x_px, y_px);
  if (direction == glm::dvec3(0.0)) return glm::vec3(0.0f);
  glm::dvec3 radiance = sky_.RadianceRgb(direction);
  if (sun_disk && direction.y >= 0.0)
    radiance +=
        SunDiskRgbKcdM2(*sun_disk, direction, sun_direction) * sky_.Params().scene_radiance_per_kcd_m2;
  return glm::vec3(radiance * radiance_scale);
}

void SkyBackgroundShader::Shade(const raster::PixelInputs& in, raster::PixelOutputs& out) const {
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

}  // namespace xs::shaders
