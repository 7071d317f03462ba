// Runtime side of Halo 3's prefiltered environment map (docs/evidence/halo3.md §4.4; [H3SRC]
// `environment_mapping.fx`, reference only). Owns: the explicit LOD = 4·roughness·env_roughness_scale, the
// reflected view, the RGBM ×256 decode (rgb·a·256), and the optional scaling by the SH area-specular level
// ("low_frequency_specular_color" = sh_glossy·AO·tint floored at 0.001, docs/evidence/halo3.md §4.4). Does
// not own: the prefilter (bake/envmap_prefilter.h), the cube sampler (raster/texture.h SampleCubeLevel), the
// SH glossy integral (area_specular.h), the blend of Halo's two dynamic cube maps, the PC gradient-LOD max,
// the specular reflectance and environment tint multipliers (the caller applies them).
#pragma once

#include <optional>

#include <glm/glm.hpp>

#include "raster/texture.h"

namespace xs::shaders {

// Floor of the SH glossy level the shipped shader multiplies the cube map by (docs/evidence/halo3.md §4.4).
inline constexpr float kEnvmapMinLowFrequencySpecular = 0.001f;
// RGBM range (docs/evidence/halo3.md §4.4: "decoded as rgb·a·256").
inline constexpr float kEnvmapRgbmRange = 256.0f;

enum class EnvmapEncoding : uint8_t {
  kLinear,   // float (or unorm) rgb as stored
  kRgbm256,  // rgb·a·256
};

struct EnvmapSampleOptions {
  float env_roughness_scale = 1.0f;
  EnvmapEncoding encoding = EnvmapEncoding::kLinear;
  // If set: the cube sample is multiplied by max(level, 0.001) per channel, where level is the caller's
  // sh_glossy·AO·tint (the SH integral supplies the level, the cube map the shape).
  std::optional<glm::vec3> sh_glossy_level;
};

// LOD = 4·roughness·scale (docs/evidence/halo3.md §4.4). Negative or NaN inputs give 0; monotonic
// non-decreasing in roughness for scale > 0.
constexpr float EnvmapLod(float roughness, float env_roughness_scale) {
  const float lod = 4.0f * roughness * env_roughness_scale;
  return lod > 0.0f ? lod : 0.0f;
}

// Reflected view R = 2(N·V)N − V, V pointing from the surface to the eye; unit n and v.
inline glm::vec3 EnvmapReflect(const glm::vec3& n, const glm::vec3& v) {
  return 2.0f * glm::dot(n, v) * n - v;
}

// Decodes one filtered texel per `encoding`. For RGBM the texture unit filters rgb and a separately, so a
// filtered decode is filter(rgb)·filter(a)·256, not filter(rgb·a·256): exact for point sampling and for
// neighbours with equal a (as any RGBM-in-RGBA8 sampler, Halo's included).
inline glm::vec3 DecodeEnvmapTexel(const xs::formats::Float4& texel, EnvmapEncoding encoding) {
  const glm::vec3 rgb(texel[0], texel[1], texel[2]);
  return encoding == EnvmapEncoding::kRgbm256 ? rgb * (texel[3] * kEnvmapRgbmRange) : rgb;
}

// Samples `cube` along the reflection of v about n at LOD = 4·roughness·scale (sampler as given; use linear
// mip and min/mag filters for a prefiltered chain) and applies the options.
inline glm::vec3 SampleEnvmap(const raster::Texture& cube, const raster::SamplerState& sampler,
                              const glm::vec3& n, const glm::vec3& v, float roughness,
                              const EnvmapSampleOptions& options = {}) {
  const glm::vec3 r = EnvmapReflect(n, v);
  const xs::formats::Float4 texel = raster::SampleCubeLevel(
      cube, sampler, r.x, r.y, r.z, EnvmapLod(roughness, options.env_roughness_scale));
  glm::vec3 color = DecodeEnvmapTexel(texel, options.encoding);
  if (options.sh_glossy_level)
    color *= glm::max(*options.sh_glossy_level, glm::vec3(kEnvmapMinLowFrequencySpecular));
  return color;
}

}  // namespace xs::shaders
