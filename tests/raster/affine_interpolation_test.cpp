// The fast path's interpolation of affine triangles (raster/block_interpolation.h: the same w at the three
// vertices, one reciprocal per block): triangles whose vertices share a w (1, and values that are not powers
// of two), mixed with perspective triangles (different w) in the same draw, with varyings of every sign and
// magnitude, give the reference path's words at 0 and 2 threads, into 8_8_8_8 and 16_16_16_16_FLOAT targets.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "raster/renderer.h"
#include "tests/raster/raster_test_util.h"

namespace xs::raster {
namespace {

TEST(AffineInterpolation, EqualWTrianglesGiveTheReferenceBytes) {
  constexpr uint32_t kW = 97, kH = 61;
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> ndc(-1.3f, 1.3f), value(-3.0f, 3.0f), wdist(0.3f, 4.0f);
  const VaryingColorShader shader;
  for (const formats::ColorFormat format :
       {formats::ColorFormat::k_8_8_8_8, formats::ColorFormat::k_16_16_16_16_FLOAT}) {
    for (int round = 0; round < 6; ++round) {
      std::vector<Vec4> positions, colors;
      for (int t = 0; t < 60; ++t) {
        const int kind = t % 3;  // 0: w = 1, 1: one shared w, 2: perspective
        const float shared = kind == 0 ? 1.0f : wdist(rng);
        for (int v = 0; v < 3; ++v) {
          const float w = kind == 2 ? wdist(rng) : shared;
          positions.push_back({ndc(rng) * w, ndc(rng) * w, 0.5f * w, w});
          colors.push_back({value(rng), value(rng), value(rng), value(rng)});
        }
      }
      DrawCall draw = test::MakeClipDraw(positions, &shader);
      const std::vector<Vec4>* p = &positions;
      const std::vector<Vec4>* c = &colors;
      draw.vertex_stage = [p, c](uint32_t i, VertexOutput& out) {
        out.position = (*p)[i];
        out.varyings[0] = (*c)[i];
      };
      std::vector<std::vector<uint32_t>> words;
      for (int path = 0; path < 3; ++path) {
        RendererOptions options;
        options.reference = path == 0;
        options.threads = path == 2 ? 2 : 0;
        Renderer renderer(options);
        ASSERT_TRUE(renderer.BeginPass(test::SingleTarget(kW, kH, format)).has_value());
        ASSERT_TRUE(renderer.ClearColor(0, {0x01020304u, 0x05060708u}).has_value());
        ASSERT_TRUE(renderer.Draw(draw).has_value());
        words.push_back(renderer.EndPass(true).colors.at(0).words);
      }
      size_t cleared = 0;
      for (size_t i = 0; i < words[0].size(); ++i) cleared += words[0][i] == 0x01020304u;
      EXPECT_LT(cleared, words[0].size() / 2) << "round " << round;  // the triangles drew
      EXPECT_EQ(words[1], words[0]) << "round " << round << " format " << static_cast<int>(format);
      EXPECT_EQ(words[2], words[0]) << "round " << round << " format " << static_cast<int>(format);
    }
  }
}

}  // namespace
}  // namespace xs::raster
