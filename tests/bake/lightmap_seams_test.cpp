// Seam blending (bake/lightmap/lightmap_seams.h): a smooth cylinder is cut into ~30° charts by the chart
// generator, so every chart boundary is a UV seam of a continuous surface. Measured as a renderer sees it:
// at points along every seam edge (found here from the layout: a mesh edge whose two triangles map it to
// different page positions), the exit radiance of a bilinear fetch from each side's page position, with
// the surface normal there. With blending the two sides agree far better than without.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <tuple>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "bake/lightmap/lightmap_bake.h"
#include "shaders_cpp/math/lightmap_decode.h"
#include "tests/bake/lightmap_test_scene.h"

namespace xs::bake {
namespace {

using namespace test;  // NOLINT(google-build-using-namespace)

// Bilinear fetch between texel centres (clamped at the page's edge) of the 27 SH channels.
shaders::LightmapTexelSh9 Fetch(const LightmapPageImage& page, glm::dvec2 px) {
  const double fx = px.x - 0.5, fy = px.y - 0.5;
  const double x0 = std::floor(fx), y0 = std::floor(fy), ax = fx - x0, ay = fy - y0;
  shaders::LightmapTexelSh9 out;
  for (auto& c : out.coefficients) c = glm::dvec3(0.0);
  for (int j = 0; j < 2; ++j) {
    for (int i = 0; i < 2; ++i) {
      const auto x = static_cast<size_t>(std::clamp<double>(x0 + i, 0.0, page.width - 1.0));
      const auto y = static_cast<size_t>(std::clamp<double>(y0 + j, 0.0, page.height - 1.0));
      const double w = (i ? ax : 1.0 - ax) * (j ? ay : 1.0 - ay);
      for (size_t k = 0; k < 9; ++k)
        out.coefficients[k] +=
            w * glm::dvec3(page.sh[3 * k][y * page.width + x], page.sh[3 * k + 1][y * page.width + x],
                           page.sh[3 * k + 2][y * page.width + x]);
    }
  }
  return out;
}

struct SeamError {
  double rms_relative = 0.0, max_relative = 0.0;
  size_t points = 0;
};

SeamError MeasureSeams(const scenes::Scene& scene, const Baked& b) {
  const LightmapLayout& layout = b.session->Layout();
  const scenes::MeshInstance& mesh = scene.meshes[0];
  const LightmapMeshLayout& ml = layout.meshes[0];
  struct Side {
    size_t tri;
    glm::dvec2 uv0, uv1;
  };
  std::map<std::pair<glm::vec3, glm::vec3>, std::vector<Side>,
           bool (*)(const std::pair<glm::vec3, glm::vec3>&, const std::pair<glm::vec3, glm::vec3>&)>
      edges([](const auto& l, const auto& r) {
        const auto key = [](const auto& e) {
          return std::make_tuple(e.first.x, e.first.y, e.first.z, e.second.x, e.second.y, e.second.z);
        };
        return key(l) < key(r);
      });
  const auto less = [](const glm::vec3& l, const glm::vec3& r) {
    return std::make_tuple(l.x, l.y, l.z) < std::make_tuple(r.x, r.y, r.z);
  };
  for (size_t t = 0; t < mesh.indices.size() / 3; ++t) {
    for (int e = 0; e < 3; ++e) {
      const size_t i = 3 * t + static_cast<size_t>(e), j = 3 * t + static_cast<size_t>((e + 1) % 3);
      glm::vec3 a = mesh.positions[mesh.indices[i]], c = mesh.positions[mesh.indices[j]];
      glm::dvec2 ua = ml.corner_px[i], uc = ml.corner_px[j];
      if (less(c, a)) {
        std::swap(a, c);
        std::swap(ua, uc);
      }
      edges[{a, c}].push_back({t, ua, uc});
    }
  }
  SeamError err;
  double sum2 = 0.0;
  for (const auto& [edge, sides] : edges) {
    if (sides.size() != 2 || (sides[0].uv0 == sides[1].uv0 && sides[0].uv1 == sides[1].uv1)) continue;
    const glm::dvec3 p0(edge.first), p1(edge.second);
    // The surface normal on the edge: radial (the cylinder's axis is +Y through the origin).
    for (int k = 1; k < 10; ++k) {
      const double t = 0.1 * k;
      const glm::dvec3 p = p0 + (p1 - p0) * t;
      if (p.y < 0.2 || p.y > 1.8) continue;  // away from the rims
      const glm::dvec3 n = glm::normalize(glm::dvec3(p.x, 0.0, p.z));
      double exit[2];
      for (int s = 0; s < 2; ++s) {
        const Side& side = sides[static_cast<size_t>(s)];
        const uint32_t page = ml.charts[static_cast<size_t>(ml.triangle_chart[side.tri])].page;
        exit[s] = shaders::LightmapExitRadiance(
                      Fetch(b.result.pages[page], side.uv0 + (side.uv1 - side.uv0) * t), n)
                      .g;
      }
      const double rel = std::fabs(exit[0] - exit[1]) / (0.5 * (exit[0] + exit[1]));
      sum2 += rel * rel;
      err.max_relative = std::max(err.max_relative, rel);
      ++err.points;
    }
  }
  err.rms_relative = std::sqrt(sum2 / static_cast<double>(std::max<size_t>(1, err.points)));
  return err;
}

// A 2 m cylinder of radius 1 m (48 smooth facets) under the Preetham sky and a sun 30° up, 16 samples,
// the denoiser on; 9 points on each seam edge. Without blending the two sides of a seam differ by the
// texels' noise and the half-texel gradient (measured: rms 1.7 %, max 4.2 %); with it the rms relative
// difference is below 0.5 % and at least 5× smaller (measured: rms 0.13 %, max 0.46 %).
TEST(LightmapSeams, BothSidesOfEverySeamAgree) {
  scenes::Scene scene;
  scene.source = "seam test";
  scene.environment.kind = scenes::EnvironmentKind::kPreetham;
  scene.environment.sun_direction = glm::normalize(glm::dvec3(0.3, 0.5, 0.8));
  scenes::MeshInstance cylinder;
  const scenes::mesh::ProfilePoint profile[2] = {{1.0f, 2.0f, {1.0f, 0.0f}}, {1.0f, 0.0f, {1.0f, 0.0f}}};
  scenes::mesh::AppendLathe(cylinder, glm::mat4(1.0f), profile, 48);
  Push(scene, std::move(cylinder), AddMaterial(scene, glm::vec3(0.5f), glm::vec3(0.0f)), "cylinder");
  LightmapOptions options;
  options.texels_per_meter = 8.0;
  options.samples = 16;
  options.bounces = 0;
  options.seams = false;
  const SeamError before = MeasureSeams(scene, Bake(scene, options));
  options.seams = true;
  const Baked blended = Bake(scene, options);
  const SeamError after = MeasureSeams(scene, blended);
  std::printf("seams: %zu points, rms relative difference %.4f -> %.4f, max %.4f -> %.4f\n", after.points,
              before.rms_relative, after.rms_relative, before.max_relative, after.max_relative);
  ASSERT_GE(after.points, 60u);
  EXPECT_EQ(before.points, after.points);
  EXPECT_LT(after.rms_relative, 0.005);
  EXPECT_LT(after.rms_relative * 5.0, before.rms_relative);
  EXPECT_FALSE(blended.session->Plan().seams.empty());
}

// A box's edges are UV seams with a hard crease: no pair is made across them (the lighting of two faces
// meeting at 90° differs for real).
TEST(LightmapSeams, HardCreasesAreNotBlended) {
  scenes::Scene scene = UniformSkyScene(1000.0f);
  scenes::MeshInstance box;
  scenes::mesh::AppendBox(box, glm::mat4(1.0f), glm::vec3(0.5f), 0.5f, 1.0f);
  Push(scene, std::move(box), AddMaterial(scene, glm::vec3(0.5f), glm::vec3(0.0f)), "box");
  LightmapOptions options;
  options.samples = 4;
  const Baked b = Bake(scene, options);
  EXPECT_TRUE(b.session->Plan().seams.empty());
}

}  // namespace
}  // namespace xs::bake
