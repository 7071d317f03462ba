// Render-target format enumerators with the hardware spelling and numbering. Owns: the enums, their names
// and the short aliases the CLI accepts. Does not own: what the formats mean (format_traits.h) or how a
// pixel is packed (rt_pixel_codec.h).
// Source: Xenia src/xenia/gpu/xenos.h ColorRenderTargetFormat / DepthRenderTargetFormat (RB_COLOR_INFO
// bits 16-19, RB_DEPTH_INFO.depth_format); numbers 8, 9, 11 and 13 are not render-target formats.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace xs::formats {

enum class ColorFormat : uint8_t {
  k_8_8_8_8 = 0,
  k_8_8_8_8_GAMMA = 1,  // PWL gamma RGB, linear alpha
  k_2_10_10_10 = 2,
  k_2_10_10_10_FLOAT = 3,                  // 7e3 RGB [0, 31.875], 2-bit unorm alpha
  k_16_16 = 4,                             // fixed point [-32, 32]
  k_16_16_16_16 = 5,                       // fixed point [-32, 32]
  k_16_16_FLOAT = 6,                       // Xenos fp16 (no Inf/NaN)
  k_16_16_16_16_FLOAT = 7,                 // Xenos fp16 (no Inf/NaN)
  k_2_10_10_10_AS_10_10_10_10 = 10,        // storage of 2, "precision modifier" (semantics unknown)
  k_2_10_10_10_FLOAT_AS_16_16_16_16 = 12,  // storage of 3, "16-bit fixed point at half speed, full blending"
  k_32_FLOAT = 14,
  k_32_32_FLOAT = 15,
};

inline constexpr std::array<ColorFormat, 12> kAllColorFormats = {
    ColorFormat::k_8_8_8_8,
    ColorFormat::k_8_8_8_8_GAMMA,
    ColorFormat::k_2_10_10_10,
    ColorFormat::k_2_10_10_10_FLOAT,
    ColorFormat::k_16_16,
    ColorFormat::k_16_16_16_16,
    ColorFormat::k_16_16_FLOAT,
    ColorFormat::k_16_16_16_16_FLOAT,
    ColorFormat::k_2_10_10_10_AS_10_10_10_10,
    ColorFormat::k_2_10_10_10_FLOAT_AS_16_16_16_16,
    ColorFormat::k_32_FLOAT,
    ColorFormat::k_32_32_FLOAT,
};

// Position of a format in kAllColorFormats. No default case: with -Werror=switch a new enumerator without
// a row here fails to compile, and format_traits.h static_asserts that its table follows this order.
constexpr std::size_t ColorFormatIndex(ColorFormat format) {
  switch (format) {
    case ColorFormat::k_8_8_8_8:
      return 0;
    case ColorFormat::k_8_8_8_8_GAMMA:
      return 1;
    case ColorFormat::k_2_10_10_10:
      return 2;
    case ColorFormat::k_2_10_10_10_FLOAT:
      return 3;
    case ColorFormat::k_16_16:
      return 4;
    case ColorFormat::k_16_16_16_16:
      return 5;
    case ColorFormat::k_16_16_FLOAT:
      return 6;
    case ColorFormat::k_16_16_16_16_FLOAT:
      return 7;
    case ColorFormat::k_2_10_10_10_AS_10_10_10_10:
      return 8;
    case ColorFormat::k_2_10_10_10_FLOAT_AS_16_16_16_16:
      return 9;
    case ColorFormat::k_32_FLOAT:
      return 10;
    case ColorFormat::k_32_32_FLOAT:
      return 11;
  }
  return kAllColorFormats.size();
}

enum class DepthFormat : uint8_t {
  kD24S8 = 0,   // 24-bit unorm depth, 8-bit stencil
  kD24FS8 = 1,  // 20e4 float depth [0, 2), 8-bit stencil
};

inline constexpr std::array<DepthFormat, 2> kAllDepthFormats = {DepthFormat::kD24S8, DepthFormat::kD24FS8};

constexpr std::string_view DepthFormatName(DepthFormat format) {
  switch (format) {
    case DepthFormat::kD24S8:
      return "d24s8";
    case DepthFormat::kD24FS8:
      return "d24fs8";
  }
  return "?";
}

// Hardware spelling without the k_ prefix, lower case ("2_10_10_10_float").
std::string_view ColorFormatName(ColorFormat format);

// Accepts the hardware spelling (any case, with or without "k_") or a short alias ("8888", "7e3", "16f" ...).
std::optional<ColorFormat> ParseColorFormat(std::string_view text);
std::optional<DepthFormat> ParseDepthFormat(std::string_view text);

// "8_8_8_8, 8_8_8_8_gamma, ...; aliases 8888, rgba8, ...": every accepted name, for error messages and help.
std::string ColorFormatNameList();

// Every accepted alias, for help texts: pairs of (alias, format).
struct ColorFormatAlias {
  std::string_view alias;
  ColorFormat format;
};
inline constexpr std::array<ColorFormatAlias, 14> kColorFormatAliases = {{
    {"8888", ColorFormat::k_8_8_8_8},
    {"rgba8", ColorFormat::k_8_8_8_8},
    {"8888_gamma", ColorFormat::k_8_8_8_8_GAMMA},
    {"pwl", ColorFormat::k_8_8_8_8_GAMMA},
    {"1010102", ColorFormat::k_2_10_10_10},
    {"10bit", ColorFormat::k_2_10_10_10},
    {"7e3", ColorFormat::k_2_10_10_10_FLOAT},
    {"7e3_as_16", ColorFormat::k_2_10_10_10_FLOAT_AS_16_16_16_16},
    {"fixed16", ColorFormat::k_16_16_16_16},
    {"16bit", ColorFormat::k_16_16_16_16},
    {"16f", ColorFormat::k_16_16_16_16_FLOAT},
    {"rgba16f", ColorFormat::k_16_16_16_16_FLOAT},
    {"32f", ColorFormat::k_32_FLOAT},
    {"32_32f", ColorFormat::k_32_32_FLOAT},
}};

}  // namespace xs::formats
