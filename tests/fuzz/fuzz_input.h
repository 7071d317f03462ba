// What the fuzz harnesses share: the libFuzzer entry point's declaration and a splitter for inputs that
// hold several files. Test-only.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace xs::fuzz {

// Parts of one input, separated by the line "\n--xs-part--\n" (so seeds stay readable).
inline std::vector<std::span<const uint8_t>> SplitParts(const uint8_t* data, size_t size) {
  constexpr std::string_view kSeparator = "\n--xs-part--\n";
  std::vector<std::span<const uint8_t>> parts;
  const std::string_view all(reinterpret_cast<const char*>(data), size);
  size_t start = 0;
  for (;;) {
    const size_t at = all.find(kSeparator, start);
    if (at == std::string_view::npos) {
      parts.emplace_back(data + start, size - start);
      return parts;
    }
    parts.emplace_back(data + start, at - start);
    start = at + kSeparator.size();
  }
}

}  // namespace xs::fuzz
