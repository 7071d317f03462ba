#include "raster/renderer.h"

#include <string>

#include "raster/renderer_impl.h"

namespace xs::raster {

std::vector<SampleOffset> SampleOffsets(formats::MsaaSamples msaa, SamplePattern pattern) {
  if (pattern == SamplePattern::kCentered || msaa == formats::MsaaSamples::k1x) {
    return std::vector<SampleOffset>(formats::SampleCount(msaa), SampleOffset{0, 0});
  }
  // Direct3D 10 standard positions in 1/16 px (Xenia draw_util.cc kD3D10StandardSamplePositions*), in EDRAM
  // storage order: 2x sample 0 is the top one, 1 the bottom one (draw_util.h
  // GetD3D10SampleIndexForGuest2xMSAA); 4x guest samples 0,1,2,3 (TL, BL, TR, BR) use host positions 0,2,1,3
  // (dxbc_shader_translator_om.cc).
  if (msaa == formats::MsaaSamples::k2x) return {{-4, -4}, {4, 4}};
  return {{-2, -6}, {-6, 2}, {6, -2}, {2, 6}};
}

Renderer::Renderer(RendererOptions options) : options_(options), impl_(std::make_unique<Impl>()) {
  impl_->options = options_;
}
Renderer::~Renderer() = default;

const EdramStorage& Renderer::Edram() const { return impl_->edram; }

core::Status Renderer::BeginPass(const TargetSetup& targets) {
  if (targets.width_px == 0 || targets.height_px == 0 || targets.width_px > kMaxTargetSizePx ||
      targets.height_px > kMaxTargetSizePx) {
    return core::MakeError("render target size " + std::to_string(targets.width_px) + "x" +
                           std::to_string(targets.height_px) + " is outside 1..8192");
  }
  if (targets.colors.size() > kMaxColorTargets) return core::MakeError("more than 4 colour targets");
  if (targets.colors.empty() && !targets.depth)
    return core::MakeError("a pass needs a colour or depth target");
  for (const ColorTargetSetup& c : targets.colors) {
    if (c.exp_bias < -32 || c.exp_bias > 31) return core::MakeError("color_exp_bias outside -32..31");
  }
  if (options_.bin_tile_px < kBlockSizePx || options_.bin_tile_px > kMaxBinTilePx ||
      options_.bin_tile_px % kBlockSizePx != 0) {
    return core::MakeError("bin tile size must be a multiple of 4 in 4..256");
  }
  Impl& impl = *impl_;
  impl.targets = targets;
  impl.commands.clear();
  impl.in_pass = true;
  impl.sample_offsets = SampleOffsets(targets.msaa, options_.sample_pattern);
  impl.samples = formats::SampleCount(targets.msaa);
  impl.bins_x = static_cast<int>((targets.width_px + options_.bin_tile_px - 1) / options_.bin_tile_px);
  impl.bins_y = static_cast<int>((targets.height_px + options_.bin_tile_px - 1) / options_.bin_tile_px);
  impl.stats = {};
  return core::OkStatus();
}

}  // namespace xs::raster
