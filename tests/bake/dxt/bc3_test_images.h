// Deterministic RGBA8 test images for the BC3 encoder tests: smooth gradients (light-map-like), gradients
// with noise, hard edges and random texels, each from a counter-based hash so no file or RNG state is needed.
// Test-only.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "tests/test_hash.h"
#include "xenos_formats/texture_blocks.h"

namespace xs::test {

enum class Bc3TestPattern { kSmooth, kNoisyGradient, kEdges, kRandom };

inline std::vector<formats::Rgba8> MakeBc3TestImage(Bc3TestPattern pattern, int width, int height,
                                                    uint32_t seed) {
  std::vector<formats::Rgba8> image(static_cast<std::size_t>(width) * height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const uint32_t h = TestHash(seed * 0x9E3779B9U ^ static_cast<uint32_t>(y * width + x));
      const double u = (x + 0.5) / width, v = (y + 0.5) / height;
      double r = 0, g = 0, b = 0, a = 0;
      switch (pattern) {
        case Bc3TestPattern::kSmooth:
          r = 0.5 + 0.5 * std::sin(6.0 * u + 1.0), g = 0.5 + 0.5 * std::cos(4.0 * v), b = u * v,
          a = 0.5 + 0.5 * std::sin(5.0 * (u + v));
          break;
        case Bc3TestPattern::kNoisyGradient: {
          const double n = ((h & 255u) / 255.0 - 0.5) * 0.08;
          r = u + n, g = v - n, b = 0.5 * (u + v) + n, a = 1.0 - u + n;
          break;
        }
        case Bc3TestPattern::kEdges: {
          const bool in = ((x / 5) + (y / 3)) % 2 == 0;
          r = in ? 0.9 : 0.1, g = in ? 0.2 : 0.7, b = u, a = in ? 1.0 : 0.3;
          break;
        }
        case Bc3TestPattern::kRandom:
          r = (h & 255u) / 255.0, g = ((h >> 8) & 255u) / 255.0, b = ((h >> 16) & 255u) / 255.0,
          a = (h >> 24) / 255.0;
          break;
      }
      const auto code = [](double c) {
        return static_cast<uint8_t>(std::lround(std::fmin(std::fmax(c, 0.0), 1.0) * 255.0));
      };
      image[static_cast<std::size_t>(y) * width + x] = {code(r), code(g), code(b), code(a)};
    }
  }
  return image;
}

// Peak signal-to-noise ratio in dB over r, g, b (and a when `with_alpha`), peak 255.
inline double Bc3Psnr(const std::vector<formats::Rgba8>& a, const std::vector<formats::Rgba8>& b,
                      bool with_alpha) {
  double sum = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double dr = a[i].r - b[i].r, dg = a[i].g - b[i].g, db = a[i].b - b[i].b, da = a[i].a - b[i].a;
    sum += dr * dr + dg * dg + db * db + (with_alpha ? da * da : 0.0);
  }
  const double mse = sum / (static_cast<double>(a.size()) * (with_alpha ? 4 : 3));
  return mse == 0 ? 99.0 : 10.0 * std::log10(255.0 * 255.0 / mse);
}

}  // namespace xs::test
