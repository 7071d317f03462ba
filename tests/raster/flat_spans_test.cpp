// Flat draws as row spans (raster/flat_spans.h, fast path): large flat-colour triangles, full-screen quads
// and triangles partly off the target, stored plain or blended through the per-channel tables (8_8_8_8, its
// gamma twin, 2_10_10_10 and its 7e3 twin), masked, blended by a rule without a table (destination alpha:
// the block path), with two targets, on targets of odd sizes whose last bins are cut by the frame edge,
// with bins of 64, 24 and 16 px and predicated-tiling bands, at 0, 1, 2, 3 and 7 threads: every EDRAM word
// is the reference path's (which runs one quad at a time through the generic per-sample merge).
#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <random>
#include <vector>

#include "raster/renderer.h"
#include "tests/raster/raster_test_util.h"

namespace xs::raster {
namespace {

struct Size {
  uint32_t w, h;
};

TEST(FlatSpans, FlatDrawsGiveTheReferenceBytesAtEveryThreadCountBinSizeAndBand) {
  std::mt19937 rng(2026);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  const formats::ColorFormat formats_[] = {
      formats::ColorFormat::k_8_8_8_8, formats::ColorFormat::k_8_8_8_8_GAMMA,
      formats::ColorFormat::k_2_10_10_10, formats::ColorFormat::k_2_10_10_10_FLOAT,
      formats::ColorFormat::k_16_16};
  const Size sizes[] = {{203, 157}, {77, 45}, {128, 64}, {331, 19}};
  int checked = 0;
  for (int round = 0; round < 20; ++round) {
    const Size size = sizes[round % 4];
    TargetSetup setup = test::SingleTarget(size.w, size.h, formats_[round % 5]);
    if (round % 3 == 2) setup.colors.push_back({formats::ColorFormat::k_8_8_8_8, 0});
    const int targets = static_cast<int>(setup.colors.size());
    const float w = static_cast<float>(size.w), h = static_cast<float>(size.h);
    std::uniform_real_distribution<float> px_x(-0.3f * w, 1.3f * w), px_y(-0.3f * h, 1.3f * h);
    std::vector<test::TriangleSoup> soups;
    std::vector<PipelineState> states;
    std::vector<std::unique_ptr<ConstantColorShader>> shaders;
    for (int d = 0; d < 10; ++d) {
      test::TriangleSoup soup;
      if (d % 4 == 0) {  // a full-screen quad
        soup.vertices = {{0, 0}, {w, 0}, {0, h}, {w, 0}, {w, h}, {0, h}};
      } else {
        for (int v = 0; v < 3 * 3; ++v) soup.vertices.push_back({px_x(rng), px_y(rng), 0.5f});
      }
      PipelineState state;
      for (int t = 0; t < targets; ++t) {
        const int kind = static_cast<int>(rng() % 6);
        if (kind == 1) state.blend[t] = AlphaBlend();
        if (kind == 2) state.blend[t] = AdditiveBlend();
        if (kind == 3) state.blend[t].write_mask = 0x7;
        if (kind == 4) {  // reads the destination alpha: no table, the block path
          state.blend[t] = AlphaBlend();
          state.blend[t].src_color = BlendFactor::kDestAlpha;
        }
        if (kind == 5) state.blend[t] = AlphaBlend(), state.blend[t].write_mask = 0xB;
      }
      if (d == 7)
        state.scissor = {true, 5, 3, static_cast<int32_t>(size.w) - 9, static_cast<int32_t>(size.h) - 2};
      shaders.push_back(
          std::make_unique<ConstantColorShader>(Vec4{unit(rng), unit(rng), unit(rng), unit(rng)}, targets));
      soups.push_back(std::move(soup));
      states.push_back(state);
    }
    const auto render = [&](const RendererOptions& options) {
      Renderer renderer(options);
      EXPECT_TRUE(renderer.BeginPass(setup).has_value());
      for (int t = 0; t < targets; ++t) EXPECT_TRUE(renderer.ClearColor(t, {0x8040C020u, 0u}).has_value());
      for (size_t d = 0; d < soups.size(); ++d)
        EXPECT_TRUE(
            renderer.Draw(test::MakeDraw(soups[d], size.w, size.h, shaders[d].get(), states[d])).has_value());
      return renderer.EndPass(true);
    };
    RendererOptions reference_options;
    reference_options.reference = true;
    const PassOutput reference = render(reference_options);
    for (const int threads : {0, 1, 2, 3, 7}) {
      for (const int bin : {64, 24, 16}) {
        for (const uint32_t edram_tiles : {formats::kEdramTileCount, 2u}) {
          RendererOptions options;
          options.threads = threads;
          options.bin_tile_px = bin;
          options.edram_tiles = edram_tiles;
          const PassOutput fast = render(options);
          if (edram_tiles < formats::kEdramTileCount) {
            EXPECT_GT(fast.stats.bands, 1u);
          }
          for (int t = 0; t < targets; ++t) {
            EXPECT_EQ(fast.colors[t].words, reference.colors[t].words)
                << "round " << round << " target " << t << " threads " << threads << " bin " << bin
                << " edram tiles " << edram_tiles;
            ++checked;
          }
        }
      }
    }
  }
  EXPECT_GT(checked, 500);
}

}  // namespace
}  // namespace xs::raster
