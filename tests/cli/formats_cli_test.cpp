#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tests/cli/run_cli.h"

namespace xs::test {
namespace {

TEST(FormatsCli, TextListsEveryFormatAndScheme) {
  const CliResult r = RunCli("formats");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* name : {"8_8_8_8_gamma", "2_10_10_10_float_as_16_16_16_16", "32_32_float", "d24fs8",
                           "dual8+10", "16bit", "fp32"}) {
    EXPECT_NE(r.out.find(name), std::string::npos) << name;
  }
}

TEST(FormatsCli, JsonCarriesTraitsAndTheExposureTableBesideTheTalk) {
  const CliResult r = RunCli("formats --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["formats"].size(), 12u);
  ASSERT_EQ(j["depth_formats"].size(), 2u);
  ASSERT_EQ(j["exposure_range"].size(), 8u);
  for (const auto& f : j["formats"]) {
    if (f["name"] == "16_16_16_16_float") {
      EXPECT_EQ(f["bits_per_pixel"], 64);
      EXPECT_EQ(f["blendable"], false);
    }
  }
  for (const auto& row : j["exposure_range"]) {
    if (row["scheme"] == "7e3") {
      EXPECT_NEAR(row["stops"].get<double>(), 3.0, 0.15);
      EXPECT_EQ(row["talk_stops"], 3.0);
    }
  }
}

TEST(FormatsCli, OptionsAreChecked) {
  EXPECT_EQ(RunCli("formats --threshold 0").exit_code, 2);
  EXPECT_EQ(RunCli("formats --fp16-range huge").exit_code, 2);
  const nlohmann::json j = nlohmann::json::parse(RunCli("formats --json --fp16-range extended").out);
  EXPECT_EQ(j["unknowns"]["fp16_range"], "extended");
}

}  // namespace
}  // namespace xs::test
