// The layered material (material.h) as a raster::PixelShader. Owns: the varying layout, the per-lane
// unpacking into MaterialSurface, the albedo-texture quad sampling and the output layout. Does not own the
// material math (material.h) or any rasterisation (raster/).
//
// Varyings (PixelInputs::varyings[v][c][lane]):
//   0: world position xyz
//   1: vertex normal xyz (any length; normalised per pixel and used both as the shading normal and as the
//      Cook–Torrance clamp's vertex normal, since normal maps are not modelled yet)
//   2: uv in xy (read only when MaterialParams::albedo_texture is set)
// Uniforms live in the shader object (params, lighting, eye); they must not change while a draw that uses
// the shader is pending.
// Outputs: target 0 = (exposed linear radiance rgb, alpha). Every lane is computed from its own varyings,
// and the albedo texture from its own 2×2 quad (SampleQuad's derivatives), so the output does not depend on
// which other quads share the block (raster/shader.h's reference-mode contract).
// Dual HDR hook: ColorOutputs() returns `color_outputs` (1 by default). Set it to 2 for Halo's dual-target
// HDR scheme (research §1) and target 1 receives the same value as target 0; any rescaling of the second
// target belongs to whoever sets it up.
#pragma once
#include <glm/glm.hpp>

#include "raster/shader.h"
#include "shaders_cpp/material.h"

namespace xs::shaders {

inline constexpr int kLayeredMaterialPositionVarying = 0;
inline constexpr int kLayeredMaterialNormalVarying = 1;
inline constexpr int kLayeredMaterialUvVarying = 2;
inline constexpr int kLayeredMaterialVaryingCount = 3;

class LayeredMaterialShader final : public raster::PixelShader {
 public:
  MaterialParams params;
  MaterialLighting lighting;
  glm::vec3 eye{0.0f, 0.0f, 1.0f};
  float alpha = 1.0f;
  int color_outputs = 1;  // 1 or 2 (see the header comment)

  void Shade(const raster::PixelInputs& in, raster::PixelOutputs& out) const override;
  int ColorOutputs() const override { return color_outputs; }

  // The MaterialSurface of one lane, as Shade builds it (albedo_texel = 1; Shade fills it from the texture).
  MaterialSurface LaneSurface(const raster::PixelInputs& in, int lane) const;
};

}  // namespace xs::shaders
