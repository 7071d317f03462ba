// The visible sky behind the geometry: per pixel, the view ray through the pixel centre and the sky model's
// radiance along it (sky_map.h SkyEvaluator, plus the sun's disk with a hard edge: SunDiskRgbKcdM2), times an
// exposure. Owns: the pixel-to-ray reconstruction and the output layout. Does not own: the sky models, the
// HDR split (hdr_split_shader.h), the draw that covers the screen (frame/).
//
// The ray: the pixel centre (x_px, y_px) of a width x height target maps to NDC x = 2 x_px / W - 1,
// y = 1 - 2 y_px / H (D3D, +y up); the point world_from_clip * (x, y, 1/2, 1) minus the point
// world_from_clip * (x, y, 0, 1), each divided by its w, normalised, is the direction (perspective cameras;
// `orthographic` uses the camera's forward for every pixel). Both points come from the matrix, so the ray is
// the matrix's own even when it was rounded to binary32 far from the origin.
// Radiance: double precision, rounded to binary32 once, times `exposure` in binary32.
#pragma once

#include <optional>

#include <glm/glm.hpp>

#include "raster/shader.h"
#include "shaders_cpp/math/sky_map.h"
#include "shaders_cpp/math/sun_disk.h"

namespace xs::shaders {

// The view ray described above, unit length, for pixel centre (x_px, y_px) of a width x height target; a zero
// vector when the two points coincide. Shared by every background shader (also frame/environment.h).
struct BackgroundRayParams {
  glm::dmat4 world_from_clip{1.0};
  double width_px = 1.0, height_px = 1.0;
  double pixel_center_offset_px = 0.0;
  bool orthographic = false;
  glm::dvec3 forward{0.0, 0.0, -1.0};  // orthographic only
};
glm::dvec3 BackgroundPixelRay(const BackgroundRayParams& params, float x_px, float y_px);

class SkyBackgroundShader final : public raster::PixelShader {
 public:
  SkyBackgroundShader(const SkyMapParams& sky, const glm::dmat4& world_from_clip, uint32_t width_px,
                      uint32_t height_px);

  std::optional<SunDisk> sun_disk;          // drawn when set, along sun_direction
  glm::dvec3 sun_direction{0.0, 1.0, 0.0};  // unit, towards the sun
  double radiance_scale = 1.0;              // multiplies sky and sun (scene radiance units per model unit)
  float exposure = 1.0f;
  bool orthographic = false;
  // Subtracted from x_px / y_px before the NDC mapping. 0.5 under the renderer's default D3D9 pixel centres
  // (raster/state.h PixelCenter::kD3D9: window = NDC mapping + 0.5, so pixel i's centre is NDC 2i/W - 1),
  // which lines the sky up with the geometry; 0 under OpenGL centres.
  double pixel_center_offset_px = 0.0;
  glm::dvec3 forward{0.0, 0.0, -1.0};  // orthographic only

  // The (unexposed) radiance along the ray of pixel centre (x_px, y_px).
  glm::vec3 PixelRadiance(float x_px, float y_px) const;
  void Shade(const raster::PixelInputs& in, raster::PixelOutputs& out) const override;

 private:
  SkyEvaluator sky_;
  glm::dmat4 world_from_clip_;
  double width_px_, height_px_;
};

}  // namespace xs::shaders
