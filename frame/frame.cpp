// The frame's orchestration: the passes (passes.h, one file each) in the talk's order, their target sets and
// the per-frame report. What a pass draws lives in its file; the shared helpers in pass_common.h.
#include "frame/frame.h"

#include <cmath>

#include "core/stopwatch.h"
#include "core/terminal_progress.h"
#include "frame/passes.h"
#include "scenes/unlit_draw.h"
#include "xenos_formats/format_traits.h"

namespace xs::frame {

const char* BlendOutcomeName(BlendOutcome outcome) {
  switch (outcome) {
    case BlendOutcome::kNone:
      return "none";
    case BlendOutcome::kExact:
      return "exact";
    case BlendOutcome::kHost:
      return "host";
    case BlendOutcome::kEmulated:
      return "emulated";
    case BlendOutcome::kSkipped:
      return "skipped";
  }
  return "?";
}

core::Expected<LitFrame> RenderLit(const PreparedScene& prepared, const FrameOptions& options,
                                   float exposure) {
  const scenes::Scene& scene = prepared.scene;
  const float aspect = static_cast<float>(options.width_px) / static_cast<float>(options.height_px);
  core::Expected<glm::mat4> clip = scenes::ClipFromWorld(scene.camera, aspect);
  if (!clip) return core::MakeError("scene '" + scene.source + "': " + clip.error().message);
  LitContext context{.prepared = prepared,
                     .options = options,
                     .exposure = exposure,
                     .clip = *clip,
                     .eye = scene.camera.position,
                     .formats = SchemeTargetFormats(options.scheme)};
  LitFrame lit;
  raster::RendererOptions renderer_options;
  renderer_options.threads = options.threads;
  renderer_options.unknowns = options.unknowns;

  core::Expected<AlbedoNormal> gbuffer = RenderAlbedoNormal(context, renderer_options, lit.stats.passes);
  if (!gbuffer) return core::MakeError(gbuffer.error().message);
  lit.geometry_coverage.reserve(gbuffer->images.normal.pixels.size() / 4);
  for (size_t i = 3; i < gbuffer->images.normal.pixels.size(); i += 4)
    lit.geometry_coverage.push_back(gbuffer->images.normal.pixels[i]);

  // Static lighting, sky, dynamic lights and transparents: one target set, executed once at EndPass.
  bool can_blend = true;
  for (formats::ColorFormat f : context.formats) can_blend = can_blend && formats::Traits(f).Blendable();
  renderer_options.float_blend = raster::FloatBlendPolicy::kRefuse;
  if (context.fp32() || (!can_blend && options.float_blend == FloatBlend::kEmulate))
    renderer_options.float_blend = raster::FloatBlendPolicy::kHost;
  context.skip_blended =
      !context.fp32() && !can_blend && options.float_blend == FloatBlend::kSkipBlendedDraws;

  raster::Renderer renderer(renderer_options);
  if (core::Status ok = BeginLightingTargets(renderer, context, *gbuffer->output.depth); !ok)
    return core::MakeError(ok.error().message);
  DrawStore store;
  const core::SteadyClock::time_point static_start = core::SteadyClock::now();
  core::Expected<uint64_t> static_draws = DrawStaticLighting(renderer, store, context, gbuffer->images);
  if (!static_draws) return core::MakeError(static_draws.error().message);
  const core::SteadyClock::time_point sky_start = core::SteadyClock::now();
  core::Expected<uint64_t> sky_draws = DrawSky(renderer, store, context);
  if (!sky_draws) return core::MakeError(sky_draws.error().message);
  const core::SteadyClock::time_point lights_start = core::SteadyClock::now();
  core::Expected<uint64_t> light_draws =
      DrawDynamicLights(renderer, store, context, gbuffer->images, *gbuffer->output.depth);
  if (!light_draws) return core::MakeError(light_draws.error().message);
  const core::SteadyClock::time_point transparents_start = core::SteadyClock::now();
  core::Expected<uint64_t> transparent_draws = DrawTransparents(renderer, store, context);
  if (!transparent_draws) return core::MakeError(transparent_draws.error().message);
  const core::SteadyClock::time_point record_end = core::SteadyClock::now();
  raster::PassOutput output = renderer.EndPass();
  const double execute_s = core::SecondsSince(record_end);

  // Recording (vertex stage, setup, binning) is timed per pass; the tiles execute once for the whole target
  // set, which is its own line.
  const uint64_t drawn_lights = context.skip_blended ? 0 : *light_draws;
  const uint64_t drawn_transparents = context.skip_blended ? 0 : *transparent_draws;
  FrameStats& stats = lit.stats;
  stats.passes.push_back(MakePass("static lighting", core::SecondsBetween(static_start, sky_start),
                                  *static_draws, &output, false));
  stats.passes.push_back(
      MakePass("sky", core::SecondsBetween(sky_start, lights_start), *sky_draws, &output, false));
  stats.passes.push_back(MakePass("dynamic lights", core::SecondsBetween(lights_start, transparents_start),
                                  drawn_lights, &output, false));
  stats.passes.push_back(MakePass("transparents", core::SecondsBetween(transparents_start, record_end),
                                  drawn_transparents, &output, false));
  stats.passes.push_back(MakePass("lighting tiles", execute_s,
                                  *static_draws + *sky_draws + drawn_lights + drawn_transparents, &output));
  stats.blended_draws = *light_draws + *transparent_draws;
  if (stats.blended_draws == 0) {
    stats.blending = BlendOutcome::kNone;
  } else if (context.fp32()) {
    stats.blending = BlendOutcome::kHost;
  } else if (can_blend) {
    stats.blending = BlendOutcome::kExact;
  } else {
    stats.blending = context.skip_blended ? BlendOutcome::kSkipped : BlendOutcome::kEmulated;
  }
  stats.edram_tiles = output.stats.edram_tiles;
  stats.predicated_passes = output.stats.bands;
  for (formats::ColorFormat f : context.formats)
    stats.bytes_per_pixel += formats::Traits(f).bits_per_pixel / 8;

  const core::SteadyClock::time_point resolve_start = core::SteadyClock::now();
  core::Expected<ResolvedFrame> resolved = ResolveTargets(context, output);
  if (!resolved) return core::MakeError(resolved.error().message);
  lit.exposed = std::move(resolved->exposed);
  lit.target_names = std::move(resolved->target_names);
  lit.targets = std::move(output.colors);
  stats.passes.push_back(MakePass("resolve", core::SecondsSince(resolve_start), 0));
  return lit;
}

core::Status CheckFrameSize(uint32_t width_px, uint32_t height_px, formats::MsaaSamples msaa) {
  if (width_px == 0 || height_px == 0 || width_px > raster::kMaxTargetSizePx ||
      height_px > raster::kMaxTargetSizePx)
    return core::MakeError("frame size " + std::to_string(width_px) + "x" + std::to_string(height_px) +
                           " is outside 1.." + std::to_string(raster::kMaxTargetSizePx));
  const uint64_t pixel_samples = static_cast<uint64_t>(width_px) * height_px * formats::SampleCount(msaa);
  if (pixel_samples > kMaxFramePixelSamples)
    return core::MakeError("frame " + std::to_string(width_px) + "x" + std::to_string(height_px) + " at " +
                           std::string(formats::MsaaName(msaa)) + " MSAA is " +
                           std::to_string(pixel_samples) + " pixel samples, more than the frame's limit of " +
                           std::to_string(kMaxFramePixelSamples));
  return core::OkStatus();
}

core::Expected<FrameResult> RenderFrame(const PreparedScene& prepared, const FrameOptions& options) {
  const core::SteadyClock::time_point frame_start = core::SteadyClock::now();
  if (core::Status size = CheckFrameSize(options.width_px, options.height_px, options.msaa); !size)
    return size.error();
  core::TerminalProgress progress("xenoscope frame " + options.scheme.Name());
  auto stage = [&](const std::string& text) {
    if (options.progress) progress.Stage(text);
  };

  FrameStats meter;  // the meter's line and reading, when the exposure is automatic
  float exposure_stops = 0.0f;
  if (options.exposure_stops) {
    exposure_stops = *options.exposure_stops;
  } else {
    stage("meter");
    core::Expected<float> metered = MeterExposure(prepared, options, meter);
    if (!metered) return core::MakeError(metered.error().message);
    exposure_stops = *metered;
  }
  if (!std::isfinite(exposure_stops)) return core::MakeError("exposure is not finite");
  const float exposure = shaders::ExposureScale(exposure_stops);

  stage("passes");
  core::Expected<LitFrame> lit = RenderLit(prepared, options, exposure);
  if (!lit) return core::MakeError(lit.error().message);

  stage("postprocess");
  FrameResult result;
  const core::SteadyClock::time_point post_start = core::SteadyClock::now();
  Postprocess(options, exposure, lit->exposed, result);
  result.stats = std::move(lit->stats);
  result.stats.passes.insert(result.stats.passes.begin(), meter.passes.begin(), meter.passes.end());
  result.stats.passes.push_back(MakePass("postprocess", core::SecondsSince(post_start), 0));
  result.stats.exposure_stops = exposure_stops;
  result.stats.meter_stops = meter.meter_stops;
  result.exposed = std::move(lit->exposed);
  result.targets = std::move(lit->targets);
  result.target_names = std::move(lit->target_names);
  result.stats.total_seconds = core::SecondsSince(frame_start);
  return result;
}

}  // namespace xs::frame
