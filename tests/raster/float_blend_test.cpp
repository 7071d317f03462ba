// Blending of fp16/fp32 targets through the whole Renderer: Xenos cannot blend them, so the refuse policy
// rejects the draw naming the format, and the host what-if policy blends in binary32 (docs/evidence/xenos.md
// §2 table, §2.3); fast mode against reference mode byte for byte. The fixed-point and 7e3 formats are in
// blend_test.cpp.
#include <gtest/gtest.h>

#include <bit>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "raster/blend_rule.h"
#include "raster/renderer.h"
#include "tests/raster/blend_test_util.h"
#include "tests/raster/raster_test_util.h"
#include "xenos_formats/rt_pixel_codec.h"

namespace xs::raster {
namespace {

using blend_test::BlendStates;
using blend_test::CheckFrame;
using blend_test::ExpectSameWords;
using blend_test::FrameSpec;
using blend_test::FullScreenQuad;
using blend_test::Hex;
using blend_test::kConstant;
using blend_test::kH;
using blend_test::kW;
using blend_test::NamedBlend;
using blend_test::Predictable;
using blend_test::ReferenceMerge;
using blend_test::RenderFrame;
using blend_test::SourceTable;
using test::MakeDraw;
using test::PixelTableShader;
using test::TriangleSoup;

// --- fp16 / fp32 targets ----------------------------------------------------------------------------------

constexpr formats::ColorFormat kFloatFormats[] = {
    formats::ColorFormat::k_16_16_FLOAT, formats::ColorFormat::k_16_16_16_16_FLOAT,
    formats::ColorFormat::k_32_FLOAT, formats::ColorFormat::k_32_32_FLOAT};

std::string Lower(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

// Xenos cannot blend fp16/fp32 targets (docs/evidence/xenos.md §2 table, §2.3): kRefuse rejects the draw and
// says which format; without blending the draw is fine.
TEST(FloatBlend, RefusedUnderTheRefusePolicyWithTheFormatNamed) {
  const char* names[] = {"16_16_FLOAT", "16_16_16_16_FLOAT", "32_FLOAT", "32_32_FLOAT"};
  Renderer renderer;  // FloatBlendPolicy::kRefuse is the default
  EXPECT_EQ(renderer.Options().float_blend, FloatBlendPolicy::kRefuse);
  for (int i = 0; i < 4; ++i) {
    for (const BlendState& blend : {AlphaBlend(), AdditiveBlend()}) {
      FrameSpec spec{
          kFloatFormats[i], formats::MsaaSamples::k1x, 0, blend, {}, SourceTable(kFloatFormats[i], 3)};
      std::string error;
      RenderFrame(renderer, spec, &error);
      EXPECT_FALSE(error.empty()) << names[i];
      EXPECT_NE(Lower(error).find(Lower(names[i])), std::string::npos) << "message: " << error;
    }
    // Opaque writes are accepted and store the codec's encoding.
    FrameSpec spec{
        kFloatFormats[i], formats::MsaaSamples::k1x, 0, BlendState{}, {}, SourceTable(kFloatFormats[i], 4)};
    std::string error;
    const PassOutput frame = RenderFrame(renderer, spec, &error);
    EXPECT_TRUE(error.empty()) << error;
    EXPECT_EQ(CheckFrame(frame, spec, "opaque", nullptr), 0u);
  }
  // A refused second target refuses the draw even when target 0 is fine.
  TargetSetup setup;
  setup.width_px = kW;
  setup.height_px = kH;
  setup.colors = {{formats::ColorFormat::k_8_8_8_8, 0}, {formats::ColorFormat::k_16_16_16_16_FLOAT, 0}};
  EXPECT_TRUE(renderer.BeginPass(setup).has_value());
  const std::vector<Vec4> table(kW * kH, Vec4{0.5f, 0.5f, 0.5f, 0.5f});
  const PixelTableShader shader(kW, kH, {table, table});
  PipelineState state;
  state.blend[1] = AdditiveBlend();
  const TriangleSoup quad = FullScreenQuad();
  const auto drawn = renderer.Draw(MakeDraw(quad, kW, kH, &shader, state));
  ASSERT_FALSE(drawn.has_value());
  EXPECT_NE(Lower(drawn.error().message).find("16_16_16_16_float"), std::string::npos)
      << drawn.error().message;
  renderer.EndPass();
}

// kHost: blended in binary32 with no clamps (a PC GPU's float blend), then the codec's encode. A NaN result
// stored raw in a 32-bit float channel may carry any NaN payload.
TEST(FloatBlend, HostPolicyBlendsInBinary32) {
  RendererOptions fast_options, reference_options;
  fast_options.float_blend = reference_options.float_blend = FloatBlendPolicy::kHost;
  reference_options.reference = true;
  Renderer fast(fast_options), reference(reference_options);
  uint32_t seed = 500;
  for (formats::ColorFormat format : kFloatFormats) {
    const bool f32 =
        format == formats::ColorFormat::k_32_FLOAT || format == formats::ColorFormat::k_32_32_FLOAT;
    for (const NamedBlend& blend : BlendStates()) {
      for (int exp_bias : {0, 2}) {
        const formats::PackedPixel background = formats::EncodePixel(format, {0.3f, -2.5f, 1000.0f, 0.5f});
        FrameSpec spec{format,     formats::MsaaSamples::k1x,  exp_bias, blend.state,
                       background, SourceTable(format, seed++)};
        std::string error;
        const PassOutput a = RenderFrame(fast, spec, &error);
        ASSERT_TRUE(error.empty()) << error;
        const PassOutput b = RenderFrame(reference, spec, &error);
        const SurfaceImage& image = a.colors[0];
        uint32_t wrong = 0;
        for (uint32_t p = 0; p < kW * kH; ++p) {
          const formats::Float4 src = {spec.source[p][0], spec.source[p][1], spec.source[p][2],
                                       spec.source[p][3]};
          if (!Predictable(format, blend.state, exp_bias, src)) continue;
          const formats::PackedPixel expected =
              ReferenceMerge(format, blend.state, exp_bias, src, background, kConstant);
          const uint32_t i = image.WordIndex(p % kW, p / kW, 0);
          const formats::PackedPixel got{image.words[i],
                                         image.words_per_sample == 2 ? image.words[i + 1] : 0u};
          bool ok = got == expected;
          if (!ok && f32) {  // compare the channels as floats, any NaN matching any NaN
            const formats::Float4 e = formats::DecodePixel(format, expected),
                                  g = formats::DecodePixel(format, got);
            ok = true;
            for (int c = 0; c < 4; ++c) {
              ok &= (std::isnan(e[c]) && std::isnan(g[c])) ||
                    std::bit_cast<uint32_t>(e[c]) == std::bit_cast<uint32_t>(g[c]);
            }
          }
          if (!ok && wrong++ < 3) {
            ADD_FAILURE() << formats::ColorFormatName(format) << " " << blend.name << " bias " << exp_bias
                          << " pixel " << p << ": expected " << Hex(expected) << ", got " << Hex(got);
          }
        }
        EXPECT_EQ(wrong, 0u);
        ExpectSameWords(a.colors[0], b.colors[0],
                        std::string(formats::ColorFormatName(format)) + " " + blend.name);
      }
    }
  }
}

}  // namespace
}  // namespace xs::raster
