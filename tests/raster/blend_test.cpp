// Blending through the whole Renderer against a reference written here from the codecs: decode the cleared
// destination with DecodePixel, blend in binary32 with the clamping rules of docs/evidence/xenos.md §1.4 / §2
// / §9.3 restated below, encode with EncodePixel, merge the write mask with this file's own channel layouts
// (docs/evidence/xenos.md §1.1 and the §2 table). Every pixel of a full-screen quad, every blendable format,
// many blend states, out-of-range and non-finite shader outputs, color_exp_bias, write masks, MSAA; the
// fp16/fp32 refusal and the host what-if; fast mode against reference mode byte for byte.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "raster/blend_rule.h"
#include "raster/renderer.h"
#include "tests/raster/raster_test_util.h"
#include "xenos_formats/rt_pixel_codec.h"

namespace xs::raster {
namespace {

using test::MakeDraw;
using test::PixelTableShader;
using test::ScreenVertex;
using test::TriangleSoup;

constexpr uint32_t kW = 16, kH = 16;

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

// --- The reference rules (docs/evidence/xenos.md)
// -------------------------------------------------------------

// How the blender treats one channel of a format.
struct ChannelRule {
  bool fixed_point = false;  // sources, factors and result clamped to [lo, hi]
  float lo = 0.0f, hi = 0.0f;
  bool clamp_result_only = false;  // 7e3 RGB: only the result is clamped, to [lo, hi]
};

// Where a channel's bits are (for the write mask): dword, lowest bit, width; width 0 = no such channel.
struct ChannelBits {
  int word = 0, shift = 0, bits = 0;
};

struct FormatRule {
  ChannelRule rgb, alpha;
  ChannelBits channel[4];
};

// §2 table / §9.3: 8-bit and 10-bit unorm (and PWL gamma, blended in linear) clamp everything to [0, 1];
// 16_16 fixed point to [-32, 32]; 7e3 RGB clamps only the result to [0, 31.875] and its 2-bit alpha is
// fixed point (§1.4, Xenia AddPSIColorFormatFlags); fp16/fp32 (host what-if only) clamp nothing.
// 16_16 has no alpha channel: the shader's alpha (read by alpha factors) is clamped like its colour.
FormatRule RuleFor(formats::ColorFormat format) {
  const ChannelRule unit{true, 0.0f, 1.0f, false};
  const ChannelRule fixed16{true, -32.0f, 32.0f, false};
  const ChannelRule float7e3{false, 0.0f, 31.875f, true};
  const ChannelRule none{};
  switch (format) {
    case formats::ColorFormat::k_8_8_8_8:
    case formats::ColorFormat::k_8_8_8_8_GAMMA:
      return {unit, unit, {{0, 0, 8}, {0, 8, 8}, {0, 16, 8}, {0, 24, 8}}};
    case formats::ColorFormat::k_2_10_10_10:
    case formats::ColorFormat::k_2_10_10_10_AS_10_10_10_10:
      return {unit, unit, {{0, 0, 10}, {0, 10, 10}, {0, 20, 10}, {0, 30, 2}}};
    case formats::ColorFormat::k_2_10_10_10_FLOAT:
    case formats::ColorFormat::k_2_10_10_10_FLOAT_AS_16_16_16_16:
      return {float7e3, unit, {{0, 0, 10}, {0, 10, 10}, {0, 20, 10}, {0, 30, 2}}};
    case formats::ColorFormat::k_16_16:
      return {fixed16, fixed16, {{0, 0, 16}, {0, 16, 16}, {}, {}}};
    case formats::ColorFormat::k_16_16_16_16:
      return {fixed16, fixed16, {{0, 0, 16}, {0, 16, 16}, {1, 0, 16}, {1, 16, 16}}};
    case formats::ColorFormat::k_16_16_FLOAT:
      return {none, none, {{0, 0, 16}, {0, 16, 16}, {}, {}}};
    case formats::ColorFormat::k_16_16_16_16_FLOAT:
      return {none, none, {{0, 0, 16}, {0, 16, 16}, {1, 0, 16}, {1, 16, 16}}};
    case formats::ColorFormat::k_32_FLOAT:
      return {none, none, {{0, 0, 32}, {}, {}, {}}};
    case formats::ColorFormat::k_32_32_FLOAT:
      return {none, none, {{0, 0, 32}, {1, 0, 32}, {}, {}}};
  }
  return {};
}

// Clamp as the hardware model's max-then-min (DXBC max/min, SPIR-V NClamp): NaN -> lo. (16_16's lower bound
// is -32, where docs/evidence/xenos.md §2.2 says SPIR-V sends NaN to 0; NaN sources are not used with 16_16
// for that.)
float ClampRef(float v, float lo, float hi) {
  if (std::isnan(v)) return lo;
  return v < lo ? lo : (v > hi ? hi : v);
}

float ClampInput(const ChannelRule& rule, float v) {
  return rule.fixed_point ? ClampRef(v, rule.lo, rule.hi) : v;
}
float ClampOutput(const ChannelRule& rule, float v) {
  return rule.fixed_point || rule.clamp_result_only ? ClampRef(v, rule.lo, rule.hi) : v;
}

float ReferenceFactor(BlendFactor factor, int c, const formats::Float4& s, const formats::Float4& d,
                      const formats::Float4& k) {
  switch (factor) {
    case BlendFactor::kZero:
      return 0.0f;
    case BlendFactor::kOne:
      return 1.0f;
    case BlendFactor::kSrcColor:
      return s[c];
    case BlendFactor::kInvSrcColor:
      return 1.0f - s[c];
    case BlendFactor::kSrcAlpha:
      return s[3];
    case BlendFactor::kInvSrcAlpha:
      return 1.0f - s[3];
    case BlendFactor::kDestColor:
      return d[c];
    case BlendFactor::kInvDestColor:
      return 1.0f - d[c];
    case BlendFactor::kDestAlpha:
      return d[3];
    case BlendFactor::kInvDestAlpha:
      return 1.0f - d[3];
    case BlendFactor::kConstantColor:
      return k[c];
    case BlendFactor::kInvConstantColor:
      return 1.0f - k[c];
    case BlendFactor::kConstantAlpha:
      return k[3];
    case BlendFactor::kInvConstantAlpha:
      return 1.0f - k[3];
    case BlendFactor::kSrcAlphaSaturate:  // D3DBLEND_SRCALPHASAT: (f, f, f, 1), f = min(As, 1 - Ad)
      return c == 3 ? 1.0f : std::min(s[3], 1.0f - d[3]);
  }
  ADD_FAILURE() << "unknown factor";
  return 0.0f;
}

// D3DBLENDOP in binary32: the two products, then the sum or difference; min/max ignore the factors.
float ReferenceOp(BlendOp op, float s, float sf, float d, float df) {
  const float sp = s * sf, dp = d * df;
  switch (op) {
    case BlendOp::kAdd:
      return sp + dp;
    case BlendOp::kSubtract:
      return sp - dp;
    case BlendOp::kReverseSubtract:
      return dp - sp;
    case BlendOp::kMin:
      return std::min(s, d);
    case BlendOp::kMax:
      return std::max(s, d);
  }
  ADD_FAILURE() << "unknown op";
  return 0.0f;
}

// The expected stored bits of one sample.
formats::PackedPixel ReferenceMerge(formats::ColorFormat format, const BlendState& blend, int exp_bias,
                                    formats::Float4 src, formats::PackedPixel old,
                                    const formats::Float4& constant) {
  const FormatRule rule = RuleFor(format);
  const float scale = std::exp2(static_cast<float>(exp_bias));  // exact: 2^-32..2^31
  // all four outputs (Xenia; docs/evidence/xenos.md §2)
  for (float& v : src) v *= scale;
  formats::Float4 result = src;
  if (blend.enable) {
    const formats::Float4 dst_decoded = formats::DecodePixel(format, old);
    formats::Float4 s{}, d{}, k{};
    for (int c = 0; c < 4; ++c) {
      const ChannelRule& r = c == 3 ? rule.alpha : rule.rgb;
      s[c] = ClampInput(r, src[c]);
      d[c] = ClampInput(r, dst_decoded[c]);
      k[c] = ClampInput(r, constant[c]);
    }
    for (int c = 0; c < 4; ++c) {
      const ChannelRule& r = c == 3 ? rule.alpha : rule.rgb;
      const float sf = ClampInput(r, ReferenceFactor(c == 3 ? blend.src_alpha : blend.src_color, c, s, d, k));
      const float df = ClampInput(r, ReferenceFactor(c == 3 ? blend.dst_alpha : blend.dst_color, c, s, d, k));
      result[c] = ClampOutput(r, ReferenceOp(c == 3 ? blend.alpha_op : blend.color_op, s[c], sf, d[c], df));
    }
  }
  formats::PackedPixel bits = formats::EncodePixel(format, result);
  for (int c = 0; c < 4; ++c) {  // masked channels keep their old bits
    const ChannelBits& ch = rule.channel[c];
    if (ch.bits == 0 || ((blend.write_mask >> c) & 1) != 0) continue;
    const uint32_t mask = (ch.bits == 32 ? 0xFFFFFFFFu : ((1u << ch.bits) - 1u)) << ch.shift;
    uint32_t& word = ch.word == 0 ? bits.lo : bits.hi;
    const uint32_t old_word = ch.word == 0 ? old.lo : old.hi;
    word = (word & ~mask) | (old_word & mask);
  }
  return bits;
}

// Whether the reference pins the result down: min/max of a NaN in a channel the blender does not clamp has
// no documented result.
bool Predictable(formats::ColorFormat format, const BlendState& blend, int exp_bias,
                 const formats::Float4& src) {
  if (!blend.enable) return true;
  const FormatRule rule = RuleFor(format);
  const float scale = std::exp2(static_cast<float>(exp_bias));
  for (int c = 0; c < 4; ++c) {
    const ChannelRule& r = c == 3 ? rule.alpha : rule.rgb;
    const BlendOp op = c == 3 ? blend.alpha_op : blend.color_op;
    if ((op == BlendOp::kMin || op == BlendOp::kMax) && !r.fixed_point && std::isnan(src[c] * scale))
      return false;
  }
  // Likewise SRC_ALPHA_SATURATE's min(As, 1 - Ad) with a NaN alpha the blender does not clamp.
  const bool saturate =
      blend.src_color == BlendFactor::kSrcAlphaSaturate || blend.dst_color == BlendFactor::kSrcAlphaSaturate;
  if (saturate && !rule.alpha.fixed_point && std::isnan(src[3] * scale)) return false;
  return true;
}

// --- Inputs ----------------------------------------------------------------------------------------------

// One shader output per pixel: in-range values, edges, out-of-range (negative, > 1, > 32), ±Inf, NaN, -0,
// denormals. 16_16 formats get no NaN (see ClampRef).
std::vector<Vec4> SourceTable(formats::ColorFormat format, uint32_t seed) {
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

struct NamedBlend {
  const char* name;
  BlendState state;
};

std::vector<NamedBlend> BlendStates() {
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

constexpr formats::Float4 kConstant = {0.25f, 0.75f, 0.5f, 0.6f};

TriangleSoup FullScreenQuad() {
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

PassOutput RenderFrame(Renderer& renderer, const FrameSpec& spec, std::string* error = nullptr) {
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

std::string Hex(formats::PackedPixel p) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%08x:%08x", p.hi, p.lo);
  return buffer;
}

// Fast mode against reference mode, naming the first differing words.
void ExpectSameWords(const SurfaceImage& fast, const SurfaceImage& reference, const std::string& what) {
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
uint32_t CheckFrame(const PassOutput& frame, const FrameSpec& spec, const char* what,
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
