// The checksum every golden manifest uses: FNV-1a, 64-bit (offset basis 0xcbf29ce484222325, prime
// 0x100000001b3), printed as 0x-prefixed 16 hex digits. Shared by the unlit and frame golden tests.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace xs {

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

}  // namespace xs
