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

// EncodeUnormF32MulAddTrunc for 16 lanes.
inline void EncodeUnorm16Lanes(const float* v, int bits, uint32_t* code) {
  const __m128 zero = _mm_setzero_ps(), one = _mm_set1_ps(1.0f), half = _mm_set1_ps(0.5f);
  const __m128 scale = _mm_set1_ps(static_cast<float>(UnormMaxCode(bits)));
  for (int i = 0; i < kBlockLanes; i += 4) {
    __m128 x = _mm_loadu_ps(v + i);
    x = _mm_min_ps(_mm_max_ps(x, zero), one);
    x = _mm_add_ps(_mm_mul_ps(x, scale), half);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(code + i), _mm_cvttps_epi32(x));
  }
}

// Float7e3 encode for 16 lanes: the normal path (>= 0.25) in vector form, denormal lanes by the scalar codec.
inline void Encode7e316Lanes(const float* v, Float7e3Rounding rounding, uint32_t* code) {
  const __m128 zero = _mm_setzero_ps(), max = _mm_set1_ps(Float7e3::kMaxValue);
  const __m128i rebias = _mm_set1_epi32(124 << 23), round = _mm_set1_epi32(0x7FFF), one = _mm_set1_epi32(1);
  const __m128i mask10 = _mm_set1_epi32(0x3FF), min_normal = _mm_set1_epi32(0x3E800000 - 1);
  for (int i = 0; i < kBlockLanes; i += 4) {
    const __m128 x = _mm_min_ps(_mm_max_ps(_mm_loadu_ps(v + i), zero), max);
    const __m128i u = _mm_castps_si128(x);
    __m128i t = _mm_sub_epi32(u, rebias);
    t = _mm_add_epi32(t, _mm_add_epi32(round, _mm_and_si128(_mm_srli_epi32(t, 16), one)));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(code + i), _mm_and_si128(_mm_srli_epi32(t, 16), mask10));
    const int denormal = _mm_movemask_ps(_mm_castsi128_ps(_mm_cmpgt_epi32(u, min_normal))) ^ 0xF;
    if (denormal != 0) {
      for (int k = 0; k < 4; ++k) {
        if (!((denormal >> k) & 1)) continue;
        code[i + k] = rounding == Float7e3Rounding::kExactRne
                          ? Float7e3::EncodeExactRne(v[i + k]).Bits()
                          : Float7e3::EncodeXeniaShiftThenRne(v[i + k]).Bits();
      }
    }
  }
}

// Fixed16::EncodeRoundHalfAway for 16 lanes.
inline void EncodeFixed1616Lanes(const float* v, uint32_t* code) {
  const __m128 lo = _mm_set1_ps(-Fixed16::kMaxValue), hi = _mm_set1_ps(Fixed16::kMaxValue);
  const __m128 scale = _mm_set1_ps(Fixed16::kScale), half = _mm_set1_ps(0.5f), zero = _mm_setzero_ps();
  const __m128i mask16 = _mm_set1_epi32(0xFFFF);
  for (int i = 0; i < kBlockLanes; i += 4) {
    const __m128 x = _mm_loadu_ps(v + i);
    const __m128 is_number = _mm_cmpord_ps(x, x);
    const __m128 clamped = _mm_min_ps(_mm_max_ps(x, lo), hi);
    const __m128 scaled = _mm_mul_ps(clamped, scale);
    const __m128 negative = _mm_cmplt_ps(scaled, zero);
    const __m128 biased = _mm_or_ps(_mm_and_ps(negative, _mm_sub_ps(scaled, half)),
                                    _mm_andnot_ps(negative, _mm_add_ps(scaled, half)));
    const __m128i n = _mm_and_si128(_mm_cvttps_epi32(biased), mask16);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(code + i), _mm_and_si128(n, _mm_castps_si128(is_number)));
  }
}

// XenosHalf::Encode for 16 lanes: normal results in vector form; NaN, overflow, zero and tiny values by rule;
// lanes that round into the fp16 denormal range by the scalar codec.
inline void EncodeHalf16Lanes(const float* v, Fp16Range range, Fp16Rounding rounding, uint32_t* code) {
  const uint32_t max_bits = F32Bits(XenosHalf::RangeMax(range));
  const uint32_t max_code = XenosHalf::Encode(XenosHalf::RangeMax(range), range, rounding).Bits();
  const __m128i abs_mask = _mm_set1_epi32(0x7FFFFFFF), rebias = _mm_set1_epi32(112 << 23);
  const __m128i round = _mm_set1_epi32(rounding == Fp16Rounding::kNearestEven ? 0x0FFF : 0);
  const __m128i one = _mm_set1_epi32(rounding == Fp16Rounding::kNearestEven ? 1 : 0);
  const __m128i max_v = _mm_set1_epi32(static_cast<int32_t>(max_bits)), nan_v = _mm_set1_epi32(0x7F800000);
  const __m128i normal_min = _mm_set1_epi32(0x38800000 - 1), tiny = _mm_set1_epi32(0x33000000);
  const __m128i max_code_v = _mm_set1_epi32(static_cast<int32_t>(max_code));
  for (int i = 0; i < kBlockLanes; i += 4) {
    const __m128i u = _mm_castps_si128(_mm_loadu_ps(v + i));
    const __m128i sign16 = _mm_and_si128(_mm_srli_epi32(u, 16), _mm_set1_epi32(0x8000));
    const __m128i a = _mm_and_si128(u, abs_mask);
    __m128i t = _mm_sub_epi32(a, rebias);
    t = _mm_add_epi32(t, _mm_add_epi32(round, _mm_and_si128(_mm_srli_epi32(t, 13), one)));
    __m128i result = _mm_or_si128(sign16, _mm_srli_epi32(t, 13));
    const __m128i over = _mm_cmpgt_epi32(a, max_v);
    const __m128i is_nan = _mm_cmpgt_epi32(a, nan_v);
    const __m128i is_tiny = _mm_cmplt_epi32(a, tiny);  // rounds to a signed zero in both modes
    result =
        _mm_or_si128(_mm_andnot_si128(over, result), _mm_and_si128(over, _mm_or_si128(sign16, max_code_v)));
    result = _mm_andnot_si128(is_nan, result);
    result = _mm_or_si128(_mm_andnot_si128(is_tiny, result), _mm_and_si128(is_tiny, sign16));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(code + i), result);
    const __m128i denormal =
        _mm_andnot_si128(_mm_or_si128(is_tiny, _mm_cmpgt_epi32(a, normal_min)), _mm_set1_epi32(-1));
    const int scalar = _mm_movemask_ps(_mm_castsi128_ps(denormal));
    if (scalar != 0) {
      for (int k = 0; k < 4; ++k)
        if ((scalar >> k) & 1) code[i + k] = XenosHalf::Encode(v[i + k], range, rounding).Bits();
    }
  }
}

#endif  // XS_HAVE_SSE2

}  // namespace xs::raster
