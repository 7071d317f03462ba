// Deterministic test randomness, one copy for every test: a counter-based 32-bit integer hash (for inputs
// that need no generator state) and the splitmix64 generator. Test-only; not for the product, whose random
// numbers are the bake's own (bake/).
#pragma once

#include <cstdint>

namespace xs::test {

// Chris Wellons' "lowbias32" (hash-prospector): xor-shift / multiply rounds, a bijection of uint32.
inline uint32_t TestHash(uint32_t x) {
  x ^= x >> 16;
  x *= 0x7feb352dU;
  x ^= x >> 15;
  x *= 0x846ca68bU;
  x ^= x >> 16;
  return x;
}

// splitmix64 (Steele, Lea and Flood, "Fast splittable pseudorandom number generators", OOPSLA 2014; the
// constants of Vigna's reference implementation).
struct SplitMix64 {
  uint64_t state;
  uint64_t Next() {
    uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  uint32_t Next32() { return static_cast<uint32_t>(Next() >> 32); }
};

}  // namespace xs::test
