// HdrSplitShader (hdr_split_shader.h): the wrapped shader's target-0 colour split per lane exactly as
// SplitRadiance does for every scheme (negatives and NaN clamped to 0, alpha passed through), the fp32 layout
// (r, g, -, a) / (b, a, -, a) over two k_32_32_FLOAT targets, the target counts, the forwarding of the inner
// shader's depth/discard properties, and the same split through the Renderer into the scheme's real target
// formats (raw bits) including SrcAlpha blending of the fp32 pair under the host float-blend policy.
#include "shaders_cpp/pixel/hdr_split_shader.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "raster/renderer.h"
#include "xenos_formats/hdr_scheme.h"
#include "xenos_formats/rt_pixel_codec.h"

namespace xs::shaders {
namespace {

using raster::kBlockLanes;
using raster::PixelInputs;
using raster::PixelOutputs;

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kNan = std::numeric_limits<float>::quiet_NaN();

// Sixteen values, from below zero to near the binary32 maximum; channel c of lane i uses kValues[(i + 5c) %
// 16].
constexpr float kValues[kBlockLanes] = {0.0f, 0.5f, 1.0f,   1.5f,  128.0f, 300.0f, -1.0f, -0.0f,
                                        kNan, kInf, 1e-40f, 3e38f, 0.999f, 7.25f,  -kInf, 1.0f / 3.0f};
float ValueOf(int lane, int c) { return kValues[(lane + 5 * c) % kBlockLanes]; }

// Writes ValueOf into target 0 (alpha included), garbage into targets 1..3, a depth and a discard mask, and
// reports whichever properties it is built with.
class LaneShader final : public raster::PixelShader {
 public:
  LaneShader(bool writes_depth = false, bool may_discard = false, bool reads_depth = false)
      : writes_depth_(writes_depth), may_discard_(may_discard), reads_depth_(reads_depth) {}
  void Shade(const PixelInputs&, PixelOutputs& out) const override {
    for (int lane = 0; lane < kBlockLanes; ++lane) {
      for (int c = 0; c < 4; ++c) {
        out.color[0][c][lane] = ValueOf(lane, c);
        for (int t = 1; t < raster::kMaxColorTargets; ++t) out.color[t][c][lane] = -77.0f;
      }
      out.depth[lane] = 0.125f * static_cast<float>(lane % 8);
    }
    out.discard_mask = 0x0F0Fu;
  }
  bool WritesDepth() const override { return writes_depth_; }
  bool MayDiscard() const override { return may_discard_; }
  bool ReadsDepth() const override { return reads_depth_; }

 private:
  bool writes_depth_, may_discard_, reads_depth_;
};

std::vector<formats::HdrScheme> Schemes() {
  const auto all = formats::AllHdrSchemes();
  std::vector<formats::HdrScheme> schemes(all.begin(), all.end());
  formats::HdrScheme gamma{formats::HdrSchemeKind::kDual, {}};
  gamma.dual.rt0_gamma2 = true;
  gamma.dual.rt1_gamma2 = true;
  gamma.dual.multiplier_log2 = 8;
  schemes.push_back(gamma);
  formats::HdrScheme one_gamma{formats::HdrSchemeKind::kDual, {}};
  one_gamma.dual.rt1_gamma2 = true;
  one_gamma.dual.multiplier_log2 = 3;
  one_gamma.dual.rt1_format = formats::ColorFormat::k_2_10_10_10_FLOAT;
  schemes.push_back(one_gamma);
  return schemes;
}

uint32_t Bits(float v) { return std::bit_cast<uint32_t>(v); }

TEST(HdrSplitShader, EveryLaneIsSplitRadianceOfTheInnerColour) {
  const LaneShader inner;
  for (const formats::HdrScheme& scheme : Schemes()) {
    const HdrSplitShader shader(&inner, scheme);
    PixelInputs in{};
    in.live_mask = 0xFFFFu;
    PixelOutputs out{};
    shader.Shade(in, out);
    const bool fp32 = scheme.kind == formats::HdrSchemeKind::kFp32;
    for (int lane = 0; lane < kBlockLanes; ++lane) {
      const float alpha = ValueOf(lane, 3);
      const formats::TargetValues split =
          formats::SplitRadiance(scheme, {ValueOf(lane, 0), ValueOf(lane, 1), ValueOf(lane, 2)}, alpha);
      const std::string what = scheme.Name() + " lane " + std::to_string(lane);
      if (fp32) {
        // Target 0 = (r, g, -, a), target 1 = (b, a, -, a); the third component is not stored by 32_32.
        EXPECT_EQ(Bits(out.color[0][0][lane]), Bits(split[0][0])) << what;
        EXPECT_EQ(Bits(out.color[0][1][lane]), Bits(split[0][1])) << what;
        EXPECT_EQ(Bits(out.color[0][3][lane]), Bits(alpha)) << what;
        EXPECT_EQ(Bits(out.color[1][0][lane]), Bits(split[0][2])) << what;
        EXPECT_EQ(Bits(out.color[1][1][lane]), Bits(alpha)) << what;
        EXPECT_EQ(Bits(out.color[1][3][lane]), Bits(alpha)) << what;
        continue;
      }
      for (int t = 0; t < scheme.TargetCount(); ++t)
        for (int c = 0; c < 4; ++c)
          EXPECT_EQ(Bits(out.color[t][c][lane]), Bits(split[static_cast<size_t>(t)][static_cast<size_t>(c)]))
              << what << " target " << t << " component " << c;
    }
  }
}

TEST(HdrSplitShader, NegativeAndNanColoursReachEveryTargetAsZeroAlphaUntouched) {
  const LaneShader inner;
  for (const formats::HdrScheme& scheme : Schemes()) {
    const HdrSplitShader shader(&inner, scheme);
    PixelInputs in{};
    PixelOutputs out{};
    shader.Shade(in, out);
    const int targets = HdrSchemeTargetCount(scheme);
    for (int lane = 0; lane < kBlockLanes; ++lane) {
      // Every stored colour component is >= +0 (fp32's target 1 holds alpha in its second component).
      for (int t = 0; t < targets; ++t)
        for (int c = 0; c < (scheme.kind == formats::HdrSchemeKind::kFp32 ? 2 - t : 3); ++c) {
          const float v = out.color[t][c][lane];
          EXPECT_TRUE(v >= 0.0f) << scheme.Name() << " lane " << lane << " target " << t << " " << v;
          EXPECT_FALSE(std::signbit(v)) << scheme.Name() << " lane " << lane;
        }
      // A colour component that is negative, -0 or NaN becomes +0 wherever it is stored.
      const float* stored[3] = {
          &out.color[0][0][lane], &out.color[0][1][lane],
          scheme.kind == formats::HdrSchemeKind::kFp32 ? &out.color[1][0][lane] : &out.color[0][2][lane]};
      for (int c = 0; c < 3; ++c)
        if (!(ValueOf(lane, c) > 0.0f)) {
          EXPECT_EQ(Bits(*stored[c]), 0u) << scheme.Name() << " lane " << lane << " component " << c;
        }
      EXPECT_EQ(Bits(out.color[0][3][lane]), Bits(ValueOf(lane, 3))) << scheme.Name();
    }
  }
}

TEST(HdrSplitShader, TargetCountsAndForwardedProperties) {
  for (const formats::HdrScheme& scheme : formats::AllHdrSchemes()) {
    const int expected =
        scheme.kind == formats::HdrSchemeKind::kDual || scheme.kind == formats::HdrSchemeKind::kFp32 ? 2 : 1;
    EXPECT_EQ(HdrSchemeTargetCount(scheme), expected) << scheme.Name();
    const LaneShader plain;
    EXPECT_EQ(HdrSplitShader(&plain, scheme).ColorOutputs(), expected) << scheme.Name();
  }
  const formats::HdrScheme scheme{formats::HdrSchemeKind::k7e3, {}};
  for (int mask = 0; mask < 8; ++mask) {
    const LaneShader inner((mask & 1) != 0, (mask & 2) != 0, (mask & 4) != 0);
    const HdrSplitShader shader(&inner, scheme);
    EXPECT_EQ(shader.WritesDepth(), inner.WritesDepth()) << mask;
    EXPECT_EQ(shader.MayDiscard(), inner.MayDiscard()) << mask;
    EXPECT_EQ(shader.ReadsDepth(), inner.ReadsDepth()) << mask;
    // A per-lane transform of the colour: never claimed uniform.
    EXPECT_EQ(shader.UniformColor(0), nullptr);
    // The inner shader's depth and discard mask pass through.
    PixelInputs in{};
    PixelOutputs out{};
    shader.Shade(in, out);
    EXPECT_EQ(out.discard_mask, 0x0F0Fu);
    for (int lane = 0; lane < kBlockLanes; ++lane)
      EXPECT_EQ(out.depth[lane], 0.125f * static_cast<float>(lane % 8));
  }
}

// The colour targets a frame binds for a scheme (fp32: two k_32_32_FLOAT).
std::vector<formats::ColorFormat> TargetFormats(const formats::HdrScheme& scheme) {
  if (scheme.kind == formats::HdrSchemeKind::kFp32)
    return {formats::ColorFormat::k_32_32_FLOAT, formats::ColorFormat::k_32_32_FLOAT};
  std::vector<formats::ColorFormat> formats;
  for (int t = 0; t < scheme.TargetCount(); ++t) formats.push_back(*scheme.Target(t).format);
  return formats;
}

raster::PassOutput DrawFullScreen(const formats::HdrScheme& scheme, const raster::PixelShader& shader,
                                  const raster::PipelineState& state, formats::PackedPixel clear,
                                  raster::FloatBlendPolicy policy = raster::FloatBlendPolicy::kRefuse) {
  constexpr uint32_t kW = 12, kH = 9;
  raster::RendererOptions options;
  options.float_blend = policy;
  raster::Renderer renderer(options);
  raster::TargetSetup setup;
  setup.width_px = kW;
  setup.height_px = kH;
  for (formats::ColorFormat f : TargetFormats(scheme)) setup.colors.push_back({f, 0});
  EXPECT_TRUE(renderer.BeginPass(setup).has_value());
  for (int t = 0; t < static_cast<int>(setup.colors.size()); ++t)
    EXPECT_TRUE(renderer.ClearColor(t, clear).has_value());
  const std::vector<raster::Vec4> clip = {
      {-1.0f, 1.0f, 0.5f, 1.0f}, {3.0f, 1.0f, 0.5f, 1.0f}, {-1.0f, -3.0f, 0.5f, 1.0f}};
  raster::DrawCall draw;
  draw.vertex_count = 3;
  draw.vertex_stage = [&clip](uint32_t i, raster::VertexOutput& out) { out.position = clip[i]; };
  draw.pixel_shader = &shader;
  draw.state = state;
  const auto result = renderer.Draw(draw);
  EXPECT_TRUE(result.has_value()) << (result ? "" : result.error().message);
  return renderer.EndPass();
}

TEST(HdrSplitShader, ThroughTheRendererTheTargetsHoldTheEncodedSplit) {
  const raster::Vec4 colours[] = {
      {3.5f, 0.25f, -2.0f, 0.75f}, {0.001f, 1.0f, 200.0f, 1.0f}, {1e4f, 0.3f, 0.0f, 0.0f}};
  for (const formats::HdrScheme& scheme : Schemes()) {
    for (const raster::Vec4& colour : colours) {
      const raster::ConstantColorShader inner(colour);
      const HdrSplitShader shader(&inner, scheme);
      const raster::PassOutput frame = DrawFullScreen(scheme, shader, {}, {0xDEADBEEFu, 0xDEADBEEFu});
      const formats::TargetValues split =
          formats::SplitRadiance(scheme, {colour[0], colour[1], colour[2]}, colour[3]);
      const std::vector<formats::ColorFormat> formats = TargetFormats(scheme);
      ASSERT_EQ(frame.colors.size(), formats.size()) << scheme.Name();
      formats::TargetValues decoded{};
      for (size_t t = 0; t < formats.size(); ++t) {
        formats::PackedPixel expected;
        if (scheme.kind == formats::HdrSchemeKind::kFp32) {
          expected = t == 0 ? formats::PackedPixel{Bits(split[0][0]), Bits(split[0][1])}
                            : formats::PackedPixel{Bits(split[0][2]), Bits(colour[3])};
        } else {
          expected = formats::EncodePixel(formats[t], split[t]);
        }
        const raster::SurfaceImage& image = frame.colors[t];
        for (uint32_t p = 0; p < image.width_px * image.height_px; ++p) {
          const formats::PackedPixel got = {image.words[p * image.words_per_sample],
                                            image.words_per_sample == 2 ? image.words[p * 2 + 1] : 0u};
          ASSERT_EQ(got, expected) << scheme.Name() << " target " << t << " pixel " << p;
        }
        decoded[t] = formats::DecodePixel(formats[t], expected);
      }
      // What the frame reconstructs is what the scheme's round trip says it holds.
      if (scheme.kind == formats::HdrSchemeKind::kFp32)
        decoded = {{{decoded[0][0], decoded[0][1], decoded[1][0], 1.0f}}};
      const formats::Float3 got = formats::ReconstructRadiance(scheme, decoded);
      const formats::Float3 expected = formats::RoundTripRadiance(scheme, {colour[0], colour[1], colour[2]});
      for (int c = 0; c < 3; ++c)
        EXPECT_EQ(Bits(got[static_cast<size_t>(c)]), Bits(expected[static_cast<size_t>(c)])) << scheme.Name();
    }
  }
}

// Both fp32 targets carry the pixel's alpha last, so SrcAlpha / InvSrcAlpha blending of the pair equals the
// blend of one RGBA binary32 target: out = src a + dst (1 - a) on r, g, b and on a. The values are dyadic, so
// every product and sum is exact whatever the blender's order of operations.
TEST(HdrSplitShader, Fp32PairBlendsLikeOneRgbaTarget) {
  const formats::HdrScheme fp32{formats::HdrSchemeKind::kFp32, {}};
  const raster::Vec4 src = {3.5f, 0.25f, 2.0f, 0.25f};
  const float dst[4] = {1.0f, 4.0f, 8.0f, 0.5f};
  const raster::ConstantColorShader inner(src);
  const HdrSplitShader shader(&inner, fp32);
  raster::PipelineState state;
  state.blend[0] = raster::AlphaBlend();
  state.blend[1] = raster::AlphaBlend();
  // Clear both targets to (dst.r, dst.g) and then check target 1 against (dst.b, dst.a) by a second frame.
  const auto blended = [&](float lo, float hi) {
    return DrawFullScreen(fp32, shader, state, {Bits(lo), Bits(hi)}, raster::FloatBlendPolicy::kHost);
  };
  const raster::PassOutput rg = blended(dst[0], dst[1]);
  const raster::PassOutput ba = blended(dst[2], dst[3]);
  const float a = src[3];
  float expected[4];
  for (int c = 0; c < 4; ++c) expected[c] = src[static_cast<size_t>(c)] * a + dst[c] * (1.0f - a);
  EXPECT_EQ(expected[0], 1.625f);  // the inputs are exact as intended
  EXPECT_EQ(rg.colors[0].words[0], Bits(expected[0]));
  EXPECT_EQ(rg.colors[0].words[1], Bits(expected[1]));
  EXPECT_EQ(ba.colors[1].words[0], Bits(expected[2]));
  EXPECT_EQ(ba.colors[1].words[1], Bits(expected[3]));
  // Refused by default: Xenos cannot blend fp32 targets.
  raster::Renderer renderer;
  raster::TargetSetup setup;
  setup.width_px = 4;
  setup.height_px = 4;
  setup.colors = {{formats::ColorFormat::k_32_32_FLOAT, 0}, {formats::ColorFormat::k_32_32_FLOAT, 0}};
  ASSERT_TRUE(renderer.BeginPass(setup).has_value());
  raster::DrawCall draw;
  draw.vertex_count = 3;
  draw.vertex_stage = [](uint32_t, raster::VertexOutput& out) { out.position = {0.0f, 0.0f, 0.5f, 1.0f}; };
  draw.pixel_shader = &shader;
  draw.state = state;
  EXPECT_FALSE(renderer.Draw(draw).has_value());
  renderer.EndPass();
}

}  // namespace
}  // namespace xs::shaders
