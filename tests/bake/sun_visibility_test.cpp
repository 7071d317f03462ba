// Tests for bake/sun_visibility.h: an unoccluded plane is fully lit, a plane under an opaque square is dark
// below it and lit far outside, a wide cone gives a penumbra, self-shadowing, facing-away vertices, the
// whole-scene convenience, determinism across runs and thread counts, errors as values.
#include "bake/sun_visibility.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include "tests/bake/bake_test_mesh.h"

namespace xs::bake {
namespace {

using test::Mesh;

// A (cells + 1)² vertex grid over [-half, half]² at z = 0, normal +z; vertex (i, j) is j·(cells + 1) + i.
Mesh Grid(int cells, float half) {
  Mesh m;
  const auto row = static_cast<uint32_t>(cells + 1);
  for (int j = 0; j <= cells; ++j) {
    for (int i = 0; i <= cells; ++i) {
      m.positions.emplace_back(-half + 2 * half * static_cast<float>(i) / static_cast<float>(cells),
                               -half + 2 * half * static_cast<float>(j) / static_cast<float>(cells), 0.0f);
      m.normals.emplace_back(0.0f, 0.0f, 1.0f);
    }
  }
  for (uint32_t j = 0; j < static_cast<uint32_t>(cells); ++j) {
    for (uint32_t i = 0; i < static_cast<uint32_t>(cells); ++i) {
      const uint32_t a = j * row + i;
      for (uint32_t k : {a, a + 1, a + row + 1, a, a + row + 1, a + row}) m.indices.push_back(k);
    }
  }
  return m;
}

// The square [-1, 1]² at height z, facing down.
Mesh Roof(float z) {
  Mesh m;
  m.AddQuad({-1, -1, z}, {-1, 1, z}, {1, 1, z}, {1, -1, z});
  return m;
}

std::size_t GridVertex(int cells, int i, int j) { return static_cast<std::size_t>(j * (cells + 1) + i); }

TEST(SunVisibility, UnoccludedPlaneIsOne) {
  const Mesh plane = Grid(4, 2.0f);
  for (const glm::dvec3& l : {glm::dvec3(0, 0, 1), glm::dvec3(0.3, -0.2, 1), glm::dvec3(1, 1, 0.1)}) {
    SunVisibilityOptions options;
    options.strata = 8;
    auto r = BakeDirectionalVisibility(plane.View("plane"), {}, 5.0 * l, options);
    ASSERT_TRUE(r.has_value()) << r.error().message;
    ASSERT_EQ(r->visibility.size(), plane.positions.size());
    for (float v : r->visibility) EXPECT_EQ(v, 1.0f);
    EXPECT_EQ(r->facing_away_vertices, 0u);
    EXPECT_EQ(r->zero_normal_vertices, 0u);
    EXPECT_NEAR(r->ray_epsilon, 1e-4 * std::sqrt(32.0), 1e-12);
  }
}

TEST(SunVisibility, PlaneUnderOpaqueSquareIsDarkBelowAndLitOutside) {
  const int cells = 10;
  const Mesh plane = Grid(cells, 5.0f);  // 1 m spacing
  const Mesh roof = Roof(1.0f);
  const PrtMeshView occluders[] = {roof.View("roof")};
  auto r = BakeDirectionalVisibility(plane.View("plane"), occluders, glm::dvec3(0, 0, 1));
  ASSERT_TRUE(r.has_value()) << r.error().message;
  EXPECT_EQ(r->visibility[GridVertex(cells, 5, 5)], 0.0f);  // the centre
  for (int j = 0; j <= cells; ++j) {
    for (int i = 0; i <= cells; ++i) {
      const int di = std::abs(i - 5), dj = std::abs(j - 5);
      const float v = r->visibility[GridVertex(cells, i, j)];
      if (di == 0 && dj == 0) {
        EXPECT_EQ(v, 0.0f);
      } else if (di >= 2 || dj >= 2) {
        EXPECT_EQ(v, 1.0f) << i << "," << j;  // far outside the roof's shadow
      }
    }
  }
  // A sun 45 degrees up along +x moves the shadow by -1 m: a ray from (x, 0, 0) meets the roof's plane at
  // x + 1, so x in (-2, 0) is shadowed.
  auto slanted = BakeDirectionalVisibility(plane.View("plane"), occluders, glm::dvec3(1, 0, 1));
  ASSERT_TRUE(slanted.has_value());
  EXPECT_EQ(slanted->visibility[GridVertex(cells, 4, 5)], 0.0f);  // (-1, 0)
  EXPECT_EQ(slanted->visibility[GridVertex(cells, 6, 5)], 1.0f);  // (1, 0), under the roof but lit
  EXPECT_EQ(slanted->visibility[GridVertex(cells, 2, 5)], 1.0f);  // (-3, 0)
}

TEST(SunVisibility, WideConeGivesPenumbraStrictlyBetween) {
  const int cells = 10;
  const Mesh plane = Grid(cells, 5.0f);
  const Mesh roof = Roof(1.0f);
  const PrtMeshView occluders[] = {roof.View("roof")};
  SunVisibilityOptions options;
  options.angular_radius_rad = 0.3;  // footprint radius tan(0.3) = 0.31 m at the roof's height
  options.strata = 16;
  auto r = BakeDirectionalVisibility(plane.View("plane"), occluders, glm::dvec3(0, 0, 1), options);
  ASSERT_TRUE(r.has_value()) << r.error().message;
  // Directly below the roof's edge (x = 1, y = 0) the edge splits the cone in half.
  const float edge = r->visibility[GridVertex(cells, 6, 5)];
  std::printf("penumbra under the edge: V = %.4f (expected 0.5)\n", edge);
  EXPECT_GT(edge, 0.0f);
  EXPECT_LT(edge, 1.0f);
  EXPECT_NEAR(edge, 0.5, 0.05);
  // Below a corner (1, 1) a quarter of the cone is blocked.
  const float corner = r->visibility[GridVertex(cells, 6, 6)];
  std::printf("penumbra under the corner: V = %.4f (expected 0.75)\n", corner);
  EXPECT_NEAR(corner, 0.75, 0.05);
  // The umbra and the fully lit region stay exact.
  EXPECT_EQ(r->visibility[GridVertex(cells, 5, 5)], 0.0f);
  EXPECT_EQ(r->visibility[GridVertex(cells, 8, 5)], 1.0f);
  // The real sun's penumbra at 1 m is 9 mm wide: 0.1 m inside the edge is 0 and 0.1 m outside is 1.
  Mesh strip;
  strip.AddQuad({0.9f, -0.1f, 0}, {1.1f, -0.1f, 0}, {1.1f, 0.1f, 0}, {0.9f, 0.1f, 0});
  auto hard = BakeDirectionalVisibility(strip.View("strip"), occluders, glm::dvec3(0, 0, 1));
  ASSERT_TRUE(hard.has_value());
  EXPECT_EQ(hard->visibility[0], 0.0f);
  EXPECT_EQ(hard->visibility[1], 1.0f);
}

TEST(SunVisibility, ReceiverShadowsItself) {
  // One mesh: a floor and, above its middle, a roof facing down.
  Mesh m = Grid(4, 2.0f);
  const Mesh roof = Roof(1.0f);
  const auto base = static_cast<uint32_t>(m.positions.size());
  m.positions.insert(m.positions.end(), roof.positions.begin(), roof.positions.end());
  m.normals.insert(m.normals.end(), roof.normals.begin(), roof.normals.end());
  for (uint32_t i : roof.indices) m.indices.push_back(base + i);
  auto r = BakeDirectionalVisibility(m.View("self"), {}, glm::dvec3(0, 0, 1));
  ASSERT_TRUE(r.has_value()) << r.error().message;
  EXPECT_EQ(r->visibility[GridVertex(4, 2, 2)], 0.0f);                           // the floor's centre
  EXPECT_EQ(r->visibility[GridVertex(4, 0, 0)], 1.0f);                           // its corner
  for (uint32_t v = base; v < base + 4; ++v) EXPECT_EQ(r->visibility[v], 0.0f);  // the roof faces away
  EXPECT_EQ(r->facing_away_vertices, 4u);
}

TEST(SunVisibility, FacingAwayAndZeroNormalsAreZero) {
  Mesh plane = Grid(2, 1.0f);
  // Below the horizon, and exactly grazing.
  for (const glm::dvec3& l : {glm::dvec3(0, 0, -1), glm::dvec3(0.5, 0.2, -0.01), glm::dvec3(1, 0, 0)}) {
    auto r = BakeDirectionalVisibility(plane.View("plane"), {}, l);
    ASSERT_TRUE(r.has_value()) << r.error().message;
    for (float v : r->visibility) EXPECT_EQ(v, 0.0f);
    EXPECT_EQ(r->facing_away_vertices, plane.positions.size());
  }
  // Per vertex: tilt one normal away; zero another.
  plane.normals[1] = glm::vec3(0, 0, -1);
  plane.normals[2] = glm::vec3(0);
  auto r = BakeDirectionalVisibility(plane.View("plane"), {}, glm::dvec3(0, 0, 1));
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->visibility[0], 1.0f);
  EXPECT_EQ(r->visibility[1], 0.0f);
  EXPECT_EQ(r->visibility[2], 0.0f);
  EXPECT_EQ(r->facing_away_vertices, 1u);
  EXPECT_EQ(r->zero_normal_vertices, 1u);
  // A cone reaching below the tangent plane loses that part: light 0.2 rad above the horizon with a 0.4 rad
  // cone sees well under the whole disk but more than nothing.
  Mesh lone = Grid(1, 1.0f);
  SunVisibilityOptions wide;
  wide.angular_radius_rad = 0.4;
  wide.strata = 16;
  auto g =
      BakeDirectionalVisibility(lone.View("lone"), {}, glm::dvec3(std::cos(0.2), 0, std::sin(0.2)), wide);
  ASSERT_TRUE(g.has_value());
  EXPECT_GT(g->visibility[0], 0.5f);
  EXPECT_LT(g->visibility[0], 0.95f);
}

TEST(SunVisibility, DeterministicAndThreadCountIndependent) {
  const int cells = 16;
  const Mesh plane = Grid(cells, 2.0f);
  const Mesh roof = Roof(0.5f);
  const PrtMeshView occluders[] = {roof.View("roof")};
  const glm::dvec3 l(0.2, 0.1, 1.0);
  SunVisibilityOptions options;
  options.angular_radius_rad = 0.25;
  options.strata = 6;
  options.seed = 42;
  auto a = BakeDirectionalVisibility(plane.View("plane"), occluders, l, options);
  auto b = BakeDirectionalVisibility(plane.View("plane"), occluders, l, options);
  SunVisibilityOptions serial = options;
  serial.parallel = false;
  auto c = BakeDirectionalVisibility(plane.View("plane"), occluders, l, serial);
  std::optional<core::Expected<SunVisibilityResult>> d;
  {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    d.emplace(BakeDirectionalVisibility(plane.View("plane"), occluders, l, options));
  }
  ASSERT_TRUE(a && b && c && d->has_value());
  std::size_t penumbra = 0;
  for (std::size_t v = 0; v < plane.positions.size(); ++v) {
    EXPECT_EQ(a->visibility[v], b->visibility[v]);
    EXPECT_EQ(a->visibility[v], c->visibility[v]);
    EXPECT_EQ(a->visibility[v], (*d)->visibility[v]);
    penumbra += a->visibility[v] > 0.0f && a->visibility[v] < 1.0f;
  }
  EXPECT_GT(penumbra, 0u);
  // Another seed moves penumbra values, within the stratification error.
  SunVisibilityOptions other = options;
  other.seed = 43;
  auto e = BakeDirectionalVisibility(plane.View("plane"), occluders, l, other);
  ASSERT_TRUE(e.has_value());
  bool differs = false;
  for (std::size_t v = 0; v < plane.positions.size(); ++v) {
    differs |= a->visibility[v] != e->visibility[v];
    EXPECT_NEAR(a->visibility[v], e->visibility[v], 0.3);
  }
  EXPECT_TRUE(differs);
}

TEST(SunVisibility, SceneConvenienceBakesEveryMeshAgainstAll) {
  scenes::Scene scene;
  const Mesh plane = Grid(4, 2.0f);
  const Mesh roof = Roof(1.0f);
  Mesh top = Roof(1.01f);  // above the roof, facing up
  for (glm::vec3& n : top.normals) n = -n;
  const std::pair<const char*, const Mesh*> parts[] = {{"floor", &plane}, {"roof", &roof}, {"top", &top}};
  for (const auto& [name, mesh] : parts) {
    scenes::MeshInstance mi;
    mi.name = name;
    mi.positions = mesh->positions;
    mi.normals = mesh->normals;
    mi.indices = mesh->indices;
    scene.meshes.push_back(mi);
  }
  scene.meshes.push_back(scenes::MeshInstance{});  // an empty mesh is fine
  scene.meshes.back().name = "empty";
  auto r = BakeSceneSunVisibility(scene, glm::dvec3(0, 0, 2));
  ASSERT_TRUE(r.has_value()) << r.error().message;
  ASSERT_EQ(r->size(), 4u);
  ASSERT_EQ((*r)[0].size(), plane.positions.size());
  EXPECT_EQ((*r)[0][GridVertex(4, 2, 2)], 0.0f);
  EXPECT_EQ((*r)[0][GridVertex(4, 0, 0)], 1.0f);
  for (float v : (*r)[1]) EXPECT_EQ(v, 0.0f);  // faces away
  for (float v : (*r)[2]) EXPECT_EQ(v, 1.0f);  // on top of everything
  EXPECT_TRUE((*r)[3].empty());
  // Matches the single-mesh bake with the others as occluders.
  const PrtMeshView others[] = {roof.View("roof"), top.View("top")};
  auto single = BakeDirectionalVisibility(plane.View("floor"), others, glm::dvec3(0, 0, 1));
  ASSERT_TRUE(single.has_value());
  EXPECT_EQ(single->visibility, (*r)[0]);

  // The roof and the top as glass: they cast no shadow, so the floor is lit; the roof (still a receiver)
  // faces away. With only the top as glass, the roof still shadows the floor's centre.
  const uint8_t glass_flags[] = {1, 0, 0, 1};
  auto glass = BakeSceneSunVisibility(scene, glm::dvec3(0, 0, 1), {}, glass_flags);
  ASSERT_TRUE(glass.has_value()) << glass.error().message;
  for (float v : (*glass)[0]) EXPECT_EQ(v, 1.0f);
  for (float v : (*glass)[1]) EXPECT_EQ(v, 0.0f);
  const uint8_t top_glass[] = {1, 1, 0, 1};
  auto roofed = BakeSceneSunVisibility(scene, glm::dvec3(0, 0, 1), {}, top_glass);
  ASSERT_TRUE(roofed.has_value());
  EXPECT_EQ((*roofed)[0][GridVertex(4, 2, 2)], 0.0f);
  EXPECT_EQ((*roofed)[0][GridVertex(4, 0, 0)], 1.0f);
  const uint8_t short_flags[] = {1, 1};
  auto mismatch = BakeSceneSunVisibility(scene, glm::dvec3(0, 0, 1), {}, short_flags);
  ASSERT_FALSE(mismatch.has_value());
  EXPECT_NE(mismatch.error().message.find("2 casts_shadow flags for 4 meshes"), std::string::npos);

  scene.meshes[1].indices[4] = 99;
  auto bad = BakeSceneSunVisibility(scene, glm::dvec3(0, 0, 1));
  ASSERT_FALSE(bad.has_value());
  EXPECT_NE(bad.error().message.find("'roof'"), std::string::npos) << bad.error().message;
  EXPECT_NE(bad.error().message.find("index 4"), std::string::npos) << bad.error().message;
}

TEST(SunVisibility, MalformedInputsAreErrors) {
  Mesh quad;
  quad.AddQuad({-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0});
  const glm::dvec3 up(0, 0, 1);
  Mesh bad = quad;
  bad.indices[5] = 9;
  auto r = BakeDirectionalVisibility(bad.View("bad"), {}, up);
  ASSERT_FALSE(r.has_value());
  EXPECT_NE(r.error().message.find("sun visibility"), std::string::npos) << r.error().message;
  EXPECT_NE(r.error().message.find("index 5"), std::string::npos) << r.error().message;
  EXPECT_NE(r.error().message.find("is 9"), std::string::npos) << r.error().message;

  const PrtMeshView occluders[] = {bad.View("occ")};
  auto ro = BakeDirectionalVisibility(quad.View("quad"), occluders, up);
  ASSERT_FALSE(ro.has_value());
  EXPECT_NE(ro.error().message.find("'occ'"), std::string::npos);

  Mesh nan = quad;
  nan.positions[2].y = std::nanf("");
  auto rn = BakeDirectionalVisibility(nan.View("nan"), {}, up);
  ASSERT_FALSE(rn.has_value());
  EXPECT_NE(rn.error().message.find("position 2"), std::string::npos) << rn.error().message;

  Mesh nan_normal = quad;
  nan_normal.normals[1].x = std::numeric_limits<float>::infinity();
  EXPECT_FALSE(BakeDirectionalVisibility(nan_normal.View("n"), {}, up).has_value());
  Mesh short_indices = quad;
  short_indices.indices.pop_back();
  EXPECT_FALSE(BakeDirectionalVisibility(short_indices.View("s"), {}, up).has_value());
  Mesh few_normals = quad;
  few_normals.normals.pop_back();
  EXPECT_FALSE(BakeDirectionalVisibility(few_normals.View("f"), {}, up).has_value());

  EXPECT_FALSE(BakeDirectionalVisibility(quad.View("q"), {}, glm::dvec3(0)).has_value());
  EXPECT_FALSE(BakeDirectionalVisibility(quad.View("q"), {}, glm::dvec3(0, std::nan(""), 1)).has_value());
  EXPECT_FALSE(BakeSceneSunVisibility(scenes::Scene{}, glm::dvec3(0)).has_value());
  for (double radius : {-0.1, 1.6, std::nan("")}) {
    SunVisibilityOptions o;
    o.angular_radius_rad = radius;
    EXPECT_FALSE(BakeDirectionalVisibility(quad.View("q"), {}, up, o).has_value()) << radius;
  }
  for (uint32_t strata : {0u, 1025u}) {
    SunVisibilityOptions o;
    o.strata = strata;
    EXPECT_FALSE(BakeDirectionalVisibility(quad.View("q"), {}, up, o).has_value()) << strata;
  }
  SunVisibilityOptions neg;
  neg.ray_epsilon_relative = -1;
  EXPECT_FALSE(BakeDirectionalVisibility(quad.View("q"), {}, up, neg).has_value());

  // Empty receiver: empty result; a zero cone radius is a hard shadow, not an error.
  Mesh empty;
  auto re = BakeDirectionalVisibility(empty.View("empty"), {}, up);
  ASSERT_TRUE(re.has_value());
  EXPECT_TRUE(re->visibility.empty());
  SunVisibilityOptions point;
  point.angular_radius_rad = 0;
  auto rp = BakeDirectionalVisibility(quad.View("q"), {}, up, point);
  ASSERT_TRUE(rp.has_value());
  for (float v : rp->visibility) EXPECT_EQ(v, 1.0f);
}

}  // namespace
}  // namespace xs::bake
