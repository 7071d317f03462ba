// Blending through the whole Renderer against a reference written here from the codecs: decode the cleared
// destination with DecodePixel, blend in binary32 with the clamping rules of docs/evidence/xenos.md §1.4 / §2
// / §9.3 restated below, encode with EncodePixel, merge the write mask with this file's own channel layouts
// (docs/evidence/xenos.md §1.1 and the §2 table). Every pixel of a full-screen quad, every blendable format,
// many blend states, out-of-range and non-finite shader outputs, color_exp_bias, write masks, MSAA; fast mode
// against reference mode byte for byte. The fp16/fp32 refusal and the host what-if are in
// float_blend_test.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "raster/blend_rule.h"
#include "raster/renderer.h"
#include "tests/raster/blend_test_util.h"
#include "xenos_formats/rt_pixel_codec.h"

namespace xs::raster {
namespace {

using blend_test::BlendStates;
using blend_test::ChannelBits;
using blend_test::CheckFrame;
using blend_test::ExpectSameWords;
using blend_test::FormatRule;
using blend_test::FrameSpec;
using blend_test::kH;
using blend_test::kW;
using blend_test::NamedBlend;
using blend_test::RenderFrame;
using blend_test::RuleFor;
using blend_test::SourceTable;

constexpr formats::ColorFormat kBlendableFormats[] = {
    formats::ColorFormat::k_8_8_8_8,
    formats::ColorFormat::k_8_8_8_8_GAMMA,
    formats::ColorFormat::k_2_10_10_10,
    formats::ColorFormat::k_2_10_10_10_AS_10_10_10_10,
    formats::ColorFormat::k_2_10_10_10_FLOAT,
    formats::ColorFormat::k_2_10_10_10_FLOAT_AS_16_16_16_16,
    formats::ColorFormat::k_16_16,
    formats::ColorFormat::k_16_16_16_16,
};

// Cleared backgrounds: raw bits made with EncodePixel (ClearColor stores them as they are).
std::vector<formats::PackedPixel> Backgrounds(formats::ColorFormat format) {
  std::vector<formats::Float4> values = {{0.3f, 0.6f, 0.9f, 0.5f},
                                         {0.0f, 0.0f, 0.0f, 0.0f},
                                         {1.0f, 1.0f, 1.0f, 1.0f},
                                         {0.05f, 0.7f, 0.2f, 0.34f}};
  if (format == formats::ColorFormat::k_2_10_10_10_FLOAT ||
      format == formats::ColorFormat::k_2_10_10_10_FLOAT_AS_16_16_16_16) {
    values.push_back({20.0f, 31.875f, 0.01f, 0.7f});
  }
  if (format == formats::ColorFormat::k_16_16 || format == formats::ColorFormat::k_16_16_16_16) {
    values.push_back({-20.0f, 31.0f, -0.5f, 0.25f});
    values.push_back({32.0f, -32.0f, 2.5f, -3.0f});
  }
  std::vector<formats::PackedPixel> out;
  for (const formats::Float4& v : values) out.push_back(formats::EncodePixel(format, v));
  return out;
}
// The blend rule is constexpr: a few cases checked at compile time against hand arithmetic (every value
// below is exact in binary32). Unorm clamps sources and result to [0, 1]; 7e3 RGB clamps the result only, to
// [0, 31.875], its 2-bit alpha as unorm; Xenos fp16 does not clamp.
constexpr BlendState kCopy{true,
                           BlendFactor::kOne,
                           BlendFactor::kZero,
                           BlendOp::kAdd,
                           BlendFactor::kOne,
                           BlendFactor::kZero,
                           BlendOp::kAdd,
                           0xF};
constexpr formats::Float4 kZero4 = {0.0f, 0.0f, 0.0f, 0.0f};
static_assert(BlendPixel(formats::ColorFormat::k_8_8_8_8, AlphaBlend(), {1.0f, 0.0f, 0.0f, 0.25f},
                         {0.0f, 0.0f, 1.0f, 1.0f}, kZero4) == formats::Float4{0.25f, 0.0f, 0.75f, 0.8125f});
static_assert(BlendPixel(formats::ColorFormat::k_8_8_8_8, kCopy, {2.0f, -1.0f, 0.5f, 3.0f}, kZero4, kZero4) ==
              formats::Float4{1.0f, 0.0f, 0.5f, 1.0f});
static_assert(BlendPixel(formats::ColorFormat::k_2_10_10_10_FLOAT, kCopy, {40.0f, -1.0f, 2.0f, 2.0f}, kZero4,
                         kZero4) == formats::Float4{31.875f, 0.0f, 2.0f, 1.0f});
static_assert(BlendPixel(formats::ColorFormat::k_16_16_16_16_FLOAT, kCopy, {40.0f, -1.0f, 2.0f, 2.0f}, kZero4,
                         kZero4) == formats::Float4{40.0f, -1.0f, 2.0f, 2.0f});
static_assert(BlendEquation(BlendOp::kReverseSubtract, 0.5f, 0.5f, 1.0f, 1.0f) == 0.75f);
static_assert(BlendFactorValue(BlendFactor::kSrcAlphaSaturate, 0, {0, 0, 0, 0.75f}, {0, 0, 0, 0.5f},
                               kZero4) == 0.5f);

TEST(Blend, EveryBlendableFormatAndStateMatchesTheCodecReference) {
  RendererOptions fast_options, reference_options;
  reference_options.reference = true;
  Renderer fast(fast_options), reference(reference_options);
  uint32_t frames = 0, unpredictable = 0;
  for (formats::ColorFormat format : kBlendableFormats) {
    uint32_t seed = 1;
    for (const NamedBlend& blend : BlendStates()) {
      for (int exp_bias : {0, -2, 3}) {
        for (formats::PackedPixel background : Backgrounds(format)) {
          FrameSpec spec{format,     formats::MsaaSamples::k1x,  exp_bias, blend.state,
                         background, SourceTable(format, seed++)};
          const PassOutput a = RenderFrame(fast, spec);
          const PassOutput b = RenderFrame(reference, spec);
          EXPECT_EQ(CheckFrame(a, spec, blend.name, &unpredictable), 0u);
          ExpectSameWords(a.colors[0], b.colors[0],
                          std::string(formats::ColorFormatName(format)) + " " + blend.name + " bias " +
                              std::to_string(exp_bias));
          ++frames;
        }
      }
    }
  }
  EXPECT_GT(frames, 1000u);
  EXPECT_LT(unpredictable, frames * kW * kH / 50);
}

// color_exp_bias over its whole range on a few states: 2^bias scales all four outputs before blending.
TEST(Blend, ExponentBiasScalesAllFourOutputsBeforeBlending) {
  Renderer renderer;
  for (formats::ColorFormat format : kBlendableFormats) {
    for (int exp_bias : {-32, -8, -1, 1, 5, 31}) {
      for (const BlendState& blend : {BlendState{}, AlphaBlend(), AdditiveBlend()}) {
        FrameSpec spec{
            format, formats::MsaaSamples::k1x, exp_bias,
            blend,  Backgrounds(format)[0],    SourceTable(format, static_cast<uint32_t>(100 + exp_bias))};
        EXPECT_EQ(CheckFrame(RenderFrame(renderer, spec), spec, "exp bias", nullptr), 0u);
      }
    }
  }
  // A direct instance: 8_8_8_8, bias -1, opaque: 1.0 -> 0.5 -> code 128 (trunc(0.5 * 255 + 0.5)); alpha too.
  FrameSpec spec{formats::ColorFormat::k_8_8_8_8,
                 formats::MsaaSamples::k1x,
                 -1,
                 BlendState{},
                 {},
                 std::vector<Vec4>(kW * kH, Vec4{1.0f, 1.0f, 1.0f, 1.0f})};
  const PassOutput frame = RenderFrame(renderer, spec);
  EXPECT_EQ(frame.colors[0].words[0], 0x80808080u);
}

TEST(Blend, WriteMaskKeepsTheExactOldBitsOfMaskedChannels) {
  RendererOptions reference_options;
  reference_options.reference = true;
  Renderer fast, reference(reference_options);
  for (formats::ColorFormat format : kBlendableFormats) {
    const FormatRule rule = RuleFor(format);
    for (int mask_int : {0x0, 0x1, 0x2, 0x4, 0x8, 0x5, 0xA, 0x7, 0xE, 0xB}) {
      const auto mask = static_cast<uint8_t>(mask_int);
      for (BlendState blend : {BlendState{}, AlphaBlend(), AdditiveBlend()}) {
        blend.write_mask = mask;
        FrameSpec spec{format, formats::MsaaSamples::k1x, 0,
                       blend,  Backgrounds(format)[3],    SourceTable(format, 7u + mask)};
        const PassOutput a = RenderFrame(fast, spec);
        const PassOutput b = RenderFrame(reference, spec);
        EXPECT_EQ(CheckFrame(a, spec, "write mask", nullptr), 0u) << "mask " << int{mask};
        EXPECT_EQ(a.colors[0].words, b.colors[0].words)
            << formats::ColorFormatName(format) << " mask " << int{mask};
        // Directly: the masked channels' bits equal the background's in every pixel.
        uint32_t keep[2] = {0, 0};
        for (int c = 0; c < 4; ++c) {
          const ChannelBits& ch = rule.channel[c];
          if (ch.bits == 0 || ((mask >> c) & 1) != 0) continue;
          keep[ch.word] |= ((ch.bits == 32 ? 0xFFFFFFFFu : ((1u << ch.bits) - 1u)) << ch.shift);
        }
        const SurfaceImage& image = a.colors[0];
        for (uint32_t i = 0; i < image.words.size(); i += image.words_per_sample) {
          EXPECT_EQ(image.words[i] & keep[0], spec.background.lo & keep[0]);
          if (image.words_per_sample == 2) {
            EXPECT_EQ(image.words[i + 1] & keep[1], spec.background.hi & keep[1]);
          }
        }
      }
    }
  }
}

TEST(Blend, MultisampledTargetsBlendEverySample) {
  RendererOptions reference_options;
  reference_options.reference = true;
  Renderer fast, reference(reference_options);
  for (formats::ColorFormat format :
       {formats::ColorFormat::k_8_8_8_8_GAMMA, formats::ColorFormat::k_2_10_10_10_FLOAT,
        formats::ColorFormat::k_16_16_16_16}) {
    for (formats::MsaaSamples msaa : {formats::MsaaSamples::k2x, formats::MsaaSamples::k4x}) {
      FrameSpec spec{format, msaa, 1, AlphaBlend(), Backgrounds(format)[0], SourceTable(format, 55)};
      const PassOutput a = RenderFrame(fast, spec);
      EXPECT_EQ(CheckFrame(a, spec, "msaa alpha blend", nullptr), 0u);
      EXPECT_EQ(a.colors[0].words, RenderFrame(reference, spec).colors[0].words);
    }
  }
}

// A few hand-computed instances of the rules above.
TEST(Blend, KnownValues) {
  Renderer renderer;
  const auto one_pixel = [&](formats::ColorFormat format, const BlendState& blend, formats::Float4 src,
                             formats::Float4 dst) {
    FrameSpec spec{format,
                   formats::MsaaSamples::k1x,
                   0,
                   blend,
                   formats::EncodePixel(format, dst),
                   std::vector<Vec4>(kW * kH, Vec4{src[0], src[1], src[2], src[3]})};
    const SurfaceImage image = RenderFrame(renderer, spec).colors[0];
    return formats::DecodePixel(format, {image.words[0], image.words_per_sample == 2 ? image.words[1] : 0u});
  };
  // Additive: 8888 saturates at 1; 7e3 RGB clamps only at 31.875, its 2-bit alpha at 1 (0.8 + 2/3 -> 3/3).
  EXPECT_EQ(one_pixel(formats::ColorFormat::k_8_8_8_8, AdditiveBlend(), {0.8f, 0.8f, 0.8f, 0.8f},
                      {0.6f, 0.6f, 0.6f, 0.6f}),
            (formats::Float4{1.0f, 1.0f, 1.0f, 1.0f}));
  EXPECT_EQ(one_pixel(formats::ColorFormat::k_2_10_10_10_FLOAT, AdditiveBlend(), {0.75f, 20.0f, 3.0f, 0.8f},
                      {0.75f, 20.0f, 0.5f, 0.6f}),
            (formats::Float4{1.5f, 31.875f, 3.5f, 1.0f}));
  // Alpha blend of a source of 5 over black with alpha 0.5: 8888 clamps the source to 1 -> 0.5 (code 128);
  // 7e3 RGB does not clamp sources -> 2.5 exactly.
  EXPECT_EQ(one_pixel(formats::ColorFormat::k_8_8_8_8, AlphaBlend(), {5.0f, 5.0f, 5.0f, 0.5f},
                      {0.0f, 0.0f, 0.0f, 0.0f})[0],
            128.0f / 255.0f);
  EXPECT_EQ(one_pixel(formats::ColorFormat::k_2_10_10_10_FLOAT, AlphaBlend(), {5.0f, 5.0f, 5.0f, 0.5f},
                      {0.0f, 0.0f, 0.0f, 0.0f})[0],
            2.5f);
  // 16_16 subtract goes negative and clamps at -32 (code 0x8001): (1 - 31, -20 - 20).
  const BlendState subtract{true,
                            BlendFactor::kOne,
                            BlendFactor::kOne,
                            BlendOp::kSubtract,
                            BlendFactor::kOne,
                            BlendFactor::kOne,
                            BlendOp::kSubtract,
                            0xF};
  const formats::Float4 got = one_pixel(formats::ColorFormat::k_16_16, subtract, {1.0f, -20.0f, 0.0f, 1.0f},
                                        {31.0f, 20.0f, 0.0f, 1.0f});
  EXPECT_NEAR(got[0], -30.0f, 0.001f);
  EXPECT_EQ(got[1], -32.0f);
}

}  // namespace
}  // namespace xs::raster
