// One declarative table of what every render-target format is: size, channels, storage, value range and
// what the Xenos blender does with it. Owns: the table and its lookups. Does not own: the arithmetic
// (the codecs) or the EDRAM footprint (edram.h, which reads bytes_per_pixel from here).
// Sources: docs/evidence/xenos.md §2 table (Xenia pixel_formats.xesli, render_target_cache.cc
// GetPSIColorFormatInfo clamp ranges, xenos.h IsColorRenderTargetFormat64bpp / GetStorageColorFormat) and the
// XDK gpu_overview format list quoted on Beyond3D ("32bpp formats full rate; 64bpp half rate"; 7e3 "add-only
// at full rate, other modes at half-rate"; fp16/fp32 not blendable).
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

#include "xenos_formats/color_format.h"

namespace xs::formats {

// What a channel stores.
enum class ChannelKind : uint8_t { kNone, kUnorm, kPwlGamma8, kFloat7e3, kFixed16, kXenosHalf, kFloat32 };

// Throughput of the Xenos blender for a format: per blend operation class.
enum class BlendRate : uint8_t { kNotBlendable, kHalf, kFull };

// Formats that share storage with a base format but select another blend precision (xenos.h
// GetStorageColorFormat: "the same packing and meaning of values", differing in "blending precision
// modifiers").
enum class BlendPrecisionModifier : uint8_t { kNone, kAs10_10_10_10, kAs16_16_16_16 };

struct ChannelLayout {
  ChannelKind kind = ChannelKind::kNone;
  uint8_t bits = 0;
  uint8_t shift = 0;  // lowest bit inside its 32-bit word
  uint8_t word = 0;   // 0 = low dword, 1 = high dword (64bpp)
};

struct ColorFormatTraits {
  ColorFormat format;
  uint8_t bits_per_pixel;
  uint8_t channel_count;
  std::array<ChannelLayout, 4> channels;  // R, G, B, A; kNone where the format has no such channel
  ColorFormat storage_format;             // the format whose packing this one shares
  BlendRate blend_rate_add;               // additive blending (ONE/ONE, SRC_ALPHA/INV_SRC_ALPHA with add)
  BlendRate blend_rate_other;             // subtract, min, max
  BlendPrecisionModifier blend_precision;
  float rgb_min;  // representable range of the colour channels (fp16: the IEEE range policy, xenos_half.h)
  float rgb_max;
  std::string_view summary;

  constexpr uint32_t BytesPerPixel() const { return bits_per_pixel / 8u; }
  constexpr bool Is64bpp() const { return bits_per_pixel == 64; }
  constexpr bool Blendable() const { return blend_rate_add != BlendRate::kNotBlendable; }
};

namespace traits_detail {
constexpr ChannelLayout C(ChannelKind kind, int bits, int shift, int word = 0) {
  return {kind, static_cast<uint8_t>(bits), static_cast<uint8_t>(shift), static_cast<uint8_t>(word)};
}
constexpr ChannelLayout None() { return {}; }
using K = ChannelKind;
using F = ColorFormat;
using R = BlendRate;
using P = BlendPrecisionModifier;
constexpr float kF32Max = 3.40282347e38f;
}  // namespace traits_detail

// In kAllColorFormats order (static_asserted below).
inline constexpr std::array<ColorFormatTraits, kAllColorFormats.size()> kColorFormatTraits = [] {
  using namespace traits_detail;  // NOLINT: local shorthand for the table only
  return std::array<ColorFormatTraits, kAllColorFormats.size()>{{
      // clang-format off
      // format, bpp, channels, {R, G, B, A} layout, storage, blend rate add, other, precision, rgb min, max, summary
      {F::k_8_8_8_8,                         32, 4, {C(K::kUnorm, 8, 0), C(K::kUnorm, 8, 8), C(K::kUnorm, 8, 16), C(K::kUnorm, 8, 24)},                           F::k_8_8_8_8,           R::kFull,         R::kFull,         P::kNone,          0.0f,      1.0f,     "8-bit unorm RGBA"},
      {F::k_8_8_8_8_GAMMA,                   32, 4, {C(K::kPwlGamma8, 8, 0), C(K::kPwlGamma8, 8, 8), C(K::kPwlGamma8, 8, 16), C(K::kUnorm, 8, 24)},               F::k_8_8_8_8_GAMMA,     R::kFull,         R::kFull,         P::kNone,          0.0f,      1.0f,     "8-bit PWL gamma RGB, linear alpha; blends in linear"},
      {F::k_2_10_10_10,                      32, 4, {C(K::kUnorm, 10, 0), C(K::kUnorm, 10, 10), C(K::kUnorm, 10, 20), C(K::kUnorm, 2, 30)},                       F::k_2_10_10_10,        R::kFull,         R::kFull,         P::kNone,          0.0f,      1.0f,     "10-bit unorm RGB, 2-bit alpha"},
      {F::k_2_10_10_10_FLOAT,                32, 4, {C(K::kFloat7e3, 10, 0), C(K::kFloat7e3, 10, 10), C(K::kFloat7e3, 10, 20), C(K::kUnorm, 2, 30)},              F::k_2_10_10_10_FLOAT,  R::kFull,         R::kHalf,         P::kNone,          0.0f,      31.875f,  "7e3 float RGB, 2-bit alpha"},
      {F::k_16_16,                           32, 2, {C(K::kFixed16, 16, 0), C(K::kFixed16, 16, 16), None(), None()},                                              F::k_16_16,             R::kFull,         R::kFull,         P::kNone,          -32.0f,    32.0f,    "16-bit signed fixed RG, [-32, 32]"},
      {F::k_16_16_16_16,                     64, 4, {C(K::kFixed16, 16, 0), C(K::kFixed16, 16, 16), C(K::kFixed16, 16, 0, 1), C(K::kFixed16, 16, 16, 1)},         F::k_16_16_16_16,       R::kHalf,         R::kHalf,         P::kNone,          -32.0f,    32.0f,    "16-bit signed fixed RGBA, [-32, 32]"},
      {F::k_16_16_FLOAT,                     32, 2, {C(K::kXenosHalf, 16, 0), C(K::kXenosHalf, 16, 16), None(), None()},                                          F::k_16_16_FLOAT,       R::kNotBlendable, R::kNotBlendable, P::kNone,          -65504.0f, 65504.0f, "Xenos fp16 RG (no Inf/NaN); not blendable"},
      {F::k_16_16_16_16_FLOAT,               64, 4, {C(K::kXenosHalf, 16, 0), C(K::kXenosHalf, 16, 16), C(K::kXenosHalf, 16, 0, 1), C(K::kXenosHalf, 16, 16, 1)}, F::k_16_16_16_16_FLOAT, R::kNotBlendable, R::kNotBlendable, P::kNone,          -65504.0f, 65504.0f, "Xenos fp16 RGBA (no Inf/NaN); not blendable, half fill rate"},
      {F::k_2_10_10_10_AS_10_10_10_10,       32, 4, {C(K::kUnorm, 10, 0), C(K::kUnorm, 10, 10), C(K::kUnorm, 10, 20), C(K::kUnorm, 2, 30)},                       F::k_2_10_10_10,        R::kFull,         R::kFull,         P::kAs10_10_10_10, 0.0f,      1.0f,     "storage of 2_10_10_10 with a blend-precision modifier (semantics unknown)"},
      {F::k_2_10_10_10_FLOAT_AS_16_16_16_16, 32, 4, {C(K::kFloat7e3, 10, 0), C(K::kFloat7e3, 10, 10), C(K::kFloat7e3, 10, 20), C(K::kUnorm, 2, 30)},              F::k_2_10_10_10_FLOAT,  R::kHalf,         R::kHalf,         P::kAs16_16_16_16, 0.0f,      31.875f,  "storage of 7e3; 16-bit blend precision at half rate"},
      {F::k_32_FLOAT,                        32, 1, {C(K::kFloat32, 32, 0), None(), None(), None()},                                                              F::k_32_FLOAT,          R::kNotBlendable, R::kNotBlendable, P::kNone,          -kF32Max,  kF32Max,  "fp32 R; not blendable"},
      {F::k_32_32_FLOAT,                     64, 2, {C(K::kFloat32, 32, 0), C(K::kFloat32, 32, 0, 1), None(), None()},                                            F::k_32_32_FLOAT,       R::kNotBlendable, R::kNotBlendable, P::kNone,          -kF32Max,  kF32Max,  "fp32 RG; not blendable, half fill rate"},
      // clang-format on
  }};
}();

constexpr bool TraitsTableFollowsEnumOrder() {
  for (std::size_t i = 0; i < kAllColorFormats.size(); ++i) {
    if (kColorFormatTraits[i].format != kAllColorFormats[i]) return false;
    if (ColorFormatIndex(kAllColorFormats[i]) != i) return false;
  }
  return true;
}
static_assert(TraitsTableFollowsEnumOrder(),
              "kColorFormatTraits must have one row per ColorFormat, in order");

constexpr bool TraitsTableIsConsistent() {
  for (const ColorFormatTraits& t : kColorFormatTraits) {
    if (t.bits_per_pixel != 32 && t.bits_per_pixel != 64) return false;
    uint32_t bits = 0;
    for (const ChannelLayout& c : t.channels) bits += c.bits;
    if (bits != t.bits_per_pixel) return false;
    // Shared storage means the same packing.
    const ColorFormatTraits& base = kColorFormatTraits[ColorFormatIndex(t.storage_format)];
    if (base.bits_per_pixel != t.bits_per_pixel || base.storage_format != base.format) return false;
  }
  return true;
}
static_assert(TraitsTableIsConsistent(), "channel bits must add up to bits_per_pixel; storage must match");

constexpr const ColorFormatTraits& Traits(ColorFormat format) {
  return kColorFormatTraits[ColorFormatIndex(format)];
}

constexpr std::string_view BlendRateName(BlendRate rate) {
  switch (rate) {
    case BlendRate::kNotBlendable:
      return "none";
    case BlendRate::kHalf:
      return "half";
    case BlendRate::kFull:
      return "full";
  }
  return "?";
}

constexpr std::string_view ChannelKindName(ChannelKind kind) {
  switch (kind) {
    case ChannelKind::kNone:
      return "-";
    case ChannelKind::kUnorm:
      return "unorm";
    case ChannelKind::kPwlGamma8:
      return "pwl-gamma8";
    case ChannelKind::kFloat7e3:
      return "7e3";
    case ChannelKind::kFixed16:
      return "fixed16";
    case ChannelKind::kXenosHalf:
      return "f16";
    case ChannelKind::kFloat32:
      return "f32";
  }
  return "?";
}

constexpr std::string_view BlendPrecisionName(BlendPrecisionModifier modifier) {
  switch (modifier) {
    case BlendPrecisionModifier::kNone:
      return "format";
    case BlendPrecisionModifier::kAs10_10_10_10:
      return "as_10_10_10_10";
    case BlendPrecisionModifier::kAs16_16_16_16:
      return "as_16_16_16_16";
  }
  return "?";
}

// Depth formats: 32 bits per sample, (depth24 << 8) | stencil8 (docs/evidence/xenos.md §3).
struct DepthFormatTraits {
  DepthFormat format;
  uint8_t bits_per_pixel;
  std::string_view summary;
};
inline constexpr std::array<DepthFormatTraits, 2> kDepthFormatTraits = {{
    {DepthFormat::kD24S8, 32, "24-bit unorm depth (RNE of z*16777215) << 8 | stencil"},
    {DepthFormat::kD24FS8, 32, "20e4 float depth (bias 15, [0, 2)) << 8 | stencil"},
}};
static_assert(kDepthFormatTraits[0].format == kAllDepthFormats[0] &&
              kDepthFormatTraits[1].format == kAllDepthFormats[1]);

}  // namespace xs::formats
