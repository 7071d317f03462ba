// Proves the xenos_formats codecs against the slow references of reference_codecs.h (default suite):
// exhaustive decode of every code, encode over a strided sample of all 2^32 float patterns plus every
// format's boundary points, round trips, monotonicity, the test vectors (docs/evidence/xenos.md §7,
// docs/evidence/halo3.md §9 row 10), and the render-target pixel packing. The all-2^32 encode comparisons are
// in codecs_exhaustive.cpp.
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

#include "tests/xenos_formats/encode_cases.h"
#include "tests/xenos_formats/float_sweep.h"
#include "tests/xenos_formats/reference_codecs.h"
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

namespace xs {
namespace {

using test::CompareCodes;
using test::ComparePatterns;
using test::ComparePoints;
using test::EncodeCase;
using test::InputKind;
using test::PatternSweep;
using test::SweepPassed;

// The default suite's sample of all 2^32 patterns: every 1031st (a prime), 4,165,827 patterns per encoder.
constexpr PatternSweep kSampledPatterns{1031, 0};

uint32_t Bits(float value) { return ref::BitsOf(value); }
float FloatOf(uint32_t bits) { return ref::FloatOf(bits); }
const float kNan = std::numeric_limits<float>::quiet_NaN();
const float kInf = std::numeric_limits<float>::infinity();

// splitmix64: a deterministic generator for the random pixels.
struct SplitMix64 {
  uint64_t state;
  uint64_t Next() {
    uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  uint32_t Next32() { return static_cast<uint32_t>(Next() >> 32); }
};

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

// =============================================================================================================
// 5. Test vectors: docs/evidence/xenos.md §7, checked against the implementation AND the reference.

TEST(Vectors, Float7e3Decode) {
  const std::array<std::pair<uint32_t, float>, 14> vectors = {{{0x000, 0.0f},
                                                               {0x001, 0.001953125f},
                                                               {0x07F, 0.248046875f},
                                                               {0x080, 0.25f},
                                                               {0x100, 0.5f},
                                                               {0x17F, 0.99609375f},
                                                               {0x180, 1.0f},
                                                               {0x181, 1.0078125f},
                                                               {0x200, 2.0f},
                                                               {0x280, 4.0f},
                                                               {0x300, 8.0f},
                                                               {0x380, 16.0f},
                                                               {0x3FE, 31.75f},
                                                               {0x3FF, 31.875f}}};
  for (const auto& [code, value] : vectors) {
    EXPECT_EQ(Float7e3::FromBits(code).ToFloat(), value) << std::hex << code;
    EXPECT_EQ(ref::DecodeFloat7e3(code), value) << std::hex << code;
  }
  EXPECT_EQ(Bits(Float7e3::FromBits(0x001).ToFloat()), 0x3B000000u);
  EXPECT_EQ(Bits(Float7e3::FromBits(0x3FF).ToFloat()), 0x41FF0000u);
}

TEST(Vectors, Float7e3Encode) {
  struct Vector {
    float input;
    uint32_t xenia;
    uint32_t exact;
  };
  const std::vector<Vector> vectors = {
      {0.1f, 0x033, 0x033},
      {0.7f, 0x133, 0x133},
      {1.00390625f, 0x180, 0x180},
      {1.01171875f, 0x182, 0x182},
      {16.0625f, 0x380, 0x380},
      {16.1875f, 0x382, 0x382},
      {0.2490234375f, 0x080, 0x080},
      {0x1p-10f, 0x000, 0x000},
      {3 * 0x1p-11f, 0x001, 0x001},
      {0x1p-10f * (1.0f + 0x1p-20f), 0x000, 0x001},  // the lost-sticky-bit case: Xenia ties, exact rounds up
      {31.9f, 0x3FF, 0x3FF},
      {32.0f, 0x3FF, 0x3FF},
      {1e9f, 0x3FF, 0x3FF},
      {kInf, 0x3FF, 0x3FF},
      {-1.0f, 0x000, 0x000},
      {kNan, 0x000, 0x000},
      {-0.0f, 0x000, 0x000},  // NOT 0x200: the -0.0 hazard of docs/evidence/xenos.md §1.3
      {1e-40f, 0x000, 0x000},
      {-kInf, 0x000, 0x000},
      {-kNan, 0x000, 0x000},
  };
  for (const Vector& v : vectors) {
    EXPECT_EQ(Float7e3::EncodeXeniaShiftThenRne(v.input).Bits(), v.xenia) << std::hexfloat << v.input;
    EXPECT_EQ(Float7e3::EncodeExactRne(v.input).Bits(), v.exact) << std::hexfloat << v.input;
    EXPECT_EQ(ref::EncodeFloat7e3XeniaShiftThenRne(v.input), v.xenia) << std::hexfloat << v.input;
    EXPECT_EQ(ref::EncodeFloat7e3ExactRne(v.input), v.exact) << std::hexfloat << v.input;
  }
}

TEST(Vectors, Alpha2) {
  EXPECT_EQ(DecodeUnormF32Div(0, 2), 0.0f);
  EXPECT_EQ(DecodeUnormF32Div(1, 2), 1.0f / 3.0f);
  EXPECT_EQ(DecodeUnormF32Div(2, 2), 2.0f / 3.0f);
  EXPECT_EQ(DecodeUnormF32Div(3, 2), 1.0f);
  EXPECT_EQ(EncodeUnormF32MulAddTrunc(0.5f, 2), 2u);  // trunc(1.5 + 0.5)
  EXPECT_EQ(EncodeUnormF32MulAddTrunc(0.49f, 2), 1u);
}

TEST(Vectors, Float20e4) {
  const std::array<std::pair<uint32_t, uint32_t>, 7> decode = {{{0x000001, 0x2E800000u},
                                                                {0x0FFFFF, Bits(0x1p-14f - 0x1p-34f)},
                                                                {0x100000, Bits(0x1p-14f)},
                                                                {0x700000, Bits(0x1p-8f)},
                                                                {0x800000, Bits(0x1p-7f)},
                                                                {0xF00000, Bits(1.0f)},
                                                                {0xFFFFFF, 0x3FFFFFF8u}}};
  for (const auto& [code, bits] : decode) {
    EXPECT_EQ(Bits(Float20e4::FromBits(code).ToFloat()), bits) << std::hex << code;
    EXPECT_EQ(Bits(ref::DecodeFloat20e4(code)), bits) << std::hex << code;
  }
  struct Vector {
    float input;
    uint32_t rne;
    uint32_t trunc;
  };
  const std::vector<Vector> encode = {
      {1.0f, 0xF00000, 0xF00000},
      {0.5f, 0xE00000, 0xE00000},
      {0.25f, 0xD00000, 0xD00000},
      {0.1f, 0xB9999A, 0xB99999},
      {0.999999f, 0xEFFFFE, 0xEFFFFD},
      {3 * 0x1p-36f, 0x000001, 0x000000},
      {2.0f - 0x1p-20f, 0xFFFFFF, 0xFFFFFF},
      {2.0f, 0xFFFFFF, 0xFFFFFF},
      {kInf, 0xFFFFFF, 0xFFFFFF},
      {0.0f, 0, 0},
      {-0.0f, 0, 0},
      {-1.0f, 0, 0},
      {kNan, 0, 0},
      {-kNan, 0, 0},
      {2.0f - 0x1p-19f, 0xFFFFFE, 0xFFFFFE},
  };
  for (const Vector& v : encode) {
    EXPECT_EQ(Float20e4::EncodeXeniaShiftThenRne(v.input).Bits(), v.rne) << std::hexfloat << v.input;
    EXPECT_EQ(Float20e4::EncodeXeniaShiftThenTruncate(v.input).Bits(), v.trunc) << std::hexfloat << v.input;
    EXPECT_EQ(ref::EncodeFloat20e4XeniaRne(v.input), v.rne) << std::hexfloat << v.input;
    EXPECT_EQ(ref::EncodeFloat20e4XeniaTruncate(v.input), v.trunc) << std::hexfloat << v.input;
  }
  // The 20e4 analogue of the 7e3 lost-sticky-bit case: 2^-35 * (1 + 2^-22) is a hair above the tie between
  // codes 0 and 1; the shift to 2^-37 units drops the hair, so Xenia's rule ties to even (0).
  EXPECT_EQ(Float20e4::EncodeXeniaShiftThenRne(0x1p-35f * (1.0f + 0x1p-22f)).Bits(), 0u);
  EXPECT_EQ(ref::EncodeFloat20e4XeniaRne(0x1p-35f * (1.0f + 0x1p-22f)), 0u);
}

TEST(Vectors, D24) {
  EXPECT_EQ(EncodeUnorm24F32MulRne(1.0f), 0xFFFFFFu);
  EXPECT_EQ(EncodeUnorm24F32MulRne(0.5f), 0x800000u);  // 8388607.5 ties to even
  EXPECT_EQ(ref::EncodeUnorm24(1.0f), 0xFFFFFFu);
  EXPECT_EQ(ref::EncodeUnorm24(0.5f), 0x800000u);
  EXPECT_EQ(DecodeUnorm24(0xFFFFFF), 1.0f);
  EXPECT_EQ(Bits(DecodeUnorm24(0x800000)), 0x3F000001u);
  EXPECT_EQ(Bits(DecodeUnorm24(0xC00000)), 0x3F400001u);
  EXPECT_EQ(EncodeUnorm24F32MulRne(kNan), 0u);
  EXPECT_EQ(EncodeUnorm24F32MulRne(-0.0f), 0u);
  EXPECT_EQ(EncodeUnorm24F32MulRne(2.0f), 0xFFFFFFu);
}

TEST(Vectors, PwlGamma) {
  const std::array<std::pair<uint32_t, uint32_t>, 15> decode = {{{0, 0},
                                                                 {63, 63},
                                                                 {64, 64},
                                                                 {65, 66},
                                                                 {95, 126},
                                                                 {96, 128},
                                                                 {97, 132},
                                                                 {127, 252},
                                                                 {128, 257},
                                                                 {129, 261},
                                                                 {191, 509},
                                                                 {192, 516},
                                                                 {193, 524},
                                                                 {254, 1015},
                                                                 {255, 1023}}};
  for (const auto& [g, lq] : decode) {
    EXPECT_EQ(PwlGammaToLinear10(g), lq) << g;
    EXPECT_EQ(ref::PwlGammaToLinear10(g), lq) << g;
  }
  const std::array<std::pair<uint32_t, uint32_t>, 12> encode = {{{64, 64},
                                                                 {65, 64},
                                                                 {127, 95},
                                                                 {128, 96},
                                                                 {129, 96},
                                                                 {255, 127},
                                                                 {256, 128},
                                                                 {511, 191},
                                                                 {512, 192},
                                                                 {516, 192},
                                                                 {1016, 255},
                                                                 {1023, 255}}};
  for (const auto& [lq, g] : encode) {
    EXPECT_EQ(Linear10ToPwlGamma(lq), g) << lq;
    EXPECT_EQ(ref::Linear10ToPwlGamma(lq), g) << lq;
  }
  EXPECT_EQ(EncodeLinearToPwlGammaF32(0.5f), 191u);
  EXPECT_EQ(EncodeLinearToPwlGammaF32(0.18f), 110u);
  EXPECT_EQ(ref::EncodePwlGamma(0.5f), 191u);
  EXPECT_EQ(ref::EncodePwlGamma(0.18f), 110u);
  EXPECT_EQ(EncodeLinearToPwlGammaF32(kNan), 0u);
  EXPECT_EQ(EncodeLinearToPwlGammaF32(-1.0f), 0u);
  EXPECT_EQ(EncodeLinearToPwlGammaF32(kInf), 255u);
}

// docs/evidence/xenos.md §2.1 states the encode on the real x = sat(L) * 1023; pwl_gamma.h's contract is the
// binary32 product, as a shader computes it. They differ where the f32 product rounds up onto a truncation
// boundary of x (an integer below 64, an even integer below 128, a multiple of 4 below 512, of 8 above). The
// reference follows the header contract; this finds the first such input and pins both answers so the choice
// stays visible.
TEST(PwlGamma, F32ProductVersusRealProduct) {
  float found = 0.0f;
  for (uint32_t j = 1; j <= 1023 && found == 0.0f; ++j) {
    const uint32_t step = j < 64 ? 1 : j < 128 ? 2 : j < 512 ? 4 : 8;
    if (j % step != 0) continue;
    const float near = static_cast<float>(j / 1023.0);
    for (uint32_t bits = Bits(near) - 4; bits <= Bits(near); ++bits) {
      const float x = FloatOf(bits);
      if (static_cast<double>(x) * 1023.0 < j && x * 1023.0f == static_cast<float>(j)) {
        found = x;
        break;
      }
    }
  }
  ASSERT_NE(found, 0.0f) << "expected an input whose binary32 product rounds up onto a boundary";
  const double real_x = static_cast<double>(found) * 1023.0;
  // real-x reading of docs/evidence/xenos.md §2.1
  const uint32_t real_answer = ref::PwlGammaFromScaledLinear(real_x);
  EXPECT_EQ(EncodeLinearToPwlGammaF32(found), real_answer + 1) << std::hexfloat << found;  // header contract
  EXPECT_EQ(ref::EncodePwlGamma(found), real_answer + 1) << std::hexfloat << found;
  std::printf("[   info   ] pwl gamma: L = %a, f32 product %.9g gives %u, the real product %.9g gives %u\n",
              static_cast<double>(found), static_cast<double>(found * 1023.0f),
              EncodeLinearToPwlGammaF32(found), real_x, real_answer);
}

TEST(Vectors, Fixed16) {
  const std::array<std::pair<float, uint32_t>, 6> encode = {{{1.0f, 0x0400},
                                                             {0.5f, 0x0200},
                                                             {32.0f, 0x7FFF},
                                                             {-32.0f, 0x8001},
                                                             {-1.0f, 0xFC00},
                                                             {31.999f, 0x7FFE}}};
  for (const auto& [x, code] : encode) {
    EXPECT_EQ(Fixed16::EncodeRoundHalfAway(x).Bits(), code) << x;
    EXPECT_EQ(ref::EncodeFixed16(x), code) << x;
  }
  EXPECT_EQ(Fixed16::FromBits(0x0400).ToFloat(), 1024.0f * 32.0f / 32767.0f);  // 1.0000305
  EXPECT_NEAR(Fixed16::FromBits(0x0400).ToFloat(), 1.0000305f, 1e-7f);
  EXPECT_EQ(Fixed16::FromBits(0x7FFF).ToFloat(), 32.0f);
  EXPECT_EQ(Fixed16::FromBits(0x8001).ToFloat(), -32.0f);
  EXPECT_NEAR(Fixed16::FromBits(0x8000).ToFloat(), -32.000977f, 1e-6f);
  for (float x : {kNan, -kNan, -0.0f, 0.0f}) EXPECT_EQ(Fixed16::EncodeRoundHalfAway(x).Bits(), 0u) << x;
  EXPECT_EQ(Fixed16::EncodeRoundHalfAway(kInf).Bits(), 0x7FFFu);
  EXPECT_EQ(Fixed16::EncodeRoundHalfAway(-kInf).Bits(), 0x8001u);
  EXPECT_EQ(Fixed16::EncodeRoundHalfAway(0.5f / 1023.96875f).Bits(), 0x0001u);  // half away from zero
  EXPECT_EQ(Fixed16::EncodeRoundHalfAway(-0.5f / 1023.96875f).Bits(), 0xFFFFu);
}

// Not in §7, but the contract of xenos_half.h: both range policies and both roundings at the edges.
TEST(Vectors, XenosHalf) {
  struct Vector {
    float input;
    uint32_t ieee_rne, ieee_rtz, ext_rne, ext_rtz;
  };
  const std::vector<Vector> vectors = {
      {1.0f, 0x3C00, 0x3C00, 0x3C00, 0x3C00},
      {65504.0f, 0x7BFF, 0x7BFF, 0x7BFF, 0x7BFF},
      {65519.0f, 0x7BFF, 0x7BFF, 0x7BFF, 0x7BFF},
      {65520.0f, 0x7BFF, 0x7BFF, 0x7C00,
       0x7BFF},  // tie between 0x7BFF and 0x7C00 -> even, if the range allows
      {131008.0f, 0x7BFF, 0x7BFF, 0x7FFF, 0x7FFF},
      {1e9f, 0x7BFF, 0x7BFF, 0x7FFF, 0x7FFF},
      {kInf, 0x7BFF, 0x7BFF, 0x7FFF, 0x7FFF},
      {-kInf, 0xFBFF, 0xFBFF, 0xFFFF, 0xFFFF},
      {kNan, 0x0000, 0x0000, 0x0000, 0x0000},
      {-kNan, 0x0000, 0x0000, 0x0000, 0x0000},
      {-0.0f, 0x8000, 0x8000, 0x8000, 0x8000},
      {0x1p-24f, 0x0001, 0x0001, 0x0001, 0x0001},
      {0x1p-25f, 0x0000, 0x0000, 0x0000, 0x0000},                      // tie -> even 0
      {0x1p-25f * (1.0f + 0x1p-23f), 0x0001, 0x0000, 0x0001, 0x0000},  // sticky bits kept (true RNE)
      {-0x1p-26f, 0x8000, 0x8000, 0x8000, 0x8000},                     // rounds to zero, keeps the sign
      {1.0f / 3.0f, 0x3555, 0x3555, 0x3555, 0x3555},
      // docs/evidence/xenos.md §1.5: alpha 2/3 -> f16 0x3955 under RNE
      {2.0f / 3.0f, 0x3955, 0x3955, 0x3955, 0x3955},
      {1.0f + 0x1p-11f, 0x3C00, 0x3C00, 0x3C00, 0x3C00},
      {1.0f + 3 * 0x1p-11f, 0x3C02, 0x3C01, 0x3C02, 0x3C01},
      {0x1p-14f - 0x1p-25f, 0x0400, 0x03FF, 0x0400, 0x03FF},  // carry from the largest denormal
      {1e-40f, 0x0000, 0x0000, 0x0000, 0x0000},
  };
  for (const Vector& v : vectors) {
    const std::array<std::pair<Fp16Range, Fp16Rounding>, 4> settings = {
        {{Fp16Range::kIeee65504, Fp16Rounding::kNearestEven},
         {Fp16Range::kIeee65504, Fp16Rounding::kTowardZero},
         {Fp16Range::kExtended131008, Fp16Rounding::kNearestEven},
         {Fp16Range::kExtended131008, Fp16Rounding::kTowardZero}}};
    const std::array<uint32_t, 4> expected = {v.ieee_rne, v.ieee_rtz, v.ext_rne, v.ext_rtz};
    for (std::size_t i = 0; i < 4; ++i) {
      EXPECT_EQ(XenosHalf::Encode(v.input, settings[i].first, settings[i].second).Bits(), expected[i])
          << std::hexfloat << v.input << " setting " << i;
      EXPECT_EQ(ref::EncodeXenosHalf(v.input, settings[i].first, settings[i].second), expected[i])
          << std::hexfloat << v.input << " setting " << i;
    }
  }
}

// The unorm contract evaluates the product in binary32 before the +0.5 (unorm.h): a product that lands within
// half an ulp below k + 0.5 becomes k + 1 where exact arithmetic gives k. Find such an input for 8 bits and
// pin the binary32 answer (docs/evidence/xenos.md §2: "n = trunc(sat(x)*255 + 0.5)", as an f32 shader
// computes it).
TEST(Vectors, UnormBinary32ProductQuirk) {
  float found = 0.0f;
  for (uint32_t k = 0; k < 255 && found == 0.0f; ++k) {
    const float near = static_cast<float>((k + 0.5) / 255.0);
    for (uint32_t bits = Bits(near) - 8; bits <= Bits(near) + 8; ++bits) {
      const float x = FloatOf(bits);
      const double exact = std::floor(static_cast<double>(x) * 255.0 + 0.5);
      if (static_cast<double>(EncodeUnormF32MulAddTrunc(x, 8)) != exact) {
        found = x;
        break;
      }
    }
  }
  ASSERT_NE(found, 0.0f) << "expected at least one input where binary32 and exact evaluation differ";
  const auto exact = static_cast<uint32_t>(std::floor(static_cast<double>(found) * 255.0 + 0.5));
  EXPECT_EQ(EncodeUnormF32MulAddTrunc(found, 8), exact + 1) << std::hexfloat << found;
  EXPECT_EQ(ref::EncodeUnormF32(found, 8), exact + 1) << std::hexfloat << found;
  std::printf("[   info   ] unorm8 binary32 quirk at x = %a: code %u, exact arithmetic %u\n",
              static_cast<double>(found), EncodeUnormF32MulAddTrunc(found, 8), exact);
}

// =============================================================================================================
// 6. docs/evidence/halo3.md §9 row 10: the commented-out "old 7e3 decode" of Halo 3's render_target.fx, from
//    its
// description in docs/evidence/halo3.md §1.4: b = round(v*1023), e = floor(b/128), m = b - 128e,
// value = (min(e,1) + m/128) * 2^(max(e,1) - 8), which is the native 7e3 value / 32.
double HaloOld7e3Decode(double v) {
  const double b = std::round(v * 1023.0);
  const double e = std::floor(b / 128.0);
  const double m = b - 128.0 * e;
  return (std::min(e, 1.0) + m / 128.0) * std::exp2(std::max(e, 1.0) - 8.0);
}

TEST(HaloOld7e3, RowTenVectors) {
  // v is what a 10-bit unorm texture returns for the code (code / 1023).
  const std::array<std::pair<uint32_t, double>, 5> vectors = {
      {{1, 6.1035e-5}, {127, 0.0077515}, {128, 0.0078125}, {256, 0.015625}, {1023, 0.99609375}}};
  for (const auto& [code, expected] : vectors) {
    const double v = static_cast<double>(DecodeUnormF32Div(code, 10));
    EXPECT_NEAR(HaloOld7e3Decode(v), expected, expected * 1e-4)
        << code;  // the row prints 5 significant digits
  }
  EXPECT_EQ(HaloOld7e3Decode(static_cast<double>(DecodeUnormF32Div(1023, 10))), 0.99609375);
  // The cheap approximation beside it: (2^(7.75 v) - 1) / 214.2695 at v = 1 -> 0.99999992.
  EXPECT_NEAR((std::exp2(7.75) - 1.0) / 214.2695, 0.99999992, 5e-9);
}

TEST(HaloOld7e3, IsTheNative7e3ValueOverThirtyTwoForEveryCode) {
  for (uint32_t code = 0; code < 1024; ++code) {
    const double v = static_cast<double>(DecodeUnormF32Div(code, 10));
    ASSERT_EQ(HaloOld7e3Decode(v), static_cast<double>(Float7e3::FromBits(code).ToFloat()) / 32.0) << code;
  }
}

// =============================================================================================================
// 7. Render-target pixels (rt_pixel_codec.h), against an independent statement of docs/evidence/xenos.md §2's
// layout.

enum class Kind { kNone, kUnorm, kPwl, k7e3, kFixed16, kHalf, kF32 };
struct Field {
  Kind kind = Kind::kNone;
  int bits = 0;
  int shift = 0;
  int word = 0;  // 0 = low dword, 1 = high dword
};
struct Layout {
  ColorFormat format;
  std::array<Field, 4> rgba;
};

// docs/evidence/xenos.md §2 table: 8888 R0-7 G8-15 B16-23 A24-31; 2_10_10_10 R0-9 G10-19 B20-29 A30-31; 7e3
// (§1.1) the same with 7e3 RGB; 16_16 R0-15 G16-31; 64bpp: RG in dword 0, BA in dword 1; fp32 one channel per
// dword.
const std::array<Layout, 12> kLayouts = {{
    {ColorFormat::k_8_8_8_8,
     {{{Kind::kUnorm, 8, 0}, {Kind::kUnorm, 8, 8}, {Kind::kUnorm, 8, 16}, {Kind::kUnorm, 8, 24}}}},
    {ColorFormat::k_8_8_8_8_GAMMA,
     {{{Kind::kPwl, 8, 0}, {Kind::kPwl, 8, 8}, {Kind::kPwl, 8, 16}, {Kind::kUnorm, 8, 24}}}},
    {ColorFormat::k_2_10_10_10,
     {{{Kind::kUnorm, 10, 0}, {Kind::kUnorm, 10, 10}, {Kind::kUnorm, 10, 20}, {Kind::kUnorm, 2, 30}}}},
    {ColorFormat::k_2_10_10_10_FLOAT,
     {{{Kind::k7e3, 10, 0}, {Kind::k7e3, 10, 10}, {Kind::k7e3, 10, 20}, {Kind::kUnorm, 2, 30}}}},
    {ColorFormat::k_16_16, {{{Kind::kFixed16, 16, 0}, {Kind::kFixed16, 16, 16}, {}, {}}}},
    {ColorFormat::k_16_16_16_16,
     {{{Kind::kFixed16, 16, 0},
       {Kind::kFixed16, 16, 16},
       {Kind::kFixed16, 16, 0, 1},
       {Kind::kFixed16, 16, 16, 1}}}},
    {ColorFormat::k_16_16_FLOAT, {{{Kind::kHalf, 16, 0}, {Kind::kHalf, 16, 16}, {}, {}}}},
    {ColorFormat::k_16_16_16_16_FLOAT,
     {{{Kind::kHalf, 16, 0}, {Kind::kHalf, 16, 16}, {Kind::kHalf, 16, 0, 1}, {Kind::kHalf, 16, 16, 1}}}},
    {ColorFormat::k_2_10_10_10_AS_10_10_10_10,
     {{{Kind::kUnorm, 10, 0}, {Kind::kUnorm, 10, 10}, {Kind::kUnorm, 10, 20}, {Kind::kUnorm, 2, 30}}}},
    {ColorFormat::k_2_10_10_10_FLOAT_AS_16_16_16_16,
     {{{Kind::k7e3, 10, 0}, {Kind::k7e3, 10, 10}, {Kind::k7e3, 10, 20}, {Kind::kUnorm, 2, 30}}}},
    {ColorFormat::k_32_FLOAT, {{{Kind::kF32, 32, 0}, {}, {}, {}}}},
    {ColorFormat::k_32_32_FLOAT, {{{Kind::kF32, 32, 0}, {Kind::kF32, 32, 0, 1}, {}, {}}}},
}};

uint32_t FieldMask(int bits) { return bits >= 32 ? 0xFFFFFFFFu : (1u << bits) - 1u; }

float RefDecodeField(const Field& f, uint32_t code) {
  switch (f.kind) {
    case Kind::kNone:
      return 0.0f;
    case Kind::kUnorm:
      return ref::DecodeUnorm(code, f.bits);
    case Kind::kPwl:
      return ref::DecodePwlGamma(code);
    case Kind::k7e3:
      return ref::DecodeFloat7e3(code);
    case Kind::kFixed16:
      return ref::DecodeFixed16(code);
    case Kind::kHalf:
      return ref::DecodeXenosHalf(code);
    case Kind::kF32:
      return FloatOf(code);
  }
  return 0.0f;
}

// A random code the default encoder settings can produce (fixed16 0x8000, IEEE-range exponent-31 fp16 codes
// and NaN fp32 patterns are not).
uint32_t RandomReachableCode(const Field& f, SplitMix64& rng) {
  for (;;) {
    const uint32_t code = rng.Next32() & FieldMask(f.bits);
    if (f.kind == Kind::kFixed16 && code == 0x8000u) continue;
    if (f.kind == Kind::kHalf && ((code >> 10) & 0x1Fu) == 0x1Fu) continue;
    if (f.kind == Kind::kF32 && std::isnan(FloatOf(code))) continue;
    return code;
  }
}

TEST(PixelCodec, LayoutTableCoversEveryFormat) {
  for (std::size_t i = 0; i < kAllColorFormats.size(); ++i) {
    EXPECT_EQ(kLayouts[i].format, kAllColorFormats[i]);
    const bool is64 = kLayouts[i].rgba[2].word == 1 || kLayouts[i].rgba[1].word == 1;
    EXPECT_EQ(Traits(kLayouts[i].format).Is64bpp(), is64) << ColorFormatName(kLayouts[i].format);
  }
}

// Random reachable pixels: decode equals the per-field reference decode (bit for bit), missing channels are
// 0 colour / 1 alpha, and encode(decode(p)) == p. Junk in the unused high dword of 32bpp formats is ignored.
TEST(PixelCodec, EveryFormatDecodesFieldsAndRoundTrips) {
  SplitMix64 rng{42};
  for (const Layout& layout : kLayouts) {
    const bool is64 = Traits(layout.format).Is64bpp();
    for (int n = 0; n < 20000; ++n) {
      PackedPixel pixel;
      for (const Field& f : layout.rgba) {
        if (f.kind == Kind::kNone) continue;
        (f.word == 0 ? pixel.lo : pixel.hi) |= RandomReachableCode(f, rng) << f.shift;
      }
      PackedPixel with_junk = pixel;
      if (!is64) with_junk.hi = rng.Next32();
      const Float4 decoded = DecodePixel(layout.format, with_junk);
      for (std::size_t i = 0; i < 4; ++i) {
        const Field& f = layout.rgba[i];
        const float expected =
            f.kind == Kind::kNone
                ? (i == 3 ? 1.0f : 0.0f)
                : RefDecodeField(f, ((f.word == 0 ? pixel.lo : pixel.hi) >> f.shift) & FieldMask(f.bits));
        ASSERT_EQ(Bits(decoded[i]), Bits(expected)) << ColorFormatName(layout.format) << " channel " << i
                                                    << " lo " << std::hex << pixel.lo << " hi " << pixel.hi;
      }
      const PackedPixel encoded = EncodePixel(layout.format, decoded);
      ASSERT_EQ(encoded.lo, pixel.lo) << ColorFormatName(layout.format);
      ASSERT_EQ(encoded.hi, pixel.hi) << ColorFormatName(layout.format);
    }
  }
}

// One channel at a time at a value with a known code: the code lands in exactly that field.
TEST(PixelCodec, ChannelBitPositions) {
  auto value_and_code = [](const Field& f) -> std::pair<float, uint32_t> {
    switch (f.kind) {
      case Kind::kUnorm:
        return {1.0f, FieldMask(f.bits)};
      case Kind::kPwl:
        return {1.0f, 0xFFu};
      case Kind::k7e3:
        return {31.875f, 0x3FFu};
      case Kind::kFixed16:
        return {32.0f, 0x7FFFu};
      case Kind::kHalf:
        return {-2.0f, 0xC000u};
      case Kind::kF32:
        return {-1.5f, 0xBFC00000u};
      case Kind::kNone:
        break;
    }
    return {0.0f, 0u};
  };
  for (const Layout& layout : kLayouts) {
    for (std::size_t i = 0; i < 4; ++i) {
      const Field& f = layout.rgba[i];
      if (f.kind == Kind::kNone) continue;
      Float4 rgba = {0.0f, 0.0f, 0.0f, 0.0f};
      const auto [value, code] = value_and_code(f);
      rgba[i] = value;
      const PackedPixel packed = EncodePixel(layout.format, rgba);
      const uint32_t expected = code << f.shift;
      EXPECT_EQ(packed.lo, f.word == 0 ? expected : 0u) << ColorFormatName(layout.format) << " channel " << i;
      EXPECT_EQ(packed.hi, f.word == 1 ? expected : 0u) << ColorFormatName(layout.format) << " channel " << i;
    }
  }
  // Spelled out for the two layouts the evidence names explicitly.
  EXPECT_EQ(EncodePixel(ColorFormat::k_8_8_8_8, {1.0f, 0.0f, 0.0f, 0.0f}).lo, 0x000000FFu);
  EXPECT_EQ(EncodePixel(ColorFormat::k_8_8_8_8, {0.0f, 1.0f, 0.0f, 0.0f}).lo, 0x0000FF00u);
  EXPECT_EQ(EncodePixel(ColorFormat::k_8_8_8_8, {0.0f, 0.0f, 1.0f, 0.0f}).lo, 0x00FF0000u);
  EXPECT_EQ(EncodePixel(ColorFormat::k_8_8_8_8, {0.0f, 0.0f, 0.0f, 1.0f}).lo, 0xFF000000u);
  const PackedPixel wide = EncodePixel(ColorFormat::k_16_16_16_16, {1.0f, -1.0f, 32.0f, -32.0f});
  EXPECT_EQ(wide.lo, 0xFC000400u);  // R = 0x0400 (1.0) low half, G = 0xFC00 (-1.0) high half
  EXPECT_EQ(wide.hi, 0x80017FFFu);  // B = 0x7FFF (32) low half, A = 0x8001 (-32) high half
  const PackedPixel f16 = EncodePixel(ColorFormat::k_16_16_16_16_FLOAT, {1.0f, 2.0f, 0.5f, -1.0f});
  EXPECT_EQ(f16.lo, 0x40003C00u);
  EXPECT_EQ(f16.hi, 0xBC003800u);
  EXPECT_EQ(EncodePixel(ColorFormat::k_2_10_10_10_FLOAT, {1.0f, 2.0f, 0.25f, 1.0f}).lo,
            0x180u | (0x200u << 10) | (0x080u << 20) | (3u << 30));
  EXPECT_EQ(EncodePixel(ColorFormat::k_8_8_8_8_GAMMA, {0.5f, 0.18f, 1.0f, 0.5f}).lo,
            191u | (110u << 8) | (255u << 16) | (128u << 24));  // gamma RGB, linear alpha
}

TEST(PixelCodec, MissingChannelsDecodeAsZeroColourOneAlpha) {
  const PackedPixel all_ones{0xFFFFFFFFu, 0xFFFFFFFFu};
  const Float4 rg16 = DecodePixel(ColorFormat::k_16_16, all_ones);
  EXPECT_EQ(rg16[2], 0.0f);
  EXPECT_EQ(rg16[3], 1.0f);
  const Float4 rg16f = DecodePixel(ColorFormat::k_16_16_FLOAT, all_ones);
  EXPECT_EQ(rg16f[2], 0.0f);
  EXPECT_EQ(rg16f[3], 1.0f);
  const Float4 r32 = DecodePixel(ColorFormat::k_32_FLOAT, {Bits(5.0f), Bits(7.0f)});
  EXPECT_EQ(r32[0], 5.0f);
  EXPECT_EQ(r32[1], 0.0f);
  EXPECT_EQ(r32[2], 0.0f);
  EXPECT_EQ(r32[3], 1.0f);
  const Float4 rg32 = DecodePixel(ColorFormat::k_32_32_FLOAT, {Bits(5.0f), Bits(7.0f)});
  EXPECT_EQ(rg32[0], 5.0f);
  EXPECT_EQ(rg32[1], 7.0f);
  EXPECT_EQ(rg32[2], 0.0f);
  EXPECT_EQ(rg32[3], 1.0f);
}

TEST(PixelCodec, NanPolicy) {
  const Float4 nans = {kNan, -kNan, kNan, kNan};
  XenosUnknowns format_max;
  format_max.nan_policy = NanPolicy::kFormatMax;
  // Default kZero: NaN -> code 0 everywhere a clamp exists.
  EXPECT_EQ(EncodePixel(ColorFormat::k_8_8_8_8, nans), (PackedPixel{0u, 0u}));
  EXPECT_EQ(EncodePixel(ColorFormat::k_2_10_10_10_FLOAT, nans), (PackedPixel{0u, 0u}));
  EXPECT_EQ(EncodePixel(ColorFormat::k_16_16_16_16, nans), (PackedPixel{0u, 0u}));
  EXPECT_EQ(EncodePixel(ColorFormat::k_16_16_16_16_FLOAT, nans), (PackedPixel{0u, 0u}));
  // kFormatMax (Xenia's 2018 integer clamp): +NaN and -NaN -> the format's maximum code.
  EXPECT_EQ(EncodePixel(ColorFormat::k_8_8_8_8, nans, format_max).lo, 0xFFFFFFFFu);
  EXPECT_EQ(EncodePixel(ColorFormat::k_8_8_8_8_GAMMA, nans, format_max).lo, 0xFFFFFFFFu);
  EXPECT_EQ(EncodePixel(ColorFormat::k_2_10_10_10, nans, format_max).lo, 0xFFFFFFFFu);
  EXPECT_EQ(EncodePixel(ColorFormat::k_2_10_10_10_FLOAT, nans, format_max).lo,
            0xFFFFFFFFu);  // 0x3FF x3, alpha 3
  EXPECT_EQ(EncodePixel(ColorFormat::k_16_16_16_16, nans, format_max),
            (PackedPixel{0x7FFF7FFFu, 0x7FFF7FFFu}));
  EXPECT_EQ(EncodePixel(ColorFormat::k_16_16_16_16_FLOAT, nans, format_max),
            (PackedPixel{0x7BFF7BFFu, 0x7BFF7BFFu}));
  format_max.fp16_range = Fp16Range::kExtended131008;
  EXPECT_EQ(EncodePixel(ColorFormat::k_16_16_FLOAT, nans, format_max).lo, 0x7FFF7FFFu);
  // fp32 targets store raw bits under either policy.
  const PackedPixel raw =
      EncodePixel(ColorFormat::k_32_32_FLOAT, {FloatOf(0x7FC00001u), FloatOf(0xFFC00000u), 0, 0}, format_max);
  EXPECT_EQ(raw.lo, 0x7FC00001u);
  EXPECT_EQ(raw.hi, 0xFFC00000u);
}

TEST(PixelCodec, UnknownsSelectTheChannelEncoders) {
  XenosUnknowns exact;
  exact.float7e3_rounding = Float7e3Rounding::kExactRne;
  const float hair = 0x1p-10f * (1.0f + 0x1p-20f);
  EXPECT_EQ(EncodePixel(ColorFormat::k_2_10_10_10_FLOAT, {hair, 0, 0, 0}).lo, 0x000u);
  EXPECT_EQ(EncodePixel(ColorFormat::k_2_10_10_10_FLOAT, {hair, 0, 0, 0}, exact).lo, 0x001u);
  XenosUnknowns rtz;
  rtz.fp16_rounding = Fp16Rounding::kTowardZero;
  EXPECT_EQ(EncodePixel(ColorFormat::k_16_16_FLOAT, {1.0f + 3 * 0x1p-11f, 0, 0, 0}).lo, 0x3C02u);
  EXPECT_EQ(EncodePixel(ColorFormat::k_16_16_FLOAT, {1.0f + 3 * 0x1p-11f, 0, 0, 0}, rtz).lo, 0x3C01u);
}

// =============================================================================================================
// 8. The scalar-codec registry (scalar_codec.h) and depth packing (depth_stencil.h) dispatch to the right
// rule.

uint32_t RefEncodeScalar(ScalarCodec codec, float x, const XenosUnknowns& u) {
  switch (codec) {
    case ScalarCodec::k7e3:
      return ref::EncodeFloat7e3XeniaShiftThenRne(x);
    case ScalarCodec::k7e3Exact:
      return ref::EncodeFloat7e3ExactRne(x);
    case ScalarCodec::kUnorm2:
      return ref::EncodeUnormF32(x, 2);
    case ScalarCodec::kUnorm8:
      return ref::EncodeUnormF32(x, 8);
    case ScalarCodec::kPwlGamma8:
      return ref::EncodePwlGamma(x);
    case ScalarCodec::kUnorm10:
      return ref::EncodeUnormF32(x, 10);
    case ScalarCodec::kFixed16:
      return ref::EncodeFixed16(x);
    case ScalarCodec::kF16:
      return ref::EncodeXenosHalf(x, u.fp16_range, u.fp16_rounding);
    case ScalarCodec::kF32:
      return Bits(x);
    case ScalarCodec::kUnorm24:
      return ref::EncodeUnorm24(x);
    case ScalarCodec::k20e4:
      return ref::EncodeFloat20e4XeniaRne(x);
    case ScalarCodec::k20e4Trunc:
      return ref::EncodeFloat20e4XeniaTruncate(x);
  }
  return 0xDEADBEEFu;
}

float RefDecodeScalar(ScalarCodec codec, uint32_t code) {
  switch (codec) {
    case ScalarCodec::k7e3:
    case ScalarCodec::k7e3Exact:
      return ref::DecodeFloat7e3(code);
    case ScalarCodec::kUnorm2:
      return ref::DecodeUnorm(code, 2);
    case ScalarCodec::kUnorm8:
      return ref::DecodeUnorm(code, 8);
    case ScalarCodec::kPwlGamma8:
      return ref::DecodePwlGamma(code);
    case ScalarCodec::kUnorm10:
      return ref::DecodeUnorm(code, 10);
    case ScalarCodec::kFixed16:
      return ref::DecodeFixed16(code);
    case ScalarCodec::kF16:
      return ref::DecodeXenosHalf(code);
    case ScalarCodec::kF32:
      return FloatOf(code);
    case ScalarCodec::kUnorm24:
      return ref::DecodeUnorm24(code);
    case ScalarCodec::k20e4:
    case ScalarCodec::k20e4Trunc:
      return ref::DecodeFloat20e4(code);
  }
  return 0.0f;
}

TEST(ScalarCodecRegistry, EveryEntryDispatchesToItsRule) {
  XenosUnknowns extended_rtz;
  extended_rtz.fp16_range = Fp16Range::kExtended131008;
  extended_rtz.fp16_rounding = Fp16Rounding::kTowardZero;
  const std::vector<uint32_t> specials = test::SpecialPatterns();
  for (const ScalarCodecInfo& info : kScalarCodecs) {
    ASSERT_EQ(ParseScalarCodec(info.name), info.codec) << info.name;
    for (const XenosUnknowns& u : {XenosUnknowns{}, extended_rtz}) {
      const auto sampled = ComparePatterns(
          PatternSweep{65537u * 3u, 12345},
          [&](uint32_t bits) { return RefEncodeScalar(info.codec, FloatOf(bits), u); },
          [&](uint32_t bits) { return EncodeScalar(info.codec, FloatOf(bits), u); });
      EXPECT_TRUE(SweepPassed(sampled, info.name));
      const auto special = ComparePoints(
          specials, [&](uint32_t bits) { return RefEncodeScalar(info.codec, FloatOf(bits), u); },
          [&](uint32_t bits) { return EncodeScalar(info.codec, FloatOf(bits), u); });
      EXPECT_TRUE(SweepPassed(special, info.name));
    }
    const uint64_t codes = uint64_t{1} << info.code_bits;
    const uint64_t stride = codes > 0x10000u ? 251 : 1;
    const auto decode = test::CompareMaps((codes + stride - 1) / stride,
                                          [stride](uint64_t i) { return static_cast<uint32_t>(i * stride); },
                                          [&](uint32_t c) { return Bits(RefDecodeScalar(info.codec, c)); },
                                          [&](uint32_t c) { return Bits(DecodeScalar(info.codec, c)); });
    EXPECT_TRUE(SweepPassed(decode, info.name, InputKind::kCode));
  }
  EXPECT_FALSE(ParseScalarCodec("7e4").has_value());
  XenosUnknowns extended;
  extended.fp16_range = Fp16Range::kExtended131008;
  EXPECT_EQ(MaxNonNegativeCode(ScalarCodec::kF16), 0x7BFFu);
  EXPECT_EQ(MaxNonNegativeCode(ScalarCodec::kF16, extended), 0x7FFFu);
  EXPECT_EQ(MaxNonNegativeCode(ScalarCodec::kFixed16), 0x7FFFu);
  EXPECT_EQ(MaxNonNegativeCode(ScalarCodec::kF32), 0x7F7FFFFFu);
  EXPECT_EQ(MaxNonNegativeCode(ScalarCodec::k7e3), 0x3FFu);
  EXPECT_EQ(MaxNonNegativeCode(ScalarCodec::kUnorm2), 3u);
  EXPECT_EQ(MaxNonNegativeCode(ScalarCodec::k20e4), 0xFFFFFFu);
}

TEST(DepthStencil, EncodeSaturatesThenUsesTheFormatRule) {
  const auto sat = [](float z) { return static_cast<float>(ref::Saturate(z)); };
  const PatternSweep sweep{10007, 3};
  const auto d24 = ComparePatterns(
      sweep, [](uint32_t bits) { return ref::EncodeUnorm24(FloatOf(bits)); },
      [](uint32_t bits) {
        return EncodeDepth24(DepthFormat::kD24S8, FloatOf(bits), Depth20e4Rounding::kTruncate);
      });
  EXPECT_TRUE(SweepPassed(d24, "D24S8 depth"));
  const auto rne = ComparePatterns(
      sweep, [&](uint32_t bits) { return ref::EncodeFloat20e4XeniaRne(sat(FloatOf(bits))); },
      [](uint32_t bits) {
        return EncodeDepth24(DepthFormat::kD24FS8, FloatOf(bits), Depth20e4Rounding::kNearestEven);
      });
  EXPECT_TRUE(SweepPassed(rne, "D24FS8 depth RNE"));
  const auto trunc = ComparePatterns(
      sweep, [&](uint32_t bits) { return ref::EncodeFloat20e4XeniaTruncate(sat(FloatOf(bits))); },
      [](uint32_t bits) {
        return EncodeDepth24(DepthFormat::kD24FS8, FloatOf(bits), Depth20e4Rounding::kTruncate);
      });
  EXPECT_TRUE(SweepPassed(trunc, "D24FS8 depth truncate"));
  // Depth is saturated to [0, 1] first, so the [1, 2) half of 20e4 is unreachable from depth
  // (docs/evidence/xenos.md §3.2).
  EXPECT_EQ(EncodeDepth24(DepthFormat::kD24FS8, 1.5f, Depth20e4Rounding::kNearestEven), 0xF00000u);
  EXPECT_EQ(EncodeDepth24(DepthFormat::kD24FS8, kNan, Depth20e4Rounding::kNearestEven), 0u);
  EXPECT_EQ(EncodeDepth24(DepthFormat::kD24S8, 0.5f, Depth20e4Rounding::kNearestEven), 0x800000u);
  EXPECT_EQ(Bits(DecodeDepth24(DepthFormat::kD24S8, 0x800000)), 0x3F000001u);
  EXPECT_EQ(DecodeDepth24(DepthFormat::kD24FS8, 0xF00000), 1.0f);
  EXPECT_EQ(PackDepthStencil(0xABCDEF, 0x12), 0xABCDEF12u);
  EXPECT_EQ(PackDepthStencil(0x1ABCDEF, 0x312), 0xABCDEF12u);
  EXPECT_EQ(DepthBitsOf(0xABCDEF12u), 0xABCDEFu);
  EXPECT_EQ(StencilOf(0xABCDEF12u), 0x12u);
}

}  // namespace
}  // namespace xs
