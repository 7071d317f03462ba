// Internal to frame/: the passes of one frame, one file each, in the order frame.cpp runs them (the --stats
// names are frame.h's). Owns: their signatures. Each pass records its draws into the renderer it is given;
// the lighting passes share one target set, whose tiles execute once at EndPass.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "core/image_io.h"
#include "core/status.h"
#include "frame/frame.h"
#include "frame/pass_common.h"
#include "raster/renderer.h"
#include "shaders_cpp/post/bloom_chain.h"

namespace xs::frame {

// The lit part of one frame at one size: the scheme's targets, the exposed radiance reconstructed from them
// and the frame's statistics (passes and blending; exposure and meter are RenderFrame's). frame.cpp.
struct LitFrame {
  std::vector<raster::SurfaceImage> targets;
  std::vector<std::string> target_names;
  core::ImageRgba32f exposed;
  // Per pixel, row-major: the alpha of the albedo+normal pass's normal target (1 where an opaque or masked
  // mesh was drawn, 0 on the background, the covered fraction on an MSAA edge); the meter weights by it.
  std::vector<float> geometry_coverage;
  FrameStats stats;
};
core::Expected<LitFrame> RenderLit(const PreparedScene& prepared, const FrameOptions& options,
                                   float exposure);

// "meter" (meter_pass.cpp): the frame at 1/8 size under fp32 at exposure 0, metered; returns the exposure in
// stops and sets stats.meter_stops and the pass line.
core::Expected<float> MeterExposure(const PreparedScene& prepared, const FrameOptions& options,
                                    FrameStats& stats);
// The meter's reading of a lit frame: exposure.h's meter with the centre weighting times meter_pass.cpp's
// geometry-over-background weight.
shaders::MeterResult MeterLitFrame(const LitFrame& lit, const FrameOptions& options);

// "albedo+normal" (albedo_normal_pass.cpp): opaque and masked meshes into RT0 = albedo, RT1 = normal and
// D24S8, in a target set of its own; returns its output (the depth for the restore) and its decoded images.
struct AlbedoNormal {
  raster::PassOutput output;
  GBufferImages images;
};
core::Expected<AlbedoNormal> RenderAlbedoNormal(const LitContext& context,
                                                const raster::RendererOptions& options,
                                                std::vector<PassStats>& passes);

// Depth restore (depth_restore_pass.cpp): begins the lighting target set (the scheme's colour targets,
// cleared, and D24S8), with the depth and stencil of the albedo+normal pass restored into it.
core::Status BeginLightingTargets(raster::Renderer& renderer, const LitContext& context,
                                  const raster::SurfaceImage& depth);

// "static lighting" (static_lighting_pass.cpp): the opaque meshes again, depth EQUAL, lit by the SH probe,
// area specular, environment and the sun. Returns the draw count.
core::Expected<uint64_t> DrawStaticLighting(raster::Renderer& renderer, DrawStore& store,
                                            const LitContext& context, const GBufferImages& gbuffer);

// "sky" (sky_pass.cpp): one screen triangle at the far plane where depth is still clear. Returns 0 or 1.
core::Expected<uint64_t> DrawSky(raster::Renderer& renderer, DrawStore& store, const LitContext& context);

// "dynamic lights" (dynamic_lights_pass.cpp): per punctual light, the meshes it reaches, ONE/ONE, only on the
// screen tiles whose surfaces (`depth`: the albedo+normal pass's depth) can be in its range. Returns the
// blended draws (counted also when context.skip_blended drops them).
core::Expected<uint64_t> DrawDynamicLights(raster::Renderer& renderer, DrawStore& store,
                                           const LitContext& context, const GBufferImages& gbuffer,
                                           const raster::SurfaceImage& depth);

// "transparents" (transparents_pass.cpp): blended meshes back to front, SrcAlpha/InvSrcAlpha. Returns the
// blended draws (counted also when context.skip_blended drops them).
core::Expected<uint64_t> DrawTransparents(raster::Renderer& renderer, DrawStore& store,
                                          const LitContext& context);

// "resolve" (resolve_pass.cpp): the targets resolved and reconstructed to exposed radiance (alpha 1).
struct ResolvedFrame {
  core::ImageRgba32f exposed;
  std::vector<std::string> target_names;  // "rt0 k_8_8_8_8", ...
};
core::Expected<ResolvedFrame> ResolveTargets(const LitContext& context, const raster::PassOutput& output);

// "postprocess" (postprocess_pass.cpp): bloom, colour matrix, contrast, tone curve and display transfer of
// `exposed` into result.display; result.radiance = exposed / exposure.
void Postprocess(const FrameOptions& options, float exposure, const core::ImageRgba32f& exposed,
                 FrameResult& result);

// RGB of an RGBA image, for the meter and the bloom.
shaders::RgbImage ToRgb(const core::ImageRgba32f& image);

}  // namespace xs::frame
