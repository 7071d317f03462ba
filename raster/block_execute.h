// The fast path's execution of one binned triangle inside one bin: block-level trivial accept/reject over
// 4x4 blocks, incremental edge stepping in 32-bit lanes, early depth/stencil for draws that cannot discard or
// write depth, inputs only as the draw needs them, flat draws without shading, and the block merge of
// edram_merge.h. Owns: DrawTriangleFast. Does not own: the reference twin (block_reference.h), whose bytes
// it must equal (tests compare them), or the order of triangles (predicated_tiling.cpp runs a bin's
// commands).
#pragma once

#include "raster/band_context.h"
#include "raster/pass_commands.h"
#include "raster/setup.h"
#include "raster/shader.h"

namespace xs::raster {

// Rasterise, shade and merge `tri` of `draw` over the pixels of `rect` (one bin of the band), one 4x4 block
// at a time. `attributes` is the chunk's attribute planes; `in`/`out` are this thread's shader blocks.
void DrawTriangleFast(const BandContext& band, const DrawRecord& draw, const TriangleSetup& tri,
                      const float* attributes, const BinRect& rect, PixelInputs& in, PixelOutputs& out);

}  // namespace xs::raster
