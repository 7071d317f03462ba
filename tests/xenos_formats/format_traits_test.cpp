// The traits table against the format table of docs/evidence/xenos.md §2, written out independently here.
#include "xenos_formats/format_traits.h"

#include <gtest/gtest.h>

#include <set>

namespace xs::formats {
namespace {

TEST(FormatTraits, SixtyFourBitFormatsAreExactlyTheXeniaList) {
  // xenos.h IsColorRenderTargetFormat64bpp: 16_16_16_16, 16_16_16_16_FLOAT, 32_32_FLOAT.
  const std::set<ColorFormat> wide = {ColorFormat::k_16_16_16_16, ColorFormat::k_16_16_16_16_FLOAT,
                                      ColorFormat::k_32_32_FLOAT};
  for (ColorFormat f : kAllColorFormats) {
    EXPECT_EQ(Traits(f).Is64bpp(), wide.count(f) == 1) << ColorFormatName(f);
    EXPECT_EQ(Traits(f).BytesPerPixel(), wide.count(f) ? 8u : 4u);
  }
}

TEST(FormatTraits, FloatTargetsCannotBlendOthersCan) {
  const std::set<ColorFormat> unblendable = {ColorFormat::k_16_16_FLOAT, ColorFormat::k_16_16_16_16_FLOAT,
                                             ColorFormat::k_32_FLOAT, ColorFormat::k_32_32_FLOAT};
  for (ColorFormat f : kAllColorFormats) EXPECT_EQ(Traits(f).Blendable(), unblendable.count(f) == 0);
}

TEST(FormatTraits, BlendRatesFollowTheXdkList) {
  EXPECT_EQ(Traits(ColorFormat::k_8_8_8_8).blend_rate_add, BlendRate::kFull);
  EXPECT_EQ(Traits(ColorFormat::k_2_10_10_10_FLOAT).blend_rate_add, BlendRate::kFull);  // add-only full rate
  EXPECT_EQ(Traits(ColorFormat::k_2_10_10_10_FLOAT).blend_rate_other, BlendRate::kHalf);  // others half rate
  EXPECT_EQ(Traits(ColorFormat::k_16_16_16_16).blend_rate_add, BlendRate::kHalf);         // 64bpp half rate
  EXPECT_EQ(Traits(ColorFormat::k_2_10_10_10_FLOAT_AS_16_16_16_16).blend_precision,
            BlendPrecisionModifier::kAs16_16_16_16);
}

TEST(FormatTraits, PrecisionVariantsShareTheirBaseStorage) {
  EXPECT_EQ(Traits(ColorFormat::k_2_10_10_10_AS_10_10_10_10).storage_format, ColorFormat::k_2_10_10_10);
  EXPECT_EQ(Traits(ColorFormat::k_2_10_10_10_FLOAT_AS_16_16_16_16).storage_format,
            ColorFormat::k_2_10_10_10_FLOAT);
  EXPECT_EQ(Traits(ColorFormat::k_8_8_8_8).storage_format, ColorFormat::k_8_8_8_8);
}

TEST(FormatTraits, EnumeratorsKeepTheHardwareNumbers) {
  EXPECT_EQ(static_cast<int>(ColorFormat::k_2_10_10_10_FLOAT), 3);
  EXPECT_EQ(static_cast<int>(ColorFormat::k_2_10_10_10_FLOAT_AS_16_16_16_16), 12);
  EXPECT_EQ(static_cast<int>(ColorFormat::k_32_32_FLOAT), 15);
  EXPECT_EQ(static_cast<int>(DepthFormat::kD24FS8), 1);
}

TEST(FormatTraits, RangesMatchTheClampRanges) {
  EXPECT_EQ(Traits(ColorFormat::k_2_10_10_10_FLOAT).rgb_max, 31.875f);
  EXPECT_EQ(Traits(ColorFormat::k_16_16).rgb_min, -32.0f);
  EXPECT_EQ(Traits(ColorFormat::k_16_16_16_16_FLOAT).rgb_max, 65504.0f);
}

TEST(ColorFormatNames, HardwareSpellingsAndAliasesParse) {
  for (ColorFormat f : kAllColorFormats) {
    EXPECT_EQ(ParseColorFormat(ColorFormatName(f)), f);
    EXPECT_EQ(ParseColorFormat("k_" + std::string(ColorFormatName(f))), f);
  }
  EXPECT_EQ(ParseColorFormat("K_2_10_10_10_FLOAT"), ColorFormat::k_2_10_10_10_FLOAT);
  EXPECT_EQ(ParseColorFormat("7e3"), ColorFormat::k_2_10_10_10_FLOAT);
  EXPECT_EQ(ParseColorFormat("16f"), ColorFormat::k_16_16_16_16_FLOAT);
  EXPECT_EQ(ParseColorFormat("8888"), ColorFormat::k_8_8_8_8);
  EXPECT_FALSE(ParseColorFormat("9_9_9_9"));
  EXPECT_EQ(ParseDepthFormat("D24FS8"), DepthFormat::kD24FS8);
  EXPECT_FALSE(ParseDepthFormat("d32"));
}

}  // namespace
}  // namespace xs::formats
