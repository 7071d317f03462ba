// The light-map layout's limits (bake/lightmap/lightmap_options.h): a density, page size or gutter out of
// range, a layout of more than 2^26 texels and a chart too large for any page are refused with one line
// before anything per texel exists — the path both `bake lightmap` and a reader of a (hostile) lightmap.json
// take. Every case here is geometry only: no texel is made, so each runs in milliseconds.
#include <gtest/gtest.h>

#include <string>

#include "bake/lightmap/lightmap_layout.h"
#include "tests/bake/lightmap_test_scene.h"

namespace xs::bake {
namespace {

using test::AddMaterial;
using test::AddQuad;
using test::Push;
using test::UniformSkyScene;

// `count` floor quads of `side` metres, 2 m apart (so none shares a vertex: one chart each).
scenes::Scene Floors(int count, float side) {
  scenes::Scene scene = UniformSkyScene(1000.0f);
  const int material = AddMaterial(scene, glm::vec3(0.5f), glm::vec3(0.0f));
  for (int i = 0; i < count; ++i) {
    scenes::MeshInstance floor;
    AddQuad(floor, glm::vec3(2.0f * static_cast<float>(i), 0, 0), {0, 0, side}, {side, 0, 0}, side);
    Push(scene, std::move(floor), material, "floor");
  }
  return scene;
}

std::string ErrorOf(const scenes::Scene& scene, const LightmapOptions& options) {
  core::Expected<LightmapLayout> layout = BuildLightmapLayout(scene, options);
  return layout ? std::string() : layout.error().message;
}

TEST(LightmapLayoutLimits, OptionsOutOfRangeAreRefused) {
  const scenes::Scene scene = Floors(1, 1.0f);
  LightmapOptions options;
  EXPECT_EQ(ErrorOf(scene, options), "");
  options.texels_per_meter = kLightmapMaxTexelsPerMeter * 1.0001;
  EXPECT_EQ(ErrorOf(scene, options), "light-map bake: --texels-per-meter 10001 exceeds the limit 10000");
  options = LightmapOptions{};
  options.page_size_cap_px = kLightmapMinPageSizePx - 1;
  EXPECT_EQ(ErrorOf(scene, options), "light-map bake: page size 7 is not in 8..16384");
  options.page_size_cap_px = kLightmapMaxPageSizePx + 1;
  EXPECT_EQ(ErrorOf(scene, options), "light-map bake: page size 16385 is not in 8..16384");
  options = LightmapOptions{};
  options.gutter_px = kLightmapMaxGutterPx + 1;
  EXPECT_EQ(ErrorOf(scene, options), "light-map bake: gutter 65 exceeds the limit 64");
  options.gutter_px = kLightmapMaxGutterPx;
  EXPECT_EQ(ErrorOf(scene, options), "");
}

// At the densest setting a 0.7 m floor is one chart of about 7005² texels (0.7 m · 10^4 plus the gutters) on
// a page of about 8760 × 7008 = 61.4 M texels, under 2^26 = 67 108 864: one such floor is laid out, two (98 M
// texels of charts alone) are refused, although each chart fits a page. The refusal names the total.
TEST(LightmapLayoutLimits, TotalTexelsAreLimited) {
  LightmapOptions options;
  options.texels_per_meter = kLightmapMaxTexelsPerMeter;
  options.page_size_cap_px = kLightmapMaxPageSizePx;
  core::Expected<LightmapLayout> one = BuildLightmapLayout(Floors(1, 0.7f), options);
  ASSERT_TRUE(one) << one.error().message;
  ASSERT_EQ(one->pages.size(), 1u);
  EXPECT_LE(uint64_t{one->pages[0].width} * one->pages[0].height, kLightmapMaxTexels);
  const std::string two = ErrorOf(Floors(2, 0.7f), options);
  EXPECT_NE(two.find("more than the limit 67108864; lower --texels-per-meter"), std::string::npos) << two;
  EXPECT_EQ(two.find("light-map bake: the layout needs "), 0u) << two;
}

// A chart wider than any page (here 10^15 m at 1 texel per metre: more texels than a uint32_t holds)
// is refused by the packer, naming the mesh; the extent saturates instead of overflowing the conversion.
TEST(LightmapLayoutLimits, HugeExtentIsRefusedNotOverflowed) {
  scenes::Scene scene = Floors(1, 1.0e15f);
  LightmapOptions options;
  options.texels_per_meter = 1.0;
  const std::string why = ErrorOf(scene, options);
  EXPECT_EQ(why.find("mesh 'floor': a chart of "), 0u) << why;
  EXPECT_NE(why.find("exceeds the page cap 1024"), std::string::npos) << why;
}

}  // namespace
}  // namespace xs::bake
