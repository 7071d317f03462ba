// Render-target pixels (rt_pixel_codec.h) against an independent statement of docs/evidence/xenos.md §2's
// layout, the scalar-codec registry and the depth packing.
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
}  // namespace xs::formats
