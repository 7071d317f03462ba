// Renderer::RestoreDepthStencil: a depth/stencil surface copied out of one frame and written back into EDRAM
// in a later frame with a different colour target set (so a different EDRAM placement) must hold exactly the
// same packed words, per sample, in every band of predicated tiling and at every MSAA level; drawing the same
// geometry with depth EQUAL then passes on exactly the samples the first frame covered (and on none when z is
// shifted); the restore is a command, ordered with clears and draws; mismatched surfaces are refused.
#include <gtest/gtest.h>

#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "raster/renderer.h"
#include "tests/raster/raster_test_util.h"
#include "xenos_formats/depth_stencil.h"

namespace xs::raster {
namespace {

using test::MakeDraw;
using test::ScreenVertex;
using test::TriangleSoup;

constexpr Vec4 kRed = {1.0f, 0.0f, 0.0f, 1.0f}, kGreen = {0.0f, 1.0f, 0.0f, 1.0f};

uint32_t Code(formats::DepthFormat format, float z) {
  return formats::EncodeDepth24(format, z, formats::Depth20e4Rounding::kNearestEven);
}

TargetSetup Targets(uint32_t width, uint32_t height, formats::MsaaSamples msaa,
                    const std::vector<formats::ColorFormat>& colors,
                    std::optional<formats::DepthFormat> depth) {
  TargetSetup setup;
  setup.width_px = width;
  setup.height_px = height;
  setup.msaa = msaa;
  for (formats::ColorFormat f : colors) setup.colors.push_back({f, 0});
  setup.depth = depth;
  return setup;
}

// Overlapping random triangles with a different z at every vertex (sloped planes), partly off screen.
TriangleSoup OverlappingScene(uint32_t width, uint32_t height, int count, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u01(0.0f, 1.0f);
  const auto w = static_cast<float>(width), h = static_cast<float>(height);
  TriangleSoup soup;
  for (int i = 0; i < count; ++i) {
    const float cx = -0.1f * w + 1.2f * w * u01(rng), cy = -0.1f * h + 1.2f * h * u01(rng);
    const float size = (i % 7 == 0 ? 0.9f : 0.3f) * w;
    for (int k = 0; k < 3; ++k)
      soup.vertices.push_back(
          {cx + size * (u01(rng) - 0.5f), cy + size * (u01(rng) - 0.5f), 0.05f + 0.9f * u01(rng), kRed});
  }
  return soup;
}

// A grid of cells, two triangles each, with shared vertices of random z: every sample is covered by exactly
// one triangle, so its stored depth comes from that triangle alone.
TriangleSoup TilingMesh(uint32_t width, uint32_t height, int cells_x, int cells_y, uint32_t seed, float dz) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u01(0.0f, 1.0f);
  std::vector<std::vector<ScreenVertex>> p(static_cast<size_t>(cells_y) + 1,
                                           std::vector<ScreenVertex>(static_cast<size_t>(cells_x) + 1));
  for (int j = 0; j <= cells_y; ++j)
    for (int i = 0; i <= cells_x; ++i) {
      float x = static_cast<float>(i) * static_cast<float>(width) / static_cast<float>(cells_x);
      float y = static_cast<float>(j) * static_cast<float>(height) / static_cast<float>(cells_y);
      if (i == 0) x = -1.0f;
      if (j == 0) y = -1.0f;
      if (i == cells_x) x = static_cast<float>(width) + 1.0f;
      if (j == cells_y) y = static_cast<float>(height) + 1.0f;
      p[static_cast<size_t>(j)][static_cast<size_t>(i)] = {x, y, 0.2f + 0.6f * u01(rng) + dz, kRed};
    }
  TriangleSoup soup;
  for (size_t j = 0; j < static_cast<size_t>(cells_y); ++j)
    for (size_t i = 0; i < static_cast<size_t>(cells_x); ++i) {
      const ScreenVertex a = p[j][i], b = p[j][i + 1], c = p[j + 1][i], d = p[j + 1][i + 1];
      soup.vertices.insert(soup.vertices.end(), {a, b, c, b, d, c});
    }
  return soup;
}

PipelineState DepthState(CompareFunc func, bool write) {
  PipelineState state;
  state.depth_stencil.depth_test = true;
  state.depth_stencil.depth_write = write;
  state.depth_stencil.depth_func = func;
  return state;
}

// Frame A: colour k_8_8_8_8 + depth, cleared (depth 1.0, stencil 0x5A), the soup drawn red with depth LESS.
PassOutput RenderDepthPass(Renderer& renderer, const TargetSetup& setup, const TriangleSoup& soup) {
  const ConstantColorShader red(kRed);
  EXPECT_TRUE(renderer.BeginPass(setup).has_value());
  EXPECT_TRUE(renderer.ClearColor(0, {0u, 0u}).has_value());
  EXPECT_TRUE(
      renderer.ClearDepthStencil(formats::PackDepthStencil(Code(*setup.depth, 1.0f), 0x5Au)).has_value());
  EXPECT_TRUE(
      renderer
          .Draw(MakeDraw(soup, setup.width_px, setup.height_px, &red, DepthState(CompareFunc::kLess, true)))
          .has_value());
  return renderer.EndPass();
}

// Frame B: colour targets cleared to 0, `depth` restored (or depth cleared to 1.0 when absent), the soup
// drawn green into every colour target with depth EQUAL and no depth write.
PassOutput RenderEqualPass(Renderer& renderer, const TargetSetup& setup, const TriangleSoup& soup,
                           const std::optional<SurfaceImage>& depth) {
  const ConstantColorShader green(kGreen, static_cast<int>(setup.colors.size()));
  EXPECT_TRUE(renderer.BeginPass(setup).has_value());
  for (int t = 0; t < static_cast<int>(setup.colors.size()); ++t)
    EXPECT_TRUE(renderer.ClearColor(t, {0u, 0u}).has_value());
  if (depth) {
    const auto restored = renderer.RestoreDepthStencil(*depth);
    EXPECT_TRUE(restored.has_value()) << (restored ? "" : restored.error().message);
  } else {
    EXPECT_TRUE(
        renderer.ClearDepthStencil(formats::PackDepthStencil(Code(*setup.depth, 1.0f), 0u)).has_value());
  }
  EXPECT_TRUE(renderer
                  .Draw(MakeDraw(soup, setup.width_px, setup.height_px, &green,
                                 DepthState(CompareFunc::kEqual, false)))
                  .has_value());
  return renderer.EndPass();
}

bool Written(const SurfaceImage& image, uint32_t x, uint32_t y, uint32_t s) {
  const uint32_t w = image.WordIndex(x, y, s);
  return image.words[w] != 0u || (image.words_per_sample == 2 && image.words[w + 1] != 0u);
}

void ExpectSameWords(const SurfaceImage& got, const SurfaceImage& expected, const std::string& what) {
  ASSERT_EQ(got.words.size(), expected.words.size()) << what;
  uint32_t wrong = 0;
  for (uint32_t y = 0; y < got.height_px; ++y)
    for (uint32_t x = 0; x < got.width_px; ++x)
      for (uint32_t s = 0; s < got.samples; ++s) {
        const uint32_t w = got.WordIndex(x, y, s);
        if (got.words[w] != expected.words[w] && wrong++ < 3)
          ADD_FAILURE() << what << ": pixel (" << x << "," << y << ") sample " << s << ": 0x" << std::hex
                        << got.words[w] << " != 0x" << expected.words[w];
      }
  EXPECT_EQ(wrong, 0u) << what;
}

struct RestoreCase {
  const char* name;
  formats::MsaaSamples msaa;
  formats::DepthFormat depth;
  uint32_t edram_tiles;  // kEdramTileCount = single pass
  bool bands_differ;     // the two target sets are split into different bands
};

const RestoreCase kCases[] = {
    {"1x D24S8", formats::MsaaSamples::k1x, formats::DepthFormat::kD24S8, formats::kEdramTileCount, false},
    {"1x D24FS8", formats::MsaaSamples::k1x, formats::DepthFormat::kD24FS8, formats::kEdramTileCount, false},
    {"2x D24S8", formats::MsaaSamples::k2x, formats::DepthFormat::kD24S8, formats::kEdramTileCount, false},
    {"4x D24FS8", formats::MsaaSamples::k4x, formats::DepthFormat::kD24FS8, formats::kEdramTileCount, false},
    {"1x D24S8 tiled", formats::MsaaSamples::k1x, formats::DepthFormat::kD24S8, 8, true},
    {"4x D24S8 tiled", formats::MsaaSamples::k4x, formats::DepthFormat::kD24S8, 13, true},
    {"4x D24FS8 one tile row per band", formats::MsaaSamples::k4x, formats::DepthFormat::kD24FS8, 3, false},
};

constexpr uint32_t kW = 83, kH = 57;  // not a multiple of a bin, a block or a tile

TEST(RestoreDepth, EqualPassesOnExactlyTheSamplesTheDepthPassCovered) {
  const TriangleSoup soup = OverlappingScene(kW, kH, 40, 5);
  for (const RestoreCase& c : kCases) {
    for (bool reference : {false, true}) {
      RendererOptions options;
      options.reference = reference;
      options.edram_tiles = c.edram_tiles;
      options.threads = reference ? 0 : 2;
      options.bin_tile_px = 16;
      Renderer renderer(options);
      const TargetSetup setup_a = Targets(kW, kH, c.msaa, {formats::ColorFormat::k_8_8_8_8}, c.depth);
      const PassOutput a = RenderDepthPass(renderer, setup_a, soup);
      // A second target set: other formats, another EDRAM placement of the depth surface.
      const TargetSetup setup_b = Targets(
          kW, kH, c.msaa, {formats::ColorFormat::k_16_16_16_16, formats::ColorFormat::k_2_10_10_10}, c.depth);
      const PassOutput b = RenderEqualPass(renderer, setup_b, soup, a.depth);
      const std::string what = std::string(c.name) + (reference ? " reference" : " fast");
      ASSERT_TRUE(a.depth && b.depth) << what;
      if (c.edram_tiles < formats::kEdramTileCount) {
        EXPECT_GT(a.stats.bands, 1u) << what;
        EXPECT_GT(b.stats.bands, 1u) << what;
        if (c.bands_differ) {
          EXPECT_NE(a.stats.bands, b.stats.bands) << what;
        }
      }
      // No depth write in B: its depth is the restored surface, word for word.
      ExpectSameWords(*b.depth, *a.depth, what + " depth");
      uint32_t covered = 0, mismatched = 0;
      for (uint32_t y = 0; y < kH; ++y)
        for (uint32_t x = 0; x < kW; ++x)
          for (uint32_t s = 0; s < a.colors[0].samples; ++s) {
            const bool in_a = Written(a.colors[0], x, y, s);
            covered += in_a;
            for (int t = 0; t < 2; ++t) {
              if (Written(b.colors[static_cast<size_t>(t)], x, y, s) != in_a && mismatched++ < 5)
                ADD_FAILURE() << what << " target " << t << " pixel (" << x << "," << y << ") sample " << s
                              << ": depth pass covered " << in_a;
            }
          }
      EXPECT_EQ(mismatched, 0u) << what;
      // Not vacuous: part of the target covered, part not.
      const auto total = static_cast<uint32_t>(a.depth->words.size());
      EXPECT_GT(covered, total / 4) << what;
      EXPECT_LT(covered, total) << what;
    }
  }
}

// Halo's depth pass and lighting pass use different shaders: an alpha-tested, discarding (late-z) shader
// writes the depth, a flat early-z one tests it EQUAL, or the other way round, and the reference path may
// run either. The interpolated z must not depend on any of that.
class MayDiscardVaryingShader final : public PixelShader {
 public:
  void Shade(const PixelInputs& in, PixelOutputs& out) const override {
    for (int c = 0; c < 4; ++c)
      for (int lane = 0; lane < kBlockLanes; ++lane) out.color[0][c][lane] = in.varyings[0][c][lane];
    out.discard_mask = 0;
  }
  bool MayDiscard() const override { return true; }
};

TEST(RestoreDepth, EqualHoldsAcrossShaderPathsAndTheReferencePath) {
  const TriangleSoup soup = OverlappingScene(kW, kH, 40, 9);
  const MayDiscardVaryingShader late;
  const ConstantColorShader flat(kGreen);
  for (formats::MsaaSamples msaa : {formats::MsaaSamples::k1x, formats::MsaaSamples::k4x}) {
    for (int variant = 0; variant < 4; ++variant) {
      const bool late_first = (variant & 1) != 0, reference_second = (variant & 2) != 0;
      const TargetSetup setup =
          Targets(kW, kH, msaa, {formats::ColorFormat::k_8_8_8_8}, formats::DepthFormat::kD24FS8);
      const auto render = [&](bool reference, const PixelShader& shader, const PipelineState& state,
                              const std::optional<SurfaceImage>& depth) {
        RendererOptions options;
        options.reference = reference;
        Renderer renderer(options);
        EXPECT_TRUE(renderer.BeginPass(setup).has_value());
        EXPECT_TRUE(renderer.ClearColor(0, {0u, 0u}).has_value());
        if (depth) {
          EXPECT_TRUE(renderer.RestoreDepthStencil(*depth).has_value());
        } else {
          EXPECT_TRUE(
              renderer
                  .ClearDepthStencil(formats::PackDepthStencil(Code(formats::DepthFormat::kD24FS8, 1.0f), 0u))
                  .has_value());
        }
        EXPECT_TRUE(renderer.Draw(MakeDraw(soup, kW, kH, &shader, state)).has_value());
        return renderer.EndPass();
      };
      PipelineState write = DepthState(CompareFunc::kLess, true),
                    test = DepthState(CompareFunc::kEqual, false);
      (late_first ? write : test).alpha_test = {true, CompareFunc::kAlways, 0.0f};
      const PassOutput a =
          render(false, late_first ? static_cast<const PixelShader&>(late) : flat, write, {});
      const PassOutput b =
          render(reference_second, late_first ? static_cast<const PixelShader&>(flat) : late, test, a.depth);
      uint32_t mismatched = 0;
      for (uint32_t y = 0; y < kH; ++y)
        for (uint32_t x = 0; x < kW; ++x)
          for (uint32_t s = 0; s < a.colors[0].samples; ++s)
            if (Written(a.colors[0], x, y, s) != Written(b.colors[0], x, y, s) && mismatched++ < 5)
              ADD_FAILURE() << "variant " << variant << " pixel (" << x << "," << y << ") sample " << s;
      EXPECT_EQ(mismatched, 0u) << "samples " << a.colors[0].samples << " variant " << variant;
    }
  }
}

TEST(RestoreDepth, ShiftedZAndAClearedDepthPassNowhere) {
  for (const RestoreCase& c : kCases) {
    RendererOptions options;
    options.edram_tiles = c.edram_tiles;
    Renderer renderer(options);
    const TriangleSoup mesh = TilingMesh(kW, kH, 7, 5, 3, 0.0f);
    // 2^-10 in z: thousands of D24S8 codes, and at least one D24FS8 code at z < 1.
    const TriangleSoup shifted = TilingMesh(kW, kH, 7, 5, 3, 1.0f / 1024.0f);
    const TargetSetup setup_a = Targets(kW, kH, c.msaa, {formats::ColorFormat::k_8_8_8_8}, c.depth);
    const TargetSetup setup_b = Targets(kW, kH, c.msaa, {formats::ColorFormat::k_8_8_8_8_GAMMA}, c.depth);
    const PassOutput a = RenderDepthPass(renderer, setup_a, mesh);
    ASSERT_TRUE(a.depth) << c.name;
    const auto count_written = [](const SurfaceImage& image) {
      uint32_t n = 0;
      for (uint32_t y = 0; y < image.height_px; ++y)
        for (uint32_t x = 0; x < image.width_px; ++x)
          for (uint32_t s = 0; s < image.samples; ++s) n += Written(image, x, y, s);
      return n;
    };
    const auto samples = static_cast<uint32_t>(a.depth->words.size());
    EXPECT_EQ(count_written(a.colors[0]), samples) << c.name << ": the mesh covers every sample";
    EXPECT_EQ(count_written(RenderEqualPass(renderer, setup_b, mesh, a.depth).colors[0]), samples) << c.name;
    EXPECT_EQ(count_written(RenderEqualPass(renderer, setup_b, shifted, a.depth).colors[0]), 0u) << c.name;
    EXPECT_EQ(count_written(RenderEqualPass(renderer, setup_b, mesh, std::nullopt).colors[0]), 0u) << c.name;
  }
}

// Any packed words (the restore is a raw copy: no decode, stencil included) come back unchanged, whatever the
// colour targets in front of the depth surface, the band split, the bin size and the threads.
TEST(RestoreDepth, ArbitraryWordsRoundTripThroughEdram) {
  struct Layout {
    std::vector<formats::ColorFormat> colors;
    uint32_t edram_tiles;
  };
  const Layout layouts[] = {
      {{}, formats::kEdramTileCount},
      {{formats::ColorFormat::k_8_8_8_8}, formats::kEdramTileCount},
      {{formats::ColorFormat::k_16_16_16_16, formats::ColorFormat::k_32_32_FLOAT}, formats::kEdramTileCount},
      {{formats::ColorFormat::k_32_32_FLOAT, formats::ColorFormat::k_32_32_FLOAT}, 7},
      {{formats::ColorFormat::k_8_8_8_8}, 3}};
  std::mt19937 rng(77);
  for (formats::MsaaSamples msaa :
       {formats::MsaaSamples::k1x, formats::MsaaSamples::k2x, formats::MsaaSamples::k4x}) {
    for (formats::DepthFormat format : formats::kAllDepthFormats) {
      SurfaceImage image;
      image.is_depth = true;
      image.depth_format = format;
      image.width_px = kW;
      image.height_px = kH;
      image.samples = formats::SampleCount(msaa);
      image.words.resize(static_cast<size_t>(kW) * kH * image.samples);
      for (uint32_t& w : image.words) w = static_cast<uint32_t>(rng());
      for (const Layout& layout : layouts) {
        for (int threads : {0, 3}) {
          RendererOptions options;
          options.edram_tiles = layout.edram_tiles;
          options.threads = threads;
          options.bin_tile_px = threads == 0 ? 64 : 8;
          Renderer renderer(options);
          const TargetSetup setup = Targets(kW, kH, msaa, layout.colors, format);
          ASSERT_TRUE(renderer.BeginPass(setup).has_value());
          for (int t = 0; t < static_cast<int>(layout.colors.size()); ++t)
            EXPECT_TRUE(renderer.ClearColor(t, {0x01020304u, 0x05060708u}).has_value());
          ASSERT_TRUE(renderer.RestoreDepthStencil(image).has_value());
          const PassOutput out = renderer.EndPass();
          const std::string what = std::string(formats::DepthFormatName(format)) + " samples " +
                                   std::to_string(image.samples) + " colours " +
                                   std::to_string(layout.colors.size()) + " tiles " +
                                   std::to_string(layout.edram_tiles) + " threads " + std::to_string(threads);
          if (layout.edram_tiles < formats::kEdramTileCount) {
            EXPECT_GT(out.stats.bands, 1u) << what;
          }
          ASSERT_TRUE(out.depth) << what;
          ExpectSameWords(*out.depth, image, what);
          // The colour surfaces beside it are untouched by the restore.
          for (const SurfaceImage& color : out.colors)
            for (size_t i = 0; i < color.words.size(); ++i)
              ASSERT_EQ(color.words[i], color.words_per_sample == 2 && i % 2 == 1 ? 0x05060708u : 0x01020304u)
                  << what;
        }
      }
    }
  }
}

SurfaceImage Uniform(const TargetSetup& setup, uint32_t word) {
  SurfaceImage image;
  image.is_depth = true;
  image.depth_format = *setup.depth;
  image.width_px = setup.width_px;
  image.height_px = setup.height_px;
  image.samples = formats::SampleCount(setup.msaa);
  image.words.assign(static_cast<size_t>(image.width_px) * image.height_px * image.samples, word);
  return image;
}

TEST(RestoreDepth, RunsInCommandOrderWithClearsAndDraws) {
  const ConstantColorShader red(kRed);
  for (uint32_t edram_tiles : {formats::kEdramTileCount, 3u}) {
    RendererOptions options;
    options.edram_tiles = edram_tiles;
    Renderer renderer(options);
    const TargetSetup setup = Targets(kW, kH, formats::MsaaSamples::k2x, {formats::ColorFormat::k_8_8_8_8},
                                      formats::DepthFormat::kD24S8);
    const SurfaceImage x = Uniform(setup, 0x12345678u), y = Uniform(setup, 0x9ABCDEF0u);
    const uint32_t clear = 0xFFFFFF00u;
    const auto depth_after = [&](const auto& record) {
      EXPECT_TRUE(renderer.BeginPass(setup).has_value());
      EXPECT_TRUE(renderer.ClearColor(0, {0u, 0u}).has_value());
      record();
      return *renderer.EndPass().depth;
    };
    const std::string what = "tiles " + std::to_string(edram_tiles);
    ExpectSameWords(depth_after([&] {
                      ASSERT_TRUE(renderer.RestoreDepthStencil(x).has_value());
                      EXPECT_TRUE(renderer.ClearDepthStencil(clear).has_value());
                    }),
                    Uniform(setup, clear), what + " restore, clear");
    ExpectSameWords(depth_after([&] {
                      EXPECT_TRUE(renderer.ClearDepthStencil(clear).has_value());
                      ASSERT_TRUE(renderer.RestoreDepthStencil(x).has_value());
                    }),
                    x, what + " clear, restore");
    ExpectSameWords(depth_after([&] {
                      ASSERT_TRUE(renderer.RestoreDepthStencil(y).has_value());
                      ASSERT_TRUE(renderer.RestoreDepthStencil(x).has_value());
                    }),
                    x, what + " restore y, restore x");
    // A draw writing depth (ALWAYS) over the whole target, before and after the restore.
    TriangleSoup full;
    const float w = static_cast<float>(kW) + 1.0f, h = static_cast<float>(kH) + 1.0f;
    full.vertices = {{-1.0f, -1.0f, 0.25f}, {w, -1.0f, 0.25f}, {-1.0f, h, 0.25f},
                     {w, -1.0f, 0.25f},     {w, h, 0.25f},     {-1.0f, h, 0.25f}};
    const PipelineState always = DepthState(CompareFunc::kAlways, true);
    ExpectSameWords(
        depth_after([&] {
          ASSERT_TRUE(renderer.RestoreDepthStencil(x).has_value());
          ASSERT_TRUE(renderer.Draw(MakeDraw(full, kW, kH, &red, always)).has_value());
        }),
        Uniform(setup, formats::PackDepthStencil(Code(formats::DepthFormat::kD24S8, 0.25f), 0x78u)),
        what + " restore, draw");
    ExpectSameWords(depth_after([&] {
                      ASSERT_TRUE(renderer.Draw(MakeDraw(full, kW, kH, &red, always)).has_value());
                      ASSERT_TRUE(renderer.RestoreDepthStencil(x).has_value());
                    }),
                    x, what + " draw, restore");
  }
}

TEST(RestoreDepth, RefusesSurfacesThatDoNotMatchTheTargetSet) {
  Renderer renderer;
  const TargetSetup setup = Targets(kW, kH, formats::MsaaSamples::k2x, {formats::ColorFormat::k_8_8_8_8},
                                    formats::DepthFormat::kD24FS8);
  const SurfaceImage good = Uniform(setup, 0x11111111u);
  const uint32_t clear = 0xFFFFFF00u;
  struct Bad {
    const char* name;
    SurfaceImage image;
  };
  std::vector<Bad> bad;
  const auto add = [&](const char* name, auto change) {
    SurfaceImage image = good;
    change(image);
    bad.push_back({name, std::move(image)});
  };
  add("wider", [](SurfaceImage& i) {
    i.width_px += 1;
    i.words.resize(static_cast<size_t>(i.width_px) * i.height_px * i.samples);
  });
  add("shorter", [](SurfaceImage& i) {
    i.height_px -= 1;
    i.words.resize(static_cast<size_t>(i.width_px) * i.height_px * i.samples);
  });
  add("other depth format", [](SurfaceImage& i) { i.depth_format = formats::DepthFormat::kD24S8; });
  add("1 sample", [](SurfaceImage& i) {
    i.samples = 1;
    i.words.resize(static_cast<size_t>(i.width_px) * i.height_px);
  });
  add("4 samples", [](SurfaceImage& i) {
    i.samples = 4;
    i.words.resize(static_cast<size_t>(i.width_px) * i.height_px * 4);
  });
  // Inconsistent images whose word count happens to fit: the sample count and the layout are checked too.
  add("1 sample, 2 words a pixel", [](SurfaceImage& i) { i.samples = 1; });
  add("two words per sample, one word a sample", [](SurfaceImage& i) { i.words_per_sample = 2; });
  add("a colour surface", [](SurfaceImage& i) { i.is_depth = false; });
  add("two words per sample", [](SurfaceImage& i) {
    i.words_per_sample = 2;
    i.words.resize(i.words.size() * 2);
  });
  add("words missing", [](SurfaceImage& i) { i.words.pop_back(); });
  add("no words", [](SurfaceImage& i) { i.words.clear(); });
  for (const Bad& b : bad) {
    ASSERT_TRUE(renderer.BeginPass(setup).has_value());
    EXPECT_TRUE(renderer.ClearDepthStencil(clear).has_value());
    EXPECT_FALSE(renderer.RestoreDepthStencil(b.image).has_value()) << b.name;
    // A refused restore records nothing.
    const PassOutput out = renderer.EndPass();
    ExpectSameWords(*out.depth, Uniform(setup, clear), b.name);
  }
  // The same surface fits; a set without depth refuses any.
  ASSERT_TRUE(renderer.BeginPass(setup).has_value());
  EXPECT_TRUE(renderer.RestoreDepthStencil(good).has_value());
  renderer.EndPass();
  // Outside a frame there is no target set to restore into (the previous frame's set must not be used: the
  // command would be dropped by the next BeginPass), as for Draw.
  EXPECT_FALSE(renderer.RestoreDepthStencil(good).has_value());
  ASSERT_TRUE(renderer.BeginPass(setup).has_value());
  EXPECT_TRUE(renderer.ClearDepthStencil(clear).has_value());
  ExpectSameWords(*renderer.EndPass().depth, Uniform(setup, clear), "restore before BeginPass");
  EXPECT_FALSE(Renderer().RestoreDepthStencil(good).has_value()) << "a new renderer";
  ASSERT_TRUE(
      renderer.BeginPass(Targets(kW, kH, formats::MsaaSamples::k2x, {formats::ColorFormat::k_8_8_8_8}, {}))
          .has_value());
  EXPECT_FALSE(renderer.RestoreDepthStencil(good).has_value());
  EXPECT_FALSE(renderer.EndPass().depth.has_value());
}

}  // namespace
}  // namespace xs::raster
