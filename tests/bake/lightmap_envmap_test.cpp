// The light-map bake under an environment map (--envmap): the sky of the bake is the map, sampled by the
// frame's own rule (scenes/environment_sampling.h), and the map's identity is part of the scene hash.
#include <gtest/gtest.h>

#include <memory>
#include <numbers>

#include "bake/lightmap/lightmap_bake.h"
#include "shaders_cpp/math/lightmap_decode.h"
#include "shaders_cpp/math/sky_map.h"
#include "tests/bake/lightmap_test_scene.h"

namespace xs::bake {
namespace {

using namespace test;  // NOLINT(google-build-using-namespace)

// A W x W/2 equirect map: L where the map direction's x > 0 (or everywhere when `half` is false), else 0.
std::shared_ptr<const scenes::EnvironmentMapImage> EquirectMap(float radiance, bool half, uint32_t w = 64) {
  auto map = std::make_shared<scenes::EnvironmentMapImage>();
  map->source = "test map";
  map->layout = scenes::EnvironmentMapLayout::kEquirect;
  map->width_px = w;
  map->height_px = w / 2;
  map->rgb.assign(static_cast<size_t>(w) * (w / 2) * 3, 0.0f);
  for (uint32_t y = 0; y < w / 2; ++y) {
    for (uint32_t x = 0; x < w; ++x) {
      const glm::dvec3 d = shaders::EquirectPixelDirection(x, y, w, w / 2);
      if (half && !(d.x > 0.0)) continue;
      for (size_t c = 0; c < 3; ++c) map->rgb[(static_cast<size_t>(y) * w + x) * 3 + c] = radiance;
    }
  }
  return map;
}

scenes::Scene MapScene(std::shared_ptr<const scenes::EnvironmentMapImage> map) {
  scenes::Scene scene;
  scene.source = "envmap test";
  scene.environment.kind = scenes::EnvironmentKind::kMap;
  scene.environment.map = std::move(map);
  scene.environment.sun_disk = scene.environment.sun_light = false;
  return scene;
}

// Exit radiance E(n)/π of every valid texel whose normal is `facing`.
std::vector<double> ExitRadiance(const Baked& b, const glm::vec3& facing) {
  std::vector<double> out;
  for (const LightmapPlanTexel& t : b.session->Plan().texels) {
    if (t.state != LightmapTexelState::kValid || glm::dot(t.normal, facing) < 0.999f) continue;
    const LightmapPageImage& page = b.result.pages[t.page];
    shaders::LightmapTexelSh9 texel;
    texel.coefficients = TexelSh(page, static_cast<size_t>(t.y) * page.width + t.x);
    out.push_back(shaders::LightmapExitRadiance(texel, glm::dvec3(facing)).g);
  }
  return out;
}

// A uniform-white map of radiance L on an open floor: E/π = L, as under the uniform sky (the DC half exact,
// the band-1 half within the jittered strata's 0.3 % sigma at 32 samples: 2 % allowed).
TEST(LightmapEnvmap, UniformWhiteMapGivesTheFloorTheMapsRadiance) {
  constexpr float kL = 800.0f;
  scenes::Scene scene = MapScene(EquirectMap(kL, false));
  scenes::MeshInstance floor;
  AddQuad(floor, glm::vec3(-1, 0, -1), {0, 0, 2}, {2, 0, 0});
  Push(scene, std::move(floor), AddMaterial(scene, glm::vec3(0.5f), glm::vec3(0.0f)), "floor");
  LightmapOptions options;
  options.samples = 32;
  const Baked b = Bake(scene, options);
  const std::vector<double> exit = ExitRadiance(b, {0, 1, 0});
  ASSERT_EQ(exit.size(), 64u);
  for (double e : exit) EXPECT_NEAR(e, kL, 0.02 * kL);
}

// A map bright only where x > 0: a wall facing +X sees exactly that hemisphere (E/π = L but for the
// bilinear blend of the one texel column at the boundary, at grazing angles: 3 % allowed); a wall facing -X
// sees the dark half (at most the boundary column's blend: < 2 % of L). Turning the map 180° about +Y swaps
// the two walls.
TEST(LightmapEnvmap, HemisphereMapLightsOnlyTheWallThatFacesIt) {
  constexpr float kL = 500.0f;
  for (const double rotation : {0.0, std::numbers::pi}) {
    scenes::Scene scene = MapScene(EquirectMap(kL, true));
    scene.environment.map_rotation_rad = rotation;
    scenes::MeshInstance east, west;
    AddQuad(east, glm::vec3(0, 0, 0), {0, 2, 0}, {0, 0, 2});   // x = 0, facing +x
    AddQuad(west, glm::vec3(-3, 0, 0), {0, 0, 2}, {0, 2, 0});  // x = -3, facing -x
    const int grey = AddMaterial(scene, glm::vec3(0.5f), glm::vec3(0.0f));
    Push(scene, std::move(east), grey, "east");
    Push(scene, std::move(west), grey, "west");
    LightmapOptions options;
    options.samples = 32;
    options.bounces = 0;
    const Baked b = Bake(scene, options);
    const bool turned = rotation != 0.0;
    const std::vector<double> lit = ExitRadiance(b, turned ? glm::vec3(-1, 0, 0) : glm::vec3(1, 0, 0));
    const std::vector<double> dark = ExitRadiance(b, turned ? glm::vec3(1, 0, 0) : glm::vec3(-1, 0, 0));
    ASSERT_EQ(lit.size(), 64u);
    ASSERT_EQ(dark.size(), 64u);
    for (double e : lit) EXPECT_NEAR(e, kL, 0.03 * kL) << "rotation " << rotation;
    for (double e : dark) EXPECT_LT(std::abs(e), 0.02 * kL) << "rotation " << rotation;
  }
}

// The map's texels and rotation are part of the scene hash (a cached bake is never reused for another map);
// the scale already was (radiance_scale).
TEST(LightmapEnvmap, SceneHashNamesTheMap) {
  const scenes::Scene a = MapScene(EquirectMap(1.0f, true));
  scenes::Scene b = MapScene(EquirectMap(1.0f, false));
  scenes::Scene c = MapScene(EquirectMap(1.0f, true));
  c.environment.map_rotation_rad = 0.5;
  scenes::Scene d = MapScene(EquirectMap(1.0f, true));
  d.environment.radiance_scale = 2.0f;
  const scenes::Scene same = MapScene(EquirectMap(1.0f, true));
  EXPECT_EQ(SceneContentHash(a), SceneContentHash(same));
  EXPECT_NE(SceneContentHash(a), SceneContentHash(b));
  EXPECT_NE(SceneContentHash(a), SceneContentHash(c));
  EXPECT_NE(SceneContentHash(a), SceneContentHash(d));
}

}  // namespace
}  // namespace xs::bake
