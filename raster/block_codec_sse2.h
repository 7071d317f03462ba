// SSE2 forms of the hottest render-target channel encoders for 16 lanes: the fast path's twin of the
// xenos_formats codecs. Owns: only vector transcriptions whose every lane equals the scalar codec bit for bit
// (MAXPS/MINPS return their second operand for NaN and for equal operands, exactly the scalar `a > b ? a : b`
// rule of ClampNanToLow; CVTTPS2DQ truncates like the scalar conversion; IEEE mul/add/div round identically).
// Lanes a vector path cannot take (7e3 and fp16 denormals) are encoded by the scalar codec. SSE2 is part of
// the x86-64 baseline; other targets use the scalar codecs.
#pragma once

#include <cstdint>

#include "raster/limits.h"
#include "xenos_formats/fixed16.h"
#include "xenos_formats/float7e3.h"
#include "xenos_formats/hardware_unknowns.h"
#include "xenos_formats/unorm.h"
#include "xenos_formats/xenos_half.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#define XS_HAVE_SSE2 1
#else
#define XS_HAVE_SSE2 0
#endif

namespace xs::raster {

#if XS_HAVE_SSE2

// EncodeUnormF32MulAddTrunc for 4 lanes.
inline __m128i EncodeUnorm4(const float* v, int bits) {
  __m128 x = _mm_min_ps(_mm_max_ps(_mm_loadu_ps(v), _mm_setzero_ps()), _mm_set1_ps(1.0f));
  x = _mm_add_ps(_mm_mul_ps(x, _mm_set1_ps(static_cast<float>(formats::UnormMaxCode(bits)))),
                 _mm_set1_ps(0.5f));
  return _mm_cvttps_epi32(x);
}

// Float7e3 encode for 4 lanes: the normal path (>= 0.25) in vector form, denormal lanes by the scalar codec.
inline __m128i Encode7e34(const float* v, formats::Float7e3Rounding rounding) {
  const __m128 x =
      _mm_min_ps(_mm_max_ps(_mm_loadu_ps(v), _mm_setzero_ps()), _mm_set1_ps(formats::Float7e3::kMaxValue));
  const __m128i u = _mm_castps_si128(x);
  __m128i t = _mm_sub_epi32(u, _mm_set1_epi32(124 << 23));
  t = _mm_add_epi32(
      t, _mm_add_epi32(_mm_set1_epi32(0x7FFF), _mm_and_si128(_mm_srli_epi32(t, 16), _mm_set1_epi32(1))));
  __m128i code = _mm_and_si128(_mm_srli_epi32(t, 16), _mm_set1_epi32(0x3FF));
  const int denormal =
      _mm_movemask_ps(_mm_castsi128_ps(_mm_cmpgt_epi32(u, _mm_set1_epi32(0x3E800000 - 1)))) ^ 0xF;
  if (denormal != 0) {
    alignas(16) uint32_t lanes[4];
    _mm_store_si128(reinterpret_cast<__m128i*>(lanes), code);
    for (int k = 0; k < 4; ++k) {
      if (!((denormal >> k) & 1)) continue;
      lanes[k] = rounding == formats::Float7e3Rounding::kExactRne
                     ? formats::Float7e3::EncodeExactRne(v[k]).Bits()
                     : formats::Float7e3::EncodeXeniaShiftThenRne(v[k]).Bits();
    }
    code = _mm_load_si128(reinterpret_cast<const __m128i*>(lanes));
  }
  return code;
}

// Fixed16::EncodeRoundHalfAway for 4 lanes (16-bit codes in the low half of each lane).
inline __m128i EncodeFixed164(const float* v) {
  const __m128 x = _mm_loadu_ps(v);
  const __m128 is_number = _mm_cmpord_ps(x, x);
  const __m128 clamped = _mm_min_ps(_mm_max_ps(x, _mm_set1_ps(-formats::Fixed16::kMaxValue)),
                                    _mm_set1_ps(formats::Fixed16::kMaxValue));
  const __m128 scaled = _mm_mul_ps(clamped, _mm_set1_ps(formats::Fixed16::kScale));
  const __m128 negative = _mm_cmplt_ps(scaled, _mm_setzero_ps());
  const __m128 half = _mm_set1_ps(0.5f);
  const __m128 biased = _mm_or_ps(_mm_and_ps(negative, _mm_sub_ps(scaled, half)),
                                  _mm_andnot_ps(negative, _mm_add_ps(scaled, half)));
  const __m128i n = _mm_and_si128(_mm_cvttps_epi32(biased), _mm_set1_epi32(0xFFFF));
  return _mm_and_si128(n, _mm_castps_si128(is_number));
}

// XenosHalf::Encode for 4 lanes: normal results in vector form; NaN, overflow and values that round to a
// signed zero by rule; lanes in the fp16 denormal range by the scalar codec.
inline __m128i EncodeHalf4(const float* v, formats::Fp16Range range, formats::Fp16Rounding rounding) {
  const uint32_t max_bits = formats::F32Bits(formats::XenosHalf::RangeMax(range));
  const uint32_t max_code =
      formats::XenosHalf::Encode(formats::XenosHalf::RangeMax(range), range, rounding).Bits();
  const bool rne = rounding == formats::Fp16Rounding::kNearestEven;
  const __m128i u = _mm_castps_si128(_mm_loadu_ps(v));
  const __m128i sign16 = _mm_and_si128(_mm_srli_epi32(u, 16), _mm_set1_epi32(0x8000));
  const __m128i a = _mm_and_si128(u, _mm_set1_epi32(0x7FFFFFFF));
  __m128i t = _mm_sub_epi32(a, _mm_set1_epi32(112 << 23));
  if (rne) {
    t = _mm_add_epi32(
        t, _mm_add_epi32(_mm_set1_epi32(0x0FFF), _mm_and_si128(_mm_srli_epi32(t, 13), _mm_set1_epi32(1))));
  }
  __m128i result = _mm_or_si128(sign16, _mm_srli_epi32(t, 13));
  const __m128i over = _mm_cmpgt_epi32(a, _mm_set1_epi32(static_cast<int32_t>(max_bits)));
  const __m128i is_nan = _mm_cmpgt_epi32(a, _mm_set1_epi32(0x7F800000));
  const __m128i is_tiny =
      _mm_cmplt_epi32(a, _mm_set1_epi32(0x33000000));  // < 2^-25: a signed zero either way
  result =
      _mm_or_si128(_mm_andnot_si128(over, result),
                   _mm_and_si128(over, _mm_or_si128(sign16, _mm_set1_epi32(static_cast<int32_t>(max_code)))));
  result = _mm_andnot_si128(is_nan, result);
  result = _mm_or_si128(_mm_andnot_si128(is_tiny, result), _mm_and_si128(is_tiny, sign16));
  const __m128i normal = _mm_cmpgt_epi32(a, _mm_set1_epi32(0x38800000 - 1));
  const int scalar = _mm_movemask_ps(_mm_castsi128_ps(_mm_or_si128(is_tiny, normal))) ^ 0xF;
  if (scalar != 0) {
    alignas(16) uint32_t lanes[4];
    _mm_store_si128(reinterpret_cast<__m128i*>(lanes), result);
    for (int k = 0; k < 4; ++k)
      if ((scalar >> k) & 1) lanes[k] = formats::XenosHalf::Encode(v[k], range, rounding).Bits();
    result = _mm_load_si128(reinterpret_cast<const __m128i*>(lanes));
  }
  return result;
}

#endif  // XS_HAVE_SSE2

}  // namespace xs::raster
