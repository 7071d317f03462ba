// The light-map bake's edge-aware denoiser (bake/lightmap/lightmap_denoise.h): it lowers the Monte-Carlo
// noise of a flat floor by a large factor while the mean stays within the Monte-Carlo error, it keeps a hard
// sun-shadow edge where the geometry puts it, and it does not depend on threads. (The white furnace and the
// merge tests of lightmap_test.cpp run with it on, the default.)
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <utility>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "bake/lightmap/lightmap_bake.h"
#include "shaders_cpp/math/lightmap_decode.h"
#include "shaders_cpp/math/sun_disk.h"
#include "tests/bake/lightmap_test_scene.h"

namespace xs::bake {
namespace {

using namespace test;  // NOLINT(google-build-using-namespace)

struct Stats {
  double mean = 0.0, variance = 0.0;
  size_t n = 0;
};

Stats Of(const std::vector<double>& v) {
  Stats s;
  s.n = v.size();
  for (double x : v) s.mean += x;
  s.mean /= static_cast<double>(s.n);
  for (double x : v) s.variance += (x - s.mean) * (x - s.mean);
  s.variance /= static_cast<double>(s.n - 1);
  return s;
}

// A 4 m floor under a uniform sky L at 8 samples, no bounces. The DC coefficient is exact under a uniform sky
// (lightmap_test.cpp); the noise is in the other eight, which the filter averages. Per coefficient i = 1..8
// (G channel), the variance over the 1024 texels falls by at least 30× with the filter, summed over the
// eight by at least 100× (measured 247×; E/π's variance 379×), and the exit radiance E/π, whose noise lives
// in band 1, keeps its mean within 4 standard errors of the unfiltered texels' (σ/√N) of the analytic L.
TEST(LightmapDenoise, NoiseFallsOnAUniformSkyFloorAndTheMeanStays) {
  constexpr float kSky = 1000.0f;
  scenes::Scene scene = UniformSkyScene(kSky);
  scenes::MeshInstance floor;
  AddQuad(floor, glm::vec3(-2, 0, -2), {0, 0, 4}, {4, 0, 0});
  Push(scene, std::move(floor), AddMaterial(scene, glm::vec3(0.5f), glm::vec3(0.0f)), "floor");
  LightmapOptions options;
  options.texels_per_meter = 8.0;
  options.samples = 8;
  options.bounces = 0;
  options.seams = false;
  options.denoise = false;
  const Baked raw = Bake(scene, options);
  options.denoise = true;
  const Baked filtered = Bake(scene, options);
  std::vector<std::vector<double>> coeff_raw(9), coeff_filtered(9);
  std::vector<double> exit_raw, exit_filtered;
  for (const LightmapPlanTexel& t : raw.session->Plan().texels) {
    if (t.state != LightmapTexelState::kValid) continue;
    const size_t at = static_cast<size_t>(t.y) * raw.result.pages[t.page].width + t.x;
    for (const auto* b : {&raw, &filtered}) {
      shaders::LightmapTexelSh9 texel;
      texel.coefficients = TexelSh(b->result.pages[t.page], at);
      const double exit = shaders::LightmapExitRadiance(texel, glm::dvec3(0.0, 1.0, 0.0)).g;
      (b == &raw ? exit_raw : exit_filtered).push_back(exit);
      for (size_t i = 0; i < 9; ++i)
        (b == &raw ? coeff_raw : coeff_filtered)[i].push_back(texel.coefficients[i].g);
    }
  }
  ASSERT_EQ(exit_raw.size(), 1024u);
  double sum_raw = 0.0, sum_filtered = 0.0;
  for (size_t i = 1; i < 9; ++i) {
    const Stats r = Of(coeff_raw[i]), f = Of(coeff_filtered[i]);
    EXPECT_GT(r.variance, 30.0 * f.variance) << "coefficient " << i;
    sum_raw += r.variance;
    sum_filtered += f.variance;
  }
  EXPECT_GT(sum_raw, 100.0 * sum_filtered);
  std::printf("denoise: SH variance (coefficients 1-8) / %.1f, ", sum_raw / sum_filtered);
  const Stats er = Of(exit_raw), ef = Of(exit_filtered);
  const double standard_error = std::sqrt(er.variance / static_cast<double>(er.n));
  EXPECT_GT(standard_error, 0.0);
  EXPECT_NEAR(er.mean, kSky, 4.0 * standard_error);
  EXPECT_NEAR(ef.mean, kSky, 4.0 * standard_error);
  EXPECT_LT(ef.variance, er.variance / 100.0);
  std::printf("exit radiance variance / %.1f, mean %.3f (raw %.3f, L %.0f, sigma/sqrt(N) %.3f)\n",
              er.variance / ef.variance, ef.mean, er.mean, double{kSky}, standard_error);
}

// The sun 45° up towards +z over a floor with a unit box at the origin: the box top's shadow ends at
// z = -1.5 by geometry. Along each texel column |x| < 0.25 the DC coefficient's crossing of the midpoint
// between the lit level (z < -1.625) and the shadow level (-1.375 < z < -0.625), interpolated linearly
// between texel centres, lies within one texel (0.125 m) of -1.5 with the filter on, as it does off.
TEST(LightmapDenoise, HardShadowEdgeStaysWhereGeometryPutsIt) {
  scenes::Scene scene;
  scene.source = "denoise sun test";
  scene.environment.kind = scenes::EnvironmentKind::kPreetham;
  scene.environment.sun_direction = glm::dvec3(0.0, std::sqrt(0.5), std::sqrt(0.5));
  scenes::MeshInstance floor, box;
  AddQuad(floor, glm::vec3(-2, 0, -2), {0, 0, 4}, {4, 0, 0});
  scenes::mesh::AppendBox(box, glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.5f, 0.0f)), glm::vec3(0.5f),
                          0.5f, 1.0f);
  const int grey = AddMaterial(scene, glm::vec3(0.5f), glm::vec3(0.0f));
  Push(scene, std::move(floor), grey, "floor");
  Push(scene, std::move(box), grey, "box");
  for (const bool denoise : {false, true}) {
    LightmapOptions options;
    options.texels_per_meter = 8.0;
    options.samples = 16;
    options.bounces = 1;
    options.denoise = denoise;
    const Baked b = Bake(scene, options);
    // Column of floor texels by x: (z, DC) pairs.
    std::map<float, std::vector<std::pair<double, double>>> columns;
    for (const LightmapPlanTexel& t : b.session->Plan().texels) {
      if (t.state != LightmapTexelState::kValid || std::abs(t.normal.y - 1.0f) > 1e-6f ||
          t.position.y > 1e-4f || std::abs(t.position.x) > 0.25f)
        continue;
      const LightmapPageImage& page = b.result.pages[t.page];
      columns[t.position.x].push_back(
          {t.position.z, page.sh[1][static_cast<size_t>(t.y) * page.width + t.x]});
    }
    ASSERT_GE(columns.size(), 4u);
    for (auto& [x, column] : columns) {
      std::sort(column.begin(), column.end());
      double lit = 0.0, shadow = 0.0;
      int n_lit = 0, n_shadow = 0;
      for (const auto& [z, dc] : column) {
        if (z < -1.625) lit += dc, ++n_lit;
        if (z > -1.375 && z < -0.625) shadow += dc, ++n_shadow;
      }
      ASSERT_GT(n_lit, 1);
      ASSERT_GT(n_shadow, 3);
      const double mid = 0.5 * (lit / n_lit + shadow / n_shadow);
      double edge = 1e9;
      for (size_t k = 0; k + 1 < column.size(); ++k) {
        const auto [z0, d0] = column[k];
        const auto [z1, d1] = column[k + 1];
        if (d0 >= mid && d1 < mid) {
          edge = z0 + (z1 - z0) * (d0 - mid) / (d0 - d1);
          break;
        }
      }
      EXPECT_NEAR(edge, -1.5, 0.125) << "x " << x << (denoise ? " denoised" : " raw");
    }
  }
}

// The filtered page does not depend on the number of threads.
TEST(LightmapDenoise, ResultIsIndependentOfThreads) {
  scenes::Scene scene = UniformSkyScene(1000.0f);
  scenes::MeshInstance floor, wall;
  AddQuad(floor, glm::vec3(-1, 0, -1), {0, 0, 2}, {2, 0, 0});
  AddQuad(wall, glm::vec3(-1, 0, -1), {2, 0, 0}, {0, 1, 0});
  const int grey = AddMaterial(scene, glm::vec3(0.5f), glm::vec3(0.0f));
  Push(scene, std::move(floor), grey, "floor");
  Push(scene, std::move(wall), grey, "wall");
  std::vector<std::vector<float>> first;
  for (uint32_t threads : {1u, 2u, 3u}) {
    LightmapOptions options;
    options.texels_per_meter = 8.0;
    options.samples = 4;
    options.threads = threads;
    const Baked b = Bake(scene, options);
    std::vector<std::vector<float>> pages;
    for (const LightmapPageImage& page : b.result.pages)
      for (const std::vector<float>& c : page.sh) pages.push_back(c);
    if (first.empty())
      first = pages;
    else
      EXPECT_EQ(pages, first) << threads << " threads";
  }
}

}  // namespace
}  // namespace xs::bake
