// TileMask (raster/tile_mask.h): a masked draw writes exactly the pixels of its on tiles, and there the same
// bytes as the unmasked draw, on the fast and the reference path, for any bin size and with predicated
// tiling.
#include <cstdint>
#include <memory>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "raster/renderer.h"
#include "tests/raster/raster_test_util.h"

namespace xs::raster {
namespace {

using test::MakeDraw;
using test::ScreenVertex;
using test::SingleTarget;
using test::TriangleSoup;

constexpr uint32_t kW = 100, kH = 70;  // not a multiple of any tile or bin size below

PassOutput Render(const RendererOptions& options, const TargetSetup& setup, const TriangleSoup& soup,
                  const PipelineState& state, formats::PackedPixel clear) {
  Renderer renderer(options);
  EXPECT_TRUE(renderer.BeginPass(setup).has_value());
  EXPECT_TRUE(renderer.ClearColor(0, clear).has_value());
  const VaryingColorShader shader;
  const auto result = renderer.Draw(MakeDraw(soup, setup.width_px, setup.height_px, &shader, state));
  EXPECT_TRUE(result.has_value()) << (result ? "" : result.error().message);
  return renderer.EndPass(true);
}

TEST(TileMask, DrawsExactlyTheOnTilesWithTheUnmaskedBytes) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> px(-10.0f, 110.0f), unit(0.0f, 1.0f);
  int on_pixels = 0, off_pixels = 0;
  for (int round = 0; round < 24; ++round) {
    const formats::ColorFormat format = round % 3 == 0   ? formats::ColorFormat::k_8_8_8_8
                                        : round % 3 == 1 ? formats::ColorFormat::k_2_10_10_10_FLOAT
                                                         : formats::ColorFormat::k_2_10_10_10;
    const formats::MsaaSamples msaa = round % 4 == 3 ? formats::MsaaSamples::k2x : formats::MsaaSamples::k1x;
    const TargetSetup setup = SingleTarget(kW, kH, format, msaa);
    TriangleSoup soup;
    for (int t = 0; t < 30; ++t)
      for (int v = 0; v < 3; ++v)
        soup.vertices.push_back(
            ScreenVertex{px(rng), px(rng), 0.5f, {unit(rng), unit(rng), unit(rng), unit(rng)}});
    PipelineState state;
    state.blend[0] = round % 2 == 0 ? AdditiveBlend() : AlphaBlend();
    auto mask = std::make_shared<TileMask>();
    mask->tile_px = round % 3 == 0 ? 3 : round % 3 == 1 ? 8 : 16;
    mask->tiles_x = static_cast<int32_t>((kW + mask->tile_px - 1) / mask->tile_px);
    mask->tiles_y = static_cast<int32_t>((kH + mask->tile_px - 1) / mask->tile_px);
    for (int i = 0; i < mask->tiles_x * mask->tiles_y; ++i) mask->on.push_back(rng() % 3 == 0 ? 0 : 1);
    const formats::PackedPixel clear{0x40302010u, 0u};

    RendererOptions plain;
    const PassOutput unmasked = Render(plain, setup, soup, state, clear);
    PipelineState masked_state = state;
    masked_state.tile_mask = mask;
    std::vector<RendererOptions> variants(5);
    variants[1].reference = true;
    variants[2].bin_tile_px = 16;
    variants[3].threads = 2;
    variants[4].edram_tiles = 4;  // predicated tiling in bands
    for (const RendererOptions& options : variants) {
      const PassOutput masked = Render(options, setup, soup, masked_state, clear);
      const SurfaceImage& a = masked.colors[0];
      const SurfaceImage& b = unmasked.colors[0];
      ASSERT_EQ(a.words.size(), b.words.size());
      for (uint32_t y = 0; y < kH; ++y)
        for (uint32_t x = 0; x < kW; ++x) {
          const bool on =
              mask->On(static_cast<int32_t>(x) / mask->tile_px, static_cast<int32_t>(y) / mask->tile_px);
          (on ? on_pixels : off_pixels) += 1;
          for (uint32_t s = 0; s < a.samples; ++s) {
            const std::size_t i = a.WordIndex(x, y, s);
            ASSERT_EQ(a.words[i], on ? b.words[i] : clear.lo)
                << "round " << round << " pixel " << x << "," << y << " sample " << s << " on " << on;
          }
        }
    }
  }
  EXPECT_GT(on_pixels, 10000);
  EXPECT_GT(off_pixels, 10000);
}

TEST(TileMask, AMaskOfTheWrongSizeIsAnError) {
  Renderer renderer;
  ASSERT_TRUE(renderer.BeginPass(SingleTarget(kW, kH, formats::ColorFormat::k_8_8_8_8)).has_value());
  TriangleSoup soup;
  soup.vertices = {{0, 0}, {50, 0}, {0, 50}};
  PipelineState state;
  auto mask = std::make_shared<TileMask>();
  mask->tile_px = 16;
  mask->tiles_x = 6;  // 100 / 16 -> 7
  mask->tiles_y = 5;
  mask->on.assign(30, 1);
  state.tile_mask = mask;
  const VaryingColorShader shader;
  const auto result = renderer.Draw(MakeDraw(soup, kW, kH, &shader, state));
  ASSERT_FALSE(result.has_value());
  EXPECT_NE(result.error().message.find("tile mask"), std::string::npos);
}

}  // namespace
}  // namespace xs::raster
