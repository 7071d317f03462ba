// Helpers shared by the resolve tests (resolve_test.cpp, resolve_format_test.cpp, resolve_raw_test.cpp):
// surfaces filled from a function, resolve parameters, and the literal value rules of docs/evidence/xenos.md
// (§1.2 7e3 decode, §2 unorm packing) the expected values are computed from. Test-only.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>

#include "raster/resolve.h"

namespace xs::raster::resolve_test {

inline uint32_t Bits(float f) {
  uint32_t u;
  std::memcpy(&u, &f, 4);
  return u;
}
inline float FromBits(uint32_t u) {
  float f;
  std::memcpy(&f, &u, 4);
  return f;
}

// A colour surface whose dword `word` of sample `s` at (x, y) is fill(x, y, s, word).
inline SurfaceImage MakeSurface(formats::ColorFormat format, uint32_t w, uint32_t h, uint32_t samples,
                                const std::function<uint32_t(uint32_t, uint32_t, uint32_t, uint32_t)>& fill) {
  SurfaceImage s;
  s.color_format = format;
  s.width_px = w;
  s.height_px = h;
  s.samples = samples;
  s.words_per_sample =
      (format == formats::ColorFormat::k_16_16_16_16 || format == formats::ColorFormat::k_16_16_16_16_FLOAT ||
       format == formats::ColorFormat::k_32_32_FLOAT)
          ? 2u
          : 1u;
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < w; ++x)
      for (uint32_t k = 0; k < samples; ++k)
        for (uint32_t word = 0; word < s.words_per_sample; ++word) s.words.push_back(fill(x, y, k, word));
  return s;
}

inline SurfaceImage MakeDepthSurface(formats::DepthFormat format, uint32_t w, uint32_t h, uint32_t samples,
                                     const std::function<uint32_t(uint32_t, uint32_t, uint32_t)>& fill) {
  SurfaceImage s;
  s.is_depth = true;
  s.depth_format = format;
  s.width_px = w;
  s.height_px = h;
  s.samples = samples;
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < w; ++x)
      for (uint32_t k = 0; k < samples; ++k) s.words.push_back(fill(x, y, k));
  return s;
}

inline ResolveParams Params(CopyDestFormat dest, PixelRect rect,
                            CopySampleSelect select = CopySampleSelect::k0, int32_t bias = 0) {
  ResolveParams p;
  p.dest_format = dest;
  p.rect = rect;
  p.sample_select = select;
  p.exp_bias = bias;
  return p;
}

inline ResolvedImage MustResolve(const SurfaceImage& s, const ResolveParams& p,
                                 const ResolveOptions& o = {}) {
  core::Expected<ResolvedImage> r = Resolve(s, p, o);
  if (!r) ADD_FAILURE() << r.error().message;
  return r ? *r : ResolvedImage{};
}

// docs/evidence/xenos.md §2: unorm pack trunc(sat(x) * (2^n - 1) + 0.5) as f32 operations.
inline uint32_t Unorm(float x, int bits) {
  const float sat = x > 0.0f ? (x < 1.0f ? x : 1.0f) : 0.0f;
  const auto scale = static_cast<float>((1u << bits) - 1u);
  return static_cast<uint32_t>(sat * scale + 0.5f);
}

// docs/evidence/xenos.md §1.2, literally: e == 0: m / 512; else 2^(e-3) * (1 + m/128).
inline double Float7e3Value(uint32_t code) {
  const uint32_t e = (code >> 7) & 7u, m = code & 0x7Fu;
  return e == 0 ? m / 512.0 : std::ldexp(1.0 + m / 128.0, static_cast<int>(e) - 3);
}

// IEEE-layout fp16 value of a code whose exponent is below 31 (the only ones a 7e3 value can produce).
inline double HalfValue(uint32_t code) {
  const uint32_t e = (code >> 10) & 31u, m = code & 0x3FFu;
  const double magnitude =
      e == 0 ? std::ldexp(m, -24) : std::ldexp(1.0 + m / 1024.0, static_cast<int>(e) - 15);
  return (code & 0x8000u) ? -magnitude : magnitude;
}

inline constexpr PixelRect kRect8{0, 0, 8, 8};

}  // namespace xs::raster::resolve_test
