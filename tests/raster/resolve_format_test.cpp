// Resolve number conversion: every destination format's packing, unorm rounding and saturation, missing
// channels, the fp16 range, the exhaustive 7e3 -> fp16 bit-exactness of docs/evidence/xenos.md §1.5, the
// 16_16 -1 clamp option and averaging in gamma or linear space. Expected values are computed here from the
// rules of docs/evidence/xenos.md (§1.2 7e3 decode, §2 unorm/fixed16 rules) with literal arithmetic, not by
// calling the pipeline.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "raster/resolve.h"
#include "tests/raster/resolve_test_util.h"

namespace xs::raster {
namespace {

using resolve_test::Bits;
using resolve_test::Float7e3Value;
using resolve_test::FromBits;
using resolve_test::HalfValue;
using resolve_test::kRect8;
using resolve_test::MakeSurface;
using resolve_test::MustResolve;
using resolve_test::Params;
using resolve_test::Unorm;

// --- Destination formats
// -----------------------------------------------------------------------------------------

TEST(ResolveDestFormats, EachFormatPacksPerItsRule) {
  // 16_16_16_16_FLOAT RT holding (0.25, 0.5, 0.75, 1.0); bias 1 -> (0.5, 1, 1.5, 2) so no path is bitwise.
  const SurfaceImage s = MakeSurface(
      formats::ColorFormat::k_16_16_16_16_FLOAT, 8, 8, 1,
      [](uint32_t, uint32_t, uint32_t, uint32_t w) { return w == 0 ? 0x3800'3400u : 0x3C00'3A00u; });
  const std::array<float, 4> v = {0.5f, 1.0f, 1.5f, 2.0f};
  const auto go = [&](CopyDestFormat f) {
    return MustResolve(s, Params(f, kRect8, CopySampleSelect::k0, 1));
  };
  EXPECT_EQ(go(CopyDestFormat::k_8_8_8_8).words[0], Unorm(v[0], 8) | 255u << 8 | 255u << 16 | 255u << 24);
  EXPECT_EQ(go(CopyDestFormat::k_8_8_8_8).words[0], 128u | 0xFFFFFF00u);
  EXPECT_EQ(go(CopyDestFormat::k_2_10_10_10).words[0], 512u | 1023u << 10 | 1023u << 20 | 3u << 30);
  EXPECT_EQ(go(CopyDestFormat::k_16_16).words[0], 32768u | 65535u << 16);
  const ResolvedImage u16 = go(CopyDestFormat::k_16_16_16_16);
  EXPECT_EQ(u16.words_per_texel, 2u);
  EXPECT_EQ(u16.words[0], 32768u | 65535u << 16);
  EXPECT_EQ(u16.words[1], 0xFFFF'FFFFu);
  EXPECT_EQ(go(CopyDestFormat::k_16_16_FLOAT).words[0], 0x3800u | 0x3C00u << 16);
  const ResolvedImage h4 = go(CopyDestFormat::k_16_16_16_16_FLOAT);
  EXPECT_EQ(h4.words[0], 0x3C00'3800u);
  EXPECT_EQ(h4.words[1], 0x4000'3E00u);
  EXPECT_EQ(go(CopyDestFormat::k_32_FLOAT).words[0], Bits(0.5f));
  const ResolvedImage f2 = go(CopyDestFormat::k_32_32_FLOAT);
  EXPECT_EQ(f2.words[0], Bits(0.5f));
  EXPECT_EQ(f2.words[1], Bits(1.0f));
  const ResolvedImage f4 = go(CopyDestFormat::k_32_32_32_32_FLOAT);
  ASSERT_EQ(f4.words.size(), 64u * 4u);
  for (uint32_t c = 0; c < 4; ++c) EXPECT_EQ(f4.words[c], Bits(v[c]));
  // A colour source cannot be written as a depth format.
  EXPECT_FALSE(Resolve(s, Params(CopyDestFormat::k_24_8, kRect8)).has_value());
}

TEST(ResolveDestFormats, UnormRoundingAndSaturationMatchTheRule) {
  // 32_32_FLOAT RT (R, G) over a sweep including negatives, > 1, NaN; -> 8888 and 2_10_10_10.
  std::vector<float> values;
  for (int i = -20; i <= 1100; ++i) values.push_back(static_cast<float>(i) / 1000.0f);
  values.push_back(std::nanf(""));
  values.push_back(-0.0f);
  values.resize(64 * 20, 0.37f);
  const SurfaceImage s = MakeSurface(formats::ColorFormat::k_32_32_FLOAT, 64, 20, 1,
                                     [&](uint32_t x, uint32_t y, uint32_t, uint32_t w) {
                                       const float r = values[y * 64 + x];
                                       return Bits(w == 0 ? r : 1.0f - r);
                                     });
  const ResolvedImage r8 = MustResolve(s, Params(CopyDestFormat::k_8_8_8_8, {0, 0, 64, 24}));
  const ResolvedImage r10 = MustResolve(s, Params(CopyDestFormat::k_2_10_10_10, {0, 0, 64, 24}));
  ASSERT_EQ(r8.height_px, 20u);  // clipped to the surface
  for (uint32_t i = 0; i < 64 * 20; ++i) {
    const float r = values[i], g = 1.0f - values[i];
    EXPECT_EQ(r8.words[i], Unorm(r, 8) | Unorm(g, 8) << 8) << r;  // B = 0, missing alpha = 0
    EXPECT_EQ(r10.words[i], Unorm(r, 10) | Unorm(g, 10) << 10) << r;
  }
}

TEST(ResolveDestFormats, MissingChannelFill) {
  const SurfaceImage s = MakeSurface(formats::ColorFormat::k_32_FLOAT, 8, 8, 1,
                                     [](uint32_t, uint32_t, uint32_t, uint32_t) { return Bits(1.0f); });
  EXPECT_EQ(MustResolve(s, Params(CopyDestFormat::k_8_8_8_8, kRect8)).words[0], 0x000000FFu);
  ResolveOptions one;
  one.missing_channels = MissingChannelFill::kAlphaOne;
  EXPECT_EQ(MustResolve(s, Params(CopyDestFormat::k_8_8_8_8, kRect8), one).words[0], 0xFF0000FFu);
}

TEST(ResolveDestFormats, Fp16RangeAndRoundingComeFromTheUnknowns) {
  // 70000 exceeds the IEEE half max: 0x7BFF under kIeee65504. Under kExtended131008, 70000 = 2^16
  // * 1.068115234375 (exponent code 31), mantissa 0.068115234375 * 1024 = 69.75 -> 70 to nearest even, 69
  // toward zero.
  const SurfaceImage s = MakeSurface(formats::ColorFormat::k_32_FLOAT, 8, 8, 1,
                                     [](uint32_t, uint32_t, uint32_t, uint32_t) { return Bits(70000.0f); });
  const ResolveParams p = Params(CopyDestFormat::k_16_16_FLOAT, kRect8);
  EXPECT_EQ(MustResolve(s, p).words[0] & 0xFFFFu, 0x7BFFu);
  ResolveOptions ext;
  ext.unknowns.fp16_range = formats::Fp16Range::kExtended131008;
  EXPECT_EQ(MustResolve(s, p, ext).words[0] & 0xFFFFu, 0x7C00u | 70u);
  ext.unknowns.fp16_rounding = formats::Fp16Rounding::kTowardZero;
  EXPECT_EQ(MustResolve(s, p, ext).words[0] & 0xFFFFu, 0x7C00u | 69u);
}

// --- 7e3 -> fp16 (docs/evidence/xenos.md §1.5)
// ----------------------------------------------------------------------------------

TEST(Resolve7e3, SingleSampleBias0ToFp16IsBitExactForEveryCode) {
  // Pixel (x, y) of a 64x64 target: code c = (y * 64 + x) & 1023 in R, two other codes in G and B,
  // alpha (y * 64 + x) >> 10 = 0..3: all 1024 codes x 4 alpha codes.
  const auto r_code = [](uint32_t i) { return i & 1023u; };
  const auto g_code = [](uint32_t i) { return (i * 7u + 3u) & 1023u; };
  const auto b_code = [](uint32_t i) { return 1023u - (i & 1023u); };
  for (formats::ColorFormat rt :
       {formats::ColorFormat::k_2_10_10_10_FLOAT, formats::ColorFormat::k_2_10_10_10_FLOAT_AS_16_16_16_16}) {
    const SurfaceImage s = MakeSurface(rt, 64, 64, 1, [&](uint32_t x, uint32_t y, uint32_t, uint32_t) {
      const uint32_t i = y * 64 + x;
      return r_code(i) | g_code(i) << 10 | b_code(i) << 20 | (i >> 10) << 30;
    });
    for (formats::Fp16Rounding rounding :
         {formats::Fp16Rounding::kNearestEven, formats::Fp16Rounding::kTowardZero}) {
      ResolveOptions options;
      options.unknowns.fp16_rounding = rounding;
      const ResolvedImage r =
          MustResolve(s, Params(CopyDestFormat::k_16_16_16_16_FLOAT, {0, 0, 64, 64}), options);
      // docs/evidence/xenos.md §1.5
      const std::array<uint32_t, 4> alpha_rne = {0x0000u, 0x3555u, 0x3955u, 0x3C00u};
      for (uint32_t i = 0; i < 4096; ++i) {
        const uint32_t lo = r.words[i * 2], hi = r.words[i * 2 + 1];
        const std::array<uint32_t, 3> codes = {r_code(i), g_code(i), b_code(i)};
        const std::array<uint32_t, 3> halves = {lo & 0xFFFFu, lo >> 16, hi & 0xFFFFu};
        for (int c = 0; c < 3; ++c) {
          // Positive values map to fp16 codes one-to-one, so equal values mean equal bits; +0 must be 0x0000.
          EXPECT_EQ(HalfValue(halves[c]), Float7e3Value(codes[c])) << "code " << codes[c];
          EXPECT_EQ(halves[c] & 0x8000u, 0u);
        }
        if (rounding == formats::Fp16Rounding::kNearestEven) {
          EXPECT_EQ(hi >> 16, alpha_rne[i >> 10]) << i;
        }
      }
    }
  }
}

// --- 16_16 fixed point and its -1 clamp option
// ---------------------------------------------------------------------

TEST(Resolve16_16, MinusOneClampIsAnOptionDefaultOff) {
  // Codes: 0x8001 = -32, -2048 = -2.00006, -1024 = -1.00003, -512, +512, 0x7FFF = +32.
  const std::array<int32_t, 6> codes = {-32767, -2048, -1024, -512, 512, 32767};
  const SurfaceImage s =
      MakeSurface(formats::ColorFormat::k_16_16, 8, 8, 1, [&](uint32_t x, uint32_t, uint32_t, uint32_t) {
        const uint32_t r = static_cast<uint32_t>(codes[x % 6]) & 0xFFFFu;
        return r | r << 16;
      });
  const ResolveParams p = Params(CopyDestFormat::k_32_32_FLOAT, kRect8);
  ResolveOptions quirk;
  quirk.xenia_16_16_minus_one_clamp = true;
  const ResolvedImage off = MustResolve(s, p), on = MustResolve(s, p, quirk);
  for (uint32_t x = 0; x < 6; ++x) {
    const float value = static_cast<float>(codes[x] * 32) / 32767.0f;  // docs/evidence/xenos.md §2.2 decode
    EXPECT_EQ(FromBits(off.words[off.WordIndex(x, 0)]), value) << codes[x];
    EXPECT_EQ(FromBits(on.words[on.WordIndex(x, 0)]), value < -1.0f ? -1.0f : value) << codes[x];
  }
  EXPECT_EQ(FromBits(off.words[0]), -32.0f);
  // To unorm the clamp cannot matter: negatives saturate to 0.
  const ResolvedImage u_off = MustResolve(s, Params(CopyDestFormat::k_16_16, kRect8));
  const ResolvedImage u_on = MustResolve(s, Params(CopyDestFormat::k_16_16, kRect8), quirk);
  EXPECT_EQ(u_off.words, u_on.words);
  EXPECT_EQ(u_off.words[0], 0u);
  EXPECT_EQ(u_off.words[5], 0xFFFF'FFFFu);  // +32 saturates
}

TEST(ResolveDecode, XeniaShaderArithmeticUsesReciprocals) {
  ResolveOptions xenia;
  xenia.decode_arithmetic = ResolveDecodeArithmetic::kXeniaShader;
  int differing = 0;
  for (uint32_t n = 0; n < 256; ++n) {
    const formats::Float4 codec = DecodeResolveSample(formats::ColorFormat::k_8_8_8_8, {n}, {});
    const formats::Float4 shader = DecodeResolveSample(formats::ColorFormat::k_8_8_8_8, {n}, xenia);
    EXPECT_EQ(codec[0], static_cast<float>(n) / 255.0f);
    EXPECT_EQ(shader[0], static_cast<float>(n) * (1.0f / 255.0f));
    differing += codec[0] != shader[0];
  }
  EXPECT_GT(differing, 0);  // the option is observable
  const formats::Float4 fixed = DecodeResolveSample(formats::ColorFormat::k_16_16, {0x0400u}, xenia);
  EXPECT_EQ(fixed[0], 1024.0f * (32.0f / 32767.0f));
}

// --- Gamma averaging
// ----------------------------------------------------------------------------------------------

TEST(ResolveGamma, AveragingInGammaSpaceOrLinear) {
  // 2x 8_8_8_8_GAMMA, R codes 0 and 255, alpha 0 and 255.
  const SurfaceImage s =
      MakeSurface(formats::ColorFormat::k_8_8_8_8_GAMMA, 8, 8, 2,
                  [](uint32_t, uint32_t, uint32_t k, uint32_t) { return k == 0 ? 0u : 0xFF0000FFu; });
  const ResolveParams p = Params(CopyDestFormat::k_8_8_8_8, kRect8, CopySampleSelect::k01);
  // Gamma space (Xenia): (0 + 1) * 0.5 -> trunc(127.5 + 0.5) = 128.
  const ResolvedImage g = MustResolve(s, p);
  EXPECT_EQ(g.words[0], 0x80000080u);
  EXPECT_TRUE(g.source_is_gamma);
  // Linear: (0 + 1) * 0.5 = linear 0.5 -> PWL code 191 (docs/evidence/xenos.md §7); alpha stays linear (128).
  ResolveOptions linear;
  linear.gamma_averaging = GammaResolveAveraging::kLinear;
  EXPECT_EQ(MustResolve(s, p, linear).words[0], 0x800000BFu);
  // The resolved 8888 texture of a gamma target reads back linear through the PWL table.
  const core::Expected<Texture> t = ResolvedImageToTexture(g);
  ASSERT_TRUE(t.has_value());
  EXPECT_EQ(t->signs[0], TextureSign::kGamma);
  EXPECT_EQ(FetchTexel(*t, 0, 0, 0, 0, false)[0],
            static_cast<float>(formats::PwlGammaToLinear10(128)) / 1023.0f);
  EXPECT_EQ(DecodeResolvedImage(g, true).pixels[0],
            static_cast<float>(formats::PwlGammaToLinear10(128)) / 1023.0f);
  EXPECT_EQ(DecodeResolvedImage(g, false).pixels[0], 128.0f / 255.0f);
}

}  // namespace
}  // namespace xs::raster
