// Resolve: sample selection and its sanitizing, 2x/4x averaging in the f32 order of operations, exponent
// bias, R/B swap, every destination format, endian swaps, the bitwise path, raw-bit clears, depth copies, the
// exhaustive 7e3 -> fp16 bit-exactness of docs/evidence/xenos.md §1.5, the 16_16 -1 clamp option, the gamma
// and copy-command settings, the texture hand-over. Expected values are computed here from the rules of
// docs/evidence/xenos.md (§1.2 7e3 decode, §2 unorm/fixed16 rules, §4.3-4.4) with literal arithmetic, not by
// calling the pipeline.
#include "raster/resolve.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <random>
#include <vector>

#include "raster/renderer.h"
#include "raster/texture.h"

namespace xs::raster {
namespace {

uint32_t Bits(float f) {
  uint32_t u;
  std::memcpy(&u, &f, 4);
  return u;
}
float FromBits(uint32_t u) {
  float f;
  std::memcpy(&f, &u, 4);
  return f;
}

// A colour surface whose dword `word` of sample `s` at (x, y) is fill(x, y, s, word).
SurfaceImage MakeSurface(formats::ColorFormat format, uint32_t w, uint32_t h, uint32_t samples,
                         const std::function<uint32_t(uint32_t, uint32_t, uint32_t, uint32_t)>& fill) {
  SurfaceImage s;
  s.color_format = format;
  s.width_px = w;
  s.height_px = h;
  s.samples = samples;
  s.words_per_sample =
      (format == formats::ColorFormat::k_16_16_16_16 || format == formats::ColorFormat::k_16_16_16_16_FLOAT ||
       format == formats::ColorFormat::k_32_32_FLOAT)
          ? 2u
          : 1u;
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < w; ++x)
      for (uint32_t k = 0; k < samples; ++k)
        for (uint32_t word = 0; word < s.words_per_sample; ++word) s.words.push_back(fill(x, y, k, word));
  return s;
}

SurfaceImage MakeDepthSurface(formats::DepthFormat format, uint32_t w, uint32_t h, uint32_t samples,
                              const std::function<uint32_t(uint32_t, uint32_t, uint32_t)>& fill) {
  SurfaceImage s;
  s.is_depth = true;
  s.depth_format = format;
  s.width_px = w;
  s.height_px = h;
  s.samples = samples;
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < w; ++x)
      for (uint32_t k = 0; k < samples; ++k) s.words.push_back(fill(x, y, k));
  return s;
}

ResolveParams Params(CopyDestFormat dest, PixelRect rect, CopySampleSelect select = CopySampleSelect::k0,
                     int32_t bias = 0) {
  ResolveParams p;
  p.dest_format = dest;
  p.rect = rect;
  p.sample_select = select;
  p.exp_bias = bias;
  return p;
}

ResolvedImage MustResolve(const SurfaceImage& s, const ResolveParams& p, const ResolveOptions& o = {}) {
  core::Expected<ResolvedImage> r = Resolve(s, p, o);
  if (!r) ADD_FAILURE() << r.error().message;
  return r ? *r : ResolvedImage{};
}

// docs/evidence/xenos.md §2: unorm pack trunc(sat(x) * (2^n - 1) + 0.5) as f32 operations.
uint32_t Unorm(float x, int bits) {
  const float sat = x > 0.0f ? (x < 1.0f ? x : 1.0f) : 0.0f;
  const auto scale = static_cast<float>((1u << bits) - 1u);
  return static_cast<uint32_t>(sat * scale + 0.5f);
}

// docs/evidence/xenos.md §1.2, literally: e == 0: m / 512; else 2^(e-3) * (1 + m/128).
double Float7e3Value(uint32_t code) {
  const uint32_t e = (code >> 7) & 7u, m = code & 0x7Fu;
  return e == 0 ? m / 512.0 : std::ldexp(1.0 + m / 128.0, static_cast<int>(e) - 3);
}

// IEEE-layout fp16 value of a code whose exponent is below 31 (the only ones a 7e3 value can produce).
double HalfValue(uint32_t code) {
  const uint32_t e = (code >> 10) & 31u, m = code & 0x3FFu;
  const double magnitude =
      e == 0 ? std::ldexp(m, -24) : std::ldexp(1.0 + m / 1024.0, static_cast<int>(e) - 15);
  return (code & 0x8000u) ? -magnitude : magnitude;
}

constexpr PixelRect kRect8{0, 0, 8, 8};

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

// --- Bitwise path
// -----------------------------------------------------------------------------------------------

TEST(ResolveBitwise, EquivalentFormatsCopyTheSelectedSampleBits) {
  struct Pair {
    formats::ColorFormat rt;
    CopyDestFormat dest;
  };
  const std::array<Pair, 8> pairs = {
      {{formats::ColorFormat::k_8_8_8_8, CopyDestFormat::k_8_8_8_8},
       {formats::ColorFormat::k_8_8_8_8_GAMMA, CopyDestFormat::k_8_8_8_8},
       {formats::ColorFormat::k_2_10_10_10, CopyDestFormat::k_2_10_10_10},
       {formats::ColorFormat::k_2_10_10_10_AS_10_10_10_10, CopyDestFormat::k_2_10_10_10},
       {formats::ColorFormat::k_16_16_FLOAT, CopyDestFormat::k_16_16_FLOAT},
       {formats::ColorFormat::k_16_16_16_16_FLOAT, CopyDestFormat::k_16_16_16_16_FLOAT},
       {formats::ColorFormat::k_32_FLOAT, CopyDestFormat::k_32_FLOAT},
       {formats::ColorFormat::k_32_32_FLOAT, CopyDestFormat::k_32_32_FLOAT}}};
  std::mt19937 rng(11);
  for (const Pair& pair : pairs) {
    std::vector<uint32_t> words(16 * 8 * 4 * 2);
    for (uint32_t& w : words) w = static_cast<uint32_t>(rng());
    words[0] = 0x7FC00001u;  // an f32 NaN with payload / fp16 exponent-31 codes
    words[8] = 0xFFFF'7C01u;
    const SurfaceImage s =
        MakeSurface(pair.rt, 16, 8, 4, [&](uint32_t x, uint32_t y, uint32_t k, uint32_t w) {
          return words[((y * 16 + x) * 4 + k) * 2 + w];
        });
    const ResolvedImage r = MustResolve(s, Params(pair.dest, {0, 0, 16, 8}, CopySampleSelect::k2));
    ASSERT_EQ(r.words_per_texel, s.words_per_sample);
    for (uint32_t y = 0; y < 8; ++y)
      for (uint32_t x = 0; x < 16; ++x)
        for (uint32_t w = 0; w < s.words_per_sample; ++w)
          EXPECT_EQ(r.words[r.WordIndex(x, y) + w], s.words[s.WordIndex(x, y, 2) + w]);
  }
}

TEST(ResolveBitwise, ConvertingInsteadAgreesWhereTheRoundTripIsExact) {
  // 8888 (and gamma under both averaging rules): decode n/255 -> pack is the identity for all 2^8 codes.
  ResolveOptions convert;
  convert.bitwise_copy_when_equivalent = false;
  const SurfaceImage c = MakeSurface(formats::ColorFormat::k_8_8_8_8_GAMMA, 256, 1, 1,
                                     [](uint32_t x, uint32_t, uint32_t, uint32_t) {
                                       return x | (255 - x) << 8 | ((x * 7) & 255) << 16 | x << 24;
                                     });
  for (GammaResolveAveraging g : {GammaResolveAveraging::kGammaSpace, GammaResolveAveraging::kLinear}) {
    convert.gamma_averaging = g;
    EXPECT_EQ(MustResolve(c, Params(CopyDestFormat::k_8_8_8_8, {0, 0, 256, 8}), convert).words, c.words);
  }
  // fp16: identity for every code under the extended range; under the IEEE range exponent-31 codes clamp.
  const SurfaceImage h =
      MakeSurface(formats::ColorFormat::k_16_16_FLOAT, 256, 256, 1,
                  [](uint32_t x, uint32_t y, uint32_t, uint32_t) { return (y * 256 + x) | 0x3C00'0000u; });
  const ResolveParams p = Params(CopyDestFormat::k_16_16_FLOAT, {0, 0, 256, 256});
  ResolveOptions ext = convert;
  ext.unknowns.fp16_range = formats::Fp16Range::kExtended131008;
  EXPECT_EQ(MustResolve(h, p, ext).words, h.words);
  const ResolvedImage ieee = MustResolve(h, p, convert);
  for (uint32_t code = 0; code < 65536; ++code) {
    const uint32_t got = ieee.words[code] & 0xFFFFu;
    const bool exponent31 = ((code >> 10) & 31u) == 31u;
    EXPECT_EQ(got, exponent31 ? (code & 0x8000u) | 0x7BFFu : code) << code;
  }
}

// --- Clears
// -----------------------------------------------------------------------------------------------------

TEST(ResolveClear, WritesRawBitsAfterTheCopy) {
  PassOutput frame;
  frame.colors.push_back(
      MakeSurface(formats::ColorFormat::k_2_10_10_10_FLOAT, 20, 20, 2,
                  [](uint32_t x, uint32_t y, uint32_t k, uint32_t) { return x + 100 * y + 10000 * k; }));
  frame.colors.push_back(MakeSurface(formats::ColorFormat::k_16_16_16_16_FLOAT, 20, 20, 2,
                                     [](uint32_t, uint32_t, uint32_t, uint32_t w) { return 7u + w; }));
  frame.depth = MakeDepthSurface(formats::DepthFormat::kD24S8, 20, 20, 2,
                                 [](uint32_t, uint32_t, uint32_t) { return 0x12u; });
  const SurfaceImage before = frame.colors[0];

  ResolveParams p = Params(CopyDestFormat::k_16_16_16_16_FLOAT, {3, 3, 2, 2});  // expands to 0,0 8x8
  p.clear.color = true;
  p.clear.color_bits = {0xDEADBEEFu, 0x01234567u};
  p.clear.depth = true;
  p.clear.depth_bits = 0xFFFFFF00u;
  const core::Expected<ResolvedImage> r = ResolvePass(frame, p);
  ASSERT_TRUE(r.has_value()) << r.error().message;
  EXPECT_EQ(r->source_rect, (PixelRect{0, 0, 8, 8}));
  // The copy saw the old contents: 7e3 code x + 100 y (+ the G field) of sample 0.
  const uint32_t old = before.words[before.WordIndex(5, 2, 0)];
  EXPECT_EQ(r->words[r->WordIndex(5, 2)] & 0xFFFFu,
            formats::XenosHalf::Encode(static_cast<float>(Float7e3Value(old & 0x3FFu)),
                                       formats::Fp16Range::kIeee65504, formats::Fp16Rounding::kNearestEven)
                .Bits());
  for (uint32_t y = 0; y < 20; ++y) {
    for (uint32_t x = 0; x < 20; ++x) {
      const bool inside = x < 8 && y < 8;
      for (uint32_t k = 0; k < 2; ++k) {
        const uint32_t i = frame.colors[0].WordIndex(x, y, k);
        EXPECT_EQ(frame.colors[0].words[i], inside ? 0xDEADBEEFu : before.words[i]);
        EXPECT_EQ(frame.depth->words[frame.depth->WordIndex(x, y, k)], inside ? 0xFFFFFF00u : 0x12u);
        const uint32_t j = frame.colors[1].WordIndex(x, y, k);  // not the source: untouched
        EXPECT_EQ(frame.colors[1].words[j], 7u);
      }
    }
  }
  // 64bpp: low dword <- RB_COLOR_CLEAR (bits.lo), high dword <- RB_COLOR_CLEAR_LO (bits.hi).
  ClearSurfaceRect(frame.colors[1], {8, 8, 8, 8}, {0xAAAAAAAAu, 0x55555555u});
  EXPECT_EQ(frame.colors[1].words[frame.colors[1].WordIndex(9, 9, 1)], 0xAAAAAAAAu);
  EXPECT_EQ(frame.colors[1].words[frame.colors[1].WordIndex(9, 9, 1) + 1], 0x55555555u);
  EXPECT_EQ(frame.colors[1].words[frame.colors[1].WordIndex(7, 9, 1) + 1], 8u);
  // A depth copy does not clear colour.
  ResolveParams d = p;
  d.source = kDepthCopySource;
  d.clear.depth = false;
  d.clear.color_bits = {1u, 2u};
  ASSERT_TRUE(ResolvePass(frame, d).has_value());
  EXPECT_EQ(frame.colors[0].words[0], 0xDEADBEEFu);
}

// --- Depth
// ------------------------------------------------------------------------------------------------------

TEST(ResolveDepth, CopiesOneSampleIgnoringBiasAveragingAndSwap) {
  const SurfaceImage s = MakeDepthSurface(
      formats::DepthFormat::kD24FS8, 8, 8, 4,
      [](uint32_t x, uint32_t y, uint32_t k) { return ((0x100000u * (k + 1) + x + 8 * y) << 8) | (k + 1); });
  ResolveParams p = Params(CopyDestFormat::k_32_FLOAT, kRect8, CopySampleSelect::k0123, 5);
  p.source = kDepthCopySource;
  p.swap_red_blue = true;
  const std::array<std::pair<CopySampleSelect, uint32_t>, 5> cases = {{{CopySampleSelect::k0123, 0},
                                                                       {CopySampleSelect::k01, 0},
                                                                       {CopySampleSelect::k23, 2},
                                                                       {CopySampleSelect::k3, 3},
                                                                       {CopySampleSelect::k1, 1}}};
  for (const auto& [select, sample] : cases) {
    p.sample_select = select;
    const ResolvedImage r = MustResolve(s, p);
    EXPECT_EQ(r.format, CopyDestFormat::k_24_8_FLOAT);
    for (uint32_t y = 0; y < 8; ++y)
      for (uint32_t x = 0; x < 8; ++x)
        EXPECT_EQ(r.words[r.WordIndex(x, y)], s.words[s.WordIndex(x, y, sample)]);
  }
  const SurfaceImage d24 =
      MakeDepthSurface(formats::DepthFormat::kD24S8, 8, 8, 2,
                       [](uint32_t, uint32_t, uint32_t k) { return k == 0 ? 0xFFFFFF07u : 0x80000003u; });
  p.sample_select = CopySampleSelect::k01;  // 2x depth: -> k0
  const ResolvedImage r = MustResolve(d24, p);
  EXPECT_EQ(r.format, CopyDestFormat::k_24_8);
  EXPECT_EQ(r.words[0], 0xFFFFFF07u);
  const core::ImageRgba32f f = DecodeResolvedImage(r);
  EXPECT_EQ(f.pixels[0], 1.0f);
  EXPECT_EQ(f.pixels[1], 7.0f / 255.0f);
  // The source select must agree with the surface.
  p.source = 0;
  EXPECT_FALSE(Resolve(d24, p).has_value());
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
