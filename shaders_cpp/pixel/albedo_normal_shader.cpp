#include "shaders_cpp/pixel/albedo_normal_shader.h"

#include "shaders_cpp/pixel/gbuffer_view.h"
#include "shaders_cpp/pixel/layered_material_shader.h"
#include "shaders_cpp/pixel/normal_mapping_lanes.h"

namespace xs::shaders {

void AlbedoNormalShader::ShadeScalar(const raster::PixelInputs& in, raster::PixelOutputs& out) const {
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

void AlbedoNormalShader::Shade(const raster::PixelInputs& in, raster::PixelOutputs& out) const {
  constexpr int kLanes = raster::kBlockLanes;
  const uint32_t live = in.live_mask;
  const bool flip = two_sided && !in.front_facing;
  const bool albedo_tex = params.albedo_texture != nullptr, normal_tex = params.normal_texture != nullptr;
  const auto& pos = in.varyings[kLayeredMaterialPositionVarying];
  const auto& vn = in.varyings[kLayeredMaterialNormalVarying];
  const auto& tv = in.varyings[kLayeredMaterialTangentVarying];
  NormalMapBlock block;
  for (int c = 0; c < 3; ++c)
    for (int lane = 0; lane < kLanes; ++lane) block.vertex_normal[c][lane] = vn[c][lane];
  for (int lane = 0; lane < kLanes; ++lane) {  // params.albedo · texel 1, alpha · 1 without a texture
    for (int c = 0; c < 3; ++c) out.color[0][c][lane] = params.albedo[c] * 1.0f;
    out.color[0][3][lane] = alpha * 1.0f;
    out.color[1][3][lane] = 1.0f;
  }
  for (int quad = 0; quad < kLanes / 4; ++quad) {
    if (((live >> (quad * 4)) & 0xFu) == 0) continue;
    glm::vec2 uv[4];
    formats::Float4 texels[4] = {};
    if (albedo_tex) {
      SampleMaterialQuad(*params.albedo_texture, params.albedo_sampler, in, params.albedo_uv, quad, uv,
                         texels);
      for (int i = 0; i < 4; ++i) {
        const int lane = quad * 4 + i;
        for (int c = 0; c < 3; ++c) out.color[0][c][lane] = params.albedo[c] * texels[i][c];
        if (params.albedo_texture_alpha) out.color[0][3][lane] = alpha * texels[i][3];
      }
    }
    if (!normal_tex) continue;
    SampleMaterialQuad(*params.normal_texture, params.normal_sampler, in, params.normal_uv, quad, uv, texels);
    for (int i = 0; i < 4; ++i) {  // fine differences on quad-local indices (raster/shader.h)
      const int lane = quad * 4 + i;
      const int x0 = quad * 4 + (i & ~1), x1 = quad * 4 + (i | 1);
      const int y0 = quad * 4 + (i & ~2), y1 = quad * 4 + (i | 2);
      for (int c = 0; c < 3; ++c) {
        block.texel[c][lane] = texels[i][c];
        block.dp_dx[c][lane] = pos[c][x1] - pos[c][x0];
        block.dp_dy[c][lane] = pos[c][y1] - pos[c][y0];
      }
      for (int c = 0; c < 4; ++c) block.tangent[c][lane] = tv[c][lane];
      const glm::vec2 dx = uv[i | 1] - uv[i & ~1], dy = uv[i | 2] - uv[i & ~2];
      block.duv_dx[0][lane] = dx.x, block.duv_dx[1][lane] = dx.y;
      block.duv_dy[0][lane] = dy.x, block.duv_dy[1][lane] = dy.y;
    }
  }
  if (normal_tex) {  // quads without a live lane: any finite inputs (their outputs are not used)
    for (int quad = 0; quad < kLanes / 4; ++quad) {
      if (((live >> (quad * 4)) & 0xFu) != 0) continue;
      for (int lane = quad * 4; lane < quad * 4 + 4; ++lane) {
        for (int c = 0; c < 3; ++c) block.texel[c][lane] = block.dp_dx[c][lane] = block.dp_dy[c][lane] = 0.0f;
        for (int c = 0; c < 4; ++c) block.tangent[c][lane] = 0.0f;
        for (int c = 0; c < 2; ++c) block.duv_dx[c][lane] = block.duv_dy[c][lane] = 0.0f;
      }
    }
  }
  float encoded[3][kLanes];
  EncodeShadingNormalsBlock(block, normal_tex, params.normal_scale, flip, encoded);
  for (int c = 0; c < 3; ++c)
    for (int lane = 0; lane < kLanes; ++lane) out.color[1][c][lane] = encoded[c][lane];
}

}  // namespace xs::shaders
