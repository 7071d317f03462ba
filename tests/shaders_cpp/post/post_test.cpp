// Post-processing: tone curve and composite colour chain (tone_curve.h), bloom curve (bloom.h), exposure
// meter, control and hdr_retrieve (exposure.h): docs/evidence/halo3.md §9 rows 8, 9, 23 and the constraints
// behind them.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <vector>

#include <gtest/gtest.h>

#include "shaders_cpp/post/bloom.h"
#include "shaders_cpp/post/exposure.h"
#include "shaders_cpp/post/tone_curve.h"
#include "xenos_formats/pwl_gamma.h"

namespace xs::shaders {
namespace {

void ExpectTable(double actual, double printed, int decimals) {
  const double tolerance = 0.5 * std::pow(10.0, -decimals) + 1e-6 * std::fabs(printed);
  EXPECT_NEAR(actual, printed, tolerance);
}

// docs/evidence/halo3.md §9 row 8.
TEST(ToneCurveTest, ShippedDefaultsMatchRow8) {
  const ToneCurve& curve = kHaloToneCurve;
  ExpectTable(ApplyToneCurve(0.25f), 0.2486936, 7);
  ExpectTable(ApplyToneCurve(0.5f), 0.4833247, 7);
  ExpectTable(ApplyToneCurve(1.0f), 0.8541494, 7);
  ExpectTable(ApplyToneCurve(curve.white_point), 1.0, 7);
  ExpectTable(ApplyToneCurve(2.0f), 1.0, 7);
  EXPECT_EQ(ApplyToneCurve(2.0f), ApplyToneCurve(curve.white_point));
  EXPECT_EQ(ApplyToneCurve(1e30f), ApplyToneCurve(curve.white_point));
  std::printf("row 8: f = %.7f %.7f %.7f %.7f %.7f\n", ApplyToneCurve(0.25f), ApplyToneCurve(0.5f),
              ApplyToneCurve(1.0f), ApplyToneCurve(curve.white_point), ApplyToneCurve(2.0f));
  const glm::vec3 rgb = ApplyToneCurve(glm::vec3(0.25f, 1.0f, 3.0f));
  EXPECT_EQ(rgb.x, ApplyToneCurve(0.25f));
  EXPECT_EQ(rgb.y, ApplyToneCurve(1.0f));
  EXPECT_EQ(rgb.z, ApplyToneCurve(3.0f));
}

// f(W) = 1 and f'(W) = 0 (central difference of the unclamped polynomial), monotonic on [0, W].
TEST(ToneCurveTest, WhitePointConstraintsAndMonotonic) {
  const ToneCurve curve = kHaloToneCurve;
  ToneCurve unclamped = curve;
  unclamped.white_point = 1e30f;
  const float w = curve.white_point;
  const float h = 1e-2f;
  const double slope =
      (static_cast<double>(ApplyToneCurve(w + h, unclamped)) - ApplyToneCurve(w - h, unclamped)) / (2.0 * h);
  std::printf("tone curve: f(W) = %.8f, f'(W) by central difference = %.3g\n", ApplyToneCurve(w), slope);
  EXPECT_NEAR(ApplyToneCurve(w), 1.0f, 2e-7f);
  EXPECT_NEAR(slope, 0.0, 1e-4);
  // The one-sided difference of the clamped curve from below: f'(W-) ~ -f''(W) h / 2 -> 0.
  const double left = (static_cast<double>(ApplyToneCurve(w)) - ApplyToneCurve(w - 1e-3f)) / 1e-3;
  EXPECT_NEAR(left, 0.0, 1e-3);

  float previous = ApplyToneCurve(0.0f);
  EXPECT_EQ(previous, 0.0f);
  const int steps = 100000;
  for (int i = 1; i <= steps; ++i) {
    const float x = w * static_cast<float>(i) / steps;
    const float y = ApplyToneCurve(x);
    ASSERT_GE(y, previous - 1.2e-7f) << "x = " << x;  // one ulp of rounding where the slope vanishes
    const double derivative = static_cast<double>(curve.linear) + 2.0 * curve.quadratic * x +
                              3.0 * static_cast<double>(curve.cubic) * x * x;
    ASSERT_GE(derivative, -1e-6) << "x = " << x;
    previous = y;
  }
}

TEST(ToneCurveTest, DerivationReproducesShippedConstants) {
  const ToneCurve without_q = ToneCurveWithoutQuadratic(-0.15);
  EXPECT_FLOAT_EQ(without_q.white_point, kHaloToneCurve.white_point);
  EXPECT_FLOAT_EQ(without_q.linear, kHaloToneCurve.linear);
  EXPECT_EQ(without_q.quadratic, 0.0f);
  const ToneCurve solved = ToneCurveFromWhitePoint(1.4938015821857216, -0.15);
  EXPECT_FLOAT_EQ(solved.linear, kHaloToneCurve.linear);
  EXPECT_NEAR(solved.quadratic, 0.0f, 1e-7f);
  // Any other white point: the solved curve still reaches 1 with zero slope.
  for (double white : {1.2, 2.0, 3.0}) {
    const ToneCurve other = ToneCurveFromWhitePoint(white, -0.1);
    const double a = other.linear, q = other.quadratic, b = other.cubic;
    EXPECT_NEAR(a * white + q * white * white + b * white * white * white, 1.0, 1e-6) << white;
    EXPECT_NEAR(a + 2.0 * q * white + 3.0 * b * white * white, 0.0, 1e-6) << white;
  }
}

TEST(CompositeColorTest, MatrixContrastAndTransfer) {
  const glm::vec3 colour(0.2f, 0.5f, 0.9f);
  EXPECT_EQ(ApplyColorMatrix(colour, glm::mat4x3(1.0f)), colour);
  const glm::mat4x3 identity = HueSaturationMatrix(0.0f, 1.0f, kNtscIntensityWeights);
  const glm::vec3 same = ApplyColorMatrix(colour, identity);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(same[c], colour[c], 1e-6f);
  // Grey stays grey under any hue rotation and saturation; saturation 0 gives the luma grey.
  const glm::vec3 grey(0.4f);
  const glm::vec3 turned = ApplyColorMatrix(grey, HueSaturationMatrix(1.3f, 0.6f, kNtscIntensityWeights));
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(turned[c], 0.4f, 1e-6f);
  const glm::vec3 desaturated =
      ApplyColorMatrix(colour, HueSaturationMatrix(0.0f, 0.0f, kNtscIntensityWeights));
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(desaturated[c], ColorIntensity(colour), 1e-6f);
  // A hue rotation by 2 pi / 3 cycles the channels.
  const glm::vec3 cycled =
      ApplyColorMatrix(colour, HueSaturationMatrix(2.0943951f, 1.0f, kNtscIntensityWeights));
  EXPECT_NEAR(cycled.y, colour.x, 1e-5f);
  EXPECT_NEAR(cycled.z, colour.y, 1e-5f);
  EXPECT_NEAR(cycled.x, colour.z, 1e-5f);

  EXPECT_EQ(ApplyContrast(colour, 1.0f), colour);
  const glm::vec3 contrasted = ApplyContrast(colour, 1.5f);
  const float mean = (colour.x + colour.y + colour.z) / 3.0f;
  EXPECT_NEAR((contrasted.x + contrasted.y + contrasted.z) / 3.0f, std::pow(mean, 1.5f), 1e-6f);
  EXPECT_NEAR(contrasted.y / contrasted.x, colour.y / colour.x, 1e-6f);
  EXPECT_EQ(ApplyContrast(glm::vec3(0.0f), 1.5f), glm::vec3(0.0f));

  CompositeColorParams params;
  EXPECT_EQ(ApplyCompositeColor(colour, params), ApplyToneCurve(colour));
  EXPECT_NEAR(CompositeLumaAlpha(glm::vec3(1.0f)), 1.0f, 1e-6f);
  EXPECT_EQ(CompositeLumaAlpha(glm::vec3(-1.0f)), 0.0f);

  for (float linear : {0.0f, 0.001f, 0.18f, 0.5f, 0.99f, 1.0f, 2.0f}) {
    EXPECT_EQ(EncodeDisplayCode(linear, DisplayTransfer::kPwlGamma),
              formats::EncodeLinearToPwlGammaF32(linear));
  }
  EXPECT_EQ(EncodeDisplayCode(0.0f, DisplayTransfer::kSrgb), 0u);
  EXPECT_EQ(EncodeDisplayCode(1.0f, DisplayTransfer::kSrgb), 255u);
  EXPECT_EQ(EncodeDisplayCode(5.0f, DisplayTransfer::kSrgb), 255u);
  EXPECT_EQ(EncodeDisplayCode(std::nanf(""), DisplayTransfer::kSrgb), 0u);
  EXPECT_EQ(EncodeDisplayCode(0.5f, DisplayTransfer::kSrgb), 188u);   // 0.735357 * 255 = 187.5
  EXPECT_EQ(EncodeDisplayCode(0.18f, DisplayTransfer::kSrgb), 118u);  // 0.461356 * 255 = 117.6
  EXPECT_NEAR(EncodeSrgb(0.002f), 0.02584f, 1e-6f);                   // linear segment
}

// docs/evidence/halo3.md §9 row 9.
TEST(BloomTest, CurveMatchesRow9) {
  EXPECT_FLOAT_EQ(BloomIntensity(2.0f, 1.0f, 0.1f), 1.0f);
  EXPECT_FLOAT_EQ(BloomScale(2.0f, 1.0f, 0.1f), 0.5f);
  EXPECT_FLOAT_EQ(BloomIntensity(0.5f, 1.0f, 0.1f), 0.05f);
  EXPECT_FLOAT_EQ(BloomScale(0.5f, 1.0f, 0.1f), 0.1f);
  EXPECT_EQ(BloomScale(0.0f, 1.0f, 0.1f), 0.0f);
  EXPECT_EQ(BloomScale(-1.0f, 1.0f, 0.1f), 0.0f);
  EXPECT_EQ(BloomScale(std::nanf(""), 1.0f, 0.1f), 0.0f);
  // On a colour: the scale multiplies C, so the bloomed colour's intensity is max(k I, I - T).
  const glm::vec3 hdr(4.0f, 2.0f, 1.0f);
  const float intensity = ColorIntensity(hdr);
  const glm::vec3 bloom = ApplyBloomCurve(hdr);
  EXPECT_NEAR(ColorIntensity(bloom), intensity - 1.0f, 1e-6f);
  EXPECT_NEAR(bloom.x / bloom.z, 4.0f, 1e-6f);
  // Max-channel intensity.
  BloomCurve max_curve;
  max_curve.intensity.measure = IntensityMeasure::kMaxChannel;
  EXPECT_EQ(ColorIntensity(hdr, max_curve.intensity), 4.0f);
  EXPECT_FLOAT_EQ(ApplyBloomCurve(hdr, max_curve).x, 3.0f);
  EXPECT_FLOAT_EQ(ColorIntensity(glm::vec3(1.0f)), 1.0f);
}

TEST(BloomTest, ContinuousAtKnee) {
  for (float k : {0.0f, 0.1f, 0.25f, 0.5f}) {
    for (float t : {0.5f, 1.0f, 4.0f}) {
      const float knee = BloomKneeIntensity(t, k);
      EXPECT_NEAR(k * knee, knee - t, 1e-6f * knee);
      for (float delta : {1e-2f, 1e-3f, 1e-4f}) {
        const float below = BloomIntensity(knee - delta, t, k);
        const float above = BloomIntensity(knee + delta, t, k);
        // Both branches have slope <= 1, so a jump would show as a difference above 2 delta.
        EXPECT_LE(std::fabs(above - below), 2.0f * delta + 4e-7f * knee) << "k = " << k << ", T = " << t;
        EXPECT_GE(above, below);
      }
    }
  }
}

TEST(BloomTest, Combine) {
  const glm::vec3 combined(1.0f, 2.0f, 3.0f);
  const glm::vec4 bloom(0.1f, 0.2f, 0.3f, 0.5f);
  EXPECT_EQ(CombineBloom(combined, bloom), glm::vec3(0.6f, 1.2f, 1.8f));
  EXPECT_EQ(CombineBloom(combined, bloom, BloomCombine::kPc), glm::vec3(1.1f, 2.2f, 3.3f));
}

TEST(ExposureTest, ConstantImageMetersLog2OfItsIntensity) {
  const int width = 37, height = 23;
  for (float level : {0.01f, 0.18f, 1.0f, 10.0f, 1000.0f}) {
    const std::vector<glm::vec3> image(static_cast<size_t>(width) * height, glm::vec3(level));
    for (bool centre : {true, false}) {
      for (float mix : {0.0f, 0.5f, 1.0f}) {
        ExposureMeterParams params;
        params.centre_weighted = centre;
        params.log_mean_mix = mix;
        const MeterResult result = MeterImageStops(image, width, height, params);
        // log2(I + 1e-5) - log2(I) <= 1e-5 / (I ln 2).
        const double epsilon_bias = 1e-5 / (level * std::log(2.0));
        EXPECT_NEAR(result.stops, std::log2(level), epsilon_bias + 2e-6) << level;
        EXPECT_NEAR(result.stops, std::log2(level + 1e-5), 2e-6) << level;
        EXPECT_NEAR(result.log_average_stops, result.log_of_mean_stops, 2e-6) << level;
      }
    }
  }
}

TEST(ExposureTest, LogAverageAndLogOfMean) {
  // Half the weight at I = 1, half at I = 4: A = (0 + 2)/2, B = log2(2.5).
  const MeterSample samples[] = {{1.0f, 1.0f}, {4.0f, 1.0f}, {1.0f, 2.0f}, {4.0f, 2.0f}};
  const MeterResult result = MeterStops(samples, 0.25f);
  EXPECT_NEAR(result.log_average_stops, 1.0, 1e-5);
  EXPECT_NEAR(result.log_of_mean_stops, std::log2(2.5), 1e-5);
  EXPECT_NEAR(result.stops, 0.25 * std::log2(2.5) + 0.75 * 1.0, 1e-5);
  // The log-average is at most the log of the mean (Jensen).
  EXPECT_LE(result.log_average_stops, result.log_of_mean_stops);
  // Black, and no weight at all.
  const MeterSample black[] = {{0.0f, 1.0f}};
  EXPECT_NEAR(MeterStops(black, 0.5f).stops, std::log2(1e-5), 1e-5);
  EXPECT_NEAR(MeterStops({}, 0.5f).stops, std::log2(1e-5), 1e-5);
  const MeterSample weightless[] = {{5.0f, 0.0f}, {-3.0f, 1.0f}};
  EXPECT_NEAR(MeterStops(weightless, 0.5f).stops, std::log2(1e-5), 1e-5);
}

TEST(ExposureTest, CentreWeightingMask) {
  EXPECT_FLOAT_EQ(CentreWeight(0.5f, 0.5f), 1.0f);
  EXPECT_NEAR(CentreWeight(0.0f, 0.5f), 0.1f + 0.9f * std::exp(-2.0f), 1e-6f);
  EXPECT_NEAR(CentreWeight(1.0f, 1.0f), 0.1f + 0.9f * std::exp(-4.0f), 1e-6f);
  EXPECT_FLOAT_EQ(CentreWeight(0.2f, 0.7f), CentreWeight(0.8f, 0.3f));
  // A bright centre on a dark surround meters brighter with the mask than without.
  const int size = 32;
  std::vector<glm::vec3> image(size * size, glm::vec3(0.05f));
  for (int y = 12; y < 20; ++y)
    for (int x = 12; x < 20; ++x) image[y * size + x] = glm::vec3(2.0f);
  ExposureMeterParams flat;
  flat.centre_weighted = false;
  EXPECT_GT(MeterImageStops(image, size, size).stops, MeterImageStops(image, size, size, flat).stops + 0.5f);
}

TEST(ExposureTest, TargetClampAndAdaptation) {
  AutoExposureParams params;
  params.brightness_target_stops = -2.0f;
  params.min_stops = -3.0f;
  params.max_stops = 4.0f;
  EXPECT_EQ(TargetExposureStops(1.0f, params), -3.0f);
  EXPECT_EQ(TargetExposureStops(0.0f, params), -2.0f);
  EXPECT_EQ(TargetExposureStops(-10.0f, params), 4.0f);
  EXPECT_FLOAT_EQ(ExposureScale(3.0f), 8.0f);
  EXPECT_FLOAT_EQ(ExposureScale(-1.0f), 0.5f);

  // After one time constant the gap shrinks by e; two half steps equal one step; it converges.
  const float tau = 0.75f;
  EXPECT_NEAR(AdaptExposureStops(0.0f, 1.0f, tau, tau), 1.0 - std::exp(-1.0), 1e-6);
  const float half = AdaptExposureStops(AdaptExposureStops(-2.0f, 3.0f, 0.05f, tau), 3.0f, 0.05f, tau);
  EXPECT_NEAR(half, AdaptExposureStops(-2.0f, 3.0f, 0.1f, tau), 1e-6f);
  float e = -2.0f;
  for (int frame = 0; frame < 600; ++frame) e = AdaptExposureStops(e, 3.0f, 1.0f / 60.0f, tau);
  EXPECT_NEAR(e, 3.0f, 1e-4f);
  EXPECT_EQ(AdaptExposureStops(1.0f, 2.0f, 0.0f, tau), 1.0f);
  EXPECT_EQ(AdaptExposureStops(1.0f, 2.0f, 0.1f, 0.0f), 2.0f);
}

// docs/evidence/halo3.md §9 row 23 and the round trip.
TEST(ExposureTest, HdrRetrieveEncoding) {
  ExpectTable(HdrRetrievePixelThreshold(0.0f), 21845.33, 2);
  ExpectTable(HdrRetrievePixelThreshold(1.0f) - HdrRetrievePixelThreshold(0.0f), 2730.67, 2);
  std::printf("row 23: N(0) = %.3f, per stop %.3f, count(0) = %u\n", HdrRetrievePixelThreshold(0.0f),
              HdrRetrievePixelThreshold(1.0f) - HdrRetrievePixelThreshold(0.0f), HdrRetrievePixelCount(0.0f));
  EXPECT_EQ(HdrRetrievePixelCount(-8.0f), 0u);
  EXPECT_EQ(HdrRetrievePixelCount(-20.0f), 0u);
  EXPECT_EQ(HdrRetrievePixelCount(16.0f), kHdrRetrievePixels);
  EXPECT_EQ(HdrRetrievePixelCount(100.0f), kHdrRetrievePixels);
  EXPECT_EQ(HdrRetrievePixelCount(std::nanf("")), 0u);
  EXPECT_EQ(HdrRetrieveStopsFromPixelCount(0u), -8.0f);
  EXPECT_EQ(HdrRetrieveStopsFromPixelCount(kHdrRetrievePixels), 16.0f);

  const float pixel_stops = kHdrRetrieveSpanStops / static_cast<float>(kHdrRetrievePixels);
  double worst = 0.0;
  for (int i = 0; i <= 240000; ++i) {
    const float v = -8.0f + 24.0f * static_cast<float>(i) / 240000.0f;
    const float decoded = HdrRetrieveStopsFromPixelCount(HdrRetrievePixelCount(v));
    worst = std::max(worst, static_cast<double>(decoded) - v);
    ASSERT_GE(decoded, v - 4e-6f) << v;
    ASSERT_LE(decoded, v + pixel_stops + 4e-6f) << v;
  }
  std::printf("hdr_retrieve: worst decode - v = %.3g stops (one pixel = %.3g)\n", worst, pixel_stops);
  int count_mismatches = 0;
  for (uint32_t count = 0; count <= kHdrRetrievePixels; ++count) {
    if (HdrRetrievePixelCount(HdrRetrieveStopsFromPixelCount(count)) != count) ++count_mismatches;
  }
  EXPECT_EQ(count_mismatches, 0);
}

}  // namespace
}  // namespace xs::shaders
