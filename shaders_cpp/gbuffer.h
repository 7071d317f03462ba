// The albedo + normal G-buffer of Halo 3's first pass (the talk's "albedo+normal" pass, docs/architecture.md
// frame flow): a view of the two images the lighting pass reads back, and the pixel shader that writes them.
// Owns: the G-buffer's encoding (albedo rgb + alpha; normal stored as n·0.5 + 0.5, alpha 1) and GBufferView.
// Does not own: the render targets or their formats (frame/), the read-back (LayeredMaterialShader, which
// decodes 2v − 1 and normalises), the material math (material.h).
//
// AlbedoNormalShader uses LayeredMaterialShader's varying layout (layered_material_shader.h) and the same
// per-quad surface building, so both passes see the same albedo and the same normal-mapped shading normal.
// Outputs: target 0 = (params.albedo × albedo texture rgb, alpha × albedo texture alpha),
//          target 1 = (shading normal after the normal map, normalised) · 0.5 + 0.5, alpha 1.
#pragma once
#include "core/image_io.h"
#include "raster/shader.h"
#include "shaders_cpp/material.h"

namespace xs::shaders {

// Images the size of the render target, row-major, top row first (core/image_io.h). nullptr = not used.
// They must outlive every draw that reads them.
struct GBufferView {
  const ImageRgba32f* albedo = nullptr;
  const ImageRgba32f* normal = nullptr;
};

// Pixel (floor(x_px), floor(y_px)) of `image`, clamped to it; the image must not be empty.
glm::vec4 GBufferTexel(const ImageRgba32f& image, float x_px, float y_px);

// n · 0.5 + 0.5 and its inverse normalize(2 v − 1) (`fallback` if that is zero).
glm::vec3 EncodeGBufferNormal(const glm::vec3& n);
glm::vec3 DecodeGBufferNormal(const glm::vec3& v, const glm::vec3& fallback);

class AlbedoNormalShader final : public raster::PixelShader {
 public:
  MaterialParams params;  // albedo, albedo texture, normal texture and scale are read; the rest is ignored
  float alpha = 1.0f;
  bool two_sided = false;  // as LayeredMaterialShader::two_sided

  void Shade(const raster::PixelInputs& in, raster::PixelOutputs& out) const override;
  int ColorOutputs() const override { return 2; }
};

}  // namespace xs::shaders
