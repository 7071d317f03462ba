// The deterministic random numbers of the Embree bakes (prt_bake.h, sun_visibility.h, the light-map
// transport): splitmix64 hashing and its mapping to [0, 1). Owns: these pure functions. Every random number a
// bake draws is such a hash of (seed, element, sample, ...), never the state of a generator, so results do
// not depend on threads, scheduling or shards.
#pragma once

#include <cstddef>
#include <cstdint>

namespace xs::bake {

// Steele, Lea and Flood, "Fast splittable pseudorandom number generators" (OOPSLA 2014): the finaliser.
inline uint64_t SplitMix64(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// Uniform in [0, 1) from the top 53 bits.
inline double ToUnit(uint64_t x) { return static_cast<double>(x >> 11) * 0x1.0p-53; }

// The hash a vertex's jitter starts from: splitmix64(splitmix64(seed) ^ splitmix64(vertex)). Sample k of
// the vertex then draws its two uniforms from splitmix64(vertex_hash + 2k) and splitmix64(vertex_hash + 2k +
// 1).
inline uint64_t VertexHash(uint64_t seed, std::size_t vertex) {
  return SplitMix64(SplitMix64(seed) ^ SplitMix64(static_cast<uint64_t>(vertex)));
}

}  // namespace xs::bake
