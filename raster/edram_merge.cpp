#include "raster/edram_merge.h"

#include <algorithm>

#include "raster/block_rows_sse2.h"
#include "raster/output_merger.h"
#include "raster/uniform_blend_lut.h"

namespace xs::raster {
namespace {

// The lanes of row `row` of mask `m` (shader.h LaneAt), as bits 0..3 for x = 0..3.
inline uint32_t RowMask(uint32_t m, int row) {
  const uint32_t quads = m >> ((row >> 1) * 8 + (row & 1) * 2);  // x 0-1 at bits 0-1, x 2-3 at bits 4-5
  return (quads & 3u) | ((quads >> 2) & 0xCu);
}
static_assert(LaneAt(0, 1) == 2 && LaneAt(1, 1) == 3 && LaneAt(2, 1) == 6 && LaneAt(3, 1) == 7 &&
              LaneAt(0, 2) == 8 && LaneAt(2, 3) == 14);

// Blended or masked 1x 32bpp block with contiguous rows: gather the destination into lane order, merge with
// the fused decode-blend-encode-mask, and store back the merged lanes and the old value of the others (the
// block lies inside this thread's bin). False when the fused merge does not apply; nothing is written then.
bool MergeRowsFused(const BandContext& band, const ColorTargetSetup& target, const BlendState& blend,
                    const BlockColor& src, const formats::Float4& constant, uint32_t mask,
                    const uint32_t row_start[4]) {
  alignas(16) uint32_t old_lo[kBlockLanes];
  const uint32_t old_hi[kBlockLanes] = {};
  GatherBlockRows(band.edram, row_start, old_lo);
  uint32_t lo[kBlockLanes], hi[kBlockLanes];
  if (!BlendMergeBlockFused(target.format, blend, src, old_lo, old_hi, constant, band.options->unknowns, lo,
                            hi)) {
    return false;
  }
  alignas(16) uint32_t merged[kBlockLanes];
  for (int lane = 0; lane < kBlockLanes; ++lane)
    merged[lane] = ((mask >> lane) & 1u) ? lo[lane] : old_lo[lane];
  ScatterBlockRows(merged, row_start, band.edram);
  return true;
}

// Every sample of the block through its own addresses. `plain`: lo/hi already hold the encoded source;
// otherwise each sample reads its destination and blends (fused where possible, else the block chain).
void MergeSamples(const BandContext& band, int t, const BlendState& blend, const BlockColor& src,
                  const formats::Float4& constant, const uint32_t* sample_mask, int32_t bx, int32_t by,
                  bool plain, uint32_t lo[kBlockLanes], uint32_t hi[kBlockLanes]) {
  const ColorTargetSetup& target = band.targets->colors[t];
  const SurfaceAddressing& addressing = band.color_addressing[t];
  const formats::XenosUnknowns& unknowns = band.options->unknowns;
  const bool wide = addressing.Is64bpp();
  uint32_t* data = band.edram;
  for (uint32_t s = 0; s < band.samples; ++s) {
    const uint32_t m = sample_mask[s];
    if (m == 0) continue;
    uint32_t address[kBlockLanes];
    addressing.BlockAddresses(static_cast<uint32_t>(bx), static_cast<uint32_t>(by - band.band_y0), s,
                              address);
    if (!plain) {
      uint32_t old_lo[kBlockLanes] = {}, old_hi[kBlockLanes] = {};
      for (int lane = 0; lane < kBlockLanes; ++lane) {
        if (!((m >> lane) & 1u)) continue;
        old_lo[lane] = data[address[lane]];
        if (wide) old_hi[lane] = data[address[lane] + 1];
      }
      if (!BlendMergeBlockFused(target.format, blend, src, old_lo, old_hi, constant, unknowns, lo, hi)) {
        BlockColor blended;
        for (int c = 0; c < 4; ++c)
          for (int lane = 0; lane < kBlockLanes; ++lane) blended[c][lane] = src[c][lane];
        if (blend.enable) {
          if (unknowns.quantize_source_before_blend) {
            uint32_t qlo[kBlockLanes], qhi[kBlockLanes];
            EncodeBlock(target.format, blended, qlo, qhi, unknowns);
            DecodeBlock(target.format, qlo, qhi, blended);
          }
          BlockColor dst;
          DecodeBlock(target.format, old_lo, old_hi, dst);
          BlendBlock(target.format, blend, blended, dst, constant);
        }
        EncodeBlock(target.format, blended, lo, hi, unknowns);
        if ((blend.write_mask & 0xF) != 0xF) {
          for (int lane = 0; lane < kBlockLanes; ++lane) {
            const formats::PackedPixel merged = MergeWriteMask(
                target.format, blend.write_mask, {lo[lane], hi[lane]}, {old_lo[lane], old_hi[lane]});
            lo[lane] = merged.lo, hi[lane] = merged.hi;
          }
        }
      }
    }
    for (int lane = 0; lane < kBlockLanes; ++lane) {
      if (!((m >> lane) & 1u)) continue;
      data[address[lane]] = lo[lane];
      if (wide) data[address[lane] + 1] = hi[lane];
    }
  }
}

}  // namespace

void MergeTargets(const BandContext& band, const DrawRecord& draw, int32_t bx, int32_t by,
                  const uint32_t* sample_mask, PixelOutputs& out, bool skip_plain, bool uniform_sources) {
  const formats::Float4 constant = {draw.state.blend_constant[0], draw.state.blend_constant[1],
                                    draw.state.blend_constant[2], draw.state.blend_constant[3]};
  const int target_count = std::min<int>(draw.color_outputs, static_cast<int>(band.targets->colors.size()));
  for (int t = 0; t < target_count; ++t) {
    const ColorTargetSetup& target = band.targets->colors[t];
    const BlendState& blend = draw.state.blend[t];
    if ((blend.write_mask & 0xF) == 0) continue;
    if (uniform_sources && draw.uniform_lut[t]) continue;  // MergeUniform applied the table
    const SurfaceAddressing& addressing = band.color_addressing[t];
    BlockColor& shader_out = out.color[t];
    if (target.exp_bias != 0 && !uniform_sources) {  // biased in place: the shader's output is consumed
      const float scale = ExpBiasScale(target.exp_bias);
      for (int c = 0; c < 4; ++c)
        for (int lane = 0; lane < kBlockLanes; ++lane) shader_out[c][lane] *= scale;
    }
    const BlockColor& src = uniform_sources ? draw.uniform_block[t] : shader_out;
    const bool plain = !blend.enable && (blend.write_mask & 0xF) == 0xF;
    if (plain && skip_plain) continue;
    alignas(16) uint32_t lo[kBlockLanes];
    uint32_t hi[kBlockLanes];
    if (plain) EncodeBlock(target.format, src, lo, hi, band.options->unknowns);
    uint32_t row_start[4];
    const bool contiguous = band.samples == 1 && sample_mask[0] != 0 &&
                            addressing.BlockRowStarts(static_cast<uint32_t>(bx),
                                                      static_cast<uint32_t>(by - band.band_y0), row_start);
    if (contiguous && plain) {
      // Unblended 1x 32bpp: write the covered lanes row by row (the rows are contiguous dwords; the block
      // lies inside this thread's bin).
      StoreBlockRowsMasked(lo, sample_mask[0], row_start, band.edram);
      continue;
    }
    if (contiguous && MergeRowsFused(band, target, blend, src, constant, sample_mask[0], row_start)) continue;
    MergeSamples(band, t, blend, src, constant, sample_mask, bx, by, plain, lo, hi);
  }
}

void MergeUniform(const BandContext& band, const DrawRecord& draw, int32_t bx, int32_t by,
                  const uint32_t* sample_mask, PixelOutputs& out) {
  uint32_t* data = band.edram;
  const int target_count = std::min<int>(draw.color_outputs, static_cast<int>(band.targets->colors.size()));
  bool any_general = false;
  for (int t = 0; t < target_count; ++t) {
    const BlendState& blend = draw.state.blend[t];
    if ((blend.write_mask & 0xF) == 0) continue;
    const SurfaceAddressing& addressing = band.color_addressing[t];
    if (const UniformBlendLut* lut = draw.uniform_lut[t].get()) {  // blended: the table, per sample
      uint32_t row_start[4];
      if (band.samples == 1 &&
          addressing.BlockRowStarts(static_cast<uint32_t>(bx), static_cast<uint32_t>(by - band.band_y0),
                                    row_start)) {
        const uint32_t m = sample_mask[0];
        for (int row = 0; row < 4; ++row) {
          uint32_t* dst = data + row_start[row];
          if (RowMask(m, row) == 0xFu) {
            dst[0] = lut->Apply(dst[0]), dst[1] = lut->Apply(dst[1]);
            dst[2] = lut->Apply(dst[2]), dst[3] = lut->Apply(dst[3]);
            continue;
          }
          for (int x = 0; x < 4; ++x)
            if ((m >> LaneAt(x, row)) & 1u) dst[x] = lut->Apply(dst[x]);
        }
        continue;
      }
      for (uint32_t s = 0; s < band.samples; ++s) {
        const uint32_t m = sample_mask[s];
        if (m == 0) continue;
        uint32_t address[kBlockLanes];
        addressing.BlockAddresses(static_cast<uint32_t>(bx), static_cast<uint32_t>(by - band.band_y0), s,
                                  address);
        for (int lane = 0; lane < kBlockLanes; ++lane)
          if ((m >> lane) & 1u) data[address[lane]] = lut->Apply(data[address[lane]]);
      }
      continue;
    }
    if (blend.enable || (blend.write_mask & 0xF) != 0xF) {
      any_general = true;
      continue;
    }
    const formats::PackedPixel bits = draw.uniform_bits[t];
    uint32_t row_start[4];
    if (band.samples == 1 && addressing.BlockRowStarts(static_cast<uint32_t>(bx),
                                                       static_cast<uint32_t>(by - band.band_y0), row_start)) {
      const uint32_t m = sample_mask[0];
      for (int row = 0; row < 4; ++row) {
        uint32_t* dst = data + row_start[row];
        if (RowMask(m, row) == 0xFu) {
          dst[0] = bits.lo, dst[1] = bits.lo, dst[2] = bits.lo, dst[3] = bits.lo;
          continue;
        }
        for (int x = 0; x < 4; ++x)
          if ((m >> LaneAt(x, row)) & 1u) dst[x] = bits.lo;
      }
      continue;
    }
    for (uint32_t s = 0; s < band.samples; ++s) {
      const uint32_t m = sample_mask[s];
      if (m == 0) continue;
      uint32_t address[kBlockLanes];
      addressing.BlockAddresses(static_cast<uint32_t>(bx), static_cast<uint32_t>(by - band.band_y0), s,
                                address);
      if (addressing.Is64bpp()) {
        for (int lane = 0; lane < kBlockLanes; ++lane)
          if ((m >> lane) & 1u) data[address[lane]] = bits.lo, data[address[lane] + 1] = bits.hi;
      } else if (m == 0xFFFFu) {
        for (int lane = 0; lane < kBlockLanes; ++lane) data[address[lane]] = bits.lo;
      } else {
        for (int lane = 0; lane < kBlockLanes; ++lane)
          if ((m >> lane) & 1u) data[address[lane]] = bits.lo;
      }
    }
  }
  if (any_general)
    MergeTargets(band, draw, bx, by, sample_mask, out, /*skip_plain=*/true, /*uniform_sources=*/true);
}

}  // namespace xs::raster
