// HDR schemes: which physical render target(s) a frame's exposed scene radiance is written to, how it is
// split between them and how it is reconstructed (docs/evidence/halo3.md §1.2–1.4). Owns: the scheme list,
// its names, the split and reconstruct rules and a round trip through the target codecs. Does not own:
// exposure (the shader multiplies by it before the split), blending, or the exposure-range model
// (exposure_range.h).
//
// The frame buffer holds exposed radiance with display white = 1 (docs/evidence/halo3.md §1.6). `dual` is
// Halo 3's pair: RT0 = c clamped to [0, 1] by its unorm format, RT1 = c / M with M = 2^multiplier_log2 (on
// Xenon M is applied as the texture's exponent bias, so it is a power of two and the division is exact),
// either optionally stored as sqrt(value) ("gamma 2"); reconstruction = max(RT0, RT1 * M), squaring first
// where gamma 2 was used (H3SRC render_target.fx convert_from_render_targets).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "xenos_formats/color_format.h"
#include "xenos_formats/hardware_unknowns.h"
#include "xenos_formats/rt_pixel_codec.h"

namespace xs::formats {

enum class HdrSchemeKind : uint8_t { kFp32, k16f, k7e3, k10bit, k8bit, k16bit, kDual };

// The kind's own word: "fp32", "16f", "7e3", "10bit", "8bit", "16bit", "dual" (a dual scheme's Name() adds
// its formats and options).
const char* HdrSchemeKindName(HdrSchemeKind kind);

// How `dual` combines its two decoded targets.
enum class DualReconstruction : uint8_t {
  // max(RT0, RT1 * M): the shipped convert_from_render_targets (docs/evidence/halo3.md §1.4). With
  // round-to-nearest encodes RT1's rounding can win below white (8+8, M = 2^7: 0.3 comes back as 0.502).
  kMax,
  // RT0 where it is below 1 (not saturated), else max(RT0, RT1 * M): what the max intends ("values <= 1 come
  // from the precise LDR target"), our alternative for comparison; scheme names get the suffix "-ldr".
  kLdrBelowWhite,
};

struct DualTargetOptions {
  // Default 2^7: the talk's table credits 8+8 with "7 stops" (slide "Xbox 360 Render Targets";
  // docs/evidence/halo3.md §1.2). The shipped value of DARK_COLOR_MULTIPLIER is not known; 2006-era comments
  // mention 256 (§1.4).
  int multiplier_log2 = 7;
  ColorFormat rt0_format = ColorFormat::k_8_8_8_8;  // "LDR"
  ColorFormat rt1_format = ColorFormat::k_8_8_8_8;  // "dark"/HDR; the shipped game apparently used 2_10_10_10
  bool rt0_gamma2 = false;
  bool rt1_gamma2 = false;
  DualReconstruction reconstruction = DualReconstruction::kMax;
};

// One physical target: a Xenos format, or (fp32 reference only) a host RGBA binary32 buffer.
struct HdrTarget {
  std::optional<ColorFormat> format;  // nullopt = host f32 RGBA, not a Xenos format
  uint32_t BitsPerPixel() const;
};

struct HdrScheme {
  HdrSchemeKind kind = HdrSchemeKind::k7e3;
  DualTargetOptions dual;  // used by kDual only

  int TargetCount() const { return kind == HdrSchemeKind::kDual ? 2 : 1; }
  HdrTarget Target(int index) const;
  double Multiplier() const;  // M for kDual, 1 otherwise
  std::string Name() const;   // "7e3", "dual8+8", "dual8+10", ...
};

// The scheme names `compare` runs, in order: fp32, 16f, 7e3, 10bit, 8bit, 16bit, dual8+8, dual8+10.
std::array<HdrScheme, 8> AllHdrSchemes();

// "fp32", "16f", "7e3", "10bit", "8bit", "16bit", "dual" (= "dual8+8"), "dual8+10"; a dual name with the
// suffix "-ldr" ("dual8+8-ldr", "dual-ldr") selects DualReconstruction::kLdrBelowWhite.
std::optional<HdrScheme> ParseHdrScheme(std::string_view name);

using Float3 = std::array<float, 3>;
using TargetValues = std::array<Float4, 2>;  // what the pixel shader outputs to each target (unused: zeros)

// Shader-side split of exposed radiance `rgb` (alpha passed through) into the target outputs.
// Negative components are clamped to 0 first (the shipped shaders' clamp_positive).
TargetValues SplitRadiance(const HdrScheme& scheme, const Float3& rgb, float alpha = 1.0f);

// Reconstruction from the decoded target values.
Float3 ReconstructRadiance(const HdrScheme& scheme, const TargetValues& decoded);

// Split, encode each target with its codec, decode, reconstruct: the radiance the scheme can hold.
Float3 RoundTripRadiance(const HdrScheme& scheme, const Float3& rgb, const XenosUnknowns& unknowns = {});

}  // namespace xs::formats
