#include "raster/output_merger.h"

#include "raster/block_codec_sse2.h"
#include "raster/color_format_dispatch.h"

namespace xs::raster {

formats::PackedPixel MergeWriteMask(formats::ColorFormat format, uint8_t write_mask,
                                    formats::PackedPixel new_bits, formats::PackedPixel old_bits) {
  if ((write_mask & 0xF) == 0xF) return new_bits;
  const formats::ColorFormatTraits& traits = formats::Traits(format);
  uint32_t keep_lo = 0, keep_hi = 0;
  for (int c = 0; c < 4; ++c) {
    const formats::ChannelLayout& channel = traits.channels[c];
    if (channel.kind == formats::ChannelKind::kNone || (write_mask >> c) & 1u) continue;
    const uint32_t mask = formats::ChannelMask(channel.bits) << channel.shift;
    (channel.word == 0 ? keep_lo : keep_hi) |= mask;
  }
  return {(new_bits.lo & ~keep_lo) | (old_bits.lo & keep_lo),
          (new_bits.hi & ~keep_hi) | (old_bits.hi & keep_hi)};
}

formats::PackedPixel OutputMergeSample(formats::ColorFormat format, const BlendState& blend,
                                       int color_exp_bias, const formats::Float4& src_in,
                                       formats::PackedPixel dst_bits, const formats::Float4& constant,
                                       const formats::XenosUnknowns& unknowns) {
  formats::Float4 src = src_in;
  if (color_exp_bias != 0) {
    const float scale = ExpBiasScale(color_exp_bias);
    for (float& v : src) v *= scale;  // all four outputs, as Xenia (alpha bias on hardware: unknown)
  }
  if (blend.enable) {
    if (unknowns.quantize_source_before_blend)
      src = formats::DecodePixel(format, formats::EncodePixel(format, src, unknowns));
    const formats::Float4 dst = formats::DecodePixel(format, dst_bits);
    src = BlendPixel(format, blend, src, dst, constant);
  }
  return MergeWriteMask(format, blend.write_mask, formats::EncodePixel(format, src, unknowns), dst_bits);
}

}  // namespace xs::raster

namespace xs::raster {

namespace {

// One kernel per format with the channel layout known at compile time (shifts, masks and codec choice fold).
#if XS_HAVE_SSE2
template <formats::ColorFormat kFormat, int kChannel>
inline void EncodeChannelGroup(const BlockColor& color, int group, const formats::XenosUnknowns& unknowns,
                               __m128i* acc) {
  constexpr formats::ChannelLayout ch = formats::Traits(kFormat).channels[kChannel];
  if constexpr (ch.kind != formats::ChannelKind::kNone) {
    const float* v = color[kChannel] + group;
    __m128i code;
    if constexpr (ch.kind == formats::ChannelKind::kUnorm) {
      code = EncodeUnorm4(v, ch.bits);
    } else if constexpr (ch.kind == formats::ChannelKind::kFloat7e3) {
      code = Encode7e34(v, unknowns.float7e3_rounding);
    } else if constexpr (ch.kind == formats::ChannelKind::kFixed16) {
      code = EncodeFixed164(v);
    } else if constexpr (ch.kind == formats::ChannelKind::kXenosHalf) {
      code = EncodeHalf4(v, unknowns.fp16_range, unknowns.fp16_rounding);
    } else if constexpr (ch.kind == formats::ChannelKind::kFloat32) {
      code = _mm_castps_si128(_mm_loadu_ps(v));
    } else {
      alignas(16) uint32_t lanes[4];
      for (int k = 0; k < 4; ++k) lanes[k] = formats::EncodeChannel(ch.kind, ch.bits, v[k], unknowns);
      code = _mm_load_si128(reinterpret_cast<const __m128i*>(lanes));
    }
    if constexpr (ch.bits < 32)
      code = _mm_and_si128(code, _mm_set1_epi32(static_cast<int32_t>(formats::ChannelMask(ch.bits))));
    if constexpr (ch.shift != 0) code = _mm_slli_epi32(code, ch.shift);
    acc[ch.word] = _mm_or_si128(acc[ch.word], code);
  }
}
#endif

template <formats::ColorFormat kFormat>
void EncodeBlockFor(const BlockColor& color, uint32_t lo[kBlockLanes], uint32_t hi[kBlockLanes],
                    const formats::XenosUnknowns& unknowns) {
  for (int group = 0; group < kBlockLanes; group += 4) {
#if XS_HAVE_SSE2
    __m128i acc[2] = {_mm_setzero_si128(), _mm_setzero_si128()};
    EncodeChannelGroup<kFormat, 0>(color, group, unknowns, acc);
    EncodeChannelGroup<kFormat, 1>(color, group, unknowns, acc);
    EncodeChannelGroup<kFormat, 2>(color, group, unknowns, acc);
    EncodeChannelGroup<kFormat, 3>(color, group, unknowns, acc);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(lo + group), acc[0]);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(hi + group), acc[1]);
#else
    constexpr formats::ColorFormatTraits kTraits = formats::Traits(kFormat);
    uint32_t acc[2][4] = {};
    for (int c = 0; c < 4; ++c) {
      const formats::ChannelLayout ch = kTraits.channels[c];
      if (ch.kind == formats::ChannelKind::kNone) continue;
      for (int k = 0; k < 4; ++k)
        acc[ch.word][k] |= (formats::EncodeChannel(ch.kind, ch.bits, color[c][group + k], unknowns) &
                            formats::ChannelMask(ch.bits))
                           << ch.shift;
    }
    for (int k = 0; k < 4; ++k) lo[group + k] = acc[0][k], hi[group + k] = acc[1][k];
#endif
  }
}

}  // namespace

void EncodeBlock(formats::ColorFormat format, const BlockColor& color_in, uint32_t lo[kBlockLanes],
                 uint32_t hi[kBlockLanes], const formats::XenosUnknowns& unknowns) {
  const BlockColor* color = &color_in;
  BlockColor nan_fixed;
  if (unknowns.nan_policy == formats::NanPolicy::kFormatMax) {
    const formats::ColorFormatTraits& traits = formats::Traits(format);
    for (int c = 0; c < 4; ++c) {
      const bool raw = traits.channels[c].kind == formats::ChannelKind::kFloat32;
      for (int lane = 0; lane < kBlockLanes; ++lane) {
        const float v = color_in[c][lane];
        nan_fixed[c][lane] =
            !raw && formats::F32IsNan(v) ? formats::F32FromBits(formats::kF32PositiveInfinityBits) : v;
      }
    }
    color = &nan_fixed;
  }
  DispatchColorFormat(format, [&](auto f) { EncodeBlockFor<decltype(f)::value>(*color, lo, hi, unknowns); });
}

void DecodeBlock(formats::ColorFormat format, const uint32_t lo[kBlockLanes], const uint32_t hi[kBlockLanes],
                 BlockColor& out) {
  const formats::ColorFormatTraits& traits = formats::Traits(format);
  for (int c = 0; c < 4; ++c) {
    const formats::ChannelLayout& ch = traits.channels[c];
    float* o = out[c];
    if (ch.kind == formats::ChannelKind::kNone) {
      for (int lane = 0; lane < kBlockLanes; ++lane) o[lane] = c == 3 ? 1.0f : 0.0f;
      continue;
    }
    const uint32_t* word = ch.word == 0 ? lo : hi;
    const uint32_t mask = formats::ChannelMask(ch.bits);
    const uint32_t shift = ch.shift;
    switch (ch.kind) {
      case formats::ChannelKind::kUnorm: {
        const float scale = static_cast<float>(formats::UnormMaxCode(ch.bits));
        for (int lane = 0; lane < kBlockLanes; ++lane)  // DecodeUnormF32Div: one correctly rounded division
          o[lane] = static_cast<float>(static_cast<int32_t>((word[lane] >> shift) & mask)) / scale;
        break;
      }
      case formats::ChannelKind::kPwlGamma8:
        for (int lane = 0; lane < kBlockLanes; ++lane)
          o[lane] = formats::DecodePwlGammaToLinearF32((word[lane] >> shift) & mask);
        break;
      case formats::ChannelKind::kFloat7e3:
        for (int lane = 0; lane < kBlockLanes; ++lane)
          o[lane] = formats::Float7e3::FromBits((word[lane] >> shift) & mask).ToFloat();
        break;
      case formats::ChannelKind::kFixed16:
        for (int lane = 0; lane < kBlockLanes; ++lane)
          o[lane] = formats::Fixed16::FromBits((word[lane] >> shift) & mask).ToFloat();
        break;
      case formats::ChannelKind::kXenosHalf:
        for (int lane = 0; lane < kBlockLanes; ++lane)
          o[lane] = formats::XenosHalf::FromBits((word[lane] >> shift) & mask).ToFloat();
        break;
      case formats::ChannelKind::kFloat32:
        for (int lane = 0; lane < kBlockLanes; ++lane) o[lane] = formats::F32FromBits(word[lane]);
        break;
      case formats::ChannelKind::kNone:
        break;
    }
  }
}

namespace {

// Lane loops whose only per-lane branch is a compare-select: written with SSE2 MAXPS/MINPS, whose NaN and
// equal-operand rule is the scalar `a > b ? a : b` / `a < b ? a : b` of Clamp and BlendEquation (GCC does not
// vectorise those ternaries itself while it honours NaNs).
inline void ClampLanes(float* v, float lo, float hi) {
#if XS_HAVE_SSE2
  const __m128 l = _mm_set1_ps(lo), h = _mm_set1_ps(hi);
  for (int i = 0; i < kBlockLanes; i += 4)
    _mm_storeu_ps(v + i, _mm_min_ps(_mm_max_ps(_mm_loadu_ps(v + i), l), h));
#else
  for (int i = 0; i < kBlockLanes; ++i) v[i] = Clamp(v[i], lo, hi);
#endif
}

inline void MinLanes(const float* a, const float* b, float* out) {
#if XS_HAVE_SSE2
  for (int i = 0; i < kBlockLanes; i += 4)
    _mm_storeu_ps(out + i, _mm_min_ps(_mm_loadu_ps(a + i), _mm_loadu_ps(b + i)));
#else
  for (int i = 0; i < kBlockLanes; ++i) out[i] = a[i] < b[i] ? a[i] : b[i];
#endif
}

inline void MaxLanes(const float* a, const float* b, float* out) {
#if XS_HAVE_SSE2
  for (int i = 0; i < kBlockLanes; i += 4)
    _mm_storeu_ps(out + i, _mm_max_ps(_mm_loadu_ps(a + i), _mm_loadu_ps(b + i)));
#else
  for (int i = 0; i < kBlockLanes; ++i) out[i] = a[i] > b[i] ? a[i] : b[i];
#endif
}

// factor[lane] for colour channel c (0..2) or alpha (3), structure-of-arrays twin of BlendFactorValue.
void FactorLanes(BlendFactor factor, int c, const BlockColor& s, const BlockColor& d,
                 const formats::Float4& k, float out[kBlockLanes]) {
  const auto fill = [out](float value) {
    for (int l = 0; l < kBlockLanes; ++l) out[l] = value;
  };
  const auto copy = [out](const float* v) {
    for (int l = 0; l < kBlockLanes; ++l) out[l] = v[l];
  };
  const auto invert = [out](const float* v) {
    for (int l = 0; l < kBlockLanes; ++l) out[l] = 1.0f - v[l];
  };
  switch (factor) {
    case BlendFactor::kZero:
      return fill(0.0f);
    case BlendFactor::kOne:
      return fill(1.0f);
    case BlendFactor::kSrcColor:
      return copy(s[c]);
    case BlendFactor::kInvSrcColor:
      return invert(s[c]);
    case BlendFactor::kSrcAlpha:
      return copy(s[3]);
    case BlendFactor::kInvSrcAlpha:
      return invert(s[3]);
    case BlendFactor::kDestColor:
      return copy(d[c]);
    case BlendFactor::kInvDestColor:
      return invert(d[c]);
    case BlendFactor::kDestAlpha:
      return copy(d[3]);
    case BlendFactor::kInvDestAlpha:
      return invert(d[3]);
    case BlendFactor::kConstantColor:
      return fill(k[c]);
    case BlendFactor::kInvConstantColor:
      return fill(1.0f - k[c]);
    case BlendFactor::kConstantAlpha:
      return fill(k[3]);
    case BlendFactor::kInvConstantAlpha:
      return fill(1.0f - k[3]);
    case BlendFactor::kSrcAlphaSaturate: {
      if (c == 3) return fill(1.0f);
      float inv[kBlockLanes];
      for (int l = 0; l < kBlockLanes; ++l) inv[l] = 1.0f - d[3][l];
      return MinLanes(s[3], inv, out);
    }
  }
}

template <formats::ColorFormat kFormat>
void BlendBlockFor(const BlendState& blend, BlockColor& src, const BlockColor& dst_in,
                   const formats::Float4& constant_in) {
  constexpr formats::ColorFormatTraits traits = formats::Traits(kFormat);
  constexpr BlendClamp clamp = BlendClampFor(traits.channels[0].kind);
  constexpr BlendClamp alpha_clamp =
      BlendClampFor(traits.channels[3].kind == formats::ChannelKind::kNone ? traits.channels[0].kind
                                                                           : traits.channels[3].kind);
  BlockColor s, d;
  formats::Float4 k = constant_in;
  for (int c = 0; c < 4; ++c) {
    const BlendClamp& cl = c == 3 ? alpha_clamp : clamp;
    for (int l = 0; l < kBlockLanes; ++l) s[c][l] = src[c][l];
    for (int l = 0; l < kBlockLanes; ++l) d[c][l] = dst_in[c][l];
    if (cl.clamp_inputs) {
      ClampLanes(s[c], cl.input_min, cl.input_max);
      ClampLanes(d[c], cl.input_min, cl.input_max);
      k[c] = Clamp(k[c], cl.input_min, cl.input_max);
    }
  }
  for (int c = 0; c < 4; ++c) {
    const bool is_alpha = c == 3;
    const BlendClamp& own = is_alpha ? alpha_clamp : clamp;
    const BlendOp op = is_alpha ? blend.alpha_op : blend.color_op;
    float* r = src[c];
    if (op == BlendOp::kMin) {
      MinLanes(s[c], d[c], r);
    } else if (op == BlendOp::kMax) {
      MaxLanes(s[c], d[c], r);
    } else {
      float sf[kBlockLanes], df[kBlockLanes];
      FactorLanes(is_alpha ? blend.src_alpha : blend.src_color, c, s, d, k, sf);
      FactorLanes(is_alpha ? blend.dst_alpha : blend.dst_color, c, s, d, k, df);
      if (own.clamp_inputs) {
        ClampLanes(sf, own.input_min, own.input_max);
        ClampLanes(df, own.input_min, own.input_max);
      }
      const float* sc = s[c];
      const float* dc = d[c];
#if XS_HAVE_SSE2
      for (int l = 0; l < kBlockLanes; l += 4) {
        const __m128 a = _mm_mul_ps(_mm_loadu_ps(sc + l), _mm_loadu_ps(sf + l));
        const __m128 b = _mm_mul_ps(_mm_loadu_ps(dc + l), _mm_loadu_ps(df + l));
        const __m128 v = op == BlendOp::kAdd        ? _mm_add_ps(a, b)
                         : op == BlendOp::kSubtract ? _mm_sub_ps(a, b)
                                                    : _mm_sub_ps(b, a);
        _mm_storeu_ps(r + l, v);
      }
#else
      if (op == BlendOp::kAdd) {
        for (int l = 0; l < kBlockLanes; ++l) r[l] = sc[l] * sf[l] + dc[l] * df[l];
      } else if (op == BlendOp::kSubtract) {
        for (int l = 0; l < kBlockLanes; ++l) r[l] = sc[l] * sf[l] - dc[l] * df[l];
      } else {
        for (int l = 0; l < kBlockLanes; ++l) r[l] = dc[l] * df[l] - sc[l] * sf[l];
      }
#endif
    }
    if (own.clamp_result) ClampLanes(r, own.result_min, own.result_max);
  }
}

}  // namespace

void BlendBlock(formats::ColorFormat format, const BlendState& blend, BlockColor& src, const BlockColor& dst,
                const formats::Float4& constant) {
  DispatchColorFormat(format, [&](auto f) { BlendBlockFor<decltype(f)::value>(blend, src, dst, constant); });
}

}  // namespace xs::raster

namespace xs::raster {

#if XS_HAVE_SSE2
namespace {

template <formats::ColorFormat kFormat, int kChannel>
inline __m128 DecodeChannel4(__m128i word_lo, __m128i word_hi) {
  constexpr formats::ChannelLayout ch = formats::Traits(kFormat).channels[kChannel];
  if constexpr (ch.kind == formats::ChannelKind::kNone) {
    return _mm_set1_ps(kChannel == 3 ? 1.0f : 0.0f);
  } else {
    const __m128i word = ch.word == 0 ? word_lo : word_hi;
    if constexpr (ch.kind == formats::ChannelKind::kFloat32) {
      return _mm_castsi128_ps(word);
    } else {
      const __m128i code =
          ch.shift == 0 && ch.bits == 32
              ? word
              : _mm_and_si128(_mm_srli_epi32(word, ch.shift),
                              _mm_set1_epi32(static_cast<int32_t>(formats::ChannelMask(ch.bits))));
      if constexpr (ch.kind == formats::ChannelKind::kUnorm) {  // DecodeUnormF32Div
        return _mm_div_ps(_mm_cvtepi32_ps(code),
                          _mm_set1_ps(static_cast<float>(formats::UnormMaxCode(ch.bits))));
      } else if constexpr (ch.kind ==
                           formats::ChannelKind::kFixed16) {  // Fixed16::ToFloat: float(n * 32) / 32767
        const __m128i n = _mm_srai_epi32(_mm_slli_epi32(code, 16), 16);
        return _mm_div_ps(_mm_cvtepi32_ps(_mm_slli_epi32(n, 5)), _mm_set1_ps(32767.0f));
      } else if constexpr (ch.kind == formats::ChannelKind::kFloat7e3) {  // Float7e3::ToFloat
        const __m128i e = _mm_srli_epi32(code, 7), m = _mm_and_si128(code, _mm_set1_epi32(0x7F));
        const __m128i normal_bits =
            _mm_or_si128(_mm_slli_epi32(_mm_add_epi32(e, _mm_set1_epi32(124)), 23), _mm_slli_epi32(m, 16));
        const __m128 denormal = _mm_div_ps(_mm_cvtepi32_ps(m), _mm_set1_ps(512.0f));
        const __m128 is_denormal = _mm_castsi128_ps(_mm_cmpeq_epi32(e, _mm_setzero_si128()));
        return _mm_or_ps(_mm_and_ps(is_denormal, denormal),
                         _mm_andnot_ps(is_denormal, _mm_castsi128_ps(normal_bits)));
      } else {
        alignas(16) uint32_t codes[4];
        alignas(16) float values[4];
        _mm_store_si128(reinterpret_cast<__m128i*>(codes), code);
        for (int k = 0; k < 4; ++k) values[k] = formats::DecodeChannel(ch.kind, ch.bits, codes[k]);
        return _mm_load_ps(values);
      }
    }
  }
}

inline __m128 ClampVec(__m128 v, float lo, float hi) {
  return _mm_min_ps(_mm_max_ps(v, _mm_set1_ps(lo)), _mm_set1_ps(hi));
}

inline __m128 Factor4(BlendFactor factor, int c, const __m128* s, const __m128* d, const formats::Float4& k) {
  const __m128 one = _mm_set1_ps(1.0f);
  switch (factor) {
    case BlendFactor::kZero:
      return _mm_setzero_ps();
    case BlendFactor::kOne:
      return one;
    case BlendFactor::kSrcColor:
      return s[c];
    case BlendFactor::kInvSrcColor:
      return _mm_sub_ps(one, s[c]);
    case BlendFactor::kSrcAlpha:
      return s[3];
    case BlendFactor::kInvSrcAlpha:
      return _mm_sub_ps(one, s[3]);
    case BlendFactor::kDestColor:
      return d[c];
    case BlendFactor::kInvDestColor:
      return _mm_sub_ps(one, d[c]);
    case BlendFactor::kDestAlpha:
      return d[3];
    case BlendFactor::kInvDestAlpha:
      return _mm_sub_ps(one, d[3]);
    case BlendFactor::kConstantColor:
      return _mm_set1_ps(k[c]);
    case BlendFactor::kInvConstantColor:
      return _mm_set1_ps(1.0f - k[c]);
    case BlendFactor::kConstantAlpha:
      return _mm_set1_ps(k[3]);
    case BlendFactor::kInvConstantAlpha:
      return _mm_set1_ps(1.0f - k[3]);
    case BlendFactor::kSrcAlphaSaturate:
      return c == 3 ? one : _mm_min_ps(s[3], _mm_sub_ps(one, d[3]));
  }
  return _mm_setzero_ps();
}

// kStandardAlpha: the state is src*SRC_ALPHA + dst*INV_SRC_ALPHA for colour and alpha (the most common
// blend), with its factors computed inline; the result is the same as through Factor4.
template <formats::ColorFormat kFormat, bool kStandardAlpha>
void BlendMergeFor(const BlendState& blend, const BlockColor& src, const uint32_t* old_lo,
                   const uint32_t* old_hi, const formats::Float4& constant,
                   const formats::XenosUnknowns& unknowns, uint32_t* lo, uint32_t* hi) {
  constexpr formats::ColorFormatTraits traits = formats::Traits(kFormat);
  constexpr BlendClamp clamp = BlendClampFor(traits.channels[0].kind);
  constexpr BlendClamp alpha_clamp =
      BlendClampFor(traits.channels[3].kind == formats::ChannelKind::kNone ? traits.channels[0].kind
                                                                           : traits.channels[3].kind);
  formats::Float4 k = constant;
  for (int c = 0; c < 4; ++c) {
    const BlendClamp& cl = c == 3 ? alpha_clamp : clamp;
    if (cl.clamp_inputs) k[c] = Clamp(k[c], cl.input_min, cl.input_max);
  }
  uint32_t keep_lo = 0, keep_hi = 0;
  for (int c = 0; c < 4; ++c) {
    const formats::ChannelLayout& ch = traits.channels[c];
    if (ch.kind == formats::ChannelKind::kNone || (blend.write_mask >> c) & 1u) continue;
    (ch.word == 0 ? keep_lo : keep_hi) |= formats::ChannelMask(ch.bits) << ch.shift;
  }
  BlockColor result;
  for (int g = 0; g < kBlockLanes; g += 4) {
    const __m128i wlo = _mm_loadu_si128(reinterpret_cast<const __m128i*>(old_lo + g));
    const __m128i whi = _mm_loadu_si128(reinterpret_cast<const __m128i*>(old_hi + g));
    __m128 s[4] = {_mm_loadu_ps(src[0] + g), _mm_loadu_ps(src[1] + g), _mm_loadu_ps(src[2] + g),
                   _mm_loadu_ps(src[3] + g)};
    __m128 r[4] = {s[0], s[1], s[2], s[3]};
    if (blend.enable) {
      __m128 d[4] = {DecodeChannel4<kFormat, 0>(wlo, whi), DecodeChannel4<kFormat, 1>(wlo, whi),
                     DecodeChannel4<kFormat, 2>(wlo, whi), DecodeChannel4<kFormat, 3>(wlo, whi)};
      for (int c = 0; c < 4; ++c) {
        const BlendClamp& cl = c == 3 ? alpha_clamp : clamp;
        if (cl.clamp_inputs) {
          s[c] = ClampVec(s[c], cl.input_min, cl.input_max);
          // A decoded unorm or PWL-gamma value is already in [0, 1]: its clamp is the identity.
          const formats::ChannelKind kind = traits.channels[c].kind;
          if (kind != formats::ChannelKind::kUnorm && kind != formats::ChannelKind::kPwlGamma8) {
            d[c] = ClampVec(d[c], cl.input_min, cl.input_max);
          }
        }
      }
      for (int c = 0; c < 4; ++c) {
        const bool is_alpha = c == 3;
        const BlendClamp& own = is_alpha ? alpha_clamp : clamp;
        const BlendOp op = is_alpha ? blend.alpha_op : blend.color_op;
        __m128 v;
        if (op == BlendOp::kMin) {
          v = _mm_min_ps(s[c], d[c]);
        } else if (op == BlendOp::kMax) {
          v = _mm_max_ps(s[c], d[c]);
        } else {
          __m128 sf, df;
          if constexpr (kStandardAlpha) {
            sf = s[3];
            df = _mm_sub_ps(_mm_set1_ps(1.0f), s[3]);
          } else {
            sf = Factor4(is_alpha ? blend.src_alpha : blend.src_color, c, s, d, k);
            df = Factor4(is_alpha ? blend.dst_alpha : blend.dst_color, c, s, d, k);
          }
          // With the alpha already clamped to [0, 1], SRC_ALPHA and 1 - SRC_ALPHA lie in [0, 1]: a [0, 1]
          // factor clamp is the identity there.
          constexpr bool kUnitFactors = kStandardAlpha && alpha_clamp.clamp_inputs &&
                                        alpha_clamp.input_min == 0.0f && alpha_clamp.input_max == 1.0f;
          if (own.clamp_inputs && !(kUnitFactors && own.input_min == 0.0f && own.input_max == 1.0f)) {
            sf = ClampVec(sf, own.input_min, own.input_max);
            df = ClampVec(df, own.input_min, own.input_max);
          }
          const __m128 a = _mm_mul_ps(s[c], sf), b = _mm_mul_ps(d[c], df);
          v = op == BlendOp::kAdd        ? _mm_add_ps(a, b)
              : op == BlendOp::kSubtract ? _mm_sub_ps(a, b)
                                         : _mm_sub_ps(b, a);
        }
        if (own.clamp_result) v = ClampVec(v, own.result_min, own.result_max);
        r[c] = v;
      }
    }
    for (int c = 0; c < 4; ++c) _mm_storeu_ps(result[c] + g, r[c]);
  }
  EncodeBlockFor<kFormat>(result, lo, hi, unknowns);
  if (keep_lo != 0 || keep_hi != 0) {
    for (int lane = 0; lane < kBlockLanes; ++lane) {
      lo[lane] = (lo[lane] & ~keep_lo) | (old_lo[lane] & keep_lo);
      hi[lane] = (hi[lane] & ~keep_hi) | (old_hi[lane] & keep_hi);
    }
  }
}

}  // namespace
#endif

bool BlendMergeBlockFused(formats::ColorFormat format, const BlendState& blend, const BlockColor& src,
                          const uint32_t old_lo[kBlockLanes], const uint32_t old_hi[kBlockLanes],
                          const formats::Float4& constant, const formats::XenosUnknowns& unknowns,
                          uint32_t lo[kBlockLanes], uint32_t hi[kBlockLanes]) {
#if XS_HAVE_SSE2
  if (unknowns.nan_policy != formats::NanPolicy::kZero || unknowns.quantize_source_before_blend) return false;
  const bool standard_alpha = blend.enable && blend.src_color == BlendFactor::kSrcAlpha &&
                              blend.dst_color == BlendFactor::kInvSrcAlpha &&
                              blend.color_op == BlendOp::kAdd && blend.src_alpha == BlendFactor::kSrcAlpha &&
                              blend.dst_alpha == BlendFactor::kInvSrcAlpha && blend.alpha_op == BlendOp::kAdd;
  return DispatchColorFormat(format, [&](auto f) {
    constexpr formats::ColorFormat kFormat = decltype(f)::value;
    if (standard_alpha) {
      BlendMergeFor<kFormat, true>(blend, src, old_lo, old_hi, constant, unknowns, lo, hi);
    } else {
      BlendMergeFor<kFormat, false>(blend, src, old_lo, old_hi, constant, unknowns, lo, hi);
    }
  });
#else
  (void)format, (void)blend, (void)src, (void)old_lo, (void)old_hi, (void)constant, (void)unknowns, (void)lo,
      (void)hi;
  return false;
#endif
}

}  // namespace xs::raster
