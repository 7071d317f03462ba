// UniformBlendLut (raster/uniform_blend_lut.h): the per-channel tables of a flat-colour blend equal the
// per-sample rule (OutputMergeSample) on random whole destination words, for every 32bpp format where they
// apply, and a flat blended draw gives the same bytes on the fast path (tables) and the reference path.
#include <cstdint>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "raster/renderer.h"
#include "raster/uniform_blend_lut.h"
#include "tests/raster/raster_test_util.h"
#include "xenos_formats/format_traits.h"

namespace xs::raster {
namespace {

constexpr BlendFactor kFactors[] = {BlendFactor::kZero,
                                    BlendFactor::kOne,
                                    BlendFactor::kSrcColor,
                                    BlendFactor::kInvSrcColor,
                                    BlendFactor::kSrcAlpha,
                                    BlendFactor::kInvSrcAlpha,
                                    BlendFactor::kDestColor,
                                    BlendFactor::kInvDestColor,
                                    BlendFactor::kDestAlpha,
                                    BlendFactor::kInvDestAlpha,
                                    BlendFactor::kConstantColor,
                                    BlendFactor::kInvConstantColor,
                                    BlendFactor::kConstantAlpha,
                                    BlendFactor::kInvConstantAlpha,
                                    BlendFactor::kSrcAlphaSaturate};
constexpr BlendOp kOps[] = {BlendOp::kAdd, BlendOp::kSubtract, BlendOp::kReverseSubtract, BlendOp::kMin,
                            BlendOp::kMax};

BlendState RandomBlend(std::mt19937& rng) {
  BlendState b;
  b.enable = rng() % 8 != 0;
  b.src_color = kFactors[rng() % 15], b.dst_color = kFactors[rng() % 15];
  b.src_alpha = kFactors[rng() % 15], b.dst_alpha = kFactors[rng() % 15];
  b.color_op = kOps[rng() % 5], b.alpha_op = kOps[rng() % 5];
  b.write_mask = static_cast<uint8_t>(rng() % 3 == 0 ? rng() % 16 : 0xF);
  return b;
}

TEST(UniformBlendLut, EqualsThePerSampleRuleOnRandomWords) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> value(-0.5f, 2.0f);
  int tables = 0;
  for (formats::ColorFormat format : formats::kAllColorFormats) {
    if (!formats::Traits(format).Blendable() || formats::Traits(format).Is64bpp()) continue;
    bool small_channels = true;  // the 8_8_8_8 and 2_10_10_10 families
    for (const formats::ChannelLayout& ch : formats::Traits(format).channels)
      small_channels = small_channels && ch.bits > 0 && ch.bits <= 10;
    for (int k = 0; k < 300; ++k) {
      BlendState blend = k < 2 ? (k == 0 ? AlphaBlend() : AdditiveBlend()) : RandomBlend(rng);
      const formats::Float4 src = {value(rng), value(rng), value(rng), value(rng)};
      const formats::Float4 constant = {value(rng), value(rng), value(rng), value(rng)};
      const int bias = k % 4 == 3 ? static_cast<int>(rng() % 9) - 4 : 0;
      formats::XenosUnknowns unknowns;
      unknowns.quantize_source_before_blend = k % 5 == 4;
      const auto lut = MakeUniformBlendLut(format, blend, bias, src, constant, unknowns);
      const bool reads_dst_alpha = [&] {
        for (BlendFactor f : {blend.src_color, blend.dst_color})
          if (f == BlendFactor::kDestAlpha || f == BlendFactor::kInvDestAlpha ||
              f == BlendFactor::kSrcAlphaSaturate)
            return true;
        return false;
      }();
      if (k < 2 && small_channels) {
        ASSERT_NE(lut, nullptr) << formats::ColorFormatName(format);
      }
      if (lut == nullptr) {
        EXPECT_TRUE((reads_dst_alpha && blend.enable) || (blend.write_mask & 0xF) == 0 || !small_channels)
            << formats::ColorFormatName(format);
        continue;
      }
      ++tables;
      for (int i = 0; i < 2000; ++i) {
        const uint32_t dst = static_cast<uint32_t>(rng());
        const formats::PackedPixel expected =
            OutputMergeSample(format, blend, bias, src, {dst, 0u}, constant, unknowns);
        ASSERT_EQ(lut->Apply(dst), expected.lo)
            << formats::ColorFormatName(format) << " state " << k << " dst " << dst;
      }
    }
  }
  EXPECT_GT(tables, 1000);
}

// A flat blended full-screen quad over a per-pixel random background: fast path (tables) = reference path.
TEST(UniformBlendLut, FlatBlendedDrawsMatchTheReferencePath) {
  constexpr uint32_t kW = 40, kH = 24;
  std::mt19937 rng(4);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (formats::ColorFormat format :
       {formats::ColorFormat::k_8_8_8_8, formats::ColorFormat::k_8_8_8_8_GAMMA,
        formats::ColorFormat::k_2_10_10_10, formats::ColorFormat::k_2_10_10_10_FLOAT,
        formats::ColorFormat::k_2_10_10_10_FLOAT_AS_16_16_16_16}) {
    for (int k = 0; k < 12; ++k) {
      const BlendState blend = k == 0 ? AlphaBlend() : k == 1 ? AdditiveBlend() : RandomBlend(rng);
      std::vector<Vec4> background(kW * kH);
      for (Vec4& c : background) c = {unit(rng) * 1.5f, unit(rng), unit(rng), unit(rng)};
      const test::PixelTableShader base(kW, kH, {background});
      const ConstantColorShader flat({unit(rng), unit(rng) * 2.0f, unit(rng), unit(rng)});
      const test::TriangleSoup quad{{{0, 0}, {kW, 0}, {0, kH}, {kW, 0}, {kW, kH}, {0, kH}}};
      const formats::MsaaSamples msaa = k % 3 == 2 ? formats::MsaaSamples::k4x : formats::MsaaSamples::k1x;
      std::vector<uint32_t> words[2];
      for (int path = 0; path < 2; ++path) {
        RendererOptions options;
        options.reference = path == 1;
        Renderer renderer(options);
        ASSERT_TRUE(renderer.BeginPass(test::SingleTarget(kW, kH, format, msaa)).has_value());
        ASSERT_TRUE(renderer.Draw(test::MakeDraw(quad, kW, kH, &base)).has_value());
        PipelineState state;
        state.blend[0] = blend;
        state.blend_constant = {0.25f, 0.5f, 0.75f, 0.125f};
        ASSERT_TRUE(renderer.Draw(test::MakeDraw(quad, kW, kH, &flat, state)).has_value());
        words[path] = renderer.EndPass(true).colors[0].words;
      }
      EXPECT_EQ(words[0], words[1]) << formats::ColorFormatName(format) << " state " << k;
    }
  }
}

}  // namespace
}  // namespace xs::raster
