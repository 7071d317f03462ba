// Sampler state and the pure arithmetic of the texture unit: texel addressing, sub-texel coordinates, the LOD
// of a 2x2 quad, mip-level selection and cube-face selection. Owns: SamplerState, the model settings for the
// sampler's unknown precision, and those constexpr rules. Does not own: texel decode (texture_format.h) or
// the texture and the filter itself (texture.h). Every rule is written as a fixed sequence of binary32
// operations (this module builds with -ffp-contract=off), so a result depends only on its inputs — never on
// call order or thread. Enumerator numbers follow Xenia src/xenia/gpu/xenos.h (TextureFilter, ClampMode,
// BorderColor).
#pragma once

#include <array>
#include <cstdint>
#include <optional>

#include "xenos_formats/f32_bits.h"

namespace xs::raster {

enum class TextureFilter : uint8_t { kPoint = 0, kLinear = 1 };
// xenos.h TextureFilter used as the mip filter; kBaseMap = "like OpenGL GL_NEAREST / GL_LINEAR without
// MIPMAP_*": no mips, always level 0.
enum class MipFilter : uint8_t { kPoint = 0, kLinear = 1, kBaseMap = 2 };

// xenos.h ClampMode. Not modelled: kClampToHalfway (4), kMirrorClampToHalfway (5), kMirrorClampToBorder (7).
enum class AddressMode : uint8_t {
  kRepeat = 0,             // wrap
  kMirroredRepeat = 1,     // mirror
  kClampToEdge = 2,        // clamp
  kMirrorClampToEdge = 3,  // mirror once
  kClampToBorder = 6,      // taps outside the level read the border colour
};

// xenos.h BorderColor: the fetch constant selects one of four fixed colours, not an arbitrary one.
// k_ABGR_Black = (0, 0, 0, 0), k_ABGR_White = (1, 1, 1, 1). The two YCbCr blacks (2, 3) are not modelled.
enum class BorderColor : uint8_t { k_ABGR_Black = 0, k_ABGR_White = 1 };
constexpr std::array<float, 4> BorderColorValue(BorderColor color) {
  return color == BorderColor::k_ABGR_White ? std::array<float, 4>{1, 1, 1, 1}
                                            : std::array<float, 4>{0, 0, 0, 0};
}

// Which lanes' differences give a lane's derivatives.
enum class QuadDerivatives : uint8_t {
  // lane i: ddx = lane[i | 1] - lane[i & ~1], ddy = lane[i | 2] - lane[i & ~2] (raster/shader.h's rule)
  kFine,
  kCoarse,  // every lane uses lane 0's: ddx = lane 1 - lane 0, ddy = lane 2 - lane 0 (one LOD per quad)
};

// What the texture unit's precision is on the console is [unknown] (docs/evidence/xenos.md §6.2: filtering
// precision and sub-texel bits unknown; Xenia relies on host filtering). Each setting is a named choice.
struct TextureUnitModel {
  // Default false: PWL gamma is applied to each texel before filtering (what a linearising sampler must do).
  // true: filter the gamma codes and linearise the result, as Xenia does ("likely should be before",
  // dxbc_shader_translator_fetch.cc; docs/evidence/xenos.md §2.1 last bullet).
  bool gamma_after_filter = false;
  // 0 (default): bilinear/trilinear weights are the full binary32 fraction. n > 0: weights are truncated to
  // multiples of 2^-n (a fixed-point filter with n fraction bits).
  int subtexel_bits = 0;
  // 0 (default): the LOD is the binary32 value. n > 0: the LOD (after bias) is truncated to multiples of
  // 2^-n.
  int lod_fraction_bits = 0;
  // Default kFine, matching the derivatives raster/shader.h gives shaders.
  QuadDerivatives derivatives = QuadDerivatives::kFine;
};

// Defaults are Direct3D 9's sampler defaults (point mag/min, no mips, wrap), except max_lod (all levels).
struct SamplerState {
  TextureFilter mag_filter = TextureFilter::kPoint;
  TextureFilter min_filter = TextureFilter::kPoint;
  MipFilter mip_filter = MipFilter::kBaseMap;
  AddressMode address_u = AddressMode::kRepeat;
  AddressMode address_v = AddressMode::kRepeat;
  AddressMode address_w = AddressMode::kRepeat;  // for 3D textures, which are not modelled; unused by 2D/cube
  std::array<float, 4> border_color{0, 0, 0, 0};  // BorderColorValue(...) for the console's choices
  float lod_bias = 0.0f;                          // added to every LOD (fetch constant + instruction bias)
  float min_lod = 0.0f;
  float max_lod = 1000.0f;  // also clamped to the last level
  TextureUnitModel model;
};

// --- Addressing
// ------------------------------------------------------------------------------------------------

// The level texel an integer texel index reads along one axis of size n >= 1, or nullopt for the border.
// Repeat: i mod n. Mirror: period 2n, the second half reversed. Mirror once: |i| mirrored around the texel
// boundary at 0 (i < 0 -> -1 - i), then clamped. Clamp: to [0, n - 1].
constexpr std::optional<uint32_t> AddressTexel(AddressMode mode, int32_t i, uint32_t n) {
  const auto size = static_cast<int64_t>(n);
  const int64_t index = i;
  switch (mode) {
    case AddressMode::kRepeat:
      return static_cast<uint32_t>(((index % size) + size) % size);
    case AddressMode::kMirroredRepeat: {
      const int64_t m = ((index % (2 * size)) + 2 * size) % (2 * size);
      return static_cast<uint32_t>(m < size ? m : 2 * size - 1 - m);
    }
    case AddressMode::kMirrorClampToEdge: {
      const int64_t m = index < 0 ? -1 - index : index;
      return static_cast<uint32_t>(m < size ? m : size - 1);
    }
    case AddressMode::kClampToEdge:
      return static_cast<uint32_t>(index < 0 ? 0 : (index < size ? index : size - 1));
    case AddressMode::kClampToBorder:
      if (index < 0 || index >= size) return std::nullopt;
      return static_cast<uint32_t>(index);
  }
  return 0u;
}

// Texel-space coordinates are clamped to +-2^24 (beyond it binary32 holds only integers; wrap results for
// coordinates that far out are not meaningful) and NaN becomes 0, so every coordinate maps to some texel.
inline constexpr float kMaxTexelCoordinate = 16777216.0f;
constexpr float SanitizeTexelCoordinate(float t) {
  if (formats::F32IsNan(t)) return 0.0f;
  return t < -kMaxTexelCoordinate ? -kMaxTexelCoordinate
                                  : (t > kMaxTexelCoordinate ? kMaxTexelCoordinate : t);
}
constexpr float FloorF32(float t) {  // exact for |t| <= 2^24
  const auto truncated = static_cast<float>(static_cast<int32_t>(t));
  return truncated > t ? truncated - 1.0f : truncated;
}

// Point sampling: texel floor(u * n) (u * n one binary32 multiply). Texel centres are at (i + 0.5) / n.
// Xenia notes host GPUs disagree near texel edges (1/256-texel fixed point, rounding_offset 1.5/1024 in
// dxbc_shader_translator_fetch.cc); here the product itself decides.
constexpr int32_t PointTexelIndex(float u, uint32_t n) {
  return static_cast<int32_t>(FloorF32(SanitizeTexelCoordinate(u * static_cast<float>(n))));
}

struct LinearTaps {
  int32_t i0 = 0;       // the lower tap; the upper is i0 + 1
  float weight = 0.0f;  // of the upper tap, in [0, 1)
};
// Linear filtering: t = u * n - 0.5 (two binary32 operations), i0 = floor(t), weight = t - i0 (exact), then
// truncated to multiples of 2^-subtexel_bits when subtexel_bits > 0 (exact).
constexpr LinearTaps LinearTexelTaps(float u, uint32_t n, int subtexel_bits) {
  const float t = SanitizeTexelCoordinate(u * static_cast<float>(n) - 0.5f);
  const float floor_t = FloorF32(t);
  float weight = t - floor_t;
  if (subtexel_bits > 0) {
    const auto scale = static_cast<float>(uint32_t{1} << subtexel_bits);
    weight = FloorF32(weight * scale) / scale;
  }
  return {static_cast<int32_t>(floor_t), weight};
}

// --- LOD
// -------------------------------------------------------------------------------------------------------

// log2 of a positive finite double with basic IEEE operations only (no libm, so identical on every machine):
// x = m * 2^e with m in [sqrt(1/2), sqrt(2)); ln m = 2 atanh(s), s = (m - 1) / (m + 1), |s| <= 0.1716, by the
// series 2 s (1 + s^2/3 + ... + s^22/23) in Horner form; result e + ln m * (1 / ln 2). Error < 1e-15.
double Log2Deterministic(double x);

// The LOD from the squared footprint rho^2: 0.5 * log2(rho^2) in double, rounded once to binary32.
// rho^2 <= 0 -> -Inf, +Inf -> +Inf, NaN -> NaN (SelectMipLevels maps a NaN LOD to 0).
float LodFromRhoSquared(float rho_squared);
// LodFromRhoSquared of four lanes, the same bits (the same double operations, two lanes per SSE2 register).
void LodFromRhoSquared4(const float rho_squared[4], float lod[4]);

// The squared footprint of one lane, the D3D-style maximum of the two derivative vectors' lengths in texels:
// rho^2 = max((du/dx W)^2 + (dv/dx H)^2, (du/dy W)^2 + (dv/dy H)^2), each product and sum one binary32
// operation in the order written; NaN if either length is NaN. LOD = log2(rho) = LodFromRhoSquared(rho^2).
// W, H are the base level's size. Xenos's LOD arithmetic and precision are [unknown].
constexpr float FootprintSquared(float du_dx, float dv_dx, float du_dy, float dv_dy, uint32_t width,
                                 uint32_t height) {
  const float w = static_cast<float>(width), h = static_cast<float>(height);
  const float ax = du_dx * w, bx = dv_dx * h, ay = du_dy * w, by = dv_dy * h;
  const float length_x = ax * ax + bx * bx;
  const float length_y = ay * ay + by * by;
  if (formats::F32IsNan(length_x) || formats::F32IsNan(length_y)) return formats::F32FromBits(0x7FC00000u);
  return length_x > length_y ? length_x : length_y;
}

// Lane index of the first and second element of each derivative in a quad (0 TL, 1 TR, 2 BL, 3 BR).
struct QuadDerivativeLanes {
  int x0, x1, y0, y1;
};
constexpr QuadDerivativeLanes DerivativeLanes(QuadDerivatives mode, int lane) {
  if (mode == QuadDerivatives::kCoarse) return {0, 1, 0, 2};
  return {lane & ~1, lane | 1, lane & ~2, lane | 2};
}

// The levels a LOD reads. lod_total = lod + lod_bias; NaN -> 0; truncated to 2^-lod_fraction_bits if set;
// clamped to [min_lod, max_lod]; magnification iff that LOD <= 0 (then mag_filter, else min_filter; so a
// one-level texture seen minified uses min_filter, as OpenGL's lambda test); then clamped to the chain
// [0, level_count - 1]. Mip point: level floor(lod + 0.5). Mip linear: floor(lod) and the next,
// weight lod - floor(lod) (0 at the last level). kBaseMap: level 0.
struct MipSelection {
  bool magnify = true;
  uint32_t level0 = 0;
  uint32_t level1 = 0;
  float weight = 0.0f;  // of level1
};
inline MipSelection SelectMipLevels(const SamplerState& sampler, float lod, uint32_t level_count) {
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

// --- Cube faces
// ------------------------------------------------------------------------------------------------

// D3DCUBEMAP_FACES order, as the Xenos `cube` instruction's FaceID (Xenia ucode.h).
enum class CubeFace : uint8_t { kPositiveX = 0, kNegativeX, kPositiveY, kNegativeY, kPositiveZ, kNegativeZ };

struct CubeFaceCoord {
  CubeFace face = CubeFace::kPositiveX;
  int major_axis = 0;  // 0 x, 1 y, 2 z
  int s_axis = 0, t_axis = 0;
  float s_sign = 1.0f, t_sign = 1.0f;  // sc = s_sign * dir[s_axis], tc = t_sign * dir[t_axis]
  float u = 0.5f, v = 0.5f;            // face coordinates in [0, 1]
};

// Face by major axis, as D3D / OpenGL: ma = the component of largest magnitude; (sc, tc) per face from the
// OpenGL cube-map table (identical to D3D's layout): +X (-z, -y), -X (+z, -y), +Y (+x, +z), -Y (+x, -z),
// +Z (+x, -y), -Z (-x, -y); u = (sc / |ma| + 1) * 0.5, v = (tc / |ma| + 1) * 0.5 (division, add, multiply).
// Ties: z wins over y and x, y over x (|z| >= |x| && |z| >= |y| -> Z; else |y| >= |x| -> Y; else X); a
// component equal to -0.0 or positive selects the positive face. This tie rule is the model's choice — the
// Xenos `cube` instruction's is [unknown] and D3D/OpenGL leave ties to the implementation. A zero (or NaN)
// direction, or an infinite major component, gives the selected face's centre (u = v = 0.5).
CubeFaceCoord SelectCubeFace(float x, float y, float z);

}  // namespace xs::raster
