#include "compare/banding.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>

#include "compare/metrics.h"

namespace xs::compare {
namespace {

using Triple = std::array<uint32_t, 3>;

std::size_t Index(const core::ImageRgba32f& image, int x, int y) {
  return (static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) + static_cast<std::size_t>(x)) *
         4;
}

bool FiniteAt(const core::ImageRgba32f& image, std::size_t i) {
  return std::isfinite(image.pixels[i]) && std::isfinite(image.pixels[i + 1]) &&
         std::isfinite(image.pixels[i + 2]);
}

double LuminanceAt(const core::ImageRgba32f& image, std::size_t i) {
  return Luminance(image.pixels[i], image.pixels[i + 1], image.pixels[i + 2]);
}

Triple BitsAt(const core::ImageRgba32f& image, std::size_t i) {
  Triple bits{};
  for (std::size_t c = 0; c < 3; ++c) {
    const float v = image.pixels[i + c];
    bits[c] = std::bit_cast<uint32_t>(v == 0.0f ? 0.0f : v);
  }
  return bits;
}

uint64_t CountDistinct(std::vector<Triple>& values) {
  std::sort(values.begin(), values.end());
  return static_cast<uint64_t>(std::unique(values.begin(), values.end()) - values.begin());
}

}  // namespace

bool LocallySmooth(const core::ImageRgba32f& reference, const core::ImageRgba32f& test, int x, int y,
                   double exposure_scale) {
  if (x <= 0 || y <= 0 || x >= reference.width - 1 || y >= reference.height - 1) return false;
  const std::size_t centre = Index(reference, x, y);
  if (!FiniteAt(reference, centre) || !FiniteAt(test, centre)) return false;
  const double y0 = LuminanceAt(reference, centre);
  if (!(y0 * exposure_scale > kExposedFloor)) return false;
  constexpr std::array<std::array<int, 2>, 4> kNeighbours = {{{-1, 0}, {1, 0}, {0, -1}, {0, 1}}};
  for (const auto& d : kNeighbours) {
    const std::size_t n = Index(reference, x + d[0], y + d[1]);
    if (!FiniteAt(reference, n) || !FiniteAt(test, n)) return false;
    const double yn = LuminanceAt(reference, n);
    if (!(yn * exposure_scale > kExposedFloor)) return false;
    if (!(std::fabs(yn - y0) <= kSmoothRelativeGradient * y0)) return false;
  }
  return true;
}

std::vector<BandingBin> SmoothLevelsPerStop(const core::ImageRgba32f& reference,
                                            const core::ImageRgba32f& test, float exposure_stops,
                                            int min_stop, int max_stop) {
  const double exposure_scale = std::exp2(static_cast<double>(exposure_stops));
  const int bins = std::max(0, max_stop - min_stop + 1);
  std::vector<std::vector<Triple>> test_values(static_cast<std::size_t>(bins));
  std::vector<std::vector<Triple>> reference_values(static_cast<std::size_t>(bins));
  for (int y = 1; y + 1 < reference.height; ++y) {
    for (int x = 1; x + 1 < reference.width; ++x) {
      if (!LocallySmooth(reference, test, x, y, exposure_scale)) continue;
      const std::size_t i = Index(reference, x, y);
      const int k = static_cast<int>(std::floor(std::log2(LuminanceAt(reference, i) * exposure_scale)));
      if (k < min_stop || k > max_stop) continue;
      const auto b = static_cast<std::size_t>(k - min_stop);
      test_values[b].push_back(BitsAt(test, i));
      reference_values[b].push_back(BitsAt(reference, i));
    }
  }
  std::vector<BandingBin> out(static_cast<std::size_t>(bins));
  for (std::size_t b = 0; b < out.size(); ++b) {
    out[b].stop = min_stop + static_cast<int>(b);
    out[b].smooth_px = test_values[b].size();
    out[b].levels = CountDistinct(test_values[b]);
    out[b].reference_levels = CountDistinct(reference_values[b]);
  }
  return out;
}

}  // namespace xs::compare
