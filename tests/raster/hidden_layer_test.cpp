// Hidden-layer discard (raster/predicated_tiling.cpp, fast path): layers of opaque draws, with blended,
// masked, depth-tested, scissored and discarding draws between and after them, give the bytes of the
// reference path (which never skips) in every target and in depth, at 1x and 4x, with bands.
#include <cstdint>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "raster/renderer.h"
#include "tests/raster/raster_test_util.h"

namespace xs::raster {
namespace {

constexpr uint32_t kW = 150, kH = 90;

class DiscardHalfShader final : public PixelShader {  // kills lanes with odd x
 public:
  void Shade(const PixelInputs& in, PixelOutputs& out) const override {
    out.discard_mask = 0;
    for (int lane = 0; lane < kBlockLanes; ++lane) {
      for (int c = 0; c < 4; ++c) out.color[0][c][lane] = in.varyings[0][c][lane];
      if (static_cast<int>(in.x_px[lane]) % 2 == 1) out.discard_mask |= 1u << lane;
    }
  }
  bool MayDiscard() const override { return true; }
};

TEST(HiddenLayers, DiscardingCoveredLayersLeavesTheBytesOfTheReferencePath) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f), px(-20.0f, 170.0f);
  const VaryingColorShader varying;
  const DiscardHalfShader discard;
  for (int round = 0; round < 16; ++round) {
    const formats::MsaaSamples msaa = round % 4 == 3 ? formats::MsaaSamples::k4x : formats::MsaaSamples::k1x;
    const bool depth = round % 2 == 1;
    TargetSetup setup = test::SingleTarget(
        kW, kH, round % 3 == 0 ? formats::ColorFormat::k_2_10_10_10_FLOAT : formats::ColorFormat::k_8_8_8_8,
        msaa, depth ? std::optional<formats::DepthFormat>(formats::DepthFormat::kD24S8) : std::nullopt);
    if (round % 5 == 4) setup.colors.push_back({formats::ColorFormat::k_8_8_8_8, 0});
    // The draws: full-screen quads (covering layers) and random triangles with random states.
    std::vector<test::TriangleSoup> soups;
    std::vector<PipelineState> states;
    std::vector<const PixelShader*> shaders;
    std::vector<std::unique_ptr<ConstantColorShader>> flats;
    for (int d = 0; d < 14; ++d) {
      test::TriangleSoup soup;
      PipelineState state;
      const int kind = static_cast<int>(rng() % 6);
      const float z = unit(rng);
      if (kind <= 2) {  // a layer
        soup.vertices = {{0, 0, z}, {kW, 0, z}, {0, kH, z}, {kW, 0, z}, {kW, kH, z}, {0, kH, z}};
      } else {
        for (int t = 0; t < 6; ++t)
          for (int v = 0; v < 3; ++v)
            soup.vertices.push_back(
                {px(rng), px(rng), unit(rng), {unit(rng), unit(rng), unit(rng), unit(rng)}});
      }
      for (auto& v : soup.vertices) v.color = {unit(rng), unit(rng), unit(rng), unit(rng)};
      const int twist = static_cast<int>(rng() % 6);
      if (twist == 0) state.blend[0] = AlphaBlend();
      if (twist == 1) state.blend[0].write_mask = 0x5;
      if (twist == 2 && depth)
        state.depth_stencil.depth_test = true, state.depth_stencil.depth_write = true,
        state.depth_stencil.depth_func = CompareFunc::kLessEqual;
      if (twist == 3) state.scissor = {true, 10, 5, 140, 80};
      const int shade = static_cast<int>(rng() % 4);
      if (shade == 0) {
        flats.push_back(std::make_unique<ConstantColorShader>(Vec4{unit(rng), unit(rng), unit(rng), 1.0f},
                                                              static_cast<int>(setup.colors.size())));
        shaders.push_back(flats.back().get());
      } else {
        shaders.push_back(shade == 1 ? static_cast<const PixelShader*>(&discard) : &varying);
      }
      soups.push_back(std::move(soup));
      states.push_back(state);
    }
    std::vector<PassOutput> outputs;
    for (int path = 0; path < 3; ++path) {
      RendererOptions options;
      options.reference = path == 0;
      if (path == 2) options.edram_tiles = 6, options.bin_tile_px = 16;
      Renderer renderer(options);
      ASSERT_TRUE(renderer.BeginPass(setup).has_value());
      for (int t = 0; t < static_cast<int>(setup.colors.size()); ++t)
        ASSERT_TRUE(renderer.ClearColor(t, {0x11223344u, 0u}).has_value());
      if (depth) {
        ASSERT_TRUE(renderer.ClearDepthStencil(0xFFFFFF00u).has_value());
      }
      for (size_t d = 0; d < soups.size(); ++d)
        ASSERT_TRUE(renderer.Draw(test::MakeDraw(soups[d], kW, kH, shaders[d], states[d])).has_value());
      outputs.push_back(renderer.EndPass(true));
    }
    for (int path = 1; path < 3; ++path) {
      for (size_t t = 0; t < setup.colors.size(); ++t)
        EXPECT_EQ(outputs[path].colors[t].words, outputs[0].colors[t].words)
            << "round " << round << " target " << t << " path " << path;
      if (depth) {
        EXPECT_EQ(outputs[path].depth->words, outputs[0].depth->words) << "round " << round;
      }
    }
  }
}

}  // namespace
}  // namespace xs::raster
