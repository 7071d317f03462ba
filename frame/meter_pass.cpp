// "meter" (auto exposure only): the whole lit frame at 1/8 size under fp32 with exposure 0 (scale 1),
// metered by shaders_cpp/post/exposure.h (centre-weighted log-average / log-of-mean mix) and clamped to the
// auto-exposure range. Halo meters the previous frame; a still has none, so this pre-pass stands in.
//
// Geometry over background (ours; Halo's weight texture was not recovered): each pixel's weight is the
// centre weight times bg + (1 - bg) c, with c the albedo+normal pass's coverage of the pixel (LitFrame's
// geometry_coverage: opaque and masked meshes; transparents and the sky count as background) and
// bg = FrameOptions::meter_background_weight. Without it a model in a small part of a dark environment
// (a studio map whose bright part is small) was metered by the background: the exposure went up by the
// background's darkness and the model clipped (tests/frame/meter_weighting_test.cpp measures it).
#include <algorithm>
#include <vector>

#include "core/stopwatch.h"
#include "frame/passes.h"

namespace xs::frame {

shaders::MeterResult MeterLitFrame(const LitFrame& lit, const FrameOptions& options) {
  const shaders::RgbImage rgb = ToRgb(lit.exposed);
  const shaders::ExposureMeterParams& params = options.meter;
  const float bg = std::clamp(options.meter_background_weight, 0.0f, 1.0f);
  const size_t count = static_cast<size_t>(rgb.width) * static_cast<size_t>(rgb.height);
  std::vector<shaders::MeterSample> samples(count);
  for (int y = 0; y < rgb.height; ++y) {
    const float v = (static_cast<float>(y) + 0.5f) / static_cast<float>(rgb.height);
    for (int x = 0; x < rgb.width; ++x) {
      const float u = (static_cast<float>(x) + 0.5f) / static_cast<float>(rgb.width);
      const size_t i = static_cast<size_t>(y) * static_cast<size_t>(rgb.width) + static_cast<size_t>(x);
      const float centre = params.centre_weighted ? shaders::CentreWeight(u, v, params.mask) : 1.0f;
      const float coverage = i < lit.geometry_coverage.size() ? lit.geometry_coverage[i] : 0.0f;
      samples[i].intensity = shaders::ColorIntensity(rgb.rgb[i], params.intensity);
      samples[i].weight = centre * (bg + (1.0f - bg) * coverage);
    }
  }
  return shaders::MeterStops(samples, params.log_mean_mix);
}

core::Expected<float> MeterExposure(const PreparedScene& prepared, const FrameOptions& options,
                                    FrameStats& stats) {
  const core::SteadyClock::time_point start = core::SteadyClock::now();
  FrameOptions meter = options;
  meter.scheme = formats::HdrScheme{formats::HdrSchemeKind::kFp32, {}};
  meter.width_px = std::max(1u, options.width_px / 8);
  meter.height_px = std::max(1u, options.height_px / 8);
  meter.msaa = formats::MsaaSamples::k1x;
  core::Expected<LitFrame> metered = RenderLit(prepared, meter, 1.0f);
  if (!metered) return core::MakeError(metered.error().message);
  const shaders::MeterResult reading = MeterLitFrame(*metered, options);
  stats.meter_stops = reading.stops;
  stats.passes.push_back(MakePass("meter", core::SecondsSince(start), 0));
  return shaders::TargetExposureStops(reading.stops, options.auto_exposure);
}

}  // namespace xs::frame
