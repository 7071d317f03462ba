// The exposure-range model against the two numbers Tchou's notes state and against closed forms.
#include "xenos_formats/exposure_range.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

namespace xs::formats {
namespace {

// The one-stop log window multiplies a constant-step ladder's step/v by (sqrt2 - 1/sqrt2)/ln 2 (derived by
// integrating 1/v over the window), and a float binade's mean relative step is 2^-m / (2 ln 2).
const double kFixedWindowFactor = (std::sqrt(2.0) - 1.0 / std::sqrt(2.0)) / std::log(2.0);

TEST(ExposureRange, SevenEThreeGivesAboutThreeStops) {
  const ExposureRange r = ComputeExposureRange(ValueLadder::ForScheme({HdrSchemeKind::k7e3, {}}));
  EXPECT_NEAR(r.usable_stops, 3.0, 0.15);  // Tchou: "only gives you about 3 stops"
  EXPECT_DOUBLE_EQ(r.max_value, 31.875);
}

TEST(ExposureRange, SixEFourGivesAboutTenStops) {
  // Tchou: 6e4 "gives you a full 10 stops of exposure range" (4 exponent bits, 6 mantissa bits).
  const ExposureRange r = ComputeExposureRange(ValueLadder::ForMiniFloat(4, 6, 7));
  EXPECT_NEAR(r.usable_stops, 10.0, 0.15);
  // The 6e4 binade mean step (2^-6 / (2 ln 2) = 1.13 %) is under 1.5 %, its peak (1.56 %) is not.
  EXPECT_LT(std::ldexp(1.0, -6) / (2.0 * std::log(2.0)), 0.015);
}

TEST(ExposureRange, BiasDoesNotChangeAMinifloatsStopCount) {
  const double a = ComputeExposureRange(ValueLadder::ForMiniFloat(4, 6, 7)).usable_stops;
  const double b = ComputeExposureRange(ValueLadder::ForMiniFloat(4, 6, 15)).usable_stops;
  EXPECT_NEAR(a, b, 1.0 / 64);
}

TEST(ExposureRange, UnormWithoutHeadroomMatchesTheClosedForm) {
  ExposureCriterion criterion;
  criterion.headroom_stops = 0.0;
  for (const auto& [format, bits] :
       {std::pair{ColorFormat::k_8_8_8_8, 8}, std::pair{ColorFormat::k_2_10_10_10, 10}}) {
    const double step = 1.0 / ((1 << bits) - 1);
    // usable where step * factor / v <= threshold, from v = 1 down
    const double expected = std::log2(criterion.banding_threshold / (step * kFixedWindowFactor));
    const double got = ComputeExposureRange(ValueLadder::ForFormat(format), criterion).usable_stops;
    EXPECT_NEAR(got, expected, 0.05) << bits;
  }
}

TEST(ExposureRange, UnormWithFiveStopsOfHeadroomHasNone) {
  EXPECT_EQ(ComputeExposureRange(ValueLadder::ForScheme({HdrSchemeKind::k8bit, {}})).usable_stops, 0.0);
  EXPECT_EQ(ComputeExposureRange(ValueLadder::ForScheme({HdrSchemeKind::k10bit, {}})).usable_stops, 0.0);
}

TEST(ExposureRange, Fp16CountsNormalBinadesBelowWhitePlusUsableDenormals) {
  // IEEE range: max 65504 -> white = 65504/32 ~ 2^11; normal binades from 2^-14: ~25 stops; denormals have a
  // constant step 2^-24, usable down to v = 2^-24 * factor / threshold.
  const double white = 65504.0 / 32.0;
  const double denormal_floor = std::ldexp(1.0, -24) * kFixedWindowFactor / 0.015;
  const double expected = std::log2(white / denormal_floor);
  const double got = ComputeExposureRange(ValueLadder::ForScheme({HdrSchemeKind::k16f, {}})).usable_stops;
  EXPECT_NEAR(got, expected, 0.1);
  XenosUnknowns extended;
  extended.fp16_range = Fp16Range::kExtended131008;
  const double got_extended =
      ComputeExposureRange(ValueLadder::ForScheme({HdrSchemeKind::k16f, {}}, extended)).usable_stops;
  EXPECT_NEAR(got_extended - got, 1.0, 0.05);  // one more binade of range
}

TEST(ExposureRange, SignedFixed16IsAboutOneStopShortOfUnsigned) {
  const double xenos = ComputeExposureRange(ValueLadder::ForScheme({HdrSchemeKind::k16bit, {}})).usable_stops;
  const double unsigned16 = ComputeExposureRange(ValueLadder::ForUnsignedFixed(16, 32.0)).usable_stops;
  EXPECT_NEAR(unsigned16, 5.0, 0.1);  // the talk's "16-bit lin.: 5 stops"
  EXPECT_NEAR(unsigned16 - xenos, 1.0, 0.05);
}

TEST(ExposureRange, MoreThresholdNeverMeansFewerStops) {
  double previous = -1.0;
  for (double threshold : {0.005, 0.01, 0.015, 0.02, 0.05}) {
    ExposureCriterion criterion;
    criterion.banding_threshold = threshold;
    const double stops =
        ComputeExposureRange(ValueLadder::ForScheme({HdrSchemeKind::k7e3, {}}), criterion).usable_stops;
    EXPECT_GE(stops, previous);
    previous = stops;
  }
}

TEST(ValueLadder, DualStepsAreRt0BelowOneAndRt1TimesMAbove) {
  HdrScheme dual{HdrSchemeKind::kDual, {}};
  const ValueLadder ladder = ValueLadder::ForScheme(dual);
  EXPECT_NEAR(ladder.StepAt(0.5), 1.0 / 255.0, 1e-7);  // levels are binary32 decodes
  EXPECT_NEAR(ladder.StepAt(10.0), 128.0 / 255.0, 1e-6);
  EXPECT_DOUBLE_EQ(ladder.MaxValue(), 128.0);
  dual.dual.rt1_format = ColorFormat::k_2_10_10_10;
  EXPECT_NEAR(ValueLadder::ForScheme(dual).StepAt(10.0), 128.0 / 1023.0, 1e-6);
}

TEST(ValueLadder, Float32LadderIsAnalytic) {
  const ValueLadder ladder = ValueLadder::ForScheme({HdrSchemeKind::kFp32, {}});
  EXPECT_DOUBLE_EQ(ladder.StepAt(1.5), std::ldexp(1.0, -23));
  EXPECT_DOUBLE_EQ(ladder.StepAt(1e-40), std::ldexp(1.0, -149));
  EXPECT_DOUBLE_EQ(ladder.MinPositive(), std::ldexp(1.0, -149));
  EXPECT_DOUBLE_EQ(ladder.MaxValue(), 3.4028234663852886e38);
}

TEST(TalkExposureTable, EveryRowNamesASchemeAndTheValuesOfTheTalk) {
  // The talk's slide "Xbox 360 Render Targets" (Chen, GDC 2008): 16f 30, 7e3 3, 10-bit lin 0, 8-bit 0, 16-bit
  // lin 5, 8+8 7.
  const std::map<std::string, double> talk = {{"16f", 30}, {"7e3", 3},   {"10bit", 0},
                                              {"8bit", 0}, {"16bit", 5}, {"dual8+8", 7}};
  ASSERT_EQ(TalkExposureTable().size(), talk.size());
  for (const TalkExposureEntry& entry : TalkExposureTable()) {
    ASSERT_TRUE(talk.count(std::string(entry.scheme))) << entry.scheme;
    EXPECT_EQ(entry.talk_stops, talk.at(std::string(entry.scheme)));
    EXPECT_TRUE(ParseHdrScheme(entry.scheme).has_value()) << entry.scheme;
  }
}

}  // namespace
}  // namespace xs::formats
