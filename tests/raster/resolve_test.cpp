// Resolve: sample selection and its sanitizing, 2x/4x averaging in the f32 order of operations, exponent
// bias, R/B swap, endian swaps, the copy-command settings, rectangles and the hand-over to the texture unit
// and the renderer. Destination formats and number conversion are in resolve_format_test.cpp, the raw-bit
// paths (bitwise, clears, depth) in resolve_raw_test.cpp. Expected values are computed here from the rules
// of docs/evidence/xenos.md (§2 unorm rules, §4.3-4.4) with literal arithmetic, not by calling the pipeline.
#include "raster/resolve.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "raster/renderer.h"
#include "raster/texture.h"
#include "tests/raster/resolve_test_util.h"

namespace xs::raster {
namespace {

using resolve_test::Bits;
using resolve_test::FromBits;
using resolve_test::kRect8;
using resolve_test::MakeSurface;
using resolve_test::MustResolve;
using resolve_test::Params;
using resolve_test::Unorm;

// --- Sample selection
// ---------------------------------------------------------------------------------------------

TEST(ResolveSampleSelect, SanitizeFollowsXeniaTable) {
  using S = CopySampleSelect;
  const auto bad = static_cast<S>(7);
  for (int code = 0; code <= 7; ++code) {
    EXPECT_EQ(SanitizeCopySampleSelect(static_cast<S>(code), formats::MsaaSamples::k1x, false), S::k0);
    EXPECT_EQ(SanitizeCopySampleSelect(static_cast<S>(code), formats::MsaaSamples::k1x, true), S::k0);
  }
  // 2x colour: 2 -> 0, 3 -> 1, above 01 -> 01.
  const std::array<S, 8> two_color = {S::k0, S::k1, S::k0, S::k1, S::k01, S::k01, S::k01, S::k01};
  const std::array<S, 8> two_depth = {S::k0, S::k1, S::k0, S::k1, S::k0, S::k0, S::k0, S::k0};
  const std::array<S, 8> four_color = {S::k0, S::k1, S::k2, S::k3, S::k01, S::k23, S::k0123, S::k0123};
  const std::array<S, 8> four_depth = {S::k0, S::k1, S::k2, S::k3, S::k0, S::k2, S::k0, S::k0};
  for (int code = 0; code <= 7; ++code) {
    const auto s = static_cast<S>(code);
    EXPECT_EQ(SanitizeCopySampleSelect(s, formats::MsaaSamples::k2x, false), two_color[code]) << code;
    EXPECT_EQ(SanitizeCopySampleSelect(s, formats::MsaaSamples::k2x, true), two_depth[code]) << code;
    EXPECT_EQ(SanitizeCopySampleSelect(s, formats::MsaaSamples::k4x, false), four_color[code]) << code;
    EXPECT_EQ(SanitizeCopySampleSelect(s, formats::MsaaSamples::k4x, true), four_depth[code]) << code;
  }
  EXPECT_EQ(SanitizeCopySampleSelect(bad, formats::MsaaSamples::k4x, false), S::k0123);
}

TEST(ResolveSampleSelect, SingleSamplesPickTheirSample) {
  // 4x 32_FLOAT, sample k of pixel (x, y) holds float(100 * k + x + 8 * y).
  const SurfaceImage s = MakeSurface(formats::ColorFormat::k_32_FLOAT, 8, 8, 4,
                                     [](uint32_t x, uint32_t y, uint32_t k, uint32_t) {
                                       return Bits(static_cast<float>(100 * k + x + 8 * y));
                                     });
  for (uint32_t k = 0; k < 4; ++k) {
    for (CopyDestFormat dest : {CopyDestFormat::k_32_FLOAT, CopyDestFormat::k_32_32_32_32_FLOAT}) {
      const ResolvedImage r = MustResolve(s, Params(dest, kRect8, static_cast<CopySampleSelect>(k)));
      ASSERT_EQ(r.width_px, 8u);
      for (uint32_t y = 0; y < 8; ++y)
        for (uint32_t x = 0; x < 8; ++x)
          EXPECT_EQ(FromBits(r.words[r.WordIndex(x, y)]), static_cast<float>(100 * k + x + 8 * y));
    }
  }
  // 2x: k3 is sanitized to k1, k2 to k0.
  const SurfaceImage s2 =
      MakeSurface(formats::ColorFormat::k_32_FLOAT, 8, 8, 2,
                  [](uint32_t, uint32_t, uint32_t k, uint32_t) { return Bits(static_cast<float>(k + 1)); });
  EXPECT_EQ(
      FromBits(MustResolve(s2, Params(CopyDestFormat::k_32_FLOAT, kRect8, CopySampleSelect::k3)).words[0]),
      2.0f);
  EXPECT_EQ(
      FromBits(MustResolve(s2, Params(CopyDestFormat::k_32_FLOAT, kRect8, CopySampleSelect::k2)).words[0]),
      1.0f);
}

// --- Averaging and exponent bias
// ----------------------------------------------------------------------------------

TEST(ResolveAverage, F32SumInSampleOrderThenOneScale) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> dist(-1000.0f, 1000.0f);
  std::vector<float> values(8 * 8 * 4);
  for (float& v : values) v = dist(rng);
  const SurfaceImage s = MakeSurface(
      formats::ColorFormat::k_32_FLOAT, 8, 8, 4,
      [&](uint32_t x, uint32_t y, uint32_t k, uint32_t) { return Bits(values[(y * 8 + x) * 4 + k]); });
  for (int32_t bias : {0, 3, -7}) {
    const float scale = std::ldexp(1.0f, bias);
    const ResolvedImage r01 =
        MustResolve(s, Params(CopyDestFormat::k_32_FLOAT, kRect8, CopySampleSelect::k01, bias));
    const ResolvedImage r23 =
        MustResolve(s, Params(CopyDestFormat::k_32_FLOAT, kRect8, CopySampleSelect::k23, bias));
    const ResolvedImage r4 =
        MustResolve(s, Params(CopyDestFormat::k_32_FLOAT, kRect8, CopySampleSelect::k0123, bias));
    for (uint32_t i = 0; i < 64; ++i) {
      const float* v = &values[i * 4];
      // The factor 2^bias * 0.5 (* 0.5) is formed first, then one multiply of the f32 sum.
      EXPECT_EQ(FromBits(r01.words[i]), (v[0] + v[1]) * (scale * 0.5f));
      EXPECT_EQ(FromBits(r23.words[i]), (v[2] + v[3]) * (scale * 0.5f));
      EXPECT_EQ(FromBits(r4.words[i]), (((v[0] + v[1]) + v[2]) + v[3]) * (scale * 0.25f));
      // And it is close to the exact mean.
      const double mean = (double{v[0]} + v[1] + v[2] + v[3]) / 4.0 * std::ldexp(1.0, bias);
      EXPECT_NEAR(FromBits(r4.words[i]), mean, std::fabs(mean) * 1e-6 + 1e-4);
    }
  }
}

TEST(ResolveAverage, OrderOfOperationsIsVisible) {
  // 1 + 2^-24 rounds back to 1 at each step, so the f32 order gives exactly 0.25, not (1 + 3 * 2^-24) / 4.
  const std::array<float, 4> v = {1.0f, std::ldexp(1.0f, -24), std::ldexp(1.0f, -24), std::ldexp(1.0f, -24)};
  const SurfaceImage s = MakeSurface(formats::ColorFormat::k_32_FLOAT, 8, 8, 4,
                                     [&](uint32_t, uint32_t, uint32_t k, uint32_t) { return Bits(v[k]); });
  const ResolvedImage r = MustResolve(s, Params(CopyDestFormat::k_32_FLOAT, kRect8, CopySampleSelect::k0123));
  EXPECT_EQ(FromBits(r.words[0]), 0.25f);
  EXPECT_NE(static_cast<double>(FromBits(r.words[0])), (1.0 + 3.0 * std::ldexp(1.0, -24)) / 4.0);
}

TEST(ResolveAverage, Unorm8FourSamplesTo8888) {
  // 4x 8888: sample k's channel c code = (37 * k + 61 * c + 3 * x) & 255. Average decodes n / 255 per sample.
  const auto code = [](uint32_t x, uint32_t k, uint32_t c) { return (37 * k + 61 * c + 3 * x) & 255u; };
  const SurfaceImage s =
      MakeSurface(formats::ColorFormat::k_8_8_8_8, 8, 8, 4, [&](uint32_t x, uint32_t, uint32_t k, uint32_t) {
        return code(x, k, 0) | code(x, k, 1) << 8 | code(x, k, 2) << 16 | code(x, k, 3) << 24;
      });
  const ResolvedImage r = MustResolve(s, Params(CopyDestFormat::k_8_8_8_8, kRect8, CopySampleSelect::k0123));
  for (uint32_t x = 0; x < 8; ++x) {
    for (uint32_t c = 0; c < 4; ++c) {
      float sum = static_cast<float>(code(x, 0, c)) / 255.0f;
      for (uint32_t k = 1; k < 4; ++k) sum += static_cast<float>(code(x, k, c)) / 255.0f;
      const uint32_t want = Unorm(sum * 0.25f, 8);
      EXPECT_EQ((r.words[r.WordIndex(x, 0)] >> (8 * c)) & 255u, want) << x << " " << c;
      // Within one code of the exactly rounded mean.
      const double exact = (code(x, 0, c) + code(x, 1, c) + code(x, 2, c) + code(x, 3, c)) / 4.0;
      EXPECT_LE(std::fabs(static_cast<double>(want) - std::floor(exact + 0.5)), 1.0);
    }
  }
}

TEST(ResolveBias, PowersOfTwoBothWaysAndRange) {
  const SurfaceImage s = MakeSurface(formats::ColorFormat::k_32_FLOAT, 8, 8, 1,
                                     [](uint32_t, uint32_t, uint32_t, uint32_t) { return Bits(1.5f); });
  for (int32_t bias : {-32, -5, -1, 1, 3, 31}) {
    const ResolvedImage r =
        MustResolve(s, Params(CopyDestFormat::k_32_FLOAT, kRect8, CopySampleSelect::k0, bias));
    EXPECT_EQ(FromBits(r.words[0]), static_cast<float>(std::ldexp(1.5, bias))) << bias;
  }
  EXPECT_EQ(ExpBiasFactor(-32, 4), std::ldexp(1.0f, -34));
  EXPECT_EQ(ExpBiasFactor(31, 2), std::ldexp(1.0f, 30));
  EXPECT_FALSE(Resolve(s, Params(CopyDestFormat::k_32_FLOAT, kRect8, CopySampleSelect::k0, 32)).has_value());
  EXPECT_FALSE(Resolve(s, Params(CopyDestFormat::k_32_FLOAT, kRect8, CopySampleSelect::k0, -33)).has_value());
  // 8888 code 200 with bias -1 -> trunc(200/255 * 0.5 * 255 + 0.5) = 100; bias +1 saturates to 255.
  const SurfaceImage c = MakeSurface(formats::ColorFormat::k_8_8_8_8, 8, 8, 1,
                                     [](uint32_t, uint32_t, uint32_t, uint32_t) { return 0xC8C8C8C8u; });
  EXPECT_EQ(MustResolve(c, Params(CopyDestFormat::k_8_8_8_8, kRect8, CopySampleSelect::k0, -1)).words[0],
            0x64646464u);
  EXPECT_EQ(MustResolve(c, Params(CopyDestFormat::k_8_8_8_8, kRect8, CopySampleSelect::k0, 1)).words[0],
            0xFFFFFFFFu);
}

// --- R/B swap
// ---------------------------------------------------------------------------------------------------

TEST(ResolveSwap, ConvertPathSwapsChannelsBitwisePathSwapsFields) {
  const uint32_t px = 0x44332211u;  // R = 0x11, G = 0x22, B = 0x33, A = 0x44
  const SurfaceImage s = MakeSurface(formats::ColorFormat::k_8_8_8_8, 8, 8, 1,
                                     [&](uint32_t, uint32_t, uint32_t, uint32_t) { return px; });
  ResolveParams p = Params(CopyDestFormat::k_8_8_8_8, kRect8);
  p.swap_red_blue = true;
  EXPECT_EQ(MustResolve(s, p).words[0], 0x44112233u);  // bitwise path
  p.dest_format = CopyDestFormat::k_2_10_10_10;        // convert path
  const auto u10 = [](uint32_t c8) { return Unorm(static_cast<float>(c8) / 255.0f, 10); };
  EXPECT_EQ(MustResolve(s, p).words[0],
            u10(0x33) | u10(0x22) << 10 | u10(0x11) << 20 | Unorm(0x44 / 255.0f, 2) << 30);

  const uint32_t px10 = 0x1u | 0x2u << 10 | 0x3u << 20 | 2u << 30;
  const SurfaceImage t = MakeSurface(formats::ColorFormat::k_2_10_10_10, 8, 8, 1,
                                     [&](uint32_t, uint32_t, uint32_t, uint32_t) { return px10; });
  p.dest_format = CopyDestFormat::k_2_10_10_10;
  EXPECT_EQ(MustResolve(t, p).words[0], 0x3u | 0x2u << 10 | 0x1u << 20 | 2u << 30);

  const SurfaceImage h = MakeSurface(
      formats::ColorFormat::k_16_16_16_16_FLOAT, 8, 8, 1,
      [](uint32_t, uint32_t, uint32_t, uint32_t w) { return w == 0 ? 0x2222'1111u : 0x4444'3333u; });
  p.dest_format = CopyDestFormat::k_16_16_16_16_FLOAT;
  const ResolvedImage rh = MustResolve(h, p);
  EXPECT_EQ(rh.words[0], 0x2222'3333u);
  EXPECT_EQ(rh.words[1], 0x4444'1111u);

  // 16_16_FLOAT: the bitwise path ignores the swap (Xenia); the convert path moves B (= 0) into R.
  const SurfaceImage g = MakeSurface(formats::ColorFormat::k_16_16_FLOAT, 8, 8, 1,
                                     [](uint32_t, uint32_t, uint32_t, uint32_t) { return 0x4000'3C00u; });
  p.dest_format = CopyDestFormat::k_16_16_FLOAT;
  EXPECT_EQ(MustResolve(g, p).words[0], 0x4000'3C00u);
  ResolveOptions convert;
  convert.bitwise_copy_when_equivalent = false;
  EXPECT_EQ(MustResolve(g, p, convert).words[0], 0x4000'0000u);
}

// --- Endian
// -----------------------------------------------------------------------------------------------------

TEST(ResolveEndian, SwapsEachDwordAndTheTextureUndoesIt) {
  EXPECT_EQ(EndianSwap32(0x11223344u, Endian128::kNone), 0x11223344u);
  EXPECT_EQ(EndianSwap32(0x11223344u, Endian128::k8in16), 0x22114433u);
  EXPECT_EQ(EndianSwap32(0x11223344u, Endian128::k8in32), 0x44332211u);
  EXPECT_EQ(EndianSwap32(0x11223344u, Endian128::k16in32), 0x33441122u);
  const SurfaceImage s = MakeSurface(
      formats::ColorFormat::k_16_16_16_16_FLOAT, 8, 8, 1,
      [](uint32_t x, uint32_t, uint32_t, uint32_t w) { return w == 0 ? 0x3800'3400u + x : 0x3C00'3A00u; });
  for (Endian128 e : {Endian128::kNone, Endian128::k8in16, Endian128::k8in32, Endian128::k16in32}) {
    ResolveParams p = Params(CopyDestFormat::k_16_16_16_16_FLOAT, kRect8);
    p.dest_endian = e;
    const ResolvedImage r = MustResolve(s, p);
    EXPECT_EQ(r.words[r.WordIndex(3, 0)], EndianSwap32(0x3800'3403u, e));
    EXPECT_EQ(r.words[r.WordIndex(3, 0) + 1], EndianSwap32(0x3C00'3A00u, e));
    const std::vector<uint8_t> bytes = r.Bytes();
    const uint32_t w0 = EndianSwap32(0x3800'3400u, e);
    EXPECT_EQ(bytes[0], w0 & 0xFFu);
    EXPECT_EQ(bytes[3], w0 >> 24);
    // The texture unit (fetch endianness = the resolve's) reads the original values back.
    const core::Expected<Texture> t = ResolvedImageToTexture(r);
    ASSERT_TRUE(t.has_value()) << t.error().message;
    const std::array<float, 4> texel = FetchTexel(*t, 0, 0, 0, 0, false);
    EXPECT_EQ(texel[0], 0.25f);
    EXPECT_EQ(texel[1], 0.5f);
    EXPECT_EQ(texel[2], 0.75f);
    EXPECT_EQ(texel[3], 1.0f);
  }
}

// --- copy_command and the 7e3 -> 2_10_10_10 question (docs/evidence/xenos.md §8)
// ------------------------------------------------

TEST(ResolveCopyCommand, RawAndTheHalo3FrontBufferSettings) {
  // 7e3 1.0 = 0x180 in R, 0.5 = 0x100 in G, 31.875 = 0x3FF in B, alpha 3.
  const uint32_t px = 0x180u | 0x100u << 10 | 0x3FFu << 20 | 3u << 30;
  const SurfaceImage s =
      MakeSurface(formats::ColorFormat::k_2_10_10_10_FLOAT, 8, 8, 4,
                  [&](uint32_t, uint32_t, uint32_t k, uint32_t) { return k == 0 ? px : 0u; });
  ResolveParams p = Params(CopyDestFormat::k_2_10_10_10, kRect8);
  // Xenia: converted to UNORM10 (1.0 -> 1023, 0.5 -> 512, 31.875 saturates).
  EXPECT_EQ(MustResolve(s, p).words[0], 1023u | 512u << 10 | 1023u << 20 | 3u << 30);
  p.copy_command = CopyCommand::kRaw;  // raw is convert under the default policy
  EXPECT_EQ(MustResolve(s, p).words[0], 1023u | 512u << 10 | 1023u << 20 | 3u << 30);
  ResolveOptions raw;
  raw.copy_command = CopyCommandPolicy::kRawCopiesBits;
  p.sample_select = CopySampleSelect::k0123;  // bypassed: the first sample, no averaging, no bias
  p.exp_bias = 4;
  EXPECT_EQ(MustResolve(s, p, raw).words[0], px);
  p.dest_format = CopyDestFormat::k_16_16_16_16_FLOAT;
  EXPECT_FALSE(Resolve(s, p, raw).has_value());  // 32 vs 64 bpp
  p.copy_command = CopyCommand::kConstantOne;
  EXPECT_FALSE(Resolve(s, p).has_value());
  // The bitwise-equivalence option: single sample, bias 0.
  ResolveOptions halo;
  halo.float7e3_to_2_10_10_10 = Float7e3To2_10_10_10::kRawBits;
  ResolveParams q = Params(CopyDestFormat::k_2_10_10_10, kRect8);
  EXPECT_EQ(MustResolve(s, q, halo).words[0], px);
  q.swap_red_blue = true;
  EXPECT_EQ(MustResolve(s, q, halo).words[0], 0x3FFu | 0x100u << 10 | 0x180u << 20 | 3u << 30);
}

// --- Rectangles
// -------------------------------------------------------------------------------------------------

TEST(ResolveRect, ExpandsOrRequiresAlignmentThenClips) {
  EXPECT_EQ(*ResolveRectangle({3, 5, 18, 10}, 64, 64, RectAlignment::kExpandTo8), (PixelRect{0, 0, 24, 16}));
  EXPECT_EQ(*ResolveRectangle({9, 9, 1, 1}, 64, 64, RectAlignment::kExpandTo8), (PixelRect{8, 8, 8, 8}));
  EXPECT_EQ(*ResolveRectangle({0, 0, 18, 10}, 20, 12, RectAlignment::kExpandTo8), (PixelRect{0, 0, 20, 12}));
  EXPECT_FALSE(ResolveRectangle({3, 5, 18, 10}, 64, 64, RectAlignment::kRequire8).has_value());
  EXPECT_EQ(*ResolveRectangle({8, 16, 24, 8}, 64, 64, RectAlignment::kRequire8), (PixelRect{8, 16, 24, 8}));
  EXPECT_FALSE(ResolveRectangle({0, 0, 0, 8}, 64, 64, RectAlignment::kExpandTo8).has_value());
  EXPECT_FALSE(ResolveRectangle({64, 0, 8, 8}, 64, 64, RectAlignment::kExpandTo8).has_value());
  // The resolved image covers the rectangle, offset into the surface.
  const SurfaceImage s = MakeSurface(formats::ColorFormat::k_32_FLOAT, 32, 32, 1,
                                     [](uint32_t x, uint32_t y, uint32_t, uint32_t) { return x + 100 * y; });
  const ResolvedImage r = MustResolve(s, Params(CopyDestFormat::k_32_FLOAT, {10, 17, 3, 3}));
  EXPECT_EQ(r.source_rect, (PixelRect{8, 16, 8, 8}));
  EXPECT_EQ(r.words[r.WordIndex(1, 2)], 9u + 100u * 18u);
}

// --- Hand-over to the texture unit and the renderer
// --------------------------------------------------------------

TEST(ResolveTexture, FormatsTheTextureUnitReads) {
  const SurfaceImage s = MakeSurface(
      formats::ColorFormat::k_32_FLOAT, 8, 8, 1,
      [](uint32_t x, uint32_t, uint32_t, uint32_t) { return Bits(static_cast<float>(x) * 0.5f); });
  for (CopyDestFormat f : {CopyDestFormat::k_8_8_8_8, CopyDestFormat::k_2_10_10_10,
                           CopyDestFormat::k_16_16_FLOAT, CopyDestFormat::k_16_16_16_16_FLOAT,
                           CopyDestFormat::k_32_FLOAT, CopyDestFormat::k_32_32_32_32_FLOAT}) {
    const ResolvedImage r = MustResolve(s, Params(f, kRect8));
    const core::Expected<Texture> t = ResolvedImageToTexture(r);
    ASSERT_TRUE(t.has_value()) << CopyDestFormatName(f);
    EXPECT_EQ(t->WidthPx(), 8u);
    const core::ImageRgba32f decoded = DecodeResolvedImage(r);
    for (uint32_t x = 0; x < 8; ++x) {
      const float want = f == CopyDestFormat::k_8_8_8_8
                             ? static_cast<float>(Unorm(static_cast<float>(x) * 0.5f, 8)) / 255.0f
                         : f == CopyDestFormat::k_2_10_10_10
                             ? static_cast<float>(Unorm(static_cast<float>(x) * 0.5f, 10)) / 1023.0f
                             : static_cast<float>(x) * 0.5f;
      EXPECT_EQ(FetchTexel(*t, 0, 0, x, 0, false)[0], want) << CopyDestFormatName(f) << " " << x;
      EXPECT_EQ(decoded.pixels[x * 4], want) << CopyDestFormatName(f) << " " << x;
    }
  }
  for (CopyDestFormat f :
       {CopyDestFormat::k_16_16, CopyDestFormat::k_16_16_16_16, CopyDestFormat::k_32_32_FLOAT}) {
    EXPECT_FALSE(ResolvedImageToTexture(MustResolve(s, Params(f, kRect8))).has_value());
  }
}

TEST(ResolvePass, ResolvesARendererFrame) {
  Renderer renderer;
  TargetSetup setup;
  setup.width_px = 16;
  setup.height_px = 16;
  setup.msaa = formats::MsaaSamples::k4x;
  setup.colors.push_back({formats::ColorFormat::k_2_10_10_10_FLOAT, 0});
  ASSERT_TRUE(renderer.BeginPass(setup).has_value());
  const uint32_t px = 0x180u | 0x100u << 10 | 0x080u << 20 | 2u << 30;  // (1, 0.5, 0.25, 2/3)
  EXPECT_TRUE(renderer.ClearColor(0, {px, 0}).has_value());
  PassOutput frame = renderer.EndPass();
  ResolveParams p = Params(CopyDestFormat::k_16_16_16_16_FLOAT, {0, 0, 16, 16}, CopySampleSelect::k0123);
  const core::Expected<ResolvedImage> r = ResolvePass(frame, p);
  ASSERT_TRUE(r.has_value()) << r.error().message;
  // Four equal samples average to themselves exactly.
  const float a = 2.0f / 3.0f;
  const uint32_t alpha =
      formats::XenosHalf::Encode((((a + a) + a) + a) * 0.25f, formats::Fp16Range::kIeee65504,
                                 formats::Fp16Rounding::kNearestEven)
          .Bits();
  EXPECT_EQ(r->words[0], 0x3800'3C00u);
  EXPECT_EQ(r->words[1], 0x3400u | alpha << 16);
  EXPECT_EQ(alpha, 0x3955u);  // docs/evidence/xenos.md §1.5: 2/3 -> 0x3955, and this sum happens to be exact
  p.source = 1;
  EXPECT_FALSE(ResolvePass(frame, p).has_value());
}

}  // namespace
}  // namespace xs::raster
