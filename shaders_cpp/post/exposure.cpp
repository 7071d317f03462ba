#include "shaders_cpp/post/exposure.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include "shaders_cpp/math/transcendentals.h"

namespace xs::shaders {
namespace {

constexpr float NonNegative(float x) { return x > 0.0f ? x : 0.0f; }  // NaN -> 0

// Accumulates the meter's sums in sample order.
class MeterAccumulator {
 public:
  void Add(float intensity, float weight) {
    const float i = NonNegative(intensity);
    const float w = NonNegative(weight);
    weight_sum_ += w;
    weighted_log_sum_ += static_cast<double>(w) * static_cast<double>(Log2(i + kExposureLogEpsilon));
    weighted_intensity_sum_ += static_cast<double>(w) * static_cast<double>(i);
  }

  MeterResult Result(float log_mean_mix) const {
    MeterResult result;
    if (!(weight_sum_ > 0.0)) {
      const float black = Log2(kExposureLogEpsilon);
      return {black, black, black};
    }
    result.log_average_stops = static_cast<float>(weighted_log_sum_ / weight_sum_);
    const float mean = static_cast<float>(weighted_intensity_sum_ / weight_sum_);
    result.log_of_mean_stops = Log2(kExposureLogEpsilon + mean);
    result.stops = log_mean_mix * result.log_of_mean_stops + (1.0f - log_mean_mix) * result.log_average_stops;
    return result;
  }

 private:
  double weight_sum_ = 0.0;
  double weighted_log_sum_ = 0.0;
  double weighted_intensity_sum_ = 0.0;
};

}  // namespace

MeterResult MeterStops(std::span<const MeterSample> samples, float log_mean_mix) {
  MeterAccumulator accumulator;
  for (const MeterSample& sample : samples) accumulator.Add(sample.intensity, sample.weight);
  return accumulator.Result(log_mean_mix);
}

float CentreWeight(float u, float v, const CentreWeighting& mask) {
  const float x = 2.0f * u - 1.0f;
  const float y = 2.0f * v - 1.0f;
  const float gauss = Exp(-(x * x + y * y) / (2.0f * mask.sigma * mask.sigma));
  return mask.floor + (1.0f - mask.floor) * gauss;
}

MeterResult MeterImageStops(std::span<const glm::vec3> rgb, int width, int height,
                            const ExposureMeterParams& params) {
  if (width < 0 || height < 0 || rgb.size() != static_cast<size_t>(width) * static_cast<size_t>(height)) {
    std::fprintf(stderr, "MeterImageStops: rgb.size() = %zu, width = %d, height = %d\n", rgb.size(), width,
                 height);
    std::abort();
  }
  MeterAccumulator accumulator;
  for (int y = 0; y < height; ++y) {
    const float v = (static_cast<float>(y) + 0.5f) / static_cast<float>(height);
    for (int x = 0; x < width; ++x) {
      const float u = (static_cast<float>(x) + 0.5f) / static_cast<float>(width);
      const float weight = params.centre_weighted ? CentreWeight(u, v, params.mask) : 1.0f;
      const size_t index = static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x);
      accumulator.Add(ColorIntensity(rgb[index], params.intensity), weight);
    }
  }
  return accumulator.Result(params.log_mean_mix);
}

float TargetExposureStops(float meter_stops, const AutoExposureParams& params) {
  const float target = params.brightness_target_stops - meter_stops;
  if (target < params.min_stops) return params.min_stops;
  if (target > params.max_stops) return params.max_stops;
  return target;
}

float AdaptExposureStops(float current_stops, float target_stops, float dt_s, float time_constant_s) {
  if (!(dt_s > 0.0f)) return current_stops;
  if (!(time_constant_s > 0.0f)) return target_stops;
  const float keep = Exp(-dt_s / time_constant_s);
  return target_stops + (current_stops - target_stops) * keep;
}

float ExposureScale(float exposure_stops) { return Exp2(exposure_stops); }

float HdrRetrievePixelThreshold(float stops) {
  const float max_stops = kHdrRetrieveMinStops + kHdrRetrieveSpanStops;
  const float v =
      stops > kHdrRetrieveMinStops ? (stops < max_stops ? stops : max_stops) : kHdrRetrieveMinStops;
  return (v - kHdrRetrieveMinStops) / kHdrRetrieveSpanStops * static_cast<float>(kHdrRetrievePixels);
}

uint32_t HdrRetrievePixelCount(float stops) {
  const float threshold = HdrRetrievePixelThreshold(stops);
  const float count = std::ceil(threshold);  // integers i in [0, N) number ceil(N) for N >= 0
  const uint32_t pixels = static_cast<uint32_t>(count);
  return pixels < kHdrRetrievePixels ? pixels : kHdrRetrievePixels;
}

float HdrRetrieveStopsFromPixelCount(uint32_t count) {
  return kHdrRetrieveSpanStops * static_cast<float>(count) / static_cast<float>(kHdrRetrievePixels) +
         kHdrRetrieveMinStops;
}

}  // namespace xs::shaders
