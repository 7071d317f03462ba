// The pixel shader of Halo 3's first pass (the talk's "albedo+normal" pass): it writes the albedo + normal
// G-buffer that the lighting pass reads back. Owns: what the two targets hold. Does not own: the G-buffer's
// view, texel fetch and normal encoding (gbuffer_view.h), the render targets or their formats (frame/), the
// read-back (LayeredMaterialShader, which decodes 2v − 1 and normalises), the material math (material.h).
//
// AlbedoNormalShader uses LayeredMaterialShader's varying layout (layered_material_shader.h) and the same
// per-quad surface building, so both passes see the same albedo and the same normal-mapped shading normal.
// Outputs: target 0 = (params.albedo × albedo texture rgb, alpha × albedo texture alpha),
//          target 1 = (shading normal after the normal map, normalised) · 0.5 + 0.5, alpha 1.
#pragma once
#include "raster/shader.h"
#include "shaders_cpp/math/material.h"
#include "shaders_cpp/pixel/gbuffer_view.h"

namespace xs::shaders {

class AlbedoNormalShader final : public raster::PixelShader {
 public:
  MaterialParams params;  // albedo, albedo texture, normal texture and scale are read; the rest is ignored
  float alpha = 1.0f;
  bool two_sided = false;  // as LayeredMaterialShader::two_sided

  // Live quads only: the textures per quad, the normal on lanes (normal_mapping_lanes.h); the bits of
  // ShadeScalar on every live lane.
  void Shade(const raster::PixelInputs& in, raster::PixelOutputs& out) const override;
  // The reference: every lane through LayeredMaterialQuadSurfaces and the scalar normal encode.
  void ShadeScalar(const raster::PixelInputs& in, raster::PixelOutputs& out) const;
  int ColorOutputs() const override { return 2; }
};

}  // namespace xs::shaders
