// Flat-colour draws (DrawRecord::uniform) over pixels known to be covered, row span by row span instead of
// 4x4 block by block: a store of the draw's encoded colour, or its per-channel blend table
// (uniform_blend_lut.h) applied to each destination word, along the runs of consecutive dwords of each
// pixel row (SurfaceAddressing::RowRun). The bytes are the block merge's (edram_merge.cpp MergeUniform) for
// the same pixels: the same word or the same table per pixel, and a pixel is written once per triangle.
// Owns: when that applies and the span writes. Does not own: which pixels are covered (block_execute.cpp).
#pragma once

#include <cstdint>

#include "raster/band_context.h"
#include "raster/pass_commands.h"

namespace xs::raster {

// Whether FlatSpans may replace the block merge of `draw` in `band`: a flat draw, one sample, no
// depth/stencil work, and every colour target it writes a 32bpp surface that it stores plain (no blend, the
// whole write mask) or blends through its table.
bool FlatSpansApply(const BandContext& band, const DrawRecord& draw);

// Writes the flat draw's colour into every pixel of [x0, x1) x [y0, y1), all of them covered by the
// triangle and inside the bin (FlatSpansApply holds).
void FlatSpans(const BandContext& band, const DrawRecord& draw, int32_t x0, int32_t y0, int32_t x1,
               int32_t y1);

}  // namespace xs::raster
