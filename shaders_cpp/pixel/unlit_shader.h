// The unlit pixel shader: colour = base colour factor × vertex colour × base colour texel, per component in
// binary32 (glTF's unlit reading of a material; scenes/unlit_draw.h builds its draws). Owns: the varying
// layout and the product. Does not own: the texture's creation or sampler mapping, render states, draws.
// Varyings: 0 = colour (rgba), 1 = texture coordinates (u, v in x, y), sampled per 2x2 quad with SampleQuad.
#pragma once

#include <glm/glm.hpp>

#include "raster/sampler.h"
#include "raster/shader.h"
#include "raster/texture.h"

namespace xs::shaders {

// The unlit pixel shader of one material. Inputs: varying 0 = colour, varying 1 = texture coordinates.
class UnlitShader final : public raster::PixelShader {
 public:
  // `texture` may be null (no base colour texture); it must outlive the shader.
  UnlitShader(glm::vec4 base_color_factor, const raster::Texture* texture, raster::SamplerState sampler,
              bool force_opaque_alpha);
  void Shade(const raster::PixelInputs& in, raster::PixelOutputs& out) const override;

 private:
  glm::vec4 factor_;
  const raster::Texture* texture_;
  raster::SamplerState sampler_;
  bool force_opaque_alpha_;
};

}  // namespace xs::shaders
