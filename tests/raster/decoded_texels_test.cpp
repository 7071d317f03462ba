// The decoded-texel path of the texture unit (raster/decoded_texels.h) against the reference path (the same
// texture without a table, which decodes the codes of every tap): bit for bit (a NaN result matches any
// NaN) over every format, sign mode, gamma model, BC1 rounding, address mode, border colour, filter
// and mip mode, odd and power-of-two sizes, 2D and cube, random and edge coordinates and LODs. And the
// staleness rule: a table that no longer matches its texture (format, signs, BC1 rounding, gamma model, a
// replaced level, a copy) is not read, and one that matches is.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "raster/decoded_texels.h"
#include "raster/texture.h"
#include "tests/raster/texture_test_util.h"

namespace xs::raster {
namespace {

using texture_test::Bits;

class Rng {
 public:
  explicit Rng(uint32_t seed) : engine_(seed) {}
  uint32_t Next() { return static_cast<uint32_t>(engine_()); }
  uint32_t Below(uint32_t n) { return Next() % n; }
  float Uniform(float lo, float hi) {  // lo + (hi - lo) * k / 2^24
    return lo + (hi - lo) * (static_cast<float>(Next() >> 8) * (1.0f / 16777216.0f));
  }

 private:
  std::mt19937 engine_;
};

std::vector<uint8_t> RandomBytes(Rng& rng, uint64_t n) {
  std::vector<uint8_t> out(n);
  for (auto& b : out) b = static_cast<uint8_t>(rng.Next());
  return out;
}

std::vector<TextureLevel> RandomChain(Rng& rng, TextureFormat format, uint32_t w, uint32_t h,
                                      uint32_t levels) {
  std::vector<TextureLevel> chain;
  for (uint32_t l = 0; l < levels; ++l) {
    const uint32_t lw = std::max(1u, w >> l), lh = std::max(1u, h >> l);
    chain.push_back({lw, lh, RandomBytes(rng, LevelSizeBytes(format, lw, lh))});
  }
  return chain;
}

Texture RandomTexture(Rng& rng, TextureFormat format, TextureDimension dimension, uint32_t w, uint32_t h) {
  const uint32_t full = FullMipLevelCount(w, h);
  const uint32_t levels = rng.Below(3) == 0 ? 1u : (rng.Below(2) == 0 ? full : 1u + rng.Below(full));
  Texture t;
  if (dimension == TextureDimension::kCube) {
    std::vector<std::vector<TextureLevel>> faces;
    for (int f = 0; f < 6; ++f) faces.push_back(RandomChain(rng, format, w, w, levels));
    t = MakeCubeFromLevels(format, std::move(faces));
  } else {
    t = MakeTexture2DFromLevels(format, RandomChain(rng, format, w, h, levels));
  }
  for (auto& s : t.signs) s = static_cast<TextureSign>(rng.Below(4));
  t.exp_adjust = static_cast<int32_t>(rng.Below(9)) - 4;
  t.bc1_rounding = static_cast<formats::Bc1PaletteRounding>(rng.Below(3));
  return t;
}

constexpr std::array<AddressMode, 5> kAddressModes = {
    AddressMode::kRepeat, AddressMode::kMirroredRepeat, AddressMode::kClampToEdge,
    AddressMode::kMirrorClampToEdge, AddressMode::kClampToBorder};

SamplerState RandomSampler(Rng& rng, bool gamma_after_filter) {
  SamplerState s;
  s.mag_filter = static_cast<TextureFilter>(rng.Below(2));
  s.min_filter = static_cast<TextureFilter>(rng.Below(2));
  s.mip_filter = static_cast<MipFilter>(rng.Below(3));
  s.address_u = kAddressModes[rng.Below(5)];
  s.address_v = kAddressModes[rng.Below(5)];
  switch (rng.Below(3)) {
    case 0:
      s.border_color = BorderColorValue(BorderColor::k_ABGR_Black);
      break;
    case 1:
      s.border_color = BorderColorValue(BorderColor::k_ABGR_White);
      break;
    default:
      s.border_color = {0.25f, -0.5f, 3.0f, 0.75f};
  }
  s.lod_bias = rng.Below(2) == 0 ? 0.0f : rng.Uniform(-2.0f, 2.0f);
  if (rng.Below(4) == 0) s.min_lod = rng.Uniform(0.0f, 2.0f);
  if (rng.Below(4) == 0) s.max_lod = rng.Uniform(0.0f, 4.0f);
  s.model.gamma_after_filter = gamma_after_filter;
  s.model.subtexel_bits = rng.Below(3) == 0 ? static_cast<int>(1 + rng.Below(8)) : 0;
  s.model.lod_fraction_bits = rng.Below(4) == 0 ? static_cast<int>(1 + rng.Below(4)) : 0;
  s.model.derivatives = static_cast<QuadDerivatives>(rng.Below(2));
  return s;
}

// A coordinate: mostly in and around [0, 1], some exactly on texel edges or centres of a size-n level, some
// special (NaN, +-Inf, huge, -0).
float RandomCoordinate(Rng& rng, uint32_t n) {
  constexpr float kInf = std::numeric_limits<float>::infinity();
  const uint32_t kind = rng.Below(16);
  if (kind < 9) return rng.Uniform(-2.5f, 3.5f);
  if (kind < 12) {
    const float k = static_cast<float>(static_cast<int32_t>(rng.Below(4 * n + 1)) - static_cast<int32_t>(n));
    return (k + (rng.Below(2) == 0 ? 0.0f : 0.5f)) / static_cast<float>(n);
  }
  constexpr std::array<float, 8> kSpecial = {
      std::numeric_limits<float>::quiet_NaN(), kInf, -kInf, 1e30f, -1e30f, -0.0f, 16777216.0f, -3e7f};
  return kSpecial[rng.Below(8)];
}

float RandomLod(Rng& rng) {
  const uint32_t kind = rng.Below(12);
  if (kind < 10) return rng.Uniform(-3.0f, 10.0f);
  constexpr std::array<float, 3> kSpecial = {std::numeric_limits<float>::quiet_NaN(),
                                             std::numeric_limits<float>::infinity(),
                                             -std::numeric_limits<float>::infinity()};
  return kSpecial[rng.Below(3)];
}

void ExpectSame(const formats::Float4& got, const formats::Float4& want, const char* what, int i) {
  for (int c = 0; c < 4; ++c) {
    // NaN == NaN whatever its payload (which operand's NaN an add propagates is the compiler's choice).
    if (got[c] != got[c] && want[c] != want[c]) continue;
    ASSERT_EQ(Bits(got[c]), Bits(want[c]))
        << what << " sample " << i << " c" << c << ": " << got[c] << " vs " << want[c];
  }
}

// One texture prepared for `gamma_after_filter`, sampled both ways by every entry point.
void CompareWithReference(Rng& rng, const Texture& reference, bool gamma_after_filter, int samples) {
  Texture prepared = reference;
  PrepareDecodedTexels(prepared, gamma_after_filter);
  ASSERT_TRUE(DecodedTexelsUsable(prepared, gamma_after_filter));
  ASSERT_FALSE(DecodedTexelsUsable(reference, gamma_after_filter));
  const uint32_t w = reference.WidthPx(), h = reference.HeightPx();
  for (int i = 0; i < samples; ++i) {
    const SamplerState s = RandomSampler(rng, gamma_after_filter);
    const float lod = RandomLod(rng), bias = rng.Below(2) == 0 ? 0.0f : rng.Uniform(-1.0f, 1.0f);
    formats::Float4 got[4], want[4];
    if (reference.dimension == TextureDimension::k2D) {
      const float u = RandomCoordinate(rng, w), v = RandomCoordinate(rng, h);
      ExpectSame(SampleLevel(prepared, s, u, v, lod), SampleLevel(reference, s, u, v, lod), "SampleLevel", i);
      float qu[4], qv[4];
      const float du = rng.Uniform(-0.3f, 0.3f) * rng.Uniform(0.0f, 1.0f), dv = rng.Uniform(-0.3f, 0.3f);
      for (int lane = 0; lane < 4; ++lane) {
        // Mostly a smooth quad around (u, v); sometimes every lane on its own.
        const bool own = rng.Below(8) == 0;
        qu[lane] = own ? RandomCoordinate(rng, w)
                       : u + du * static_cast<float>(lane & 1) + 0.01f * static_cast<float>(lane >> 1);
        qv[lane] = own ? RandomCoordinate(rng, h)
                       : v + dv * static_cast<float>(lane >> 1) - 0.02f * static_cast<float>(lane & 1);
      }
      SampleQuad(prepared, s, qu, qv, bias, got);
      SampleQuad(reference, s, qu, qv, bias, want);
    } else {
      const float x = rng.Uniform(-1.0f, 1.0f), y = rng.Uniform(-1.0f, 1.0f), z = rng.Uniform(-1.0f, 1.0f);
      ExpectSame(SampleCubeLevel(prepared, s, x, y, z, lod), SampleCubeLevel(reference, s, x, y, z, lod),
                 "SampleCubeLevel", i);
      float qx[4], qy[4], qz[4];
      const float d = rng.Uniform(0.0f, 0.2f);
      for (int lane = 0; lane < 4; ++lane) {
        const bool own = rng.Below(8) == 0;
        qx[lane] = own ? RandomCoordinate(rng, w) : x + d * static_cast<float>(lane & 1);
        qy[lane] = own ? RandomCoordinate(rng, w) : y + d * static_cast<float>(lane >> 1);
        qz[lane] = own ? rng.Uniform(-1.0f, 1.0f) : z;
      }
      SampleCubeQuad(prepared, s, qx, qy, qz, bias, got);
      SampleCubeQuad(reference, s, qx, qy, qz, bias, want);
    }
    for (int lane = 0; lane < 4; ++lane) ExpectSame(got[lane], want[lane], "quad", i * 4 + lane);
  }
}

TEST(DecodedTexels, SameBitsAsTheReferenceForEveryFormat2D) {
  Rng rng(11);
  constexpr std::array<std::array<uint32_t, 2>, 6> kSizes = {
      {{1, 1}, {5, 3}, {7, 9}, {8, 4}, {16, 16}, {13, 32}}};
  for (const TextureFormat format : kAllTextureFormats) {
    for (const auto& size : kSizes) {
      for (const bool gamma_after_filter : {false, true}) {
        SCOPED_TRACE(::testing::Message() << TextureFormatName(format) << " " << size[0] << "x" << size[1]
                                          << " gamma_after_filter " << gamma_after_filter);
        const Texture t = RandomTexture(rng, format, TextureDimension::k2D, size[0], size[1]);
        CompareWithReference(rng, t, gamma_after_filter, 120);
        if (HasFatalFailure()) return;
      }
    }
  }
}

TEST(DecodedTexels, SameBitsAsTheReferenceForEveryFormatCube) {
  Rng rng(12);
  for (const TextureFormat format : kAllTextureFormats) {
    for (const uint32_t size : {1u, 3u, 8u}) {
      for (const bool gamma_after_filter : {false, true}) {
        SCOPED_TRACE(::testing::Message() << TextureFormatName(format) << " cube " << size
                                          << " gamma_after_filter " << gamma_after_filter);
        const Texture t = RandomTexture(rng, format, TextureDimension::kCube, size, size);
        CompareWithReference(rng, t, gamma_after_filter, 80);
        if (HasFatalFailure()) return;
      }
    }
  }
}

TEST(DecodedTexels, EverySignModeOnEveryComponent) {
  Rng rng(13);
  for (const TextureFormat format :
       {TextureFormat::k_8_8_8_8, TextureFormat::k_2_10_10_10, TextureFormat::k_DXT1, TextureFormat::k_8,
        TextureFormat::k_2_10_10_10_FLOAT}) {
    for (int sign = 0; sign < 4; ++sign) {
      for (const bool gamma_after_filter : {false, true}) {
        Texture t = RandomTexture(rng, format, TextureDimension::k2D, 16, 8);
        t.signs.fill(static_cast<TextureSign>(sign));
        SCOPED_TRACE(::testing::Message() << TextureFormatName(format) << " sign " << sign);
        CompareWithReference(rng, t, gamma_after_filter, 60);
        if (HasFatalFailure()) return;
      }
    }
  }
}

// The test above cannot pass by never reading the table: a matching table with different texels changes the
// result.
TEST(DecodedTexels, AMatchingTableIsRead) {
  std::vector<float> rgba(4 * 4 * 4, 0.5f);
  Texture t = MakeTexture2DFromF32(TextureFormat::k_32_32_32_32_FLOAT, rgba, 4, 4, false);
  PrepareDecodedTexels(t);
  auto poisoned = std::make_shared<DecodedTexels>(*t.decoded);
  for (auto& texel : poisoned->faces[0][0].texels) texel.c = {7.0f, 7.0f, 7.0f, 7.0f};
  t.decoded = poisoned;
  SamplerState s;
  EXPECT_EQ(SampleLevel(t, s, 0.3f, 0.6f, 0.0f)[0], 7.0f);
  t.decoded.reset();
  EXPECT_EQ(SampleLevel(t, s, 0.3f, 0.6f, 0.0f)[0], 0.5f);
  // The byte-code form: the value tables are what is read.
  std::vector<uint8_t> rgba8(4 * 4 * 4, 51);  // 0.2
  Texture b = MakeTexture2DFromRgba8(rgba8, 4, 4, false);
  PrepareDecodedTexels(b);
  ASSERT_TRUE(b.decoded->byte_codes);
  auto poisoned_codes = std::make_shared<DecodedTexels>(*b.decoded);
  poisoned_codes->code_values[2][51] = 9.0f;
  b.decoded = poisoned_codes;
  EXPECT_EQ(SampleLevel(b, s, 0.3f, 0.6f, 0.0f)[2], 9.0f);
  EXPECT_EQ(SampleLevel(b, s, 0.3f, 0.6f, 0.0f)[1], 0.2f);
}

TEST(DecodedTexels, TheFormOfEachFormat) {
  for (const TextureFormat format : kAllTextureFormats) {
    const TextureFormatLayout layout = TextureLayout(format);
    bool all_8_bit_fixed = true;
    for (int c = 0; c < layout.component_count; ++c)
      all_8_bit_fixed = all_8_bit_fixed && layout.kinds[c] == ComponentKind::kFixed && layout.bits[c] == 8;
    EXPECT_EQ(ByteCodeFormat(format), all_8_bit_fixed) << TextureFormatName(format);
  }
  EXPECT_TRUE(ByteCodeFormat(TextureFormat::k_DXT4_5));
  EXPECT_TRUE(ByteCodeFormat(TextureFormat::k_8_8_8_8));
  EXPECT_FALSE(ByteCodeFormat(TextureFormat::k_2_10_10_10));
  EXPECT_FALSE(ByteCodeFormat(TextureFormat::k_16_16_16_16_FLOAT));
}

// After any change the table no longer describes, sampling gives the changed texture's reference result.
void ExpectFallsBack(const Texture& changed, bool gamma_after_filter) {
  EXPECT_FALSE(DecodedTexelsUsable(changed, gamma_after_filter));
  Texture reference = changed;
  reference.decoded.reset();
  SamplerState s;
  s.mag_filter = s.min_filter = TextureFilter::kLinear;
  s.model.gamma_after_filter = gamma_after_filter;
  for (int i = 0; i < 64; ++i) {
    const float u = static_cast<float>(i % 8) / 7.0f + 0.01f, v = static_cast<float>(i / 8) / 7.0f;
    ExpectSame(SampleLevel(changed, s, u, v, 0.0f), SampleLevel(reference, s, u, v, 0.0f), "stale", i);
  }
}

TEST(DecodedTexels, AStaleTableIsNotRead) {
  Rng rng(14);
  const auto fresh = [&](TextureFormat format) {
    Texture t = RandomTexture(rng, format, TextureDimension::k2D, 8, 8);
    t.signs.fill(TextureSign::kUnsigned);
    t.bc1_rounding = formats::Bc1PaletteRounding::kXeniaFloorThirds;
    PrepareDecodedTexels(t);
    EXPECT_TRUE(DecodedTexelsUsable(t, false));
    EXPECT_TRUE(DecodedTexelsUsable(t, true));  // no gamma component: one table serves both models
    return t;
  };
  {
    Texture t = fresh(TextureFormat::k_8_8_8_8);
    t.signs[1] = TextureSign::kSigned;
    ExpectFallsBack(t, false);
  }
  {
    Texture t = fresh(TextureFormat::k_8_8_8_8);
    t.format = TextureFormat::k_2_10_10_10;  // same bytes per texel, other decode
    ExpectFallsBack(t, false);
  }
  {
    Texture t = fresh(TextureFormat::k_DXT1);
    t.bc1_rounding = formats::Bc1PaletteRounding::kD3D9Round;
    ExpectFallsBack(t, false);
  }
  {
    Texture t = fresh(TextureFormat::k_8_8_8_8);
    std::vector<uint8_t> other = RandomBytes(rng, t.faces[0][0].bytes.size());
    t.faces[0][0].bytes.swap(other);  // a replaced level (the old storage is still alive here)
    ExpectFallsBack(t, false);
  }
  {
    Texture t = fresh(TextureFormat::k_8_8_8_8);
    Texture copy = t;  // shares the table, not the bytes
    copy.faces[0][0].bytes[0] ^= 0xFFu;
    ExpectFallsBack(copy, false);
  }
  {
    Texture t = fresh(TextureFormat::k_8_8_8_8);
    const Texture moved = std::move(t);  // a move keeps the bytes, so the table stays valid
    EXPECT_TRUE(DecodedTexelsUsable(moved, false));
  }
  {
    // A gamma texture's table is for one model only.
    Texture t = fresh(TextureFormat::k_8_8_8_8);
    t.signs = {TextureSign::kGamma, TextureSign::kGamma, TextureSign::kGamma, TextureSign::kUnsigned};
    PrepareDecodedTexels(t, false);
    EXPECT_TRUE(DecodedTexelsUsable(t, false));
    ExpectFallsBack(t, true);
    PrepareDecodedTexels(t, true);
    EXPECT_TRUE(DecodedTexelsUsable(t, true));
    ExpectFallsBack(t, false);
  }
}

}  // namespace
}  // namespace xs::raster
