// The texture unit every shader samples through: a Texture value (2D or cube, a mip chain of raw bytes in a
// TextureFormat, sign modes, exp_adjust, BC1 palette rule), builders with box-filtered mips, and sampling —
// explicit-LOD, and 2x2 quads that derive their LOD from lane differences. Owns: the Texture type, the
// filter and its order of operations. Does not own: texel decode (texture_format.h), addressing, LOD and
// face-selection rules (sampler.h), block layouts (xenos_formats/texture_blocks.h).
// Per sample: select levels (sampler.h) -> per level, decode each tap (sign modes, gamma unless deferred,
// replication; a border tap is border_color, a filter input like any texel, so the later steps apply to it
// too) and filter -> blend levels -> gamma if gamma_after_filter -> multiply by 2^exp_adjust (as Xenia: after
// filtering; exact unless it over/underflows).
// Filter, per component in binary32 without FMA: top = t00 + (t10 - t00) * wx; bottom = t01 + (t11 - t01) *
// wx; bilinear = top + (bottom - top) * wy; trilinear = a + (b - a) * w. A constant image filters to itself.
// Everything is a pure function of its arguments: thread-safe and independent of call order.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "raster/sampler.h"
#include "raster/texture_format.h"
#include "xenos_formats/rt_pixel_codec.h"
#include "xenos_formats/texture_blocks.h"

namespace xs::raster {

struct DecodedTexels;  // raster/decoded_texels.h

// xenos.h DataDimension numbering (k2DOrStacked = 1, kCube = 3); 1D and 3D are not modelled.
enum class TextureDimension : uint8_t { k2D = 1, kCube = 3 };

struct TextureLevel {
  uint32_t width_px = 0;
  uint32_t height_px = 0;
  // Row-major texels (rows of 4x4 blocks for block formats, ceil(w/4) x ceil(h/4) blocks), little-endian, as
  // after the fetch constant's endian swap (texture_blocks.h ApplyTextureEndianSwap); no tiling.
  std::vector<uint8_t> bytes;
};

struct Texture {
  TextureFormat format = TextureFormat::k_8_8_8_8;
  TextureDimension dimension = TextureDimension::k2D;
  std::array<TextureSign, 4> signs{};  // per stored component X, Y, Z, W (texture_format.h EffectiveSign)
  int32_t exp_adjust = 0;              // fetch constant dword 3 bits 13-18, signed: -32 .. 31
  formats::Bc1PaletteRounding bc1_rounding = formats::Bc1PaletteRounding::kXeniaFloorThirds;
  // faces[face][level]: one face for 2D, six in CubeFace order for cubes; every face has the same chain,
  // level l of size max(1, w >> l) x max(1, h >> l).
  std::vector<std::vector<TextureLevel>> faces;
  // Optional decoded texels (decoded_texels.h PrepareDecodedTexels): sampling reads them while they match
  // this texture, else decodes the bytes; the same bits either way.
  std::shared_ptr<const DecodedTexels> decoded;

  uint32_t WidthPx() const { return faces.front().front().width_px; }
  uint32_t HeightPx() const { return faces.front().front().height_px; }
  uint32_t LevelCount() const { return static_cast<uint32_t>(faces.front().size()); }
};

// Levels of a full chain down to 1 x 1: floor(log2(max(w, h))) + 1.
uint32_t FullMipLevelCount(uint32_t width_px, uint32_t height_px);
// Bytes of one level: texels (or blocks) times bytes per texel (or block).
uint64_t LevelSizeBytes(TextureFormat format, uint32_t width_px, uint32_t height_px);
// Aborts with a message if sizes, byte counts, face count, exp_adjust or level chain are inconsistent.
void CheckTexture(const Texture& texture);

// --- Builders
// --------------------------------------------------------------------------------------------------

// Mips by a 2x2 box filter: level l+1 texel (x, y) averages level l texels (2x + {0,1}, 2y + {0,1}) with the
// coordinates clamped to the level (so an odd last row/column is dropped, and a 1-wide axis averages a texel
// with itself).
//   RGBA8: (a + b + c + d + 2) >> 2 per 8-bit code (round half up), from the previous level's codes.
//   float: ((a + b) + (c + d)) * 0.25 in binary32, from the previous level's float values (not the
//          quantised ones); each level is then encoded to the format on its own.
std::vector<uint8_t> BoxDownsampleRgba8(std::span<const uint8_t> rgba8, uint32_t width_px,
                                        uint32_t height_px);
std::vector<float> BoxDownsampleF32(std::span<const float> rgba, uint32_t width_px, uint32_t height_px);

// Float RGBA texels (4 floats per texel, row-major) -> one level's bytes. Uncompressed formats only (there is
// no block encoder). Unorm: EncodeUnormF32MulAddTrunc; 7e3: EncodeXeniaShiftThenRne; fp16: XenosHalf::Encode
// with the XenosUnknowns defaults (IEEE 65504 range, nearest even); fp32: the bits. Codes are written
// unsigned; set Texture::signs afterwards to read them another way. Formats with fewer components take the
// first ones.
std::vector<uint8_t> EncodeLevelF32(TextureFormat format, std::span<const float> rgba, uint32_t width_px,
                                    uint32_t height_px);

// A k_8_8_8_8 texture from RGBA8 codes, with the full mip chain if `mips`.
Texture MakeTexture2DFromRgba8(std::span<const uint8_t> rgba8, uint32_t width_px, uint32_t height_px,
                               bool mips);
// A texture of an uncompressed `format` from float RGBA, with the full mip chain if `mips`.
Texture MakeTexture2DFromF32(TextureFormat format, std::span<const float> rgba, uint32_t width_px,
                             uint32_t height_px, bool mips);
// A cube of square faces (CubeFace order) from float RGBA.
Texture MakeCubeFromF32(TextureFormat format, const std::array<std::span<const float>, 6>& faces_rgba,
                        uint32_t size_px, bool mips);
// A texture from given levels (e.g. DXT blocks); checked.
Texture MakeTexture2DFromLevels(TextureFormat format, std::vector<TextureLevel> levels);
Texture MakeCubeFromLevels(TextureFormat format, std::vector<std::vector<TextureLevel>> faces);

// --- Sampling
// --------------------------------------------------------------------------------------------------

// Texel (x, y) of one level as the filter sees it (signs, gamma unless deferred, replication), without
// exp_adjust; x, y must be inside the level.
std::array<float, 4> FetchTexel(const Texture& texture, uint32_t face, uint32_t level, uint32_t x, uint32_t y,
                                bool defer_gamma);

// 2D sample at an explicit LOD (SampleLevel / tfetch with a given LOD); sampler.lod_bias is added.
formats::Float4 SampleLevel(const Texture& texture, const SamplerState& sampler, float u, float v, float lod);
// Cube sample at an explicit LOD along direction (x, y, z) (SelectCubeFace). Faces are sampled on their own:
// addressing applies within the face and filters never cross into a neighbour face (D3D9-style, not
// seamless; whether Xenos filters across cube edges is [unknown]).
formats::Float4 SampleCubeLevel(const Texture& texture, const SamplerState& sampler, float x, float y,
                                float z, float lod);

// A 2x2 quad, lanes 0 = top-left, 1 = top-right, 2 = bottom-left, 3 = bottom-right. Lane i's LOD =
// LodFromRhoSquared(FootprintSquared(...)) of its derivatives (sampler.model.derivatives: fine by default,
// as raster/shader.h), plus `bias` (the instruction's) and sampler.lod_bias.
void SampleQuad(const Texture& texture, const SamplerState& sampler, const float u[4], const float v[4],
                float bias, formats::Float4 out[4]);
// Cube quad: lane i's derivatives of the direction are projected onto the face lane i's direction selects
// (the derivative of u = (sc / |ma| + 1) / 2 by the quotient rule, at lane i:
// du = 0.5 * ((dsc * |ma| - sc * d|ma|) / (ma * ma)), likewise dv), scaled by the face size; each lane then
// samples its own face.
void SampleCubeQuad(const Texture& texture, const SamplerState& sampler, const float x[4], const float y[4],
                    const float z[4], float bias, formats::Float4 out[4]);

}  // namespace xs::raster
