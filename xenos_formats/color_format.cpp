#include "xenos_formats/color_format.h"

#include <cctype>
#include <string>

namespace xs::formats {
namespace {

std::string Lower(std::string_view text) {
  std::string out(text);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

}  // namespace

std::string_view ColorFormatName(ColorFormat format) {
  switch (format) {
    case ColorFormat::k_8_8_8_8:
      return "8_8_8_8";
    case ColorFormat::k_8_8_8_8_GAMMA:
      return "8_8_8_8_gamma";
    case ColorFormat::k_2_10_10_10:
      return "2_10_10_10";
    case ColorFormat::k_2_10_10_10_FLOAT:
      return "2_10_10_10_float";
    case ColorFormat::k_16_16:
      return "16_16";
    case ColorFormat::k_16_16_16_16:
      return "16_16_16_16";
    case ColorFormat::k_16_16_FLOAT:
      return "16_16_float";
    case ColorFormat::k_16_16_16_16_FLOAT:
      return "16_16_16_16_float";
    case ColorFormat::k_2_10_10_10_AS_10_10_10_10:
      return "2_10_10_10_as_10_10_10_10";
    case ColorFormat::k_2_10_10_10_FLOAT_AS_16_16_16_16:
      return "2_10_10_10_float_as_16_16_16_16";
    case ColorFormat::k_32_FLOAT:
      return "32_float";
    case ColorFormat::k_32_32_FLOAT:
      return "32_32_float";
  }
  return "?";
}

std::optional<ColorFormat> ParseColorFormat(std::string_view text) {
  std::string name = Lower(text);
  if (name.rfind("k_", 0) == 0) name = name.substr(2);
  for (ColorFormat format : kAllColorFormats) {
    if (name == ColorFormatName(format)) return format;
  }
  for (const ColorFormatAlias& alias : kColorFormatAliases) {
    if (name == alias.alias) return alias.format;
  }
  return std::nullopt;
}

std::string ColorFormatNameList() {
  std::string names;
  for (ColorFormat format : kAllColorFormats) {
    if (!names.empty()) names += ", ";
    names += ColorFormatName(format);
  }
  names += "; aliases ";
  bool first = true;
  for (const ColorFormatAlias& alias : kColorFormatAliases) {
    if (!first) names += ", ";
    names += alias.alias;
    first = false;
  }
  return names;
}

std::optional<DepthFormat> ParseDepthFormat(std::string_view text) {
  const std::string name = Lower(text);
  for (DepthFormat format : kAllDepthFormats) {
    if (name == DepthFormatName(format)) return format;
  }
  if (name == "20e4") return DepthFormat::kD24FS8;
  if (name == "d24") return DepthFormat::kD24S8;
  return std::nullopt;
}

}  // namespace xs::formats
