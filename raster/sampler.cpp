// The out-of-line rules of sampler.h: deterministic log2, mip-level selection, cube-face selection.
#include "raster/sampler.h"

#include <bit>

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

MipSelection SelectMipLevels(const SamplerState& sampler, float lod, uint32_t level_count) {
  float total = lod + sampler.lod_bias;
  if (formats::F32IsNan(total)) total = 0.0f;
  if (sampler.model.lod_fraction_bits > 0) {
    const auto scale = static_cast<float>(uint32_t{1} << sampler.model.lod_fraction_bits);
    const float scaled = total * scale;
    // Only finite values of moderate size are truncated; the clamps below handle the rest.
    if (scaled > -kMaxTexelCoordinate && scaled < kMaxTexelCoordinate) total = FloorF32(scaled) / scale;
  }
  if (total < sampler.min_lod) total = sampler.min_lod;
  if (total > sampler.max_lod) total = sampler.max_lod;
  MipSelection selection;
  selection.magnify = total <= 0.0f;  // decided before the clamp to the chain, as OpenGL's lambda <= 0
  const float last = static_cast<float>(level_count - 1u);
  if (total > last) total = last;
  if (total < 0.0f) total = 0.0f;
  switch (sampler.mip_filter) {
    case MipFilter::kBaseMap:
      break;
    case MipFilter::kPoint:
      selection.level0 = selection.level1 = static_cast<uint32_t>(FloorF32(total + 0.5f));
      break;
    case MipFilter::kLinear: {
      const float floor_lod = FloorF32(total);
      selection.level0 = static_cast<uint32_t>(floor_lod);
      selection.level1 = selection.level0 + 1u < level_count ? selection.level0 + 1u : selection.level0;
      selection.weight = selection.level1 == selection.level0 ? 0.0f : total - floor_lod;
      break;
    }
  }
  if (selection.level0 >= level_count) selection.level0 = selection.level1 = level_count - 1u;
  return selection;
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
