// The lighting and view options of `render` and `compare` (cli/scene_options.h): bad values are one-line
// input errors naming the option, and compare prints each loader warning once.
#include <gtest/gtest.h>

#include <string>

#include "tests/cli/cli_fixtures.h"
#include "tests/cli/run_cli.h"

namespace xs::test {
namespace {

class SceneOptionsCli : public TempFolderTest {
 protected:
  void SetUp() override {
    TempFolderTest::SetUp();
    std::string gltf = QuadGltf("[0.8, 0.5, 0.2, 1.0]");
    gltf.replace(0, 1, R"({"extensionsUsed":["EXT_not_a_real_one"],)");
    Write("quad.gltf", gltf);
  }
  std::string Quad() const { return Path("quad.gltf"); }
};

size_t Count(const std::string& text, const std::string& part) {
  size_t n = 0;
  for (size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

void ExpectInputError(const CliResult& r, const std::string& part) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(Count(r.err, "\n"), 1u) << r.err;
  EXPECT_NE(r.err.find(part), std::string::npos) << r.err;
}

TEST_F(SceneOptionsCli, BadValuesAreOneLineInputErrors) {
  const std::string render =
      "render " + Quad() + " --width 32 --height 16 --prt-strata 1 --out " + Path("x.png");
  ExpectInputError(RunCli(render + " --envmap " + Path("missing.exr")), "missing.exr");
  ExpectInputError(RunCli(render + " --background 1,2"), "--background '1,2'");
  ExpectInputError(RunCli(render + " --camera 3"), "--camera '3'");
  ExpectInputError(RunCli(render + " --camera-orbit 10"), "--camera-orbit '10'");
  ExpectInputError(RunCli(render + " --camera-orbit 10,95"), "--camera-orbit '10,95'");
  ExpectInputError(RunCli(render + " --turbidity 40 --sky preetham"), "--turbidity");
  ExpectInputError(RunCli(render + " --sun-elevation 30"), "add --sky preetham");
  ExpectInputError(RunCli(render + " --envmap-scale 2"), "need --envmap");
  EXPECT_EQ(Files(), std::vector<std::string>{"quad.gltf"});
}

TEST_F(SceneOptionsCli, CompareWarnsOnceAboutAnUnsupportedExtension) {
  const CliResult r = RunCli("compare " + Quad() + " --out " + Path("out") +
                             " --schemes 8bit --width 32 --height 16 --threads 2 --prt-strata 1");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(Count(r.err, "EXT_not_a_real_one"), 1u) << r.err;
}

TEST_F(SceneOptionsCli, RenderTakesTheSkyOptionsAndAnOrbit) {
  const CliResult r =
      RunCli("render " + Quad() +
             " --width 32 --height 16 --prt-strata 1 --sky cie --sun-elevation 20 "
             "--sun-azimuth 90 --ground-albedo 0.2 --background 0,0,0 --camera-orbit 30,10 --out " +
             Path("x.png"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(Count(r.err, "EXT_not_a_real_one"), 1u) << r.err;
}

}  // namespace
}  // namespace xs::test
