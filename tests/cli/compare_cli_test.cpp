// `xenoscope compare`: input errors (one line on stderr starting "xenoscope compare: " naming the input, exit
// status 2, nothing on stdout, no output folder), --json on a small hangar, the table of a glTF file and
// replacing our own folder (said on stderr), refusing a foreign one unless --force.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tests/cli/cli_fixtures.h"
#include "tests/cli/run_cli.h"

namespace xs::test {
namespace {

namespace fs = std::filesystem;

class CompareCli : public TempFolderTest {
 protected:
  void SetUp() override {
    TempFolderTest::SetUp();
    Write("quad.gltf", QuadGltf("[0.8, 0.5, 0.2, 1.0]"));
  }
  // A small, quick run into `folder` with fp32 and 8bit, of the hangar or (quicker to prepare) the quad file.
  std::string Small(const std::string& folder, const std::string& scene = "hangar") const {
    return "compare " + scene + " --out " + Path(folder) +
           " --schemes 8bit --width 64 --height 36 --threads 2 --prt-strata 2";
  }
  std::string QuadPath() const { return Path("quad.gltf"); }
};

bool OneLine(const std::string& text) {
  return !text.empty() && text.back() == '\n' && text.find('\n') == text.size() - 1;
}

void ExpectInputError(const CliResult& r, const std::string& part) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(OneLine(r.err)) << r.err;
  EXPECT_EQ(r.err.rfind("xenoscope compare: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find(part), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

const std::vector<std::string> kSmallFiles = {
    ".xenoscope-compare", "8bit.exr", "8bit.png",    "8bit_error.png", "fp32.exr",    "fp32.png",
    "fp32_error.png",     "raw",      "report.html", "summary.csv",    "summary.json"};

TEST_F(CompareCli, InputErrorsAreOneLineExitTwoAndCreateNoFolder) {
  const std::string out = " --out " + Path("out");
  ExpectInputError(RunCli("compare hangar --schemes 7e3,bogus" + out), "unknown scheme 'bogus'");
  ExpectInputError(RunCli("compare hangar --schemes 7e3,7e3" + out), "'7e3' twice");
  ExpectInputError(RunCli("compare nosuchscene" + out), "unknown scene 'nosuchscene'");
  ExpectInputError(RunCli("compare " + Path("missing.gltf") + out), "cannot load '" + Path("missing.gltf"));
  ExpectInputError(RunCli("compare hangar --exposure bright" + out), "--exposure 'bright'");
  ExpectInputError(RunCli("compare hangar --exposure inf" + out), "--exposure 'inf'");
  ExpectInputError(RunCli("compare hangar --msaa 3" + out), "--msaa");
  ExpectInputError(RunCli("compare hangar --out " + Path("no/such/out")), "no folder");
  EXPECT_EQ(Files(), std::vector<std::string>{"quad.gltf"});
  for (const char* args :
       {" --width 0", " --height 9000", " --threads -2", " --float-blend maybe", " --prt-strata 65"}) {
    const CliResult r = RunCli("compare hangar" + out + args);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_TRUE(OneLine(r.err)) << args << ": " << r.err;
  }
  EXPECT_EQ(Files(), std::vector<std::string>{"quad.gltf"});
}

TEST_F(CompareCli, JsonOnTheHangar) {
  const CliResult json = RunCli(Small("out") + " --json");
  ASSERT_EQ(json.exit_code, 0) << json.err;
  EXPECT_TRUE(json.err.empty()) << json.err;  // piped: no progress
  const nlohmann::json summary = nlohmann::json::parse(json.out);
  EXPECT_EQ(summary["scene"], "hangar");
  EXPECT_EQ(summary["width"], 64);
  EXPECT_EQ(summary["exposure"], "auto");
  ASSERT_EQ(summary["schemes"].size(), 2u);
  EXPECT_EQ(summary["schemes"][0]["name"], "fp32");
  EXPECT_EQ(summary["schemes"][1]["name"], "8bit");
  EXPECT_EQ(summary["schemes"][0]["mean_relative_error"].get<double>(), 0.0);
  EXPECT_EQ(Files("out"), kSmallFiles);
  EXPECT_EQ(json.out, ReadWhole(Path("out/summary.json")));  // stdout of --json is summary.json
}

TEST_F(CompareCli, TableThenReplaceOurFolder) {
  const CliResult first = RunCli(Small("out", QuadPath()));
  ASSERT_EQ(first.exit_code, 0) << first.err;
  EXPECT_TRUE(first.err.empty()) << first.err;
  EXPECT_NE(first.out.find("mean rel err | max rel err | RGB dark | RGB bright | clipped % | blending"),
            std::string::npos)
      << first.out;
  EXPECT_NE(first.out.find("\nfp32 "), std::string::npos) << first.out;
  EXPECT_NE(first.out.find("\n8bit "), std::string::npos) << first.out;

  std::ofstream(Path("out/stale.txt")) << "old";
  const CliResult again = RunCli(Small("out", QuadPath()) + " --exposure -2");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_TRUE(OneLine(again.err)) << again.err;
  EXPECT_NE(again.err.find("replaced the earlier results in '" + Path("out") + "'"), std::string::npos)
      << again.err;
  EXPECT_NE(again.out.find("-2.000 stops (fixed)"), std::string::npos) << again.out;
  EXPECT_EQ(Files("out"), kSmallFiles);  // stale.txt went with the old folder
  EXPECT_EQ(Files(), (std::vector<std::string>{"out", "quad.gltf"}));
}

TEST_F(CompareCli, AForeignFolderNeedsForce) {
  fs::create_directory(Path("mine"));
  std::ofstream(Path("mine/notes.txt")) << "keep";
  ExpectInputError(RunCli(Small("mine", QuadPath())), "not made by xenoscope compare");
  EXPECT_EQ(Files("mine"), std::vector<std::string>{"notes.txt"});
  const CliResult forced = RunCli(Small("mine", QuadPath()) + " --force");
  ASSERT_EQ(forced.exit_code, 0) << forced.err;
  EXPECT_NE(forced.err.find("--force"), std::string::npos) << forced.err;
  EXPECT_EQ(Files("mine"), kSmallFiles);
  EXPECT_EQ(Files(), (std::vector<std::string>{"mine", "quad.gltf"}));
}

// A folder that cannot be created (the parent exists but refuses new entries, even to root): exit status 1.
TEST_F(CompareCli, AWriteFailureIsExitOne) {
  if (!fs::is_directory("/proc/self")) GTEST_SKIP() << "no /proc";
  const CliResult r =
      RunCli("compare " + QuadPath() + " --schemes 8bit --width 16 --height 16 --out /proc/xs-compare-out");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_TRUE(OneLine(r.err)) << r.err;
  EXPECT_EQ(r.err.rfind("xenoscope compare: cannot write '/proc/xs-compare-out': ", 0), 0u) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

}  // namespace
}  // namespace xs::test
