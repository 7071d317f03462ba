// Helpers shared by the blend tests (blend_test.cpp, float_blend_test.cpp): the table of shader outputs, the
// blend states, a full-screen-quad frame rendered through the whole Renderer, the fast-against-reference
// word comparison and the per-sample check of a frame against the reference. Test-only.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "raster/renderer.h"
#include "tests/raster/blend_reference_test_util.h"
#include "tests/raster/raster_test_util.h"
#include "xenos_formats/rt_pixel_codec.h"

namespace xs::raster::blend_test {

using test::MakeDraw;
using test::PixelTableShader;
using test::ScreenVertex;
using test::TriangleSoup;

inline constexpr uint32_t kW = 16, kH = 16;

// --- Inputs ----------------------------------------------------------------------------------------------

// One shader output per pixel: in-range values, edges, out-of-range (negative, > 1, > 32), ±Inf, NaN, -0,
// denormals. 16_16 formats get no NaN (see ClampRef in blend_reference_test_util.h).
inline std::vector<Vec4> SourceTable(formats::ColorFormat format, uint32_t seed) {
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  const bool fixed16 =
      format == formats::ColorFormat::k_16_16 || format == formats::ColorFormat::k_16_16_16_16;
  const std::vector<float> special = {
      0.0f,   -0.0f,  1.0f,    0.5f,   0.25f, 0.75f, 1.0f / 3.0f, -0.5f,       -1.0f,    1.5f,
      2.0f,   5.0f,   31.875f, 32.0f,  33.0f, 40.0f, 100.0f,      -40.0f,      1e-3f,    1e-6f,
      1e-40f, 0.999f, 1.0001f, -33.0f, inf,   -inf,  nan,         0.00390625f, 16.0625f, 0.2490234375f};
  std::mt19937 rng(seed);
  std::uniform_int_distribution<std::size_t> pick(0, special.size() - 1);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f), wide(-2.0f, 3.0f), big(-40.0f, 40.0f);
  std::vector<Vec4> table(kW * kH);
  for (Vec4& v : table) {
    for (int c = 0; c < 4; ++c) {
      const uint32_t kind = rng() % 8;
      float x = kind < 3 ? unit(rng) : kind < 5 ? special[pick(rng)] : kind < 7 ? wide(rng) : big(rng);
      if (fixed16 && std::isnan(x)) x = 0.375f;
      v[c] = x;
    }
  }
  return table;
}

struct NamedBlend {
  const char* name;
  BlendState state;
};

inline std::vector<NamedBlend> BlendStates() {
  using F = BlendFactor;
  using O = BlendOp;
  const auto make = [](F sc, F dc, O co, F sa, F da, O ao) {
    return BlendState{true, sc, dc, co, sa, da, ao, 0xF};
  };
  return {
      {"opaque (blend off)", BlendState{}},
      {"alpha blend", AlphaBlend()},
      {"additive", AdditiveBlend()},
      {"subtract", make(F::kOne, F::kOne, O::kSubtract, F::kOne, F::kOne, O::kSubtract)},
      {"reverse subtract",
       make(F::kSrcAlpha, F::kOne, O::kReverseSubtract, F::kOne, F::kOne, O::kReverseSubtract)},
      {"min", make(F::kZero, F::kInvSrcColor, O::kMin, F::kZero, F::kZero, O::kMin)},
      {"max", make(F::kSrcColor, F::kZero, O::kMax, F::kOne, F::kOne, O::kMax)},
      {"dest colour multiply", make(F::kDestColor, F::kZero, O::kAdd, F::kDestAlpha, F::kZero, O::kAdd)},
      {"constant colour", make(F::kConstantColor, F::kInvConstantColor, O::kAdd, F::kConstantAlpha,
                               F::kInvConstantAlpha, O::kAdd)},
      {"src alpha saturate",
       make(F::kSrcAlphaSaturate, F::kOne, O::kAdd, F::kSrcAlphaSaturate, F::kOne, O::kAdd)},
      {"separate alpha", make(F::kSrcAlpha, F::kInvSrcAlpha, O::kAdd, F::kZero, F::kOne, O::kAdd)},
      {"separate alpha 2", make(F::kOne, F::kZero, O::kAdd, F::kInvDestAlpha, F::kDestAlpha, O::kSubtract)},
      {"inverse colours",
       make(F::kInvDestColor, F::kInvSrcColor, O::kAdd, F::kInvSrcAlpha, F::kSrcColor, O::kAdd)},
      {"src colour x2", make(F::kDestColor, F::kSrcColor, O::kAdd, F::kDestColor, F::kSrcColor, O::kAdd)},
  };
}

inline constexpr formats::Float4 kConstant = {0.25f, 0.75f, 0.5f, 0.6f};

inline TriangleSoup FullScreenQuad() {
  TriangleSoup soup;
  const float x0 = -1.0f, y0 = -1.0f, x1 = kW + 1.0f, y1 = kH + 1.0f;
  for (const auto& [x, y] : {std::pair{x0, y0}, {x1, y0}, {x0, y1}, {x1, y0}, {x1, y1}, {x0, y1}}) {
    soup.vertices.push_back(ScreenVertex{x, y, 0.5f, {}});
  }
  return soup;
}

struct FrameSpec {
  formats::ColorFormat format;
  formats::MsaaSamples msaa = formats::MsaaSamples::k1x;
  int exp_bias = 0;
  BlendState blend;
  formats::PackedPixel background;
  std::vector<Vec4> source;
};

inline PassOutput RenderFrame(Renderer& renderer, const FrameSpec& spec, std::string* error = nullptr) {
  TargetSetup setup;
  setup.width_px = kW;
  setup.height_px = kH;
  setup.msaa = spec.msaa;
  setup.colors.push_back({spec.format, spec.exp_bias});
  EXPECT_TRUE(renderer.BeginPass(setup).has_value());
  EXPECT_TRUE(renderer.ClearColor(0, spec.background).has_value());
  const PixelTableShader shader(kW, kH, {spec.source});
  PipelineState state;
  state.blend[0] = spec.blend;
  state.blend_constant = {kConstant[0], kConstant[1], kConstant[2], kConstant[3]};
  const TriangleSoup quad = FullScreenQuad();
  const auto drawn = renderer.Draw(MakeDraw(quad, kW, kH, &shader, state));
  if (error != nullptr) *error = drawn ? "" : drawn.error().message;
  EXPECT_TRUE(drawn.has_value() || error != nullptr) << (drawn ? "" : drawn.error().message);
  return renderer.EndPass();
}

inline std::string Hex(formats::PackedPixel p) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%08x:%08x", p.hi, p.lo);
  return buffer;
}

// Fast mode against reference mode, naming the first differing words.
inline void ExpectSameWords(const SurfaceImage& fast, const SurfaceImage& reference,
                            const std::string& what) {
  ASSERT_EQ(fast.words.size(), reference.words.size());
  uint32_t wrong = 0;
  for (std::size_t i = 0; i < fast.words.size(); ++i) {
    if (fast.words[i] != reference.words[i] && wrong++ < 3) {
      ADD_FAILURE() << what << ": fast mode word " << i << " = 0x" << std::hex << fast.words[i]
                    << ", reference mode 0x" << reference.words[i] << std::dec;
    }
  }
  EXPECT_EQ(wrong, 0u) << what;
}

// Compares every sample with the reference; returns the number of mismatching pixels.
inline uint32_t CheckFrame(const PassOutput& frame, const FrameSpec& spec, const char* what,
                           uint32_t* unpredictable) {
  const SurfaceImage& image = frame.colors[0];
  uint32_t wrong = 0;
  for (uint32_t y = 0; y < kH; ++y)
    for (uint32_t x = 0; x < kW; ++x) {
      const Vec4& v = spec.source[y * kW + x];
      const formats::Float4 src = {v[0], v[1], v[2], v[3]};
      if (!Predictable(spec.format, spec.blend, spec.exp_bias, src)) {
        if (unpredictable != nullptr) ++*unpredictable;
        continue;
      }
      const formats::PackedPixel expected =
          ReferenceMerge(spec.format, spec.blend, spec.exp_bias, src, spec.background, kConstant);
      for (uint32_t s = 0; s < image.samples; ++s) {
        const uint32_t i = image.WordIndex(x, y, s);
        const formats::PackedPixel got{image.words[i], image.words_per_sample == 2 ? image.words[i + 1] : 0u};
        if (got != expected) {
          if (wrong++ < 4) {
            ADD_FAILURE() << formats::ColorFormatName(spec.format) << " " << what << " bias " << spec.exp_bias
                          << " background " << Hex(spec.background) << " pixel (" << x << "," << y
                          << ") sample " << s << " src (" << v[0] << ", " << v[1] << ", " << v[2] << ", "
                          << v[3] << "): expected " << Hex(expected) << ", got " << Hex(got);
          }
          break;
        }
      }
    }
  return wrong;
}

}  // namespace xs::raster::blend_test
