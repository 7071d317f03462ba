// `xenoscope bench`'s whole-frame cases (cli/bench_frame.h): listed, and one of them runs. No timings are
// checked (they belong in docs/benchmarks.md).
#include <gtest/gtest.h>

#include <string>

#include "tests/cli/run_cli.h"

namespace xs::cli {
namespace {

TEST(BenchFrameCli, ListNamesOneFrameCasePerScheme) {
  const test::CliResult r = test::RunCli("bench --list");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* scheme : {"fp32", "16f", "7e3", "10bit", "8bit", "16bit", "dual8+8", "dual8+10"})
    EXPECT_NE(r.out.find(std::string("\nframe_hangar_") + scheme + "\n"), std::string::npos) << scheme;
  EXPECT_NE(r.out.find("fill_rgba8\n"), std::string::npos);  // the raster cases are still there
}

TEST(BenchFrameCli, OneFrameOfOneSchemePreparesOnceAndPrintsTheCaseLine) {
  const test::CliResult r = test::RunCli("bench --only frame_hangar_7e3 --frames 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("prepare=hangar seconds=", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("\ncase=frame_hangar_7e3 frames=1 seconds="), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("case=frame_hangar_16f"), std::string::npos) << r.out;  // --only
  EXPECT_EQ(r.out.find("case=fill_"), std::string::npos) << r.out;
}

TEST(BenchFrameCli, AnUnknownFrameCaseIsAnError) {
  const test::CliResult r = test::RunCli("bench --only frame_hangar_9e9");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown case 'frame_hangar_9e9'"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");
}

}  // namespace
}  // namespace xs::cli
