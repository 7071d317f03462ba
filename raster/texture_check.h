// The texture unit's internal invariant check (raster/texture.cpp, raster/texture_sample.cpp): a broken
// invariant is a programming error, reported on stderr with the value and the limit, then abort. Not for
// input validation (inputs are checked with a core::Status before a Texture is built).
#pragma once

#include <cstdint>
#include <cstdio>
#include <cstdlib>

namespace xs::raster::texture_detail {

[[noreturn]] inline void CheckFailed(const char* condition, uint64_t value, uint64_t limit) {
  std::fprintf(stderr, "raster/texture: check failed: %s (value %llu, limit %llu)\n", condition,
               static_cast<unsigned long long>(value), static_cast<unsigned long long>(limit));
  std::abort();
}
inline void Check(bool ok, const char* condition, uint64_t value = 0, uint64_t limit = 0) {
  if (!ok) CheckFailed(condition, value, limit);
}

}  // namespace xs::raster::texture_detail
