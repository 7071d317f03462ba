#include "shaders_cpp/layered_material_shader.h"

namespace xs::shaders {

MaterialSurface LayeredMaterialShader::LaneSurface(const raster::PixelInputs& in, int lane) const {
  MaterialSurface s;
  const auto& p = in.varyings[kLayeredMaterialPositionVarying];
  const auto& nv = in.varyings[kLayeredMaterialNormalVarying];
  s.position = glm::vec3(p[0][lane], p[1][lane], p[2][lane]);
  s.normal = glm::vec3(nv[0][lane], nv[1][lane], nv[2][lane]);
  s.vertex_normal = s.normal;
  s.eye = eye;
  return s;
}

void LayeredMaterialShader::Shade(const raster::PixelInputs& in, raster::PixelOutputs& out) const {
  const int targets = color_outputs < 1 ? 1 : (color_outputs > 2 ? 2 : color_outputs);
  for (int quad = 0; quad < raster::kBlockLanes / 4; ++quad) {
    xs::Float4 texels[4] = {};
    if (params.albedo_texture != nullptr) {
      float u[4], v[4];
      for (int i = 0; i < 4; ++i) {
        u[i] = in.varyings[kLayeredMaterialUvVarying][0][quad * 4 + i];
        v[i] = in.varyings[kLayeredMaterialUvVarying][1][quad * 4 + i];
      }
      raster::SampleQuad(*params.albedo_texture, params.albedo_sampler, u, v, 0.0f, texels);
    }
    for (int i = 0; i < 4; ++i) {
      const int lane = quad * 4 + i;
      MaterialSurface s = LaneSurface(in, lane);
      if (params.albedo_texture != nullptr)
        s.albedo_texel = glm::vec3(texels[i][0], texels[i][1], texels[i][2]);
      const glm::vec3 c = EvaluateLayeredMaterial(params, lighting, s);
      for (int t = 0; t < targets; ++t) {
        out.color[t][0][lane] = c.r;
        out.color[t][1][lane] = c.g;
        out.color[t][2][lane] = c.b;
        out.color[t][3][lane] = alpha;
      }
    }
  }
}

}  // namespace xs::shaders
