// `xenoscope scenes`: the text table names every built-in scene with its counts, --json gives the same as an
// array of objects, and unknown options are refused with exit status 2.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "tests/cli/run_cli.h"

namespace xs::test {
namespace {

TEST(ScenesCli, TextListsEveryBuiltinSceneWithItsCounts) {
  const CliResult r = RunCli("scenes");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  for (const char* column : {"scene", "triangles", "vertices", "meshes", "lights", "materials", "images"}) {
    EXPECT_NE(r.out.find(column), std::string::npos) << column;
  }
  const size_t hangar = r.out.find("\nhangar "), outdoor = r.out.find("\noutdoor ");
  ASSERT_NE(hangar, std::string::npos) << r.out;
  ASSERT_NE(outdoor, std::string::npos) << r.out;
  EXPECT_LT(hangar, outdoor);                            // the default scene first
  EXPECT_NE(r.out.find("Preetham"), std::string::npos);  // descriptions are printed
}

TEST(ScenesCli, JsonIsAnArrayOfScenesWithCounts) {
  const CliResult r = RunCli("scenes --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j.is_array());
  ASSERT_GE(j.size(), 2u);
  EXPECT_EQ(j[0]["name"], "hangar");
  EXPECT_EQ(j[1]["name"], "outdoor");
  for (const auto& scene : j) {
    SCOPED_TRACE(scene.dump());
    EXPECT_FALSE(scene["description"].get<std::string>().empty());
    EXPECT_GT(scene["triangles"].get<int>(), 1000);
    EXPECT_LT(scene["triangles"].get<int>(), 60000);
    EXPECT_GT(scene["vertices"].get<int>(), 0);
    EXPECT_GT(scene["meshes"].get<int>(), 1);
    EXPECT_GT(scene["materials"].get<int>(), 1);
    EXPECT_GE(scene["images"].get<int>(), 0);
    EXPECT_GE(scene["lights"].get<int>(), 0);
  }
  EXPECT_EQ(j[0]["lights"], 5);  // four point lights and the ceiling spot
}

TEST(ScenesCli, UnknownOptionIsBadInput) {
  const CliResult r = RunCli("scenes --bogus");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_FALSE(r.err.empty());
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;  // one line
}

}  // namespace
}  // namespace xs::test
