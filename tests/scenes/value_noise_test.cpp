// scenes/value_noise.h builds each octave's lattice and, per pixel coordinate, the cell and smoothstep weight
// once into tables. This test keeps the spec-literal per-pixel form of the header's comment (one Hash01 per
// lattice corner per pixel, the cell and weight computed at each pixel, wrapping by modulo) and compares the
// values bit for bit over every period the built-in textures use and more, inside and outside [0, size).
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>

#include "scenes/value_noise.h"

namespace xs::scenes::builtin_detail {
namespace {

float NoiseAtPixel(uint32_t seed, int period, int size, int px, int py) {
  const float fx = static_cast<float>(px) * static_cast<float>(period) / static_cast<float>(size);
  const float fy = static_cast<float>(py) * static_cast<float>(period) / static_cast<float>(size);
  const int x0 = static_cast<int>(std::floor(fx)), y0 = static_cast<int>(std::floor(fy));
  const float tx = fx - static_cast<float>(x0), ty = fy - static_cast<float>(y0);
  const float sx = tx * tx * (3.0f - 2.0f * tx), sy = ty * ty * (3.0f - 2.0f * ty);
  const auto corner = [&](int x, int y) {
    return Hash01(seed, ((x % period) + period) % period, ((y % period) + period) % period);
  };
  const float a = corner(x0, y0) + (corner(x0 + 1, y0) - corner(x0, y0)) * sx;
  const float b = corner(x0, y0 + 1) + (corner(x0 + 1, y0 + 1) - corner(x0, y0 + 1)) * sx;
  return a + (b - a) * sy;
}

TEST(ValueNoise, TablesEqualThePerPixelFormBitForBit) {
  for (const int size : {256, 200, 7})
    for (const int period : {1, 2, 4, 8, 16, 32, 64, 128, 256, 3, 5})
      for (const uint32_t seed : {0u, 101u, 510u, 0xFFFFFFFFu}) {
        const PeriodicValueNoise noise(seed, period, size);
        size_t compared = 0;
        for (int y = -size - 3; y < 2 * size + 3; y += (size > 16 ? 5 : 1))
          for (int x = -size - 3; x < 2 * size + 3; x += (size > 16 ? 3 : 1)) {
            const float expected = NoiseAtPixel(seed, period, size, x, y);
            const float got = noise(x, y);
            ASSERT_EQ(std::bit_cast<uint32_t>(got), std::bit_cast<uint32_t>(expected))
                << "seed " << seed << " period " << period << " size " << size << " at " << x << "," << y;
            ++compared;
          }
        EXPECT_GT(compared, 40u);
      }
}

TEST(ValueNoise, FbmIsTheAmplitudeWeightedMeanOfItsOctavesInOrder) {
  struct Fbm {
    uint32_t seed;
    int base_period, octaves;
  };
  for (const Fbm& f : {Fbm{101u, 8, 5}, Fbm{202u, 2, 2}, Fbm{406u, 4, 4}, Fbm{511u, 16, 3}}) {
    const auto [seed, base, octaves] = f;
    const PeriodicFbm fbm(seed, base, octaves, 256);
    for (int y = -9; y < 270; y += 7)
      for (int x = -9; x < 270; x += 11) {
        float sum = 0.0f, weight = 0.0f, amplitude = 1.0f;
        int period = base;
        for (int o = 0; o < octaves; ++o) {
          sum += amplitude * NoiseAtPixel(seed + static_cast<uint32_t>(o) * 7919u, period, 256, x, y);
          weight += amplitude;
          amplitude *= 0.5f;
          period *= 2;
        }
        ASSERT_EQ(std::bit_cast<uint32_t>(fbm(x, y)), std::bit_cast<uint32_t>(sum / weight))
            << "seed " << seed << " at " << x << "," << y;
      }
  }
}

TEST(ValueNoise, HashIsUniformInTheUnitIntervalAndDependsOnEveryInput) {
  // Hash01 = (splitmix64(key) >> 40) / 2^24: 24-bit values, so in [0, 1) and on the 2^-24 grid.
  double sum = 0.0;
  int n = 0;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      const float v = Hash01(7u, x, y);
      ASSERT_GE(v, 0.0f);
      ASSERT_LT(v, 1.0f);
      ASSERT_EQ(v * 16777216.0f, std::floor(v * 16777216.0f));
      sum += v;
      ++n;
    }
  EXPECT_NEAR(sum / n, 0.5, 0.02);  // 4096 uniform draws: standard error 0.0045
  EXPECT_NE(Hash01(7u, 1, 2), Hash01(8u, 1, 2));
  EXPECT_NE(Hash01(7u, 1, 2), Hash01(7u, 2, 1));
  EXPECT_NE(Hash01(7u, -1, 2), Hash01(7u, 1, 2));
}

}  // namespace
}  // namespace xs::scenes::builtin_detail
