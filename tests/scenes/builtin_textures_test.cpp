// The built-in scenes' procedural textures (scenes/builtin_textures.h): the panel normal map takes its
// central differences from a height table filled once per pixel; this test evaluates PanelHeight at each tap
// as the map's comment says and compares every byte. (The value noise the other images are made from is
// tested against its per-pixel form in value_noise_test.cpp; the images themselves are pinned by the frame
// goldens.) Also MeanLinearColor (its 256-code decode table) against the per-pixel decode, and
// IsBuiltinScene against MakeBuiltinScene.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "scenes/builtin_assembly.h"
#include "scenes/builtin_scenes.h"
#include "scenes/builtin_textures.h"
#include "shaders_cpp/math/transcendentals_f64.h"

namespace xs::scenes::builtin_detail {
namespace {

uint8_t Unorm(float value) {
  return static_cast<uint8_t>(std::lround(std::clamp(value, 0.0f, 1.0f) * 255.0f));
}

TEST(BuiltinTextures, PanelNormalIsTheCentralDifferenceOfPanelHeightAtEachTap) {
  const SceneImage image = PanelNormal();
  constexpr int kPx = 256;
  ASSERT_EQ(image.pixels.width, kPx);
  ASSERT_EQ(image.pixels.height, kPx);
  size_t differing = 0;
  for (int y = 0; y < kPx; ++y)
    for (int x = 0; x < kPx; ++x) {
      const float dhdx = 0.5f * (PanelHeight(x + 1, y) - PanelHeight(x - 1, y));
      const float dhdy = 0.5f * (PanelHeight(x, y + 1) - PanelHeight(x, y - 1));
      const glm::vec3 n = glm::normalize(glm::vec3(-0.45f * dhdx, 0.45f * dhdy, 1.0f));
      const uint8_t* px = &image.pixels.pixels[(static_cast<size_t>(y) * kPx + static_cast<size_t>(x)) * 4];
      const uint8_t expected[4] = {Unorm(n.x * 0.5f + 0.5f), Unorm(n.y * 0.5f + 0.5f),
                                   Unorm(n.z * 0.5f + 0.5f), 255};
      for (int c = 0; c < 4; ++c) differing += px[c] != expected[c] ? 1 : 0;
    }
  EXPECT_EQ(differing, 0u);
}

TEST(BuiltinTextures, PanelHeightWrapsAndHasGroovesBevelsAndRivets) {
  EXPECT_EQ(PanelHeight(0, 60), -1.0f);    // on a joint: the groove
  EXPECT_EQ(PanelHeight(3, 60), -0.75f);   // the bevel: -1 + (3 - 2) / 4
  EXPECT_EQ(PanelHeight(64, 60), 0.0f);    // the panel face
  EXPECT_EQ(PanelHeight(12, 44), 0.6f);    // a rivet's centre, 12 px inside the edge
  EXPECT_EQ(PanelHeight(-244, 44), 0.6f);  // wraps at 256 px
  EXPECT_EQ(PanelHeight(12 + 256, 44 - 512), 0.6f);
}

TEST(BuiltinTextures, MeanLinearColorEqualsThePerPixelDecode) {
  for (const SceneImage& image : {ConcreteAlbedo(), TileAlbedo()}) {
    glm::dvec3 sum(0.0);
    const std::vector<uint8_t>& px = image.pixels.pixels;
    for (size_t i = 0; i < px.size(); i += 4)
      for (int c = 0; c < 3; ++c) {
        const double e = px[i + static_cast<size_t>(c)] / 255.0;
        sum[c] += e <= 0.04045 ? e / 12.92 : shaders::PowD((e + 0.055) / 1.055, 2.4);
      }
    const glm::vec3 expected(sum / static_cast<double>(px.size() / 4));
    const glm::vec3 mean = MeanLinearColor(image);
    for (int c = 0; c < 3; ++c) EXPECT_EQ(mean[c], expected[c]) << image.name << " channel " << c;
  }
}

TEST(BuiltinScenesNames, IsBuiltinSceneAgreesWithMakeBuiltinScene) {
  for (const char* name : {"hangar", "outdoor", "stops", "", "Hangar", "hangar.gltf", "nowhere", "stop"})
    EXPECT_EQ(IsBuiltinScene(name), MakeBuiltinScene(name).has_value()) << name;
}

}  // namespace
}  // namespace xs::scenes::builtin_detail
