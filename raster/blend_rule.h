// The D3D9 blend rule of the Xenos output merger for one pixel, as pure constexpr functions: which formats
// clamp sources, factors and results and to what range, the factor values, the equation in binary32 with
// each product and sum rounded in order, and BlendPixel combining them per channel. Owns: that rule. Does
// not own: the read-modify-write around it (decode, exponent bias, encode, write mask: output_merger.h).
// Sources: docs/evidence/xenos.md §1.4 (Xenia ROV: blend in f32, clamp, re-encode after every draw), §2
// (which formats clamp sources and factors: fixed-point ones; 7e3 RGB clamps the result only; 7e3 alpha is
// fixed-point); Xenia render_target_cache.cc GetPSIColorFormatInfo.
#pragma once

#include "raster/state.h"
#include "xenos_formats/format_traits.h"
#include "xenos_formats/rt_pixel_codec.h"

namespace xs::raster {

// Per-channel clamp ranges of the blender for a format (sources and factors; result).
struct BlendClamp {
  bool clamp_inputs = false;  // sources and factors clamped to [input_min, input_max] (fixed-point channels)
  float input_min = 0.0f, input_max = 0.0f;
  bool clamp_result = false;
  float result_min = 0.0f, result_max = 0.0f;
};

constexpr BlendClamp BlendClampFor(formats::ChannelKind kind) {
  switch (kind) {
    case formats::ChannelKind::kUnorm:
    case formats::ChannelKind::kPwlGamma8:
      return {true, 0.0f, 1.0f, true, 0.0f, 1.0f};
    case formats::ChannelKind::kFixed16:
      return {true, -32.0f, 32.0f, true, -32.0f, 32.0f};
    case formats::ChannelKind::kFloat7e3:
      return {false, 0.0f, 0.0f, true, 0.0f, 31.875f};
    case formats::ChannelKind::kXenosHalf:
    case formats::ChannelKind::kFloat32:
    case formats::ChannelKind::kNone:
      return {};
  }
  return {};
}

// Clamp with NaN -> lo (the blender's NaN rule is [unknown]; this matches the codecs' NaN -> low end).
// Written as max-then-min so that it vectorises to MAXPS/MINPS with identical results.
constexpr float Clamp(float v, float lo, float hi) {
  const float t = v > lo ? v : lo;
  return t < hi ? t : hi;
}

// A blend factor for colour channel `c` (0..2) or alpha (c = 3); src, dst, constant already clamped.
constexpr float BlendFactorValue(BlendFactor factor, int c, const formats::Float4& src,
                                 const formats::Float4& dst, const formats::Float4& constant) {
  switch (factor) {
    case BlendFactor::kZero:
      return 0.0f;
    case BlendFactor::kOne:
      return 1.0f;
    case BlendFactor::kSrcColor:
      return src[c];
    case BlendFactor::kInvSrcColor:
      return 1.0f - src[c];
    case BlendFactor::kSrcAlpha:
      return src[3];
    case BlendFactor::kInvSrcAlpha:
      return 1.0f - src[3];
    case BlendFactor::kDestColor:
      return dst[c];
    case BlendFactor::kInvDestColor:
      return 1.0f - dst[c];
    case BlendFactor::kDestAlpha:
      return dst[3];
    case BlendFactor::kInvDestAlpha:
      return 1.0f - dst[3];
    case BlendFactor::kConstantColor:
      return constant[c];
    case BlendFactor::kInvConstantColor:
      return 1.0f - constant[c];
    case BlendFactor::kConstantAlpha:
      return constant[3];
    case BlendFactor::kInvConstantAlpha:
      return 1.0f - constant[3];
    case BlendFactor::kSrcAlphaSaturate: {
      if (c == 3) return 1.0f;
      const float inv_dst_alpha = 1.0f - dst[3];
      return src[3] < inv_dst_alpha ? src[3] : inv_dst_alpha;
    }
  }
  return 0.0f;
}

// result = src*sf (op) dst*df, each product and the sum/difference rounded to binary32 in that order.
constexpr float BlendEquation(BlendOp op, float src, float src_factor, float dst, float dst_factor) {
  switch (op) {
    case BlendOp::kAdd:
      return src * src_factor + dst * dst_factor;
    case BlendOp::kSubtract:
      return src * src_factor - dst * dst_factor;
    case BlendOp::kReverseSubtract:
      return dst * dst_factor - src * src_factor;
    case BlendOp::kMin:
      return src < dst ? src : dst;  // factors are ignored (D3D9)
    case BlendOp::kMax:
      return src > dst ? src : dst;
  }
  return 0.0f;
}

// Blend `src` (already multiplied by 2^color_exp_bias) over the decoded destination `dst` for format
// `format`: sources, destination, constant and factors clamped by each channel's rule, the equation in
// binary32, the result clamped.
constexpr formats::Float4 BlendPixel(formats::ColorFormat format, const BlendState& blend,
                                     const formats::Float4& src_in, const formats::Float4& dst_in,
                                     const formats::Float4& constant_in) {
  const formats::ColorFormatTraits& traits = formats::Traits(format);
  formats::Float4 out{};
  for (int c = 0; c < 4; ++c) {
    const formats::ChannelLayout& channel = traits.channels[c];
    const BlendClamp clamp =
        BlendClampFor(channel.kind == formats::ChannelKind::kNone ? traits.channels[0].kind : channel.kind);
    // The alpha channel's clamp also governs factors that read alpha (SRC_ALPHA etc.).
    const BlendClamp alpha_clamp =
        BlendClampFor(traits.channels[3].kind == formats::ChannelKind::kNone ? traits.channels[0].kind
                                                                             : traits.channels[3].kind);
    formats::Float4 src = src_in, dst = dst_in, constant = constant_in;
    if (clamp.clamp_inputs) {
      for (int i = 0; i < 3; ++i) {
        src[i] = Clamp(src[i], clamp.input_min, clamp.input_max);
        dst[i] = Clamp(dst[i], clamp.input_min, clamp.input_max);
        constant[i] = Clamp(constant[i], clamp.input_min, clamp.input_max);
      }
    }
    if (alpha_clamp.clamp_inputs) {
      src[3] = Clamp(src[3], alpha_clamp.input_min, alpha_clamp.input_max);
      dst[3] = Clamp(dst[3], alpha_clamp.input_min, alpha_clamp.input_max);
      constant[3] = Clamp(constant[3], alpha_clamp.input_min, alpha_clamp.input_max);
    }
    const bool is_alpha = c == 3;
    const BlendFactor sf_kind = is_alpha ? blend.src_alpha : blend.src_color;
    const BlendFactor df_kind = is_alpha ? blend.dst_alpha : blend.dst_color;
    const BlendOp op = is_alpha ? blend.alpha_op : blend.color_op;
    float sf = BlendFactorValue(sf_kind, c, src, dst, constant);
    float df = BlendFactorValue(df_kind, c, src, dst, constant);
    const BlendClamp& own = is_alpha ? alpha_clamp : clamp;
    if (own.clamp_inputs) {
      sf = Clamp(sf, own.input_min, own.input_max);
      df = Clamp(df, own.input_min, own.input_max);
    }
    float result = BlendEquation(op, src[c], sf, dst[c], df);
    if (own.clamp_result) result = Clamp(result, own.result_min, own.result_max);
    out[c] = result;
  }
  return out;
}

}  // namespace xs::raster
