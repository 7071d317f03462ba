// Resolve raw-bit paths: the bitwise copy of equivalent formats (and its agreement with converting where the
// round trip is exact), raw-bit clears after the copy, and depth copies of one sample that ignore bias,
// averaging and swap (docs/evidence/xenos.md §4.3-4.4). Expected values are computed here with literal
// arithmetic, not by calling the pipeline.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

#include "raster/resolve.h"
#include "tests/raster/resolve_test_util.h"

namespace xs::raster {
namespace {

using resolve_test::Bits;
using resolve_test::Float7e3Value;
using resolve_test::kRect8;
using resolve_test::MakeDepthSurface;
using resolve_test::MakeSurface;
using resolve_test::MustResolve;
using resolve_test::Params;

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

}  // namespace
}  // namespace xs::raster
