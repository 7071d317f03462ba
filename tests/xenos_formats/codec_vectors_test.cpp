// The codecs' test vectors (docs/evidence/xenos.md §7, checked against the implementation AND the
// reference of reference_codecs.h) and Halo 3's old 7e3 decode (docs/evidence/halo3.md §9 row 10).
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

}  // namespace
}  // namespace xs::formats
