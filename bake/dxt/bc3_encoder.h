// A DXT5 (BC3) block encoder that encodes against the decoder the texture unit uses. Owns: the choice of
// colour endpoints (cluster fit over the principal axis, then an exact-palette local search), the alpha
// endpoints (both the 8- and the 6-interpolant codebooks, each searched around the value range, the better
// kept), index selection against the exact decoded palette, and whole images (edge blocks padded by
// clamping). Does not own: the block layout and palette rules (xenos_formats/texture_blocks.h, which decodes
// what this writes), files (bake/dxt/dds_file.h), or what the channels mean (the light-map layout).
//
// Why not libsquish or stb_dxt: both interpolate palette entries 2 and 3 as the D3D10 "ideal" (2c0 + c1)/3
// in floating point and choose indices against that, while the Xenos texture unit as Xenia models it
// truncates (xenos_formats/texture_blocks.h `Bc1PaletteRounding`, docs/evidence/xenos.md §6): the best block
// for one decoder is not the best for the other. The error here is measured with the decoder's own palette.
// Both remain the test and benchmark references (docs/evidence/bake_report.md §3).
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "xenos_formats/texture_blocks.h"

namespace xs::bake {

struct Bc3EncodeOptions {
  // The decoder rule the encoder optimises for; must match the rule the blocks are decoded with.
  formats::Bc1PaletteRounding rounding = formats::Bc1PaletteRounding::kXeniaFloorThirds;
  // Rounds of the exact-palette local search on the colour endpoints (0 = cluster fit + rounding only).
  int colour_refine_rounds = 8;
  // Half-width, in 8-bit codes, of the alpha endpoint search around each candidate pair (bc3_encoder.cpp).
  int alpha_search_radius = 2;
};

// The 8 bytes of a BC4 (DXT5 alpha) block for 16 values: a0, a1, then 48 bits of 3-bit indices, texel 0 in
// the lowest bits. Tries a0 > a1 (8 entries) and a0 <= a1 (6 entries + exact 0 and 255), keeps the lower
// sum of squared errors (the 8-entry block on a tie).
std::array<uint8_t, 8> EncodeBc4Block(std::span<const uint8_t, 16> values, int search_radius = 2);

// The 8 bytes of a 4-colour BC1 block (as used inside DXT3/DXT5): colour0, colour1 (5:6:5, little-endian),
// then 32 bits of 2-bit indices. The alpha of `texels` is ignored.
std::array<uint8_t, 8> EncodeBc1ColourBlock(std::span<const formats::Rgba8, 16> texels,
                                            const Bc3EncodeOptions& options);

// One DXT5 block: the BC4 alpha block (bytes 0-7), then the BC1 colour block (bytes 8-15).
std::array<uint8_t, 16> EncodeBc3Block(std::span<const formats::Rgba8, 16> texels,
                                       const Bc3EncodeOptions& options = {});

// Sum over the block of the squared 8-bit error of every channel (r, g, b, a) after decoding `block` with
// `rounding` (texture_blocks.h DecodeDxt5Block): the measure the encoder minimises.
uint64_t Bc3BlockSquaredError(std::span<const uint8_t, 16> block, std::span<const formats::Rgba8, 16> texels,
                              formats::Bc1PaletteRounding rounding);

// A whole image (row-major, `width` × `height` texels, both > 0): blocks in row-major order, 16 bytes each,
// ceil(width/4) × ceil(height/4) of them; texels past the right or bottom edge repeat the last column / row.
// Blocks are encoded in parallel (TBB); each block depends only on its texels, so the bytes do not depend on
// the thread count.
std::vector<uint8_t> EncodeBc3Image(std::span<const formats::Rgba8> texels, int width, int height,
                                    const Bc3EncodeOptions& options = {});

// The inverse for tests and tools: decodes the blocks of EncodeBc3Image's layout back to `width` × `height`.
std::vector<formats::Rgba8> DecodeBc3Image(
    std::span<const uint8_t> blocks, int width, int height,
    formats::Bc1PaletteRounding rounding = formats::Bc1PaletteRounding::kXeniaFloorThirds);

}  // namespace xs::bake
