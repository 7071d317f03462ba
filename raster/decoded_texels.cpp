// The decoded-texel table (decoded_texels.h).
#include "raster/decoded_texels.h"

namespace xs::raster {

bool DecodeDependsOnGammaModel(TextureFormat format, const std::array<TextureSign, 4>& signs) {
  for (int c = 0; c < 4; ++c) {
    if (EffectiveKind(format, c) == ComponentKind::kFixed &&
        EffectiveSign(format, signs, c) == TextureSign::kGamma)
      return true;
  }
  return false;
}

void PrepareDecodedTexels(Texture& texture, bool gamma_after_filter) {
  CheckTexture(texture);
  texture.decoded.reset();  // FetchTexel below must not be served by an old table
  auto decoded = std::make_shared<DecodedTexels>();
  decoded->format = texture.format;
  decoded->dimension = texture.dimension;
  decoded->signs = texture.signs;
  decoded->bc1_rounding = texture.bc1_rounding;
  decoded->defer_gamma = gamma_after_filter;
  decoded->any_model = !DecodeDependsOnGammaModel(texture.format, texture.signs);
  decoded->faces.resize(texture.faces.size());
  for (uint32_t f = 0; f < texture.faces.size(); ++f) {
    for (uint32_t l = 0; l < texture.faces[f].size(); ++l) {
      const TextureLevel& level = texture.faces[f][l];
      DecodedLevel d;
      d.width_px = level.width_px;
      d.height_px = level.height_px;
      d.source = level.bytes.data();
      d.source_size = level.bytes.size();
      d.texels.resize(std::size_t{level.width_px} * level.height_px);
      for (uint32_t y = 0; y < level.height_px; ++y)
        for (uint32_t x = 0; x < level.width_px; ++x)
          d.texels[std::size_t{y} * level.width_px + x].c =
              FetchTexel(texture, f, l, x, y, gamma_after_filter);
      decoded->faces[f].push_back(std::move(d));
    }
  }
  texture.decoded = std::move(decoded);
}

const DecodedTexels* MatchingDecodedTexels(const Texture& texture, bool gamma_after_filter) {
  const DecodedTexels* d = texture.decoded.get();
  if (d == nullptr || d->format != texture.format || d->dimension != texture.dimension ||
      d->signs != texture.signs || d->bc1_rounding != texture.bc1_rounding ||
      d->faces.size() != texture.faces.size() || (!d->any_model && d->defer_gamma != gamma_after_filter))
    return nullptr;
  return d;
}

bool DecodedTexelsUsable(const Texture& texture, bool gamma_after_filter) {
  const DecodedTexels* d = MatchingDecodedTexels(texture, gamma_after_filter);
  if (d == nullptr) return false;
  for (uint32_t f = 0; f < texture.faces.size(); ++f) {
    if (d->faces[f].size() != texture.faces[f].size()) return false;
    for (uint32_t l = 0; l < texture.faces[f].size(); ++l)
      if (DecodedLevelFor(*d, texture, f, l) == nullptr) return false;
  }
  return true;
}

}  // namespace xs::raster
