// `xenoscope report DIR`: rebuilds report.html of a compare folder (byte-identical to what compare wrote);
// a missing folder, a folder that is not a compare folder and a corrupt raw file are one-line errors with
// exit status 2 that leave report.html as it was.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/cli/cli_fixtures.h"
#include "tests/cli/run_cli.h"

namespace xs::test {
namespace {

namespace fs = std::filesystem;

class ReportCli : public TempFolderTest {};

void ExpectBadInput(const CliResult& r, const std::string& needle) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_EQ(r.err.rfind("xenoscope report: ", 0), 0u) << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
}

TEST_F(ReportCli, RebuildsTheReportAndRefusesBadFolders) {
  Write("quad.gltf", QuadGltf("[0.8, 0.5, 0.2, 1.0]"));
  const CliResult made = RunCli("compare " + Path("quad.gltf") + " --out " + Path("out") +
                                " --schemes 8bit,dual --width 48 --height 32 --threads 2 --prt-strata 2");
  ASSERT_EQ(made.exit_code, 0) << made.err;
  const std::string html = ReadWhole(Path("out/report.html"));
  ASSERT_GT(html.size(), 1000u);
  ASSERT_TRUE(fs::is_regular_file(Path("out/raw/index.json")));
  ASSERT_TRUE(fs::is_regular_file(Path("out/raw/dual8+8.rt1.bin")));
  fs::remove(Path("out/report.html"));
  const CliResult rebuilt = RunCli("report " + Path("out"));
  EXPECT_EQ(rebuilt.exit_code, 0) << rebuilt.err;
  EXPECT_NE(rebuilt.out.find("report.html"), std::string::npos);
  EXPECT_EQ(ReadWhole(Path("out/report.html")), html);

  ExpectBadInput(RunCli("report " + Path("nothing")), "no such folder");
  fs::create_directories(Path("plain"));
  ExpectBadInput(RunCli("report " + Path("plain")), "not a xenoscope compare folder");
  {
    std::fstream f(Path("out/raw/8bit.rt0.bin"), std::ios::in | std::ios::out | std::ios::binary);
    f.seekg(10);
    const char byte = static_cast<char>(f.get());
    f.seekp(10);
    f.put(static_cast<char>(~byte));  // a changed byte, whatever it was
  }
  ExpectBadInput(RunCli("report " + Path("out")), "corrupt raw file");
  EXPECT_EQ(ReadWhole(Path("out/report.html")), html);  // left as it was
}

}  // namespace
}  // namespace xs::test
