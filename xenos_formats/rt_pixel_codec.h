// Encode and decode of one render-target pixel: four floats <-> the packed bits EDRAM holds (32 or 64 bits).
// Owns: the per-format packing from format_traits.h's channel layout and the choice of channel codec.
// Does not own: blending, color_exp_bias, or MSAA (raster's output merger), nor the EDRAM address.
// Channels a format lacks decode as 0 (colour) and 1 (alpha), the Direct3D convention.
#pragma once

#include <array>
#include <cstdint>

#include "xenos_formats/f32_bits.h"
#include "xenos_formats/fixed16.h"
#include "xenos_formats/float7e3.h"
#include "xenos_formats/format_traits.h"
#include "xenos_formats/hardware_unknowns.h"
#include "xenos_formats/pwl_gamma.h"
#include "xenos_formats/unorm.h"
#include "xenos_formats/xenos_half.h"

namespace xs::formats {

using Float4 = std::array<float, 4>;

// Low dword first; for 32bpp formats the high dword is always 0.
struct PackedPixel {
  uint32_t lo = 0;
  uint32_t hi = 0;
  friend constexpr bool operator==(PackedPixel, PackedPixel) = default;
};

// One channel value -> its code (the channel's bits, unshifted). `kind`'s codec decides the rounding.
constexpr uint32_t EncodeChannel(ChannelKind kind, int bits, float value, const XenosUnknowns& unknowns) {
  if (unknowns.nan_policy == NanPolicy::kFormatMax && F32IsNan(value) && kind != ChannelKind::kFloat32) {
    value = F32FromBits(kF32PositiveInfinityBits);  // every clamp below sends +Inf to the format maximum
  }
  switch (kind) {
    case ChannelKind::kNone:
      return 0;
    case ChannelKind::kUnorm:
      return EncodeUnormF32MulAddTrunc(value, bits);
    case ChannelKind::kPwlGamma8:
      return EncodeLinearToPwlGammaF32(value);
    case ChannelKind::kFloat7e3:
      return unknowns.float7e3_rounding == Float7e3Rounding::kExactRne
                 ? Float7e3::EncodeExactRne(value).Bits()
                 : Float7e3::EncodeXeniaShiftThenRne(value).Bits();
    case ChannelKind::kFixed16:
      return Fixed16::EncodeRoundHalfAway(value).Bits();
    case ChannelKind::kXenosHalf:
      return XenosHalf::Encode(value, unknowns.fp16_range, unknowns.fp16_rounding).Bits();
    case ChannelKind::kFloat32:
      return F32Bits(value);  // raw, no clamp (docs/evidence/xenos.md §2 table)
  }
  return 0;
}

constexpr float DecodeChannel(ChannelKind kind, int bits, uint32_t code) {
  switch (kind) {
    case ChannelKind::kNone:
      return 0.0f;
    case ChannelKind::kUnorm:
      return DecodeUnormF32Div(code, bits);
    case ChannelKind::kPwlGamma8:
      return DecodePwlGammaToLinearF32(code);
    case ChannelKind::kFloat7e3:
      return Float7e3::FromBits(code).ToFloat();
    case ChannelKind::kFixed16:
      return Fixed16::FromBits(code).ToFloat();
    case ChannelKind::kXenosHalf:
      return XenosHalf::FromBits(code).ToFloat();
    case ChannelKind::kFloat32:
      return F32FromBits(code);
  }
  return 0.0f;
}

constexpr uint32_t ChannelMask(int bits) { return bits >= 32 ? 0xFFFFFFFFu : (uint32_t{1} << bits) - 1u; }

constexpr PackedPixel EncodePixel(ColorFormat format, const Float4& rgba,
                                  const XenosUnknowns& unknowns = {}) {
  PackedPixel out;
  const ColorFormatTraits& traits = Traits(format);
  for (std::size_t i = 0; i < 4; ++i) {
    const ChannelLayout& c = traits.channels[i];
    if (c.kind == ChannelKind::kNone) continue;
    const uint32_t code = EncodeChannel(c.kind, c.bits, rgba[i], unknowns) & ChannelMask(c.bits);
    (c.word == 0 ? out.lo : out.hi) |= code << c.shift;
  }
  return out;
}

constexpr Float4 DecodePixel(ColorFormat format, PackedPixel pixel) {
  Float4 out = {0.0f, 0.0f, 0.0f, 1.0f};
  const ColorFormatTraits& traits = Traits(format);
  for (std::size_t i = 0; i < 4; ++i) {
    const ChannelLayout& c = traits.channels[i];
    if (c.kind == ChannelKind::kNone) continue;
    const uint32_t word = c.word == 0 ? pixel.lo : pixel.hi;
    out[i] = DecodeChannel(c.kind, c.bits, (word >> c.shift) & ChannelMask(c.bits));
  }
  return out;
}

}  // namespace xs::formats
