// compare/metrics.h on synthetic images whose metrics are known in closed form: identical images, a uniform
// relative error, the black floor, the per-stop bins, clipping, banding levels of a quantised gradient,
// non-finite pixels, nearest-rank percentiles, the heat-map ramp, and 7e3's rounding bound through
// RoundTripRadiance.
#include "compare/metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "xenos_formats/hdr_scheme.h"

namespace xs::compare {
namespace {

constexpr std::array<float, 3> kHuge = {3.0e38f, 3.0e38f, 3.0e38f};
constexpr std::array<float, 3> kUnit = {1.0f, 1.0f, 1.0f};

core::ImageRgba32f Image(int width, int height) {
  core::ImageRgba32f image;
  image.width = width;
  image.height = height;
  image.pixels.assign(static_cast<std::size_t>(width * height) * 4u, 0.0f);
  for (std::size_t i = 3; i < image.pixels.size(); i += 4) image.pixels[i] = 1.0f;
  return image;
}

void Set(core::ImageRgba32f& image, int index, float r, float g, float b) {
  image.pixels[static_cast<std::size_t>(index) * 4u] = r;
  image.pixels[static_cast<std::size_t>(index) * 4u + 1u] = g;
  image.pixels[static_cast<std::size_t>(index) * 4u + 2u] = b;
}

void SetGrey(core::ImageRgba32f& image, int index, float v) { Set(image, index, v, v, v); }

MetricParams Params(float exposure_stops, std::array<float, 3> scheme_max = kHuge) {
  MetricParams p;
  p.exposure_stops = exposure_stops;
  p.scheme_max_exposed = scheme_max;
  return p;
}

TEST(CompareMetrics, IdenticalImagesHaveNoErrorAndEqualLevels) {
  core::ImageRgba32f ref = Image(64, 4);
  for (int i = 0; i < 256; ++i)
    Set(ref, i, static_cast<float>(i) / 64.0f, static_cast<float>(i) / 128.0f, 0.25f);
  const SchemeMetrics m = ComputeMetrics(ref, ref, Params(0.0f));
  EXPECT_EQ(m.pixels, 256u);
  EXPECT_EQ(m.mean_relative_error, 0.0);
  EXPECT_EQ(m.max_relative_error, 0.0);
  EXPECT_EQ(m.clipped_px, 0u);
  EXPECT_EQ(m.nonfinite_px, 0u);
  EXPECT_EQ(m.dark.levels, m.dark.reference_levels);
  EXPECT_EQ(m.bright.levels, m.bright.reference_levels);
  EXPECT_GT(m.dark.pixels, 0u);
}

TEST(CompareMetrics, UniformRelativeErrorIsMeanAndMax) {
  // r has few mantissa bits, so r (1 + 2^-8) is exact; the largest channel sets the normaliser.
  core::ImageRgba32f ref = Image(16, 16), test = Image(16, 16);
  for (int i = 0; i < 256; ++i) {
    const float v = static_cast<float>(i + 1) / 16.0f;
    Set(ref, i, v, v / 2.0f, v / 4.0f);
    Set(test, i, v * (1.0f + 1.0f / 256.0f), v / 2.0f, v / 4.0f);
  }
  const SchemeMetrics m = ComputeMetrics(ref, test, Params(-2.5f));
  EXPECT_DOUBLE_EQ(m.mean_relative_error, 1.0 / 256.0);
  EXPECT_DOUBLE_EQ(m.max_relative_error, 1.0 / 256.0);
  // An error on the smallest channel counts relative to the largest: 2^-8 x (v/4) / v = 2^-10.
  core::ImageRgba32f test_blue = ref;
  for (int i = 0; i < 256; ++i) {
    const float v = static_cast<float>(i + 1) / 16.0f;
    Set(test_blue, i, v, v / 2.0f, v / 4.0f * (1.0f + 1.0f / 256.0f));
  }
  EXPECT_DOUBLE_EQ(ComputeMetrics(ref, test_blue, Params(0.0f)).max_relative_error, 1.0 / 1024.0);
}

TEST(CompareMetrics, BlackReferenceDividesByTheFloor) {
  // Exposure 3 stops: the floor is 2^-12 exposed = 2^-15 in scene units; a test value of 2^-16 is e = 1/2.
  core::ImageRgba32f ref = Image(4, 4), test = Image(4, 4);
  for (int i = 0; i < 16; ++i) Set(test, i, 0.0f, std::ldexp(1.0f, -16), 0.0f);
  const SchemeMetrics m = ComputeMetrics(ref, test, Params(3.0f));
  EXPECT_DOUBLE_EQ(m.mean_relative_error, 0.5);
  EXPECT_DOUBLE_EQ(m.max_relative_error, 0.5);
  EXPECT_EQ(m.lit_px, 0u);
  EXPECT_EQ(m.below_range_px, 16u);
  EXPECT_EQ(m.dark.pixels, 0u);
  EXPECT_EQ(m.bright.pixels, 0u);
}

TEST(CompareMetrics, StopBinsCountExposedLuminance) {
  // Grey pixels at exposed 2^k for k = -14 .. 8 (Y of grey = the grey value exactly for powers of two), plus
  // one black pixel; exposure -4 stops, so the scene value is 2^(k+4). Pixel k's error is 2^-(k+14)
  // (representable: 1 + 2^-22 at k = 8).
  const float stops = -4.0f;
  core::ImageRgba32f ref = Image(24, 1), test = Image(24, 1);
  for (int k = -14; k <= 8; ++k) {
    const float scene = std::ldexp(1.0f, k + 4);
    SetGrey(ref, k + 14, scene);
    SetGrey(test, k + 14, scene * (1.0f + std::ldexp(1.0f, -(k + 14))));
  }
  const SchemeMetrics m = ComputeMetrics(ref, test, Params(stops));
  ASSERT_EQ(m.stops.size(), 19u);
  EXPECT_EQ(m.below_range_px, 3u);  // k = -14, -13 and black
  EXPECT_EQ(m.above_range_px, 2u);  // k = 7, 8
  for (const StopBin& bin : m.stops) {
    EXPECT_EQ(bin.pixels, 1u) << bin.stop;
    EXPECT_DOUBLE_EQ(bin.mean_relative_error, std::ldexp(1.0, -(bin.stop + 14))) << bin.stop;
    EXPECT_DOUBLE_EQ(bin.max_relative_error, std::ldexp(1.0, -(bin.stop + 14))) << bin.stop;
  }
  EXPECT_EQ(m.stops.front().stop, -12);
  EXPECT_EQ(m.stops.back().stop, 6);
  EXPECT_EQ(m.lit_px, 20u);  // k >= -11 (2^-12 itself is not above the floor)
}

TEST(CompareMetrics, ClippingAgainstTheSchemeMaximum) {
  // Scheme holds exposed [0, 1]; the test saturates. Exposure +1 stop: scene 0.25, 0.5, 0.75, 1.5 (blue
  // only).
  core::ImageRgba32f ref = Image(4, 1), test = Image(4, 1);
  SetGrey(ref, 0, 0.25f);
  SetGrey(ref, 1, 0.5f);
  SetGrey(ref, 2, 0.75f);
  Set(ref, 3, 0.125f, 0.125f, 1.5f);
  SetGrey(test, 0, 0.25f);
  SetGrey(test, 1, 0.5f);
  SetGrey(test, 2, 0.5f);
  Set(test, 3, 0.125f, 0.125f, 0.5f);
  const SchemeMetrics m = ComputeMetrics(ref, test, Params(1.0f, kUnit));
  EXPECT_EQ(m.clipped_px, 2u);  // 0.5 exposed 1.0 is held exactly; 1.5 and 3.0 are not
  EXPECT_DOUBLE_EQ(m.clipped_fraction, 0.5);
  EXPECT_DOUBLE_EQ(m.max_relative_error, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(m.mean_relative_error, (0.25 / 0.75 + 2.0 / 3.0) / 4.0);
  EXPECT_DOUBLE_EQ(m.mean_relative_error_unclipped, 0.0);
  EXPECT_TRUE(PixelClipped({0.0f, 0.0f, 1.0000001f}, kUnit));
  EXPECT_FALSE(PixelClipped({1.0f, 1.0f, 1.0f}, kUnit));
}

TEST(CompareMetrics, BandingLevelsOfAQuantisedGradient) {
  // Grey ramp r_i = (i + 1) / 1000, i = 0 .. 999, exposure 0, all lit. Dark band [P1, P10] = [0.010, 0.100]:
  // 91 pixels, 91 reference levels; quantised down to multiples of 1/64 they take floor(0.64) = 0 ..
  // floor(6.4) = 6: 7 levels. Bright band [P90, P99] = [0.900, 0.990]: 91 pixels, floor(57.6) = 57 ..
  // floor(63.36) = 63: 7 levels.
  core::ImageRgba32f ref = Image(1000, 1), test = Image(1000, 1);
  for (int i = 0; i < 1000; ++i) {
    const float v = static_cast<float>(i + 1) / 1000.0f;
    SetGrey(ref, i, v);
    SetGrey(test, i, std::floor(v * 64.0f) / 64.0f);
  }
  const SchemeMetrics m = ComputeMetrics(ref, test, Params(0.0f, kUnit));
  EXPECT_EQ(m.lit_px, 1000u);
  EXPECT_EQ(m.dark.pixels, 91u);
  EXPECT_EQ(m.dark.reference_levels, 91u);
  EXPECT_EQ(m.dark.levels, 7u);
  EXPECT_DOUBLE_EQ(m.dark.low_luminance, static_cast<double>(10.0f / 1000.0f));
  EXPECT_DOUBLE_EQ(m.dark.high_luminance, static_cast<double>(100.0f / 1000.0f));
  EXPECT_EQ(m.bright.pixels, 91u);
  EXPECT_EQ(m.bright.reference_levels, 91u);
  EXPECT_EQ(m.bright.levels, 7u);

  // Clipped pixels leave the bright set: 1000 more pixels at 2.0 (> S = 1) change the dark percentiles of the
  // 2000 lit pixels but not the bright band of the 1000 unclipped ones.
  core::ImageRgba32f ref2 = Image(2000, 1), test2 = Image(2000, 1);
  for (int i = 0; i < 2000; ++i) {
    SetGrey(ref2, i, i < 1000 ? ref.pixels[static_cast<std::size_t>(i) * 4u] : 2.0f);
    SetGrey(test2, i, i < 1000 ? test.pixels[static_cast<std::size_t>(i) * 4u] : 1.0f);
  }
  const SchemeMetrics m2 = ComputeMetrics(ref2, test2, Params(0.0f, kUnit));
  EXPECT_EQ(m2.clipped_px, 1000u);
  EXPECT_EQ(m2.bright.pixels, 91u);
  EXPECT_EQ(m2.bright.levels, 7u);
  EXPECT_EQ(m2.dark.pixels, 181u);  // [P1, P10] of 2000 = [0.020, 0.200]: i = 19 .. 199
}

TEST(CompareMetrics, NegativeZeroIsOneLevel) {
  core::ImageRgba32f ref = Image(1000, 1), test = Image(1000, 1);
  for (int i = 0; i < 1000; ++i) {
    SetGrey(ref, i, static_cast<float>(i + 1) / 1000.0f);
    SetGrey(test, i, i % 2 == 0 ? 0.0f : -0.0f);
  }
  EXPECT_EQ(ComputeMetrics(ref, test, Params(0.0f)).dark.levels, 1u);
}

TEST(CompareMetrics, NonFinitePixelsAreCountedAndLeftOut) {
  core::ImageRgba32f ref = Image(4, 1), test = Image(4, 1);
  for (int i = 0; i < 4; ++i) SetGrey(ref, i, 1.0f);
  SetGrey(test, 0, 1.0f);
  SetGrey(test, 1, 1.5f);
  Set(test, 2, std::numeric_limits<float>::quiet_NaN(), 1.0f, 1.0f);
  Set(test, 3, 1.0f, std::numeric_limits<float>::infinity(), 1.0f);
  const SchemeMetrics m = ComputeMetrics(ref, test, Params(0.0f));
  EXPECT_EQ(m.pixels, 4u);
  EXPECT_EQ(m.nonfinite_px, 2u);
  EXPECT_DOUBLE_EQ(m.mean_relative_error, 0.25);
  EXPECT_DOUBLE_EQ(m.max_relative_error, 0.5);
  EXPECT_EQ(m.lit_px, 2u);
  const core::ImageRgba8 heat = ErrorHeatMap(ref, test, Params(0.0f));
  EXPECT_EQ(heat.pixels[2 * 4 + 0], 255);
  EXPECT_EQ(heat.pixels[2 * 4 + 1], 0);
  EXPECT_EQ(heat.pixels[2 * 4 + 2], 255);
}

TEST(CompareMetrics, NearestRankPercentile) {
  const std::vector<double> v = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  EXPECT_EQ(NearestRankPercentile(v, 1.0), 1.0);
  EXPECT_EQ(NearestRankPercentile(v, 10.0), 1.0);
  EXPECT_EQ(NearestRankPercentile(v, 11.0), 2.0);
  EXPECT_EQ(NearestRankPercentile(v, 50.0), 5.0);
  EXPECT_EQ(NearestRankPercentile(v, 99.0), 10.0);
  EXPECT_EQ(NearestRankPercentile(v, 100.0), 10.0);
  EXPECT_EQ(NearestRankPercentile({7.0}, 1.0), 7.0);
}

TEST(CompareMetrics, HeatMapRamp) {
  using C = std::array<uint8_t, 3>;
  EXPECT_EQ(HeatMapColor(0.0), (C{0, 0, 0}));
  EXPECT_EQ(HeatMapColor(std::ldexp(1.0, -20)), (C{0, 0, 0}));
  EXPECT_EQ(HeatMapColor(std::ldexp(1.0, -12)), (C{0, 0, 0}));
  EXPECT_EQ(HeatMapColor(std::ldexp(1.0, -11)), (C{0, 0, 128}));
  EXPECT_EQ(HeatMapColor(std::ldexp(1.0, -10)), (C{0, 0, 255}));
  EXPECT_EQ(HeatMapColor(std::ldexp(1.0, -8)), (C{0, 255, 255}));
  EXPECT_EQ(HeatMapColor(std::ldexp(1.0, -6)), (C{0, 255, 0}));
  EXPECT_EQ(HeatMapColor(std::ldexp(1.0, -4)), (C{255, 255, 0}));
  EXPECT_EQ(HeatMapColor(std::ldexp(1.0, -2)), (C{255, 0, 0}));
  EXPECT_EQ(HeatMapColor(1.0), (C{255, 255, 255}));
  EXPECT_EQ(HeatMapColor(1.0e9), (C{255, 255, 255}));
  // Clipped pixels are magenta whatever their error; opaque everywhere.
  core::ImageRgba32f ref = Image(2, 1), test = Image(2, 1);
  SetGrey(ref, 0, 0.5f);
  SetGrey(test, 0, 0.5f * (1.0f + 1.0f / 256.0f));
  SetGrey(ref, 1, 4.0f);
  SetGrey(test, 1, 1.0f);
  const core::ImageRgba8 heat = ErrorHeatMap(ref, test, Params(0.0f, kUnit));
  ASSERT_EQ(heat.pixels.size(), 8u);
  EXPECT_EQ((std::array<uint8_t, 4>{heat.pixels[0], heat.pixels[1], heat.pixels[2], heat.pixels[3]}),
            (std::array<uint8_t, 4>{0, 255, 255, 255}));
  EXPECT_EQ((std::array<uint8_t, 4>{heat.pixels[4], heat.pixels[5], heat.pixels[6], heat.pixels[7]}),
            (std::array<uint8_t, 4>{255, 0, 255, 255}));
}

TEST(CompareMetrics, SevenEThreeStaysUnderItsRoundingBound) {
  // 7e3 has 7 mantissa bits: in its normal range [0.25, 31.875] the rounded relative error per channel is
  // at most 2^-8 of the channel, so e <= 2^-8. The scheme maximum is RoundTripRadiance of a huge value.
  const formats::HdrScheme scheme = *formats::ParseHdrScheme("7e3");
  const formats::Float3 max = formats::RoundTripRadiance(scheme, {1.0e30f, 1.0e30f, 1.0e30f});
  EXPECT_EQ(max[0], 31.875f);
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> dist(0.25f, 31.0f);
  core::ImageRgba32f ref = Image(100, 100), test = Image(100, 100);
  for (int i = 0; i < 10000; ++i) {
    const formats::Float3 r = {dist(rng), dist(rng), dist(rng)};
    const formats::Float3 t = formats::RoundTripRadiance(scheme, r);
    Set(ref, i, r[0], r[1], r[2]);
    Set(test, i, t[0], t[1], t[2]);
  }
  const SchemeMetrics m = ComputeMetrics(ref, test, Params(0.0f, max));
  EXPECT_LE(m.max_relative_error, 1.0 / 256.0);
  EXPECT_GT(m.max_relative_error, 1.0 / 1024.0);
  EXPECT_EQ(m.clipped_px, 0u);
}

TEST(CompareMetricsDeathTest, SizeMismatchAborts) {
  EXPECT_DEATH(ComputeMetrics(Image(2, 2), Image(2, 3), Params(0.0f)), "different sizes");
}

}  // namespace
}  // namespace xs::compare
