// The SH light-map bake (bake/lightmap/): analytic cases (white furnace, a floor under a uniform sky), leaks
// through a one-sided wall, gutters, determinism over threads and shards, and the merge's refusals. Scenes
// are tiny (a few hundred texels, few samples) so the suite stays fast.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include "bake/lightmap/lightmap_bake.h"
#include "bake/lightmap/lightmap_files.h"
#include "tests/bake/lightmap_test_scene.h"

#include "scenes/mesh_builder.h"
#include "shaders_cpp/math/lightmap_decode.h"
#include "shaders_cpp/math/sh_basis.h"
#include "shaders_cpp/math/sun_disk.h"

namespace xs::bake {
namespace {

constexpr double kPi = std::numbers::pi;

using namespace test;  // NOLINT(google-build-using-namespace): the shared scene helpers

// White furnace: inside a closed box whose walls have albedo ρ and emit Le, every incident direction carries
// exactly Le·(1 + ρ + … + ρ^B) (every path meets only such walls, and the estimator returns Le + ρ·L_next
// without variance). So the DC coefficient, ∫_hemisphere L·y0 = L·2π·K0, has no Monte-Carlo error (only
// rounding: 1e-9 relative); the band-1 projection onto the normal, Σ_m L_1m y_1m(n) = L·K1²·π, carries the
// error of the stratified hemisphere directions: the estimate is 2π·mean(z) over jittered strata of z, of
// relative standard deviation 1/sqrt(3·S³) = 0.3 % at S = 32; 2 % is over 6 sigma.
TEST(LightmapFurnace, IncidentRadianceIsTheGeometricSeries) {
  constexpr float kRho = 0.5f, kLe = 100.0f;
  scenes::Scene scene = UniformSkyScene(1.0e6f);  // a leak of the outside would be obvious
  scenes::MeshInstance box;
  AddInwardBox(box, glm::vec3(0.0f), 1.0f);
  Push(scene, std::move(box), AddMaterial(scene, glm::vec3(kRho), glm::vec3(kLe)), "box");
  for (uint32_t bounces : {0u, 1u, 3u}) {
    LightmapOptions options;
    options.texels_per_meter = 4.0;
    options.samples = 32;
    options.bounces = bounces;
    const Baked b = Bake(scene, options);
    double expected = 0.0;
    for (uint32_t k = 0; k <= bounces; ++k) expected += kLe * std::pow(double{kRho}, k);
    size_t checked = 0;
    for (const LightmapPlanTexel& t : b.session->Plan().texels) {
      if (t.state != LightmapTexelState::kValid) continue;
      const LightmapPageImage& page = b.result.pages[t.page];
      const size_t at = static_cast<size_t>(t.y) * page.width + t.x;
      const shaders::ShRgb9 sh = TexelSh(page, at);
      const double dc = sh[0].g / (2.0 * kPi * shaders::kShK0);
      ASSERT_NEAR(dc, expected, 1e-6 * expected) << "bounces " << bounces << " texel " << t.x << "," << t.y;
      const glm::dvec3 n(t.normal);
      const double band1 = (sh[1].g * -n.y + sh[2].g * n.z + sh[3].g * -n.x) * shaders::kShK1;
      EXPECT_NEAR(band1 / (shaders::kShK1 * shaders::kShK1 * kPi), expected, 0.02 * expected);
      ++checked;
    }
    EXPECT_GT(checked, 80u);
  }
}

// A floor under a uniform sky L and nothing else: E(n)/π = L (∫ L cos = πL). The DC half is exact; the band-1
// half carries the jittered-strata error of mean(z) (0.3 % sigma at 32 samples, see above): 2 % allowed.
TEST(LightmapSky, FloorUnderUniformSkyHasExitRadianceOfTheSky) {
  constexpr float kSky = 1000.0f;
  scenes::Scene scene = UniformSkyScene(kSky);
  scenes::MeshInstance floor;
  AddQuad(floor, glm::vec3(-1, 0, -1), {0, 0, 2}, {2, 0, 0});
  Push(scene, std::move(floor), AddMaterial(scene, glm::vec3(0.5f), glm::vec3(0.0f)), "floor");
  LightmapOptions options;
  options.samples = 32;
  const Baked b = Bake(scene, options);
  size_t checked = 0;
  for (const LightmapPlanTexel& t : b.session->Plan().texels) {
    if (t.state != LightmapTexelState::kValid) continue;
    const LightmapPageImage& page = b.result.pages[t.page];
    shaders::LightmapTexelSh9 texel;
    texel.coefficients = TexelSh(page, static_cast<size_t>(t.y) * page.width + t.x);
    const glm::dvec3 exit = shaders::LightmapExitRadiance(texel, glm::dvec3(0.0, 1.0, 0.0));
    EXPECT_NEAR(exit.r, kSky, 0.02 * kSky);
    ++checked;
  }
  EXPECT_EQ(checked, 64u);  // 2 m × 2 m at 4 texels per metre
}

// Two closed rooms side by side sharing one wall that faces only into the lit room (emissive ceiling): no
// light reaches the dark room, through the wall, its edges or the conservative texels along it.
TEST(LightmapLeaks, DarkRoomBehindAOneSidedWallStaysDark) {
  scenes::Scene scene = UniformSkyScene(1.0e6f);
  scenes::MeshInstance lit, lamp, dark;
  AddInwardBox(lit, glm::vec3(0.0f), 1.0f);
  // Replace the lit room's ceiling by an emissive one: the lit box without ceiling is simpler to build whole,
  // so the lamp is a smaller emissive quad 1 cm below the ceiling, facing down.
  AddQuad(lamp, glm::vec3(0.25f, 0.99f, 0.25f), {0.5f, 0, 0}, {0, 0, 0.5f});
  {  // the dark room [1, 2] x [0, 1] x [0, 1] has no wall of its own at x = 1
    const glm::vec3 lo(1.0f, 0.0f, 0.0f);
    AddQuad(dark, lo, {0, 0, 1}, {1, 0, 0});
    AddQuad(dark, lo + glm::vec3(0, 1, 0), {1, 0, 0}, {0, 0, 1});
    AddQuad(dark, lo + glm::vec3(1, 0, 0), {0, 0, 1}, {0, 1, 0});
    AddQuad(dark, lo, {1, 0, 0}, {0, 1, 0});
    AddQuad(dark, lo + glm::vec3(0, 0, 1), {0, 1, 0}, {1, 0, 0});
  }
  const int grey = AddMaterial(scene, glm::vec3(0.8f), glm::vec3(0.0f));
  Push(scene, std::move(lit), grey, "lit room");
  Push(scene, std::move(lamp), AddMaterial(scene, glm::vec3(0.0f), glm::vec3(1000.0f)), "lamp");
  Push(scene, std::move(dark), grey, "dark room");
  LightmapOptions options;
  options.texels_per_meter = 8.0;
  options.samples = 16;
  options.bounces = 2;
  const Baked b = Bake(scene, options);
  const LightmapLayout& layout = b.session->Layout();
  double lit_sum = 0.0;
  size_t dark_texels = 0;
  for (size_t k = 0; k < b.session->Plan().texels.size(); ++k) {
    const LightmapPlanTexel& t = b.session->Plan().texels[k];
    const LightmapPageImage& page = b.result.pages[t.page];
    const size_t at = static_cast<size_t>(t.y) * page.width + t.x;
    // Which mesh: the one whose chart rectangle holds the texel.
    int mesh = -1;
    for (size_t m = 0; m < layout.meshes.size() && mesh < 0; ++m) {
      for (const LightmapChartRect& r : layout.meshes[m].charts) {
        if (r.page == t.page && t.x >= r.x0 && t.x < r.x1 && t.y >= r.y0 && t.y < r.y1)
          mesh = static_cast<int>(m);
      }
    }
    ASSERT_GE(mesh, 0);
    if (mesh == 2) {
      ++dark_texels;
      for (size_t i = 0; i < 27; ++i)
        ASSERT_EQ(page.sh[i][at], 0.0f)
            << "dark room texel " << t.x << "," << t.y << " at " << t.position.x << " " << t.position.y << " "
            << t.position.z << " n " << t.normal.x << " " << t.normal.y << " " << t.normal.z;
    } else if (mesh == 0) {
      lit_sum += page.sh[0][at];
    }
  }
  EXPECT_EQ(dark_texels, 5u * 64u);  // five 1 m faces at 8 texels per metre, edges on texel lines
  EXPECT_GT(lit_sum, 0.0);
}

// A box with a sphere inside (curved charts) at a density that makes many small charts: every bilinear fetch
// at any point of any light-mapped triangle (corners, edge midpoints and a 6 × 6 barycentric grid) reads four
// texels that are baked or filled by dilation.
TEST(LightmapGutters, BilinearFetchesInsideChartsReadOnlyBakedTexels) {
  scenes::Scene scene = UniformSkyScene(1000.0f);
  scenes::MeshInstance floor, ball;
  AddQuad(floor, glm::vec3(-1, 0, -1), {0, 0, 2}, {2, 0, 0});
  scenes::mesh::AppendSphere(ball, glm::vec3(0.0f, 0.5f, 0.0f), 0.4f, 12, 6);
  const int grey = AddMaterial(scene, glm::vec3(0.5f), glm::vec3(0.0f));
  Push(scene, std::move(floor), grey, "floor");
  Push(scene, std::move(ball), grey, "ball");
  LightmapOptions options;
  options.texels_per_meter = 10.0;
  options.samples = 4;
  options.bounces = 1;
  const Baked b = Bake(scene, options);
  const LightmapLayout& layout = b.session->Layout();
  size_t fetches = 0;
  for (size_t m = 0; m < layout.meshes.size(); ++m) {
    const LightmapMeshLayout& ml = layout.meshes[m];
    for (size_t t = 0; t < ml.triangle_chart.size(); ++t) {
      if (ml.triangle_chart[t] < 0) continue;
      const LightmapPageImage& page =
          b.result.pages[ml.charts[static_cast<size_t>(ml.triangle_chart[t])].page];
      for (int i = 0; i <= 6; ++i) {
        for (int j = 0; i + j <= 6; ++j) {
          const double b1 = i / 6.0, b2 = j / 6.0;
          const glm::dvec2 p = (1.0 - b1 - b2) * ml.corner_px[3 * t] + b1 * ml.corner_px[3 * t + 1] +
                               b2 * ml.corner_px[3 * t + 2];
          const int x0 = static_cast<int>(std::floor(p.x - 0.5)),
                    y0 = static_cast<int>(std::floor(p.y - 0.5));
          for (int dy = 0; dy < 2; ++dy) {
            for (int dx = 0; dx < 2; ++dx) {
              const int x = x0 + dx, y = y0 + dy;
              ASSERT_TRUE(x >= 0 && y >= 0 && x < static_cast<int>(page.width) &&
                          y < static_cast<int>(page.height));
              const LightmapTexelState s =
                  page.state[static_cast<size_t>(y) * page.width + static_cast<size_t>(x)];
              ASSERT_TRUE(s == LightmapTexelState::kValid || s == LightmapTexelState::kFilled)
                  << "mesh " << m << " triangle " << t << " tap " << x << "," << y;
              ++fetches;
            }
          }
        }
      }
    }
  }
  EXPECT_GT(fetches, 1000u);
}

// A sun-lit floor with a unit box on it, the sun 45° up towards +z, no bounces: the box's shadow on the floor
// is the band z in [-1.5, 0.5] behind it (|x| < 0.5) by geometry; texels a texel or more inside it get no
// sun, texels as far outside it in front of the box get it all. The sun's direct normal illuminance (about
// 109 klx at the default disk) dwarfs the sky's, so "in shadow" is < 10 % of the lit level.
TEST(LightmapSun, BoxShadowFallsWhereGeometryPutsIt) {
  scenes::Scene scene;
  scene.source = "sun test";
  scene.environment.kind = scenes::EnvironmentKind::kPreetham;
  scene.environment.sun_direction = glm::dvec3(0.0, std::sqrt(0.5), std::sqrt(0.5));
  scenes::MeshInstance floor, box;
  AddQuad(floor, glm::vec3(-2, 0, -2), {0, 0, 4}, {4, 0, 0});
  scenes::mesh::AppendBox(box, glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.5f, 0.0f)), glm::vec3(0.5f),
                          0.5f, 1.0f);
  const int grey = AddMaterial(scene, glm::vec3(0.5f), glm::vec3(0.0f));
  Push(scene, std::move(floor), grey, "floor");
  Push(scene, std::move(box), grey, "box");
  LightmapOptions options;
  options.texels_per_meter = 8.0;
  options.samples = 8;
  options.bounces = 0;
  const Baked b = Bake(scene, options);
  double lit_min = 1e300, shadow_max = 0.0;
  size_t lit = 0, shadowed = 0;
  constexpr double kMargin = 0.125;  // one texel
  for (const LightmapPlanTexel& t : b.session->Plan().texels) {
    if (t.state != LightmapTexelState::kValid || std::abs(t.normal.y - 1.0f) > 1e-6f || t.position.y > 1e-4f)
      continue;
    const double x = t.position.x, z = t.position.z;
    if (std::abs(x) > 0.5 - kMargin) continue;
    const LightmapPageImage& page = b.result.pages[t.page];
    const double dc = page.sh[1][static_cast<size_t>(t.y) * page.width + t.x];  // sh0.G
    if (z < -0.5 - kMargin && z > -1.5 + kMargin) {
      shadow_max = std::max(shadow_max, dc);
      ++shadowed;
    } else if (z > 0.5 + kMargin || z < -1.5 - kMargin) {
      lit_min = std::min(lit_min, dc);
      ++lit;
    }
  }
  ASSERT_GT(shadowed, 20u);
  ASSERT_GT(lit, 20u);
  const shaders::SunDisk disk;
  const double sun_dc = disk.luminance_kcd_m2 * shaders::kSceneRadiancePerKcdM2 *
                        shaders::SunDiskSolidAngleSr(disk.angular_radius_rad) * shaders::kShK0;
  EXPECT_GT(lit_min - shadow_max, 0.5 * sun_dc);
}

// A mesh with TEXCOORD_1 keeps the file's UVs, scaled to the density: a 2 m floor mapped onto [0, 1]² at 4
// texels per metre is one 8 × 8 chart (8 texels per UV unit) inside a 2-texel gutter.
TEST(LightmapLayoutTest, Texcoord1IsUsedWhenPresent) {
  scenes::Scene scene = UniformSkyScene(1000.0f);
  scenes::MeshInstance floor;
  AddQuad(floor, glm::vec3(-1, 0, -1), {0, 0, 2}, {2, 0, 0}, 2.0f);
  for (const glm::vec3& p : floor.positions) floor.texcoords1.emplace_back(p.x / 2 + 0.5f, p.z / 2 + 0.5f);
  Push(scene, std::move(floor), AddMaterial(scene, glm::vec3(0.5f), glm::vec3(0.0f)), "floor");
  LightmapOptions options;
  core::Expected<LightmapLayout> layout = BuildLightmapLayout(scene, options);
  ASSERT_TRUE(layout);
  const LightmapMeshLayout& ml = layout->meshes[0];
  EXPECT_TRUE(ml.from_texcoord1);
  ASSERT_EQ(ml.charts.size(), 1u);
  EXPECT_EQ(ml.charts[0].x1 - ml.charts[0].x0, 12u);
  EXPECT_EQ(ml.charts[0].y1 - ml.charts[0].y0, 12u);
  const scenes::MeshInstance& mesh = scene.meshes[0];
  for (size_t c = 0; c < mesh.indices.size(); ++c) {
    const glm::dvec2 uv(mesh.texcoords1[mesh.indices[c]]);
    const glm::dvec2 expected = uv * 8.0 + glm::dvec2(ml.charts[0].x0 + 2.0, ml.charts[0].y0 + 2.0);
    EXPECT_NEAR(ml.corner_px[c].x, expected.x, 1e-9);
    EXPECT_NEAR(ml.corner_px[c].y, expected.y, 1e-9);
  }
}

// --- Determinism and shards ---------------------------------------------------------------------------

scenes::Scene SmallRoom() {
  scenes::Scene scene = UniformSkyScene(500.0f);
  scenes::MeshInstance room, lamp, ball;
  AddInwardBox(room, glm::vec3(0.0f), 1.0f, /*skip_x_max=*/true);  // open on +x: the sky comes in
  AddQuad(lamp, glm::vec3(0.3f, 0.98f, 0.3f), {0.3f, 0, 0}, {0, 0, 0.3f});
  scenes::mesh::AppendSphere(ball, glm::vec3(0.5f, 0.25f, 0.5f), 0.2f, 8, 4);
  Push(scene, std::move(room), AddMaterial(scene, glm::vec3(0.6f, 0.5f, 0.4f), glm::vec3(0.0f)), "room");
  Push(scene, std::move(lamp), AddMaterial(scene, glm::vec3(0.0f), glm::vec3(300.0f)), "lamp");
  Push(scene, std::move(ball), AddMaterial(scene, glm::vec3(0.9f), glm::vec3(0.0f)), "ball");
  return scene;
}

LightmapOptions SmallOptions() {
  LightmapOptions options;
  options.texels_per_meter = 6.0;
  options.samples = 6;
  options.bounces = 2;
  return options;
}

std::string TempDir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("xs_lightmap_test_" + std::to_string(::getpid()) + "_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

std::vector<char> FileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<std::string> BakeFiles(const LightmapPlan& plan) {
  std::vector<std::string> files = {"lightmap.json"};
  for (size_t p = 0; p < plan.pages.size(); ++p) {
    files.push_back(LightmapPageFileName(p));
    files.push_back(LightmapShippedFileName(p));
  }
  return files;
}

TEST(LightmapDeterminism, SumsAreIdenticalForAnyThreadCount) {
  const scenes::Scene scene = SmallRoom();
  std::vector<LightmapTexelSum> reference;
  for (uint32_t threads : {1u, 2u, 3u}) {
    LightmapOptions options = SmallOptions();
    options.threads = threads;
    core::Expected<std::unique_ptr<LightmapSession>> session = LightmapSession::Prepare(scene, options);
    ASSERT_TRUE(session);
    const std::vector<LightmapTexelSum> sums = session.value()->BakeShard(0, 1, {});
    if (reference.empty()) {
      reference = sums;
      continue;
    }
    ASSERT_EQ(sums.size(), reference.size());
    for (size_t k = 0; k < sums.size(); ++k) {
      ASSERT_EQ(sums[k].sh, reference[k].sh) << "threads " << threads << " texel " << k;
      ASSERT_EQ(sums[k].rays, reference[k].rays);
    }
  }
}

TEST(LightmapShards, MergedShardsWriteTheUnshardedBytes) {
  const scenes::Scene scene = SmallRoom();
  const LightmapOptions options = SmallOptions();
  core::Expected<std::unique_ptr<LightmapSession>> session = LightmapSession::Prepare(scene, options);
  ASSERT_TRUE(session);
  const LightmapSession& s = *session.value();
  const std::string whole = TempDir("whole");
  ASSERT_TRUE(WriteLightmapFolder(whole, s.Plan(), FinishLightmap(s.Plan(), s.BakeShard(0, 1, {})), 1.0, 1));
  for (uint32_t count : {1u, 2u, 3u, 7u}) {
    const std::string dir = TempDir("shards" + std::to_string(count));
    std::vector<std::string> shards;
    for (uint32_t i = count; i-- > 0;) {  // written and listed in reverse: the merge orders them
      const std::string path = dir + "/shard" + std::to_string(i);
      ASSERT_TRUE(WriteLightmapShard(path, s.Plan(), i, count, s.BakeShard(i, count, {})));
      shards.push_back(path);
    }
    core::Expected<LightmapMerged> merged = MergeLightmapShards(shards);
    ASSERT_TRUE(merged) << merged.error().message;
    const std::string out = dir + "/merged";
    std::filesystem::create_directory(out);
    ASSERT_TRUE(WriteLightmapFolder(out, merged->plan, FinishLightmap(merged->plan, merged->sums), 2.0, 4));
    for (const std::string& file : BakeFiles(s.Plan())) {
      const std::vector<char> a = FileBytes(whole + "/" + file), b = FileBytes(out + "/" + file);
      ASSERT_FALSE(a.empty()) << file;
      EXPECT_TRUE(a == b) << file << " differs for " << count << " shards";
    }
    std::filesystem::remove_all(dir);
  }
  // The page EXR holds the documented channels.
  core::Expected<ExrChannels> exr = ReadExrChannels(whole + "/" + LightmapPageFileName(0));
  ASSERT_TRUE(exr) << exr.error().message;
  EXPECT_EQ(exr->channels.size(), 27u + 7u);
  EXPECT_TRUE(exr->channels.contains("sh8.B") && exr->channels.contains("P.Z") &&
              exr->channels.contains("valid"));
  std::filesystem::remove_all(whole);
}

TEST(LightmapShards, MergeRefusesMissingDuplicateAndMismatchedShards) {
  const scenes::Scene scene = SmallRoom();
  LightmapOptions options = SmallOptions();
  options.samples = 1;
  options.bounces = 0;
  core::Expected<std::unique_ptr<LightmapSession>> session = LightmapSession::Prepare(scene, options);
  ASSERT_TRUE(session);
  const LightmapSession& s = *session.value();
  const std::string dir = TempDir("refusals");
  std::vector<std::string> paths;
  for (uint32_t i = 0; i < 3; ++i) {
    paths.push_back(dir + "/s" + std::to_string(i));
    ASSERT_TRUE(WriteLightmapShard(paths.back(), s.Plan(), i, 3, s.BakeShard(i, 3, {})));
  }
  options.seed = 2;
  core::Expected<std::unique_ptr<LightmapSession>> other = LightmapSession::Prepare(scene, options);
  ASSERT_TRUE(other);
  const std::string other_path = dir + "/other";
  ASSERT_TRUE(
      WriteLightmapShard(other_path, other.value()->Plan(), 2, 3, other.value()->BakeShard(2, 3, {})));
  const std::string garbage = dir + "/garbage";
  std::ofstream(garbage) << "not a shard";

  const auto error = [](const std::vector<std::string>& list) {
    core::Expected<LightmapMerged> m = MergeLightmapShards(list);
    return m ? std::string("(merged)") : m.error().message;
  };
  EXPECT_TRUE(MergeLightmapShards(paths));
  EXPECT_NE(error({paths[0], paths[1]}).find("shard 2/3 is missing"), std::string::npos);
  EXPECT_NE(error({paths[0], paths[1], paths[1], paths[2]}).find("given twice"), std::string::npos);
  EXPECT_NE(error({paths[0], paths[1], other_path}).find("other options"), std::string::npos);
  EXPECT_NE(error({paths[0], garbage}).find("is not a light-map shard"), std::string::npos);
  EXPECT_NE(error({paths[0], dir + "/absent"}).find("cannot read"), std::string::npos);
  for (const std::string& e : {error({paths[0], paths[1]}), error({paths[0], garbage})})
    EXPECT_EQ(e.find('\n'), std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace xs::bake
