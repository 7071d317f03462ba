#include "scenes/value_noise.h"

#include <algorithm>
#include <cmath>

namespace xs::scenes::builtin_detail {
namespace {

uint64_t SplitMix64(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

}  // namespace

float Hash01(uint32_t seed, int x, int y) {
  const uint64_t key = (uint64_t{seed} << 40) ^ (uint64_t{static_cast<uint32_t>(x)} << 20) ^
                       uint64_t { static_cast<uint32_t>(y) };
  return static_cast<float>(SplitMix64(key) >> 40) / static_cast<float>(uint64_t{1} << 24);
}

PeriodicValueNoise::PeriodicValueNoise(uint32_t seed, int period, int size) : period_(period), size_(size) {
  lattice_.resize(static_cast<size_t>(period) * static_cast<size_t>(period));
  for (int y = 0; y < period; ++y)
    for (int x = 0; x < period; ++x) lattice_[Index(x, y)] = Hash01(seed, x, y);
  // Each pixel coordinate's cell, its wrapped neighbour and smoothstep weight: the same for x and y.
  axis_.resize(static_cast<size_t>(std::max(size, 0)));
  for (int p = 0; p < size; ++p) axis_[static_cast<size_t>(p)] = AxisOf(p);
}

PeriodicValueNoise::Axis PeriodicValueNoise::AxisOf(int p) const {
  const float f = static_cast<float>(p) * static_cast<float>(period_) / static_cast<float>(size_);
  const int p0 = static_cast<int>(std::floor(f));
  const float t = f - static_cast<float>(p0);
  return {Wrap(p0), Wrap(p0 + 1), t * t * (3.0f - 2.0f * t)};
}

PeriodicFbm::PeriodicFbm(uint32_t seed, int base_period, int octaves, int size) {
  int period = base_period;
  for (int o = 0; o < octaves; ++o) {
    octaves_.emplace_back(seed + static_cast<uint32_t>(o) * 7919u, period, size);
    period *= 2;
  }
}

}  // namespace xs::scenes::builtin_detail
