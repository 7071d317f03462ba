// Halo 3's SH light maps (docs/evidence/halo3.md §7; Hu, "Lightmap compression in Halo 3", GDC 2008 [HU08]):
// what one texel stores, how it is evaluated, and the "bpp16_luvw" decode of the compressed form.
// Owns: the two texel layouts — the early full-float 9-coefficient RGB texel (lightmap_sampling_old.fx) and
// the shipped "linear SH (4 × RGB) + RGB dominant-light intensity" texel, whose dominant direction is not
// stored but derived from the linear SH (lightmap_sampling.fx) — their exit radiance at a normal, building a
// shipped texel from 9 coefficients, the luvw decode of two DXT5 texels (and a suggested texel-pair encoder),
// and sampling a compressed light map through raster's texture unit.
// Does not own: the SH math (sh_basis.h, sh_irradiance.h, sh_dominant_light.h), DXT5 blocks
// (xenos_formats/texture_blocks.h), filtering (raster/texture.h), baking and compressing light maps (bake/).
// Coefficients are CS-phase (sh_basis.h). "Exit radiance" is the white Lambertian E/π, Halo's "diffuse".
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include <glm/glm.hpp>

#include "raster/sampler.h"
#include "raster/texture.h"
#include "shaders_cpp/math/sh_basis.h"
#include "shaders_cpp/math/sh_dominant_light.h"
#include "shaders_cpp/math/sh_irradiance.h"
#include "xenos_formats/texture_blocks.h"

namespace xs::shaders {

// --- Texel layouts
// ------------------------------------------------------------------------------------------------

// Early layout: 9 coefficients × RGB, one FP16 RGBA texel per coefficient uncompressed, or 18 DXT5 slices.
template <typename T>
struct LightmapTexelSh9T {
  ShRgb9T<T> coefficients{};
};
using LightmapTexelSh9 = LightmapTexelSh9T<double>;
using LightmapTexelSh9f = LightmapTexelSh9T<float>;

// Shipped layout ([HU08] "5*3 float values"; Sloan on gdalgorithms, 2010): linear SH and the RGB intensity of
// the dominant light, 8 + 2 DXT5 slices. The direction is DominantLightDirection(linear) (Rec.709 luminance
// weights of the band-1 vectors, normalised), recomputed at every sample.
template <typename T>
struct LightmapTexelLinearDominantT {
  ShRgb4T<T> linear{};
  ShVec3T<T> dominant_intensity{0, 0, 0};
};
using LightmapTexelLinearDominant = LightmapTexelLinearDominantT<double>;
using LightmapTexelLinearDominantf = LightmapTexelLinearDominantT<float>;

// --- Evaluation
// ------------------------------------------------------------------------------------------------

// Early layout: the full RH01 irradiance divided by π (Halo's ravi_order_3).
template <typename T>
ShVec3T<T> LightmapExitRadiance(const LightmapTexelSh9T<T>& texel, const ShVec3T<T>& n) {
  return LambertianExitRadiance(IrradianceZonal(texel.coefficients, n));
}

// The direction of a shipped texel's light, from its linear SH (docs/evidence/halo3.md §3.1;
// lightmap_sampling.fx).
template <typename T>
ShVec3T<T> LightmapDominantDirection(const LightmapTexelLinearDominantT<T>& texel) {
  return DominantLightDirection(texel.linear);
}

// How the dominant light is added back after it is subtracted from the linear SH.
enum class DominantLightAddBack : uint8_t {
  // Halo's ravi_order_2_with_dominant_light: max(n·d, 0)·I·0.281 (docs/evidence/halo3.md §3.3; exact would be
  // 1/π).
  kHalo,
  // The talk's exact clamped cosine, max(n·d, 0)·I/π.
  kClampedCosine,
  // The light's own order-2 SH irradiance, I·Σ Â_l y_i(d) y_i(n)/π: what a 9-coefficient texel of the same
  // light gives, so this mode isolates the loss of the shipped layout (ours, for comparisons; not Halo's).
  kShQuadratic,
};

// Shipped layout: subtract I·y(d) from the linear SH, evaluate the remainder's l <= 1 irradiance / π, add the
// light back per `add_back`. kHalo is exactly HaloLinearShWithDominantLightExitRadiance (Halo's printed
// constants 0.2820948, 0.4886025 in the subtraction); the other modes subtract the exact y(d).
template <typename T>
ShVec3T<T> LightmapExitRadiance(const LightmapTexelLinearDominantT<T>& texel, const ShVec3T<T>& n,
                                DominantLightAddBack add_back = DominantLightAddBack::kHalo) {
  const ShVec3T<T> d = LightmapDominantDirection(texel);
  const ShVec3T<T>& intensity = texel.dominant_intensity;
  if (add_back == DominantLightAddBack::kHalo) {
    return HaloLinearShWithDominantLightExitRadiance(texel.linear, d, intensity, n);
  }
  const ShRgb4T<T> remainder = SubtractDirectionalLight(texel.linear, d, intensity);
  const ShVec3T<T> remainder_irradiance = IrradianceLinearZonal(remainder, n);
  if (add_back == DominantLightAddBack::kClampedCosine) {
    const T cosine = std::max(glm::dot(n, d), T(0));
    return LambertianExitRadiance(remainder_irradiance + cosine * intensity);
  }
  return LambertianExitRadiance(remainder_irradiance +
                                IrradianceZonal(ShProjectDirectionalLight(d, intensity), n));
}

// A shipped texel from a 9-coefficient one: the linear SH are kept, d = DominantLightDirection of them, and
// the intensity is the talk's least squares over all 9, c = Σλ_i y_i(d)/Σ y_i(d)² (exact for one directional
// light). What Halo's baker chose is not public.
template <typename T>
LightmapTexelLinearDominantT<T> LightmapTexelLinearDominantFromSh9(const LightmapTexelSh9T<T>& texel) {
  LightmapTexelLinearDominantT<T> out;
  out.linear = ShLinearPart(texel.coefficients);
  out.dominant_intensity =
      DominantLightIntensityLeastSquares(texel.coefficients, DominantLightDirection(out.linear));
  return out;
}

// --- Compressed form: two DXT5 texels per coefficient vector ("bpp16_luvw", lightmap_sampling.fx)
// ------------------------------------------------------------------------------------------------
// Texels A and B are the fetched float4s (codes / 255, components r, g, b, a). Luminance L = A.a·B.a·r_k
// (a 16-bit product of two 8-bit interpolated alphas), chroma u = A.rgb + B.rgb in [0, 2], coefficient
// (2u − 2)·L in [−2L, 2L] per channel: "luminance × signed normalised chroma". Halo's operation order:
// (A.a·B.a)·r, then (u·2 − 2)·L. docs/evidence/halo3.md §9 row 22: A = (0.5, 0.75, 0.25, 0.5), B = (0.5, 0.5,
// 0.5, 0.8), r = 4 -> L = 1.6, 2u − 2 = (0, 0.5, −0.5), coefficient (0, 0.8, −0.8).
template <typename T>
T LuvwLuminance(T a_alpha, T b_alpha, T range) {
  return (a_alpha * b_alpha) * range;
}
template <typename T>
ShVec3T<T> LuvwSignedChroma(const ShVec3T<T>& a_rgb, const ShVec3T<T>& b_rgb) {
  return (a_rgb + b_rgb) * T(2) - T(2);
}
template <typename T>
ShVec3T<T> DecodeLuvw(const glm::vec<4, T, glm::defaultp>& a, const glm::vec<4, T, glm::defaultp>& b,
                      T range) {
  const T luminance = LuvwLuminance(a.a, b.a, range);
  return LuvwSignedChroma(ShVec3T<T>(a), ShVec3T<T>(b)) * luminance;
}

// --- Texel-pair encoder (a suggestion: the sources do not give Halo's; docs/evidence/halo3.md §7 "Encoding")
// ------------------------------------------------------------------------------------------------
// L = max_c |c_c|/2 (so one channel's chroma reaches ±2 and the chroma range is used in full), both alphas
// sqrt(L/r) (in [0, 1] while L <= r, i.e. max|c| <= 2r; larger inputs saturate), chroma u = c/(2L) + 1
// split evenly, A.rgb = B.rgb = u/2. A zero vector encodes as L = 0, u = 1.
// Unquantised, DecodeLuvw(EncodeLuvw(c)) = c up to rounding. With `quantise`, A is snapped to the values a
// DXT5 endpoint decodes to (5:6:5 codes expanded by bit replication, Expand5To8/Expand6To8, over 255; alpha
// codes / 255) and B is chosen to cancel A's error (B.rgb = nearest(u − A.rgb), B.a = nearest(L/(r·A.a)),
// A.a rounded up), which the two-texel sum and product allow. A DXT5 block compressor (bake/) adds the error
// of fitting 16 texels to one palette on top.
template <typename T>
struct LuvwTexelPairT {
  glm::vec<4, T, glm::defaultp> a{0, 0, 0, 0};
  glm::vec<4, T, glm::defaultp> b{0, 0, 0, 0};
};

// The value nearest to v in [0, 1] that an endpoint of `bits` (5, 6 or 8) bits decodes to; ties go up.
template <typename T>
T SnapToDxtEndpoint(T v, int bits) {
  const uint32_t max_code = (1u << bits) - 1u;
  const auto decoded = [&](uint32_t code) {
    const uint32_t c8 =
        bits == 5 ? formats::Expand5To8(code) : (bits == 6 ? formats::Expand6To8(code) : code);
    return T(c8) / T(255);
  };
  const T clamped = std::clamp(v, T(0), T(1));
  const auto guess = static_cast<uint32_t>(std::round(clamped * T(max_code)));
  T best = decoded(guess);
  for (const uint32_t code : {guess == 0 ? 0u : guess - 1u, std::min(guess + 1u, max_code)}) {
    const T candidate = decoded(code);
    const T gap = std::fabs(candidate - clamped), best_gap = std::fabs(best - clamped);
    if (gap < best_gap || (gap == best_gap && candidate > best)) best = candidate;
  }
  return best;
}

template <typename T>
LuvwTexelPairT<T> EncodeLuvw(const ShVec3T<T>& c, T range, bool quantise) {
  const T half_max = std::max(std::max(std::fabs(c.r), std::fabs(c.g)), std::fabs(c.b)) / T(2);
  LuvwTexelPairT<T> out;
  ShVec3T<T> u(1, 1, 1);
  if (half_max > T(0)) u = c / (T(2) * half_max) + T(1);
  const T alpha = std::clamp(std::sqrt(half_max / range), T(0), T(1));
  if (!quantise) {
    out.a = glm::vec<4, T, glm::defaultp>(u / T(2), alpha);
    out.b = out.a;
    return out;
  }
  constexpr int kBits[3] = {5, 6, 5};
  for (int k = 0; k < 3; ++k) {
    out.a[k] = SnapToDxtEndpoint(u[k] / T(2), kBits[k]);
    out.b[k] = SnapToDxtEndpoint(u[k] - out.a[k], kBits[k]);
  }
  out.a.a = std::min(std::ceil(alpha * T(255)) / T(255), T(1));
  out.b.a = out.a.a > T(0) ? SnapToDxtEndpoint(half_max / (range * out.a.a), 8) : T(0);
  return out;
}

// One coefficient vector from two k_DXT4_5 textures at (u, v) and an explicit LOD. Like Halo, the texture
// unit FILTERS the DXT texels (bilinear, mips, per `sampler`) and the decode runs on the filtered A and B.
// The decode is not linear (A.a·B.a), so this differs from filtering decoded coefficients except at texel
// centres and where the alphas are constant.
glm::vec3 SampleLuvwCoefficient(const raster::Texture& a, const raster::Texture& b,
                                const raster::SamplerState& sampler, float u, float v, float lod,
                                float range);

// A compressed shipped light map: texture pairs (A, B) for the 4 linear coefficients and for the dominant
// intensity — Halo's slices 0..7 of lightprobe_texture_array and 0..1 of dominant_light_intensity_map — and
// the 5 range constants (p_lightmap_compress_constant_0.xyz, _1.xy). The intensity uses the same decode.
struct CompressedLightmapLinearDominant {
  std::array<const raster::Texture*, 4> linear_a{};
  std::array<const raster::Texture*, 4> linear_b{};
  const raster::Texture* intensity_a = nullptr;
  const raster::Texture* intensity_b = nullptr;
  std::array<float, 5> range{};  // 0..3: linear coefficients, 4: intensity
};

// All five decoded vectors at (u, v, lod), each sampled and decoded by SampleLuvwCoefficient.
LightmapTexelLinearDominantf SampleLightmapLinearDominant(const CompressedLightmapLinearDominant& map,
                                                          const raster::SamplerState& sampler, float u,
                                                          float v, float lod);

}  // namespace xs::shaders
