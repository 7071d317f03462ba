// The albedo + normal G-buffer as the lighting pass reads it back (the talk's "albedo+normal" pass): a view
// of the two images, the texel fetch at a pixel and the normal's encoding. Owns: GBufferView, the point fetch
// (floor of the pixel position, clamped to the image) and the normal encoding n·0.5 + 0.5 with its inverse
// normalize(2v − 1). Does not own: the shader that writes the G-buffer (albedo_normal_shader.h), the shader
// that reads it (layered_material_shader.h), the render targets or their formats (frame/).
#pragma once
#include <glm/glm.hpp>

#include "core/image_io.h"

namespace xs::shaders {

// Images the size of the render target, row-major, top row first (core/image_io.h). nullptr = not used.
// They must outlive every draw that reads them.
struct GBufferView {
  const core::ImageRgba32f* albedo = nullptr;
  const core::ImageRgba32f* normal = nullptr;
};

// Pixel (floor(x_px), floor(y_px)) of `image`, clamped to it; the image must not be empty.
glm::vec4 GBufferTexel(const core::ImageRgba32f& image, float x_px, float y_px);

// n · 0.5 + 0.5 and its inverse normalize(2 v − 1) (`fallback` if that is zero).
glm::vec3 EncodeGBufferNormal(const glm::vec3& n);
glm::vec3 DecodeGBufferNormal(const glm::vec3& v, const glm::vec3& fallback);

}  // namespace xs::shaders
