// `xenoscope encode` / `decode` run as a user would: arguments, stdin, the output format and the errors.
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "tests/cli/run_cli.h"
#include "xenos_formats/float7e3.h"

namespace xs::test {
namespace {

TEST(EncodeCli, PrintsInputAsGivenThenTheHexCode) {
  const CliResult r = RunCli("encode --codec 7e3 1.0 0x1.8p+0 -0 nan inf -1 0.1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // docs/evidence/xenos.md §7: 1.0 -> 0x180, 1.5 -> 0x1C0, -0.0/NaN/-1 -> 0, +Inf -> 0x3FF, 0.1 -> 0x033.
  EXPECT_EQ(r.out, "1.0 0x180\n0x1.8p+0 0x1C0\n-0 0x000\nnan 0x000\ninf 0x3FF\n-1 0x000\n0.1 0x033\n");
  EXPECT_TRUE(r.err.empty());
}

TEST(EncodeCli, EveryCodecHasItsWidth) {
  EXPECT_EQ(RunCli("encode --codec 20e4 1").out, "1 0xF00000\n");
  EXPECT_EQ(RunCli("encode --codec 20e4-trunc 0.1").out, "0.1 0xB99999\n");
  EXPECT_EQ(RunCli("encode --codec 20e4 0.1").out, "0.1 0xB9999A\n");
  EXPECT_EQ(RunCli("encode --codec unorm24 0.5").out, "0.5 0x800000\n");
  EXPECT_EQ(RunCli("encode --codec fixed16 -32").out, "-32 0x8001\n");
  EXPECT_EQ(RunCli("encode --codec pwl-gamma8 0.5").out, "0.5 0xBF\n");  // 191
  EXPECT_EQ(RunCli("encode --codec unorm2 0.5").out, "0.5 0x2\n");
  EXPECT_EQ(RunCli("encode --codec f32 -0").out, "-0 0x80000000\n");
  EXPECT_EQ(RunCli("encode --codec f16 1e9").out, "1e9 0x7BFF\n");
  EXPECT_EQ(RunCli("encode --codec f16 --fp16-range extended 1e9").out, "1e9 0x7FFF\n");
  EXPECT_EQ(RunCli("encode --codec 7e3-exact 0x1.00001p-10").out, "0x1.00001p-10 0x001\n");
  EXPECT_EQ(RunCli("encode --codec 7e3 0x1.00001p-10").out, "0x1.00001p-10 0x000\n");
}

TEST(DecodeCli, PrintsCodeFloatBitsAndValue) {
  const CliResult r = RunCli("decode --codec 7e3 0x3FF 0x180 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "0x3FF 0x41FF0000 31.875\n0x180 0x3F800000 1\n0x001 0x3B000000 0.001953125\n");
  EXPECT_EQ(RunCli("decode --codec unorm24 0x800000").out, "0x800000 0x3F000001 0.50000006\n");
  EXPECT_EQ(RunCli("decode --codec f16 0x7FFF").out, "0x7FFF 0x47FFE000 131008\n");  // no Inf on Xenos
}

TEST(DecodeCli, StdinCarriesManyCodesAndSkipsBlankLines) {
  std::ostringstream in;
  for (uint32_t c = 0; c < 1024; ++c) in << c << "\n\n";
  const CliResult r = RunCli("decode --codec 7e3", in.str());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream lines(r.out);
  std::string code, bits, value;
  uint32_t expected_code = 0;
  while (lines >> code >> bits >> value) {
    const float decoded = formats::Float7e3::FromBits(expected_code).ToFloat();
    EXPECT_EQ(std::stoul(code, nullptr, 16), expected_code);
    EXPECT_EQ(std::stoul(bits, nullptr, 16), std::bit_cast<uint32_t>(decoded));
    ++expected_code;
  }
  EXPECT_EQ(expected_code, 1024u);
}

TEST(EncodeCli, StdinRoundTripsThroughDecode) {
  std::ostringstream in;
  for (uint32_t c = 0; c < 1024; ++c) in << std::hexfloat << formats::Float7e3::FromBits(c).ToFloat() << "\n";
  const CliResult r = RunCli("encode --codec 7e3", in.str());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream lines(r.out);
  std::string input, code;
  uint32_t expected = 0;
  while (lines >> input >> code) EXPECT_EQ(std::stoul(code, nullptr, 16), expected++) << input;
  EXPECT_EQ(expected, 1024u);
}

void ExpectOneLineError(const CliResult& r, const std::string& fragment) {
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
  EXPECT_NE(r.err.find(fragment), std::string::npos) << r.err;
}

TEST(CodecCliErrors, BadInputIsOneLineNamingTheInputAndNoPartialOutput) {
  ExpectOneLineError(RunCli("encode --codec nosuch 1"), "unknown codec 'nosuch'");
  ExpectOneLineError(RunCli("encode --codec 7e3 1 2 banana"), "argument 3: not a number: 'banana'");
  ExpectOneLineError(RunCli("encode --codec 7e3", "1\n2\nx\n"), "stdin line 3");
  ExpectOneLineError(RunCli("decode --codec 7e3 0x400"), "does not fit in 10 bits");
  ExpectOneLineError(RunCli("decode --codec unorm8 -1"), "'-1'");
  EXPECT_NE(RunCli("encode 1").exit_code, 0);  // --codec is required
}

}  // namespace
}  // namespace xs::test
