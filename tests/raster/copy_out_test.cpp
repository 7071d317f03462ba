// EndPass's raw copy-out (raster/predicated_tiling.cpp: 1x 32bpp surfaces in runs of consecutive dwords,
// others sample by sample) against EDRAM itself: the same pass ended without copy-out leaves its pixels in
// EDRAM, and every sample of every copied-out target and of depth must equal the EDRAM dword at the address
// of the layout rule (xenos_formats/edram.h EdramSampleDwordAddress, surfaces placed from tile 0 in
// footprint order). Widths across the 80-sample tile edge and the depth half-swap, 32/64bpp, 1x and 4x.
#include <cstdint>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "raster/renderer.h"
#include "tests/raster/raster_test_util.h"
#include "xenos_formats/edram.h"

namespace xs::raster {
namespace {

void ExpectCopyOutEqualsEdram(const TargetSetup& setup, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f),
      px(-10.0f, static_cast<float>(setup.width_px) + 10.0f),
      py(-10.0f, static_cast<float>(setup.height_px) + 10.0f);
  test::TriangleSoup soup;
  for (int t = 0; t < 60; ++t)
    for (int v = 0; v < 3; ++v)
      soup.vertices.push_back({px(rng), py(rng), unit(rng), {unit(rng), unit(rng), unit(rng), unit(rng)}});
  PipelineState state;
  state.depth_stencil.depth_test = state.depth_stencil.depth_write = setup.depth.has_value();
  const VaryingColorShader shader;
  const auto render = [&](Renderer& renderer, bool copy_out) {
    EXPECT_TRUE(renderer.BeginPass(setup).has_value());
    for (int c = 0; c < static_cast<int>(setup.colors.size()); ++c)
      EXPECT_TRUE(renderer.ClearColor(c, {0x0BADF00Du + static_cast<uint32_t>(c), 0x5EEDu}).has_value());
    if (setup.depth) {
      EXPECT_TRUE(renderer.ClearDepthStencil(0xFFFFFF5Au).has_value());
    }
    EXPECT_TRUE(
        renderer.Draw(test::MakeDraw(soup, setup.width_px, setup.height_px, &shader, state)).has_value());
    return renderer.EndPass(copy_out);
  };
  Renderer copied, kept;
  const PassOutput out = render(copied, true);
  const PassOutput in_edram = render(kept, false);
  ASSERT_EQ(out.stats.bands, 1u);
  ASSERT_TRUE(in_edram.colors.empty());
  const uint32_t* edram = kept.Edram().Data();

  const formats::EdramFootprint footprint = formats::ComputeEdramFootprint(RenderTargetSetOf(setup));
  uint32_t base = 0;
  std::size_t color = 0;
  for (std::size_t i = 0; i < footprint.surface_count; ++i) {
    const formats::EdramSurfaceFootprint& f = footprint.surfaces[i];
    const formats::EdramSurface surface{base, setup.width_px, setup.msaa, f.is_64bpp, f.is_depth};
    const SurfaceImage& image = f.is_depth ? *out.depth : out.colors[color++];
    for (uint32_t y = 0; y < image.height_px; ++y)
      for (uint32_t x = 0; x < image.width_px; ++x)
        for (uint32_t s = 0; s < image.samples; ++s)
          for (uint32_t w = 0; w < image.words_per_sample; ++w)
            ASSERT_EQ(image.words[image.WordIndex(x, y, s) + w],
                      edram[formats::EdramSampleDwordAddress(surface, x, y, s) + w])
                << "surface " << i << " at " << x << "," << y << " sample " << s << " word " << w;
    base += f.pitch_tiles * footprint.tile_rows;
  }
}

TEST(CopyOut, EverySampleEqualsItsEdramDword) {
  uint32_t seed = 1;
  for (uint32_t width : {203u, 77u, 160u, 41u}) {
    for (formats::MsaaSamples msaa : {formats::MsaaSamples::k1x, formats::MsaaSamples::k4x}) {
      TargetSetup setup =
          test::SingleTarget(width, 45, formats::ColorFormat::k_8_8_8_8, msaa, formats::DepthFormat::kD24S8);
      setup.colors.push_back({formats::ColorFormat::k_2_10_10_10_FLOAT, 0});
      ExpectCopyOutEqualsEdram(setup, seed++);
      setup.colors.push_back({formats::ColorFormat::k_16_16_16_16_FLOAT, 0});  // 64bpp: sample by sample
      ExpectCopyOutEqualsEdram(setup, seed++);
      ExpectCopyOutEqualsEdram(test::SingleTarget(width, 37, formats::ColorFormat::k_2_10_10_10, msaa),
                               seed++);
    }
  }
}

}  // namespace
}  // namespace xs::raster
