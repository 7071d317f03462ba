#include "core/parse_number.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string>

namespace xs::core {

std::string_view TrimBlanks(std::string_view text) {
  const auto is_blank = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
  while (!text.empty() && is_blank(text.front())) text.remove_prefix(1);
  while (!text.empty() && is_blank(text.back())) text.remove_suffix(1);
  return text;
}

namespace {

std::string Lower(std::string_view text) {
  std::string out(text);
  for (char& c : out) {
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  }
  return out;
}

bool IsNumberChar(char c) {
  return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f') || c == 'x' || c == 'p' || c == '.' || c == '+' ||
         c == '-';
}

}  // namespace

Expected<float> ParseFloatInput(std::string_view raw) {
  const std::string_view trimmed = TrimBlanks(raw);
  const std::string text = Lower(trimmed);
  if (text.empty()) return MakeError("empty value");
  if (text == "nan" || text == "+nan") return std::nanf("");
  if (text == "-nan") return -std::nanf("");
  if (text == "inf" || text == "+inf" || text == "infinity" || text == "+infinity") return HUGE_VALF;
  if (text == "-inf" || text == "-infinity") return -HUGE_VALF;
  for (char c : text) {
    if (!IsNumberChar(c)) return MakeError("not a number: '" + std::string(trimmed) + "'");
  }
  errno = 0;
  char* end = nullptr;
  const float value = std::strtof(text.c_str(), &end);  // correctly rounded (glibc), hex-float aware
  if (end == text.c_str() || *end != '\0') return MakeError("not a number: '" + std::string(trimmed) + "'");
  // ERANGE on overflow gives +-Inf and on underflow a denormal or zero: both are the correctly rounded
  // binary32 result, which is what the user asked to encode, so they are accepted.
  return value;
}

Expected<uint32_t> ParseCodeInput(std::string_view raw, int max_bits) {
  const std::string_view trimmed = TrimBlanks(raw);
  const std::string text = Lower(trimmed);
  if (text.empty()) return MakeError("empty code");
  int base = 10;
  std::size_t start = 0;
  if (text.size() > 2 && text[0] == '0' && text[1] == 'x') {
    base = 16;
    start = 2;
  }
  uint64_t value = 0;
  for (std::size_t i = start; i < text.size(); ++i) {
    const char c = text[i];
    int digit = -1;
    if (c >= '0' && c <= '9') digit = c - '0';
    if (base == 16 && c >= 'a' && c <= 'f') digit = c - 'a' + 10;
    if (digit < 0) return MakeError("not a code (hex 0x... or decimal): '" + std::string(trimmed) + "'");
    value = value * static_cast<uint64_t>(base) + static_cast<uint64_t>(digit);
    if (value > 0xFFFFFFFFull) break;
  }
  const uint64_t limit = max_bits >= 32 ? 0xFFFFFFFFull : (uint64_t{1} << max_bits) - 1u;
  if (value > limit) {
    return MakeError("code '" + std::string(trimmed) + "' does not fit in " + std::to_string(max_bits) +
                     " bits");
  }
  return static_cast<uint32_t>(value);
}

}  // namespace xs::core
