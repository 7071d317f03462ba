// Proves the xenos_formats codecs against the slow references of reference_codecs.h (default suite):
// exhaustive decode of every code, encode over a strided sample of all 2^32 float patterns plus every
// format's boundary points, round trips and monotonicity; the test vectors are codec_vectors_test.cpp, the
// render-target pixel packing and the registries pixel_codec_test.cpp. The all-2^32 encode comparisons are in
// codecs_exhaustive.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cinttypes>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "tests/xenos_formats/codec_test_util.h"
#include "xenos_formats/color_format.h"
#include "xenos_formats/depth_stencil.h"
#include "xenos_formats/fixed16.h"
#include "xenos_formats/float20e4.h"
#include "xenos_formats/float7e3.h"
#include "xenos_formats/format_traits.h"
#include "xenos_formats/hardware_unknowns.h"
#include "xenos_formats/pwl_gamma.h"
#include "xenos_formats/rt_pixel_codec.h"
#include "xenos_formats/scalar_codec.h"
#include "xenos_formats/unorm.h"
#include "xenos_formats/xenos_half.h"

namespace xs::formats {
namespace {

using namespace codec_test;  // NOLINT: the shared sweep names and helpers

// =============================================================================================================
// 1. The references themselves.

TEST(References, RoundToF32NearestEvenAgreesWithTheIeeeConversion) {
  // A double -> float cast is IEEE roundTiesToEven; the reference computes the same thing by counting quanta.
  SplitMix64 rng{1};
  for (int i = 0; i < 200000; ++i) {
    const uint64_t bits = rng.Next();
    // magnitudes 2^-160 .. 2^100: binary32 normals, denormals and underflow to zero
    const double x =
        std::ldexp(static_cast<double>(bits >> 11) * 0x1p-53 + 0.5, static_cast<int>(bits % 260) - 160);
    const double signed_x = (bits & 1u) != 0 ? -x : x;
    ASSERT_EQ(Bits(static_cast<float>(ref::RoundToF32NearestEven(signed_x))),
              Bits(static_cast<float>(signed_x)))
        << signed_x;
  }
  // Exact ties of binary32: 1 + 2^-24 -> 1 (even), 1 + 3*2^-24 -> 1 + 2^-22 (even), and the denormal tie
  // 2^-150.
  EXPECT_EQ(ref::RoundToF32NearestEven(1.0 + 0x1p-24), 1.0);
  EXPECT_EQ(ref::RoundToF32NearestEven(1.0 + 3 * 0x1p-24), 1.0 + 0x1p-22);
  EXPECT_EQ(ref::RoundToF32NearestEven(0x1p-150), 0.0);
  EXPECT_EQ(ref::RoundToF32NearestEven(3 * 0x1p-150), 0x1p-148);
}

TEST(References, RoundRationalAgreesWithTheIeeeDivision) {
  // IEEE division of two exact binary32 integers is correctly rounded.
  for (uint32_t den : {3u, 255u, 1023u, 32767u, 16777215u}) {
    for (uint32_t num = 1; num < 70000; num += (num < 2048 ? 1 : 37)) {
      ASSERT_EQ(Bits(ref::RoundRationalToF32NearestEven(num, den)),
                Bits(static_cast<float>(num) / static_cast<float>(den)))
          << num << "/" << den;
      ASSERT_EQ(Bits(ref::RoundRationalToF32NearestEven(-static_cast<int64_t>(num), den)),
                Bits(-static_cast<float>(num) / static_cast<float>(den)));
    }
  }
}

// The search references need each format's values to increase strictly with the code: then the code order is
// the sorted order of the table of all decoded values.
TEST(References, FormatValuesIncreaseStrictlyWithTheCode) {
  for (uint32_t c = 1; c < 1024; ++c) ASSERT_LT(ref::Float7e3Value(c - 1), ref::Float7e3Value(c)) << c;
  for (uint32_t c = 1; c < 0x8000; ++c)
    ASSERT_LT(ref::XenosHalfMagnitude(c - 1), ref::XenosHalfMagnitude(c)) << c;
  const auto report = CompareCodes(
      ref::kFloat20e4Count - 1, [](uint32_t) { return 1u; },
      [](uint32_t c) { return ref::Float20e4Value(c) < ref::Float20e4Value(c + 1) ? 1u : 0u; });
  EXPECT_TRUE(SweepPassed(report, "20e4 values increase", InputKind::kCode));
  EXPECT_EQ(ref::Float20e4Value(0xFFFFFF), ref::kFloat20e4Max);
}

TEST(References, Float7e3HasTheResearchCounts) {
  // docs/evidence/xenos.md §7: 1024 distinct values, 128 of them (incl. 0) denormal; 0x3FF = 31.875.
  int denormals = 0;
  for (uint32_t c = 0; c < 1024; ++c) denormals += ref::Float7e3Value(c) < 0.25 ? 1 : 0;
  EXPECT_EQ(denormals, 128);
  EXPECT_EQ(ref::Float7e3Value(0x3FF), 31.875);
}

// The sweep helper itself: it counts every disagreement, keeps the lowest-index ones whatever the thread
// schedule, and prints inputs and outputs in hex.
TEST(Sweep, ReportsTheFirstMismatchesInHex) {
  const auto report = ComparePatterns(
      PatternSweep{101, 1}, [](uint32_t bits) { return bits; },
      [](uint32_t bits) { return bits % 1000003u == 5u ? bits ^ 0xA5u : bits; });
  EXPECT_EQ(report.checked, PatternSweep({101, 1}).Count());
  EXPECT_GT(report.mismatch_count, test::SweepReport::kMaxReported);
  const std::string text = test::Describe(report, "demo");
  ASSERT_FALSE(SweepPassed(report, "demo"));
  // The first input of the sweep that is 5 mod 1000003 and 1 mod 101.
  uint32_t first = 5;
  while (first % 101u != 1u) first += 1000003u;
  char expected[120];
  std::snprintf(expected, sizeof expected, "input 0x%08X", first);
  EXPECT_NE(text.find(expected), std::string::npos) << text;
  std::snprintf(expected, sizeof expected, "expected 0x%X, actual 0x%X", first, first ^ 0xA5u);
  EXPECT_NE(text.find(expected), std::string::npos) << text;
  // An "encoder" whose code drops from 1 to 0 just above 1.0.
  const auto monotone = test::CheckMonotone(
      1u << 20, [](uint32_t bits) { return bits > 0x3F800000u && bits < 0x80000000u ? 0u : 1u; },
      [](uint32_t code) { return static_cast<double>(code); });
  EXPECT_FALSE(test::MonotonePassed(monotone, "demo"));
}

// =============================================================================================================
// 2. Decode: every code of every format against the spec formula.

TEST(Decode, Float7e3EveryCode) {
  const auto report = CompareCodes(
      1024, [](uint32_t c) { return Bits(ref::DecodeFloat7e3(c)); },
      [](uint32_t c) { return Bits(Float7e3::FromBits(c).ToFloat()); });
  EXPECT_TRUE(SweepPassed(report, "7e3 decode", InputKind::kCode));
  for (uint32_t c = 0; c < 1024; ++c) {  // FromBits keeps the low 10 bits only
    ASSERT_EQ(Float7e3::FromBits(c | 0xFFFFFC00u).Bits(), c);
  }
}

TEST(Decode, UnormEveryCode) {
  for (int bits : {2, 8, 10}) {
    const auto report = CompareCodes(
        uint64_t{1} << bits, [bits](uint32_t c) { return Bits(ref::DecodeUnorm(c, bits)); },
        [bits](uint32_t c) { return Bits(DecodeUnormF32Div(c, bits)); });
    EXPECT_TRUE(SweepPassed(report, "unorm decode", InputKind::kCode)) << bits << " bits";
  }
}

TEST(Decode, Unorm24EveryCode) {
  const auto report = CompareCodes(
      uint64_t{1} << 24, [](uint32_t c) { return Bits(ref::DecodeUnorm24(c)); },
      [](uint32_t c) { return Bits(DecodeUnorm24(c)); });
  EXPECT_TRUE(SweepPassed(report, "unorm24 decode", InputKind::kCode));
}

TEST(Decode, PwlGammaEveryCode) {
  for (uint32_t g = 0; g < 256; ++g) {
    ASSERT_EQ(PwlGammaToLinear10(g), ref::PwlGammaToLinear10(g)) << g;
    ASSERT_EQ(kPwlGammaToLinear10[g], ref::PwlGammaToLinear10(g)) << g;
    ASSERT_EQ(Bits(DecodePwlGammaToLinearF32(g)), Bits(ref::DecodePwlGamma(g))) << g;
  }
  // Structure of the curve (docs/evidence/xenos.md §2.1): increasing with slopes 1, 2, 4 (+1 once, at 128), 8
  // (+1 every 16th code); the 8-slope piece starts at 516 = 512 + 4, so the step into G = 192 is 7.
  for (uint32_t g = 1; g < 256; ++g) {
    const uint32_t step = ref::PwlGammaToLinear10(g) - ref::PwlGammaToLinear10(g - 1);
    const uint32_t slope = g <= 64 ? 1 : g <= 96 ? 2 : g <= 192 ? 4 : 8;
    EXPECT_TRUE(step == slope || step == slope + 1 || (g == 192 && step == 7)) << g << " step " << step;
  }
}

TEST(Decode, Fixed16EveryCode) {
  const auto report = CompareCodes(
      0x10000, [](uint32_t c) { return Bits(ref::DecodeFixed16(c)); },
      [](uint32_t c) { return Bits(Fixed16::FromBits(c).ToFloat()); });
  EXPECT_TRUE(SweepPassed(report, "fixed16 decode", InputKind::kCode));
}

TEST(Decode, XenosHalfEveryCode) {
  const auto report = CompareCodes(
      0x10000, [](uint32_t c) { return Bits(ref::DecodeXenosHalf(c)); },
      [](uint32_t c) { return Bits(XenosHalf::FromBits(c).ToFloat()); });
  EXPECT_TRUE(SweepPassed(report, "fp16 decode", InputKind::kCode));
  // No special codes: exponent 31 is an ordinary binade (docs/evidence/xenos.md §2.3).
  EXPECT_EQ(XenosHalf::FromBits(0x7C00).ToFloat(), 65536.0f);
  EXPECT_EQ(XenosHalf::FromBits(0x7FFF).ToFloat(), 131008.0f);
  EXPECT_EQ(XenosHalf::FromBits(0xFFFF).ToFloat(), -131008.0f);
  EXPECT_EQ(Bits(XenosHalf::FromBits(0x8000).ToFloat()), 0x80000000u);
}

TEST(Decode, Float20e4EveryCode) {
  const auto report = CompareCodes(
      ref::kFloat20e4Count, [](uint32_t c) { return Bits(ref::DecodeFloat20e4(c)); },
      [](uint32_t c) { return Bits(Float20e4::FromBits(c).ToFloat()); });
  EXPECT_TRUE(SweepPassed(report, "20e4 decode", InputKind::kCode));
  EXPECT_EQ(Float20e4::FromBits(0x1FFFFFF).Bits(), 0xFFFFFFu);
}

// =============================================================================================================
// 3. Encode: the implementation against the reference, per encoder and setting.

class EncodeSweep : public ::testing::TestWithParam<EncodeCase> {};

TEST_P(EncodeSweep, MatchesReferenceOnSampledPatterns) {
  test::ExpectEncoderMatchesReferenceOver(GetParam(), kSampledPatterns);
}

// Each code's value, the midpoints with its neighbour, +-3 ulps around them, both signs, and the specials.
TEST_P(EncodeSweep, MatchesReferenceOnBoundaryPoints) {
  const EncodeCase& c = GetParam();
  const std::vector<uint32_t> points = test::ExpandBoundaries(c.boundary_bases());
  const auto report = ComparePoints(
      points, [&c](uint32_t bits) { return c.reference(FloatOf(bits)); },
      [&c](uint32_t bits) { return c.implementation(FloatOf(bits)); });
  EXPECT_TRUE(SweepPassed(report, c.name));
  std::printf("[   info   ] %s: %zu boundary points compared\n", c.name, points.size());
}

// Encoding is non-decreasing over value-sorted inputs (sampled every 1031st non-NaN float, -Inf .. +Inf).
TEST_P(EncodeSweep, MonotoneOverSortedInputs) {
  const EncodeCase& c = GetParam();
  const auto report = test::CheckMonotone(
      1031, [&c](uint32_t bits) { return c.implementation(FloatOf(bits)); }, c.code_value);
  EXPECT_TRUE(test::MonotonePassed(report, c.name));
}

INSTANTIATE_TEST_SUITE_P(AllEncoders, EncodeSweep, ::testing::ValuesIn(test::kEncodeCases),
                         test::EncodeCaseName);

// Where Xenia's shift-before-round differs from exact RNE (docs/evidence/xenos.md §1.3 / §3.2: "a value a
// hair above a tie rounds as a tie"): only in the denormal range, only by one code downward, and only just
// above an odd tie. Checked on the sampled patterns and the boundary points of both formats (the references
// on both sides).
TEST(XeniaShiftRule, DiffersFromExactRneOnlyJustAboveDenormalTies) {
  struct Rule {
    const char* name;
    uint32_t (*xenia)(float);
    uint32_t (*exact)(float);
    double (*value_of)(uint32_t);
    float denormal_limit;
    std::vector<float> (*bases)();
  };
  const std::array<Rule, 2> rules = {{
      {"7e3", ref::EncodeFloat7e3XeniaShiftThenRne, ref::EncodeFloat7e3ExactRne, ref::Float7e3Value, 0.25f,
       test::Bases7e3},
      {"20e4", ref::EncodeFloat20e4XeniaRne, ref::EncodeFloat20e4ExactRne, ref::Float20e4Value, 0x1p-14f,
       test::Bases20e4},
  }};
  for (const Rule& rule : rules) {
    // 1 = the rules agree, or differ as described; 0 = any other difference.
    const auto explained = [&rule](uint32_t bits) -> uint32_t {
      const float x = FloatOf(bits);
      const uint32_t xenia = rule.xenia(x);
      const uint32_t exact = rule.exact(x);
      if (xenia == exact) return 1;
      const double tie = (rule.value_of(xenia) + rule.value_of(exact)) / 2.0;
      return x < rule.denormal_limit && exact == xenia + 1 && (xenia & 1u) == 0 &&
                     static_cast<double>(x) > tie
                 ? 1
                 : 0;
    };
    const auto differs = [&rule](uint32_t bits) -> uint32_t {
      return rule.xenia(FloatOf(bits)) != rule.exact(FloatOf(bits)) ? 1 : 0;
    };
    const std::vector<uint32_t> boundary = test::ExpandBoundaries(rule.bases());
    for (const bool sampled : {true, false}) {
      const auto check = sampled ? ComparePatterns(
                                       kSampledPatterns, [](uint32_t) { return 1u; }, explained)
                                 : ComparePoints(
                                       boundary, [](uint32_t) { return 1u; }, explained);
      EXPECT_TRUE(SweepPassed(check, rule.name));
      const auto count = sampled ? ComparePatterns(
                                       kSampledPatterns, [](uint32_t) { return 0u; }, differs)
                                 : ComparePoints(
                                       boundary, [](uint32_t) { return 0u; }, differs);
      std::printf("[   info   ] %s: Xenia rule != exact RNE on %" PRIu64 " of %" PRIu64 " %s inputs\n",
                  rule.name, count.mismatch_count, count.checked, sampled ? "sampled" : "boundary");
    }
  }
}

// =============================================================================================================
// 4. Round trips encode(decode(c)) == c.

TEST(RoundTrip, Float7e3EveryCodeBothEncoders) {
  for (uint32_t c = 0; c < 1024; ++c) {
    const float v = Float7e3::FromBits(c).ToFloat();
    ASSERT_EQ(Float7e3::EncodeXeniaShiftThenRne(v).Bits(), c);
    ASSERT_EQ(Float7e3::EncodeExactRne(v).Bits(), c);
  }
}

// Every code round-trips except, under the IEEE range policy, the exponent-31 codes (|value| >= 65536), which
// are unreachable: they clamp to +-65504 (0x7BFF / 0xFBFF). Under the extended policy all 65536 codes
// round-trip.
TEST(RoundTrip, XenosHalfEveryCodeAllSettings) {
  for (Fp16Range range : {Fp16Range::kIeee65504, Fp16Range::kExtended131008}) {
    for (Fp16Rounding rounding : {Fp16Rounding::kNearestEven, Fp16Rounding::kTowardZero}) {
      int unreachable = 0;
      for (uint32_t c = 0; c < 0x10000; ++c) {
        const bool exponent31 = ((c >> 10) & 0x1Fu) == 0x1Fu;
        const uint32_t expected =
            range == Fp16Range::kIeee65504 && exponent31 ? ((c & 0x8000u) | 0x7BFFu) : c;
        unreachable += expected != c ? 1 : 0;
        ASSERT_EQ(XenosHalf::Encode(XenosHalf::FromBits(c).ToFloat(), range, rounding).Bits(), expected)
            << std::hex << c << " range " << Fp16RangeName(range);
      }
      EXPECT_EQ(unreachable, range == Fp16Range::kIeee65504 ? 2048 : 0);
    }
  }
}

TEST(RoundTrip, Float20e4EveryCodeBothEncoders) {
  const auto rne = CompareCodes(
      ref::kFloat20e4Count, [](uint32_t c) { return c; },
      [](uint32_t c) { return Float20e4::EncodeXeniaShiftThenRne(Float20e4::FromBits(c).ToFloat()).Bits(); });
  EXPECT_TRUE(SweepPassed(rne, "20e4 RNE round trip", InputKind::kCode));
  const auto trunc = CompareCodes(
      ref::kFloat20e4Count, [](uint32_t c) { return c; },
      [](uint32_t c) {
        return Float20e4::EncodeXeniaShiftThenTruncate(Float20e4::FromBits(c).ToFloat()).Bits();
      });
  EXPECT_TRUE(SweepPassed(trunc, "20e4 truncate round trip", InputKind::kCode));
}

TEST(RoundTrip, UnormEveryCode) {
  for (int bits : {2, 8, 10}) {
    for (uint32_t c = 0; c < (1u << bits); ++c) {
      ASSERT_EQ(EncodeUnormF32MulAddTrunc(DecodeUnormF32Div(c, bits), bits), c)
          << bits << " bits, code " << c;
    }
  }
}

// The D24 pair (encode RNE(f32(z*16777215)), decode (n + (n>>23)) / 2^24, docs/evidence/xenos.md §3.1) is NOT
// an identity: decode(n) = n/2^24 for n < 2^23, and encode gives f32(n - n/2^24). For 2^22 < n < 2^23 the
// exact product lies more than a quarter below n, so binary32 (ulp 0.5 there) rounds it to n - 0.5, and the
// ties-to-even step then sends odd n to n - 1. docs/evidence/xenos.md §3.1 only claims that "common values
// (0xC00000) round-trip". This test pins the implementation to the reference composition on all 2^24 codes
// and pins the failing set to that analysis.
TEST(RoundTrip, Unorm24EveryCodeMatchesTheReferenceComposition) {
  const auto report = CompareCodes(
      uint64_t{1} << 24, [](uint32_t c) { return ref::EncodeUnorm24(ref::DecodeUnorm24(c)); },
      [](uint32_t c) { return EncodeUnorm24F32MulRne(DecodeUnorm24(c)); });
  EXPECT_TRUE(SweepPassed(report, "unorm24 round trip", InputKind::kCode));
  const auto predicted = CompareCodes(
      uint64_t{1} << 24,
      [](uint32_t c) { return (c > 0x400000u && c < 0x800000u && (c & 1u) != 0) ? c - 1 : c; },
      [](uint32_t c) { return ref::EncodeUnorm24(ref::DecodeUnorm24(c)); });
  EXPECT_TRUE(SweepPassed(predicted, "unorm24 round-trip failures = odd codes in (0x400000, 0x800000)",
                          InputKind::kCode));
  for (uint32_t c : {0x000000u, 0x000001u, 0x400000u, 0x800000u, 0xC00000u, 0xFFFFFFu}) {
    EXPECT_EQ(EncodeUnorm24F32MulRne(DecodeUnorm24(c)), c) << std::hex << c;
  }
  EXPECT_EQ(EncodeUnorm24F32MulRne(DecodeUnorm24(0x400001u)), 0x400000u);
}

// Every code except 0x8000 (-32.000977, below the clamp) round-trips; 0x8000 is unreachable and comes back as
// 0x8001 (-32).
TEST(RoundTrip, Fixed16EveryCode) {
  for (uint32_t c = 0; c < 0x10000; ++c) {
    const uint32_t expected = c == 0x8000u ? 0x8001u : c;
    ASSERT_EQ(Fixed16::EncodeRoundHalfAway(Fixed16::FromBits(c).ToFloat()).Bits(), expected) << std::hex << c;
  }
}

TEST(RoundTrip, PwlGammaEveryCode) {
  for (uint32_t g = 0; g < 256; ++g) {
    ASSERT_EQ(EncodeLinearToPwlGammaF32(DecodePwlGammaToLinearF32(g)), g);
    ASSERT_EQ(Linear10ToPwlGamma(PwlGammaToLinear10(g)), g);
    ASSERT_EQ(ref::Linear10ToPwlGamma(ref::PwlGammaToLinear10(g)), g);
  }
  for (uint32_t lq = 0; lq < 1024; ++lq) ASSERT_EQ(Linear10ToPwlGamma(lq), ref::Linear10ToPwlGamma(lq)) << lq;
}

}  // namespace
}  // namespace xs::formats
