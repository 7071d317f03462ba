// The private state of a Renderer, shared by its two halves as in llvmpipe's setup/rasterizer split: the
// recording half (pass_recording.cpp: vertex stage, triangle setup, binning, commands) and the executing half
// (predicated_tiling.cpp: EDRAM placement in bands, bin execution, copy-out). Owns: Renderer::Impl and the
// worker arena. Does not own: what a bin's execution reads (band_context.h) or the commands
// (pass_commands.h).
#pragma once

#include <tbb/task_arena.h>

#include <cstdint>
#include <memory>
#include <vector>

#include "core/parallel_for.h"
#include "raster/edram_storage.h"
#include "raster/pass_commands.h"
#include "raster/renderer.h"
#include "raster/setup.h"

namespace xs::raster {

struct Renderer::Impl {
  RendererOptions options;
  TargetSetup targets;
  bool in_pass = false;
  std::vector<Command> commands;
  EdramStorage edram;
  std::vector<SampleOffset> sample_offsets;
  uint32_t samples = 1;
  int bins_x = 0, bins_y = 0;
  PassStats stats;
  std::unique_ptr<tbb::task_arena> arena;
  std::vector<ProjectedVertex> projected_scratch;  // ProjectVertex of each of the draw's vertices
  std::vector<Vec4> vertex_scratch;  // the draw's vertices, packed: position and the used varyings

  // Runs f(0..count-1): on the caller when options.threads <= 0, else on the renderer's own worker arena.
  template <typename F>
  void RunParallel(uint64_t count, const F& f) {
    if (options.threads <= 0 || count <= 1) {
      for (uint64_t i = 0; i < count; ++i) f(i);
      return;
    }
    if (!arena) arena = std::make_unique<tbb::task_arena>(options.threads);
    arena->execute([&] { core::ParallelFor(uint64_t{0}, count, f); });
  }
};

}  // namespace xs::raster
