// Xenos compressed-texture blocks, one 4x4 block in, 16 texels of 8-bit codes out: DXT1 (BC1), DXT2/3 (BC2),
// DXT4/5 (BC3), DXN (BC5), DXT5A (BC4) and CTX1. Texel i is row i / 4, column i % 4 of the block; index bits
// are read least significant first (texel 0 = top-left = lowest bits).
// Owns: the block layouts, the palette rules (the BC1 rule selectable, because the Xenos one is unknown) and
// the fetch-constant endian swap. Does not own: sign modes, gamma, exp_adjust, filtering or where a block
// sits in a texture (raster/texture.h). Input is the 8 or 16 bytes of a block as little-endian data AFTER the
// fetch constant's endian swap: guest memory holds DXT data big-endian in 16-bit units (endianness k8in16),
// so the caller applies ApplyTextureEndianSwap first (docs/evidence/xenos.md §6 "endianness ... applied
// first"). Sources: docs/evidence/xenos.md §6.1 (Xenia shaders/pixel_formats.xesli
// XeDXTColorEndpointsToBGR8In10, XeDXTOpaqueRowToRGB8, XeDXT1TransRowToRGBA8, XeDXT3FourBlocksRowToA8,
// XeDXT58StepRowToA8, XeDXT56StepRowToA8; texture_load_ctx1.cs.xesl), §6.2 (rgbcx.cpp / rgbcx.h
// bc1_approx_mode, stb_dxt.h).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>

namespace xs::formats {

inline constexpr int kBlockTexels = 16;

struct Rgba8 {
  uint8_t r = 0, g = 0, b = 0, a = 0;
  friend constexpr bool operator==(const Rgba8&, const Rgba8&) = default;
};
struct Rg8 {
  uint8_t r = 0, g = 0;
  friend constexpr bool operator==(const Rg8&, const Rg8&) = default;
};

// --- Endian swap (xenos.h Endian: fetch constant dword 1 bits 6-7)
// ---------------------------------------------

enum class TextureEndian : uint8_t { kNone = 0, k8in16 = 1, k8in32 = 2, k16in32 = 3 };

// In place. k8in16 swaps each byte pair (the usual mode for DXT data), k8in32 reverses each 4-byte group,
// k16in32 swaps the two 16-bit halves of each 4-byte group. A trailing partial unit is left untouched.
constexpr void ApplyTextureEndianSwap(TextureEndian endian, std::span<uint8_t> bytes) {
  const std::size_t n = bytes.size();
  switch (endian) {
    case TextureEndian::kNone:
      return;
    case TextureEndian::k8in16:
      for (std::size_t i = 0; i + 1 < n; i += 2) std::swap(bytes[i], bytes[i + 1]);
      return;
    case TextureEndian::k8in32:
      for (std::size_t i = 0; i + 3 < n; i += 4) {
        std::swap(bytes[i], bytes[i + 3]);
        std::swap(bytes[i + 1], bytes[i + 2]);
      }
      return;
    case TextureEndian::k16in32:
      for (std::size_t i = 0; i + 3 < n; i += 4) {
        std::swap(bytes[i], bytes[i + 2]);
        std::swap(bytes[i + 1], bytes[i + 3]);
      }
      return;
  }
}

// --- Little-endian field access
// --------------------------------------------------------------------------------

constexpr uint32_t LoadLe16(std::span<const uint8_t> bytes, std::size_t at) {
  return uint32_t{bytes[at]} | (uint32_t{bytes[at + 1]} << 8);
}
constexpr uint32_t LoadLe32(std::span<const uint8_t> bytes, std::size_t at) {
  return LoadLe16(bytes, at) | (LoadLe16(bytes, at + 2) << 16);
}
constexpr uint64_t LoadLe64(std::span<const uint8_t> bytes, std::size_t at) {
  return uint64_t{LoadLe32(bytes, at)} | (uint64_t{LoadLe32(bytes, at + 4)} << 32);
}

// --- BC1 colour
// ------------------------------------------------------------------------------------------------

// 5:6:5 endpoints -> 8 bits by bit replication: R8 = r << 3 | r >> 2, G8 = g << 2 | g >> 4
// (Xenia XeDXTColorEndpointsToBGR8In10, "similar to how Compressonator does"; rgbcx does the same).
constexpr uint32_t Expand5To8(uint32_t v) { return ((v & 31u) << 3) | ((v & 31u) >> 2); }
constexpr uint32_t Expand6To8(uint32_t v) { return ((v & 63u) << 2) | ((v & 63u) >> 4); }
constexpr Rgba8 Rgb565ToRgba8(uint32_t color565) {
  return {static_cast<uint8_t>(Expand5To8(color565 >> 11)), static_cast<uint8_t>(Expand6To8(color565 >> 5)),
          static_cast<uint8_t>(Expand5To8(color565)), 255};
}

// How palette entries 2 and 3 are interpolated from the expanded 8-bit endpoints, per channel. The Xenos rule
// is [unknown] (docs/evidence/xenos.md §6.2: no public measurement; a console capture would settle it).
//   kXeniaFloorThirds (default): floor((2c0 + c1) / 3); 3-colour midpoint floor((c0 + c1) / 2). Xenia's own
//     decoder (XeDXTOpaqueRowToRGB8 / XeDXT1TransRowToRGBA8), used for non-4-aligned textures such as many in
//     4D5307E6. This is also the D3D10 docs' "ideal" rule (rgbcx cBC1Ideal): truncating division and floor
//     are the same for the non-negative sums here, so that rule needs no separate enumerator.
//   kAmd43Over64: (43c0 + 21c1 + 32) >> 6; 3-colour (c0 + c1 + 1) >> 1 (rgbcx cBC1AMD, measured on AMD GPUs).
//   kD3D9Round: (2c0 + c1 + 1) / 3 truncating; 3-colour (c0 + c1) / 2 truncating, unrounded (rgbcx
//     cBC1IdealRound4: "matches the D3D9 docs on DXT1 ... rounds 4-color colors 2,3 (not 3-color color 2)").
// Not offered: rgbcx cBC1NVidia (interpolates the 5-bit values; docs/evidence/xenos.md §6.2 does not give the
// G formula).
enum class Bc1PaletteRounding : uint8_t { kXeniaFloorThirds, kAmd43Over64, kD3D9Round };

// The entry one third of the way from `near` to `far` (palette entry 2 = OneThird(c0, c1), 3 = OneThird(c1,
// c0)).
constexpr uint32_t Bc1OneThird(uint32_t near, uint32_t far, Bc1PaletteRounding rounding) {
  switch (rounding) {
    case Bc1PaletteRounding::kXeniaFloorThirds:
      return (2u * near + far) / 3u;
    case Bc1PaletteRounding::kAmd43Over64:
      return (43u * near + 21u * far + 32u) >> 6;
    case Bc1PaletteRounding::kD3D9Round:
      return (2u * near + far + 1u) / 3u;
  }
  return 0;
}

// The 3-colour-mode entry 2.
constexpr uint32_t Bc1Midpoint(uint32_t c0, uint32_t c1, Bc1PaletteRounding rounding) {
  return rounding == Bc1PaletteRounding::kAmd43Over64 ? (c0 + c1 + 1u) >> 1 : (c0 + c1) >> 1;
}

// The four palette entries of a BC1 colour block. DXT1 (`allow_three_color`): colour0 <= colour1 compared as
// 16-bit values selects 3 colours + transparent black at code 3 (order-preserving after expansion, so it is
// the same test on either form). DXT3/DXT5 colour blocks always use the 4-colour rule (Xenia, and D3D
// BC2/BC3).
constexpr std::array<Rgba8, 4> Bc1Palette(uint32_t color0, uint32_t color1, bool allow_three_color,
                                          Bc1PaletteRounding rounding) {
  const Rgba8 e0 = Rgb565ToRgba8(color0);
  const Rgba8 e1 = Rgb565ToRgba8(color1);
  const auto lerp = [&](bool three_color, bool second) {
    const auto channel = [&](uint8_t c0, uint8_t c1) {
      if (three_color) return static_cast<uint8_t>(Bc1Midpoint(c0, c1, rounding));
      return static_cast<uint8_t>(second ? Bc1OneThird(c1, c0, rounding) : Bc1OneThird(c0, c1, rounding));
    };
    return Rgba8{channel(e0.r, e1.r), channel(e0.g, e1.g), channel(e0.b, e1.b), 255};
  };
  if (allow_three_color && (color0 & 0xFFFFu) <= (color1 & 0xFFFFu)) {
    return {e0, e1, lerp(true, false), Rgba8{0, 0, 0, 0}};
  }
  return {e0, e1, lerp(false, false), lerp(false, true)};
}

// One texel of an 8-byte BC1 colour block: colour0 (LE16, bytes 0-1), colour1 (bytes 2-3), 2-bit indices
// (LE32, bytes 4-7).
constexpr Rgba8 DecodeBc1ColorTexel(std::span<const uint8_t, 8> block, int texel, bool allow_three_color,
                                    Bc1PaletteRounding rounding) {
  const uint32_t code = (LoadLe32(block, 4) >> (2 * texel)) & 3u;
  return Bc1Palette(LoadLe16(block, 0), LoadLe16(block, 2), allow_three_color, rounding)[code];
}

// --- BC4 (DXT5 alpha)
// ------------------------------------------------------------------------------------------

// a0 > a1: 8 steps, entry k + 1 = floor(((7 - k) a0 + k a1) / 7) for k = 1..6 (XeDXT58StepRowToA8).
// a0 <= a1: 6 steps, entry k + 1 = floor(((5 - k) a0 + k a1) / 5) for k = 1..4, entry 6 = 0, entry 7 = 255
// (XeDXT56StepRowToA8). Truncating, as rgbcx's BC4; the Xenos rounding is [unknown] and not selectable.
constexpr std::array<uint8_t, 8> Bc4Palette(uint32_t a0, uint32_t a1) {
  std::array<uint8_t, 8> palette{static_cast<uint8_t>(a0), static_cast<uint8_t>(a1)};
  if (a0 > a1) {
    for (uint32_t k = 1; k <= 6; ++k) palette[k + 1] = static_cast<uint8_t>(((7u - k) * a0 + k * a1) / 7u);
  } else {
    for (uint32_t k = 1; k <= 4; ++k) palette[k + 1] = static_cast<uint8_t>(((5u - k) * a0 + k * a1) / 5u);
    palette[6] = 0;
    palette[7] = 255;
  }
  return palette;
}

// One texel of an 8-byte BC4 block: a0 (byte 0), a1 (byte 1), 3-bit indices (LE48, bytes 2-7).
constexpr uint8_t DecodeBc4Texel(std::span<const uint8_t, 8> block, int texel) {
  const uint64_t indices = LoadLe64(block, 0) >> 16;
  return Bc4Palette(block[0], block[1])[(indices >> (3 * texel)) & 7u];
}

// --- Texel forms of each format
// --------------------------------------------------------------------------------

constexpr std::span<const uint8_t, 8> FirstHalf(std::span<const uint8_t, 16> block) {
  return block.first<8>();
}
constexpr std::span<const uint8_t, 8> SecondHalf(std::span<const uint8_t, 16> block) {
  return block.last<8>();
}

// k_DXT1 (= 18): one BC1 block with the 3-colour + transparent mode.
constexpr Rgba8 DecodeDxt1Texel(std::span<const uint8_t, 8> block, int texel, Bc1PaletteRounding rounding) {
  return DecodeBc1ColorTexel(block, texel, true, rounding);
}

// k_DXT2_3 (= 19): explicit 4-bit alpha (LE64, bytes 0-7, 4 bits per texel) expanded as a * 17
// (XeDXT3FourBlocksRowToA8), then a 4-colour BC1 block (bytes 8-15).
constexpr Rgba8 DecodeDxt3Texel(std::span<const uint8_t, 16> block, int texel, Bc1PaletteRounding rounding) {
  Rgba8 texel_value = DecodeBc1ColorTexel(SecondHalf(block), texel, false, rounding);
  texel_value.a = static_cast<uint8_t>(((LoadLe64(block, 0) >> (4 * texel)) & 15u) * 17u);
  return texel_value;
}

// k_DXT4_5 (= 20): a BC4 alpha block (bytes 0-7), then a 4-colour BC1 block (bytes 8-15).
constexpr Rgba8 DecodeDxt5Texel(std::span<const uint8_t, 16> block, int texel, Bc1PaletteRounding rounding) {
  Rgba8 texel_value = DecodeBc1ColorTexel(SecondHalf(block), texel, false, rounding);
  texel_value.a = DecodeBc4Texel(FirstHalf(block), texel);
  return texel_value;
}

// k_DXN (= 49): two BC4 blocks, bytes 0-7 -> R, bytes 8-15 -> G (docs/evidence/xenos.md §6.1; Xenia
// texture_cache.h notes DXN "is read as RG in 4D5307E6, but as RA in 415607E6", which is about the fetch
// swizzle, not this layout).
constexpr Rg8 DecodeDxnTexel(std::span<const uint8_t, 16> block, int texel) {
  return {DecodeBc4Texel(FirstHalf(block), texel), DecodeBc4Texel(SecondHalf(block), texel)};
}

// k_DXT5A (= 59): one BC4 block, a single channel.
constexpr uint8_t DecodeDxt5aTexel(std::span<const uint8_t, 8> block, int texel) {
  return DecodeBc4Texel(block, texel);
}

// k_CTX1 (= 60): 8:8 endpoints, dword 0 (LE32, bytes 0-3) = R1 G1 R0 G0 from the most significant byte, so
// byte 0 = G0, 1 = R0, 2 = G1, 3 = R1 ("R is in the higher bits, according to how this format is used in
// 4D5307E6", texture_load_ctx1.cs.xesl, citing Doggett unc-xenos-doggett.pdf); dword 1 = 2-bit indices.
// Always 4 points: e0, e1, floor((2 e0 + e1) / 3), floor((e0 + 2 e1) / 3) (XeCTX1FourBlocksRowToR8G8). The
// Xenos rounding is as unknown as BC1's; this keeps Xenia's floor and is not selectable.
constexpr Rg8 DecodeCtx1Texel(std::span<const uint8_t, 8> block, int texel) {
  const uint32_t g0 = block[0], r0 = block[1], g1 = block[2], r1 = block[3];
  const uint32_t code = (LoadLe32(block, 4) >> (2 * texel)) & 3u;
  const auto pick = [code](uint32_t e0, uint32_t e1) {
    switch (code) {
      case 0:
        return e0;
      case 1:
        return e1;
      case 2:
        return (2u * e0 + e1) / 3u;
      default:
        return (e0 + 2u * e1) / 3u;
    }
  };
  return {static_cast<uint8_t>(pick(r0, r1)), static_cast<uint8_t>(pick(g0, g1))};
}

// --- Whole blocks
// ----------------------------------------------------------------------------------------------

constexpr std::array<Rgba8, 16> DecodeDxt1Block(std::span<const uint8_t, 8> block,
                                                Bc1PaletteRounding rounding = {}) {
  std::array<Rgba8, 16> texels{};
  for (int i = 0; i < kBlockTexels; ++i) texels[i] = DecodeDxt1Texel(block, i, rounding);
  return texels;
}
constexpr std::array<Rgba8, 16> DecodeDxt3Block(std::span<const uint8_t, 16> block,
                                                Bc1PaletteRounding rounding = {}) {
  std::array<Rgba8, 16> texels{};
  for (int i = 0; i < kBlockTexels; ++i) texels[i] = DecodeDxt3Texel(block, i, rounding);
  return texels;
}
constexpr std::array<Rgba8, 16> DecodeDxt5Block(std::span<const uint8_t, 16> block,
                                                Bc1PaletteRounding rounding = {}) {
  std::array<Rgba8, 16> texels{};
  for (int i = 0; i < kBlockTexels; ++i) texels[i] = DecodeDxt5Texel(block, i, rounding);
  return texels;
}
constexpr std::array<Rg8, 16> DecodeDxnBlock(std::span<const uint8_t, 16> block) {
  std::array<Rg8, 16> texels{};
  for (int i = 0; i < kBlockTexels; ++i) texels[i] = DecodeDxnTexel(block, i);
  return texels;
}
constexpr std::array<Rg8, 16> DecodeCtx1Block(std::span<const uint8_t, 8> block) {
  std::array<Rg8, 16> texels{};
  for (int i = 0; i < kBlockTexels; ++i) texels[i] = DecodeCtx1Texel(block, i);
  return texels;
}
constexpr std::array<uint8_t, 16> DecodeDxt5aBlock(std::span<const uint8_t, 8> block) {
  std::array<uint8_t, 16> texels{};
  for (int i = 0; i < kBlockTexels; ++i) texels[i] = DecodeDxt5aTexel(block, i);
  return texels;
}

}  // namespace xs::formats
