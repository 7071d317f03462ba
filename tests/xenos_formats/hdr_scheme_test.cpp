#include "xenos_formats/hdr_scheme.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>

namespace xs::formats {
namespace {

TEST(HdrScheme, NamesRoundTripAndDualDefaultsToEightPlusEight) {
  for (const HdrScheme& scheme : AllHdrSchemes()) {
    const auto parsed = ParseHdrScheme(scheme.Name());
    ASSERT_TRUE(parsed) << scheme.Name();
    EXPECT_EQ(parsed->Name(), scheme.Name());
  }
  EXPECT_EQ(ParseHdrScheme("dual")->Name(), "dual8+8");
  EXPECT_FALSE(ParseHdrScheme("9bit"));
  EXPECT_EQ(AllHdrSchemes()[7].Name(), "dual8+10");
}

TEST(HdrScheme, TargetsAreTheDocumentedFormats) {
  EXPECT_FALSE(ParseHdrScheme("fp32")->Target(0).format.has_value());
  EXPECT_EQ(*ParseHdrScheme("7e3")->Target(0).format, ColorFormat::k_2_10_10_10_FLOAT);
  EXPECT_EQ(*ParseHdrScheme("16f")->Target(0).format, ColorFormat::k_16_16_16_16_FLOAT);
  EXPECT_EQ(*ParseHdrScheme("16bit")->Target(0).format, ColorFormat::k_16_16_16_16);
  const HdrScheme dual = *ParseHdrScheme("dual8+10");
  EXPECT_EQ(dual.TargetCount(), 2);
  EXPECT_EQ(*dual.Target(0).format, ColorFormat::k_8_8_8_8);
  EXPECT_EQ(*dual.Target(1).format, ColorFormat::k_2_10_10_10);
  EXPECT_EQ(dual.Multiplier(), 128.0);
}

TEST(HdrScheme, DualSplitClampsRt0AndDividesRt1ExactlyByM) {
  const HdrScheme dual{HdrSchemeKind::kDual, {}};
  const TargetValues split = SplitRadiance(dual, {0.25f, 3.0f, -2.0f}, 0.5f);
  EXPECT_EQ(split[0][0], 0.25f);
  EXPECT_EQ(split[0][1], 1.0f);
  EXPECT_EQ(split[0][2], 0.0f);  // negatives clamped first
  EXPECT_EQ(split[1][0], 0.25f / 128.0f);
  EXPECT_EQ(split[1][1], 3.0f / 128.0f);
  EXPECT_EQ(split[0][3], 0.5f);
  EXPECT_EQ(split[1][3], 0.5f);
}

TEST(HdrScheme, ReconstructionIsMaxOfLdrAndDarkTimesM) {
  const HdrScheme dual{HdrSchemeKind::kDual, {}};
  TargetValues decoded{};
  decoded[0] = {0.5f, 1.0f, 0.0f, 1.0f};
  decoded[1] = {0.001f, 0.05f, 0.0f, 1.0f};
  const Float3 c = ReconstructRadiance(dual, decoded);
  EXPECT_EQ(c[0], 0.5f);            // 0.001*128 = 0.128 < 0.5
  EXPECT_EQ(c[1], 0.05f * 128.0f);  // 6.4 > 1
  EXPECT_EQ(c[2], 0.0f);
}

TEST(HdrScheme, GammaTwoStoresSquareRootsAndSquaresThemBack) {
  HdrScheme dual{HdrSchemeKind::kDual, {}};
  dual.dual.rt0_gamma2 = true;
  dual.dual.rt1_gamma2 = true;
  const TargetValues split = SplitRadiance(dual, {0.25f, 64.0f, 0.0f});
  EXPECT_EQ(split[0][0], 0.5f);
  EXPECT_EQ(split[1][1], std::sqrt(0.5f));
  const Float3 back = ReconstructRadiance(dual, split);
  EXPECT_EQ(back[0], 0.25f);
  EXPECT_NEAR(back[1], 64.0f, 1e-4f);
}

TEST(HdrScheme, RoundTripsHoldWhatEachFormatCan) {
  // 1.0 is exact in every scheme; fp32 keeps any value; unorm schemes clip at 1.
  for (const HdrScheme& scheme : AllHdrSchemes()) {
    const Float3 one = RoundTripRadiance(scheme, {1.0f, 1.0f, 1.0f});
    if (scheme.kind == HdrSchemeKind::k16bit) {
      EXPECT_NEAR(one[0], 1.0f, 1e-4f) << scheme.Name();  // 16_16 fixed: 1.0 -> 0x0400 -> 1.0000305
    } else if (scheme.kind == HdrSchemeKind::kDual) {
      EXPECT_GE(one[0], 1.0f) << scheme.Name();  // RT1 rounds 1/128 up; see DualMaxLetsRt1RoundingWin
    } else {
      EXPECT_EQ(one[0], 1.0f) << scheme.Name();
    }
  }
  EXPECT_EQ(RoundTripRadiance(*ParseHdrScheme("fp32"), {0.1234567f, 5e6f, 1e-30f})[1], 5e6f);
  EXPECT_EQ(RoundTripRadiance(*ParseHdrScheme("8bit"), {4.0f, 0.0f, 0.0f})[0], 1.0f);
  EXPECT_EQ(RoundTripRadiance(*ParseHdrScheme("7e3"), {40.0f, 0.0f, 0.0f})[0], 31.875f);
  // dual 8+8 at 10: RT1 = 10/128 -> code 20 of 255 -> 20/255*128
  EXPECT_FLOAT_EQ(RoundTripRadiance(*ParseHdrScheme("dual8+8"), {10.0f, 0.0f, 0.0f})[0],
                  20.0f / 255.0f * 128.0f);
  // Above 1 the dual scheme's error is bounded by half of RT1's step times M.
  for (float v = 1.0f; v < 128.0f; v *= 1.37f) {
    const float got = RoundTripRadiance(*ParseHdrScheme("dual8+8"), {v, v, v})[0];
    EXPECT_LE(std::fabs(got - v), 0.5f * 128.0f / 255.0f + 1e-4f) << v;
  }
}

TEST(HdrScheme, DualMaxLetsRt1RoundingWinJustBelowWhite) {
  // max(RT0, RT1*M) with round-to-nearest RT1: for 0.9, RT1 = 0.9/128*255 = 1.79 -> code 2, and 2/255*128 =
  // 1.0039 beats RT0's 0.9. Every value in about [0.753, 1] reconstructs as 1.0039 in dual8+8 at M = 2^7.
  const HdrScheme dual = *ParseHdrScheme("dual8+8");
  EXPECT_FLOAT_EQ(RoundTripRadiance(dual, {0.9f, 0.76f, 0.75f})[0], 2.0f / 255.0f * 128.0f);
  EXPECT_FLOAT_EQ(RoundTripRadiance(dual, {0.9f, 0.76f, 0.75f})[1], 2.0f / 255.0f * 128.0f);
  // 0.75: RT1 = 1.49 -> code 1 -> 0.502 < RT0 = round(0.75*255)/255 = 191/255
  EXPECT_FLOAT_EQ(RoundTripRadiance(dual, {0.9f, 0.76f, 0.75f})[2], 191.0f / 255.0f);
}

// The "-ldr" reconstruction keeps RT0 wherever it is below white. Below white, every 8-bit code c < 255 comes
// back as c/255 exactly (the shipped max lets RT1's rounding win: 0.3 -> code 1 of RT1 -> 128/255); at and
// above white both reconstructions are RT1 * M.
TEST(HdrScheme, LdrBelowWhiteReconstructionKeepsTheLdrTarget) {
  const HdrScheme shipped = *ParseHdrScheme("dual8+8");
  const HdrScheme ldr = *ParseHdrScheme("dual8+8-ldr");
  EXPECT_EQ(ldr.Name(), "dual8+8-ldr");
  EXPECT_EQ(ParseHdrScheme("dual-ldr")->Name(), "dual8+8-ldr");
  EXPECT_EQ(ParseHdrScheme("dual8+10-ldr")->dual.rt1_format, ColorFormat::k_2_10_10_10);
  EXPECT_FALSE(ParseHdrScheme("7e3-ldr"));
  EXPECT_FALSE(ParseHdrScheme("dual8+8-ldr-ldr"));
  EXPECT_FLOAT_EQ(RoundTripRadiance(shipped, {0.3f, 0.0f, 0.0f})[0], 128.0f / 255.0f);
  EXPECT_EQ(
      RoundTripRadiance(ldr, {0.3f, 0.0f, 0.0f})[0],
      DecodePixel(ColorFormat::k_8_8_8_8, EncodePixel(ColorFormat::k_8_8_8_8, {0.3f, 0.0f, 0.0f, 1.0f}))[0]);
  for (uint32_t c = 0; c < 255; ++c) {
    const float v = static_cast<float>(c) / 255.0f;
    const float back = RoundTripRadiance(ldr, {v, v, v})[0];
    ASSERT_EQ(back,
              DecodePixel(ColorFormat::k_8_8_8_8, EncodePixel(ColorFormat::k_8_8_8_8, {v, v, v, 1.0f}))[0])
        << c;
  }
  for (float v : {1.0f, 1.5f, 10.0f, 100.0f})
    EXPECT_EQ(RoundTripRadiance(ldr, {v, v, v})[0], RoundTripRadiance(shipped, {v, v, v})[0]) << v;
}

}  // namespace
}  // namespace xs::formats
