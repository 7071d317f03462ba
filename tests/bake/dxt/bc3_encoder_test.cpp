// The BC3 encoder against independent oracles: exhaustive endpoint search (alpha, single colours), the
// decoder's own palette (index choice), and libsquish / stb_dxt on the same images, all decoded with the
// Xenos (Xenia) palette rule the encoder targets (docs/evidence/xenos.md §6).
#include "bake/dxt/bc3_encoder.h"

#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cstdio>

#include "bake/dxt/references/reference_encoders.h"
#include "tests/bake/dxt/bc3_test_images.h"

namespace xs::bake {
namespace {

using test::Bc3TestPattern;

constexpr Bc3TestPattern kPatterns[] = {Bc3TestPattern::kSmooth, Bc3TestPattern::kNoisyGradient,
                                        Bc3TestPattern::kEdges, Bc3TestPattern::kRandom};

std::array<formats::Rgba8, 16> BlockAt(const std::vector<formats::Rgba8>& image, int width, int bx, int by) {
  std::array<formats::Rgba8, 16> block{};
  for (int i = 0; i < 16; ++i)
    block[i] = image[static_cast<std::size_t>(by * 4 + i / 4) * width + bx * 4 + i % 4];
  return block;
}

uint64_t Bc4SquaredError(uint32_t a0, uint32_t a1, const std::array<uint8_t, 16>& values) {
  const auto palette = formats::Bc4Palette(a0, a1);
  uint64_t sum = 0;
  for (const uint8_t v : values) {
    int best = 1 << 30;
    for (const uint8_t p : palette) best = std::min(best, (int{v} - int{p}) * (int{v} - int{p}));
    sum += static_cast<uint64_t>(best);
  }
  return sum;
}

// Alpha: the error of the chosen pair against the best of all 65,536 pairs (both codebooks). Measured on
// these blocks: optimal in 78 of 88, never above 1.5x the optimum; the bounds below keep that quality.
TEST(Bc4Encoder, NearTheExhaustiveOptimum) {
  int blocks = 0, optimal = 0;
  for (const Bc3TestPattern pattern : kPatterns) {
    const auto image = test::MakeBc3TestImage(pattern, 32, 32, 3);
    for (int b = 0; b < 64; b += 3) {
      std::array<uint8_t, 16> values{};
      const auto texels = BlockAt(image, 32, b % 8, b / 8);
      for (int i = 0; i < 16; ++i) values[i] = texels[i].a;
      const auto block = EncodeBc4Block(values);
      const uint64_t ours = Bc4SquaredError(block[0], block[1], values);
      uint64_t best = UINT64_MAX;
      for (uint32_t a0 = 0; a0 < 256; ++a0)
        for (uint32_t a1 = 0; a1 < 256; ++a1) best = std::min(best, Bc4SquaredError(a0, a1, values));
      ++blocks;
      optimal += ours == best ? 1 : 0;
      EXPECT_LE(ours * 2, best * 3) << "block " << b << " ours " << ours << " optimum " << best;
    }
  }
  EXPECT_GE(optimal * 10, blocks * 8) << optimal << " of " << blocks << " optimal";
}

TEST(Bc4Encoder, ConstantAndTwoLevelBlocksAreExact) {
  for (int v = 0; v < 256; ++v) {
    std::array<uint8_t, 16> values{};
    values.fill(static_cast<uint8_t>(v));
    const auto block = EncodeBc4Block(values);
    EXPECT_EQ(Bc4SquaredError(block[0], block[1], values), 0u) << v;
    for (int i = 0; i < 16; i += 2) values[i] = 0;  // v and 0: exact in either codebook
    for (int i = 1; i < 16; i += 4) values[i] = 255;
    const auto mixed = EncodeBc4Block(values);
    EXPECT_EQ(Bc4SquaredError(mixed[0], mixed[1], values), 0u) << v;
  }
}

// The best 5:6:5 pair for one colour by exhaustive search per channel (channels are independent given the
// shared index; index 0/1 = an endpoint, 2/3 = one third of the way, symmetric), through Bc1Palette itself.
uint64_t BestSingleColourError(const formats::Rgba8& c) {
  uint64_t best_total = UINT64_MAX;
  for (const bool third : {false, true}) {
    uint64_t total = 0;
    for (int channel = 0; channel < 3; ++channel) {
      const int bits = channel == 1 ? 6 : 5, shift = channel == 0 ? 11 : channel == 1 ? 5 : 0;
      const int v = channel == 0 ? c.r : channel == 1 ? c.g : c.b;
      int best = 1 << 30;
      for (int e0 = 0; e0 < (1 << bits); ++e0) {
        for (int e1 = 0; e1 < (third ? (1 << bits) : 1); ++e1) {
          const auto palette =
              formats::Bc1Palette(static_cast<uint32_t>(e0 << shift), static_cast<uint32_t>(e1 << shift),
                                  false, formats::Bc1PaletteRounding::kXeniaFloorThirds);
          const formats::Rgba8 entry = palette[third ? 2 : 0];
          const int got = channel == 0 ? entry.r : channel == 1 ? entry.g : entry.b;
          best = std::min(best, (v - got) * (v - got));
        }
      }
      total += static_cast<uint64_t>(best);
    }
    best_total = std::min(best_total, total);
  }
  return best_total;
}

TEST(Bc3Encoder, SingleColourBlocksAreOptimal) {
  for (int i = 0; i < 256 + 64; ++i) {
    const uint32_t h = test::TestHash(static_cast<uint32_t>(i));
    const formats::Rgba8 c =
        i < 256
            ? formats::Rgba8{static_cast<uint8_t>(i), static_cast<uint8_t>(i), static_cast<uint8_t>(i), 255}
            : formats::Rgba8{static_cast<uint8_t>(h), static_cast<uint8_t>(h >> 8),
                             static_cast<uint8_t>(h >> 16), static_cast<uint8_t>(h >> 24)};
    std::array<formats::Rgba8, 16> texels{};
    texels.fill(c);
    const auto block = EncodeBc3Block(texels);
    const uint64_t alpha_error = 0;  // constant alpha is exact (above)
    EXPECT_EQ(Bc3BlockSquaredError(block, texels, formats::Bc1PaletteRounding::kXeniaFloorThirds),
              BestSingleColourError(c) * 16 + alpha_error)
        << int{c.r} << "," << int{c.g} << "," << int{c.b};
  }
}

// Every texel's index is a nearest entry of the decoded palettes (colour and alpha separately).
TEST(Bc3Encoder, IndicesPickTheNearestDecodedEntry) {
  for (const Bc3TestPattern pattern : kPatterns) {
    const auto image = test::MakeBc3TestImage(pattern, 16, 16, 7);
    for (int b = 0; b < 16; ++b) {
      const auto texels = BlockAt(image, 16, b % 4, b / 4);
      const auto block = EncodeBc3Block(texels);
      const auto decoded = formats::DecodeDxt5Block(block);
      const auto colours =
          formats::Bc1Palette(formats::LoadLe16(block, 8), formats::LoadLe16(block, 10), false, {});
      const auto alphas = formats::Bc4Palette(block[0], block[1]);
      for (int i = 0; i < 16; ++i) {
        const auto d2 = [&](const formats::Rgba8& p) {
          return (p.r - texels[i].r) * (p.r - texels[i].r) + (p.g - texels[i].g) * (p.g - texels[i].g) +
                 (p.b - texels[i].b) * (p.b - texels[i].b);
        };
        for (const formats::Rgba8& p : colours)
          EXPECT_LE(d2(decoded[i]), d2(p)) << "block " << b << " texel " << i;
        for (const uint8_t a : alphas)
          EXPECT_LE(std::abs(decoded[i].a - texels[i].a), std::abs(a - texels[i].a));
      }
    }
  }
}

// The bar: PSNR at least libsquish's cluster fit on every test image, colour and alpha each, with
// everything decoded by the Xenos rule. stb_dxt (high quality) is printed beside it.
TEST(Bc3Encoder, PsnrAtLeastLibsquishClusterFit) {
  for (const Bc3TestPattern pattern : kPatterns) {
    const int w = 64, h = 48;
    const auto image = test::MakeBc3TestImage(pattern, w, h, 1);
    const auto ours = DecodeBc3Image(EncodeBc3Image(image, w, h), w, h);
    const auto squish = DecodeBc3Image(EncodeBc3ImageSquishClusterFit(image, w, h), w, h);
    const auto stb = DecodeBc3Image(EncodeBc3ImageStbHighQuality(image, w, h), w, h);
    const double ours_rgb = test::Bc3Psnr(image, ours, false),
                 squish_rgb = test::Bc3Psnr(image, squish, false);
    const double ours_rgba = test::Bc3Psnr(image, ours, true),
                 squish_rgba = test::Bc3Psnr(image, squish, true);
    std::printf(
        "pattern %d: PSNR rgb ours %.3f squish %.3f stb %.3f; rgba ours %.3f squish %.3f stb %.3f dB\n",
        static_cast<int>(pattern), ours_rgb, squish_rgb, test::Bc3Psnr(image, stb, false), ours_rgba,
        squish_rgba, test::Bc3Psnr(image, stb, true));
    EXPECT_GE(ours_rgb, squish_rgb);
    EXPECT_GE(ours_rgba, squish_rgba);
  }
}

TEST(Bc3Encoder, ImageBytesDoNotDependOnThreadCount) {
  const auto image = test::MakeBc3TestImage(Bc3TestPattern::kNoisyGradient, 61, 37, 9);
  std::vector<uint8_t> one, two;
  tbb::task_arena(1).execute([&] { one = EncodeBc3Image(image, 61, 37); });
  tbb::task_arena(2).execute([&] { two = EncodeBc3Image(image, 61, 37); });
  EXPECT_EQ(one, two);
}

// Edge blocks repeat the last column and row: each block equals the block encoded from the clamped texels,
// and the decoded image keeps the input size.
TEST(Bc3Encoder, EdgeBlocksRepeatTheLastRowAndColumn) {
  const int w = 6, h = 5;
  const auto image = test::MakeBc3TestImage(Bc3TestPattern::kSmooth, w, h, 2);
  const auto blocks = EncodeBc3Image(image, w, h);
  ASSERT_EQ(blocks.size(), 2u * 2u * 16u);
  for (int by = 0; by < 2; ++by) {
    for (int bx = 0; bx < 2; ++bx) {
      std::array<formats::Rgba8, 16> texels{};
      for (int i = 0; i < 16; ++i)
        texels[i] = image[static_cast<std::size_t>(std::min(by * 4 + i / 4, h - 1)) * w +
                          std::min(bx * 4 + i % 4, w - 1)];
      const auto expected = EncodeBc3Block(texels);
      EXPECT_TRUE(std::equal(expected.begin(), expected.end(), blocks.begin() + (by * 2 + bx) * 16));
    }
  }
  EXPECT_EQ(DecodeBc3Image(blocks, w, h).size(), static_cast<std::size_t>(w * h));
}

}  // namespace
}  // namespace xs::bake
