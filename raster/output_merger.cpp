#include "raster/output_merger.h"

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
