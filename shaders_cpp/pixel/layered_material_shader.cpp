#include "shaders_cpp/pixel/layered_material_shader.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "raster/sampler.h"
#include "raster/texture.h"
#include "shaders_cpp/math/material_lanes.h"
#include "shaders_cpp/pixel/lightmap_sampling.h"

namespace xs::shaders {
namespace {

glm::vec3 Lane3(const raster::PixelInputs& in, int varying, int lane) {
  const auto& v = in.varyings[varying];
  return glm::vec3(v[0][lane], v[1][lane], v[2][lane]);
}

// The uv of `channel` at one lane: the chosen set of varying 2, then the affine transform.
glm::vec2 LaneUv(const raster::PixelInputs& in, const MaterialUv& channel, int lane) {
  const auto& v = in.varyings[kLayeredMaterialUvVarying];
  const int c = channel.set == 1 ? 2 : 0;
  const glm::vec3 uv = channel.transform * glm::vec3(v[c][lane], v[c + 1][lane], 1.0f);
  return glm::vec2(uv.x, uv.y);
}

glm::vec3 Rgb(const xs::formats::Float4& t) { return glm::vec3(t[0], t[1], t[2]); }

}  // namespace

void SampleMaterialQuad(const raster::Texture& texture, const raster::SamplerState& sampler,
                        const raster::PixelInputs& in, const MaterialUv& channel, int quad, glm::vec2 uv[4],
                        xs::formats::Float4 texels[4]) {
  float u[4], v[4];
  for (int i = 0; i < 4; ++i) {
    uv[i] = LaneUv(in, channel, quad * 4 + i);
    u[i] = uv[i].x;
    v[i] = uv[i].y;
  }
  raster::SampleQuad(texture, sampler, u, v, 0.0f, texels);
}

glm::vec3 DecodeNormalTexel(const glm::vec3& texel, float scale) {
  const glm::vec3 n = (texel * 2.0f - 1.0f) * glm::vec3(scale, scale, 1.0f);
  return glm::dot(n, n) > 0.0f ? glm::normalize(n) : glm::vec3(0.0f, 0.0f, 1.0f);
}

glm::vec3 PerturbNormal(const glm::vec3& vertex_normal, const glm::vec4& tangent, const glm::vec3& n_t) {
  if (!(glm::dot(vertex_normal, vertex_normal) > 0.0f)) return glm::vec3(0.0f, 0.0f, 1.0f);
  const glm::vec3 n = glm::normalize(vertex_normal);
  const glm::vec3 t_raw(tangent);
  const glm::vec3 t_ortho = t_raw - n * glm::dot(n, t_raw);
  const float len2 = glm::dot(t_ortho, t_ortho);
  if (!(len2 > 1e-12f * std::max(glm::dot(t_raw, t_raw), 1e-30f)) || !std::isfinite(len2)) return n;
  const glm::vec3 t = glm::normalize(t_ortho);
  const glm::vec3 b = (tangent.w < 0.0f ? -1.0f : 1.0f) * glm::cross(n, t);
  const glm::vec3 p = t * n_t.x + b * n_t.y + n * n_t.z;
  return glm::dot(p, p) > 0.0f ? glm::normalize(p) : n;
}

std::optional<glm::vec4> QuadDerivedTangent(const glm::vec3& dp_dx, const glm::vec3& dp_dy,
                                            const glm::vec2& duv_dx, const glm::vec2& duv_dy,
                                            const glm::vec3& normal) {
  const float det = duv_dx.x * duv_dy.y - duv_dy.x * duv_dx.y;
  if (det == 0.0f || !std::isfinite(det)) return std::nullopt;
  const glm::vec3 t = (dp_dx * duv_dy.y - dp_dy * duv_dx.y) / det;   // dP/du
  const glm::vec3 bv = (dp_dy * duv_dx.x - dp_dx * duv_dy.x) / det;  // dP/dv
  const float t2 = glm::dot(t, t);
  if (!(t2 > 0.0f) || !std::isfinite(t2) || !std::isfinite(glm::dot(bv, bv))) return std::nullopt;
  const float w = glm::dot(glm::cross(normal, t), -bv) >= 0.0f ? 1.0f : -1.0f;
  return glm::vec4(t, w);
}

namespace {

// The varyings of one lane (header comment) as a MaterialSurface, before any texture.
MaterialSurface UnpackLaneSurface(const raster::PixelInputs& in, int lane, const glm::vec3& eye,
                                  bool two_sided) {
  MaterialSurface s;
  s.position = Lane3(in, kLayeredMaterialPositionVarying, lane);
  s.vertex_normal = Lane3(in, kLayeredMaterialNormalVarying, lane);
  if (two_sided && !in.front_facing) s.vertex_normal = -s.vertex_normal;
  s.normal = s.vertex_normal;
  s.eye = eye;
  const auto& prt = in.varyings[kLayeredMaterialPrtVarying];
  s.prt_ratio = prt[0][lane];
  s.specular_occlusion = prt[1][lane];
  s.light_visibility = prt[2][lane];
  return s;
}

}  // namespace

void LayeredMaterialQuadSurfaces(const MaterialParams& params, const raster::PixelInputs& in, int quad,
                                 const glm::vec3& eye, bool two_sided, QuadTextureSet textures,
                                 MaterialSurface surfaces[4], float albedo_alpha[4]) {
  const bool flip = two_sided && !in.front_facing;
  for (int i = 0; i < 4; ++i) {
    surfaces[i] = UnpackLaneSurface(in, quad * 4 + i, eye, two_sided);
    albedo_alpha[i] = 1.0f;
  }
  glm::vec2 uv[4];
  xs::formats::Float4 texels[4] = {};
  if (textures.albedo && params.albedo_texture != nullptr) {
    SampleMaterialQuad(*params.albedo_texture, params.albedo_sampler, in, params.albedo_uv, quad, uv, texels);
    for (int i = 0; i < 4; ++i) {
      surfaces[i].albedo_texel = Rgb(texels[i]);
      if (params.albedo_texture_alpha) albedo_alpha[i] = texels[i][3];
    }
  }
  if (textures.normal && params.normal_texture != nullptr) {
    SampleMaterialQuad(*params.normal_texture, params.normal_sampler, in, params.normal_uv, quad, uv, texels);
    const auto& tv = in.varyings[kLayeredMaterialTangentVarying];
    for (int i = 0; i < 4; ++i) {
      const int lane = quad * 4 + i;
      MaterialSurface& s = surfaces[i];
      // The frame is built about the unflipped vertex normal; a back face negates the result.
      const glm::vec3 vn = flip ? -s.vertex_normal : s.vertex_normal;
      std::optional<glm::vec4> tangent;
      if (tv[3][lane] != 0.0f) {
        tangent = glm::vec4(tv[0][lane], tv[1][lane], tv[2][lane], tv[3][lane]);
      } else {  // fine derivatives, raster/shader.h's rule, on quad-local indices
        const int x0 = i & ~1, x1 = i | 1, y0 = i & ~2, y1 = i | 2;
        const glm::vec3 dp_dx = surfaces[x1].position - surfaces[x0].position;
        const glm::vec3 dp_dy = surfaces[y1].position - surfaces[y0].position;
        tangent = QuadDerivedTangent(dp_dx, dp_dy, uv[x1] - uv[x0], uv[y1] - uv[y0], vn);
      }
      if (tangent) {
        const glm::vec3 n =
            PerturbNormal(vn, *tangent, DecodeNormalTexel(Rgb(texels[i]), params.normal_scale));
        s.normal = flip ? -n : n;
      }
    }
  }
  if (textures.lighting) {
    if (params.material_texture != nullptr) {
      SampleMaterialQuad(*params.material_texture, params.material_sampler, in, params.material_uv, quad, uv,
                         texels);
      for (int i = 0; i < 4; ++i) {
        surfaces[i].material_texel = glm::vec4(texels[i][0], texels[i][1], texels[i][2], texels[i][3]);
        surfaces[i].has_material_texel = true;
      }
    }
    if (params.occlusion_texture != nullptr && textures.occlusion) {
      SampleMaterialQuad(*params.occlusion_texture, params.occlusion_sampler, in, params.occlusion_uv, quad,
                         uv, texels);
      for (int i = 0; i < 4; ++i)  // glTF: 1 + strength · (R − 1)
        surfaces[i].occlusion = 1.0f + params.occlusion_strength * (texels[i][0] - 1.0f);
    }
    if (params.emissive_texture != nullptr && textures.emissive) {
      SampleMaterialQuad(*params.emissive_texture, params.emissive_sampler, in, params.emissive_uv, quad, uv,
                         texels);
      for (int i = 0; i < 4; ++i) surfaces[i].self_illum_texel = Rgb(texels[i]);
    }
  }
}

void LayeredMaterialBlockSurfaces(const MaterialParams& params, const raster::PixelInputs& in, uint32_t live,
                                  const glm::vec3& eye, bool two_sided, QuadTextureSet textures,
                                  MaterialSurfaceBlock& block, float albedo_alpha[raster::kBlockLanes]) {
  constexpr int kLanes = raster::kBlockLanes;
  block.eye = eye;
  block.has_material_texel = textures.lighting && params.material_texture != nullptr;
  // UnpackLaneSurface and the untextured fields of MaterialSurface, for all lanes.
  const bool flip = two_sided && !in.front_facing;
  const auto& pos = in.varyings[kLayeredMaterialPositionVarying];
  const auto& vn = in.varyings[kLayeredMaterialNormalVarying];
  const auto& prt = in.varyings[kLayeredMaterialPrtVarying];
  const glm::vec3 albedo = params.albedo * glm::vec3(1.0f);  // params.albedo · albedo_texel, texel 1
  // Whole rows (copies and fills: GCC 12 kept the per-lane form scalar).
  constexpr size_t kRow = sizeof(float) * kLanes;
  for (int c = 0; c < 3; ++c) {
    std::memcpy(block.position[c], pos[c], kRow);
    if (flip) {
      for (int lane = 0; lane < kLanes; ++lane) block.vertex_normal[c][lane] = -vn[c][lane];
    } else {
      std::memcpy(block.vertex_normal[c], vn[c], kRow);
    }
    std::memcpy(block.normal[c], block.vertex_normal[c], kRow);
    std::fill_n(block.albedo[c], kLanes, albedo[c]);
    std::fill_n(block.self_illum_texel[c], kLanes, 1.0f);
  }
  for (int c = 0; c < 4; ++c) std::fill_n(block.material_texel[c], kLanes, 1.0f);
  std::fill_n(block.occlusion, kLanes, 1.0f);
  std::memcpy(block.prt_ratio, prt[0], kRow);
  std::memcpy(block.specular_occlusion, prt[1], kRow);
  std::memcpy(block.light_visibility, prt[2], kRow);
  std::fill_n(albedo_alpha, kLanes, 1.0f);
  if (textures.normal && params.normal_texture != nullptr) {  // normal mapping: the per-quad path
    for (int quad = 0; quad < kLanes / 4; ++quad) {
      if (((live >> (quad * 4)) & 0xFu) == 0) continue;
      MaterialSurface surfaces[4];
      LayeredMaterialQuadSurfaces(params, in, quad, eye, two_sided, textures, surfaces,
                                  albedo_alpha + quad * 4);
      for (int i = 0; i < 4; ++i) block.Set(quad * 4 + i, params, surfaces[i]);
    }
    return;
  }
  // LayeredMaterialQuadSurfaces' texture sampling without the normal map, per live quad.
  const bool albedo_tex = textures.albedo && params.albedo_texture != nullptr;
  const bool material_tex = block.has_material_texel;
  const bool occlusion_tex = textures.lighting && textures.occlusion && params.occlusion_texture != nullptr;
  const bool emissive_tex = textures.lighting && textures.emissive && params.emissive_texture != nullptr;
  if (!albedo_tex && !material_tex && !occlusion_tex && !emissive_tex) return;
  for (int quad = 0; quad < kLanes / 4; ++quad) {
    if (((live >> (quad * 4)) & 0xFu) == 0) continue;
    glm::vec2 uv[4];
    xs::formats::Float4 texels[4] = {};
    if (albedo_tex) {
      SampleMaterialQuad(*params.albedo_texture, params.albedo_sampler, in, params.albedo_uv, quad, uv,
                         texels);
      for (int i = 0; i < 4; ++i) {
        const glm::vec3 a = params.albedo * Rgb(texels[i]);
        for (int c = 0; c < 3; ++c) block.albedo[c][quad * 4 + i] = a[c];
        if (params.albedo_texture_alpha) albedo_alpha[quad * 4 + i] = texels[i][3];
      }
    }
    if (material_tex) {
      SampleMaterialQuad(*params.material_texture, params.material_sampler, in, params.material_uv, quad, uv,
                         texels);
      for (int i = 0; i < 4; ++i)
        for (int c = 0; c < 4; ++c) block.material_texel[c][quad * 4 + i] = texels[i][c];
    }
    if (occlusion_tex) {
      SampleMaterialQuad(*params.occlusion_texture, params.occlusion_sampler, in, params.occlusion_uv, quad,
                         uv, texels);
      for (int i = 0; i < 4; ++i)  // glTF: 1 + strength · (R − 1)
        block.occlusion[quad * 4 + i] = 1.0f + params.occlusion_strength * (texels[i][0] - 1.0f);
    }
    if (emissive_tex) {
      SampleMaterialQuad(*params.emissive_texture, params.emissive_sampler, in, params.emissive_uv, quad, uv,
                         texels);
      for (int i = 0; i < 4; ++i)
        for (int c = 0; c < 3; ++c) block.self_illum_texel[c][quad * 4 + i] = texels[i][c];
    }
  }
}

MaterialSurface LayeredMaterialShader::LaneSurface(const raster::PixelInputs& in, int lane) const {
  return UnpackLaneSurface(in, lane, eye, two_sided);
}

void LayeredMaterialShader::Shade(const raster::PixelInputs& in, raster::PixelOutputs& out) const {
  const int targets = color_outputs < 1 ? 1 : (color_outputs > 2 ? 2 : color_outputs);
  const bool gb_albedo = gbuffer.albedo != nullptr, gb_normal = gbuffer.normal != nullptr;
  QuadTextureSet set;
  set.albedo = !gb_albedo;
  set.normal = !gb_normal;
  // Textures whose terms are off give the same result unsampled: occlusion multiplies only the indirect
  // terms (SH diffuse, area specular, environment), emissive only self-illumination (material.h).
  bool sh_zero = true;
  for (const glm::vec3& c : lighting.sh) sh_zero = sh_zero && c == glm::vec3(0.0f);
  set.occlusion =
      !sh_zero || lighting.area_tables != nullptr || lighting.environment != nullptr || lightmap != nullptr;
  set.emissive = params.self_illum_intensity != 0.0f;
  if ((lightmap == nullptr || lightmap->ShippedLayout()) && MaterialLanesSupported(params)) {
    // On lanes (material_lanes.h), live lanes.
    const uint32_t live = in.live_mask;
    MaterialSurfaceBlock block;
    block.decode_gbuffer_normal = gb_normal;
    float albedo_alpha[raster::kBlockLanes];
    LayeredMaterialBlockSurfaces(params, in, live, eye, two_sided, set, block, albedo_alpha);
    if (lightmap != nullptr) {  // the light-map texel at uv1 (lightmap_sampling.h)
      const auto& uv = in.varyings[kLayeredMaterialUvVarying];
      block.lightmap = true;
      lightmap->SampleBlock(uv[2], uv[3], live, block);
    }
    if (gb_albedo && gb_normal) {
      GBufferBlockAlbedoNormal(gbuffer, in.x_px, in.y_px, live, block.albedo, block.normal);
    } else {
      if (gb_albedo) GBufferBlockRgb(*gbuffer.albedo, in.x_px, in.y_px, live, block.albedo);
      if (gb_normal) GBufferBlockRgb(*gbuffer.normal, in.x_px, in.y_px, live, block.normal);
    }
    float rgb[3][raster::kBlockLanes];
    EvaluateLayeredMaterialBlock(params, MaterialLightingRef::Of(lighting), block, live, rgb);
    for (int t = 0; t < targets; ++t) {
      for (int lane = 0; lane < raster::kBlockLanes; ++lane) {
        out.color[t][0][lane] = rgb[0][lane];
        out.color[t][1][lane] = rgb[1][lane];
        out.color[t][2][lane] = rgb[2][lane];
        out.color[t][3][lane] = alpha * albedo_alpha[lane];
      }
    }
    return;
  }
  for (int quad = 0; quad < raster::kBlockLanes / 4; ++quad) {
    MaterialSurface surfaces[4];
    float albedo_alpha[4];
    LayeredMaterialQuadSurfaces(params, in, quad, eye, two_sided, set, surfaces, albedo_alpha);
    for (int i = 0; i < 4; ++i) {
      const int lane = quad * 4 + i;
      MaterialSurface& s = surfaces[i];
      if (gb_albedo)
        s.complete_albedo = glm::vec3(GBufferTexel(*gbuffer.albedo, in.x_px[lane], in.y_px[lane]));
      if (gb_normal)
        s.normal = DecodeGBufferNormal(glm::vec3(GBufferTexel(*gbuffer.normal, in.x_px[lane], in.y_px[lane])),
                                       s.vertex_normal);
      if (lightmap != nullptr) {  // the light-map texel at uv1 (lightmap_sampling.h)
        const auto& uv = in.varyings[kLayeredMaterialUvVarying];
        s.lightmap = lightmap->Sample(uv[2][lane], uv[3][lane]);
      }
      const glm::vec3 c = EvaluateLayeredMaterial(params, lighting, s);
      const float a = alpha * albedo_alpha[i];
      for (int t = 0; t < targets; ++t) {
        out.color[t][0][lane] = c.r;
        out.color[t][1][lane] = c.g;
        out.color[t][2][lane] = c.b;
        out.color[t][3][lane] = a;
      }
    }
  }
}

}  // namespace xs::shaders
