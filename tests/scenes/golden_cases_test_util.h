// The golden scenes (golden_test.cpp, golden_properties_test.cpp): each case's builder, its independent
// check against the oracle of golden_oracle_test_util.h, the list of all cases and their rendering through
// scenes/unlit_draw.h. Test-only.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "core/image_io.h"
#include "raster/renderer.h"
#include "raster/surface_readout.h"
#include "scenes/scene.h"
#include "scenes/unlit_draw.h"
#include "tests/golden/golden_util.h"
#include "tests/scenes/golden_oracle_test_util.h"
#include "xenos_formats/pwl_gamma.h"
#include "xenos_formats/rt_pixel_codec.h"

namespace xs::scenes::golden_test {

// ---------------------------------------------------------------------------------------------------------
// The scenes.

inline const formats::Float4 kClear = {0.0f, 0.0f, 0.0f, 1.0f};

struct GoldenCase {
  std::string name;
  std::string scene;  // which builder
  std::string description;
  formats::ColorFormat format = formats::ColorFormat::k_8_8_8_8;
  formats::MsaaSamples msaa = formats::MsaaSamples::k1x;
  std::function<void(GoldenScene&)> build;
  // Independent checks of the rendered frame (the oracle and anything scene-specific).
  std::function<void(const GoldenCase&, const GoldenScene&, const raster::SurfaceImage&)> check;
};

// A fan of 12 triangles around a centre vertex at a pixel centre; rim vertices on the 1/16 grid at odd
// positions; colours per vertex.
inline void BuildFan(GoldenScene& g) {
  const int material = g.Material(glm::vec4(1.0f));
  const std::vector<WindowPoint> rim = {{32.5, 4.0625},  {46.3125, 8.5},    {56.75, 18.1875},
                                        {60.4375, 32.5}, {55.9375, 47.25},  {45.5, 57.1875},
                                        {32.5, 60.875},  {18.0625, 56.625}, {8.125, 46.6875},
                                        {4.3125, 32.5},  {8.6875, 17.8125}, {18.5625, 7.9375}};
  const std::vector<glm::vec4> palette = {{1.0f, 0.0f, 0.0f, 1.0f}, {0.0f, 1.0f, 0.0f, 1.0f},
                                          {0.0f, 0.0f, 1.0f, 1.0f}, {1.0f, 1.0f, 0.0f, 1.0f},
                                          {0.0f, 1.0f, 1.0f, 1.0f}, {1.0f, 0.0f, 1.0f, 1.0f}};
  // Counter-clockwise as seen: walk the rim backwards (the list above is clockwise on screen).
  std::vector<WindowPoint> points = {{32.5, 32.5}};
  std::vector<glm::vec4> colors = {glm::vec4(1.0f)};
  for (std::size_t k = 0; k <= rim.size(); ++k) {
    const std::size_t r = (rim.size() - k) % rim.size();
    points.push_back(rim[r]);
    colors.push_back(palette[r % palette.size()]);
  }
  g.Polygon(points, 0.0f, material, colors);
  // The oracle knows the outline only: colours are checked by range below.
  std::vector<WindowPoint> outline(rim.rbegin(), rim.rend());
  g.Expect({outline, 0.0f, {1.0f, 1.0f, 1.0f, 1.0f}, OracleMode::kOpaque});
}

inline void CheckFan(const GoldenCase& c, const GoldenScene& g, const raster::SurfaceImage& image) {
  const std::vector<OracleSample> oracle = OracleFrame(g.oracle(), c.format, c.msaa, kClear);
  const formats::PackedPixel clear_bits = formats::EncodePixel(c.format, kClear);
  uint64_t covered = 0, expected_covered = 0, compared = 0;
  for (uint32_t y = 0; y < kSizePx; ++y) {
    for (uint32_t x = 0; x < kSizePx; ++x) {
      const OracleSample& o = oracle[y * kSizePx + x];
      if (o.ambiguous) continue;
      ++compared;
      const bool inside = o.bits != clear_bits;
      const formats::PackedPixel got = SampleBits(image, x, y, 0);
      expected_covered += inside;
      covered += got != clear_bits;
      if (inside != (got != clear_bits)) ADD_FAILURE() << "coverage differs at " << x << "," << y;
      // A convex combination of the vertex colours (white and the palette, all in {0, 1}) with alpha 1.
      if (inside) {
        EXPECT_EQ(got.lo >> 24, 255u) << x << "," << y;
      }
    }
  }
  EXPECT_EQ(covered, expected_covered);
  EXPECT_GT(compared, 4000u);
  // The centre vertex sits on pixel (32, 32)'s centre: its barycentric weight is exactly 1.
  EXPECT_EQ(SampleBits(image, 32, 32, 0), formats::EncodePixel(c.format, {1.0f, 1.0f, 1.0f, 1.0f}));
  // Next to the centre the colour is still nearly white; near the rim it is nearly the rim vertex's.
  const formats::PackedPixel near_centre = SampleBits(image, 33, 32, 0);
  for (int ch = 0; ch < 3; ++ch) EXPECT_GE((near_centre.lo >> (8 * ch)) & 0xFFu, 240u);
  const formats::PackedPixel near_rim = SampleBits(image, 59, 32, 0);  // next to rim vertex 3 (yellow)
  EXPECT_GE(near_rim.lo & 0xFFu, 240u);
  EXPECT_GE((near_rim.lo >> 8) & 0xFFu, 240u);
  EXPECT_LE((near_rim.lo >> 16) & 0xFFu, 30u);
}

// An opaque grey panel, an opaque occluder in front, an opaque panel behind that the depth test must
// reject, and two overlapping BLEND quads listed nearest first (the draw order must sort them far to near).
inline void BuildBlendQuads(GoldenScene& g) {
  const glm::vec4 grey(0.25f, 0.5f, 0.75f, 1.0f), green(0.0f, 1.0f, 0.0f, 1.0f),
      hidden(1.0f, 0.0f, 1.0f, 1.0f);
  const glm::vec4 red(1.0f, 0.25f, 0.125f, 0.5f), blue(0.125f, 0.375f, 1.0f, 0.25f);
  g.Rect(8.25, 8.25, 56.25, 56.25, 0.0f, g.Material(grey));
  g.Rect(20.25, 4.25, 24.25, 60.25, 3.0f, g.Material(green));
  g.Rect(4.25, 44.25, 30.25, 50.25, -1.0f, g.Material(hidden));  // behind the grey panel where they overlap
  g.Rect(28.25, 28.25, 52.25, 52.25, 2.0f, g.Material(blue, AlphaMode::kBlend));
  g.Rect(16.25, 16.25, 40.25, 40.25, 1.0f, g.Material(red, AlphaMode::kBlend));
  // One BLEND mesh of two overlapping layers, the nearer one first: both blend where they overlap, because
  // BLEND draws do not write depth.
  const glm::vec4 layer(0.75f, 0.25f, 1.0f, 0.5f);
  MeshInstance& layers = g.Rect(44.25, 4.25, 54.25, 14.25, 2.5f, g.Material(layer, AlphaMode::kBlend));
  g.AppendRect(layers, 48.25, 8.25, 60.25, 18.25, 0.5f);
  const auto rgba = [](glm::vec4 v) { return formats::Float4{v.r, v.g, v.b, v.a}; };
  g.Expect({GoldenScene::RectOutline(8.25, 8.25, 56.25, 56.25), 0.0f, rgba(grey), OracleMode::kOpaque});
  g.Expect({GoldenScene::RectOutline(20.25, 4.25, 24.25, 60.25), 3.0f, rgba(green), OracleMode::kOpaque});
  g.Expect({GoldenScene::RectOutline(4.25, 44.25, 30.25, 50.25), -1.0f, rgba(hidden), OracleMode::kOpaque});
  g.Expect({GoldenScene::RectOutline(16.25, 16.25, 40.25, 40.25), 1.0f, rgba(red), OracleMode::kBlend});
  g.Expect({GoldenScene::RectOutline(44.25, 4.25, 54.25, 14.25), 2.5f, rgba(layer), OracleMode::kBlend});
  g.Expect({GoldenScene::RectOutline(48.25, 8.25, 60.25, 18.25), 0.5f, rgba(layer), OracleMode::kBlend});
  g.Expect({GoldenScene::RectOutline(28.25, 28.25, 52.25, 52.25), 2.0f, rgba(blue), OracleMode::kBlend});
}

inline void CheckWholeFrame(const GoldenCase& c, const GoldenScene& g, const raster::SurfaceImage& image) {
  const uint64_t compared = ExpectMatchesOracle(image, OracleFrame(g.oracle(), c.format, c.msaa, kClear));
  EXPECT_EQ(compared,
            uint64_t{kSizePx} * kSizePx * formats::SampleCount(c.msaa));  // edges are off the sample grid
}

// 4x MSAA: a white triangle with three slanted edges on the 1/16 grid, and a 50 % blended quad across one
// of them.
inline void BuildMsaaEdge(GoldenScene& g) {
  const std::vector<WindowPoint> triangle = {{20.8125, 3.4375}, {4.3125, 60.0625}, {60.5625, 50.1875}};
  g.Polygon(triangle, 0.0f, g.Material(glm::vec4(1.0f)), {glm::vec4(1.0f), glm::vec4(1.0f), glm::vec4(1.0f)});
  const glm::vec4 orange(1.0f, 0.5f, 0.0f, 0.5f);
  g.Rect(30.0625, 20.1875, 50.3125, 36.4375, 1.0f, g.Material(orange, AlphaMode::kBlend));
  g.Expect({triangle, 0.0f, {1.0f, 1.0f, 1.0f, 1.0f}, OracleMode::kOpaque});
  g.Expect({GoldenScene::RectOutline(30.0625, 20.1875, 50.3125, 36.4375),
            1.0f,
            {1.0f, 0.5f, 0.0f, 0.5f},
            OracleMode::kBlend});
}

inline void CheckMsaaEdge(const GoldenCase& c, const GoldenScene& g, const raster::SurfaceImage& image) {
  ASSERT_EQ(image.samples, 4u);
  const std::vector<OracleSample> oracle = OracleFrame(g.oracle(), c.format, c.msaa, kClear);
  const uint64_t compared = ExpectMatchesOracle(image, oracle);
  EXPECT_GT(compared, uint64_t{kSizePx} * kSizePx * 4 - 64);
  // Edge pixels exist with every partial coverage count (1, 2, 3 of 4 samples white).
  const formats::PackedPixel white = formats::EncodePixel(c.format, {1.0f, 1.0f, 1.0f, 1.0f});
  std::set<int> partial_counts;
  for (uint32_t y = 0; y < kSizePx; ++y) {
    for (uint32_t x = 0; x < kSizePx; ++x) {
      int count = 0;
      for (uint32_t s = 0; s < 4; ++s) count += SampleBits(image, x, y, s) == white;
      if (count > 0 && count < 4) partial_counts.insert(count);
    }
  }
  EXPECT_EQ(partial_counts, (std::set<int>{1, 2, 3}));
}

// Textures: an 8 x 8 image magnified to 4 x 4 px per texel with NEAREST filtering (each pixel shows one
// texel, PWL-gamma decoded, times the factor), and a 16 x 16 checkerboard minified to 4 x 4 px with
// trilinear filtering (LOD ~2: levels 1 and up of the box-filtered chain are uniform).
inline std::vector<uint8_t> GradientTexels() {
  std::vector<uint8_t> rgba;
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x)
      rgba.insert(rgba.end(), {static_cast<uint8_t>(32 * x + 7), static_cast<uint8_t>(32 * y + 3),
                               static_cast<uint8_t>(((x ^ y) & 7) * 36), 255});
  return rgba;
}
inline constexpr std::array<uint8_t, 4> kCheckerA = {200, 40, 10, 255}, kCheckerB = {20, 220, 130, 255};

inline void BuildTextured(GoldenScene& g) {
  const int nearest = g.Sampler(GltfFilter::kNearest, GltfFilter::kNearest);
  const int trilinear = g.Sampler(GltfFilter::kLinear, GltfFilter::kLinearMipmapLinear);
  const int gradient = g.Image(8, 8, GradientTexels());
  std::vector<uint8_t> checker;
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) {
      const auto& t = ((x + y) & 1) != 0 ? kCheckerB : kCheckerA;
      checker.insert(checker.end(), t.begin(), t.end());
    }
  const int board = g.Image(16, 16, checker);
  const int magnified = g.Material(glm::vec4(1.0f, 1.0f, 0.5f, 1.0f));
  g.MaterialAt(magnified).base_color_texture.image = gradient;
  g.MaterialAt(magnified).base_color_texture.sampler = nearest;
  const int minified = g.Material(glm::vec4(1.0f));
  g.MaterialAt(minified).base_color_texture.image = board;
  g.MaterialAt(minified).base_color_texture.sampler = trilinear;
  g.Rect(16.0, 16.0, 48.0, 48.0, 0.0f, magnified);
  g.Rect(52.0, 8.0, 56.0, 12.0, 0.0f, minified);
}

inline void CheckTextured(const GoldenCase& c, const GoldenScene&, const raster::SurfaceImage& image) {
  const std::vector<uint8_t> texels = GradientTexels();
  const formats::PackedPixel clear_bits = formats::EncodePixel(c.format, kClear);
  formats::Float4 board{};
  for (int ch = 0; ch < 4; ++ch) {
    const int code = (2 * kCheckerA[ch] + 2 * kCheckerB[ch] + 2) >> 2;  // level 1 of the box-filtered chain
    board[ch] = ch < 3 ? formats::DecodePwlGammaToLinearF32(static_cast<uint32_t>(code))
                       : static_cast<float>(code) / 255.0f;
  }
  board[3] = 1.0f;  // OPAQUE
  uint64_t wrong = 0;
  for (uint32_t y = 0; y < kSizePx; ++y) {
    for (uint32_t x = 0; x < kSizePx; ++x) {
      formats::PackedPixel expected = clear_bits;
      if (x >= 16 && x < 48 && y >= 16 && y < 48) {
        const std::size_t t = ((y - 16) / 4 * 8 + (x - 16) / 4) * 4;
        expected =
            formats::EncodePixel(c.format, {formats::DecodePwlGammaToLinearF32(texels[t]),
                                            formats::DecodePwlGammaToLinearF32(texels[t + 1]),
                                            0.5f * formats::DecodePwlGammaToLinearF32(texels[t + 2]), 1.0f});
      } else if (x >= 52 && x < 56 && y >= 8 && y < 12) {
        expected = formats::EncodePixel(c.format, board);
      }
      const formats::PackedPixel got = SampleBits(image, x, y, 0);
      if (got != expected && wrong++ < 8)
        ADD_FAILURE() << "pixel " << x << "," << y << ": got " << Hex64(got.lo) << ", expected "
                      << Hex64(expected.lo);
    }
  }
  EXPECT_EQ(wrong, 0u);
}

// Culling and alpha test: a single-sided back face (culled), the same shape double-sided (drawn), a
// single-sided front face (drawn), and a MASK quad whose vertex alpha ramps 0 -> 1 left to right (cutoff
// 0.5: the right half passes).
inline void BuildCullMask(GoldenScene& g) {
  const glm::vec4 white(1.0f);
  // Clockwise as seen = a glTF back face.
  const std::vector<WindowPoint> back_left = {{4.0625, 4.1875}, {28.3125, 8.0625}, {10.5625, 36.4375}};
  const std::vector<WindowPoint> back_right = {{36.0625, 4.1875}, {60.3125, 8.0625}, {42.5625, 36.4375}};
  const std::vector<WindowPoint> front = {{22.0625, 10.3125}, {28.1875, 38.4375}, {40.4375, 20.0625}};
  g.Polygon(back_left, 0.0f, g.Material({0.0f, 1.0f, 0.0f, 1.0f}), {white, white, white});
  g.Polygon(back_right, 0.0f, g.Material({0.0f, 0.0f, 1.0f, 1.0f}, AlphaMode::kOpaque, true),
            {white, white, white});
  g.Polygon(front, 1.0f, g.Material({1.0f, 0.0f, 0.0f, 1.0f}), {white, white, white});
  const int mask = g.Material(glm::vec4(1.0f), AlphaMode::kMask);
  g.MaterialAt(mask).alpha_cutoff = 0.5f;
  g.Rect(8.0, 44.0, 56.0, 56.0, 0.0f, mask, {1.0f, 1.0f, 0.0f, 0.0f}, {1.0f, 1.0f, 0.0f, 1.0f});
  // The oracle: the culled triangle draws nothing; the mask quad is checked on its own.
  g.Expect({back_right, 0.0f, {0.0f, 0.0f, 1.0f, 1.0f}, OracleMode::kOpaque});
  g.Expect({front, 1.0f, {1.0f, 0.0f, 0.0f, 1.0f}, OracleMode::kOpaque});
}

inline void CheckCullMask(const GoldenCase& c, const GoldenScene& g, const raster::SurfaceImage& image) {
  const auto in_mask = [](uint32_t x, uint32_t y) { return x >= 8 && x < 56 && y >= 44 && y < 56; };
  const uint64_t compared =
      ExpectMatchesOracle(image, OracleFrame(g.oracle(), c.format, c.msaa, kClear), in_mask);
  EXPECT_GT(compared, 3000u);
  const formats::PackedPixel clear_bits = formats::EncodePixel(c.format, kClear);
  for (uint32_t y = 44; y < 56; ++y) {
    for (uint32_t x = 8; x < 56; ++x) {
      const double alpha = (x + 0.5 - 8.0) / 48.0;  // linear in x across the quad
      const formats::PackedPixel got = SampleBits(image, x, y, 0);
      if (alpha < 0.49) {
        EXPECT_EQ(got, clear_bits) << x << "," << y;
      } else if (alpha > 0.51) {
        EXPECT_EQ(got.lo & 0xFFFFFFu, 0x00FFFFu) << x << "," << y;  // R = G = 255, B = 0
        const uint32_t a = got.lo >> 24;
        EXPECT_NEAR(static_cast<double>(a), alpha * 255.0, 1.0) << x << "," << y;
      }
    }
  }
}

inline std::vector<GoldenCase> AllCases() {
  std::vector<GoldenCase> cases;
  cases.push_back({"fan_vertex_colors", "fan", "12-triangle fan, vertex colours, 1x",
                   formats::ColorFormat::k_8_8_8_8, formats::MsaaSamples::k1x, BuildFan, CheckFan});
  for (const auto& [suffix, format] : {std::pair{"8888", formats::ColorFormat::k_8_8_8_8},
                                       std::pair{"7e3", formats::ColorFormat::k_2_10_10_10_FLOAT},
                                       std::pair{"gamma", formats::ColorFormat::k_8_8_8_8_GAMMA}}) {
    cases.push_back({std::string("blend_quads_") + suffix, "blend_quads",
                     "opaque panels with depth test, two overlapping BLEND quads sorted far to near", format,
                     formats::MsaaSamples::k1x, BuildBlendQuads, CheckWholeFrame});
  }
  cases.push_back({"msaa4_edge", "msaa_edge", "slanted triangle edges and a blended quad at 4x MSAA",
                   formats::ColorFormat::k_8_8_8_8, formats::MsaaSamples::k4x, BuildMsaaEdge, CheckMsaaEdge});
  cases.push_back({"textured_quads", "textured", "NEAREST-magnified and trilinear-minified textures",
                   formats::ColorFormat::k_8_8_8_8, formats::MsaaSamples::k1x, BuildTextured, CheckTextured});
  cases.push_back({"cull_and_mask", "cull_mask", "single/double-sided culling and a MASK alpha test",
                   formats::ColorFormat::k_8_8_8_8, formats::MsaaSamples::k1x, BuildCullMask, CheckCullMask});
  return cases;
}

inline raster::PassOutput Render(const GoldenCase& c, GoldenScene& g, raster::RendererOptions options = {}) {
  Scene& scene = g.scene();
  scene.bounds = ComputeBounds(scene.meshes);
  core::Expected<UnlitDraws> draws = BuildUnlitDraws(scene, scene.camera, 1.0f);
  EXPECT_TRUE(draws.has_value()) << (draws ? "" : draws.error().message);
  if (!draws) return {};
  raster::Renderer renderer(options);
  core::Expected<raster::PassOutput> frame =
      RenderUnlit(renderer, UnlitTargets(kSizePx, kSizePx, c.format, c.msaa), scene, *draws, kClear);
  EXPECT_TRUE(frame.has_value()) << (frame ? "" : frame.error().message);
  if (!frame) return {};
  return std::move(frame).value();
}

}  // namespace xs::scenes::golden_test
