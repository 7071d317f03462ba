// A packed Xenos depth/stencil sample: (depth24 << 8) | stencil8 for both D24S8 and D24FS8 (
// docs/evidence/xenos.md §3, Xenia d3d12_render_target_cache.cc clear: depth = (RB_DEPTH_CLEAR >> 8) &
// 0xFFFFFF). Owns: packing, and the depth encode/decode by format. Does not own: the depth test (raster).
#pragma once

#include <cstdint>

#include "xenos_formats/color_format.h"
#include "xenos_formats/float20e4.h"
#include "xenos_formats/hardware_unknowns.h"
#include "xenos_formats/unorm.h"

namespace xs::formats {

constexpr uint32_t PackDepthStencil(uint32_t depth24_bits, uint32_t stencil8) {
  return ((depth24_bits & 0xFFFFFFu) << 8) | (stencil8 & 0xFFu);
}
constexpr uint32_t DepthBitsOf(uint32_t packed) { return packed >> 8; }
constexpr uint32_t StencilOf(uint32_t packed) { return packed & 0xFFu; }

// Depth is saturated to [0, 1] before conversion in every Xenia path (docs/evidence/xenos.md §3.2); NaN -> 0.
constexpr uint32_t EncodeDepth24(DepthFormat format, float depth, Depth20e4Rounding rounding) {
  if (format == DepthFormat::kD24S8) return EncodeUnorm24F32MulRne(depth);
  const float saturated = SaturateNanToZero(depth);
  return rounding == Depth20e4Rounding::kNearestEven
             ? Float20e4::EncodeXeniaShiftThenRne(saturated).Bits()
             : Float20e4::EncodeXeniaShiftThenTruncate(saturated).Bits();
}

constexpr float DecodeDepth24(DepthFormat format, uint32_t depth24_bits) {
  return format == DepthFormat::kD24S8 ? DecodeUnorm24(depth24_bits)
                                       : Float20e4::FromBits(depth24_bits).ToFloat();
}

}  // namespace xs::formats
