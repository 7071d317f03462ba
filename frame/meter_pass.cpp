// "meter" (auto exposure only): the whole lit frame at 1/8 size under fp32 with exposure 0 (scale 1),
// metered by shaders_cpp/post/exposure.h (centre-weighted log-average / log-of-mean mix) and clamped to the
// auto-exposure range. Halo meters the previous frame; a still has none, so this pre-pass stands in.
#include <algorithm>

#include "core/stopwatch.h"
#include "frame/passes.h"

namespace xs::frame {

Expected<float> MeterExposure(const PreparedScene& prepared, const FrameOptions& options, FrameStats& stats) {
  const SteadyClock::time_point start = SteadyClock::now();
  FrameOptions meter = options;
  meter.scheme = HdrScheme{HdrSchemeKind::kFp32, {}};
  meter.width_px = std::max(1u, options.width_px / 8);
  meter.height_px = std::max(1u, options.height_px / 8);
  meter.msaa = MsaaSamples::k1x;
  Expected<LitFrame> metered = RenderLit(prepared, meter, 1.0f);
  if (!metered) return MakeError(metered.error().message);
  const shaders::RgbImage rgb = ToRgb(metered->exposed);
  const shaders::MeterResult reading =
      shaders::MeterImageStops(rgb.rgb, rgb.width, rgb.height, options.meter);
  stats.meter_stops = reading.stops;
  stats.passes.push_back(MakePass("meter", SecondsSince(start), 0));
  return shaders::TargetExposureStops(reading.stops, options.auto_exposure);
}

}  // namespace xs::frame
