#include <gtest/gtest.h>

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

}  // namespace
}  // namespace xs::test
