#include "shaders_cpp/pixel/unlit_shader.h"

#include <cstddef>

namespace xs::shaders {

UnlitShader::UnlitShader(glm::vec4 base_color_factor, const raster::Texture* texture,
                         raster::SamplerState sampler, bool force_opaque_alpha)
    : factor_(base_color_factor),
      texture_(texture),
      sampler_(sampler),
      force_opaque_alpha_(force_opaque_alpha) {}

void UnlitShader::Shade(const raster::PixelInputs& in, raster::PixelOutputs& out) const {
  for (int quad = 0; quad < 4; ++quad) {
    formats::Float4 texel[4] = {{1.0f, 1.0f, 1.0f, 1.0f},
                                {1.0f, 1.0f, 1.0f, 1.0f},
                                {1.0f, 1.0f, 1.0f, 1.0f},
                                {1.0f, 1.0f, 1.0f, 1.0f}};
    if (texture_ != nullptr) {
      float u[4], v[4];
      for (int i = 0; i < 4; ++i) {
        u[i] = in.varyings[1][0][quad * 4 + i];
        v[i] = in.varyings[1][1][quad * 4 + i];
      }
      raster::SampleQuad(*texture_, sampler_, u, v, 0.0f, texel);
    }
    for (int i = 0; i < 4; ++i) {
      const int lane = quad * 4 + i;
      for (int c = 0; c < 4; ++c) {
        float value = factor_[c] * in.varyings[0][c][lane];
        if (texture_ != nullptr) value *= texel[i][static_cast<std::size_t>(c)];
        out.color[0][c][lane] = value;
      }
      if (force_opaque_alpha_) out.color[0][3][lane] = 1.0f;
    }
  }
}

}  // namespace xs::shaders
