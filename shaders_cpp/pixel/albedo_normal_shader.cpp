#include "shaders_cpp/pixel/albedo_normal_shader.h"

#include "shaders_cpp/pixel/gbuffer_view.h"
#include "shaders_cpp/pixel/layered_material_shader.h"

namespace xs::shaders {

void AlbedoNormalShader::Shade(const raster::PixelInputs& in, raster::PixelOutputs& out) const {
  QuadTextureSet set;
  set.lighting = false;
  for (int quad = 0; quad < raster::kBlockLanes / 4; ++quad) {
    MaterialSurface surfaces[4];
    float albedo_alpha[4];
    LayeredMaterialQuadSurfaces(params, in, quad, glm::vec3(0.0f), two_sided, set, surfaces, albedo_alpha);
    for (int i = 0; i < 4; ++i) {
      const int lane = quad * 4 + i;
      const glm::vec3 albedo = params.albedo * surfaces[i].albedo_texel;
      const glm::vec3 n = surfaces[i].normal;
      const glm::vec3 encoded =
          EncodeGBufferNormal(glm::dot(n, n) > 0.0f ? glm::normalize(n) : glm::vec3(0.0f, 0.0f, 1.0f));
      out.color[0][0][lane] = albedo.r;
      out.color[0][1][lane] = albedo.g;
      out.color[0][2][lane] = albedo.b;
      out.color[0][3][lane] = alpha * albedo_alpha[i];
      out.color[1][0][lane] = encoded.r;
      out.color[1][1][lane] = encoded.g;
      out.color[1][2][lane] = encoded.b;
      out.color[1][3][lane] = 1.0f;
    }
  }
}

}  // namespace xs::shaders
