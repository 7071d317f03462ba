// Decoded texels: every texel of every level of a texture as the filter sees it (FetchTexel: signs, gamma
// unless deferred, replication; no exp_adjust), made once when the texture is final, so that sampling reads
// four floats instead of decoding codes (and, for block formats, a whole block) per tap. Owns: the table,
// PrepareDecodedTexels and the rule that says when a table still belongs to a texture. Does not own: the
// decode itself (texture_format.h, texture.h FetchTexel, which build the table), sampling (texture.h).
// A table is a cache of a pure function, FetchTexel(texture, face, level, x, y, defer_gamma), so sampling
// through it gives the same bits as without it. It cannot go stale silently: it records what it was made
// from (format, dimension, signs, BC1 rounding, the gamma model, and per level the size and the address and
// length of the bytes), and sampling uses a level's table only while all of that still matches; otherwise it
// decodes as before. So a changed format or sign, a replaced level, and a copy of the texture (whose levels
// are new allocations) all fall back. Not detected: writing into a level's bytes in place after preparing —
// prepare after the texture is final (moving a Texture keeps its tables valid).
// Two forms, by format. Formats whose components are all 8-bit fixed point (k_8, k_8_8, k_8_8_8_8 and the
// block formats DXT1/2_3/4_5, DXN, DXT5A, CTX1) keep each texel's four output codes (blocks decoded,
// replication applied) in 4 bytes and one 256-entry value table per output component (sign mode and gamma
// applied): the same value, read as table[c][code]. Memory: 4 bytes per texel (1x an 8_8_8_8 texture, 4x
// DXT4_5, 8x DXT1) plus 4 KB. The other formats keep the four floats: 16 bytes per texel (2x
// 16_16_16_16_FLOAT, 4x 2_10_10_10 and 7e3, 1x 32_32_32_32_FLOAT). A full mip chain adds a third. Shared by
// copies of the shared_ptr.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "raster/texture.h"

namespace xs::raster {

struct alignas(16) DecodedTexel {
  std::array<float, 4> c;
};

struct DecodedLevel {
  uint32_t width_px = 0;
  uint32_t height_px = 0;
  const uint8_t* source = nullptr;  // TextureLevel::bytes.data() and .size() when this was decoded
  std::size_t source_size = 0;
  // Row-major, width_px * height_px, one of the two by DecodedTexels::byte_codes:
  std::vector<DecodedTexel> texels;  // the values
  std::vector<uint32_t> codes;       // output component c's 8-bit code in bits 8c .. 8c + 7
};

struct DecodedTexels {
  TextureFormat format = TextureFormat::k_8_8_8_8;
  TextureDimension dimension = TextureDimension::k2D;
  std::array<TextureSign, 4> signs{};
  formats::Bc1PaletteRounding bc1_rounding = formats::Bc1PaletteRounding::kXeniaFloorThirds;
  bool defer_gamma = false;  // the TextureUnitModel::gamma_after_filter it was decoded for
  bool any_model = false;    // no fixed component under kGamma: the texels are the same for both models
  std::vector<std::vector<DecodedLevel>> faces;  // faces[face][level], as Texture::faces
  bool byte_codes = false;  // levels keep codes; value of output c = code_values[c][code]
  std::array<std::array<float, 256>, 4> code_values{};
};

// True if every component of `format` is an 8-bit fixed-point code (the decoded form keeps codes).
bool ByteCodeFormat(TextureFormat format);

// True if a component of `format` under `signs` decodes differently when gamma is deferred.
bool DecodeDependsOnGammaModel(TextureFormat format, const std::array<TextureSign, 4>& signs);

// Decodes every texel of `texture` (checked first) for the gamma model `gamma_after_filter` and stores the
// table in texture.decoded, replacing any earlier one.
void PrepareDecodedTexels(Texture& texture, bool gamma_after_filter = false);

// The table if it was made from this texture's current format, dimension, signs and BC1 rounding for this
// gamma model, else nullptr. Levels are checked one by one with DecodedLevelFor.
const DecodedTexels* MatchingDecodedTexels(const Texture& texture, bool gamma_after_filter);

// Level (face, level) of `decoded` if it was decoded from the texture's current level, else nullptr.
inline const DecodedLevel* DecodedLevelFor(const DecodedTexels& decoded, const Texture& texture,
                                           uint32_t face, uint32_t level) {
  if (face >= decoded.faces.size() || level >= decoded.faces[face].size()) return nullptr;
  const DecodedLevel& d = decoded.faces[face][level];
  const TextureLevel& l = texture.faces[face][level];
  if (d.source != l.bytes.data() || d.source_size != l.bytes.size() || d.width_px != l.width_px ||
      d.height_px != l.height_px)
    return nullptr;
  return &d;
}

// True if sampling under `gamma_after_filter` reads the table for every level of every face.
bool DecodedTexelsUsable(const Texture& texture, bool gamma_after_filter);

}  // namespace xs::raster
