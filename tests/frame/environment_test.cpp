// The environment-map environment (frame/environment.h, scenes/environment_map.h): the three file layouts
// read back texel for texel, sampling at texel centres, and the frame's background equal to the map in the
// view direction, turned by the rotation and multiplied by the scale. Expected values are the colours the
// tests write, never values computed by the code under test.
#include "frame/environment.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <numbers>

#include "core/image_io.h"
#include "frame/frame.h"
#include "scenes/environment_map.h"
#include "shaders_cpp/math/sky_map.h"
#include "xenos_formats/hdr_scheme.h"

namespace xs::frame {
namespace {

// A distinct value per (face, x, y, channel), exactly representable.
float TexelValue(int face, int x, int y, int c) {
  return static_cast<float>(1 + face * 1000 + y * 50 + x * 2) + 0.25f * static_cast<float>(c);
}

// A cube map whose face f is the constant colour FaceColour(f).
glm::vec3 FaceColour(int face) {
  return glm::vec3(100.0f * static_cast<float>(face + 1), 10.0f * static_cast<float>(face + 1), 7.0f);
}

std::shared_ptr<const scenes::EnvironmentMapImage> ConstantFaceCube(uint32_t n) {
  auto map = std::make_shared<scenes::EnvironmentMapImage>();
  map->layout = scenes::EnvironmentMapLayout::kCube;
  map->width_px = map->height_px = n;
  for (int f = 0; f < 6; ++f)
    for (uint32_t i = 0; i < n * n; ++i)
      for (int c = 0; c < 3; ++c) map->rgb.push_back(FaceColour(f)[c]);
  return map;
}

TEST(EnvironmentMap, CubeSamplesAtTexelCentresAreTheTexels) {
  constexpr uint32_t kN = 5;
  scenes::EnvironmentMapImage map;
  map.layout = scenes::EnvironmentMapLayout::kCube;
  map.width_px = map.height_px = kN;
  for (int f = 0; f < 6; ++f)
    for (uint32_t y = 0; y < kN; ++y)
      for (uint32_t x = 0; x < kN; ++x)
        for (int c = 0; c < 3; ++c)
          map.rgb.push_back(TexelValue(f, static_cast<int>(x), static_cast<int>(y), c));
  for (int f = 0; f < 6; ++f)
    for (uint32_t y = 0; y < kN; ++y)
      for (uint32_t x = 0; x < kN; ++x) {
        // sky_map.h's direction of the texel centre, the convention the map is stored in.
        const glm::dvec3 d = shaders::CubePixelDirection(static_cast<raster::CubeFace>(f), x, y, kN);
        const glm::dvec3 v = scenes::SampleEnvironmentMap(map, d);
        for (int c = 0; c < 3; ++c)
          ASSERT_NEAR(v[c], TexelValue(f, static_cast<int>(x), static_cast<int>(y), c), 1e-9)
              << f << " " << x << " " << y;
      }
}

TEST(EnvironmentMap, EquirectSamplesAtTexelCentresAreTheTexels) {
  constexpr uint32_t kW = 16, kH = 8;
  scenes::EnvironmentMapImage map;
  map.width_px = kW;
  map.height_px = kH;
  for (uint32_t y = 0; y < kH; ++y)
    for (uint32_t x = 0; x < kW; ++x)
      for (int c = 0; c < 3; ++c)
        map.rgb.push_back(TexelValue(0, static_cast<int>(x), static_cast<int>(y), c));
  for (uint32_t y = 0; y < kH; ++y)
    for (uint32_t x = 0; x < kW; ++x) {
      const glm::dvec3 v = scenes::SampleEnvironmentMap(map, shaders::EquirectPixelDirection(x, y, kW, kH));
      for (int c = 0; c < 3; ++c)
        ASSERT_NEAR(v[c], TexelValue(0, static_cast<int>(x), static_cast<int>(y), c), 1e-9) << x << " " << y;
    }
  // Halfway across the seam: the mean of the first and last column.
  const glm::dvec3 seam = scenes::SampleEnvironmentMap(map, shaders::EquirectDirection(0.0, 3.5 / kH));
  EXPECT_NEAR(seam.x, 0.5 * (TexelValue(0, 0, 3, 0) + TexelValue(0, kW - 1, 3, 0)), 1e-9);
}

// Each layout written as an EXR and read back: the faces (or the whole image) as written.
TEST(EnvironmentMap, ReadsEquirectStripAndCrossFiles) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "xs_environment_test";
  std::filesystem::create_directories(dir);
  constexpr int kN = 4;
  const int cross[6][2] = {{2, 1}, {0, 1}, {1, 0}, {1, 2}, {1, 1}, {3, 1}};
  for (int layout = 0; layout < 3; ++layout) {
    core::ImageRgba32f image;
    image.width = layout == 0 ? 2 * kN : layout == 1 ? 6 * kN : 4 * kN;
    image.height = layout == 0 ? kN : layout == 1 ? kN : 3 * kN;
    image.pixels.assign(static_cast<size_t>(image.width * image.height * 4), -7.0f);  // unused cross cells
    auto put = [&](int x, int y, int f, int fx, int fy) {
      for (int c = 0; c < 3; ++c)
        image.pixels[static_cast<size_t>((y * image.width + x) * 4 + c)] = TexelValue(f, fx, fy, c);
      image.pixels[static_cast<size_t>((y * image.width + x) * 4 + 3)] = 1.0f;
    };
    if (layout == 0) {
      for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) put(x, y, 0, x, y);
    } else {
      for (int f = 0; f < 6; ++f)
        for (int y = 0; y < kN; ++y)
          for (int x = 0; x < kN; ++x) {
            const int x0 = layout == 1 ? f * kN : cross[f][0] * kN, y0 = layout == 1 ? 0 : cross[f][1] * kN;
            put(x0 + x, y0 + y, f, x, y);
          }
    }
    const std::string path = (dir / ("map" + std::to_string(layout) + ".exr")).string();
    ASSERT_TRUE(core::WriteImageExr(path, image, core::ExrPixelType::kFloat).has_value());
    const core::Expected<scenes::EnvironmentMapImage> map = scenes::ReadEnvironmentMap(path);
    ASSERT_TRUE(map) << map.error().message;
    EXPECT_EQ(map->layout,
              layout == 0 ? scenes::EnvironmentMapLayout::kEquirect : scenes::EnvironmentMapLayout::kCube);
    size_t i = 0;
    const int faces = layout == 0 ? 1 : 6, w = layout == 0 ? 2 * kN : kN;
    for (int f = 0; f < faces; ++f)
      for (int y = 0; y < kN; ++y)
        for (int x = 0; x < w; ++x)
          for (int c = 0; c < 3; ++c) ASSERT_EQ(map->rgb.at(i++), TexelValue(f, x, y, c)) << layout;
    EXPECT_EQ(i, map->rgb.size());
  }
  core::ImageRgba32f odd;
  odd.width = 5;
  odd.height = 3;
  odd.pixels.assign(60, 1.0f);
  const core::Expected<scenes::EnvironmentMapImage> bad = scenes::EnvironmentMapFromImage(odd, "odd.exr");
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message.find("odd.exr"), std::string::npos);
  EXPECT_FALSE(scenes::ReadEnvironmentMap((dir / "missing.exr").string()));
  std::filesystem::remove_all(dir);
}

// An empty scene under a constant-face cube, the camera looking along -Z: every pixel sees the -Z face (45
// degree vertical field of view at 2:1 spans 39.7 degrees either side horizontally, inside the face's 45).
scenes::Scene EmptySceneUnder(std::shared_ptr<const scenes::EnvironmentMapImage> map, double rotation_deg,
                              float scale) {
  scenes::Scene scene;
  scene.source = "environment_test";
  scene.camera.forward = glm::vec3(0.0f, 0.0f, -1.0f);
  scene.camera.yfov_rad = static_cast<float>(std::numbers::pi / 4.0);
  scene.camera.znear_m = 0.1f;
  scene.camera.zfar_m = 10.0f;
  scene.environment.kind = scenes::EnvironmentKind::kMap;
  scene.environment.map = std::move(map);
  scene.environment.map_rotation_rad = rotation_deg * std::numbers::pi / 180.0;
  scene.environment.radiance_scale = scale;
  scene.environment.sun_disk = scene.environment.sun_light = false;
  return scene;
}

core::ImageRgba32f BackgroundRadiance(const scenes::Scene& scene) {
  PrepareOptions prepare;
  prepare.envmap_face_px = 8;
  prepare.sky_sh_face_px = 4;
  prepare.talk_area_tables = true;
  core::Expected<std::shared_ptr<const PreparedScene>> prepared = PrepareScene(scene, prepare);
  EXPECT_TRUE(prepared) << (prepared ? "" : prepared.error().message);
  if (!prepared) return {};
  FrameOptions options;
  options.scheme = *formats::ParseHdrScheme("fp32");
  options.width_px = 16;
  options.height_px = 8;
  options.exposure_stops = -8.0f;  // a power of two: exposed / 2^-8 is exact
  options.bloom = false;
  core::Expected<FrameResult> frame = RenderFrame(**prepared, options);
  EXPECT_TRUE(frame) << (frame ? "" : frame.error().message);
  return frame ? frame->radiance : core::ImageRgba32f{};
}

void ExpectEveryPixel(const core::ImageRgba32f& image, glm::vec3 rgb) {
  ASSERT_EQ(image.pixels.size(), static_cast<size_t>(16 * 8 * 4));
  for (size_t i = 0; i < image.pixels.size(); i += 4)
    for (int c = 0; c < 3; ++c) ASSERT_EQ(image.pixels[i + static_cast<size_t>(c)], rgb[c]) << i / 4;
}

TEST(EnvironmentMap, BackgroundIsTheMapInTheViewDirection) {
  ExpectEveryPixel(BackgroundRadiance(EmptySceneUnder(ConstantFaceCube(4), 0.0, 1.0f)), FaceColour(5));
}

TEST(EnvironmentMap, RotationTurnsTheMapAboutPlusY) {
  // Turned by +90 degrees the map's +X face comes to world -Z (+Z goes to +X, +X to -Z); by -90 its -X.
  ExpectEveryPixel(BackgroundRadiance(EmptySceneUnder(ConstantFaceCube(4), 90.0, 1.0f)), FaceColour(0));
  ExpectEveryPixel(BackgroundRadiance(EmptySceneUnder(ConstantFaceCube(4), -90.0, 1.0f)), FaceColour(1));
  ExpectEveryPixel(BackgroundRadiance(EmptySceneUnder(ConstantFaceCube(4), 180.0, 1.0f)), FaceColour(4));
}

TEST(EnvironmentMap, ScaleMultipliesTheRadiance) {
  ExpectEveryPixel(BackgroundRadiance(EmptySceneUnder(ConstantFaceCube(4), 0.0, 4.0f)), FaceColour(5) * 4.0f);
}

TEST(EnvironmentMap, BakedCubeOfAConstantFaceMapKeepsTheFaces) {
  scenes::Scene scene = EmptySceneUnder(ConstantFaceCube(16), 0.0, 1.0f);
  const shaders::SkyCubeRgb32f cube = RenderEnvironmentMapCube(scene.environment, 4);
  for (uint32_t f = 0; f < 6; ++f)
    for (size_t i = 0; i < 16; ++i)
      for (int c = 0; c < 3; ++c)
        ASSERT_FLOAT_EQ(cube.rgb[cube.FaceOffset(f) + i * 3 + static_cast<size_t>(c)],
                        FaceColour(static_cast<int>(f))[c]);
}

}  // namespace
}  // namespace xs::frame
