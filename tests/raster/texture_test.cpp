// The texture unit's texel values: format numbering, texel decode per format at texel centres, block
// formats against xenos_formats/texture_blocks.h, sign modes, gamma and exp_adjust, component replication,
// and mip generation. Expected values are written out here from the rules (docs/evidence/xenos.md §6, §7
// vectors, hand arithmetic in the comments), not by calling the code under test. Filtering, addressing, LOD
// and cube maps are in texture_filter_test.cpp.
#include "raster/texture.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "tests/raster/texture_test_util.h"

namespace xs::raster {
namespace {

using texture_test::Bits;
using texture_test::ExpectTexel;
using texture_test::LinearClamp;
using texture_test::PointClamp;
using texture_test::PutLe16;
using texture_test::PutLe32;
using texture_test::RawLevel;
using texture_test::RedF32;

float Centre(uint32_t i, uint32_t n) { return (static_cast<float>(i) + 0.5f) / static_cast<float>(n); }

TEST(TextureFormat, NumberingFollowsXenia) {
  EXPECT_EQ(static_cast<int>(TextureFormat::k_8_8_8_8), 6);
  EXPECT_EQ(static_cast<int>(TextureFormat::k_2_10_10_10), 7);
  EXPECT_EQ(static_cast<int>(TextureFormat::k_DXT1), 18);
  EXPECT_EQ(static_cast<int>(TextureFormat::k_DXT2_3), 19);
  EXPECT_EQ(static_cast<int>(TextureFormat::k_DXT4_5), 20);
  EXPECT_EQ(static_cast<int>(TextureFormat::k_16_16_16_16_FLOAT), 32);
  EXPECT_EQ(static_cast<int>(TextureFormat::k_32_32_32_32_FLOAT), 38);
  EXPECT_EQ(static_cast<int>(TextureFormat::k_DXN), 49);
  EXPECT_EQ(static_cast<int>(TextureFormat::k_CTX1), 60);
  EXPECT_EQ(static_cast<int>(TextureSign::kGamma), 3);
  EXPECT_EQ(static_cast<int>(AddressMode::kClampToBorder), 6);
  for (TextureFormat f : kAllTextureFormats) EXPECT_STRNE(TextureFormatName(f), "?");
}

// --- Point sampling at texel centres, every uncompressed format
// ------------------------------------------------

struct PointCase {
  TextureFormat format;
  std::vector<uint8_t> texel_bytes;  // one texel; the 2x1 texture holds it at x = 1 and zeros at x = 0
  std::array<float, 4> expected;
};

TEST(Texture, PointSamplingReturnsExactTexelsForEveryUncompressedFormat) {
  std::vector<PointCase> cases;
  cases.push_back({TextureFormat::k_8, {51}, {0.2f, 0.2f, 0.2f, 0.2f}});  // 51/255 = 0.2; RRRR
  cases.push_back({TextureFormat::k_8_8, {10, 20}, {10 / 255.0f, 20 / 255.0f, 20 / 255.0f, 20 / 255.0f}});
  cases.push_back({TextureFormat::k_8_8_8_8, {0, 255, 128, 3}, {0.0f, 1.0f, 128 / 255.0f, 3 / 255.0f}});
  {
    std::vector<uint8_t> b;
    PutLe32(b, 1023u | (0u << 10) | (512u << 20) | (2u << 30));
    cases.push_back({TextureFormat::k_2_10_10_10, b, {1.0f, 0.0f, 512 / 1023.0f, 2 / 3.0f}});
  }
  {
    // docs/evidence/xenos.md §7 7e3 vectors: 0x180 -> 1.0, 0x3FF -> 31.875, 0x001 -> 0.001953125; alpha 1 ->
    // 1/3.
    std::vector<uint8_t> b;
    PutLe32(b, 0x180u | (0x3FFu << 10) | (0x001u << 20) | (1u << 30));
    cases.push_back({TextureFormat::k_2_10_10_10_FLOAT, b, {1.0f, 31.875f, 0.001953125f, 1 / 3.0f}});
  }
  {
    // Xenos fp16: 0x7FFF is the extended-range maximum 131008 (no Inf/NaN); 0x0001 = 2^-24.
    std::vector<uint8_t> b;
    for (uint32_t h : {0x3C00u, 0x7FFFu, 0xC000u, 0x0001u}) PutLe16(b, h);
    cases.push_back(
        {TextureFormat::k_16_16_16_16_FLOAT, b, {1.0f, 131008.0f, -2.0f, 5.9604644775390625e-8f}});
    std::vector<uint8_t> two;
    for (uint32_t h : {0x3800u, 0x4200u}) PutLe16(two, h);
    cases.push_back({TextureFormat::k_16_16_FLOAT, two, {0.5f, 3.0f, 3.0f, 3.0f}});
  }
  {
    std::vector<uint8_t> b;
    for (float f : {-0.0f, 1e30f, 0.1f, -7.5f}) PutLe32(b, Bits(f));
    cases.push_back({TextureFormat::k_32_32_32_32_FLOAT, b, {-0.0f, 1e30f, 0.1f, -7.5f}});
    std::vector<uint8_t> one;
    PutLe32(one, Bits(0.3f));
    cases.push_back({TextureFormat::k_32_FLOAT, one, {0.3f, 0.3f, 0.3f, 0.3f}});
  }
  for (const PointCase& c : cases) {
    std::vector<uint8_t> bytes(c.texel_bytes.size(), 0);
    bytes.insert(bytes.end(), c.texel_bytes.begin(), c.texel_bytes.end());
    const Texture t = MakeTexture2DFromLevels(c.format, {RawLevel(2, 1, bytes)});
    ExpectTexel(SampleLevel(t, PointClamp(), Centre(1, 2), 0.5f, 0.0f), c.expected,
                TextureFormatName(c.format));
  }
}

// --- Block formats decode as texture_blocks.h
// ------------------------------------------------------------------

std::vector<uint8_t> PatternBytes(std::size_t n, uint32_t seed) {
  std::vector<uint8_t> out(n);
  uint32_t x = seed;
  for (auto& b : out) {
    x = x * 1664525u + 1013904223u;  // LCG: varied endpoints and indices, both DXT1 modes, both BC4 modes
    b = static_cast<uint8_t>(x >> 24);
  }
  return out;
}

TEST(Texture, BlockTexturesDecodeAsTheBlockCodecs) {
  for (TextureFormat format : {TextureFormat::k_DXT1, TextureFormat::k_DXT2_3, TextureFormat::k_DXT4_5,
                               TextureFormat::k_DXN, TextureFormat::k_CTX1, TextureFormat::k_DXT5A}) {
    for (formats::Bc1PaletteRounding rounding :
         {formats::Bc1PaletteRounding::kXeniaFloorThirds, formats::Bc1PaletteRounding::kAmd43Over64,
          formats::Bc1PaletteRounding::kD3D9Round}) {
      // 6 x 5 texels: 2 x 2 blocks, the right and bottom ones partly outside the level.
      const uint32_t w = 6, h = 5;
      const uint32_t block_bytes = TextureLayout(format).bytes_per_block;
      const auto bytes = PatternBytes(4 * block_bytes, 7u + static_cast<uint32_t>(format));
      Texture t = MakeTexture2DFromLevels(format, {RawLevel(w, h, bytes)});
      t.bc1_rounding = rounding;
      for (uint32_t y = 0; y < h; ++y) {
        for (uint32_t x = 0; x < w; ++x) {
          const std::size_t block = (y / 4) * 2 + x / 4;
          const int i = static_cast<int>((y % 4) * 4 + x % 4);
          const uint8_t* p = bytes.data() + block * block_bytes;
          std::array<uint32_t, 4> codes{};
          switch (format) {
            case TextureFormat::k_DXT1: {
              const formats::Rgba8 v =
                  formats::DecodeDxt1Block(std::span<const uint8_t, 8>(p, 8), rounding)[i];
              codes = {v.r, v.g, v.b, v.a};
              break;
            }
            case TextureFormat::k_DXT2_3: {
              const formats::Rgba8 v =
                  formats::DecodeDxt3Block(std::span<const uint8_t, 16>(p, 16), rounding)[i];
              codes = {v.r, v.g, v.b, v.a};
              break;
            }
            case TextureFormat::k_DXT4_5: {
              const formats::Rgba8 v =
                  formats::DecodeDxt5Block(std::span<const uint8_t, 16>(p, 16), rounding)[i];
              codes = {v.r, v.g, v.b, v.a};
              break;
            }
            case TextureFormat::k_DXN: {
              const formats::Rg8 v = formats::DecodeDxnBlock(std::span<const uint8_t, 16>(p, 16))[i];
              codes = {v.r, v.g, v.g, v.g};  // RGGG
              break;
            }
            case TextureFormat::k_CTX1: {
              const formats::Rg8 v = formats::DecodeCtx1Block(std::span<const uint8_t, 8>(p, 8))[i];
              codes = {v.r, v.g, v.g, v.g};
              break;
            }
            default: {
              const uint8_t v = formats::DecodeDxt5aBlock(std::span<const uint8_t, 8>(p, 8))[i];
              codes = {v, v, v, v};  // RRRR
            }
          }
          std::array<float, 4> expected{};
          for (int c = 0; c < 4; ++c) expected[c] = static_cast<float>(codes[c]) / 255.0f;
          ExpectTexel(SampleLevel(t, PointClamp(), Centre(x, w), Centre(y, h), 0.0f), expected,
                      TextureFormatName(format));
        }
      }
    }
  }
}

// --- Sign modes, gamma, exp_adjust, replication
// ---------------------------------------------------------------

float Sample8888(const std::array<TextureSign, 4>& signs, uint8_t code, int exp_adjust = 0,
                 bool after = false) {
  Texture t = MakeTexture2DFromLevels(TextureFormat::k_8_8_8_8, {RawLevel(1, 1, {code, code, code, code})});
  t.signs = signs;
  t.exp_adjust = exp_adjust;
  SamplerState s = PointClamp();
  s.model.gamma_after_filter = after;
  return SampleLevel(t, s, 0.5f, 0.5f, 0.0f)[0];
}

TEST(Texture, SignModes) {
  const auto all = [](TextureSign s) { return std::array<TextureSign, 4>{s, s, s, s}; };
  const auto sgn = all(TextureSign::kSigned);
  EXPECT_EQ(Sample8888(sgn, 0x7F), 1.0f);
  EXPECT_EQ(Sample8888(sgn, 0x01), 1.0f / 127.0f);
  EXPECT_EQ(Sample8888(sgn, 0xFF), -1.0f / 127.0f);
  EXPECT_EQ(Sample8888(sgn, 0x81), -1.0f);  // -127/127
  EXPECT_EQ(Sample8888(sgn, 0x80), -1.0f);  // -128/127 clamped to -1
  EXPECT_EQ(Sample8888(sgn, 0x00), 0.0f);
  const auto biased = all(TextureSign::kUnsignedBiased);
  EXPECT_EQ(Sample8888(biased, 0), -1.0f);
  EXPECT_EQ(Sample8888(biased, 255), 1.0f);
  EXPECT_EQ(Sample8888(biased, 128), (128.0f / 255.0f) * 2.0f - 1.0f);
  // docs/evidence/xenos.md §7 PWL vectors: G 128 -> Lq 257, 64 -> 64, 255 -> 1023, 192 -> 516.
  const auto gamma = all(TextureSign::kGamma);
  EXPECT_EQ(Sample8888(gamma, 128), 257.0f / 1023.0f);
  EXPECT_EQ(Sample8888(gamma, 64), 64.0f / 1023.0f);
  EXPECT_EQ(Sample8888(gamma, 255), 1.0f);
  EXPECT_EQ(Sample8888(gamma, 192), 516.0f / 1023.0f);
  // 10-bit signed: 0x200 = -512 -> -1 (clamped), 0x1FF = 511 -> 1.
  std::vector<uint8_t> b;
  PutLe32(b, 0x200u | (0x1FFu << 10) | (0x001u << 20) | (2u << 30));
  Texture t = MakeTexture2DFromLevels(TextureFormat::k_2_10_10_10, {RawLevel(1, 1, b)});
  t.signs = all(TextureSign::kSigned);
  ExpectTexel(SampleLevel(t, PointClamp(), 0.5f, 0.5f, 0.0f), {-1.0f, 1.0f, 1.0f / 511.0f, -1.0f},
              "2_10_10_10 s");
}

TEST(Texture, ExpAdjustScalesByAPowerOfTwo) {
  const auto u = std::array<TextureSign, 4>{};
  EXPECT_EQ(Sample8888(u, 51, 2), 0.8f);  // 0.2 * 4
  EXPECT_EQ(Sample8888(u, 51, -1), 0.1f);
  EXPECT_EQ(Sample8888(u, 255, 31), 2147483648.0f);
  EXPECT_EQ(Sample8888(u, 255, -32), 1.0f / 4294967296.0f);
  // Applies to float formats too.
  Texture f = RedF32(1, 1, {3.0f});
  f.exp_adjust = 3;
  EXPECT_EQ(SampleLevel(f, PointClamp(), 0.5f, 0.5f, 0.0f)[0], 24.0f);
}

TEST(Texture, GammaBeforeOrAfterFilter) {
  // Two texels, gamma codes 64 and 128, sampled halfway.
  Texture t = MakeTexture2DFromLevels(TextureFormat::k_8_8_8_8,
                                      {RawLevel(2, 1, {64, 64, 64, 255, 128, 128, 128, 255})});
  t.signs = {TextureSign::kGamma, TextureSign::kGamma, TextureSign::kGamma, TextureSign::kUnsigned};
  SamplerState s = LinearClamp();
  // Before (default): average of the linear values 64/1023 and 257/1023.
  const float before = SampleLevel(t, s, 0.5f, 0.5f, 0.0f)[0];
  const float lin64 = 64.0f / 1023.0f, lin128 = 257.0f / 1023.0f;
  EXPECT_EQ(before, lin64 + (lin128 - lin64) * 0.5f);
  // After (Xenia): linearise the filtered gamma value ~96/255 -> Lq 128 (docs/evidence/xenos.md §7: G 96 ->
  // 128).
  s.model.gamma_after_filter = true;
  const float after = SampleLevel(t, s, 0.5f, 0.5f, 0.0f)[0];
  EXPECT_NEAR(after, 128.0f / 1023.0f, 1e-6f);
  EXPECT_NE(before, after);
  EXPECT_EQ(SampleLevel(t, s, 0.5f, 0.5f, 0.0f)[3], 1.0f);  // alpha is unsigned
  // Xenia's float rule on G / 255 lands on the integer table's code for every G (never a whole code off;
  // 16 of the 256 differ from Lq / 1023 in the last bit).
  for (uint32_t g = 0; g < 256; ++g) {
    const float xenia = PwlGammaToLinearXeniaF32(static_cast<float>(g) / 255.0f);
    EXPECT_NEAR(xenia * 1023.0f, static_cast<float>(formats::PwlGammaToLinear10(g)), 1e-3f) << g;
  }
  // Point-sampled with gamma after, Xenia's float rule stays within an ulp of the integer table.
  EXPECT_NEAR(Sample8888({TextureSign::kGamma}, 128, 0, true), 257.0f / 1023.0f, 3e-8f);
}

TEST(Texture, ReplicatedComponentsCopyTheLastStoredOne) {
  // k_8_8 with signs (unsigned, signed, unsigned, unsigned): B and A copy G's signed value.
  Texture t = MakeTexture2DFromLevels(TextureFormat::k_8_8, {RawLevel(1, 1, {255, 0x81})});
  t.signs = {TextureSign::kUnsigned, TextureSign::kSigned, TextureSign::kUnsigned, TextureSign::kUnsigned};
  ExpectTexel(SampleLevel(t, PointClamp(), 0.5f, 0.5f, 0.0f), {1.0f, -1.0f, -1.0f, -1.0f}, "k_8_8");
}

// --- Mip generation
// --------------------------------------------------------------------------------------------

TEST(Texture, MipGenerationOfAConstantImageStaysConstant) {
  const uint32_t w = 13, h = 7;
  std::vector<uint8_t> rgba8;
  for (uint32_t i = 0; i < w * h; ++i) rgba8.insert(rgba8.end(), {37, 200, 0, 255});
  const Texture t8 = MakeTexture2DFromRgba8(rgba8, w, h, true);
  ASSERT_EQ(t8.LevelCount(), 4u);  // 13x7, 6x3, 3x1, 1x1
  for (const TextureLevel& l : t8.faces[0]) {
    for (std::size_t i = 0; i < l.bytes.size(); ++i) EXPECT_EQ(l.bytes[i], rgba8[i % 4]) << l.width_px;
  }
  for (TextureFormat f :
       {TextureFormat::k_32_32_32_32_FLOAT, TextureFormat::k_16_16_16_16_FLOAT,
        TextureFormat::k_2_10_10_10_FLOAT, TextureFormat::k_2_10_10_10, TextureFormat::k_8_8_8_8}) {
    std::vector<float> rgba;
    for (uint32_t i = 0; i < w * h; ++i) rgba.insert(rgba.end(), {0.3f, 1.7f, 0.0f, 0.6f});
    const Texture t = MakeTexture2DFromF32(f, rgba, w, h, true);
    const auto& base = t.faces[0][0].bytes;
    const std::size_t texel = TextureLayout(f).bytes_per_block;
    for (const TextureLevel& l : t.faces[0]) {
      for (std::size_t i = 0; i < l.bytes.size(); ++i)
        EXPECT_EQ(l.bytes[i], base[i % texel]) << TextureFormatName(f);
    }
  }
}

TEST(Texture, BoxFilterAveragesTwoByTwo) {
  // One 2x2 RGBA8 image -> 1x1: (1+2+3+4+2)>>2 = 3; (0+0+0+1+2)>>2 = 0; (0+0+1+1+2)>>2 = 1; (255*4+2)>>2 =
  // 255.
  const std::vector<uint8_t> img = {1, 0, 0, 255, 2, 0, 0, 255, 3, 0, 1, 255, 4, 1, 1, 255};
  EXPECT_EQ(BoxDownsampleRgba8(img, 2, 2), (std::vector<uint8_t>{3, 0, 1, 255}));
  // 3x1 -> 1x1: the odd last column is dropped: (1 + 2 + 1 + 2) / 4 in float.
  const std::vector<float> row = {1, 0, 0, 0, 2, 0, 0, 0, 100, 0, 0, 0};
  EXPECT_EQ(BoxDownsampleF32(row, 3, 1)[0], 1.5f);
  EXPECT_EQ(FullMipLevelCount(1, 1), 1u);
  EXPECT_EQ(FullMipLevelCount(16, 4), 5u);
  EXPECT_EQ(FullMipLevelCount(1280, 720), 11u);
}

}  // namespace
}  // namespace xs::raster
