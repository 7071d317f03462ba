// `xenoscope edram`: the examples in text and JSON, and every input error (one line on stderr
// starting "xenoscope edram: ", exit status 2, nothing on stdout).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "tests/cli/run_cli.h"

namespace xs::test {
namespace {

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

nlohmann::json RunJson(const std::string& args) {
  const CliResult r = RunCli(args + " --json");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  return nlohmann::json::parse(r.out);
}

TEST(EdramCli, Halo3SetFitsAsText) {
  const CliResult r = RunCli("edram --width 1152 --height 640 --color 8888,7e3 --depth d24s8");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty());
  EXPECT_TRUE(Contains(r.out, "color0")) << r.out;
  EXPECT_TRUE(Contains(r.out, "color1")) << r.out;
  EXPECT_TRUE(Contains(r.out, "depth")) << r.out;
  EXPECT_TRUE(Contains(r.out, "8_8_8_8")) << r.out;
  EXPECT_TRUE(Contains(r.out, "2_10_10_10_float")) << r.out;
  EXPECT_TRUE(Contains(r.out, "d24s8")) << r.out;
  EXPECT_TRUE(Contains(r.out, "total: 1800 of 2048 tiles")) << r.out;
  EXPECT_TRUE(Contains(r.out, "fits: yes")) << r.out;
  EXPECT_TRUE(Contains(r.out, "1 band, band height 640 px")) << r.out;
}

TEST(EdramCli, Halo3SetFitsAsJson) {
  const nlohmann::json j =
      RunJson("edram --width 1152 --height 640 --color 8_8_8_8,2_10_10_10_float --depth d24s8");
  EXPECT_EQ(j["width_px"], 1152);
  EXPECT_EQ(j["height_px"], 640);
  EXPECT_EQ(j["msaa_samples"], 1);
  EXPECT_EQ(j["total_tiles"], 1800);
  EXPECT_EQ(j["edram_tiles"], 2048);
  EXPECT_EQ(j["fits"], true);
  ASSERT_EQ(j["surfaces"].size(), 3u);
  const char* names[] = {"color0", "color1", "depth"};
  const char* formats[] = {"8_8_8_8", "2_10_10_10_float", "d24s8"};
  const int bases[] = {0, 600, 1200};
  for (int i = 0; i < 3; ++i) {
    const nlohmann::json& s = j["surfaces"][i];
    EXPECT_EQ(s["name"], names[i]);
    EXPECT_EQ(s["format"], formats[i]);
    EXPECT_EQ(s["bytes_per_pixel"], 4);
    EXPECT_EQ(s["pitch_tiles"], 15);
    EXPECT_EQ(s["tiles"], 600);
    EXPECT_EQ(s["base_tiles"], bases[i]);
  }
  EXPECT_EQ(j["predicated_tiling"]["band_count"], 1);
  EXPECT_EQ(j["predicated_tiling"]["band_height_px"], 640);
}

TEST(EdramCli, SameSetAt720pNeedsTwoPassesAsText) {
  const CliResult r = RunCli("edram --width 1280 --height 720 --color 8888,7e3 --depth d24s8");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(Contains(r.out, "total: 2160 of 2048 tiles")) << r.out;
  EXPECT_TRUE(Contains(r.out, "fits: no")) << r.out;
  EXPECT_TRUE(Contains(r.out, "2 bands, band height 672 px")) << r.out;
}

TEST(EdramCli, SameSetAt720pNeedsTwoBandsAsJson) {
  const nlohmann::json j = RunJson("edram --width 1280 --height 720 --color 8888,7e3 --depth d24s8");
  EXPECT_EQ(j["total_tiles"], 2160);
  EXPECT_EQ(j["fits"], false);
  EXPECT_EQ(j["predicated_tiling"]["possible"], true);
  EXPECT_EQ(j["predicated_tiling"]["band_count"], 2);
  EXPECT_EQ(j["predicated_tiling"]["band_height_px"], 672);
  ASSERT_EQ(j["predicated_tiling"]["bands"].size(), 2u);
  EXPECT_EQ(j["predicated_tiling"]["bands"][1]["y_end_px"], 720);
}

TEST(EdramCli, Msaa4xColourAloneAt720p) {
  const CliResult r = RunCli("edram --width 1280 --height 720 --msaa 4 --color 8888");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(Contains(r.out, "total: 2880 of 2048 tiles")) << r.out;
  EXPECT_TRUE(Contains(r.out, "fits: no")) << r.out;
  EXPECT_TRUE(Contains(r.out, "2 bands")) << r.out;
  const nlohmann::json j = RunJson("edram --width 1280 --height 720 --msaa 4 --color 8888");
  EXPECT_EQ(j["msaa_samples"], 4);
  EXPECT_EQ(j["surfaces"][0]["tiles"], 2880);
  EXPECT_EQ(j["surfaces"][0]["pitch_tiles"], 32);
  EXPECT_EQ(j["predicated_tiling"]["band_count"], 2);
  EXPECT_EQ(j["predicated_tiling"]["band_height_px"], 512);
}

TEST(EdramCli, SixtyFourBitFormatAndAliases) {
  const nlohmann::json j = RunJson("edram --width 1280 --height 720 --color 16f --depth d24fs8");
  ASSERT_EQ(j["surfaces"].size(), 2u);
  EXPECT_EQ(j["surfaces"][0]["format"], "16_16_16_16_float");
  EXPECT_EQ(j["surfaces"][0]["bytes_per_pixel"], 8);
  EXPECT_EQ(j["surfaces"][0]["tiles"], 1440);
  EXPECT_EQ(j["surfaces"][1]["format"], "d24fs8");
  EXPECT_EQ(j["total_tiles"], 2160);
}

void ExpectInputError(const std::string& args, const std::string& must_mention) {
  SCOPED_TRACE(args);
  const CliResult r = RunCli(args);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_EQ(r.err.rfind("xenoscope edram: ", 0), 0u) << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
  EXPECT_TRUE(Contains(r.err, must_mention)) << r.err;
}

TEST(EdramCli, UnknownColourFormatListsTheAcceptedNames) {
  ExpectInputError("edram --width 1280 --height 720 --color 8888,bogus", "'bogus'");
  const CliResult r = RunCli("edram --width 1280 --height 720 --color bogus");
  EXPECT_TRUE(Contains(r.err, "8_8_8_8")) << r.err;
  EXPECT_TRUE(Contains(r.err, "2_10_10_10_float")) << r.err;
  EXPECT_TRUE(Contains(r.err, "16_16_16_16_float")) << r.err;
  EXPECT_TRUE(Contains(r.err, "7e3")) << r.err;
}

TEST(EdramCli, UnknownDepthFormat) {
  ExpectInputError("edram --width 1280 --height 720 --color 8888 --depth d32", "'d32'");
  EXPECT_TRUE(Contains(RunCli("edram --width 1280 --height 720 --color 8888 --depth d32").err, "d24fs8"));
}

TEST(EdramCli, WidthAndHeightOutOfRange) {
  ExpectInputError("edram --width 0 --height 720 --color 8888", "--width");
  ExpectInputError("edram --width 8193 --height 720 --color 8888", "'8193'");
  ExpectInputError("edram --width wide --height 720 --color 8888", "--width");
  ExpectInputError("edram --width 1280 --height 0 --color 8888", "--height");
  ExpectInputError("edram --width 1280 --height 9000 --color 8888", "'9000'");
}

TEST(EdramCli, LargestSizeIsAccepted) {
  const CliResult r = RunCli("edram --width 8192 --height 8192 --msaa 4 --color 8888");
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

TEST(EdramCli, MoreThanFourColourTargets) {
  ExpectInputError("edram --width 1280 --height 720 --color 8888,8888,8888,8888,8888", "--color");
}

TEST(EdramCli, MsaaMustBeOneTwoOrFour) {
  ExpectInputError("edram --width 1280 --height 720 --msaa 3 --color 8888", "--msaa");
  ExpectInputError("edram --width 1280 --height 720 --msaa 8 --color 8888", "'8'");
  ExpectInputError("edram --width 1280 --height 720 --msaa 0 --color 8888", "'0'");
}

}  // namespace
}  // namespace xs::test
