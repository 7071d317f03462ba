// Texel fetch from one level's bytes and the format names (texture_format.h).
#include "raster/texture_format.h"

namespace xs::raster {

const char* TextureFormatName(TextureFormat format) {
  switch (format) {
    case TextureFormat::k_8:
      return "k_8";
    case TextureFormat::k_8_8_8_8:
      return "k_8_8_8_8";
    case TextureFormat::k_2_10_10_10:
      return "k_2_10_10_10";
    case TextureFormat::k_8_8:
      return "k_8_8";
    case TextureFormat::k_DXT1:
      return "k_DXT1";
    case TextureFormat::k_DXT2_3:
      return "k_DXT2_3";
    case TextureFormat::k_DXT4_5:
      return "k_DXT4_5";
    case TextureFormat::k_16_16_FLOAT:
      return "k_16_16_FLOAT";
    case TextureFormat::k_16_16_16_16_FLOAT:
      return "k_16_16_16_16_FLOAT";
    case TextureFormat::k_32_FLOAT:
      return "k_32_FLOAT";
    case TextureFormat::k_32_32_32_32_FLOAT:
      return "k_32_32_32_32_FLOAT";
    case TextureFormat::k_DXN:
      return "k_DXN";
    case TextureFormat::k_DXT5A:
      return "k_DXT5A";
    case TextureFormat::k_CTX1:
      return "k_CTX1";
    case TextureFormat::k_2_10_10_10_FLOAT:
      return "k_2_10_10_10_FLOAT";
  }
  return "?";
}

namespace {

TexelCodes FromRgba8(const formats::Rgba8& t) { return {t.r, t.g, t.b, t.a}; }
TexelCodes FromRg8(const formats::Rg8& t) { return {t.r, t.g, 0, 0}; }

// Bits [first, first + count) of a little-endian 32-bit word.
uint32_t Field(uint32_t word, int first, int count) { return (word >> first) & formats::UnormMaxCode(count); }

}  // namespace

TexelCodes FetchTexelCodes(TextureFormat format, std::span<const uint8_t> bytes, uint32_t width_px,
                           uint32_t x, uint32_t y, formats::Bc1PaletteRounding rounding) {
  const TextureFormatLayout layout = TextureLayout(format);
  if (layout.Compressed()) {
    const uint32_t blocks_wide = (width_px + 3u) / 4u;
    const std::size_t offset = (std::size_t{y / 4u} * blocks_wide + x / 4u) * layout.bytes_per_block;
    const int texel = static_cast<int>((y % 4u) * 4u + x % 4u);
    const std::span<const uint8_t> block = bytes.subspan(offset, layout.bytes_per_block);
    const auto block8 = [&] { return std::span<const uint8_t, 8>(block.data(), 8); };
    const auto block16 = [&] { return std::span<const uint8_t, 16>(block.data(), 16); };
    switch (format) {
      case TextureFormat::k_DXT1:
        return FromRgba8(formats::DecodeDxt1Texel(block8(), texel, rounding));
      case TextureFormat::k_DXT2_3:
        return FromRgba8(formats::DecodeDxt3Texel(block16(), texel, rounding));
      case TextureFormat::k_DXT4_5:
        return FromRgba8(formats::DecodeDxt5Texel(block16(), texel, rounding));
      case TextureFormat::k_DXN:
        return FromRg8(formats::DecodeDxnTexel(block16(), texel));
      case TextureFormat::k_CTX1:
        return FromRg8(formats::DecodeCtx1Texel(block8(), texel));
      case TextureFormat::k_DXT5A:
        return {formats::DecodeDxt5aTexel(block8(), texel), 0, 0, 0};
      default:
        return {};
    }
  }
  const std::size_t offset = (std::size_t{y} * width_px + x) * layout.bytes_per_block;
  switch (format) {
    case TextureFormat::k_8:
      return {bytes[offset], 0, 0, 0};
    case TextureFormat::k_8_8:
      return {bytes[offset], bytes[offset + 1], 0, 0};
    case TextureFormat::k_8_8_8_8:
      return {bytes[offset], bytes[offset + 1], bytes[offset + 2], bytes[offset + 3]};
    case TextureFormat::k_2_10_10_10:
    case TextureFormat::k_2_10_10_10_FLOAT: {
      const uint32_t word = formats::LoadLe32(bytes, offset);
      return {Field(word, 0, 10), Field(word, 10, 10), Field(word, 20, 10), Field(word, 30, 2)};
    }
    case TextureFormat::k_16_16_FLOAT:
      return {formats::LoadLe16(bytes, offset), formats::LoadLe16(bytes, offset + 2), 0, 0};
    case TextureFormat::k_16_16_16_16_FLOAT:
      return {formats::LoadLe16(bytes, offset), formats::LoadLe16(bytes, offset + 2),
              formats::LoadLe16(bytes, offset + 4), formats::LoadLe16(bytes, offset + 6)};
    case TextureFormat::k_32_FLOAT:
      return {formats::LoadLe32(bytes, offset), 0, 0, 0};
    case TextureFormat::k_32_32_32_32_FLOAT:
      return {formats::LoadLe32(bytes, offset), formats::LoadLe32(bytes, offset + 4),
              formats::LoadLe32(bytes, offset + 8), formats::LoadLe32(bytes, offset + 12)};
    default:
      return {};
  }
}

}  // namespace xs::raster
