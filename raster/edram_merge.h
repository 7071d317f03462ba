// The fast path's output merger of one 4x4 block into EDRAM: per target, the exponent bias, the block
// encode/blend of output_merger.h, the write mask and the coverage mask, stored row by row where a block's
// rows are contiguous and sample by sample elsewhere. Owns: MergeTargets and MergeUniform. Does not own: the
// per-pixel rule (output_merger.h; the reference path calls it directly, block_reference.h) or coverage and
// depth (block_execute.h). Every stored word equals the reference path's; tests compare them.
#pragma once

#include <cstdint>

#include "raster/band_context.h"
#include "raster/pass_commands.h"
#include "raster/shader.h"

namespace xs::raster {

// The general merge of the block at (bx, by) for every target the draw writes; sample_mask[s] holds the lanes
// whose sample s survived. `uniform_sources`: the draw's flat colour with the exponent bias already applied
// (DrawRecord::uniform_block); otherwise the shader's outputs in `out`, biased here in place.
// `skip_plain`: leave unblended, unmasked targets alone (MergeUniform stored them).
void MergeTargets(const BandContext& band, const DrawRecord& draw, int32_t bx, int32_t by,
                  const uint32_t* sample_mask, PixelOutputs& out, bool skip_plain,
                  bool uniform_sources = false);

// The merge of a flat draw (DrawRecord::uniform): unblended targets store the draw's pre-encoded bits;
// blended or masked ones go through MergeTargets with the uniform colour.
void MergeUniform(const BandContext& band, const DrawRecord& draw, int32_t bx, int32_t by,
                  const uint32_t* sample_mask, PixelOutputs& out);

}  // namespace xs::raster
