#include "shaders_cpp/pixel/light_only_shader.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "shaders_cpp/math/material_lanes.h"
#include "shaders_cpp/pixel/layered_material_shader.h"

namespace xs::shaders {
namespace {

// material.cpp's SafeNormalize.
glm::vec3 SafeNormalize(const glm::vec3& a, const glm::vec3& fallback) {
  const float len2 = glm::dot(a, a);
  return len2 > 0.0f ? glm::normalize(a) : fallback;
}

bool Finite(const glm::vec3& a) { return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z); }

}  // namespace

bool LightMissesLanes(const PunctualLight& light, DistanceAttenuation law, const float (*pos)[16],
                      uint32_t lanes) {
  if (lanes == 0 || law != DistanceAttenuation::kInverseSquareRangeWindow ||
      light.kind == PunctualLightKind::kDirectional || !(light.range_m > 0.0f))
    return false;
  // ratio = distance / range ≥ 1 makes ratio² · ratio² ≥ 1 and the window max(1 − that, 0) = 0 (rounding is
  // monotonic); the margin covers any difference in how distance rounds.
  const float limit = light.range_m * (1.0f + 1e-5f);
  for (int lane = 0; lane < 16; ++lane) {
    if (((lanes >> lane) & 1u) == 0) continue;
    const float ox = light.position.x - pos[0][lane], oy = light.position.y - pos[1][lane],
                oz = light.position.z - pos[2][lane];
    const float distance = std::sqrt((ox * ox + oy * oy) + oz * oz);
    if (!(distance >= limit)) return false;  // also NaN
  }
  return true;
}

glm::vec3 LightOnlyRadiance(const MaterialParams& params, const PunctualLight& light, DistanceAttenuation law,
                            const MaterialSurface& surface) {
  const glm::vec3 n = SafeNormalize(surface.normal, glm::vec3(0.0f, 0.0f, 1.0f));
  if (!Finite(n)) {  // the SH term is not +0 then: evaluate the whole material
    MaterialLighting lighting;
    lighting.lights = {light};
    lighting.attenuation = law;
    return EvaluateLayeredMaterial(params, lighting, surface);
  }
  const glm::vec3 vertex_n = SafeNormalize(surface.vertex_normal, n);
  const glm::vec3 v = SafeNormalize(surface.eye - surface.position, n);
  const glm::vec3 albedo =
      surface.complete_albedo ? *surface.complete_albedo : params.albedo * surface.albedo_texel;
  const EffectiveMaterialCoefficients k = ApplyMaterialTexture(params, surface);
  const glm::vec3 f0 = params.fresnel_color + (albedo - params.fresnel_color) * k.albedo_blend;
  const float inv_pi = static_cast<float>(std::numbers::inv_pi);
  const bool specular_on = k.specular_coefficient != 0.0f;

  // The SH diffuse of zero coefficients: max(+0, 0)/π = +0, times the PRT ratio and occlusion.
  const glm::vec3 indirect_diffuse = glm::vec3(0.0f) * (surface.prt_ratio * surface.occlusion);

  // material.cpp's loop body for the one light; its sums start at +0.
  const LightSample sample = EvaluatePunctualLight(light, surface.position, law);
  const glm::vec3 direct_diffuse =
      glm::vec3(0.0f) + sample.irradiance * (std::max(glm::dot(n, sample.to_light), 0.0f) * inv_pi);
  glm::vec3 analytic(0.0f);
  if (specular_on) {
    if (params.punctual_specular == PunctualSpecularModel::kSimpleLightPhong)
      analytic += f0 * SimpleLightSpecular(n, v, sample, k.roughness);
    else
      analytic += CookTorranceLightRadiance(n, vertex_n, v, sample, k.roughness, f0, params.cook_torrance);
  }
  const glm::vec3 diffuse =
      (k.diffuse_coefficient * albedo) * (indirect_diffuse + direct_diffuse * surface.light_visibility);
  glm::vec3 specular(0.0f);
  if (specular_on) {  // the area specular is +0 without tables
    specular = k.specular_coefficient *
               (analytic * (surface.light_visibility * params.analytical_contribution) +
                glm::vec3(0.0f) * (surface.occlusion * params.area_contribution)) *
               surface.specular_occlusion;
  }
  const glm::vec3 environment(0.0f);  // no environment map
  const glm::vec3 self_illum =
      params.self_illum_color * surface.self_illum_texel * params.self_illum_intensity;
  return params.exposure * (((diffuse + specular) + environment) + self_illum);
}

void LightOnlyShader::Shade(const raster::PixelInputs& in, raster::PixelOutputs& out) const {
  for (int c = 0; c < 4; ++c)
    for (int lane = 0; lane < raster::kBlockLanes; ++lane) out.color[0][c][lane] = 0.0f;
  // Only the material texture: albedo and normal come from the G-buffer, occlusion scales only the absent
  // indirect terms and the emissive texture only self-illumination (material.h).
  QuadTextureSet set;
  set.albedo = false;
  set.normal = false;
  set.occlusion = false;
  set.emissive = false;
  if (MaterialLanesSupported(params)) {  // on lanes: the full material with zero SH (header comment)
    const uint32_t live = in.live_mask;
    if (params.self_illum_intensity == 0.0f &&
        LightMissesLanes(light, attenuation, in.varyings[kLayeredMaterialPositionVarying], live)) {
      for (int lane = 0; lane < raster::kBlockLanes; ++lane)  // out of reach (header comment): rgb +0
        if ((live & (1u << lane)) != 0) out.color[0][3][lane] = alpha;
      return;
    }
    MaterialSurfaceBlock block;
    block.decode_gbuffer_normal = true;
    float albedo_alpha[raster::kBlockLanes];
    LayeredMaterialBlockSurfaces(params, in, live, eye, two_sided, set, block, albedo_alpha);
    GBufferBlockAlbedoNormal(gbuffer, in.x_px, in.y_px, live, block.albedo, block.normal);
    static const ShRgb9f kZeroSh{};
    MaterialLightingRef lighting;
    lighting.sh = &kZeroSh;
    lighting.lights = std::span<const PunctualLight>(&light, 1);
    lighting.attenuation = attenuation;
    float rgb[3][raster::kBlockLanes];
    EvaluateLayeredMaterialBlock(params, lighting, block, live, rgb);
    for (int lane = 0; lane < raster::kBlockLanes; ++lane) {
      if ((live & (1u << lane)) == 0) continue;
      out.color[0][0][lane] = rgb[0][lane];
      out.color[0][1][lane] = rgb[1][lane];
      out.color[0][2][lane] = rgb[2][lane];
      out.color[0][3][lane] = alpha;
    }
    return;
  }
  for (int quad = 0; quad < raster::kBlockLanes / 4; ++quad) {
    const uint32_t live = (in.live_mask >> (quad * 4)) & 0xFu;
    if (live == 0) continue;
    MaterialSurface surfaces[4];
    float albedo_alpha[4];
    LayeredMaterialQuadSurfaces(params, in, quad, eye, two_sided, set, surfaces, albedo_alpha);
    for (int i = 0; i < 4; ++i) {
      if ((live & (1u << i)) == 0) continue;
      const int lane = quad * 4 + i;
      MaterialSurface& s = surfaces[i];
      s.complete_albedo = glm::vec3(GBufferTexel(*gbuffer.albedo, in.x_px[lane], in.y_px[lane]));
      s.normal = DecodeGBufferNormal(glm::vec3(GBufferTexel(*gbuffer.normal, in.x_px[lane], in.y_px[lane])),
                                     s.vertex_normal);
      const glm::vec3 c = LightOnlyRadiance(params, light, attenuation, s);
      out.color[0][0][lane] = c.r;
      out.color[0][1][lane] = c.g;
      out.color[0][2][lane] = c.b;
      out.color[0][3][lane] = alpha;
    }
  }
}

}  // namespace xs::shaders
