// The reference path's execution of one binned triangle inside one bin: every fast path off — one 2x2 quad
// at a time, per-sample edge tests at the sample positions, late depth/stencil for every draw, and the
// per-sample read-modify-write of output_merger.h (OutputMergeSample). Owns: DrawTriangleReference. Does not
// own: the fast path (block_execute.h) and shares none of its code beyond the per-sample depth/stencil rule
// (depth_stencil_test.h), so that tests comparing the two catch a fast-path error.
#pragma once

#include "raster/band_context.h"
#include "raster/pass_commands.h"
#include "raster/setup.h"
#include "raster/shader.h"

namespace xs::raster {

// Rasterise, shade and merge `tri` of `draw` over the pixels of `rect` (one bin of the band), one 2x2 quad
// at a time. `attributes` is the chunk's attribute planes; `in`/`out` are this thread's shader blocks.
void DrawTriangleReference(const BandContext& band, const DrawRecord& draw, const TriangleSetup& tri,
                           const float* attributes, const BinRect& rect, PixelInputs& in, PixelOutputs& out);

}  // namespace xs::raster
