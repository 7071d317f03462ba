// The out-of-line rules of sampler.h: deterministic log2 and cube-face selection.
#include "raster/sampler.h"

#include <array>
#include <bit>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace xs::raster {

double Log2Deterministic(double x) {
  // x = m * 2^e, m in [1, 2), from the bit pattern (x is positive, finite and normal: every binary32 is a
  // normal double).
  const auto bits = std::bit_cast<uint64_t>(x);
  int exponent = static_cast<int>((bits >> 52) & 0x7FFu) - 1023;
  double m = std::bit_cast<double>((bits & 0x000FFFFFFFFFFFFFull) | 0x3FF0000000000000ull);
  if (m > 1.4142135623730951) {  // sqrt(2): keep m in [sqrt(1/2), sqrt(2)) so |s| stays small
    m *= 0.5;
    ++exponent;
  }
  const double s = (m - 1.0) / (m + 1.0);
  const double s2 = s * s;
  double series = 1.0 / 23.0;
  for (int k = 10; k >= 0; --k) series = series * s2 + 1.0 / static_cast<double>(2 * k + 1);
  const double ln_m = 2.0 * s * series;
  constexpr double kInvLn2 = 1.4426950408889634;  // 1 / ln 2 rounded to double
  return static_cast<double>(exponent) + ln_m * kInvLn2;
}

float LodFromRhoSquared(float rho_squared) {
  if (formats::F32IsNan(rho_squared)) return rho_squared;
  if (!(rho_squared > 0.0f)) return -formats::F32FromBits(formats::kF32PositiveInfinityBits);
  if (formats::F32Bits(rho_squared) == formats::kF32PositiveInfinityBits) return rho_squared;
  return static_cast<float>(0.5 * Log2Deterministic(static_cast<double>(rho_squared)));
}

namespace {
constexpr double kSqrt2 = 1.4142135623730951;
constexpr double kInvLn2 = 1.4426950408889634;  // 1 / ln 2 rounded to double
// The series coefficients 1 / (2k + 1), k = 0 .. 11, each one correctly rounded division.
constexpr std::array<double, 12> kAtanhSeries = {1.0 / 1.0,  1.0 / 3.0,  1.0 / 5.0,  1.0 / 7.0,
                                                 1.0 / 9.0,  1.0 / 11.0, 1.0 / 13.0, 1.0 / 15.0,
                                                 1.0 / 17.0, 1.0 / 19.0, 1.0 / 21.0, 1.0 / 23.0};
}  // namespace

void LodFromRhoSquared4(const float rho_squared[4], float lod[4]) {
#if defined(__SSE2__)
  // Log2Deterministic on two lanes per register, operation for operation; lanes that LodFromRhoSquared
  // answers without the logarithm (NaN, <= 0, +Inf) are then taken from it.
  const __m128i exponent_mask = _mm_set1_epi64x(0x7FF);
  const __m128i mantissa_mask = _mm_set1_epi64x(0x000FFFFFFFFFFFFFll);
  const __m128i one_bits = _mm_set1_epi64x(0x3FF0000000000000ll);
  for (int pair = 0; pair < 4; pair += 2) {
    const __m128d x =
        _mm_cvtps_pd(_mm_castsi128_ps(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(rho_squared + pair))));
    const __m128i bits = _mm_castpd_si128(x);
    const __m128i biased = _mm_and_si128(_mm_srli_epi64(bits, 52), exponent_mask);
    __m128d exponent = _mm_sub_pd(_mm_cvtepi32_pd(_mm_shuffle_epi32(biased, _MM_SHUFFLE(2, 0, 2, 0))),
                                  _mm_set1_pd(1023.0));  // exact: small integers
    __m128d m = _mm_castsi128_pd(_mm_or_si128(_mm_and_si128(bits, mantissa_mask), one_bits));
    const __m128d above = _mm_cmpgt_pd(m, _mm_set1_pd(kSqrt2));
    m = _mm_or_pd(_mm_and_pd(above, _mm_mul_pd(m, _mm_set1_pd(0.5))), _mm_andnot_pd(above, m));
    exponent = _mm_add_pd(exponent, _mm_and_pd(above, _mm_set1_pd(1.0)));  // + 0.0 elsewhere: exact
    const __m128d one = _mm_set1_pd(1.0);
    const __m128d s = _mm_div_pd(_mm_sub_pd(m, one), _mm_add_pd(m, one));
    const __m128d s2 = _mm_mul_pd(s, s);
    __m128d series = _mm_set1_pd(kAtanhSeries[11]);
    for (int k = 10; k >= 0; --k) series = _mm_add_pd(_mm_mul_pd(series, s2), _mm_set1_pd(kAtanhSeries[k]));
    const __m128d ln_m = _mm_mul_pd(_mm_mul_pd(_mm_set1_pd(2.0), s), series);
    const __m128d log2 = _mm_add_pd(exponent, _mm_mul_pd(ln_m, _mm_set1_pd(kInvLn2)));
    const __m128 result = _mm_cvtpd_ps(_mm_mul_pd(_mm_set1_pd(0.5), log2));
    _mm_storel_pi(reinterpret_cast<__m64*>(lod + pair), result);
  }
  for (int lane = 0; lane < 4; ++lane) {
    const float r = rho_squared[lane];
    if (formats::F32IsNan(r) || !(r > 0.0f) || formats::F32Bits(r) == formats::kF32PositiveInfinityBits)
      lod[lane] = LodFromRhoSquared(r);
  }
#else
  for (int lane = 0; lane < 4; ++lane) lod[lane] = LodFromRhoSquared(rho_squared[lane]);
#endif
}

CubeFaceCoord SelectCubeFace(float x, float y, float z) {
  const float ax = x < 0.0f ? -x : x, ay = y < 0.0f ? -y : y, az = z < 0.0f ? -z : z;
  CubeFaceCoord c;
  float ma;
  if (az >= ax && az >= ay) {
    c.major_axis = 2;
    ma = z;
    const bool negative = z < 0.0f;
    c.face = negative ? CubeFace::kNegativeZ : CubeFace::kPositiveZ;
    c.s_axis = 0, c.s_sign = negative ? -1.0f : 1.0f;  // +Z: sc = +x; -Z: sc = -x
    c.t_axis = 1, c.t_sign = -1.0f;                    // tc = -y
  } else if (ay >= ax) {
    c.major_axis = 1;
    ma = y;
    const bool negative = y < 0.0f;
    c.face = negative ? CubeFace::kNegativeY : CubeFace::kPositiveY;
    c.s_axis = 0, c.s_sign = 1.0f;                     // sc = +x
    c.t_axis = 2, c.t_sign = negative ? -1.0f : 1.0f;  // +Y: tc = +z; -Y: tc = -z
  } else {
    c.major_axis = 0;
    ma = x;
    const bool negative = x < 0.0f;
    c.face = negative ? CubeFace::kNegativeX : CubeFace::kPositiveX;
    c.s_axis = 2, c.s_sign = negative ? 1.0f : -1.0f;  // +X: sc = -z; -X: sc = +z
    c.t_axis = 1, c.t_sign = -1.0f;                    // tc = -y
  }
  const float abs_ma = ma < 0.0f ? -ma : ma;
  if (!(abs_ma > 0.0f) || formats::F32Bits(abs_ma) == formats::kF32PositiveInfinityBits)
    return c;  // centre: u = v = 0.5
  const float dir[3] = {x, y, z};
  const float sc = c.s_sign * dir[c.s_axis];
  const float tc = c.t_sign * dir[c.t_axis];
  c.u = (sc / abs_ma + 1.0f) * 0.5f;
  c.v = (tc / abs_ma + 1.0f) * 0.5f;
  return c;
}

}  // namespace xs::raster
