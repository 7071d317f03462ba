// The banding metric (compare/banding.h) on synthetic images whose level counts are known by construction:
// a smooth ramp quantised to a known number of steps, texture that must not count, borders and non-finite
// pixels left out, bins per stop, and a flat patch (one level). Expected counts are worked out here from
// the construction, not by the code under test.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>

#include "compare/banding.h"
#include "compare/metrics.h"

namespace xs::compare {
namespace {

core::ImageRgba32f Grey(int w, int h, float v) {
  core::ImageRgba32f image;
  image.width = w;
  image.height = h;
  image.pixels.assign(static_cast<std::size_t>(w * h * 4), v);
  for (std::size_t i = 3; i < image.pixels.size(); i += 4) image.pixels[i] = 1.0f;
  return image;
}

void Set(core::ImageRgba32f& image, int x, int y, float v) {
  const std::size_t i = (static_cast<std::size_t>(y) * image.width + x) * 4;
  image.pixels[i] = image.pixels[i + 1] = image.pixels[i + 2] = v;
}

const BandingBin& Bin(const std::vector<BandingBin>& bins, int stop) {
  for (const BandingBin& b : bins)
    if (b.stop == stop) return b;
  static BandingBin none;
  ADD_FAILURE() << "no bin " << stop;
  return none;
}

// A horizontal ramp through stop -1 (0.5 ... 1, step 0.5/256 per pixel: 0.2-0.4 %, smooth), quantised to
// sixteenths: floor(16 v) / 16 takes the values 8/16 ... 15/16 on the inner pixels.
TEST(Banding, QuantisedRampHasItsKnownLevelCount) {
  constexpr int kW = 256, kH = 3;
  core::ImageRgba32f ref = Grey(kW, kH, 0.0f), test = Grey(kW, kH, 0.0f);
  std::set<float> expected_levels;
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      const float v = 0.5f + 0.5f * static_cast<float>(x) / kW;  // exact in binary32
      Set(ref, x, y, v);
      const float q = std::floor(v * 16.0f) / 16.0f;
      Set(test, x, y, q);
      if (y == 1 && x > 0 && x < kW - 1) expected_levels.insert(q);
    }
  }
  ASSERT_EQ(expected_levels.size(), 8u);  // 8/16 ... 15/16
  const std::vector<BandingBin> bins = SmoothLevelsPerStop(ref, test, 0.0f, -3, 0);
  ASSERT_EQ(bins.size(), 4u);
  const BandingBin& b = Bin(bins, -1);
  EXPECT_EQ(b.smooth_px, static_cast<uint64_t>(kW - 2));  // the middle row without its two border pixels
  EXPECT_EQ(b.reference_levels, static_cast<uint64_t>(kW - 2));
  EXPECT_EQ(b.levels, 8u);
  EXPECT_EQ(Bin(bins, -2).smooth_px, 0u);
  EXPECT_EQ(Bin(bins, 0).smooth_px, 0u);
  // Through ComputeMetrics (same bins as the error per stop).
  MetricParams params;
  params.scheme_max_exposed = {1e30f, 1e30f, 1e30f};
  params.min_stop = -3;
  params.max_stop = 0;
  const SchemeMetrics m = ComputeMetrics(ref, test, params);
  ASSERT_EQ(m.banding.size(), 4u);
  EXPECT_EQ(Bin(m.banding, -1).levels, 8u);
}

// Texture: a checkerboard of 0.4 and 0.6 differs by 50 % between neighbours, so nothing is smooth, however
// many levels the scheme keeps; beside it a smooth ramp still counts.
TEST(Banding, TextureDoesNotCountButTheSmoothPartDoes) {
  constexpr int kW = 64, kH = 5;
  core::ImageRgba32f ref = Grey(kW, kH, 0.0f);
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      const bool left = x < kW / 2;
      const float fx = static_cast<float>(x);
      Set(ref, x, y, left ? ((x + y) % 2 ? 0.6f : 0.4f) * (1.0f + 0.001f * fx) : 0.25f + 0.001f * fx);
    }
  }
  const std::vector<BandingBin> bins = SmoothLevelsPerStop(ref, ref, 0.0f, -3, 0);
  // Smooth: x in [kW/2 + 1, kW - 2] (x = kW/2 borders the checkerboard), y in [1, 3]; ramp values
  // 0.25 + 0.001 x lie in stop -2 ([0.25, 0.5)); the three rows repeat the same values.
  const BandingBin& b = Bin(bins, -2);
  EXPECT_EQ(b.smooth_px, static_cast<uint64_t>((kW - 2 - (kW / 2 + 1) + 1) * 3));
  EXPECT_EQ(b.levels, static_cast<uint64_t>(kW - 2 - (kW / 2 + 1) + 1));
  EXPECT_EQ(b.levels, b.reference_levels);
  EXPECT_EQ(Bin(bins, -1).smooth_px, 0u);  // the checkerboard's 0.4 and 0.6
}

TEST(Banding, FlatPatchIsOneLevelAndBadPixelsAreLeftOut) {
  core::ImageRgba32f ref = Grey(6, 6, 1.5f), test = Grey(6, 6, 1.5f);
  // 4 x 4 inner pixels, all smooth, one level.
  std::vector<BandingBin> bins = SmoothLevelsPerStop(ref, test, 0.0f, 0, 0);
  EXPECT_EQ(bins[0].smooth_px, 16u);
  EXPECT_EQ(bins[0].levels, 1u);
  EXPECT_EQ(bins[0].reference_levels, 1u);
  // A NaN in the test at (2, 2) removes it and its four neighbours; an exposure of -1 stop moves the bin.
  Set(test, 2, 2, std::numeric_limits<float>::quiet_NaN());
  bins = SmoothLevelsPerStop(ref, test, 0.0f, 0, 0);
  EXPECT_EQ(bins[0].smooth_px, 11u);
  bins = SmoothLevelsPerStop(ref, ref, -1.0f, -1, 0);
  EXPECT_EQ(bins[0].smooth_px, 16u);  // 1.5 x 2^-1 = 0.75: stop -1
  EXPECT_EQ(bins[1].smooth_px, 0u);
  // The 2 % gradient bound: a neighbour 2 % brighter is smooth, 2.1 % is not.
  core::ImageRgba32f step = Grey(3, 3, 1.0f);
  Set(step, 2, 1, 1.02f);
  EXPECT_TRUE(LocallySmooth(step, step, 1, 1, 1.0));
  Set(step, 2, 1, 1.021f);
  EXPECT_FALSE(LocallySmooth(step, step, 1, 1, 1.0));
  EXPECT_FALSE(LocallySmooth(step, step, 0, 1, 1.0));  // border
  // Below the exposed floor (2^-12) nothing is smooth.
  EXPECT_FALSE(LocallySmooth(Grey(3, 3, 1e-4f), Grey(3, 3, 1e-4f), 1, 1, 1.0));
}

}  // namespace
}  // namespace xs::compare
