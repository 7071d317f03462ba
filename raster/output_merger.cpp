#include "raster/output_merger.h"

#include "raster/block_codec_sse2.h"

namespace xs::raster {

Float4 BlendPixel(ColorFormat format, const BlendState& blend, const Float4& src_in, const Float4& dst_in,
                  const Float4& constant_in) {
  const ColorFormatTraits& traits = Traits(format);
  Float4 out{};
  for (int c = 0; c < 4; ++c) {
    const ChannelLayout& channel = traits.channels[c];
    const BlendClamp clamp =
        BlendClampFor(channel.kind == ChannelKind::kNone ? traits.channels[0].kind : channel.kind);
    // The alpha channel's clamp also governs factors that read alpha (SRC_ALPHA etc.).
    const BlendClamp alpha_clamp = BlendClampFor(
        traits.channels[3].kind == ChannelKind::kNone ? traits.channels[0].kind : traits.channels[3].kind);
    Float4 src = src_in, dst = dst_in, constant = constant_in;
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

PackedPixel MergeWriteMask(ColorFormat format, uint8_t write_mask, PackedPixel new_bits,
                           PackedPixel old_bits) {
  if ((write_mask & 0xF) == 0xF) return new_bits;
  const ColorFormatTraits& traits = Traits(format);
  uint32_t keep_lo = 0, keep_hi = 0;
  for (int c = 0; c < 4; ++c) {
    const ChannelLayout& channel = traits.channels[c];
    if (channel.kind == ChannelKind::kNone || (write_mask >> c) & 1u) continue;
    const uint32_t mask = ChannelMask(channel.bits) << channel.shift;
    (channel.word == 0 ? keep_lo : keep_hi) |= mask;
  }
  return {(new_bits.lo & ~keep_lo) | (old_bits.lo & keep_lo),
          (new_bits.hi & ~keep_hi) | (old_bits.hi & keep_hi)};
}

PackedPixel OutputMergeSample(ColorFormat format, const BlendState& blend, int color_exp_bias,
                              const Float4& src_in, PackedPixel dst_bits, const Float4& constant,
                              const XenosUnknowns& unknowns) {
  Float4 src = src_in;
  if (color_exp_bias != 0) {
    const float scale = ExpBiasScale(color_exp_bias);
    for (float& v : src) v *= scale;  // all four outputs, as Xenia (alpha bias on hardware: unknown)
  }
  if (blend.enable) {
    if (unknowns.quantize_source_before_blend) src = DecodePixel(format, EncodePixel(format, src, unknowns));
    const Float4 dst = DecodePixel(format, dst_bits);
    src = BlendPixel(format, blend, src, dst, constant);
  }
  return MergeWriteMask(format, blend.write_mask, EncodePixel(format, src, unknowns), dst_bits);
}

}  // namespace xs::raster

namespace xs::raster {

void EncodeBlock(ColorFormat format, const BlockColor& color, uint32_t lo[kBlockLanes],
                 uint32_t hi[kBlockLanes], const XenosUnknowns& unknowns) {
  const ColorFormatTraits& traits = Traits(format);
  for (int lane = 0; lane < kBlockLanes; ++lane) lo[lane] = hi[lane] = 0;
  for (int c = 0; c < 4; ++c) {
    const ChannelLayout& ch = traits.channels[c];
    if (ch.kind == ChannelKind::kNone) continue;
    float nan_fixed[kBlockLanes];
    const float* v = color[c];
    if (unknowns.nan_policy == NanPolicy::kFormatMax && ch.kind != ChannelKind::kFloat32) {
      for (int lane = 0; lane < kBlockLanes; ++lane)
        nan_fixed[lane] = F32IsNan(v[lane]) ? F32FromBits(kF32PositiveInfinityBits) : v[lane];
      v = nan_fixed;
    }
    uint32_t code[kBlockLanes] = {};
    const int bits = ch.bits;
#if XS_HAVE_SSE2
    bool done = true;
    switch (ch.kind) {
      case ChannelKind::kUnorm:
        EncodeUnorm16Lanes(v, bits, code);
        break;
      case ChannelKind::kFloat7e3:
        Encode7e316Lanes(v, unknowns.float7e3_rounding, code);
        break;
      case ChannelKind::kFixed16:
        EncodeFixed1616Lanes(v, code);
        break;
      case ChannelKind::kXenosHalf:
        EncodeHalf16Lanes(v, unknowns.fp16_range, unknowns.fp16_rounding, code);
        break;
      default:
        done = false;
        break;
    }
#else
    const bool done = false;
#endif
    if (!done) switch (ch.kind) {
        case ChannelKind::kNone:
          break;
        case ChannelKind::kUnorm:
          for (int lane = 0; lane < kBlockLanes; ++lane)
            code[lane] = EncodeUnormF32MulAddTrunc(v[lane], bits);
          break;
        case ChannelKind::kPwlGamma8:
          for (int lane = 0; lane < kBlockLanes; ++lane) code[lane] = EncodeLinearToPwlGammaF32(v[lane]);
          break;
        case ChannelKind::kFloat7e3:
          if (unknowns.float7e3_rounding == Float7e3Rounding::kExactRne) {
            for (int lane = 0; lane < kBlockLanes; ++lane)
              code[lane] = Float7e3::EncodeExactRne(v[lane]).Bits();
          } else {
            for (int lane = 0; lane < kBlockLanes; ++lane)
              code[lane] = Float7e3::EncodeXeniaShiftThenRne(v[lane]).Bits();
          }
          break;
        case ChannelKind::kFixed16:
          for (int lane = 0; lane < kBlockLanes; ++lane)
            code[lane] = Fixed16::EncodeRoundHalfAway(v[lane]).Bits();
          break;
        case ChannelKind::kXenosHalf:
          for (int lane = 0; lane < kBlockLanes; ++lane)
            code[lane] = XenosHalf::Encode(v[lane], unknowns.fp16_range, unknowns.fp16_rounding).Bits();
          break;
        case ChannelKind::kFloat32:
          for (int lane = 0; lane < kBlockLanes; ++lane) code[lane] = F32Bits(v[lane]);
          break;
      }
    const uint32_t mask = ChannelMask(bits);
    uint32_t* word = ch.word == 0 ? lo : hi;
    for (int lane = 0; lane < kBlockLanes; ++lane) word[lane] |= (code[lane] & mask) << ch.shift;
  }
}

void DecodeBlock(ColorFormat format, const uint32_t lo[kBlockLanes], const uint32_t hi[kBlockLanes],
                 BlockColor& out) {
  const ColorFormatTraits& traits = Traits(format);
  for (int c = 0; c < 4; ++c) {
    const ChannelLayout& ch = traits.channels[c];
    if (ch.kind == ChannelKind::kNone) {
      for (int lane = 0; lane < kBlockLanes; ++lane) out[c][lane] = c == 3 ? 1.0f : 0.0f;
      continue;
    }
    const uint32_t* word = ch.word == 0 ? lo : hi;
    const uint32_t mask = ChannelMask(ch.bits);
    if (ch.kind == ChannelKind::kPwlGamma8) {
      for (int lane = 0; lane < kBlockLanes; ++lane)
        out[c][lane] = DecodePwlGammaToLinearF32((word[lane] >> ch.shift) & mask);
      continue;
    }
    for (int lane = 0; lane < kBlockLanes; ++lane)
      out[c][lane] = DecodeChannel(ch.kind, ch.bits, (word[lane] >> ch.shift) & mask);
  }
}

namespace {

// factor[lane] for colour channel c (0..2) or alpha (3), structure-of-arrays twin of BlendFactorValue.
void FactorLanes(BlendFactor factor, int c, const BlockColor& s, const BlockColor& d, const Float4& k,
                 float out[kBlockLanes]) {
  switch (factor) {
    case BlendFactor::kZero:
      for (int l = 0; l < kBlockLanes; ++l) out[l] = 0.0f;
      return;
    case BlendFactor::kOne:
      for (int l = 0; l < kBlockLanes; ++l) out[l] = 1.0f;
      return;
    case BlendFactor::kSrcColor:
      for (int l = 0; l < kBlockLanes; ++l) out[l] = s[c][l];
      return;
    case BlendFactor::kInvSrcColor:
      for (int l = 0; l < kBlockLanes; ++l) out[l] = 1.0f - s[c][l];
      return;
    case BlendFactor::kSrcAlpha:
      for (int l = 0; l < kBlockLanes; ++l) out[l] = s[3][l];
      return;
    case BlendFactor::kInvSrcAlpha:
      for (int l = 0; l < kBlockLanes; ++l) out[l] = 1.0f - s[3][l];
      return;
    case BlendFactor::kDestColor:
      for (int l = 0; l < kBlockLanes; ++l) out[l] = d[c][l];
      return;
    case BlendFactor::kInvDestColor:
      for (int l = 0; l < kBlockLanes; ++l) out[l] = 1.0f - d[c][l];
      return;
    case BlendFactor::kDestAlpha:
      for (int l = 0; l < kBlockLanes; ++l) out[l] = d[3][l];
      return;
    case BlendFactor::kInvDestAlpha:
      for (int l = 0; l < kBlockLanes; ++l) out[l] = 1.0f - d[3][l];
      return;
    case BlendFactor::kConstantColor:
      for (int l = 0; l < kBlockLanes; ++l) out[l] = k[c];
      return;
    case BlendFactor::kInvConstantColor:
      for (int l = 0; l < kBlockLanes; ++l) out[l] = 1.0f - k[c];
      return;
    case BlendFactor::kConstantAlpha:
      for (int l = 0; l < kBlockLanes; ++l) out[l] = k[3];
      return;
    case BlendFactor::kInvConstantAlpha:
      for (int l = 0; l < kBlockLanes; ++l) out[l] = 1.0f - k[3];
      return;
    case BlendFactor::kSrcAlphaSaturate:
      for (int l = 0; l < kBlockLanes; ++l) {
        const float inv = 1.0f - d[3][l];
        out[l] = c == 3 ? 1.0f : (s[3][l] < inv ? s[3][l] : inv);
      }
      return;
  }
}

}  // namespace

void BlendBlock(ColorFormat format, const BlendState& blend, BlockColor& src, const BlockColor& dst_in,
                const Float4& constant_in) {
  const ColorFormatTraits& traits = Traits(format);
  const BlendClamp clamp = BlendClampFor(traits.channels[0].kind);
  const BlendClamp alpha_clamp = BlendClampFor(
      traits.channels[3].kind == ChannelKind::kNone ? traits.channels[0].kind : traits.channels[3].kind);
  BlockColor s, d;
  Float4 k = constant_in;
  for (int c = 0; c < 4; ++c) {
    const BlendClamp& cl = c == 3 ? alpha_clamp : clamp;
    if (cl.clamp_inputs) {
      for (int l = 0; l < kBlockLanes; ++l) s[c][l] = Clamp(src[c][l], cl.input_min, cl.input_max);
      for (int l = 0; l < kBlockLanes; ++l) d[c][l] = Clamp(dst_in[c][l], cl.input_min, cl.input_max);
      k[c] = Clamp(k[c], cl.input_min, cl.input_max);
    } else {
      for (int l = 0; l < kBlockLanes; ++l) s[c][l] = src[c][l];
      for (int l = 0; l < kBlockLanes; ++l) d[c][l] = dst_in[c][l];
    }
  }
  for (int c = 0; c < 4; ++c) {
    const bool is_alpha = c == 3;
    const BlendClamp& own = is_alpha ? alpha_clamp : clamp;
    const BlendOp op = is_alpha ? blend.alpha_op : blend.color_op;
    float sf[kBlockLanes], df[kBlockLanes];
    FactorLanes(is_alpha ? blend.src_alpha : blend.src_color, c, s, d, k, sf);
    FactorLanes(is_alpha ? blend.dst_alpha : blend.dst_color, c, s, d, k, df);
    if (own.clamp_inputs) {
      for (int l = 0; l < kBlockLanes; ++l) sf[l] = Clamp(sf[l], own.input_min, own.input_max);
      for (int l = 0; l < kBlockLanes; ++l) df[l] = Clamp(df[l], own.input_min, own.input_max);
    }
    float* r = src[c];
    switch (op) {
      case BlendOp::kAdd:
        for (int l = 0; l < kBlockLanes; ++l) r[l] = s[c][l] * sf[l] + d[c][l] * df[l];
        break;
      case BlendOp::kSubtract:
        for (int l = 0; l < kBlockLanes; ++l) r[l] = s[c][l] * sf[l] - d[c][l] * df[l];
        break;
      case BlendOp::kReverseSubtract:
        for (int l = 0; l < kBlockLanes; ++l) r[l] = d[c][l] * df[l] - s[c][l] * sf[l];
        break;
      case BlendOp::kMin:
        for (int l = 0; l < kBlockLanes; ++l) r[l] = s[c][l] < d[c][l] ? s[c][l] : d[c][l];
        break;
      case BlendOp::kMax:
        for (int l = 0; l < kBlockLanes; ++l) r[l] = s[c][l] > d[c][l] ? s[c][l] : d[c][l];
        break;
    }
    if (own.clamp_result) {
      for (int l = 0; l < kBlockLanes; ++l) r[l] = Clamp(r[l], own.result_min, own.result_max);
    }
  }
}

}  // namespace xs::raster
