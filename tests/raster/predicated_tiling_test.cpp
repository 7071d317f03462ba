// Predicated tiling (docs/evidence/xenos.md §4.2): a render-target set that does not fit in EDRAM is rendered
// in bands of whole tile rows, each cleared and copied out, and must give the same bytes as a single-pass
// render of a frame that clears first. Small targets are forced into several passes with
// RendererOptions.edram_tiles; the real 1280x720 2 x 8_8_8_8 + D24S8 set (2160 tiles > 2048) tiles by itself,
// with the pass count of xenos_formats/edram.h's PlanPredicatedTiling, and is compared with single-target
// sets that fit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "raster/renderer.h"
#include "tests/raster/raster_test_util.h"
#include "xenos_formats/depth_stencil.h"
#include "xenos_formats/edram.h"
#include "xenos_formats/format_traits.h"

namespace xs::raster {
namespace {

using test::MakeDraw;
using test::TriangleSoup;

// Target t's colour is a different function of varying 0 (values outside [0, 1] for the wide formats).
class MrtShader final : public PixelShader {
 public:
  // outputs: which functions to emit, in target order (so a single-target frame can emit function 1 alone).
  explicit MrtShader(std::vector<int> functions) : functions_(std::move(functions)) {}
  void Shade(const PixelInputs& in, PixelOutputs& out) const override {
    for (std::size_t t = 0; t < functions_.size(); ++t) {
      for (int lane = 0; lane < kBlockLanes; ++lane) {
        const float r = in.varyings[0][0][lane], g = in.varyings[0][1][lane], b = in.varyings[0][2][lane],
                    a = in.varyings[0][3][lane];
        float* o[4] = {&out.color[t][0][lane], &out.color[t][1][lane], &out.color[t][2][lane],
                       &out.color[t][3][lane]};
        switch (functions_[t]) {
          case 0:
            *o[0] = r, *o[1] = g, *o[2] = b, *o[3] = a;
            break;
          case 1:
            *o[0] = 1.0f - r, *o[1] = g * b, *o[2] = a, *o[3] = 0.5f * r;
            break;
          default:
            *o[0] = r * 20.0f - 5.0f, *o[1] = g * 3.0f, *o[2] = -b, *o[3] = a * 40.0f;
            break;
        }
      }
    }
  }
  int ColorOutputs() const override { return static_cast<int>(functions_.size()); }

 private:
  std::vector<int> functions_;
};

TriangleSoup RandomScene(uint32_t width, uint32_t height, int count, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u01(0.0f, 1.0f);
  TriangleSoup soup;
  const auto w = static_cast<float>(width), h = static_cast<float>(height);
  // A far background over the whole target first, then random triangles of many sizes.
  for (const auto& [x, y] : {std::pair{-1.0f, -1.0f},
                             {w + 1, -1.0f},
                             {-1.0f, h + 1},
                             {w + 1, -1.0f},
                             {w + 1, h + 1},
                             {-1.0f, h + 1}}) {
    soup.vertices.push_back({x, y, 0.97f, {0.2f, 0.4f, 0.6f, 0.8f}});
  }
  for (int i = 0; i < count; ++i) {
    const float cx = -0.1f * w + 1.2f * w * u01(rng), cy = -0.1f * h + 1.2f * h * u01(rng);
    const float size = (i % 10 == 0 ? 0.8f : 0.15f) * std::max(w, h);
    for (int k = 0; k < 3; ++k) {
      soup.vertices.push_back({cx + size * (u01(rng) - 0.5f),
                               cy + size * (u01(rng) - 0.5f),
                               u01(rng),
                               {u01(rng), u01(rng), u01(rng), u01(rng)}});
    }
  }
  return soup;
}

PipelineState SceneState(int targets) {
  PipelineState state;
  state.depth_stencil.depth_test = true;
  state.depth_stencil.depth_write = true;
  state.depth_stencil.depth_func = CompareFunc::kLess;
  state.depth_stencil.stencil_test = true;
  state.depth_stencil.front = {CompareFunc::kAlways, StencilOp::kKeep, StencilOp::kDecr, StencilOp::kIncr};
  state.depth_stencil.back = {CompareFunc::kAlways, StencilOp::kKeep, StencilOp::kIncr, StencilOp::kInvert};
  for (int t = 0; t < targets; ++t) state.blend[t] = t % 2 == 0 ? AlphaBlend() : AdditiveBlend();
  return state;
}

// Two draws: an opaque half (no blending) and a blended half, after clearing every surface.
PassOutput RenderScene(Renderer& renderer, const TargetSetup& setup, const TriangleSoup& soup,
                       const std::vector<int>& functions, const PipelineState& blended) {
  EXPECT_TRUE(renderer.BeginPass(setup).has_value());
  for (int t = 0; t < static_cast<int>(setup.colors.size()); ++t) {
    EXPECT_TRUE(renderer.ClearColor(t, {0x40302010u, 0x01020304u}).has_value());
  }
  if (setup.depth) {
    EXPECT_TRUE(renderer.ClearDepthStencil(0xFFFFFF80u).has_value());
  }
  const MrtShader shader(functions);
  TriangleSoup first, second;
  const std::size_t half = soup.vertices.size() / 6 * 3;
  first.vertices.assign(soup.vertices.begin(), soup.vertices.begin() + static_cast<std::ptrdiff_t>(half));
  second.vertices.assign(soup.vertices.begin() + static_cast<std::ptrdiff_t>(half), soup.vertices.end());
  PipelineState opaque = blended;
  for (BlendState& b : opaque.blend) b = BlendState{};
  EXPECT_TRUE(renderer.Draw(MakeDraw(first, setup.width_px, setup.height_px, &shader, opaque)).has_value());
  EXPECT_TRUE(renderer.Draw(MakeDraw(second, setup.width_px, setup.height_px, &shader, blended)).has_value());
  return renderer.EndPass();
}

// The pass count of docs/evidence/xenos.md §4.2 written out: surfaces' pitch tiles ceil(W * (4x ? 2 : 1) /
// 80) * (64bpp ? 2 : 1), tile rows ceil(H * (>= 2x ? 2 : 1) / 16); one pass if the sum of tiles fits the
// budget, else bands of floor(budget / row pitch) tile rows (at least one).
uint32_t ExpectedPasses(const TargetSetup& setup, uint32_t budget_tiles) {
  const uint32_t scale_x = setup.msaa == formats::MsaaSamples::k4x ? 2 : 1,
                 scale_y = setup.msaa == formats::MsaaSamples::k1x ? 1 : 2;
  const uint32_t columns = (setup.width_px * scale_x + 79) / 80;
  uint32_t row_pitch = 0;
  for (const ColorTargetSetup& c : setup.colors) {
    const bool wide = c.format == formats::ColorFormat::k_16_16_16_16 ||
                      c.format == formats::ColorFormat::k_16_16_16_16_FLOAT ||
                      c.format == formats::ColorFormat::k_32_32_FLOAT;
    row_pitch += columns * (wide ? 2 : 1);
  }
  if (setup.depth) row_pitch += columns;
  const uint32_t rows = (setup.height_px * scale_y + 15) / 16;
  if (row_pitch * rows <= budget_tiles) return 1;
  const uint32_t rows_per_band = std::max(1u, budget_tiles / row_pitch);
  return (rows + rows_per_band - 1) / rows_per_band;
}

void ExpectSameSurface(const SurfaceImage& got, const SurfaceImage& expected, const std::string& what) {
  ASSERT_EQ(got.words.size(), expected.words.size()) << what;
  uint32_t wrong = 0;
  for (std::size_t i = 0; i < got.words.size(); ++i) {
    if (got.words[i] != expected.words[i] && wrong++ < 3) {
      const std::size_t sample = i / got.words_per_sample;
      ADD_FAILURE() << what << ": pixel (" << sample / got.samples % got.width_px << ","
                    << sample / got.samples / got.width_px << ") sample " << sample % got.samples << " word "
                    << i % got.words_per_sample << ": 0x" << std::hex << got.words[i] << " != single-pass 0x"
                    << expected.words[i];
    }
  }
  EXPECT_EQ(wrong, 0u) << what;
}

struct TilingCase {
  const char* name;
  uint32_t width, height;
  formats::MsaaSamples msaa;
  std::vector<formats::ColorFormat> colors;
  formats::DepthFormat depth;
  uint32_t edram_tiles;
};

TargetSetup SetupOf(const TilingCase& c) {
  TargetSetup setup;
  setup.width_px = c.width;
  setup.height_px = c.height;
  setup.msaa = c.msaa;
  for (formats::ColorFormat f : c.colors) setup.colors.push_back({f, 0});
  setup.depth = c.depth;
  return setup;
}

std::vector<int> Functions(std::size_t targets) {
  std::vector<int> functions;
  for (std::size_t t = 0; t < targets; ++t) functions.push_back(static_cast<int>(t));
  return functions;
}

TEST(PredicatedTiling, ForcedBandsGiveTheSinglePassBytes) {
  const TilingCase cases[] = {
      {"160x96 1x 2x8888+D24S8",
       160,
       96,
       formats::MsaaSamples::k1x,
       {formats::ColorFormat::k_8_8_8_8, formats::ColorFormat::k_8_8_8_8},
       formats::DepthFormat::kD24S8,
       20},
      {"160x96 1x one tile row per band",
       160,
       96,
       formats::MsaaSamples::k1x,
       {formats::ColorFormat::k_8_8_8_8, formats::ColorFormat::k_8_8_8_8},
       formats::DepthFormat::kD24S8,
       6},
      {"160x96 2x 2x8888+D24S8",
       160,
       96,
       formats::MsaaSamples::k2x,
       {formats::ColorFormat::k_8_8_8_8, formats::ColorFormat::k_8_8_8_8},
       formats::DepthFormat::kD24S8,
       40},
      {"160x96 4x 8888+16_16_16_16+D24FS8",
       160,
       96,
       formats::MsaaSamples::k4x,
       {formats::ColorFormat::k_8_8_8_8, formats::ColorFormat::k_16_16_16_16,
        formats::ColorFormat::k_2_10_10_10_FLOAT},
       formats::DepthFormat::kD24FS8,
       40},
      {"150x90 1x uneven last band",
       150,
       90,
       formats::MsaaSamples::k1x,
       {formats::ColorFormat::k_2_10_10_10_FLOAT, formats::ColorFormat::k_8_8_8_8_GAMMA},
       formats::DepthFormat::kD24FS8,
       20},
      {"budget below one tile row",
       160,
       40,
       formats::MsaaSamples::k2x,
       {formats::ColorFormat::k_8_8_8_8, formats::ColorFormat::k_8_8_8_8},
       formats::DepthFormat::kD24S8,
       3},
  };
  for (const TilingCase& c : cases) {
    const TargetSetup setup = SetupOf(c);
    const TriangleSoup soup = RandomScene(c.width, c.height, 160, 11);
    const PipelineState state = SceneState(static_cast<int>(c.colors.size()));
    for (bool reference : {false, true}) {
      RendererOptions single_options;
      single_options.reference = reference;
      single_options.bin_tile_px = 32;
      Renderer single(single_options);
      const PassOutput expected = RenderScene(single, setup, soup, Functions(c.colors.size()), state);
      EXPECT_EQ(expected.stats.bands, 1u) << c.name;

      RendererOptions tiled_options = single_options;
      tiled_options.edram_tiles = c.edram_tiles;
      tiled_options.threads = 2;
      Renderer tiled(tiled_options);
      // Leave garbage in EDRAM first: every band must clear before it draws.
      RenderScene(tiled, setup, RandomScene(c.width, c.height, 50, 999), Functions(c.colors.size()), state);
      const PassOutput got = RenderScene(tiled, setup, soup, Functions(c.colors.size()), state);
      const uint32_t passes = ExpectedPasses(setup, c.edram_tiles);
      EXPECT_GT(passes, 1u) << c.name;
      EXPECT_EQ(got.stats.bands, passes) << c.name;
      ASSERT_EQ(got.colors.size(), expected.colors.size());
      for (std::size_t t = 0; t < got.colors.size(); ++t) {
        ExpectSameSurface(
            got.colors[t], expected.colors[t],
            std::string(c.name) + (reference ? " reference" : " fast") + " colour " + std::to_string(t));
      }
      ASSERT_TRUE(got.depth && expected.depth);
      ExpectSameSurface(*got.depth, *expected.depth, std::string(c.name) + " depth");
      // Not vacuous: the scene wrote most pixels of every surface.
      uint32_t unchanged = 0;
      for (uint32_t word : got.depth->words) unchanged += word == 0xFFFFFF80u;
      EXPECT_LT(unchanged, got.depth->words.size() / 4) << c.name;
    }
  }
}

// 1280x720, 1x, 2 x 8_8_8_8 + D24S8: 16 x 45 tiles per surface, 2160 in all > 2048, so the hardware (and the
// model) must tile; the pass count is edram.h's plan. Colour target t must equal a single-pass frame of the
// set {8_8_8_8 (emitting target t's function), D24S8} (1440 tiles, fits), and the depth must equal either's.
TEST(PredicatedTiling, Real720pTwoColourTargetsPlusDepthTilesAsPlanned) {
  constexpr uint32_t kW = 1280, kH = 720;
  TargetSetup setup;
  setup.width_px = kW;
  setup.height_px = kH;
  setup.colors = {{formats::ColorFormat::k_8_8_8_8, 0}, {formats::ColorFormat::k_8_8_8_8, 0}};
  setup.depth = formats::DepthFormat::kD24S8;

  formats::RenderTargetSet set;
  set.width_px = kW;
  set.height_px = kH;
  set.color_count = 2;
  set.color_formats[0] = set.color_formats[1] = formats::ColorFormat::k_8_8_8_8;
  set.depth_format = formats::DepthFormat::kD24S8;
  const formats::PredicatedTilingPlan plan = formats::PlanPredicatedTiling(set);
  ASSERT_TRUE(plan.possible);
  // docs/evidence/xenos.md §4.2: 720 tiles per 1x 32bpp surface
  EXPECT_EQ(formats::ComputeEdramFootprint(set).total_tiles, 2160u);
  EXPECT_EQ(plan.bands, ExpectedPasses(setup, formats::kEdramTileCount));
  EXPECT_GT(plan.bands, 1u);

  const TriangleSoup soup = RandomScene(kW, kH, 300, 5);
  const PipelineState state = SceneState(2);
  RendererOptions options;
  options.threads = 2;
  Renderer renderer(options);
  const PassOutput tiled = RenderScene(renderer, setup, soup, {0, 1}, state);
  EXPECT_EQ(tiled.stats.bands, plan.bands);
  EXPECT_EQ(tiled.stats.edram_tiles, 2160u);

  for (int t = 0; t < 2; ++t) {
    TargetSetup single = setup;
    single.colors = {{formats::ColorFormat::k_8_8_8_8, 0}};
    PipelineState single_state = state;
    single_state.blend[0] = state.blend[t];
    const PassOutput expected = RenderScene(renderer, single, soup, {t}, single_state);
    EXPECT_EQ(expected.stats.bands, 1u);
    ExpectSameSurface(tiled.colors[t], expected.colors[0], "720p colour " + std::to_string(t));
    ExpectSameSurface(*tiled.depth, *expected.depth, "720p depth vs single-target set " + std::to_string(t));
  }
}

}  // namespace
}  // namespace xs::raster
