#include <gtest/gtest.h>

#include <string>

#include "tests/cli/run_cli.h"

namespace xs::test {
namespace {

TEST(Cli, UnknownCommandIsAOneLineErrorAndNonZero) {
  const CliResult r = RunCli("no-such-command");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_TRUE(r.out.empty());
  EXPECT_FALSE(r.err.empty());
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
}

void ExpectOneLine(const CliResult& r, int exit_code, const std::string& needle) {
  EXPECT_EQ(r.exit_code, exit_code) << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
  EXPECT_EQ(r.err.rfind("xenoscope ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
}

// golden exits as idiff does (README "Exit codes"): 4 for a file error — a missing manifest, or a --junit
// file whose folder is not there, found before any case renders — and 2 (every command's code for a
// command-line error) for a bad option.
TEST(Cli, GoldenFileErrorsExitFourAndCommandLineErrorsTwo) {
  ExpectOneLine(RunCli("golden verify /nonexistent/manifest.json"), 4, "/nonexistent/manifest.json");
  ExpectOneLine(RunCli("golden verify /nonexistent/manifest.json --junit /nonexistent/folder/junit.xml"), 4,
                "--junit '/nonexistent/folder/junit.xml': no folder '/nonexistent/folder'");
  ExpectOneLine(RunCli("golden verify /nonexistent/manifest.json --threads 999"), 2, "--threads");
  ExpectOneLine(RunCli("golden check /nonexistent/manifest.json"), 2, "verify,update");
}

}  // namespace
}  // namespace xs::test
