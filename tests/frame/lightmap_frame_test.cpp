// The frame lit by a light map (frame/lightmap_frame.h, frame/lightmap_cache.h): the closed emitting box
// shows its walls at Le·(1 + ρ·Σρ^k) and no sky, the shipped layout at its analytic value, refusals of a bake
// of another scene, and the cache (first use bakes, the second reuses). Bakes are tiny (a 1 m box at 4
// texels per metre, 32 samples) so this file stays well under a second of bake time.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>

#include <unistd.h>

#include "bake/lightmap/lightmap_bake.h"
#include "bake/lightmap/lightmap_files.h"
#include "frame/frame.h"
#include "frame/lightmap_cache.h"
#include "frame/lightmap_frame.h"
#include "tests/frame/frame_test_mesh.h"
#include "xenos_formats/hdr_scheme.h"

namespace xs::frame {
namespace {

constexpr float kRho = 0.5f, kLe = 100.0f, kSky = 1.0e6f;
constexpr uint32_t kBounces = 3;

using frame_test::AddQuad;  // tests/frame/frame_test_mesh.h

// The closed box [0, 1]^3, one quad per wall, faces inwards (counter-clockwise seen from inside), albedo ρ,
// emission Le; a uniform sky of 1e6 cd/m² all round outside; the camera at the centre looking down -z.
scenes::Scene EmittingBox(float rho = kRho) {
  scenes::Scene scene;
  scene.source = "emitting box";
  scenes::SceneMaterial wall;
  wall.name = "wall";
  wall.base_color_factor = glm::vec4(rho, rho, rho, 1.0f);
  wall.metallic_factor = 0.0f;
  wall.roughness_factor = 1.0f;
  wall.emissive_factor = glm::vec3(kLe);
  scene.materials = {wall};
  scenes::MeshInstance box;
  box.name = "box";
  box.material = 0;
  const glm::vec3 p[8] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                          {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  AddQuad(box, p[0], p[1], p[2], p[3]);  // z = 0, normal +z
  AddQuad(box, p[5], p[4], p[7], p[6]);  // z = 1, normal -z
  AddQuad(box, p[4], p[0], p[3], p[7]);  // x = 0, normal +x
  AddQuad(box, p[1], p[5], p[6], p[2]);  // x = 1, normal -x
  AddQuad(box, p[4], p[5], p[1], p[0]);  // y = 0, normal +y
  AddQuad(box, p[3], p[2], p[6], p[7]);  // y = 1, normal -y
  scene.meshes.push_back(box);
  scene.bounds = scenes::ComputeBounds(scene.meshes);
  scenes::SceneCamera camera;
  camera.position = glm::vec3(0.5f, 0.5f, 0.5f);
  camera.forward = glm::vec3(0.0f, 0.0f, -1.0f);
  camera.up = glm::vec3(0.0f, 1.0f, 0.0f);
  camera.yfov_rad = 1.2f;
  camera.znear_m = 0.05f;
  camera.zfar_m = 10.0f;
  scene.camera = camera;
  scene.environment.kind = scenes::EnvironmentKind::kUniform;
  scene.environment.uniform_radiance = glm::vec3(kSky);
  scene.environment.sun_disk = false;
  scene.environment.sun_light = false;
  return scene;
}

bake::LightmapOptions SmallBake() {
  bake::LightmapOptions options;
  options.samples = 32;
  options.quality = "custom";
  options.bounces = kBounces;
  return options;
}

std::filesystem::path TestDir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("xs_lightmap_frame_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

void BakeInto(const scenes::Scene& scene, const bake::LightmapOptions& options,
              const std::filesystem::path& dir) {
  core::Expected<std::unique_ptr<bake::LightmapSession>> session =
      bake::LightmapSession::Prepare(scene, options);
  ASSERT_TRUE(session) << session.error().message;
  const bake::LightmapResult result =
      bake::FinishLightmap((*session)->Plan(), (*session)->BakeShard(0, 1, {}));
  ASSERT_TRUE(bake::WriteLightmapFolder(dir.string(), (*session)->Plan(), result, 0.0, 1));
}

// The frame's scene-referred radiance (fp32, exposure 0, no bloom) of `scene`, with `lightmap` or none.
core::ImageRgba32f RenderBox(const scenes::Scene& scene, std::shared_ptr<const FrameLightmap> lightmap) {
  PrepareOptions prepare;
  prepare.prt_strata = 4;
  prepare.envmap_face_px = 8;
  prepare.sky_sh_face_px = 8;
  prepare.talk_area_tables = true;
  prepare.lightmap = std::move(lightmap);
  core::Expected<std::shared_ptr<const PreparedScene>> prepared = PrepareScene(scene, prepare);
  EXPECT_TRUE(prepared) << (prepared ? "" : prepared.error().message);
  if (!prepared) return {};
  FrameOptions options;
  options.scheme = *formats::ParseHdrScheme("fp32");
  options.width_px = 64;
  options.height_px = 64;
  options.exposure_stops = 0.0f;
  options.bloom = false;
  core::Expected<FrameResult> frame = RenderFrame(**prepared, options);
  EXPECT_TRUE(frame) << (frame ? "" : frame.error().message);
  return frame ? frame->radiance : core::ImageRgba32f{};
}

// The far wall's pixels: the central 32 × 32 (the camera sees the z = 0 wall over the middle of the frame).
template <typename Check>
void ForWallPixels(const core::ImageRgba32f& image, Check check) {
  ASSERT_EQ(image.width, 64);
  for (size_t y = 16; y < 48; ++y)
    for (size_t x = 16; x < 48; ++x) {
      const float* p = &image.pixels[(y * 64 + x) * 4];
      check(glm::vec4(p[0], p[1], p[2], p[3]));
    }
}

// The incident radiance in the furnace: L = Le·(1 + ρ + … + ρ^B) from every inward direction (the bake's
// white furnace, tests/bake/lightmap_test.cpp). Its order-2 SH about the wall normal n = z: L0 = √π·L,
// L10 = K1·π·L, every other coefficient 0 (band 2 integrates to zero over a hemisphere).
double FurnaceRadiance() {
  double l = 0.0;
  for (uint32_t k = 0; k <= kBounces; ++k) l += kLe * std::pow(double{kRho}, k);
  return l;
}

// What each layout makes of that field at the normal, by hand from docs/evidence/halo3.md §3 (not through
// the code under test). 9 coefficients: E/π = K0·L0 + (2/3)K1·L10 = L/2 + L/2 = L exactly. Shipped: d = n,
// I = Σλ_i y_i(d) / (9/(4π)) = (K0√π + K1²π)·L·4π/9 = 1.25·L·4π/9; Halo subtracts with its printed 0.2820948
// and 0.4886025 and adds back 0.281·I (§3.3), so E/π = L − I·(K0·0.2820948 + (2/3)·K1·0.4886025 − 0.281).
double ShippedExitRadiance(double l) {
  const double pi = std::numbers::pi, k0 = 0.5 / std::sqrt(pi), k1 = std::sqrt(3.0 / (4.0 * pi));
  const double intensity = 1.25 * l * 4.0 * pi / 9.0;
  return l - intensity * (k0 * 0.2820948 + (2.0 / 3.0) * k1 * 0.4886025 - 0.281);
}

// The G-buffer stores albedo in k_8_8_8_8 (docs/frame.md): ρ = 0.5 reads back as 128/255.
constexpr double kStoredRho = 128.0 / 255.0;

// Error budget: the DC coefficient is exact in the furnace; the band-1 one carries the stratified estimate's
// 0.3 % sigma at 32 samples (tests/bake/lightmap_test.cpp), and its direction the dominant light's. 1 % of
// the indirect term is over 3 sigma of the total's noise.
constexpr double kTolerance = 0.01;

// The wall pixels' mean green radiance.
double MeanWall(const core::ImageRgba32f& image) {
  double sum = 0.0;
  int n = 0;
  ForWallPixels(image, [&](const glm::vec4& c) {
    sum += c.g;
    ++n;
  });
  return n > 0 ? sum / n : 0.0;
}

// The walls are Le + ρ·E/π + the material's specular layers (F0 = 0.04: glTF dielectrics; the bake's walls
// are Lambertian, so the series has no specular part). The specular part is measured on a black box (ρ = 0:
// its light map holds exactly Le, its walls Le + specular) and scaled by L_ρ/Le, since the specular layers
// are linear in the texel's SH and both fields are uniform. What remains is checked against the analytic
// diffuse value of each layout.
TEST(LightmapFrame, EmittingBoxShowsTheGeometricSeriesAndNoSky) {
  const scenes::Scene scene = EmittingBox(), black = EmittingBox(0.0f);
  const std::filesystem::path dir = TestDir("box"), dir_black = TestDir("black");
  BakeInto(scene, SmallBake(), dir);
  BakeInto(black, SmallBake(), dir_black);
  const double l = FurnaceRadiance();
  for (const bool full_sh : {true, false}) {
    FrameLightmapOptions options;
    options.full_sh = full_sh;
    core::Expected<std::shared_ptr<FrameLightmap>> lm = LoadFrameLightmap(scene, dir.string(), options);
    ASSERT_TRUE(lm) << lm.error().message;
    core::Expected<std::shared_ptr<FrameLightmap>> lm_black =
        LoadFrameLightmap(black, dir_black.string(), options);
    ASSERT_TRUE(lm_black) << lm_black.error().message;
    // The black box: Le + its specular, a few per cent of Le, and no sky (1e6 cd/m² outside).
    const double specular_black = MeanWall(RenderBox(black, *lm_black)) - kLe;
    EXPECT_GT(specular_black, 0.0);
    EXPECT_LT(specular_black, 0.1 * kLe);
    const double exit = full_sh ? l : ShippedExitRadiance(l);
    const double expected = kLe + kStoredRho * exit + specular_black * (l / kLe);
    ForWallPixels(RenderBox(scene, *lm), [&](const glm::vec4& c) {
      for (int k = 0; k < 3; ++k)
        ASSERT_NEAR(c[k], expected, kTolerance * kStoredRho * exit)
            << (full_sh ? "9 coefficients" : "shipped");
    });
  }
  // Without the light map the sky leaks in through the per-vertex PRT at the corners (issue 10): the same
  // pixels are far brighter. This is what the light map fixes; it also shows the check above can fail.
  EXPECT_GT(MeanWall(RenderBox(scene, nullptr)), 10.0 * (kLe + l));
  std::filesystem::remove_all(dir);
  std::filesystem::remove_all(dir_black);
}

// A light map baked with --punctual static holds the box's point light: the frame must not add it again in
// the dynamic-lights pass (once, not twice), while a default (dynamic) bake leaves it to that pass.
TEST(LightmapFrame, StaticPunctualLightsAreNotDrawnAgain) {
  scenes::Scene lit = EmittingBox();
  scenes::SceneLight bulb;
  bulb.name = "bulb";
  bulb.position = glm::vec3(0.5f, 0.7f, 0.6f);
  bulb.intensity = 60.0f;  // cd: E = 60/0.6² ≈ 170 lux at the far wall's centre, beside its own Le = 100
  lit.lights.push_back(bulb);
  const scenes::Scene unlit = EmittingBox();
  bake::LightmapOptions dynamic = SmallBake(), baked = SmallBake();
  baked.punctual = bake::LightmapPunctual::kStatic;
  const std::filesystem::path d_dyn = TestDir("dyn"), d_static = TestDir("static"), d_none = TestDir("none");
  BakeInto(lit, dynamic, d_dyn);
  BakeInto(lit, baked, d_static);
  BakeInto(unlit, dynamic, d_none);
  const auto render = [](const scenes::Scene& scene, const std::filesystem::path& dir, uint64_t* blended) {
    core::Expected<std::shared_ptr<FrameLightmap>> lm = LoadFrameLightmap(scene, dir.string());
    EXPECT_TRUE(lm) << lm.error().message;
    PrepareOptions prepare;
    prepare.prt_strata = 4;
    prepare.envmap_face_px = 8;
    prepare.sky_sh_face_px = 8;
    prepare.lightmap = *lm;
    core::Expected<std::shared_ptr<const PreparedScene>> prepared = PrepareScene(scene, prepare);
    EXPECT_TRUE(prepared) << (prepared ? "" : prepared.error().message);
    FrameOptions options;
    options.scheme = *formats::ParseHdrScheme("fp32");
    options.width_px = 64;
    options.height_px = 64;
    options.exposure_stops = 0.0f;
    options.bloom = false;
    core::Expected<FrameResult> frame = RenderFrame(**prepared, options);
    EXPECT_TRUE(frame) << (frame ? "" : frame.error().message);
    *blended = frame ? frame->stats.blended_draws : 0;
    return frame ? MeanWall(frame->radiance) : 0.0;
  };
  uint64_t blended_dyn = 0, blended_static = 0, blended_none = 0;
  const double base = render(unlit, d_none, &blended_none);
  const double with_dynamic = render(lit, d_dyn, &blended_dyn);
  const double with_static = render(lit, d_static, &blended_static);
  EXPECT_GT(blended_dyn, 0u);
  EXPECT_EQ(blended_static, 0u) << "the baked light is drawn again";
  // The bulb's share: the dynamic pass adds its direct light; the static bake holds direct + bounces (a
  // little more) — but not twice the direct light, which is what drawing it again would give.
  const double share_dynamic = with_dynamic - base, share_static = with_static - base;
  EXPECT_GT(share_dynamic, 0.05 * base);
  EXPECT_GT(share_static, 0.8 * share_dynamic);
  EXPECT_LT(share_static, 1.6 * share_dynamic);
  for (const auto& d : {d_dyn, d_static, d_none}) std::filesystem::remove_all(d);
}

// The DXT5 pages through the texture unit light the box as the floats do, within the compressed form's
// error (tests/bake/lightmap_compress_test.cpp: a 99th percentile under 0.3 stops; a furnace is smooth, so
// 1 % of the total here).
TEST(LightmapFrame, Dxt5PagesLightTheBoxAsTheFloatsDo) {
  const scenes::Scene scene = EmittingBox();
  const std::filesystem::path dir = TestDir("dxt5");
  BakeInto(scene, SmallBake(), dir);
  FrameLightmapOptions dxt5;
  dxt5.source = LightmapSource::kDxt5;
  core::Expected<std::shared_ptr<FrameLightmap>> compressed = LoadFrameLightmap(scene, dir.string(), dxt5);
  ASSERT_TRUE(compressed) << compressed.error().message;
  core::Expected<std::shared_ptr<FrameLightmap>> floats = LoadFrameLightmap(scene, dir.string());
  ASSERT_TRUE(floats) << floats.error().message;
  const core::ImageRgba32f a = RenderBox(scene, *compressed), b = RenderBox(scene, *floats);
  ASSERT_EQ(a.pixels.size(), b.pixels.size());
  for (size_t i = 0; i < a.pixels.size(); ++i) ASSERT_NEAR(a.pixels[i], b.pixels[i], 0.01 * b.pixels[i]) << i;
  std::filesystem::remove_all(dir);
}

TEST(LightmapFrame, RefusesABakeOfAnotherSceneOrLayoutInOneLine) {
  const scenes::Scene scene = EmittingBox();
  const std::filesystem::path dir = TestDir("refuse");
  BakeInto(scene, SmallBake(), dir);
  scenes::Scene other = scene;
  other.materials[0].base_color_factor = glm::vec4(0.25f, 0.25f, 0.25f, 1.0f);
  core::Expected<std::shared_ptr<FrameLightmap>> refused = LoadFrameLightmap(other, dir.string());
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().message.find("baked from another scene"), std::string::npos)
      << refused.error().message;
  EXPECT_EQ(refused.error().message.find('\n'), std::string::npos);
  core::Expected<std::shared_ptr<FrameLightmap>> missing =
      LoadFrameLightmap(scene, (dir / "nothing").string());
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().message.find("no lightmap.json"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(LightmapFrame, CacheBakesOnFirstUseAndReusesAfter) {
  const scenes::Scene scene = EmittingBox();
  const std::filesystem::path dir = TestDir("cache");
  LightmapCacheRequest request;
  request.cache_dir = dir.string();
  request.options = SmallBake();
  core::Expected<std::shared_ptr<FrameLightmap>> first = CachedFrameLightmap(scene, request);
  ASSERT_TRUE(first) << first.error().message;
  EXPECT_EQ((*first)->origin.rfind("baked now in ", 0), 0u) << (*first)->origin;
  core::Expected<std::shared_ptr<FrameLightmap>> second = CachedFrameLightmap(scene, request);
  ASSERT_TRUE(second) << second.error().message;
  EXPECT_EQ((*second)->origin.rfind("from cache ", 0), 0u) << (*second)->origin;
  const std::filesystem::path entry = dir / LightmapCacheKey(scene, request.options);
  EXPECT_TRUE(std::filesystem::exists(entry / "lightmap.json"));
  EXPECT_TRUE(std::filesystem::exists(entry / kLightmapCacheMarker));
  EXPECT_FALSE(std::filesystem::exists(entry.string() + ".lock"));  // released and unlinked
  // Other options: another entry.
  bake::LightmapOptions other = request.options;
  other.seed = 2;
  EXPECT_NE(LightmapCacheKey(scene, other), LightmapCacheKey(scene, request.options));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace xs::frame
