// The commands a pass records for its bins to execute, in submission order: clears, depth/stencil restores
// and draws with their triangles set up and binned. Owns: those records (made by pass_recording.cpp, read by
// the bin execution in predicated_tiling.cpp, block_execute.cpp and block_reference.cpp). Does not own: how
// they run, or the state of the renderer (renderer_impl.h).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <variant>
#include <vector>

#include "raster/output_merger.h"
#include "raster/renderer.h"
#include "raster/setup.h"
#include "raster/shader.h"
#include "raster/state.h"
#include "raster/uniform_blend_lut.h"

namespace xs::raster {

struct ClearCommand {
  int target;  // -1 = depth/stencil
  formats::PackedPixel bits;
};

// Writes a copied-out depth/stencil surface back into EDRAM (Halo 3's restore_*_depth shaders do this with
// a full-screen draw; here it is a raw copy of the packed words).
struct RestoreDepthCommand {
  std::shared_ptr<const SurfaceImage> image;
};

struct DrawRecord {
  PipelineState state;
  const PixelShader* shader = nullptr;
  int varying_count = 0;
  int color_outputs = 0;
  bool early_z = false;
  bool needs_z = false;  // a depth target or a shader that reads z
  // Flat shaders: every output uniform, nothing discarded; then shading is skipped in the fast path and
  // unblended targets store `uniform_bits`, encoded once with the exponent bias applied.
  bool uniform = false;
  std::array<formats::PackedPixel, kMaxColorTargets> uniform_bits{};
  std::array<BlockColor, kMaxColorTargets> uniform_block{};  // colour * 2^exp_bias in every lane
  // Flat shaders into blended or masked 32bpp targets with independent channels: the per-channel tables
  // (uniform_blend_lut.h) MergeUniform applies; null elsewhere.
  std::array<std::shared_ptr<const UniformBlendLut>, kMaxColorTargets> uniform_lut{};
  // Triangles in setup chunks (in submission order), each binned by a counting sort:
  // bin b's triangles are bin_triangles[bin_start[b] .. bin_start[b + 1]) of that chunk, in order.
  struct Chunk {
    std::vector<TriangleSetup> triangles;
    std::vector<float> attributes;
    std::vector<uint32_t> bin_start;
    std::vector<uint32_t> bin_triangles;
  };
  std::vector<Chunk> chunks;
};

using Command = std::variant<ClearCommand, RestoreDepthCommand, DrawRecord>;

}  // namespace xs::raster
