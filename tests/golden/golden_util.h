// What the unlit golden test uses (the frame goldens run through golden/ instead): the checksum every
// manifest uses (FNV-1a, 64-bit, offset basis 0xcbf29ce484222325, prime 0x100000001b3, printed as 0x-prefixed
// 16 hex digits), the update switch (XS_UPDATE_GOLDENS=1, never automatic) and reading a manifest's text.
#pragma once

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace xs::golden {

inline uint64_t Fnv1a64(const std::vector<uint8_t>& bytes, uint64_t hash = 0xcbf29ce484222325ull) {
  for (uint8_t b : bytes) {
    hash ^= b;
    hash *= 0x100000001b3ull;
  }
  return hash;
}

inline std::string Hex64(uint64_t v) {
  char text[19];
  std::snprintf(text, sizeof(text), "0x%016llx", static_cast<unsigned long long>(v));
  return text;
}

inline constexpr const char* kGoldenUpdateCommand = "XS_UPDATE_GOLDENS=1 ctest --preset release -R Golden";

inline bool GoldenUpdateMode() {
  const char* value = std::getenv("XS_UPDATE_GOLDENS");
  return value != nullptr && std::string(value) == "1";
}

inline std::string ReadText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace xs::golden
