#include "shaders_cpp/math/lightmap_decode.h"

#include <cstdio>
#include <cstdlib>

namespace xs::shaders {

namespace {

glm::vec4 ToVec4(const formats::Float4& texel) { return {texel[0], texel[1], texel[2], texel[3]}; }

const raster::Texture& Checked(const raster::Texture* texture, const char* what) {
  if (texture == nullptr) {
    std::fprintf(stderr, "SampleLightmapLinearDominant: texture %s is null\n", what);
    std::abort();
  }
  return *texture;
}

}  // namespace

glm::vec3 SampleLuvwCoefficient(const raster::Texture& a, const raster::Texture& b,
                                const raster::SamplerState& sampler, float u, float v, float lod,
                                float range) {
  // Filter first (the texture unit), decode after: Halo's TFETCH_3D of both slices, then decode_bpp16_luvw.
  const glm::vec4 texel_a = ToVec4(raster::SampleLevel(a, sampler, u, v, lod));
  const glm::vec4 texel_b = ToVec4(raster::SampleLevel(b, sampler, u, v, lod));
  return DecodeLuvw(texel_a, texel_b, range);
}

LightmapTexelLinearDominantf SampleLightmapLinearDominant(const CompressedLightmapLinearDominant& map,
                                                          const raster::SamplerState& sampler, float u,
                                                          float v, float lod) {
  static constexpr const char* kNames[4][2] = {{"linear_a[0]", "linear_b[0]"},
                                               {"linear_a[1]", "linear_b[1]"},
                                               {"linear_a[2]", "linear_b[2]"},
                                               {"linear_a[3]", "linear_b[3]"}};
  LightmapTexelLinearDominantf texel;
  for (std::size_t k = 0; k < 4; ++k) {
    texel.linear[k] =
        SampleLuvwCoefficient(Checked(map.linear_a[k], kNames[k][0]), Checked(map.linear_b[k], kNames[k][1]),
                              sampler, u, v, lod, map.range[k]);
  }
  texel.dominant_intensity =
      SampleLuvwCoefficient(Checked(map.intensity_a, "intensity_a"), Checked(map.intensity_b, "intensity_b"),
                            sampler, u, v, lod, map.range[4]);
  return texel;
}

}  // namespace xs::shaders
