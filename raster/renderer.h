// One pass of the pipeline (a Halo 3 frame runs two to four): bind a render-target set, record clears and
// draws, then execute them tile by tile into EDRAM and copy the surfaces out. The work is split as llvmpipe
// splits lp_setup from lp_rast: recording and binning (pass_recording.cpp), bands and bins
// (predicated_tiling.cpp), the fast block path (block_execute.h) and its independent reference twin
// (block_reference.h), depth/stencil (depth_stencil_test.h) and the block merge into EDRAM (edram_merge.h).
// Does not own: triangle setup (setup.h), blend arithmetic (output_merger.h), resolve with conversion
// (resolve.h), shading (PixelShader).
//
// Invariants (docs/architecture.md, llvmpipe's model):
//  - one bin tile is owned by one thread while the pass executes; bins never share a pixel;
//  - commands in a bin run in submission order;
//  - `threads = 0` executes synchronously on the calling thread;
//  - the bytes produced do not depend on the thread count, the bin size or the execution order of bins;
//  - EDRAM is zero when a Renderer is made and keeps its contents between passes, as the console's does; so a
//    pass rendered by predicated tiling equals the single-band pass when it clears its targets first (as
//    every predicated-tiling pass does: each band is cleared and resolved);
//  - the reference mode (every fast path off: one quad at a time, late depth, generic per-sample merge)
//    produces the same bytes as the fast path; tests compare them.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/status.h"
#include "raster/edram_storage.h"
#include "raster/output_merger.h"
#include "raster/setup.h"
#include "raster/shader.h"
#include "raster/state.h"
#include "raster/surface_image.h"
#include "xenos_formats/color_format.h"
#include "xenos_formats/edram.h"
#include "xenos_formats/hardware_unknowns.h"

namespace xs::raster {

// MSAA sample positions: [unknown] on Xenos (docs/evidence/xenos.md §5). Default: the Direct3D 10 standard
// positions Xenia substitutes, mapped to the storage order of EDRAM samples (0 = top-left, 1 = bottom-left, 2
// = top-right, 3 = bottom-right at 4x; 0 = top, 1 = bottom at 2x).
enum class SamplePattern : uint8_t { kD3D10Standard, kCentered };

struct SampleOffset {
  int32_t x, y;  // 1/16 px from the pixel centre
};
std::vector<SampleOffset> SampleOffsets(formats::MsaaSamples msaa, SamplePattern pattern);

struct RendererOptions {
  int threads = 0;  // 0: synchronous on the caller; N >= 1: N worker threads
  int bin_tile_px = kDefaultBinTilePx;
  bool reference = false;  // every fast path off
  SnapSettings snap;
  SamplePattern sample_pattern = SamplePattern::kD3D10Standard;
  FloatBlendPolicy float_blend = FloatBlendPolicy::kRefuse;
  formats::XenosUnknowns unknowns;
  uint32_t edram_tiles =
      formats::kEdramTileCount;  // < 2048 only in tests, to force predicated tiling on small targets
};

struct ColorTargetSetup {
  formats::ColorFormat format = formats::ColorFormat::k_8_8_8_8;
  int exp_bias = 0;  // RB_COLOR_INFO.color_exp_bias, -32..31
};

struct TargetSetup {
  uint32_t width_px = 0, height_px = 0;
  formats::MsaaSamples msaa = formats::MsaaSamples::k1x;
  std::vector<ColorTargetSetup> colors;
  std::optional<formats::DepthFormat> depth;
};

// The render-target set of `targets` as xenos_formats describes it (for its EDRAM footprint and
// predicated-tiling plan): size, MSAA, the colour formats in order, the depth format.
formats::RenderTargetSet RenderTargetSetOf(const TargetSetup& targets);

enum class Topology : uint8_t { kTriangleList, kTriangleStrip };

struct DrawCall {
  Topology topology = Topology::kTriangleList;
  uint32_t vertex_count = 0;  // non-indexed draws use vertices 0..vertex_count-1
  std::span<const uint16_t> indices16;
  std::span<const uint32_t> indices32;  // at most one index span is set
  VertexStage vertex_stage;
  int varying_count = 0;
  const PixelShader* pixel_shader = nullptr;  // must outlive EndPass
  PipelineState state;
};

struct PassStats {
  uint32_t bands = 1;  // predicated-tiling bands (passes of the tiled frame over the screen; 1 = fits EDRAM)
  uint32_t edram_tiles = 0;
  uint64_t triangles_in = 0, triangles_setup = 0, draws = 0;
};

struct PassOutput {
  std::vector<SurfaceImage> colors;
  std::optional<SurfaceImage> depth;
  PassStats stats;
};

class Renderer {
 public:
  explicit Renderer(RendererOptions options = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Starts a pass on a target set. Errors: sizes out of range, more than 4 colour targets.
  core::Status BeginPass(const TargetSetup& targets);
  // Clears write raw bit patterns (docs/evidence/xenos.md §4.4), like the resolve-clear of the hardware. A
  // clear of a target the set lacks does nothing. Errors: outside BeginPass/EndPass (as for Draw: the
  // command would be dropped by the next BeginPass).
  core::Status ClearColor(int target, formats::PackedPixel bits);
  core::Status ClearDepthStencil(uint32_t packed_bits);
  // Writes a depth/stencil surface copied out of an earlier pass (same size, format and sample count) back
  // into EDRAM, in command order, as Halo 3's depth-restore shaders do between its passes. Errors: outside
  // BeginPass/EndPass, a target set without depth, a surface that does not match it.
  core::Status RestoreDepthStencil(SurfaceImage image);
  // Runs the vertex stage and setup now, bins the triangles; pixels are produced by EndPass.
  // Errors: blending into an fp16/fp32 target under FloatBlendPolicy::kRefuse, bad index ranges, no shader.
  core::Status Draw(const DrawCall& draw);
  // Executes every recorded command (in predicated-tiling bands when the set exceeds EDRAM) and, unless
  // `copy_out` is false, copies the surfaces out of EDRAM. Without copy-out a single-band pass's pixels stay
  // in EDRAM (Edram()), as on the console before a resolve; predicated tiling always copies each band out.
  PassOutput EndPass(bool copy_out = true);

  const RendererOptions& Options() const { return options_; }
  const EdramStorage& Edram() const;

 private:
  struct Impl;
  RendererOptions options_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace xs::raster
