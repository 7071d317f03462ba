// The blend tests' reference (blend_test.cpp, float_blend_test.cpp), written from the codecs and the rules of
// docs/evidence/xenos.md (§1.1 channel layouts, §1.4 / §2 / §9.3 clamping): per-format channel rules, the
// clamps, D3DBLENDOP and its factors in binary32, the expected stored bits of one sample with the write mask
// merged, and whether the reference pins a result down. Test-only.
#pragma once

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

#include "raster/blend_rule.h"
#include "raster/renderer.h"
#include "xenos_formats/rt_pixel_codec.h"

namespace xs::raster::blend_test {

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
inline FormatRule RuleFor(formats::ColorFormat format) {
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
inline float ClampRef(float v, float lo, float hi) {
  if (std::isnan(v)) return lo;
  return v < lo ? lo : (v > hi ? hi : v);
}

inline float ClampInput(const ChannelRule& rule, float v) {
  return rule.fixed_point ? ClampRef(v, rule.lo, rule.hi) : v;
}
inline float ClampOutput(const ChannelRule& rule, float v) {
  return rule.fixed_point || rule.clamp_result_only ? ClampRef(v, rule.lo, rule.hi) : v;
}

inline float ReferenceFactor(BlendFactor factor, int c, const formats::Float4& s, const formats::Float4& d,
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
inline float ReferenceOp(BlendOp op, float s, float sf, float d, float df) {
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
inline formats::PackedPixel ReferenceMerge(formats::ColorFormat format, const BlendState& blend, int exp_bias,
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
inline bool Predictable(formats::ColorFormat format, const BlendState& blend, int exp_bias,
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

}  // namespace xs::raster::blend_test
