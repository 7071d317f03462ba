// The texture formats the texture unit reads, with their Xenos numbering, and one texel's decode up to the
// filter: raw component codes, the per-component sign mode (TEX_FORMAT_COMP, "GPUSIGN" on the console) and
// replication of the last component. Owns: TextureFormat, TextureSign, the layout table, the pure component
// conversions. Does not own: block layouts (xenos_formats/texture_blocks.h), number formats (xenos_formats/),
// addressing, filtering or mips (sampler.h, texture.h).
// Sources: Xenia src/xenia/gpu/xenos.h `enum class TextureFormat` (a2xx_sq_surfaceformat) and `TextureSign`;
// docs/evidence/xenos.md §6 (sign modes, exp_adjust, last-component replication) and §2.1 (PWL gamma).
#pragma once

#include <array>
#include <cstdint>
#include <span>

#include "xenos_formats/f32_bits.h"
#include "xenos_formats/float7e3.h"
#include "xenos_formats/pwl_gamma.h"
#include "xenos_formats/texture_blocks.h"
#include "xenos_formats/unorm.h"
#include "xenos_formats/xenos_half.h"

namespace xs::raster {

// Numbers as Xenia's xenos.h TextureFormat (checked against xenia-project/xenia xenos.h and older
// texture_info.h, which agree for every entry here except 63).
enum class TextureFormat : uint8_t {
  k_8 = 2,
  k_8_8_8_8 = 6,  // R bits 0-7 ... A bits 24-31; with TextureSign::kGamma = the resolved 8_8_8_8_GAMMA target
  k_2_10_10_10 = 7,
  k_8_8 = 10,
  k_DXT1 = 18,
  k_DXT2_3 = 19,
  k_DXT4_5 = 20,
  k_16_16_FLOAT = 31,        // Xenos fp16, no Inf/NaN
  k_16_16_16_16_FLOAT = 32,  // Xenos fp16, no Inf/NaN
  k_32_FLOAT = 36,
  k_32_32_32_32_FLOAT = 38,
  k_DXN = 49,
  k_DXT5A = 59,
  k_CTX1 = 60,
  // 7e3 RGB + 2-bit unorm alpha, the storage of the k_2_10_10_10_FLOAT render target. Current Xenia numbers
  // it k_2_10_10_10_FLOAT_EDRAM = 63 and marks it "Not usable as a texture" (older Xenia: 62); on the console
  // a 7e3 resolve converts to another format. This is the model's own texture of resolved 7e3 data,
  // numbered 63.
  k_2_10_10_10_FLOAT = 63,
};

inline constexpr std::array<TextureFormat, 15> kAllTextureFormats = {
    TextureFormat::k_8,
    TextureFormat::k_8_8_8_8,
    TextureFormat::k_2_10_10_10,
    TextureFormat::k_8_8,
    TextureFormat::k_DXT1,
    TextureFormat::k_DXT2_3,
    TextureFormat::k_DXT4_5,
    TextureFormat::k_16_16_FLOAT,
    TextureFormat::k_16_16_16_16_FLOAT,
    TextureFormat::k_32_FLOAT,
    TextureFormat::k_32_32_32_32_FLOAT,
    TextureFormat::k_DXN,
    TextureFormat::k_DXT5A,
    TextureFormat::k_CTX1,
    TextureFormat::k_2_10_10_10_FLOAT,
};

// xenos.h TextureSign (TEX_FORMAT_COMP), one per component X, Y, Z, W.
enum class TextureSign : uint8_t {
  kUnsigned = 0,        // code / (2^n - 1)
  kSigned = 1,          // two's complement, code / (2^(n-1) - 1), the most negative code clamped to -1
  kUnsignedBiased = 2,  // 2x - 1 of the unsigned value ("2*color-1", xboxforums t/107374 cited in xenos.h)
  kGamma = 3,           // PWL gamma -> linear ("Linearized when sampled")
};

// How a component's code becomes a number. Sign modes apply to kFixed only: float components are already
// signed and ignore them (model choice; Xenia has no signed host variants of its float texture formats).
enum class ComponentKind : uint8_t { kNone, kFixed, kFloat7e3, kXenosHalf, kFloat32 };

struct TextureFormatLayout {
  uint32_t block_size_px = 1;    // 4 for the block-compressed formats
  uint32_t bytes_per_block = 0;  // per texel when block_size_px == 1
  int component_count = 0;       // components 0 .. count-1 are stored; the rest replicate the last
  std::array<ComponentKind, 4> kinds{};
  std::array<uint8_t, 4> bits{};  // code width of each stored component
  constexpr bool Compressed() const { return block_size_px != 1; }
};

constexpr TextureFormatLayout TextureLayout(TextureFormat format) {
  using K = ComponentKind;
  constexpr K F = K::kFixed;
  switch (format) {
    case TextureFormat::k_8:
      return {1, 1, 1, {F}, {8}};
    case TextureFormat::k_8_8_8_8:
      return {1, 4, 4, {F, F, F, F}, {8, 8, 8, 8}};
    case TextureFormat::k_2_10_10_10:
      return {1, 4, 4, {F, F, F, F}, {10, 10, 10, 2}};
    case TextureFormat::k_8_8:
      return {1, 2, 2, {F, F}, {8, 8}};
    case TextureFormat::k_DXT1:
      return {4, 8, 4, {F, F, F, F}, {8, 8, 8, 8}};
    case TextureFormat::k_DXT2_3:
      return {4, 16, 4, {F, F, F, F}, {8, 8, 8, 8}};
    case TextureFormat::k_DXT4_5:
      return {4, 16, 4, {F, F, F, F}, {8, 8, 8, 8}};
    case TextureFormat::k_16_16_FLOAT:
      return {1, 4, 2, {K::kXenosHalf, K::kXenosHalf}, {16, 16}};
    case TextureFormat::k_16_16_16_16_FLOAT:
      return {1, 8, 4, {K::kXenosHalf, K::kXenosHalf, K::kXenosHalf, K::kXenosHalf}, {16, 16, 16, 16}};
    case TextureFormat::k_32_FLOAT:
      return {1, 4, 1, {K::kFloat32}, {32}};
    case TextureFormat::k_32_32_32_32_FLOAT:
      return {1, 16, 4, {K::kFloat32, K::kFloat32, K::kFloat32, K::kFloat32}, {32, 32, 32, 32}};
    case TextureFormat::k_DXN:
      return {4, 16, 2, {F, F}, {8, 8}};
    case TextureFormat::k_DXT5A:
      return {4, 8, 1, {F}, {8}};
    case TextureFormat::k_CTX1:
      return {4, 8, 2, {F, F}, {8, 8}};
    case TextureFormat::k_2_10_10_10_FLOAT:
      return {1, 4, 4, {K::kFloat7e3, K::kFloat7e3, K::kFloat7e3, F}, {10, 10, 10, 2}};
  }
  return {};
}

const char* TextureFormatName(TextureFormat format);

// --- Component conversions
// -------------------------------------------------------------------------------------

// kSigned on an n-bit code: s = two's complement value; max(s / (2^(n-1) - 1), -1) as one correctly rounded
// division (Xenia xenos.h SignedRepeatingFractionMode::kZeroClampMinusOne: "Microsoft-style representation
// with two -1 representations (one is slightly past -1 but clamped)").
constexpr float SignedComponentF32(uint32_t code, int bits) {
  const uint32_t mask = formats::UnormMaxCode(bits);
  const uint32_t half = uint32_t{1} << (bits - 1);
  const int32_t s = (code & half) != 0 ? static_cast<int32_t>(code & mask) - static_cast<int32_t>(mask + 1u)
                                       : static_cast<int32_t>(code & mask);
  const float value = static_cast<float>(s) / static_cast<float>(half - 1u);
  return value < -1.0f ? -1.0f : value;
}

// kUnsignedBiased: x * 2 (exact) - 1 (one rounding), x = code / (2^n - 1).
constexpr float UnsignedBiasedComponentF32(uint32_t code, int bits) {
  return formats::DecodeUnormF32Div(code, bits) * 2.0f - 1.0f;
}

// PWL gamma -> linear on a real-valued gamma in [0, 1], literally Xenia's shader rule (XePWLGammaToLinear,
// dxbc_shader_translator.cc PWLGammaToLinear): g = saturate(x) (NaN -> 0); per piece scale 1/1024, 2/1024,
// 4/1024, 8/1024 and offset 0, -64, -256, -1024 (pieces start at 64/255, 96/255, 192/255); l = g * 261120 *
// scale + offset; l += trunc(l * scale); result l * fl(1/1023). Each step is one binary32 operation in that
// order. For 8-bit codes this can differ from the exact integer table in the last bit (the rounded 1/1023);
// the texture unit uses it only where Xenia would: on non-8-bit codes and after filtering
// (gamma_after_filter).
constexpr float PwlGammaToLinearXeniaF32(float gamma) {
  const float g = formats::SaturateNanToZero(gamma);
  const bool piece1 = g >= 64.0f / 255.0f, piece2 = g >= 96.0f / 255.0f, piece3 = g >= 192.0f / 255.0f;
  const float scale =
      piece2 ? (piece3 ? 8.0f / 1024.0f : 4.0f / 1024.0f) : (piece1 ? 2.0f / 1024.0f : 1.0f / 1024.0f);
  const float offset = piece2 ? (piece3 ? -1024.0f : -256.0f) : (piece1 ? -64.0f : 0.0f);
  float linear = g * (255.0f * 1024.0f) * scale + offset;
  linear += static_cast<float>(formats::TruncToInt(linear * scale));
  return linear * (1.0f / 1023.0f);
}

// One fixed-point component under its sign mode. kGamma on an 8-bit code is the exact integer table
// (DecodePwlGammaToLinearF32: Lq / 1023 correctly rounded); on other widths the real-valued rule above of the
// unsigned value. `defer_gamma` (the gamma_after_filter model) returns the unsigned value instead, and the
// texture unit applies PwlGammaToLinearXeniaF32 to the filtered result.
constexpr float FixedComponentF32(uint32_t code, int bits, TextureSign sign, bool defer_gamma) {
  switch (sign) {
    case TextureSign::kUnsigned:
      return formats::DecodeUnormF32Div(code, bits);
    case TextureSign::kSigned:
      return SignedComponentF32(code, bits);
    case TextureSign::kUnsignedBiased:
      return UnsignedBiasedComponentF32(code, bits);
    case TextureSign::kGamma:
      if (defer_gamma) return formats::DecodeUnormF32Div(code, bits);
      if (bits == 8) return formats::DecodePwlGammaToLinearF32(code);
      return PwlGammaToLinearXeniaF32(formats::DecodeUnormF32Div(code, bits));
  }
  return 0.0f;
}

constexpr float ComponentF32(ComponentKind kind, int bits, uint32_t code, TextureSign sign,
                             bool defer_gamma) {
  switch (kind) {
    case ComponentKind::kNone:
      return 0.0f;
    case ComponentKind::kFixed:
      return FixedComponentF32(code, bits, sign, defer_gamma);
    case ComponentKind::kFloat7e3:
      return formats::Float7e3::FromBits(code).ToFloat();
    case ComponentKind::kXenosHalf:
      return formats::XenosHalf::FromBits(code).ToFloat();
    case ComponentKind::kFloat32:
      return formats::F32FromBits(code);
  }
  return 0.0f;
}

// --- One texel
// -------------------------------------------------------------------------------------------------

// The stored component codes of one texel (float components as their bit patterns).
using TexelCodes = std::array<uint32_t, 4>;

// Codes of texel (x, y) of one level: `bytes` row-major (rows of blocks for block formats, each block as
// texture_blocks.h expects it, i.e. after the endian swap), `width_px` the level width. Little-endian fields:
// component 0 in the lowest bits. Requires x < width, y < height and bytes of the level's size.
TexelCodes FetchTexelCodes(TextureFormat format, std::span<const uint8_t> bytes, uint32_t width_px,
                           uint32_t x, uint32_t y, formats::Bc1PaletteRounding rounding);

// The sign that governs output component c: that of the component it comes from (c itself, or the last stored
// component for the replicated ones; model choice — the signs of components a format lacks are ignored).
constexpr TextureSign EffectiveSign(TextureFormat format, const std::array<TextureSign, 4>& signs, int c) {
  const int count = TextureLayout(format).component_count;
  return signs[c < count ? c : count - 1];
}

constexpr ComponentKind EffectiveKind(TextureFormat format, int c) {
  const TextureFormatLayout layout = TextureLayout(format);
  return layout.kinds[c < layout.component_count ? c : layout.component_count - 1];
}

// The four filter inputs of a texel: each component converted under its sign, missing components replicating
// the last stored one (Xenia host swizzles RRRR / RGGG for 1- and 2-component formats, texture_cache.h).
constexpr std::array<float, 4> DecodeTexelCodes(TextureFormat format, const TexelCodes& codes,
                                                const std::array<TextureSign, 4>& signs, bool defer_gamma) {
  const TextureFormatLayout layout = TextureLayout(format);
  std::array<float, 4> out{};
  for (int c = 0; c < 4; ++c) {
    const int src = c < layout.component_count ? c : layout.component_count - 1;
    out[c] = ComponentF32(layout.kinds[src], layout.bits[src], codes[src], signs[src], defer_gamma);
  }
  return out;
}

}  // namespace xs::raster
