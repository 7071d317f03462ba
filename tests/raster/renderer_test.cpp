// End-to-end behaviour of the tile renderer: fill rule, determinism across threads, bins and the reference
// path, blending against the codecs, the fp16 refusal, predicated tiling and depth precision.
#include "raster/renderer.h"

#include <gtest/gtest.h>

#include <random>

#include "tests/raster/raster_test_util.h"
#include "xenos_formats/rt_pixel_codec.h"

namespace xs::raster {
namespace {

using test::MakeDraw;
using test::ScreenVertex;
using test::SingleTarget;
using test::TriangleSoup;

PassOutput RenderSoup(const RendererOptions& options, const TargetSetup& setup, const TriangleSoup& soup,
                      const PixelShader& shader, const PipelineState& state = {},
                      formats::PackedPixel clear = {}) {
  Renderer renderer(options);
  EXPECT_TRUE(renderer.BeginPass(setup).has_value());
  for (int t = 0; t < static_cast<int>(setup.colors.size()); ++t)
    EXPECT_TRUE(renderer.ClearColor(t, clear).has_value());
  if (setup.depth) {
    EXPECT_TRUE(renderer.ClearDepthStencil(0xFFFFFF00u).has_value());
  }
  const auto result = renderer.Draw(MakeDraw(soup, setup.width_px, setup.height_px, &shader, state));
  EXPECT_TRUE(result.has_value()) << (result ? "" : result.error().message);
  return renderer.EndPass();
}

// A jittered grid of shared vertices triangulated into two triangles per cell: every pixel is covered once.
TriangleSoup JitteredGrid(uint32_t width, uint32_t height, int cells_x, int cells_y, uint32_t seed,
                          float alpha) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> jitter(-0.24f, 0.24f);  // keeps every cell convex
  std::vector<std::vector<std::pair<float, float>>> points(cells_y + 1,
                                                           std::vector<std::pair<float, float>>(cells_x + 1));
  for (int j = 0; j <= cells_y; ++j) {
    for (int i = 0; i <= cells_x; ++i) {
      float x = static_cast<float>(i) * static_cast<float>(width) / static_cast<float>(cells_x);
      float y = static_cast<float>(j) * static_cast<float>(height) / static_cast<float>(cells_y);
      // Interior points move to odd sub-pixel positions; the border stays beyond the target.
      if (i > 0 && i < cells_x) x += jitter(rng) * static_cast<float>(width) / static_cast<float>(cells_x);
      if (j > 0 && j < cells_y) y += jitter(rng) * static_cast<float>(height) / static_cast<float>(cells_y);
      if (i == 0) x = -2.0f;
      if (j == 0) y = -2.0f;
      if (i == cells_x) x = static_cast<float>(width) + 2.0f;
      if (j == cells_y) y = static_cast<float>(height) + 2.0f;
      points[j][i] = {x, y};
    }
  }
  TriangleSoup soup;
  const Vec4 color = {alpha, alpha, alpha, alpha};
  auto add = [&](std::pair<float, float> p) { soup.vertices.push_back({p.first, p.second, 0.5f, color}); };
  for (int j = 0; j < cells_y; ++j) {
    for (int i = 0; i < cells_x; ++i) {
      const bool flip = ((i + j) & 1) != 0;
      const auto a = points[j][i], b = points[j][i + 1], c = points[j + 1][i], d = points[j + 1][i + 1];
      if (flip) {
        add(a), add(b), add(d), add(a), add(d), add(c);
      } else {
        add(a), add(b), add(c), add(b), add(d), add(c);
      }
    }
  }
  return soup;
}

// A fan of triangles around one vertex at an odd sub-pixel position, covering a rectangle.
TriangleSoup Fan(float cx, float cy, float x0, float y0, float x1, float y1, int segments_per_side) {
  std::vector<std::pair<float, float>> ring;
  const auto f = [segments_per_side](int k) {
    return static_cast<float>(k) / static_cast<float>(segments_per_side);
  };
  for (int k = 0; k < segments_per_side; ++k) ring.push_back({x0 + (x1 - x0) * f(k), y0});
  for (int k = 0; k < segments_per_side; ++k) ring.push_back({x1, y0 + (y1 - y0) * f(k)});
  for (int k = 0; k < segments_per_side; ++k) ring.push_back({x1 - (x1 - x0) * f(k), y1});
  for (int k = 0; k < segments_per_side; ++k) ring.push_back({x0, y1 - (y1 - y0) * f(k)});
  TriangleSoup soup;
  const Vec4 color = {1.0f / 255.0f, 0.0f, 0.0f, 1.0f};
  for (std::size_t k = 0; k < ring.size(); ++k) {
    const auto a = ring[k], b = ring[(k + 1) % ring.size()];
    soup.vertices.push_back({cx, cy, 0.5f, color});
    soup.vertices.push_back({a.first, a.second, 0.5f, color});
    soup.vertices.push_back({b.first, b.second, 0.5f, color});
  }
  return soup;
}

PipelineState Additive() {
  PipelineState state;
  state.blend[0] = AdditiveBlend();
  return state;
}

// Count how often each sample was covered: additive blending of 1/255 into 8_8_8_8 adds one code per draw.
void ExpectEverySampleCoveredOnce(const PassOutput& frame) {
  const SurfaceImage& image = frame.colors[0];
  uint32_t wrong = 0;
  for (uint32_t y = 0; y < image.height_px; ++y)
    for (uint32_t x = 0; x < image.width_px; ++x)
      for (uint32_t s = 0; s < image.samples; ++s) {
        const uint32_t r = image.words[image.WordIndex(x, y, s)] & 0xFFu;
        if (r != 1u && wrong++ < 5)
          ADD_FAILURE() << "pixel " << x << "," << y << " sample " << s << " count " << r;
      }
  EXPECT_EQ(wrong, 0u);
}

TEST(FillRule, JitteredMeshCoversEveryPixelExactlyOnce) {
  const VaryingColorShader shader;
  for (formats::MsaaSamples msaa :
       {formats::MsaaSamples::k1x, formats::MsaaSamples::k2x, formats::MsaaSamples::k4x}) {
    for (uint32_t seed : {1u, 2u, 3u}) {
      const TriangleSoup soup = JitteredGrid(97, 61, 13, 9, seed, 1.0f / 255.0f);
      ExpectEverySampleCoveredOnce(RenderSoup({}, SingleTarget(97, 61, formats::ColorFormat::k_8_8_8_8, msaa),
                                              soup, shader, Additive()));
    }
  }
}

TEST(FillRule, FanAroundOneVertexCoversEveryPixelOnce) {
  const VaryingColorShader shader;
  for (formats::MsaaSamples msaa : {formats::MsaaSamples::k1x, formats::MsaaSamples::k4x}) {
    const TriangleSoup soup = Fan(20.3125f, 17.6875f, -1.0f, -1.0f, 41.0f, 33.0f, 7);
    ExpectEverySampleCoveredOnce(RenderSoup({}, SingleTarget(40, 32, formats::ColorFormat::k_8_8_8_8, msaa),
                                            soup, shader, Additive()));
  }
}

TEST(Determinism, ThreadsBinSizesAndTheReferencePathGiveIdenticalBytes) {
  const VaryingColorShader shader;
  const TriangleSoup soup = JitteredGrid(203, 117, 17, 11, 7, 0.3f);
  PipelineState state;
  state.blend[0] = AlphaBlend();
  for (formats::ColorFormat format :
       {formats::ColorFormat::k_8_8_8_8, formats::ColorFormat::k_2_10_10_10_FLOAT,
        formats::ColorFormat::k_8_8_8_8_GAMMA}) {
    for (formats::MsaaSamples msaa : {formats::MsaaSamples::k1x, formats::MsaaSamples::k4x}) {
      const TargetSetup setup = SingleTarget(203, 117, format, msaa);
      RendererOptions base;
      const PassOutput expected = RenderSoup(base, setup, soup, shader, state, {0x40404040u, 0});
      for (int threads : {1, 2, 8}) {
        for (int bin : {32, 64}) {
          for (bool reference : {false, true}) {
            RendererOptions options;
            options.threads = threads;
            options.bin_tile_px = bin;
            options.reference = reference;
            const PassOutput got = RenderSoup(options, setup, soup, shader, state, {0x40404040u, 0});
            EXPECT_EQ(got.colors[0].words, expected.colors[0].words)
                << formats::ColorFormatName(format) << " threads " << threads << " bin " << bin << " ref "
                << reference;
          }
        }
      }
    }
  }
}

// Clears are commands of a pass, as draws and restores are: outside BeginPass/EndPass they are errors and
// record nothing (the next BeginPass would drop them), so EDRAM keeps what the last pass left.
TEST(Renderer, ClearsOutsideAPassAreErrors) {
  const TargetSetup setup = SingleTarget(8, 8, formats::ColorFormat::k_8_8_8_8, formats::MsaaSamples::k1x,
                                         formats::DepthFormat::kD24S8);
  Renderer renderer;
  EXPECT_FALSE(renderer.ClearColor(0, {0x11223344u, 0u}).has_value()) << "a new renderer";
  EXPECT_FALSE(renderer.ClearDepthStencil(0x55667788u).has_value()) << "a new renderer";
  ASSERT_TRUE(renderer.BeginPass(setup).has_value());
  EXPECT_TRUE(renderer.ClearColor(0, {0x01020304u, 0u}).has_value());
  EXPECT_TRUE(renderer.ClearDepthStencil(0xFFFFFF00u).has_value());
  const auto expect_words = [](const PassOutput& out, const char* when) {
    ASSERT_EQ(out.colors.size(), 1u) << when;
    ASSERT_TRUE(out.depth.has_value()) << when;
    ASSERT_EQ(out.colors[0].words.size(), 64u) << when;
    ASSERT_EQ(out.depth->words.size(), 64u) << when;
    for (uint32_t w : out.colors[0].words) EXPECT_EQ(w, 0x01020304u) << when;
    for (uint32_t w : out.depth->words) EXPECT_EQ(w, 0xFFFFFF00u) << when;
  };
  expect_words(renderer.EndPass(), "the cleared pass");
  const core::Status late_color = renderer.ClearColor(0, {0xAABBCCDDu, 0u});
  ASSERT_FALSE(late_color.has_value()) << "after EndPass";
  EXPECT_NE(late_color.error().message.find("outside"), std::string::npos) << late_color.error().message;
  EXPECT_FALSE(renderer.ClearDepthStencil(0u).has_value()) << "after EndPass";
  // A pass without clears copies out what EDRAM holds: the refused clears left no trace.
  ASSERT_TRUE(renderer.BeginPass(setup).has_value());
  expect_words(renderer.EndPass(), "the next pass");
}

}  // namespace
}  // namespace xs::raster
