// The studio default (scenes/studio_environment.h): its stated luminance distribution, and a white
// Lambertian sphere under it at the metered exposure neither clipped nor crushed on the display.
#include "scenes/studio_environment.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>

#include "frame/environment.h"
#include "frame/frame.h"
#include "xenos_formats/hdr_scheme.h"

namespace xs::frame {
namespace {

TEST(StudioEnvironment, LuminanceIsTheStatedGradientAndKey) {
  EXPECT_DOUBLE_EQ(scenes::StudioRelativeLuminance(0.0, -1.0, 0.0), 0.35);  // straight down: no key (d.k < 0)
  EXPECT_DOUBLE_EQ(scenes::StudioRelativeLuminance(1.0, 0.0, 0.0), 0.6);    // the horizon at +X: d.k < 0
  const double kn = std::sqrt(1.0 + 4.0 + 2.25);
  EXPECT_NEAR(scenes::StudioRelativeLuminance(-1.0 / kn, 2.0 / kn, 1.5 / kn),
              0.35 + 0.25 * (2.0 / kn + 1.0) + 6.0, 1e-12);
  // The map holds L at its texel centres: straight up (the top row's centre, sampled bilinearly) is
  // 0.85 L0 up to the top row's distance from the pole and the key's tail there.
  const scenes::SceneEnvironment env = scenes::StudioEnvironment();
  EXPECT_EQ(env.kind, scenes::EnvironmentKind::kMap);
  EXPECT_FALSE(env.sun_light);
  const glm::dvec3 down = frame::EnvironmentMapRadiance(env, glm::dvec3(0.0, -1.0, 0.0));
  EXPECT_NEAR(down.g, 0.35 * scenes::kStudioLuminance, 1e-3 * scenes::kStudioLuminance);
  EXPECT_EQ(down.r, down.g);
  EXPECT_EQ(down.b, down.g);
}

scenes::MeshInstance UvSphere(float radius, int material) {
  scenes::MeshInstance mesh;
  mesh.name = "sphere";
  mesh.material = material;
  constexpr int kRings = 24, kSegments = 48;
  for (int r = 0; r <= kRings; ++r)
    for (int s = 0; s <= kSegments; ++s) {
      const double phi = std::numbers::pi * r / kRings, theta = 2.0 * std::numbers::pi * s / kSegments;
      const glm::vec3 n(static_cast<float>(std::sin(phi) * std::cos(theta)),
                        static_cast<float>(std::cos(phi)),
                        static_cast<float>(-std::sin(phi) * std::sin(theta)));
      mesh.positions.push_back(n * radius);
      mesh.normals.push_back(n);
      mesh.texcoords0.push_back(glm::vec2(0.0f));
      mesh.colors.push_back(glm::vec4(1.0f));
    }
  for (int r = 0; r < kRings; ++r)
    for (int s = 0; s < kSegments; ++s) {
      const uint32_t a = static_cast<uint32_t>(r * (kSegments + 1) + s), b = a + kSegments + 1;
      mesh.indices.insert(mesh.indices.end(), {a, b, a + 1, a + 1, b, b + 1});
    }
  return mesh;
}

struct SphereCodes {
  int lo = 255, hi = 0;
  float exposure_stops = 0.0f;
};

// The display codes of the unit white Lambertian sphere, auto-exposed, 64 x 64 under `env` (pixels within
// 15 px of the centre: the default camera fits the bounding sphere (radius sqrt(3)) to the 45 degree field
// of view, so the silhouette's radius is about 32 / sqrt(3) = 18.5 px).
SphereCodes WhiteSphereCodes(const scenes::SceneEnvironment& env, float meter_background_weight) {
  scenes::Scene scene;
  scene.source = "white_sphere";
  scenes::SceneMaterial white;
  white.name = "white";
  white.metallic_factor = 0.0f;
  white.roughness_factor = 1.0f;
  scene.materials = {white};
  scene.meshes.push_back(UvSphere(1.0f, 0));
  scene.bounds = scenes::ComputeBounds(scene.meshes);
  scene.camera = scenes::DefaultCamera(scene.bounds);
  scene.environment = env;
  frame::PrepareOptions prepare;
  prepare.prt_strata = 4;
  prepare.envmap_face_px = 16;
  prepare.sky_sh_face_px = 16;
  prepare.talk_area_tables = true;
  core::Expected<std::shared_ptr<const frame::PreparedScene>> prepared = frame::PrepareScene(scene, prepare);
  EXPECT_TRUE(prepared) << prepared.error().message;
  SphereCodes codes;
  if (!prepared) return codes;
  frame::FrameOptions options;
  options.scheme = *formats::ParseHdrScheme("7e3");
  options.width_px = 64;
  options.height_px = 64;
  options.bloom = false;
  options.meter_background_weight = meter_background_weight;
  core::Expected<frame::FrameResult> result = frame::RenderFrame(**prepared, options);
  EXPECT_TRUE(result) << result.error().message;
  if (!result) return codes;
  codes.exposure_stops = result->stats.exposure_stops;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      const double dx = x + 0.5 - 32.0, dy = y + 0.5 - 32.0;
      if (dx * dx + dy * dy > 15.0 * 15.0) continue;
      const size_t i = (static_cast<size_t>(y) * 64 + static_cast<size_t>(x)) * 4;
      for (int c = 0; c < 3; ++c) {
        codes.lo = std::min<int>(codes.lo, result->display.pixels[i + static_cast<size_t>(c)]);
        codes.hi = std::max<int>(codes.hi, result->display.pixels[i + static_cast<size_t>(c)]);
      }
    }
  return codes;
}

// A dark studio as the camera sees it: 0.5 cd/m^2 behind the model (every direction the default camera, on
// the +Z side looking along -Z, sees past it), the lights behind the camera — a 40 cd/m^2 wall over
// d.z > 0.2 and a small 400 cd/m^2 softbox (1.5 % of the sphere) up and to the left — lighting the model's
// visible side. The background is 80 times darker than the wall: metering every pixel alike exposed for it.
scenes::SceneEnvironment DarkStudio() {
  constexpr uint32_t kW = 128, kH = 64;
  auto map = std::make_shared<scenes::EnvironmentMapImage>();
  map->source = "dark studio (test)";
  map->layout = scenes::EnvironmentMapLayout::kEquirect;
  map->width_px = kW;
  map->height_px = kH;
  const glm::dvec3 key = glm::normalize(glm::dvec3(-1.0, 2.0, 1.5));
  for (uint32_t py = 0; py < kH; ++py)
    for (uint32_t px = 0; px < kW; ++px) {
      const glm::dvec3 d = shaders::EquirectPixelDirection(px, py, kW, kH);
      const float l = glm::dot(d, key) > 0.97 ? 400.0f : d.z > 0.2 ? 40.0f : 0.5f;
      for (int c = 0; c < 3; ++c) map->rgb.push_back(l);
    }
  scenes::SceneEnvironment env;
  env.kind = scenes::EnvironmentKind::kMap;
  env.map = map;
  env.sun_light = false;
  env.sun_disk = false;
  return env;
}

// The meter weights geometry over background (frame/meter_pass.cpp): under a dark map with a small bright
// part the white sphere reads, where metering every pixel alike exposed for the dark background and blew
// the sphere out.
TEST(StudioEnvironment, TheMeterWeightsTheModelOverADarkBackground) {
  const SphereCodes weighted = WhiteSphereCodes(DarkStudio(), frame::FrameOptions{}.meter_background_weight);
  const SphereCodes alike = WhiteSphereCodes(DarkStudio(), 1.0f);
  std::printf(
      "dark studio: geometry-weighted meter %+.2f stops, codes %d..%d; every pixel alike %+.2f stops, "
      "codes %d..%d\n",
      weighted.exposure_stops, weighted.lo, weighted.hi, alike.exposure_stops, alike.lo, alike.hi);
  EXPECT_LT(weighted.hi, 250) << "the lit side clips";
  EXPECT_GT(weighted.lo, 40) << "the dark side is crushed";
  EXPECT_GT(weighted.hi - weighted.lo, 30) << "no shape";
  // The old reading on the same frame clipped the lit side: the weighting is what fixes it.
  EXPECT_GE(alike.hi, 250);
  EXPECT_GT(alike.exposure_stops, weighted.exposure_stops + 1.0f);
}

TEST(StudioEnvironment, WhiteLambertianSphereIsNeitherClippedNorCrushed) {
  scenes::Scene scene;
  scene.source = "studio_test";
  scenes::SceneMaterial white;
  white.name = "white";
  white.metallic_factor = 0.0f;
  white.roughness_factor = 1.0f;
  scene.materials = {white};
  scene.meshes.push_back(UvSphere(1.0f, 0));
  scene.bounds = scenes::ComputeBounds(scene.meshes);
  scene.camera = scenes::DefaultCamera(scene.bounds);
  scene.environment = scenes::StudioEnvironment();
  frame::PrepareOptions prepare;
  prepare.prt_strata = 4;
  prepare.envmap_face_px = 16;
  prepare.sky_sh_face_px = 16;
  prepare.talk_area_tables = true;
  core::Expected<std::shared_ptr<const frame::PreparedScene>> prepared = frame::PrepareScene(scene, prepare);
  ASSERT_TRUE(prepared) << prepared.error().message;
  frame::FrameOptions options;
  options.scheme = *formats::ParseHdrScheme("7e3");
  options.width_px = 64;
  options.height_px = 64;
  options.bloom = false;
  core::Expected<frame::FrameResult> result = frame::RenderFrame(**prepared, options);
  ASSERT_TRUE(result) << result.error().message;
  // The default camera fits the bounding sphere (radius sqrt(3)) to the 45 degree field of view, so the
  // unit sphere's silhouette has a radius of about 32 / sqrt(3) = 18.5 px around the centre; pixels within
  // 15 px are on the sphere.
  int lo = 255, hi = 0;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      const double dx = x + 0.5 - 32.0, dy = y + 0.5 - 32.0;
      if (dx * dx + dy * dy > 15.0 * 15.0) continue;
      const size_t i = (static_cast<size_t>(y) * 64 + static_cast<size_t>(x)) * 4;
      for (int c = 0; c < 3; ++c) {
        lo = std::min<int>(lo, result->display.pixels[i + static_cast<size_t>(c)]);
        hi = std::max<int>(hi, result->display.pixels[i + static_cast<size_t>(c)]);
      }
    }
  EXPECT_LT(hi, 250) << "the lit side clips";
  EXPECT_GT(lo, 40) << "the dark side is crushed";
  EXPECT_GT(hi - lo, 30) << "no shape";
  std::printf("white sphere display codes %d..%d\n", lo, hi);
}

}  // namespace
}  // namespace xs::frame
