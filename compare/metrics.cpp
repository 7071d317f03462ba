#include "compare/metrics.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace xs::compare {
namespace {

using Rgb = std::array<float, 3>;

void CheckSameSize(const core::ImageRgba32f& reference, const core::ImageRgba32f& test) {
  const auto expected =
      static_cast<std::size_t>(reference.width) * static_cast<std::size_t>(reference.height) * 4u;
  if (reference.width != test.width || reference.height != test.height ||
      reference.pixels.size() != expected || test.pixels.size() != expected) {
    std::fprintf(
        stderr,
        "xenoscope: internal error: compare metrics on images of different sizes: reference %dx%d (%zu "
        "floats), test %dx%d (%zu floats)\n",
        reference.width, reference.height, reference.pixels.size(), test.width, test.height,
        test.pixels.size());
    std::abort();
  }
}

Rgb PixelAt(const core::ImageRgba32f& image, std::size_t index) {
  return {image.pixels[index * 4], image.pixels[index * 4 + 1], image.pixels[index * 4 + 2]};
}

bool Finite(const Rgb& c) { return std::isfinite(c[0]) && std::isfinite(c[1]) && std::isfinite(c[2]); }

Rgb Exposed(const Rgb& c, double exposure_scale) {
  return {static_cast<float>(c[0] * exposure_scale), static_cast<float>(c[1] * exposure_scale),
          static_cast<float>(c[2] * exposure_scale)};
}

using Triple = std::array<uint32_t, 3>;

Triple BitsOf(const Rgb& c) {
  Triple bits{};
  for (int i = 0; i < 3; ++i) bits[i] = std::bit_cast<uint32_t>(c[i] == 0.0f ? 0.0f : c[i]);  // -0 -> +0
  return bits;
}

uint64_t CountDistinct(std::vector<Triple> values) {
  std::sort(values.begin(), values.end());
  return static_cast<uint64_t>(std::unique(values.begin(), values.end()) - values.begin());
}

// Per-pixel facts ComputeMetrics needs more than once.
struct PixelFacts {
  bool finite = false;
  bool clipped = false;
  double exposed_luminance = 0.0;  // E Y(r)
};

BandLevels Band(const core::ImageRgba32f& reference, const core::ImageRgba32f& test,
                const std::vector<PixelFacts>& facts, const std::vector<std::size_t>& candidates,
                double low_q, double high_q) {
  BandLevels band;
  if (candidates.empty()) return band;
  std::vector<double> sorted;
  sorted.reserve(candidates.size());
  for (std::size_t i : candidates) sorted.push_back(facts[i].exposed_luminance);
  std::sort(sorted.begin(), sorted.end());
  band.low_luminance = NearestRankPercentile(sorted, low_q);
  band.high_luminance = NearestRankPercentile(sorted, high_q);
  std::vector<Triple> test_values, reference_values;
  for (std::size_t i : candidates) {
    const double y = facts[i].exposed_luminance;
    if (y < band.low_luminance || y > band.high_luminance) continue;
    test_values.push_back(BitsOf(PixelAt(test, i)));
    reference_values.push_back(BitsOf(PixelAt(reference, i)));
  }
  band.pixels = test_values.size();
  band.levels = CountDistinct(std::move(test_values));
  band.reference_levels = CountDistinct(std::move(reference_values));
  return band;
}

}  // namespace

double Luminance(float r, float g, float b) {
  return 0.2126 * static_cast<double>(r) + 0.7152 * static_cast<double>(g) + 0.0722 * static_cast<double>(b);
}

double PixelRelativeError(const Rgb& reference, const Rgb& test, double floor_scene) {
  double largest_difference = 0.0;
  double magnitude = floor_scene;
  for (int i = 0; i < 3; ++i) {
    largest_difference = std::max(
        largest_difference, std::fabs(static_cast<double>(test[i]) - static_cast<double>(reference[i])));
    magnitude = std::max(magnitude, static_cast<double>(reference[i]));
  }
  return largest_difference / magnitude;
}

bool PixelClipped(const Rgb& reference_exposed, const Rgb& scheme_max_exposed) {
  for (int i = 0; i < 3; ++i) {
    if (reference_exposed[i] > scheme_max_exposed[i]) return true;
  }
  return false;
}

double NearestRankPercentile(const std::vector<double>& sorted, double q) {
  const double n = static_cast<double>(sorted.size());
  double rank = std::ceil(q * n / 100.0);  // q n is exact for the integer q and n used here
  rank = std::clamp(rank, 1.0, n);
  return sorted[static_cast<std::size_t>(rank) - 1u];
}

SchemeMetrics ComputeMetrics(const core::ImageRgba32f& reference, const core::ImageRgba32f& test,
                             const MetricParams& params) {
  CheckSameSize(reference, test);
  const double exposure_scale = std::exp2(static_cast<double>(params.exposure_stops));
  const double floor_scene = kExposedFloor / exposure_scale;
  const std::size_t count =
      static_cast<std::size_t>(reference.width) * static_cast<std::size_t>(reference.height);

  SchemeMetrics m;
  m.pixels = count;
  const int bin_count = std::max(0, params.max_stop - params.min_stop + 1);
  m.stops.resize(static_cast<std::size_t>(bin_count));
  for (int k = 0; k < bin_count; ++k) m.stops[static_cast<std::size_t>(k)].stop = params.min_stop + k;
  std::vector<double> bin_sums(m.stops.size(), 0.0);

  std::vector<PixelFacts> facts(count);
  std::vector<std::size_t> lit, lit_unclipped;
  double error_sum = 0.0, unclipped_error_sum = 0.0;
  uint64_t finite_px = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const Rgb r = PixelAt(reference, i), t = PixelAt(test, i);
    PixelFacts& f = facts[i];
    f.finite = Finite(r) && Finite(t);
    if (!f.finite) {
      ++m.nonfinite_px;
      continue;
    }
    ++finite_px;
    f.clipped = PixelClipped(Exposed(r, exposure_scale), params.scheme_max_exposed);
    f.exposed_luminance = Luminance(r[0], r[1], r[2]) * exposure_scale;
    if (f.clipped) ++m.clipped_px;

    const double e = PixelRelativeError(r, t, floor_scene);
    error_sum += e;
    if (!f.clipped) unclipped_error_sum += e;
    m.max_relative_error = std::max(m.max_relative_error, e);

    const double y = f.exposed_luminance;
    if (y > kExposedFloor) {
      lit.push_back(i);
      if (!f.clipped) lit_unclipped.push_back(i);
    }
    if (!(y > 0.0) || std::log2(y) < params.min_stop) {
      ++m.below_range_px;
    } else {
      const int k = static_cast<int>(std::floor(std::log2(y)));
      if (k > params.max_stop) {
        ++m.above_range_px;
      } else {
        const auto b = static_cast<std::size_t>(std::max(k, params.min_stop) - params.min_stop);
        ++m.stops[b].pixels;
        bin_sums[b] += e;
        m.stops[b].max_relative_error = std::max(m.stops[b].max_relative_error, e);
      }
    }
  }
  m.mean_relative_error = finite_px > 0 ? error_sum / static_cast<double>(finite_px) : 0.0;
  const uint64_t unclipped_px = finite_px - m.clipped_px;
  m.mean_relative_error_unclipped =
      unclipped_px > 0 ? unclipped_error_sum / static_cast<double>(unclipped_px) : 0.0;
  m.clipped_fraction = count > 0 ? static_cast<double>(m.clipped_px) / static_cast<double>(count) : 0.0;
  m.lit_px = lit.size();
  for (std::size_t b = 0; b < m.stops.size(); ++b) {
    if (m.stops[b].pixels > 0)
      m.stops[b].mean_relative_error = bin_sums[b] / static_cast<double>(m.stops[b].pixels);
  }
  m.dark = Band(reference, test, facts, lit, 1.0, 10.0);
  m.bright = Band(reference, test, facts, lit_unclipped, 90.0, 99.0);
  m.banding = SmoothLevelsPerStop(reference, test, params.exposure_stops, params.min_stop, params.max_stop);
  return m;
}

std::array<uint8_t, 3> HeatMapColor(double relative_error) {
  // Control points every 2 stops from 2^-12 to 2^0.
  static constexpr std::array<std::array<double, 3>, 7> kRamp = {{
      {0, 0, 0},        // 2^-12
      {0, 0, 255},      // 2^-10
      {0, 255, 255},    // 2^-8
      {0, 255, 0},      // 2^-6
      {255, 255, 0},    // 2^-4
      {255, 0, 0},      // 2^-2
      {255, 255, 255},  // 2^0
  }};
  if (std::isnan(relative_error) || relative_error <= 0.0) return {0, 0, 0};
  const double position = std::clamp((std::log2(relative_error) + 12.0) / 2.0, 0.0, 6.0);
  const auto low = static_cast<std::size_t>(std::min(std::floor(position), 5.0));
  const double f = position - static_cast<double>(low);
  std::array<uint8_t, 3> out{};
  for (int c = 0; c < 3; ++c) {
    const double v = kRamp[low][c] + (kRamp[low + 1][c] - kRamp[low][c]) * f;
    out[c] = static_cast<uint8_t>(std::lround(std::clamp(v, 0.0, 255.0)));
  }
  return out;
}

core::ImageRgba8 ErrorHeatMap(const core::ImageRgba32f& reference, const core::ImageRgba32f& test,
                              const MetricParams& params) {
  CheckSameSize(reference, test);
  const double exposure_scale = std::exp2(static_cast<double>(params.exposure_stops));
  const double floor_scene = kExposedFloor / exposure_scale;
  const std::size_t count =
      static_cast<std::size_t>(reference.width) * static_cast<std::size_t>(reference.height);
  core::ImageRgba8 out;
  out.width = reference.width;
  out.height = reference.height;
  out.pixels.resize(count * 4);
  for (std::size_t i = 0; i < count; ++i) {
    const Rgb r = PixelAt(reference, i), t = PixelAt(test, i);
    std::array<uint8_t, 3> color{255, 0, 255};
    if (Finite(r) && Finite(t) && !PixelClipped(Exposed(r, exposure_scale), params.scheme_max_exposed)) {
      color = HeatMapColor(PixelRelativeError(r, t, floor_scene));
    }
    for (int c = 0; c < 3; ++c) out.pixels[i * 4 + static_cast<std::size_t>(c)] = color[c];
    out.pixels[i * 4 + 3] = 255;
  }
  return out;
}

}  // namespace xs::compare
