// Texture block codecs against slow, literal transcriptions of their rules written out here: endpoint
// expansion as repetition of the bit string, palette entries as real-number floor/round formulas in double,
// blocks assembled bit by bit from (endpoint, index) choices. Exhaustive over endpoint pairs per channel.
#include "xenos_formats/texture_blocks.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>

namespace xs::formats {
namespace {

using Block8 = std::array<uint8_t, 8>;
using Block16 = std::array<uint8_t, 16>;

// The n-bit pattern of v repeated from the most significant bit until 8 bits are filled.
uint32_t ReplicateBits(uint32_t v, int n) {
  uint32_t out = 0;
  for (int i = 0; i < 8; ++i) out = (out << 1) | ((v >> (n - 1 - (i % n))) & 1u);
  return out;
}

// Palette entry 2 (one third from c0 towards c1) for each rule, written as the formula in
// docs/evidence/xenos.md §6.2.
uint32_t SlowOneThird(uint32_t c0, uint32_t c1, Bc1PaletteRounding rule) {
  switch (rule) {
    case Bc1PaletteRounding::kXeniaFloorThirds:
      return static_cast<uint32_t>(std::floor((2.0 * c0 + c1) / 3.0));
    case Bc1PaletteRounding::kAmd43Over64:
      return static_cast<uint32_t>(std::floor((43.0 * c0 + 21.0 * c1 + 32.0) / 64.0));
    case Bc1PaletteRounding::kD3D9Round:
      return static_cast<uint32_t>(std::floor((2.0 * c0 + c1 + 1.0) / 3.0));
  }
  return 0;
}
uint32_t SlowMidpoint(uint32_t c0, uint32_t c1, Bc1PaletteRounding rule) {
  const double bias = rule == Bc1PaletteRounding::kAmd43Over64 ? 1.0 : 0.0;
  return static_cast<uint32_t>(std::floor((c0 + c1 + bias) / 2.0));
}

constexpr std::array<Bc1PaletteRounding, 3> kRules = {
    Bc1PaletteRounding::kXeniaFloorThirds, Bc1PaletteRounding::kAmd43Over64, Bc1PaletteRounding::kD3D9Round};

// A BC1 colour block: endpoints as 16-bit values, indices[i] = 2-bit code of texel i.
Block8 MakeBc1(uint32_t color0, uint32_t color1, const std::array<uint32_t, 16>& indices) {
  Block8 b{};
  b[0] = static_cast<uint8_t>(color0 & 0xFF);
  b[1] = static_cast<uint8_t>(color0 >> 8);
  b[2] = static_cast<uint8_t>(color1 & 0xFF);
  b[3] = static_cast<uint8_t>(color1 >> 8);
  for (int i = 0; i < 16; ++i) {
    const int bit = 32 + 2 * i;
    b[bit / 8] = static_cast<uint8_t>(b[bit / 8] | (indices[i] << (bit % 8)));
  }
  return b;
}
// Codes 0,1,2,3 repeated across the 16 texels.
constexpr std::array<uint32_t, 16> kAllFourCodes = {0, 1, 2, 3, 0, 1, 2, 3, 0, 1, 2, 3, 0, 1, 2, 3};

// A BC4 block: endpoints and 3-bit codes.
Block8 MakeBc4(uint32_t a0, uint32_t a1, const std::array<uint32_t, 16>& codes) {
  Block8 b{};
  b[0] = static_cast<uint8_t>(a0);
  b[1] = static_cast<uint8_t>(a1);
  for (int i = 0; i < 16; ++i) {
    for (int k = 0; k < 3; ++k) {
      const int bit = 16 + 3 * i + k;
      b[bit / 8] = static_cast<uint8_t>(b[bit / 8] | (((codes[i] >> k) & 1u) << (bit % 8)));
    }
  }
  return b;
}
constexpr std::array<uint32_t, 16> kAllEightCodes = {0, 1, 2, 3, 4, 5, 6, 7, 7, 6, 5, 4, 3, 2, 1, 0};

Block16 Concat(const Block8& first, const Block8& second) {
  Block16 b{};
  for (int i = 0; i < 8; ++i) {
    b[i] = first[i];
    b[8 + i] = second[i];
  }
  return b;
}

TEST(TextureBlocks, EndpointExpansionRepeatsTheBitString) {
  for (uint32_t v = 0; v < 32; ++v) EXPECT_EQ(Expand5To8(v), ReplicateBits(v, 5)) << v;
  for (uint32_t v = 0; v < 64; ++v) EXPECT_EQ(Expand6To8(v), ReplicateBits(v, 6)) << v;
  EXPECT_EQ(Rgb565ToRgba8(0xFFFF), (Rgba8{255, 255, 255, 255}));
  EXPECT_EQ(Rgb565ToRgba8(0xF800), (Rgba8{255, 0, 0, 255}));
  EXPECT_EQ(Rgb565ToRgba8(0x07E0), (Rgba8{0, 255, 0, 255}));
  EXPECT_EQ(Rgb565ToRgba8(0x001F), (Rgba8{0, 0, 255, 255}));
  EXPECT_EQ(Rgb565ToRgba8(0x0841), (Rgba8{8, 8, 8, 255}));  // r = 1 -> 00001000, g = 2 -> 00001000, b = 1
}

TEST(TextureBlocks, PaletteRulesMatchTheirFormulasForEveryPair) {
  for (Bc1PaletteRounding rule : kRules) {
    for (uint32_t c0 = 0; c0 < 256; ++c0) {
      for (uint32_t c1 = 0; c1 < 256; ++c1) {
        ASSERT_EQ(Bc1OneThird(c0, c1, rule), SlowOneThird(c0, c1, rule)) << c0 << " " << c1;
        ASSERT_EQ(Bc1Midpoint(c0, c1, rule), SlowMidpoint(c0, c1, rule)) << c0 << " " << c1;
      }
    }
  }
}

TEST(TextureBlocks, RulesDifferWhereTheirRoundingDiffers) {
  // c0 = 255, c1 = 0: (510)/3 = 170 exactly for every rule; AMD (43*255 + 32) >> 6 = 171.
  EXPECT_EQ(Bc1OneThird(255, 0, Bc1PaletteRounding::kXeniaFloorThirds), 170u);
  EXPECT_EQ(Bc1OneThird(255, 0, Bc1PaletteRounding::kD3D9Round), 170u);
  EXPECT_EQ(Bc1OneThird(255, 0, Bc1PaletteRounding::kAmd43Over64), 171u);
  // c0 = 0, c1 = 1: 1/3 -> floor 0, D3D9 (2)/3 = 0; c0 = 0, c1 = 2: 2/3 -> floor 0, D3D9 3/3 = 1.
  EXPECT_EQ(Bc1OneThird(0, 2, Bc1PaletteRounding::kXeniaFloorThirds), 0u);
  EXPECT_EQ(Bc1OneThird(0, 2, Bc1PaletteRounding::kD3D9Round), 1u);
  // 3-colour midpoint of 0 and 1: 0 except AMD's rounding (1).
  EXPECT_EQ(Bc1Midpoint(0, 1, Bc1PaletteRounding::kXeniaFloorThirds), 0u);
  EXPECT_EQ(Bc1Midpoint(0, 1, Bc1PaletteRounding::kD3D9Round), 0u);
  EXPECT_EQ(Bc1Midpoint(0, 1, Bc1PaletteRounding::kAmd43Over64), 1u);
}

// Every pair of 5-bit red endpoints and every pair of 6-bit green endpoints, through a whole DXT1 block, in
// both modes (which mode follows from comparing the 16-bit endpoints), for every rule.
TEST(TextureBlocks, Dxt1EveryEndpointPairPerChannel) {
  for (Bc1PaletteRounding rule : kRules) {
    for (int channel = 0; channel < 2; ++channel) {
      const int bits = channel == 0 ? 5 : 6;
      const int shift = channel == 0 ? 11 : 5;
      for (uint32_t v0 = 0; v0 < (1u << bits); ++v0) {
        for (uint32_t v1 = 0; v1 < (1u << bits); ++v1) {
          const uint32_t color0 = v0 << shift, color1 = v1 << shift;
          const Block8 block = MakeBc1(color0, color1, kAllFourCodes);
          const auto texels = DecodeDxt1Block(block, rule);
          const uint32_t c0 = ReplicateBits(v0, bits), c1 = ReplicateBits(v1, bits);
          const bool three_color = color0 <= color1;
          const uint32_t expected[4] = {c0, c1,
                                        three_color ? SlowMidpoint(c0, c1, rule) : SlowOneThird(c0, c1, rule),
                                        three_color ? 0u : SlowOneThird(c1, c0, rule)};
          for (int i = 0; i < 16; ++i) {
            const Rgba8 t = texels[i];
            const uint32_t got = channel == 0 ? t.r : t.g;
            ASSERT_EQ(got, expected[i % 4]) << v0 << " " << v1 << " texel " << i;
            const uint32_t other = channel == 0 ? t.g : t.r;
            ASSERT_EQ(other, 0u);
            ASSERT_EQ(t.b, 0u);
            ASSERT_EQ(t.a, (three_color && i % 4 == 3) ? 0u : 255u);
          }
        }
      }
    }
  }
}

TEST(TextureBlocks, Dxt1ThreeColorModeIsTransparentBlackAtCodeThree) {
  // Equal endpoints are 3-colour mode (colour0 <= colour1): code 3 -> (0, 0, 0, 0), code 2 -> the midpoint.
  const auto equal = DecodeDxt1Block(MakeBc1(0xFFFF, 0xFFFF, kAllFourCodes));
  EXPECT_EQ(equal[0], (Rgba8{255, 255, 255, 255}));
  EXPECT_EQ(equal[2], (Rgba8{255, 255, 255, 255}));
  EXPECT_EQ(equal[3], (Rgba8{0, 0, 0, 0}));
  // colour0 = black, colour1 = white: 3-colour; midpoint floor(255 / 2) = 127.
  const auto ramp = DecodeDxt1Block(MakeBc1(0x0000, 0xFFFF, kAllFourCodes));
  EXPECT_EQ(ramp[2], (Rgba8{127, 127, 127, 255}));
  EXPECT_EQ(ramp[3], (Rgba8{0, 0, 0, 0}));
  EXPECT_EQ(DecodeDxt1Block(MakeBc1(0x0000, 0xFFFF, kAllFourCodes), Bc1PaletteRounding::kAmd43Over64)[2],
            (Rgba8{128, 128, 128, 255}));
  // White then black: 4-colour, opaque: 170 and 85.
  const auto four = DecodeDxt1Block(MakeBc1(0xFFFF, 0x0000, kAllFourCodes));
  EXPECT_EQ(four[2], (Rgba8{170, 170, 170, 255}));
  EXPECT_EQ(four[3], (Rgba8{85, 85, 85, 255}));
}

TEST(TextureBlocks, TexelIndexBitsAreRowMajorLeastSignificantFirst) {
  std::array<uint32_t, 16> indices{};
  indices[5] = 1;  // row 1, column 1 -> index bits 10-11
  const Block8 block = MakeBc1(0xF800, 0x001F, indices);
  EXPECT_EQ(block[5], 0x04);  // bits 10-11 of the index dword = bits 2-3 of byte 5
  const auto texels = DecodeDxt1Block(block);
  for (int i = 0; i < 16; ++i)
    EXPECT_EQ(texels[i], i == 5 ? Rgb565ToRgba8(0x001F) : Rgb565ToRgba8(0xF800)) << i;
}

TEST(TextureBlocks, Dxt3ExplicitAlphaAndAlwaysFourColors) {
  Block8 alpha{};
  for (int i = 0; i < 16; ++i) alpha[i / 2] = static_cast<uint8_t>(alpha[i / 2] | (i << (4 * (i % 2))));
  // colour0 <= colour1 would be 3-colour in DXT1; DXT3 keeps 4 colours: code 3 is opaque 2/3 of the way.
  const Block16 block = Concat(alpha, MakeBc1(0x0000, 0xFFFF, kAllFourCodes));
  const auto texels = DecodeDxt3Block(block);
  for (int i = 0; i < 16; ++i) EXPECT_EQ(texels[i].a, i * 17) << i;
  EXPECT_EQ(texels[2].r, 85);   // floor((2*0 + 255) / 3)
  EXPECT_EQ(texels[3].r, 170);  // floor((0 + 2*255) / 3)
  EXPECT_EQ(texels[3].g, 170);
}

// Every (a0, a1) pair and every code, against the written-out 8-step / 6-step rule.
TEST(TextureBlocks, Bc4EveryEndpointPairAndCode) {
  for (uint32_t a0 = 0; a0 < 256; ++a0) {
    for (uint32_t a1 = 0; a1 < 256; ++a1) {
      const auto texels = DecodeDxt5aBlock(MakeBc4(a0, a1, kAllEightCodes));
      for (int i = 0; i < 16; ++i) {
        const uint32_t code = kAllEightCodes[i];
        uint32_t expected;
        if (code == 0) {
          expected = a0;
        } else if (code == 1) {
          expected = a1;
        } else if (a0 > a1) {
          const double k = code - 1.0;
          expected = static_cast<uint32_t>(std::floor(((7.0 - k) * a0 + k * a1) / 7.0));
        } else if (code <= 5) {
          const double k = code - 1.0;
          expected = static_cast<uint32_t>(std::floor(((5.0 - k) * a0 + k * a1) / 5.0));
        } else {
          expected = code == 6 ? 0u : 255u;
        }
        ASSERT_EQ(texels[i], expected) << a0 << " " << a1 << " code " << code;
      }
    }
  }
}

TEST(TextureBlocks, Dxt5SixStepModeHasZeroAndFullCodes) {
  const Block16 block = Concat(MakeBc4(10, 200, kAllEightCodes), MakeBc1(0xFFFF, 0x0000, kAllFourCodes));
  const auto texels = DecodeDxt5Block(block);
  EXPECT_EQ(texels[0].a, 10);
  EXPECT_EQ(texels[1].a, 200);
  EXPECT_EQ(texels[2].a, 48);   // (4*10 + 200) / 5 = 48
  EXPECT_EQ(texels[5].a, 162);  // (10 + 4*200) / 5 = 162
  EXPECT_EQ(texels[6].a, 0);
  EXPECT_EQ(texels[7].a, 255);
  EXPECT_EQ(texels[2].r, 170);  // colour part: 4-colour white -> black
  // 8-step: a0 = 200 > a1 = 10: code 2 = (6*200 + 10) / 7 = 172 (172.857 truncated), code 7 = (200 + 60) / 7.
  const auto eight = DecodeDxt5Block(Concat(MakeBc4(200, 10, kAllEightCodes), MakeBc1(0, 0, kAllFourCodes)));
  EXPECT_EQ(eight[2].a, 172);
  EXPECT_EQ(eight[7].a, 37);  // 260 / 7 = 37.14
}

TEST(TextureBlocks, DxnFirstHalfIsRedSecondIsGreen) {
  const Block16 block = Concat(MakeBc4(255, 0, kAllEightCodes), MakeBc4(0, 100, kAllEightCodes));
  const auto texels = DecodeDxnBlock(block);
  EXPECT_EQ(texels[0], (Rg8{255, 0}));
  EXPECT_EQ(texels[1], (Rg8{0, 100}));
  EXPECT_EQ(texels[2], (Rg8{218, 20}));  // R: (6*255)/7 = 218.57; G 6-step: (4*0 + 100)/5 = 20
  EXPECT_EQ(texels[7], (Rg8{36, 255}));  // R: (255)/7 = 36.4; G code 7 = 255
}

TEST(TextureBlocks, Ctx1EndpointsAndPalette) {
  // Bytes: G0 = 30, R0 = 200, G1 = 90, R1 = 20; indices 0,1,2,3 repeated.
  Block8 block{30, 200, 90, 20, 0, 0, 0, 0};
  for (int i = 0; i < 16; ++i) {
    const int bit = 32 + 2 * i;
    block[bit / 8] = static_cast<uint8_t>(block[bit / 8] | (kAllFourCodes[i] << (bit % 8)));
  }
  const auto texels = DecodeCtx1Block(block);
  EXPECT_EQ(texels[0], (Rg8{200, 30}));
  EXPECT_EQ(texels[1], (Rg8{20, 90}));
  EXPECT_EQ(texels[2], (Rg8{140, 50}));  // (400 + 20) / 3 = 140, (60 + 90) / 3 = 50
  EXPECT_EQ(texels[3], (Rg8{80, 70}));   // (200 + 40) / 3 = 80, (30 + 180) / 3 = 70
  // CTX1 has no 3-colour mode even when the first endpoint is the smaller.
  const Block8 small_first{0, 0, 255, 255, 0xFF, 0xFF, 0xFF, 0xFF};
  EXPECT_EQ(DecodeCtx1Block(small_first)[0], (Rg8{170, 170}));
}

TEST(TextureBlocks, EndianSwaps) {
  std::array<uint8_t, 8> bytes{0, 1, 2, 3, 4, 5, 6, 7};
  auto copy = bytes;
  ApplyTextureEndianSwap(TextureEndian::k8in16, copy);
  EXPECT_EQ(copy, (std::array<uint8_t, 8>{1, 0, 3, 2, 5, 4, 7, 6}));
  copy = bytes;
  ApplyTextureEndianSwap(TextureEndian::k8in32, copy);
  EXPECT_EQ(copy, (std::array<uint8_t, 8>{3, 2, 1, 0, 7, 6, 5, 4}));
  copy = bytes;
  ApplyTextureEndianSwap(TextureEndian::k16in32, copy);
  EXPECT_EQ(copy, (std::array<uint8_t, 8>{2, 3, 0, 1, 6, 7, 4, 5}));
  copy = bytes;
  ApplyTextureEndianSwap(TextureEndian::kNone, copy);
  EXPECT_EQ(copy, bytes);
  // A guest DXT1 block stored big-endian per 16 bits decodes after the 8-in-16 swap.
  Block8 guest = MakeBc1(0xF800, 0x001F, {});
  ApplyTextureEndianSwap(TextureEndian::k8in16, guest);
  EXPECT_EQ(guest[0], 0xF8);
  ApplyTextureEndianSwap(TextureEndian::k8in16, guest);
  EXPECT_EQ(DecodeDxt1Block(guest)[0], (Rgba8{255, 0, 0, 255}));
}

// The codecs are usable at compile time.
constexpr std::array<uint8_t, 8> kRedBlock{0x00, 0xF8, 0x1F, 0x00, 0, 0, 0, 0};
static_assert(DecodeDxt1Block(kRedBlock)[0] == Rgba8{255, 0, 0, 255});
static_assert(Bc4Palette(0, 255)[6] == 0 && Bc4Palette(0, 255)[7] == 255);

}  // namespace
}  // namespace xs::formats
