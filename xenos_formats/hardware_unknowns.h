// Every behaviour of the Xenos render-target path that no public source pins down (docs/evidence/xenos.md §9,
// docs/evidence/halo3.md §8), as one named, documented setting with a stated default. Owns: the settings and
// their defaults. Does not own: the rules that consume them (the codecs, raster's output merger).
// Change a default only with a source; until then each is a parameter to be pinned by console captures.
#pragma once

#include <cstdint>

namespace xs::formats {

// f32 -> Xenos fp16 range. Xenos fp16 has no Inf/NaN: exponent 31 is an ordinary binade, so the format can
// hold up to 131008 (docs/evidence/xenos.md §2.3, Xenia render_target_cache.h "doesn't have special values").
// Default kIeee65504: what Xenia (the only implementation tested against games) does, clamping to the IEEE
// half maximum; kExtended131008 uses the exponent-31 binade the hardware appears to have.
enum class Fp16Range : uint8_t { kIeee65504, kExtended131008 };

// f32 -> fp16 rounding on the console: [unknown]. Default kNearestEven (host f32tof16 / packHalf2x16 as Xenia
// uses them); kTowardZero is the plausible alternative.
enum class Fp16Rounding : uint8_t { kNearestEven, kTowardZero };

// 7e3 encode below 0.25: Xenia's shift-before-round (default; the hardware model Xenia uses in ROV and
// ownership transfers, docs/evidence/xenos.md §1.3) or exact round-to-nearest-even.
enum class Float7e3Rounding : uint8_t { kXeniaShiftThenRne, kExactRne };

// D24FS8 (20e4) rounding: [unknown]. Default kNearestEven (Xenia's ROV path, "the same rounding mode as in
// the Direct3D 9 reference rasterizer"); kTruncate is Xenia's host-depth default (docs/evidence/xenos.md
// §3.2).
enum class Depth20e4Rounding : uint8_t { kNearestEven, kTruncate };

// What a NaN written to a render target becomes: [unknown]. Default kZero: current Xenia for 7e3, PWL gamma,
// unorm and 20e4 (saturate/`>`-clamps flush NaN to the low end). kFormatMax reproduces Xenia's 2018 integer
// clamp (commit a6304cd9f), which sent +NaN to the maximum code.
enum class NanPolicy : uint8_t { kZero, kFormatMax };

// Precision the blender works at: [unknown] (docs/evidence/xenos.md §1.4). Default kF32: decode destination
// to f32, blend in f32, clamp, re-encode (Xenia ROV). Format 12 (7e3 AS_16_16_16_16) is a separate
// blend-precision flag in the traits table even while both are blended in f32.
enum class BlendPrecision : uint8_t { kF32 };

// Whether the shader output is quantised to the target format before blending: [unknown]. Default false
// (Xenia); an XNA-forum anecdote (mtnphil.wordpress.com 2009-05-20) suggests the hardware does quantise.
struct XenosUnknowns {
  Fp16Range fp16_range = Fp16Range::kIeee65504;
  Fp16Rounding fp16_rounding = Fp16Rounding::kNearestEven;
  Float7e3Rounding float7e3_rounding = Float7e3Rounding::kXeniaShiftThenRne;
  Depth20e4Rounding depth20e4_rounding = Depth20e4Rounding::kNearestEven;
  NanPolicy nan_policy = NanPolicy::kZero;
  BlendPrecision blend_precision = BlendPrecision::kF32;
  bool quantize_source_before_blend = false;
};

constexpr const char* Fp16RangeName(Fp16Range range) {
  switch (range) {
    case Fp16Range::kIeee65504:
      return "ieee";
    case Fp16Range::kExtended131008:
      return "extended";
  }
  return "?";
}

}  // namespace xs::formats
