// The decoded-texel table (decoded_texels.h).
#include "raster/decoded_texels.h"

#include <algorithm>

namespace xs::raster {

bool DecodeDependsOnGammaModel(TextureFormat format, const std::array<TextureSign, 4>& signs) {
  for (int c = 0; c < 4; ++c) {
    if (EffectiveKind(format, c) == ComponentKind::kFixed &&
        EffectiveSign(format, signs, c) == TextureSign::kGamma)
      return true;
  }
  return false;
}

bool ByteCodeFormat(TextureFormat format) {
  const TextureFormatLayout layout = TextureLayout(format);
  for (int c = 0; c < layout.component_count; ++c)
    if (layout.kinds[c] != ComponentKind::kFixed || layout.bits[c] != 8) return false;
  return layout.component_count > 0;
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
  const TextureFormatLayout layout = TextureLayout(texture.format);
  // The stored component output c replicates (texture_format.h DecodeTexelCodes); every format has one.
  std::array<std::size_t, 4> source{};
  for (int c = 0; c < 4; ++c)
    source[static_cast<std::size_t>(c)] =
        static_cast<std::size_t>(std::clamp(c, 0, layout.component_count - 1));
  decoded->byte_codes = ByteCodeFormat(texture.format);
  if (decoded->byte_codes) {
    // DecodeTexelCodes of an 8-bit fixed component: FixedComponentF32 of its code under its sign.
    for (int c = 0; c < 4; ++c)
      for (uint32_t k = 0; k < 256; ++k)
        decoded->code_values[c][k] =
            FixedComponentF32(k, 8, texture.signs[source[static_cast<std::size_t>(c)]], gamma_after_filter);
  }
  for (uint32_t f = 0; f < texture.faces.size(); ++f) {
    for (uint32_t l = 0; l < texture.faces[f].size(); ++l) {
      const TextureLevel& level = texture.faces[f][l];
      DecodedLevel d;
      d.width_px = level.width_px;
      d.height_px = level.height_px;
      d.source = level.bytes.data();
      d.source_size = level.bytes.size();
      const std::size_t count = std::size_t{level.width_px} * level.height_px;
      if (decoded->byte_codes) {
        d.codes.resize(count);
        for (uint32_t y = 0; y < level.height_px; ++y) {
          for (uint32_t x = 0; x < level.width_px; ++x) {
            const TexelCodes codes =
                FetchTexelCodes(texture.format, level.bytes, level.width_px, x, y, texture.bc1_rounding);
            uint32_t packed = 0;
            for (int c = 0; c < 4; ++c)
              packed |= (codes[source[static_cast<std::size_t>(c)]] & 0xFFu) << (8 * c);
            d.codes[std::size_t{y} * level.width_px + x] = packed;
          }
        }
      } else {
        d.texels.resize(count);
        for (uint32_t y = 0; y < level.height_px; ++y)
          for (uint32_t x = 0; x < level.width_px; ++x)
            d.texels[std::size_t{y} * level.width_px + x].c =
                FetchTexel(texture, f, l, x, y, gamma_after_filter);
      }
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
