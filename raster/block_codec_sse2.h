// SSE2 forms of the hottest render-target channel encoders for 16 lanes: the fast path's twin of the
// xenos_formats codecs. Owns: only vector transcriptions whose every lane equals the scalar codec bit for bit
// (MAXPS/MINPS return their second operand for NaN and for equal operands, exactly the scalar `a > b ? a : b`
// rule of ClampNanToLow; CVTTPS2DQ truncates like the scalar conversion; IEEE mul/add/div round identically).
// Lanes a vector path cannot take (fp16 denormals) are encoded by the scalar codec. SSE2 is part of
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

// Float7e3 encode for 4 lanes, both roundings of float7e3.h, every lane in vector form. For the clamped x
// in [0, 0.25) (u < 0x3E800000, the 7e3 denormals; f32 denormals and zero included):
//  - EncodeXeniaShiftThenRne shifts the significand right by min(125 - e, 24) before rounding, i.e. it
//    rounds t = floor(x * 2^25) at bit 16 (x * 2^25 < 2^23 is exact in binary32 and CVTTPS2DQ floors it);
//  - EncodeExactRne is RNE(x * 2^9): x * 512 < 128 is exact, and adding then subtracting 2^23 rounds it to
//    an integer, ties to even (the binary32 spacing at 2^23 is 1).
// tests/raster/encode_lanes_test.cpp compares every lane with the scalar codec.
inline __m128i Encode7e34(const float* v, formats::Float7e3Rounding rounding) {
  const __m128 x =
      _mm_min_ps(_mm_max_ps(_mm_loadu_ps(v), _mm_setzero_ps()), _mm_set1_ps(formats::Float7e3::kMaxValue));
  const __m128i u = _mm_castps_si128(x);
  __m128i t = _mm_sub_epi32(u, _mm_set1_epi32(124 << 23));
  t = _mm_add_epi32(
      t, _mm_add_epi32(_mm_set1_epi32(0x7FFF), _mm_and_si128(_mm_srli_epi32(t, 16), _mm_set1_epi32(1))));
  __m128i code = _mm_and_si128(_mm_srli_epi32(t, 16), _mm_set1_epi32(0x3FF));
  const __m128i denormal = _mm_cmplt_epi32(u, _mm_set1_epi32(0x3E800000));  // u >= 0: x is clamped
  if (_mm_movemask_ps(_mm_castsi128_ps(denormal)) != 0) {
    __m128i small;
    if (rounding == formats::Float7e3Rounding::kExactRne) {
      const __m128 two23 = _mm_set1_ps(8388608.0f);
      small = _mm_cvttps_epi32(_mm_sub_ps(_mm_add_ps(_mm_mul_ps(x, _mm_set1_ps(512.0f)), two23), two23));
    } else {
      const __m128i f = _mm_cvttps_epi32(_mm_mul_ps(x, _mm_set1_ps(33554432.0f)));  // floor(x * 2^25)
      const __m128i r = _mm_add_epi32(
          f, _mm_add_epi32(_mm_set1_epi32(0x7FFF), _mm_and_si128(_mm_srli_epi32(f, 16), _mm_set1_epi32(1))));
      small = _mm_srli_epi32(r, 16);
    }
    code = _mm_or_si128(_mm_andnot_si128(denormal, code), _mm_and_si128(denormal, small));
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
