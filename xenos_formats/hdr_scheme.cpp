#include "xenos_formats/hdr_scheme.h"

#include <cmath>

#include "xenos_formats/format_traits.h"

namespace xs::formats {

uint32_t HdrTarget::BitsPerPixel() const { return format ? Traits(*format).bits_per_pixel : 128u; }

HdrTarget HdrScheme::Target(int index) const {
  switch (kind) {
    case HdrSchemeKind::kFp32:
      return {std::nullopt};
    case HdrSchemeKind::k16f:
      return {ColorFormat::k_16_16_16_16_FLOAT};
    case HdrSchemeKind::k7e3:
      return {ColorFormat::k_2_10_10_10_FLOAT};
    case HdrSchemeKind::k10bit:
      return {ColorFormat::k_2_10_10_10};
    case HdrSchemeKind::k8bit:
      return {ColorFormat::k_8_8_8_8};
    case HdrSchemeKind::k16bit:
      return {ColorFormat::k_16_16_16_16};
    case HdrSchemeKind::kDual:
      return {index == 0 ? dual.rt0_format : dual.rt1_format};
  }
  return {std::nullopt};
}

double HdrScheme::Multiplier() const {
  return kind == HdrSchemeKind::kDual ? std::ldexp(1.0, dual.multiplier_log2) : 1.0;
}

namespace {

int ChannelBitsOf(ColorFormat format) { return Traits(format).channels[0].bits; }

}  // namespace

const char* HdrSchemeKindName(HdrSchemeKind kind) {
  switch (kind) {
    case HdrSchemeKind::kFp32:
      return "fp32";
    case HdrSchemeKind::k16f:
      return "16f";
    case HdrSchemeKind::k7e3:
      return "7e3";
    case HdrSchemeKind::k10bit:
      return "10bit";
    case HdrSchemeKind::k8bit:
      return "8bit";
    case HdrSchemeKind::k16bit:
      return "16bit";
    case HdrSchemeKind::kDual:
      return "dual";
  }
  return "?";
}

std::string HdrScheme::Name() const {
  if (kind != HdrSchemeKind::kDual) return HdrSchemeKindName(kind);
  std::string name = "dual" + std::to_string(ChannelBitsOf(dual.rt0_format)) + "+" +
                     std::to_string(ChannelBitsOf(dual.rt1_format));
  if (dual.multiplier_log2 != DualTargetOptions{}.multiplier_log2)
    name += "/M=2^" + std::to_string(dual.multiplier_log2);
  if (dual.rt0_gamma2 || dual.rt1_gamma2) name += "/g2";
  if (dual.reconstruction == DualReconstruction::kLdrBelowWhite) name += "-ldr";
  return name;
}

std::array<HdrScheme, 8> AllHdrSchemes() {
  HdrScheme dual_8_10{HdrSchemeKind::kDual, {}};
  dual_8_10.dual.rt1_format = ColorFormat::k_2_10_10_10;
  return {{{HdrSchemeKind::kFp32, {}},
           {HdrSchemeKind::k16f, {}},
           {HdrSchemeKind::k7e3, {}},
           {HdrSchemeKind::k10bit, {}},
           {HdrSchemeKind::k8bit, {}},
           {HdrSchemeKind::k16bit, {}},
           {HdrSchemeKind::kDual, {}},
           dual_8_10}};
}

std::optional<HdrScheme> ParseHdrScheme(std::string_view name) {
  constexpr std::string_view kLdrSuffix = "-ldr";
  if (name.size() > kLdrSuffix.size() && name.ends_with(kLdrSuffix)) {
    std::optional<HdrScheme> base = ParseHdrScheme(name.substr(0, name.size() - kLdrSuffix.size()));
    if (!base || base->kind != HdrSchemeKind::kDual || base->dual.reconstruction != DualReconstruction::kMax)
      return std::nullopt;
    base->dual.reconstruction = DualReconstruction::kLdrBelowWhite;
    return base;
  }
  if (name == "dual") return HdrScheme{HdrSchemeKind::kDual, {}};
  for (const HdrScheme& scheme : AllHdrSchemes()) {
    if (scheme.Name() == name) return scheme;
  }
  return std::nullopt;
}

TargetValues SplitRadiance(const HdrScheme& scheme, const Float3& rgb, float alpha) {
  TargetValues out{};
  Float3 c{};
  for (int i = 0; i < 3; ++i) c[i] = rgb[i] > 0.0f ? rgb[i] : 0.0f;  // clamp_positive; NaN -> 0
  if (scheme.kind != HdrSchemeKind::kDual) {
    out[0] = {c[0], c[1], c[2], alpha};
    return out;
  }
  const float inverse_m = std::ldexp(1.0f, -scheme.dual.multiplier_log2);  // exact power of two
  for (int i = 0; i < 3; ++i) {
    const float ldr = c[i] < 1.0f ? c[i] : 1.0f;
    const float dark = c[i] * inverse_m;
    out[0][i] = scheme.dual.rt0_gamma2 ? std::sqrt(ldr) : ldr;  // sqrt is correctly rounded (IEEE)
    out[1][i] = scheme.dual.rt1_gamma2 ? std::sqrt(dark) : dark;
  }
  out[0][3] = alpha;
  out[1][3] = alpha;
  return out;
}

Float3 ReconstructRadiance(const HdrScheme& scheme, const TargetValues& decoded) {
  if (scheme.kind != HdrSchemeKind::kDual) return {decoded[0][0], decoded[0][1], decoded[0][2]};
  const float m = std::ldexp(1.0f, scheme.dual.multiplier_log2);
  Float3 out{};
  for (int i = 0; i < 3; ++i) {
    const float ldr = scheme.dual.rt0_gamma2 ? decoded[0][i] * decoded[0][i] : decoded[0][i];
    const float dark = (scheme.dual.rt1_gamma2 ? decoded[1][i] * decoded[1][i] : decoded[1][i]) * m;
    if (scheme.dual.reconstruction == DualReconstruction::kLdrBelowWhite && decoded[0][i] < 1.0f) {
      out[i] = ldr;
      continue;
    }
    out[i] = ldr > dark ? ldr : dark;
  }
  return out;
}

Float3 RoundTripRadiance(const HdrScheme& scheme, const Float3& rgb, const XenosUnknowns& unknowns) {
  const TargetValues split = SplitRadiance(scheme, rgb);
  TargetValues decoded{};
  for (int t = 0; t < scheme.TargetCount(); ++t) {
    const HdrTarget target = scheme.Target(t);
    decoded[t] = target.format ? DecodePixel(*target.format, EncodePixel(*target.format, split[t], unknowns))
                               : split[t];
  }
  return ReconstructRadiance(scheme, decoded);
}

}  // namespace xs::formats
