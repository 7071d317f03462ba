#include "core/parse_number.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>

namespace xs::core {
namespace {

uint32_t Bits(float v) { return std::bit_cast<uint32_t>(v); }

TEST(ParseFloatInput, AcceptsDecimalHexFloatAndSpecials) {
  EXPECT_EQ(Bits(ParseFloatInput("0.5").value()), 0x3F000000u);
  EXPECT_EQ(Bits(ParseFloatInput(" 0x1.8p+0 ").value()), 0x3FC00000u);
  EXPECT_EQ(Bits(ParseFloatInput("-0").value()), 0x80000000u);
  EXPECT_EQ(Bits(ParseFloatInput("inf").value()), 0x7F800000u);
  EXPECT_EQ(Bits(ParseFloatInput("-INF").value()), 0xFF800000u);
  EXPECT_TRUE(std::isnan(ParseFloatInput("NaN").value()));
  EXPECT_EQ(Bits(ParseFloatInput("1e-3").value()), Bits(1e-3f));
  // 0.1 must round once, to nearest even, straight to binary32 (not via double): 0x3DCCCCCD.
  EXPECT_EQ(Bits(ParseFloatInput("0.1").value()), 0x3DCCCCCDu);
}

TEST(ParseFloatInput, RejectsGarbageWithTheInputInTheMessage) {
  for (const char* bad : {"", "abc", "1.0x", "0.5 0.5", "--1"}) {
    const auto result = ParseFloatInput(bad);
    ASSERT_FALSE(result.has_value()) << bad;
  }
  EXPECT_NE(ParseFloatInput("hello").error().message.find("'hello'"), std::string::npos);
}

TEST(ParseCodeInput, HexDecimalAndWidth) {
  EXPECT_EQ(ParseCodeInput("0x3FF", 10).value(), 0x3FFu);
  EXPECT_EQ(ParseCodeInput("1023", 10).value(), 1023u);
  EXPECT_FALSE(ParseCodeInput("0x400", 10).has_value());
  EXPECT_FALSE(ParseCodeInput("0xFFFFFFFFF", 32).has_value());
  EXPECT_EQ(ParseCodeInput("0xFFFFFFFF", 32).value(), 0xFFFFFFFFu);
  EXPECT_FALSE(ParseCodeInput("12g", 16).has_value());
  EXPECT_FALSE(ParseCodeInput("-1", 16).has_value());
}

}  // namespace
}  // namespace xs::core
