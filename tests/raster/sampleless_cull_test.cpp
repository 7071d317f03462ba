// Setup's drop of small triangles that cover no sample (raster/setup.h, fast path only): scenes of many
// tiny triangles in overlapping opaque layers (depth LEQUAL with write), a depth-EQUAL layer at the same
// depths, a blended layer on top and a stencil-counting layer (INCR on pass, so a dropped triangle that
// covered a sample would show), at 1x and 4x MSAA, give the bytes of the reference path (which keeps every
// triangle) in every target and in depth/stencil, at 0 and 2 threads; and the fast path really sets up
// fewer triangles (PassStats::triangles_setup).
#include <cstdint>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "raster/renderer.h"
#include "tests/raster/raster_test_util.h"

namespace xs::raster {
namespace {

constexpr uint32_t kW = 61, kH = 37;

// `count` triangles, each inside a box of up to `size` px at a random place, at depth z (or random when
// z < 0); a few triangles reach up to 2.5 px so that both sides of the 2 x 2 px test box occur.
test::TriangleSoup TinyTriangles(std::mt19937& rng, int count, float size, float z) {
  std::uniform_real_distribution<float> unit(0.0f, 1.0f), px(-1.0f, static_cast<float>(kW) + 1.0f),
      py(-1.0f, static_cast<float>(kH) + 1.0f);
  test::TriangleSoup soup;
  for (int t = 0; t < count; ++t) {
    const float x = px(rng), y = py(rng), s = t % 7 == 0 ? 2.5f : size;
    const float depth = z < 0.0f ? unit(rng) : z;
    for (int v = 0; v < 3; ++v)
      soup.vertices.push_back(
          {x + s * unit(rng), y + s * unit(rng), depth, {unit(rng), unit(rng), unit(rng), unit(rng)}});
  }
  return soup;
}

TEST(SamplelessCull, TinyTriangleLayersGiveTheReferenceBytesAndFewerSetups) {
  std::mt19937 rng(31);
  const VaryingColorShader shader;
  for (int round = 0; round < 6; ++round) {
    const formats::MsaaSamples msaa = round % 2 == 1 ? formats::MsaaSamples::k4x : formats::MsaaSamples::k1x;
    const formats::ColorFormat format =
        round % 3 == 0 ? formats::ColorFormat::k_2_10_10_10_FLOAT : formats::ColorFormat::k_8_8_8_8;
    const TargetSetup setup = test::SingleTarget(kW, kH, format, msaa, formats::DepthFormat::kD24S8);
    std::vector<test::TriangleSoup> soups;
    std::vector<PipelineState> states;
    PipelineState opaque;
    opaque.depth_stencil.depth_test = true, opaque.depth_stencil.depth_write = true;
    opaque.depth_stencil.depth_func = CompareFunc::kLessEqual;
    for (int layer = 0; layer < 3; ++layer) {  // overlapping opaque layers, nearer each time
      soups.push_back(TinyTriangles(rng, 1500, 0.9f, 0.8f - 0.2f * static_cast<float>(layer)));
      states.push_back(opaque);
    }
    soups.push_back(TinyTriangles(rng, 1500, 0.9f, -1.0f));  // random depths
    states.push_back(opaque);
    PipelineState equal;  // the last opaque layer's triangles again, depth EQUAL, additive
    equal.depth_stencil.depth_test = true, equal.depth_stencil.depth_func = CompareFunc::kEqual;
    equal.blend[0].enable = true, equal.blend[0].src_color = BlendFactor::kOne,
    equal.blend[0].dst_color = BlendFactor::kOne;
    soups.push_back(soups[2]);
    states.push_back(equal);
    PipelineState blended;  // alpha-blended on top, no depth test
    blended.blend[0] = AlphaBlend();
    soups.push_back(TinyTriangles(rng, 1500, 1.2f, 0.1f));
    states.push_back(blended);
    PipelineState stencil;  // counts passing samples in the stencil
    stencil.depth_stencil.stencil_test = true;
    stencil.depth_stencil.front = {CompareFunc::kAlways, StencilOp::kKeep, StencilOp::kKeep,
                                   StencilOp::kIncrSat};
    stencil.depth_stencil.back = stencil.depth_stencil.front;
    stencil.blend[0].write_mask = 0;
    soups.push_back(TinyTriangles(rng, 3000, 0.7f, 0.5f));
    states.push_back(stencil);

    std::vector<PassOutput> outputs;
    for (int path = 0; path < 3; ++path) {
      RendererOptions options;
      options.reference = path == 0;
      options.threads = path == 2 ? 2 : 0;
      Renderer renderer(options);
      ASSERT_TRUE(renderer.BeginPass(setup).has_value());
      ASSERT_TRUE(renderer.ClearColor(0, {0x01234567u, 0u}).has_value());
      ASSERT_TRUE(renderer.ClearDepthStencil(0xFFFFFF00u).has_value());
      for (size_t d = 0; d < soups.size(); ++d)
        ASSERT_TRUE(renderer.Draw(test::MakeDraw(soups[d], kW, kH, &shader, states[d])).has_value());
      outputs.push_back(renderer.EndPass(true));
    }
    for (int path = 1; path < 3; ++path) {
      EXPECT_EQ(outputs[path].colors[0].words, outputs[0].colors[0].words)
          << "round " << round << " path " << path;
      EXPECT_EQ(outputs[path].depth->words, outputs[0].depth->words) << "round " << round << " path " << path;
      EXPECT_EQ(outputs[path].stats.triangles_in, outputs[0].stats.triangles_in);
      // Work skipped: a good part of the tiny triangles cover no sample and are not set up.
      EXPECT_LT(outputs[path].stats.triangles_setup * 10, outputs[0].stats.triangles_setup * 9)
          << "round " << round << ": " << outputs[path].stats.triangles_setup << " of "
          << outputs[0].stats.triangles_setup;
    }
  }
}

}  // namespace
}  // namespace xs::raster
