// The light-map options of `render` and `compare` (cli/scene_lightmap.h) with the real binary: a bake of a
// glTF file used with --lightmap DIR (named in the output and in compare's summary), a bake of another scene
// refused in one line, bad values, --no-lightmap, and a built-in scene baked on first use into the cache
// (the tests' cache is one folder of the build tree at draft quality, run_cli.h) and reused after.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/cli/cli_fixtures.h"
#include "tests/cli/run_cli.h"

namespace xs::test {
namespace {

bool OneLine(const std::string& text) {
  return !text.empty() && text.back() == '\n' && text.find('\n') == text.size() - 1;
}

class LightmapCli : public TempFolderTest {
 protected:
  void SetUp() override {
    TempFolderTest::SetUp();
    Write("quad.gltf", QuadGltf("[0.8, 0.5, 0.2, 1.0]"));
    Write("other.gltf", QuadGltf("[0.2, 0.5, 0.8, 1.0]"));
    const CliResult bake =
        RunCli("bake lightmap " + Path("quad.gltf") + " --quality draft --out " + Path("lm"));
    ASSERT_EQ(bake.exit_code, 0) << bake.err;
  }
  std::string Render(const std::string& scene, const std::string& more) const {
    return "render " + scene + " --width 32 --height 18 --prt-strata 2 --out " + Path("f.png") + " " + more;
  }
};

TEST_F(LightmapCli, RenderAndCompareUseABakeFolderAndSaySo) {
  const CliResult r = RunCli(Render(Path("quad.gltf"), "--lightmap " + Path("lm")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("light map: float pages, from " + Path("lm")), std::string::npos) << r.out;
  const CliResult none = RunCli(Render(Path("quad.gltf"), "--no-lightmap"));
  ASSERT_EQ(none.exit_code, 0) << none.err;
  EXPECT_NE(none.out.find("light map: none"), std::string::npos) << none.out;
  // A glTF file without --lightmap is lit by the probe (no first-use bake).
  const CliResult plain = RunCli(Render(Path("quad.gltf"), ""));
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  EXPECT_NE(plain.out.find("light map: none"), std::string::npos) << plain.out;
  const CliResult c =
      RunCli("compare " + Path("quad.gltf") + " --lightmap " + Path("lm") +
             " --schemes 8bit --width 32 --height 18 --prt-strata 2 --json --out " + Path("out"));
  ASSERT_EQ(c.exit_code, 0) << c.err;
  const nlohmann::json j = nlohmann::json::parse(c.out);
  EXPECT_EQ(j.at("lightmap").get<std::string>(), "float pages, from " + Path("lm"));
}

TEST_F(LightmapCli, RefusalsAreOneLineWithExitTwo) {
  const auto refused = [&](const CliResult& r, const std::string& part) {
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_TRUE(OneLine(r.err)) << r.err;
    EXPECT_NE(r.err.find(part), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(Path("f.png")));
  };
  refused(RunCli(Render(Path("other.gltf"), "--lightmap " + Path("lm"))), "baked from another scene");
  // The same file under other lighting is another scene content too.
  refused(RunCli(Render(Path("quad.gltf"), "--sky none --lightmap " + Path("lm"))),
          "baked from another scene");
  refused(RunCli(Render(Path("quad.gltf"), "--lightmap " + Path("nothing"))), "no lightmap.json");
  refused(RunCli(Render(Path("quad.gltf"), "--lightmap " + Path("lm") + " --lightmap-source dxt9")),
          "--lightmap-source 'dxt9'");
  refused(RunCli(Render(Path("quad.gltf"), "--lightmap " + Path("lm") + " --no-lightmap")), "--no-lightmap");
  refused(RunCli(Render("hangar", "--lightmap-quality best")), "--lightmap-quality 'best'");
}

TEST_F(LightmapCli, BuiltinSceneBakesOnFirstUseAndReusesTheCache) {
  const std::string args = Render("hangar", "--exposure -11 --threads 2");
  const CliResult first = RunCli(args);
  ASSERT_EQ(first.exit_code, 0) << first.err;
  EXPECT_NE(first.out.find("light map: float pages, "), std::string::npos) << first.out;
  EXPECT_TRUE(first.err.empty()) << first.err;  // no progress when piped
  const CliResult second = RunCli(args);
  ASSERT_EQ(second.exit_code, 0) << second.err;
  EXPECT_NE(second.out.find("light map: float pages, from cache " XS_CLI_LIGHTMAP_CACHE "/"),
            std::string::npos)
      << second.out;
}

}  // namespace
}  // namespace xs::test
