// `xenoscope bake lightmap` and `xenoscope bake merge` run as a user runs them, on a one-quad glTF (64
// texels, so each bake takes a fraction of a second): the --out folder's contents, shards merged into the
// unsharded bake's bytes, --shard auto from Kubernetes' and Slurm's variables, one-line errors with exit 2
// and nothing written, no partial folder after a failure, and progress only on a terminal.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <string>
#include <vector>

#include "tests/cli/cli_fixtures.h"
#include "tests/cli/run_cli.h"

namespace xs::cli {
namespace {

// Every variable --shard auto reads, cleared, so the machine's own environment cannot leak in.
constexpr const char* kCleanEnv =
    "env -u JOB_COMPLETION_INDEX -u SLURM_ARRAY_TASK_ID -u SLURM_ARRAY_TASK_COUNT -u SLURM_ARRAY_TASK_MIN ";

class BakeLightmapCli : public test::TempFolderTest {
 protected:
  void SetUp() override {
    TempFolderTest::SetUp();
    Write("quad.gltf", test::QuadGltf("[0.5, 0.5, 0.5, 1.0]"));
  }
  std::string Quad() const { return Path("quad.gltf"); }
  test::CliResult Run(const std::string& args, const std::string& env = "") const {
    return test::RunCli(args, "", kCleanEnv + env);
  }
  // Expects a one-line error naming `needle`, exit `code`, and the folder holding only `files`.
  void ExpectError(const test::CliResult& r, int code, const std::string& prefix, const std::string& needle,
                   const std::vector<std::string>& files) const {
    EXPECT_EQ(r.exit_code, code) << r.err;
    EXPECT_EQ(r.err.rfind(prefix, 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(Files(), files);
  }
};

// One page: the float EXRs, Halo's ten DXT5 pages (bake/lightmap/lightmap_compress.h: A and B per linear SH
// vector and for the dominant intensity), the JSON files.
const std::vector<std::string> kBakeFiles = {"lightmap.json",
                                             "lightmap_page0.exr",
                                             "lightmap_page0_dominant_a.dds",
                                             "lightmap_page0_dominant_b.dds",
                                             "lightmap_page0_lsh0_a.dds",
                                             "lightmap_page0_lsh0_b.dds",
                                             "lightmap_page0_lsh1_a.dds",
                                             "lightmap_page0_lsh1_b.dds",
                                             "lightmap_page0_lsh2_a.dds",
                                             "lightmap_page0_lsh2_b.dds",
                                             "lightmap_page0_lsh3_a.dds",
                                             "lightmap_page0_lsh3_b.dds",
                                             "lightmap_page0_shipped.exr",
                                             "lightmap_run.json"};

TEST_F(BakeLightmapCli, WritesTheFolderQuietlyWhenPiped) {
  const test::CliResult r = Run("bake lightmap " + Quad() + " --quality draft --out " + Path("lm"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");  // no progress when stderr is not a terminal
  EXPECT_NE(r.out.find("wrote " + Path("lm") + "/lightmap.json"), std::string::npos) << r.out;
  EXPECT_EQ(Files("lm"), kBakeFiles);
  const nlohmann::json j = nlohmann::json::parse(test::ReadWhole(Path("lm/lightmap.json")));
  EXPECT_EQ(j.at("options").at("samples"), 16);
  EXPECT_EQ(j.at("options").at("quality"), "draft");
  EXPECT_EQ(j.at("options").at("denoise"), true);
  EXPECT_EQ(j.at("options").at("seams"), true);
  EXPECT_EQ(Files(), (std::vector<std::string>{"lm", "quad.gltf"}));  // no staging folder left
  const test::CliResult off =
      Run("bake lightmap " + Quad() + " --quality draft --no-denoise --no-seam-blend --out " + Path("lm2"));
  ASSERT_EQ(off.exit_code, 0) << off.err;
  const nlohmann::json j2 = nlohmann::json::parse(test::ReadWhole(Path("lm2/lightmap.json")));
  EXPECT_EQ(j2.at("options").at("denoise"), false);
  EXPECT_EQ(j2.at("options").at("seams"), false);
}

TEST_F(BakeLightmapCli, ProgressShowsOnATerminal) {
  // script(1) gives the command a pseudo-terminal; what it writes is the terminal's output.
  const std::string command =
      std::string(XS_CLI_PATH) + " bake lightmap " + Quad() + " --quality draft --out " + Path("lm");
  const std::string run = "script -qec '" + command + "' /dev/null >" + Path("tty.txt") + " 2>&1 </dev/null";
  ASSERT_EQ(std::system(run.c_str()), 0);
  const std::string tty = test::ReadWhole(Path("tty.txt"));
  EXPECT_NE(tty.find("\rxenoscope bake lightmap: charts, texels and rays"), std::string::npos) << tty;
  EXPECT_NE(tty.find("wrote " + Path("lm")), std::string::npos) << tty;
  EXPECT_EQ(Files("lm"), kBakeFiles);
}

TEST_F(BakeLightmapCli, ShardsMergeIntoTheUnshardedBytes) {
  ASSERT_EQ(Run("bake lightmap " + Quad() + " --quality draft --out " + Path("whole")).exit_code, 0);
  for (const char* shard : {"0/3", "1/3", "2/3"}) {
    const test::CliResult r =
        Run("bake lightmap " + Quad() + " --quality draft --shard " + shard + " --out " + Path("shards"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.err, "");
  }
  EXPECT_EQ(Files("shards"),
            (std::vector<std::string>{"lightmap_shard_0_of_3.xslm", "lightmap_shard_1_of_3.xslm",
                                      "lightmap_shard_2_of_3.xslm"}));
  const std::string s = Path("shards/lightmap_shard_");
  const test::CliResult m = Run("bake merge " + s + "2_of_3.xslm " + s + "0_of_3.xslm " + s +
                                "1_of_3.xslm --out " + Path("merged"));
  ASSERT_EQ(m.exit_code, 0) << m.err;
  EXPECT_EQ(Files("merged"), kBakeFiles);
  for (const char* name : {"lightmap.json", "lightmap_page0.exr", "lightmap_page0_shipped.exr"})
    EXPECT_EQ(test::ReadWhole(Path(std::string("merged/") + name)),
              test::ReadWhole(Path(std::string("whole/") + name)))
        << name;
}

TEST_F(BakeLightmapCli, ShardAutoReadsKubernetesAndSlurm) {
  const std::string bake = "bake lightmap " + Quad() + " --quality draft --shard auto ";
  const test::CliResult k8s = Run(bake + "--shard-count 2 --out " + Path("k8s"), "JOB_COMPLETION_INDEX=1 ");
  ASSERT_EQ(k8s.exit_code, 0) << k8s.err;
  EXPECT_EQ(Files("k8s"), std::vector<std::string>{"lightmap_shard_1_of_2.xslm"});
  const test::CliResult slurm = Run(bake + "--out " + Path("slurm"),
                                    "SLURM_ARRAY_TASK_ID=6 SLURM_ARRAY_TASK_MIN=4 SLURM_ARRAY_TASK_COUNT=3 ");
  ASSERT_EQ(slurm.exit_code, 0) << slurm.err;
  EXPECT_EQ(Files("slurm"), std::vector<std::string>{"lightmap_shard_2_of_3.xslm"});
  const std::vector<std::string> files = {"k8s", "quad.gltf", "slurm"};
  ExpectError(Run(bake + "--out " + Path("none")), 2, "xenoscope bake lightmap: ", "JOB_COMPLETION_INDEX",
              files);
  ExpectError(Run(bake + "--out " + Path("none"), "JOB_COMPLETION_INDEX=0 "), 2,
              "xenoscope bake lightmap: ", "--shard-count", files);
  ExpectError(Run(bake + "--shard-count 2 --out " + Path("none"), "JOB_COMPLETION_INDEX=2 "), 2,
              "xenoscope bake lightmap: ", "JOB_COMPLETION_INDEX '2'", files);
  ExpectError(Run(bake + "--out " + Path("none"),
                  "SLURM_ARRAY_TASK_ID=3 SLURM_ARRAY_TASK_MIN=4 SLURM_ARRAY_TASK_COUNT=3 "),
              2, "xenoscope bake lightmap: ", "SLURM_ARRAY_TASK_ID '3'", files);
}

TEST_F(BakeLightmapCli, BadOptionsAreOneLineExitTwoAndWriteNothing) {
  const std::string bake = "bake lightmap " + Quad() + " --out " + Path("lm") + " ";
  const std::vector<std::string> files = {"quad.gltf"};
  const std::string prefix = "xenoscope bake lightmap: ";
  const std::pair<const char*, const char*> cases[] = {
      {"--quality ultra", "--quality 'ultra'"},
      {"--samples 0", "--samples '0'"},
      {"--bounces 17", "--bounces '17'"},
      {"--texels-per-meter -1", "--texels-per-meter '-1'"},
      {"--page-size 4", "--page-size '4'"},
      {"--seed x", "--seed 'x'"},
      {"--punctual baked", "--punctual 'baked'"},
      {"--threads many", "--threads 'many'"},
      {"--shard 3/3", "--shard '3/3'"},
      {"--shard 1", "--shard '1'"},
      {"--shard-count 2", "--shard-count needs --shard auto"},
      {"--envmap-scale 1", "need --envmap"},
      {"--envmap /nonexistent/map.exr", "/nonexistent/map.exr"},
      {"--sky cie --envmap /nonexistent/map.exr", "exclude each other"},
  };
  for (const auto& [option, needle] : cases) {
    SCOPED_TRACE(option);
    ExpectError(Run(bake + option), 2, prefix, needle, files);
  }
  ExpectError(Run("bake lightmap " + Path("missing.gltf") + " --out " + Path("lm")), 2, prefix,
              "missing.gltf", files);
  ExpectError(Run("bake lightmap " + Quad() + " --out " + Path("no/such/lm")), 2, prefix, "does not exist",
              files);
}

TEST_F(BakeLightmapCli, FailedBakeLeavesNoFolder) {
  // A 2 m quad at 100 texels per metre is a 200-texel chart: larger than an 8-texel page, so the plan fails
  // after the options were accepted: bad input (a size beyond a limit), exit status 2.
  const test::CliResult r = Run("bake lightmap " + Quad() +
                                " --quality draft --texels-per-meter 100 --page-size 8 --out " + Path("lm"));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_EQ(r.err.rfind("xenoscope bake lightmap: ", 0), 0u) << r.err;
  EXPECT_EQ(Files(), std::vector<std::string>{"quad.gltf"});
}

TEST_F(BakeLightmapCli, MergeRefusesMissingDuplicateAndMismatchedShards) {
  const std::string bake =
      "bake lightmap " + Quad() + " --quality draft --out " + Path("shards") + " --shard ";
  ASSERT_EQ(Run(bake + "0/2").exit_code, 0);
  ASSERT_EQ(Run(bake + "1/2").exit_code, 0);
  ASSERT_EQ(
      Run("bake lightmap " + Quad() + " --quality draft --seed 2 --out " + Path("other") + " --shard 1/2")
          .exit_code,
      0);
  Write("junk.xslm", "not a shard");
  const std::string s0 = Path("shards/lightmap_shard_0_of_2.xslm"),
                    s1 = Path("shards/lightmap_shard_1_of_2.xslm");
  const std::string other = Path("other/lightmap_shard_1_of_2.xslm");
  const std::vector<std::string> files = {"junk.xslm", "other", "quad.gltf", "shards"};
  const std::string prefix = "xenoscope bake merge: ";
  ExpectError(Run("bake merge " + s0 + " --out " + Path("m")), 2, prefix, "shard 1/2 is missing", files);
  ExpectError(Run("bake merge " + s0 + " " + s0 + " --out " + Path("m")), 2, prefix, "shard 0/2", files);
  ExpectError(Run("bake merge " + s0 + " " + other + " --out " + Path("m")), 2, prefix, "other options",
              files);
  ExpectError(Run("bake merge " + s0 + " " + Path("junk.xslm") + " --out " + Path("m")), 2, prefix,
              "junk.xslm", files);
  ExpectError(Run("bake merge " + s0 + " " + Path("gone.xslm") + " --out " + Path("m")), 2, prefix,
              "gone.xslm", files);
  ExpectError(Run("bake merge " + s0 + " " + s1), 2, prefix, "--out", files);
  ASSERT_EQ(Run("bake merge " + s0 + " " + s1 + " --out " + Path("m")).exit_code, 0);
}

// The bake's benchmark case is listed (running it takes the hangar's whole bake: docs/benchmarks.md).
TEST_F(BakeLightmapCli, BenchListsTheHangarBake) {
  const test::CliResult r = test::RunCli("bench --list");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\nbake_lightmap_hangar\n"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace xs::cli
