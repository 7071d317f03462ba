// The texture unit: texel decode per format at texel centres, the filter's weighted sums, addressing outside
// [0, 1], LOD from quad derivatives and mip selection, cube faces, sign modes and exp_adjust, block formats
// against xenos_formats/texture_blocks.h, and mip generation. Expected values are written out here from the
// rules (docs/evidence/xenos.md §6, §7 vectors, hand arithmetic in the comments), not by calling the code
// under test.
#include "raster/texture.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <thread>
#include <vector>

namespace xs::raster {
namespace {

TextureLevel RawLevel(uint32_t w, uint32_t h, std::vector<uint8_t> bytes) { return {w, h, std::move(bytes)}; }

void PutLe32(std::vector<uint8_t>& out, uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<uint8_t>(v >> (8 * i)));
}
void PutLe16(std::vector<uint8_t>& out, uint32_t v) {
  out.push_back(static_cast<uint8_t>(v));
  out.push_back(static_cast<uint8_t>(v >> 8));
}
uint32_t Bits(float f) {
  uint32_t u;
  std::memcpy(&u, &f, 4);
  return u;
}

float Centre(uint32_t i, uint32_t n) { return (static_cast<float>(i) + 0.5f) / static_cast<float>(n); }

SamplerState PointClamp() {
  SamplerState s;
  s.address_u = s.address_v = AddressMode::kClampToEdge;
  return s;
}
SamplerState LinearClamp() {
  SamplerState s = PointClamp();
  s.mag_filter = s.min_filter = TextureFilter::kLinear;
  return s;
}

void ExpectTexel(const formats::Float4& got, const std::array<float, 4>& want, const char* what) {
  for (int c = 0; c < 4; ++c)
    EXPECT_EQ(Bits(got[c]), Bits(want[c])) << what << " c" << c << " " << got[c] << " vs " << want[c];
}

// A one-level fp32 RGBA texture of R values (G = B = 0, A = 1).
Texture RedF32(uint32_t w, uint32_t h, const std::vector<float>& red) {
  std::vector<float> rgba;
  for (float r : red) rgba.insert(rgba.end(), {r, 0.0f, 0.0f, 1.0f});
  return MakeTexture2DFromF32(TextureFormat::k_32_32_32_32_FLOAT, rgba, w, h, false);
}

// Every level l of a w x h fp32 texture filled with the constant l.
Texture LevelIndexTexture(uint32_t w, uint32_t h) {
  std::vector<TextureLevel> levels;
  for (uint32_t l = 0; l < FullMipLevelCount(w, h); ++l) {
    const uint32_t lw = std::max(1u, w >> l), lh = std::max(1u, h >> l);
    std::vector<float> rgba(std::size_t{lw} * lh * 4, static_cast<float>(l));
    levels.push_back({lw, lh, EncodeLevelF32(TextureFormat::k_32_32_32_32_FLOAT, rgba, lw, lh)});
  }
  return MakeTexture2DFromLevels(TextureFormat::k_32_32_32_32_FLOAT, std::move(levels));
}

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

// --- Bilinear
// -------------------------------------------------------------------------------------------------

TEST(Texture, BilinearIsTheWeightedSumOfFourTexels) {
  const Texture t = RedF32(2, 2, {1.0f, 2.0f, 4.0f, 8.0f});
  // u = 0.375: t = 0.375 * 2 - 0.5 = 0.25 -> taps x 0, 1, wx = 0.25; v = 0.625: wy = 0.75.
  const double wx = 0.25, wy = 0.75;
  const double expected =
      (1 - wx) * (1 - wy) * 1 + wx * (1 - wy) * 2 + (1 - wx) * wy * 4 + wx * wy * 8;  // 4.0625
  const formats::Float4 got = SampleLevel(t, LinearClamp(), 0.375f, 0.625f, 0.0f);
  EXPECT_EQ(got[0], static_cast<float>(expected));
  EXPECT_EQ(got[3], 1.0f);
  // At a texel centre the filter returns the texel itself.
  EXPECT_EQ(SampleLevel(t, LinearClamp(), 0.75f, 0.25f, 0.0f)[0], 2.0f);
  // Halfway between all four: the plain average (1 + 2 + 4 + 8) / 4.
  EXPECT_EQ(SampleLevel(t, LinearClamp(), 0.5f, 0.5f, 0.0f)[0], 3.75f);
}

TEST(Texture, SubtexelBitsTruncateTheWeights) {
  const Texture t = RedF32(2, 1, {0.0f, 1.0f});
  SamplerState s = LinearClamp();
  // u = 0.4: t = 0.8 - 0.5 = 0.3 (binary32: 0.30000001) -> weight ~0.3; with 2 bits -> 0.25.
  EXPECT_NEAR(SampleLevel(t, s, 0.4f, 0.5f, 0.0f)[0], 0.3f, 1e-6f);
  s.model.subtexel_bits = 2;
  EXPECT_EQ(SampleLevel(t, s, 0.4f, 0.5f, 0.0f)[0], 0.25f);
}

// --- Addressing
// ------------------------------------------------------------------------------------------------

// The texel index each mode reads for i in [-12, 12) on a 4-texel axis, written out as sequences.
TEST(Texture, AddressModesOutsideTheLevel) {
  const uint32_t n = 4;
  for (int32_t i = -12; i < 12; ++i) {
    const int32_t wrap[] = {0, 1, 2, 3};
    const int32_t mirror[] = {0, 1, 2, 3, 3, 2, 1, 0};  // period 8
    const uint32_t k4 = static_cast<uint32_t>((i + 120) % 4), k8 = static_cast<uint32_t>((i + 120) % 8);
    EXPECT_EQ(AddressTexel(AddressMode::kRepeat, i, n), static_cast<uint32_t>(wrap[k4])) << i;
    EXPECT_EQ(AddressTexel(AddressMode::kMirroredRepeat, i, n), static_cast<uint32_t>(mirror[k8])) << i;
    const int32_t once = i >= 0 ? std::min(i, 3) : std::min(-i - 1, 3);  // -1 -> 0, -2 -> 1, ...
    EXPECT_EQ(AddressTexel(AddressMode::kMirrorClampToEdge, i, n), static_cast<uint32_t>(once)) << i;
    EXPECT_EQ(AddressTexel(AddressMode::kClampToEdge, i, n), static_cast<uint32_t>(std::clamp(i, 0, 3))) << i;
    EXPECT_EQ(AddressTexel(AddressMode::kClampToBorder, i, n).has_value(), i >= 0 && i < 4) << i;
  }
}

TEST(Texture, SampledCoordinatesOutsideZeroOne) {
  const Texture t = RedF32(4, 1, {10.0f, 11.0f, 12.0f, 13.0f});
  SamplerState s = PointClamp();
  const auto at = [&](AddressMode mode, float u) {
    s.address_u = mode;
    return SampleLevel(t, s, u, 0.5f, 0.0f)[0];
  };
  // u = 1.125 -> texel 4; u = -0.125 -> texel -1; u = -0.625 -> texel -3; u = 2.375 -> texel 9.
  EXPECT_EQ(at(AddressMode::kRepeat, 1.125f), 10.0f);
  EXPECT_EQ(at(AddressMode::kRepeat, -0.125f), 13.0f);
  EXPECT_EQ(at(AddressMode::kMirroredRepeat, 1.125f), 13.0f);
  EXPECT_EQ(at(AddressMode::kMirroredRepeat, -0.125f), 10.0f);
  EXPECT_EQ(at(AddressMode::kMirroredRepeat, 2.375f), 11.0f);      // 9 mod 8 = 1
  EXPECT_EQ(at(AddressMode::kMirrorClampToEdge, -0.625f), 12.0f);  // -3 -> 2
  EXPECT_EQ(at(AddressMode::kMirrorClampToEdge, 2.375f), 13.0f);
  EXPECT_EQ(at(AddressMode::kClampToEdge, -0.625f), 10.0f);
  EXPECT_EQ(at(AddressMode::kClampToEdge, 2.375f), 13.0f);
  s.border_color = BorderColorValue(BorderColor::k_ABGR_White);
  EXPECT_EQ(at(AddressMode::kClampToBorder, 1.125f), 1.0f);
  EXPECT_EQ(at(AddressMode::kClampToBorder, 0.875f), 13.0f);
  // Bilinear at u = 0 with a black border: t = -0.5, taps -1 (border 0) and 0 (10), weight 0.5 -> 5.
  s.mag_filter = TextureFilter::kLinear;
  s.border_color = BorderColorValue(BorderColor::k_ABGR_Black);
  EXPECT_EQ(at(AddressMode::kClampToBorder, 0.0f), 5.0f);
  EXPECT_EQ(at(AddressMode::kClampToEdge, 0.0f), 10.0f);
  EXPECT_EQ(at(AddressMode::kRepeat, 0.0f), 11.5f);  // taps 3 (13) and 0 (10)
  // NaN and huge coordinates still read a texel.
  EXPECT_EQ(at(AddressMode::kClampToEdge, std::nanf("")), 10.0f);
  EXPECT_EQ(at(AddressMode::kClampToEdge, 1e30f), 13.0f);
}

// --- LOD and mips
// ----------------------------------------------------------------------------------------------

TEST(Texture, DeterministicLog2) {
  for (int e = -140; e <= 127; ++e)
    EXPECT_EQ(Log2Deterministic(std::ldexp(1.0, e)), static_cast<double>(e)) << e;
  for (double x : {1.5, 3.0, 10.0, 0.1, 1e-30, 7e37, 1.41421356, 1.41421357})
    EXPECT_NEAR(Log2Deterministic(x), std::log2(x), 1e-13) << x;
  EXPECT_EQ(LodFromRhoSquared(32.0f), 2.5f);
  EXPECT_EQ(LodFromRhoSquared(0.0f), -INFINITY);
  EXPECT_TRUE(std::isnan(LodFromRhoSquared(NAN)));
}

TEST(Texture, FootprintIsTheLargerDerivativeLength) {
  // (du/dx W, dv/dx H) = (3, 4) -> 25; (du/dy W, dv/dy H) = (0, 2) -> 4.
  EXPECT_EQ(FootprintSquared(3.0f / 16, 4.0f / 8, 0.0f, 2.0f / 8, 16, 8), 25.0f);
  EXPECT_EQ(FootprintSquared(0.0f, 0.0f, 1.0f / 16, 1.0f / 8, 16, 8), 2.0f);
}

// A quad whose u step per pixel is `du` and v step `dv` (an affine mapping).
void AffineQuad(float du_x, float dv_x, float du_y, float dv_y, float u[4], float v[4]) {
  const float u0 = 0.3125f, v0 = 0.40625f;
  u[0] = u0, v[0] = v0;
  u[1] = u0 + du_x, v[1] = v0 + dv_x;
  u[2] = u0 + du_y, v[2] = v0 + dv_y;
  u[3] = u0 + du_x + du_y, v[3] = v0 + dv_x + dv_y;
}

TEST(Texture, QuadLodPicksTheExpectedLevel) {
  const Texture t = LevelIndexTexture(16, 16);  // levels 0..4, each filled with its index
  SamplerState s = LinearClamp();
  s.mip_filter = MipFilter::kPoint;
  float u[4], v[4];
  formats::Float4 out[4];
  // 4 texels per pixel along x (du/dx = 4/16): rho = 4 -> LOD 2.
  AffineQuad(4.0f / 16, 0.0f, 0.0f, 1.0f / 16, u, v);
  SampleQuad(t, s, u, v, 0.0f, out);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(out[i][0], 2.0f) << i;
  // The y derivative can be the larger: dv/dy = 8/16 -> LOD 3.
  AffineQuad(1.0f / 16, 0.0f, 0.0f, 8.0f / 16, u, v);
  SampleQuad(t, s, u, v, 0.0f, out);
  EXPECT_EQ(out[0][0], 3.0f);
  // Instruction bias and sampler bias add; max_lod clamps; beyond the chain clamps to the last level.
  AffineQuad(4.0f / 16, 0.0f, 0.0f, 0.0f, u, v);
  SampleQuad(t, s, u, v, 1.0f, out);
  EXPECT_EQ(out[0][0], 3.0f);
  s.lod_bias = 5.0f;
  SampleQuad(t, s, u, v, 0.0f, out);
  EXPECT_EQ(out[0][0], 4.0f);
  s.lod_bias = 0.0f;
  s.max_lod = 1.0f;
  SampleQuad(t, s, u, v, 0.0f, out);
  EXPECT_EQ(out[0][0], 1.0f);
  s.max_lod = 1000.0f;
  s.min_lod = 3.0f;
  SampleQuad(t, s, u, v, 0.0f, out);
  EXPECT_EQ(out[0][0], 3.0f);
  // No mips (kBaseMap): always level 0.
  s.min_lod = 0.0f;
  s.mip_filter = MipFilter::kBaseMap;
  SampleQuad(t, s, u, v, 0.0f, out);
  EXPECT_EQ(out[0][0], 0.0f);
}

TEST(Texture, TrilinearBlendsTwoLevelsByTheFraction) {
  const Texture t = LevelIndexTexture(16, 16);
  SamplerState s = LinearClamp();
  s.mip_filter = MipFilter::kLinear;
  float u[4], v[4];
  formats::Float4 out[4];
  // du/dx = dv/dx = 4/16: rho^2 = 4^2 + 4^2 = 32 -> LOD 2.5 -> halfway between levels 2 and 3.
  AffineQuad(4.0f / 16, 4.0f / 16, 0.0f, 0.0f, u, v);
  SampleQuad(t, s, u, v, 0.0f, out);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(out[i][0], 2.5f) << i;
  EXPECT_EQ(SampleLevel(t, s, 0.5f, 0.5f, 1.25f)[0], 1.25f);
  EXPECT_EQ(SampleLevel(t, s, 0.5f, 0.5f, 3.75f)[0], 3.75f);
  EXPECT_EQ(SampleLevel(t, s, 0.5f, 0.5f, 9.0f)[0], 4.0f);  // the last level has no next one
  // Mip point rounds to the nearest level: floor(lod + 0.5).
  s.mip_filter = MipFilter::kPoint;
  EXPECT_EQ(SampleLevel(t, s, 0.5f, 0.5f, 2.49f)[0], 2.0f);
  EXPECT_EQ(SampleLevel(t, s, 0.5f, 0.5f, 2.5f)[0], 3.0f);
  // LOD fraction bits truncate: 1.3 with 2 bits -> 1.25.
  s.mip_filter = MipFilter::kLinear;
  s.model.lod_fraction_bits = 2;
  EXPECT_EQ(SampleLevel(t, s, 0.5f, 0.5f, 1.3f)[0], 1.25f);
}

TEST(Texture, MagnificationUsesTheMagFilter) {
  const Texture t = RedF32(2, 1, {0.0f, 1.0f});
  SamplerState s = PointClamp();
  s.mag_filter = TextureFilter::kLinear;                        // min stays point
  EXPECT_EQ(SampleLevel(t, s, 0.375f, 0.5f, -1.0f)[0], 0.25f);  // magnified: bilinear, t = 0.25
  EXPECT_EQ(SampleLevel(t, s, 0.375f, 0.5f, 0.0f)[0], 0.25f);   // LOD 0 counts as magnification
  EXPECT_EQ(SampleLevel(t, s, 0.375f, 0.5f, 0.5f)[0], 0.0f);    // minified (single level): point
}

TEST(Texture, FineAndCoarseDerivativesDifferOnANonAffineQuad) {
  const Texture t = LevelIndexTexture(16, 16);
  SamplerState s = LinearClamp();
  s.mip_filter = MipFilter::kPoint;
  // Top row steps 1 texel in u, bottom row 4 texels; v steps 1 texel.
  const float u[4] = {0.25f, 0.25f + 1.0f / 16, 0.25f, 0.25f + 4.0f / 16};
  const float v[4] = {0.25f, 0.25f, 0.25f + 1.0f / 16, 0.25f + 1.0f / 16};
  formats::Float4 out[4];
  SampleQuad(t, s, u, v, 0.0f, out);  // fine: lanes 2, 3 use the bottom row's ddx (rho 4 -> LOD 2)
  EXPECT_EQ(out[0][0], 0.0f);
  EXPECT_EQ(out[2][0], 2.0f);
  s.model.derivatives = QuadDerivatives::kCoarse;
  SampleQuad(t, s, u, v, 0.0f, out);  // coarse: every lane uses lane 0's (rho 1 -> LOD 0)
  EXPECT_EQ(out[2][0], 0.0f);
}

// --- Cube maps
// -------------------------------------------------------------------------------------------------

TEST(Texture, CubeFaceSelectionForTheSixAxes) {
  struct Axis {
    float x, y, z;
    CubeFace face;
  };
  for (const Axis& a : {Axis{1, 0, 0, CubeFace::kPositiveX}, Axis{-1, 0, 0, CubeFace::kNegativeX},
                        Axis{0, 1, 0, CubeFace::kPositiveY}, Axis{0, -1, 0, CubeFace::kNegativeY},
                        Axis{0, 0, 1, CubeFace::kPositiveZ}, Axis{0, 0, -1, CubeFace::kNegativeZ}}) {
    const CubeFaceCoord c = SelectCubeFace(a.x, a.y, a.z);
    EXPECT_EQ(c.face, a.face);
    EXPECT_EQ(c.u, 0.5f);
    EXPECT_EQ(c.v, 0.5f);
  }
}

TEST(Texture, CubeFaceCoordinatesFollowTheTable) {
  // Direction with |major| = 2 and the two minor components 0.5 and -1 (so sc/|ma|, tc/|ma| in {0.25, -0.5}).
  // Expected (sc, tc) per face from the OpenGL/D3D table, u = (sc/2 + 1)/2, v = (tc/2 + 1)/2.
  struct Row {
    float x, y, z;
    CubeFace face;
    float sc, tc;
  };
  const Row rows[] = {
      {2, 0.5f, -1, CubeFace::kPositiveX, 1, -0.5f},    // sc = -z, tc = -y
      {-2, 0.5f, -1, CubeFace::kNegativeX, -1, -0.5f},  // sc = +z, tc = -y
      {0.5f, 2, -1, CubeFace::kPositiveY, 0.5f, -1},    // sc = +x, tc = +z
      {0.5f, -2, -1, CubeFace::kNegativeY, 0.5f, 1},    // sc = +x, tc = -z
      {0.5f, -1, 2, CubeFace::kPositiveZ, 0.5f, 1},     // sc = +x, tc = -y
      {0.5f, -1, -2, CubeFace::kNegativeZ, -0.5f, 1},   // sc = -x, tc = -y
  };
  for (const Row& r : rows) {
    const CubeFaceCoord c = SelectCubeFace(r.x, r.y, r.z);
    EXPECT_EQ(c.face, r.face);
    EXPECT_EQ(c.u, (r.sc / 2 + 1) / 2) << static_cast<int>(r.face);
    EXPECT_EQ(c.v, (r.tc / 2 + 1) / 2) << static_cast<int>(r.face);
  }
}

TEST(Texture, CubeNearEdgesAndTies) {
  // Just inside +X next to +Y: still +X, v near 0 (top edge: tc = -y).
  const CubeFaceCoord near_top = SelectCubeFace(1.0f, 0.999f, 0.0f);
  EXPECT_EQ(near_top.face, CubeFace::kPositiveX);
  EXPECT_NEAR(near_top.v, 0.0005f, 1e-6f);
  EXPECT_EQ(SelectCubeFace(0.999f, 1.0f, 0.0f).face, CubeFace::kPositiveY);
  EXPECT_EQ(SelectCubeFace(0.0f, -0.999f, -1.0f).face, CubeFace::kNegativeZ);
  EXPECT_EQ(SelectCubeFace(-1.0f, 0.0f, 0.9999f).face, CubeFace::kNegativeX);
  // Ties: Z over Y and X, Y over X.
  EXPECT_EQ(SelectCubeFace(1, 1, 0).face, CubeFace::kPositiveY);
  EXPECT_EQ(SelectCubeFace(1, 0, 1).face, CubeFace::kPositiveZ);
  EXPECT_EQ(SelectCubeFace(0, -1, 1).face, CubeFace::kPositiveZ);
  EXPECT_EQ(SelectCubeFace(-1, -1, -1).face, CubeFace::kNegativeZ);
  // Exact edge between +X and +Y, a tie: +Y, at its right... u = (x/|y| + 1)/2 = 1, v = (z/|y| + 1)/2 = 0.5.
  const CubeFaceCoord edge = SelectCubeFace(1, 1, 0);
  EXPECT_EQ(edge.u, 1.0f);
  EXPECT_EQ(edge.v, 0.5f);
  // Degenerate directions are total.
  EXPECT_EQ(SelectCubeFace(0, 0, 0).u, 0.5f);
  EXPECT_EQ(SelectCubeFace(0, 0, -0.0f).face, CubeFace::kPositiveZ);
}

Texture FaceIndexCube(uint32_t size) {
  std::array<std::vector<float>, 6> data;
  std::array<std::span<const float>, 6> spans;
  for (int f = 0; f < 6; ++f) {
    data[f].assign(std::size_t{size} * size * 4, static_cast<float>(f + 1));
    spans[f] = data[f];
  }
  return MakeCubeFromF32(TextureFormat::k_32_32_32_32_FLOAT, spans, size, true);
}

TEST(Texture, CubeSamplingReadsTheSelectedFace) {
  const Texture t = FaceIndexCube(8);
  SamplerState s = LinearClamp();
  EXPECT_EQ(SampleCubeLevel(t, s, 1, 0, 0, 0)[0], 1.0f);
  EXPECT_EQ(SampleCubeLevel(t, s, -1, 0.2f, 0, 0)[0], 2.0f);
  EXPECT_EQ(SampleCubeLevel(t, s, 0, 1, 0.99f, 0)[0], 3.0f);
  EXPECT_EQ(SampleCubeLevel(t, s, 0, -1, 0, 0)[0], 4.0f);
  EXPECT_EQ(SampleCubeLevel(t, s, 0.5f, 0.5f, 1, 0)[0], 5.0f);
  EXPECT_EQ(SampleCubeLevel(t, s, 0, 0, -1, 0)[0], 6.0f);
}

TEST(Texture, CubeQuadLodFromProjectedDerivatives) {
  // 16 x 16 faces, every level of every face filled with its level index.
  std::vector<std::vector<TextureLevel>> faces(6);
  for (auto& face : faces) face = LevelIndexTexture(16, 16).faces[0];
  const Texture t = MakeCubeFromLevels(TextureFormat::k_32_32_32_32_FLOAT, std::move(faces));
  SamplerState s = LinearClamp();
  s.mip_filter = MipFilter::kPoint;
  // On +Z at the centre, u = (x + 1)/2: a step of 1/4 in x is 1/8 in u = 2 texels -> LOD 1.
  const float x[4] = {0.0f, 0.25f, 0.0f, 0.25f}, y[4] = {0.0f, 0.0f, 0.25f, 0.25f}, z[4] = {1, 1, 1, 1};
  formats::Float4 out[4];
  SampleCubeQuad(t, s, x, y, z, 0.0f, out);
  EXPECT_EQ(out[0][0], 1.0f);
  // The same directions scaled by 4 (a longer vector, same points on the face): same LOD.
  const float x4[4] = {0.0f, 1.0f, 0.0f, 1.0f}, y4[4] = {0.0f, 0.0f, 1.0f, 1.0f}, z4[4] = {4, 4, 4, 4};
  SampleCubeQuad(t, s, x4, y4, z4, 0.0f, out);
  EXPECT_EQ(out[0][0], 1.0f);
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

// --- Determinism
// -----------------------------------------------------------------------------------------------

TEST(Texture, ResultsDoNotDependOnThreadOrOrder) {
  std::vector<float> rgba;
  for (int i = 0; i < 32 * 32; ++i) {
    const auto fi = static_cast<float>(i);
    rgba.insert(rgba.end(), {fi * 0.01f, 1.0f / (1.0f + fi), 0.5f, 1.0f});
  }
  const Texture t = MakeTexture2DFromF32(TextureFormat::k_16_16_16_16_FLOAT, rgba, 32, 32, true);
  SamplerState s = LinearClamp();
  s.mip_filter = MipFilter::kLinear;
  s.address_u = AddressMode::kMirroredRepeat;
  const auto run = [&](bool reverse, std::vector<uint32_t>& bits) {
    bits.assign(4 * 4 * 200, 0);
    for (int k = 0; k < 200; ++k) {
      const int q = reverse ? 199 - k : k;
      const auto fq = static_cast<float>(q);
      const float u0 = fq * 0.013f - 0.7f, v0 = fq * 0.007f;
      float u[4], v[4];
      AffineQuad(0.01f + fq * 1e-4f, 0.003f, -0.002f, 0.02f, u, v);
      for (int i = 0; i < 4; ++i) u[i] += u0, v[i] += v0;
      formats::Float4 out[4];
      SampleQuad(t, s, u, v, 0.25f, out);
      for (int i = 0; i < 4; ++i)
        for (int c = 0; c < 4; ++c) bits[(q * 4 + i) * 4 + c] = Bits(out[i][c]);
    }
  };
  std::vector<uint32_t> serial, reversed, threaded;
  run(false, serial);
  run(true, reversed);
  std::thread worker([&] { run(false, threaded); });
  worker.join();
  EXPECT_EQ(serial, reversed);
  EXPECT_EQ(serial, threaded);
}

}  // namespace
}  // namespace xs::raster
