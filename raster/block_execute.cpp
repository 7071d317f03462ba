#include "raster/block_execute.h"

#include <algorithm>
#include <bit>

#include "raster/block_codec_sse2.h"
#include "raster/block_interpolation.h"
#include "raster/depth_stencil_test.h"
#include "raster/edram_merge.h"
#include "raster/flat_spans.h"
#include "raster/limits.h"

namespace xs::raster {
namespace {

// Per-triangle lane offsets of the edge functions (int32: see DrawBlockFast) and per-sample deltas.
struct EdgeLanes {
  alignas(16) int32_t offset[3][kBlockLanes];
  int64_t sample_delta[3][kMaxSamples];
};

// Whether every sample position of the 4x4 block at (bx, by) is covered: the block-level test of
// DrawBlockFast (every edge non-negative over [16 bx, 16 bx + 63] x [16 by, 16 by + 63]).
bool BlockFullyCovered(const TriangleSetup& tri, int32_t bx, int32_t by) {
  const int64_t x_lo = int64_t{bx} * kSubpixelScale, y_lo = int64_t{by} * kSubpixelScale;
  const int64_t span = kBlockSizePx * kSubpixelScale - 1;
  for (int e = 0; e < 3; ++e) {
    const int64_t base = tri.a[e] * x_lo + tri.b[e] * y_lo + tri.c[e] + tri.bias[e];
    if (base + std::min<int64_t>(tri.a[e] * span, 0) + std::min<int64_t>(tri.b[e] * span, 0) < 0)
      return false;
  }
  return true;
}

// The depth test of a block's lanes `mask` for the commonest state (one sample, depth test without stencil,
// the block's rows inside the surface): each row of the block is 4 consecutive dwords
// (SurfaceAddressing::BlockRowStarts), and each lane takes DepthStencilSample's steps without the stencil
// (encode z, compare with the stored depth, write on a pass with depth write; a failing lane leaves the word
// as it was, which DepthStencilSample rewrites unchanged). Returns false, touching nothing, when the state
// or the block does not fit; then the caller runs DepthStencilSample per lane.
template <typename ZOfLane>
bool DepthOnlyBlock1x(const BandContext& band, const DrawRecord& draw, int32_t bx, int32_t by, uint32_t& mask,
                      const ZOfLane& z_of_lane) {
  const DepthStencilState& ds = draw.state.depth_stencil;
  if (band.samples != 1 || ds.stencil_test || !ds.depth_test) return false;
  uint32_t rows[4];
  if (!band.depth_addressing.BlockRowStarts(static_cast<uint32_t>(bx),
                                            static_cast<uint32_t>(by - band.band_y0), rows))
    return false;
  const formats::DepthFormat format = *band.targets->depth;
  const formats::Depth20e4Rounding rounding = band.options->unknowns.depth20e4_rounding;
  uint32_t passed = 0;
  for (uint32_t m = mask; m != 0; m &= m - 1) {
    const int lane = std::countr_zero(m);
    uint32_t& word = band.edram[rows[LaneY(lane)] + static_cast<uint32_t>(LaneX(lane))];
    const uint32_t new_depth = formats::EncodeDepth24(format, z_of_lane(lane), rounding);
    if (!Compare<uint32_t>(ds.depth_func, new_depth, formats::DepthBitsOf(word))) continue;
    passed |= 1u << lane;
    if (ds.depth_write) word = formats::PackDepthStencil(new_depth, formats::StencilOf(word));
  }
  mask = passed;
  return true;
}

// One 4x4 block: block-level trivial accept/reject, incremental edge stepping, inputs only as the draw needs
// them, and the structure-of-arrays encode/blend of output_merger.h.
// kHasDepthWork = HasDepthWork(band, draw): the draws without depth work get a body without the depth code.
template <bool kHasDepthWork>
void DrawBlockFast(const BandContext& band, const DrawRecord& draw, const TriangleSetup& tri,
                   const float* attributes, const EdgeLanes& lanes, const BinRect& r, int32_t bx, int32_t by,
                   bool known_full, bool narrow, PixelInputs& in, PixelOutputs& out) {
  const uint32_t samples = band.samples;
  const SampleOffset* sample_offsets = band.sample_offsets;
  // Samples of the block lie in [16 bx, 16 bx + 63] x [16 by, 16 by + 63] (offsets within [-8, 7]).
  const int64_t x_lo = int64_t{bx} * kSubpixelScale, y_lo = int64_t{by} * kSubpixelScale;
  const int64_t span = kBlockSizePx * kSubpixelScale - 1;
  bool full = true;
  bool partial_edge[3] = {false, false, false};
  for (int e = 0; e < 3 && !known_full; ++e) {
    const int64_t base = tri.a[e] * x_lo + tri.b[e] * y_lo + tri.c[e] + tri.bias[e];
    const int64_t da = tri.a[e] * span, db = tri.b[e] * span;
    const int64_t min_v = base + std::min<int64_t>(da, 0) + std::min<int64_t>(db, 0);
    const int64_t max_v = base + std::max<int64_t>(da, 0) + std::max<int64_t>(db, 0);
    if (max_v < 0) return;
    if (min_v < 0) full = false, partial_edge[e] = true;
  }
  uint32_t valid = 0xFFFFu;
  if (bx < r.x0 || by < r.y0 || bx + kBlockSizePx > r.x1 || by + kBlockSizePx > r.y1) {
    // Lanes of column x / row y (shader.h LaneAt): valid = union of the in-range columns & of the rows.
    static constexpr uint32_t kColumnLanes[4] = {0x0505u, 0x0A0Au, 0x5050u, 0xA0A0u};
    static constexpr uint32_t kRowLanes[4] = {0x0033u, 0x00CCu, 0x3300u, 0xCC00u};
    static_assert(
        ((kColumnLanes[2] >> LaneAt(2, 3)) & 1u) != 0u && ((kRowLanes[3] >> LaneAt(2, 3)) & 1u) != 0u &&
        ((kColumnLanes[1] >> LaneAt(1, 0)) & 1u) != 0u && ((kRowLanes[0] >> LaneAt(1, 0)) & 1u) != 0u);
    uint32_t columns = 0, rows = 0;
    for (int k = 0; k < 4; ++k) {
      if (bx + k >= r.x0 && bx + k < r.x1) columns |= kColumnLanes[k];
      if (by + k >= r.y0 && by + k < r.y1) rows |= kRowLanes[k];
    }
    valid = columns & rows;
  }
  uint32_t sample_mask[kMaxSamples];
  int64_t e_center[3][kBlockLanes];
  const int64_t cx0 = x_lo + kSubpixelScale / 2, cy0 = y_lo + kSubpixelScale / 2;
  const bool need_bary = draw.varying_count > 0 || draw.needs_z;
  constexpr bool has_depth_work = kHasDepthWork;
  const bool centroid_any = draw.state.centroid_mask != 0 && samples > 1;
  // The int64 edge values at the pixel centres: for depth/stencil and centroids, and for the barycentrics
  // of triangles whose edge values may exceed int32 (see `narrow`).
  if (need_bary && (!narrow || has_depth_work || centroid_any)) {
    for (int e = 0; e < 3; ++e) {
      const int64_t base = tri.a[e] * cx0 + tri.b[e] * cy0 + tri.c[e];
      for (int lane = 0; lane < kBlockLanes; ++lane) e_center[e][lane] = base + lanes.offset[e][lane];
    }
  }
  for (uint32_t s = 0; s < samples; ++s) sample_mask[s] = valid;
  if (!full) {
    // A partial edge spans at most (|A| + |B|) * 63 < 2^26 over the block's samples (limits.h), so its
    // values there fit int32: step them with 32-bit lanes.
    for (int e = 0; e < 3; ++e) {
      if (!partial_edge[e]) continue;
      const int32_t* offset = lanes.offset[e];
      const int64_t center = tri.a[e] * cx0 + tri.b[e] * cy0 + tri.c[e] + tri.bias[e];
      for (uint32_t s = 0; s < samples; ++s) {
        const int32_t base = static_cast<int32_t>(center + lanes.sample_delta[e][s]);
        uint32_t m = 0;
#if XS_HAVE_SSE2
        const __m128i b = _mm_set1_epi32(base), minus_one = _mm_set1_epi32(-1);
        for (int g = 0; g < 4; ++g) {
          const __m128i v =
              _mm_add_epi32(b, _mm_loadu_si128(reinterpret_cast<const __m128i*>(offset + 4 * g)));
          m |= static_cast<uint32_t>(_mm_movemask_ps(_mm_castsi128_ps(_mm_cmpgt_epi32(v, minus_one))))
               << (4 * g);
        }
#else
        for (int lane = 0; lane < kBlockLanes; ++lane)
          m |= static_cast<uint32_t>(base + offset[lane] >= 0) << lane;
#endif
        sample_mask[s] &= m;
      }
    }
  }
  uint32_t pixel_mask = 0;
  for (uint32_t s = 0; s < samples; ++s) pixel_mask |= sample_mask[s];
  if (pixel_mask == 0) return;

  const auto sample_z = [&](int lane, uint32_t s) {
    const int64_t ox = sample_offsets[s].x, oy = sample_offsets[s].y;
    const float b1 = static_cast<float>(e_center[1][lane] + tri.a[1] * ox + tri.b[1] * oy) * tri.inv_area2;
    const float b2 = static_cast<float>(e_center[2][lane] + tri.a[2] * ox + tri.b[2] * oy) * tri.inv_area2;
    return tri.z[0] + b1 * tri.z[1] + b2 * tri.z[2];
  };
  if (draw.early_z && has_depth_work) {
    if (DepthOnlyBlock1x(band, draw, bx, by, sample_mask[0], [&](int lane) { return sample_z(lane, 0); })) {
      pixel_mask = sample_mask[0];
    } else {
      pixel_mask = 0;
      for (uint32_t s = 0; s < samples; ++s) {
        for (int lane = 0; lane < kBlockLanes; ++lane) {
          if (!((sample_mask[s] >> lane) & 1u)) continue;
          if (!DepthStencilSample(band, draw, tri, static_cast<uint32_t>(bx + LaneX(lane)),
                                  static_cast<uint32_t>(by + LaneY(lane)), s, sample_z(lane, s)))
            sample_mask[s] &= ~(1u << lane);
        }
        pixel_mask |= sample_mask[s];
      }
    }
    if (pixel_mask == 0) return;
  }

  if (draw.uniform) {
    MergeUniform(band, draw, bx, by, sample_mask, out);
    return;
  }
  in.varying_count = draw.varying_count;
  in.live_mask = pixel_mask;
  in.front_facing = tri.front_facing;
  for (int lane = 0; lane < kBlockLanes; ++lane) {
    in.x_px[lane] = static_cast<float>(bx + LaneX(lane)) + 0.5f;
    in.y_px[lane] = static_cast<float>(by + LaneY(lane)) + 0.5f;
  }
  if (need_bary && narrow && !centroid_any) {
    InterpolateBlockNarrow(tri, attributes + tri.attr_offset, draw.varying_count,
                           static_cast<int32_t>(tri.a[1] * cx0 + tri.b[1] * cy0 + tri.c[1]), lanes.offset[1],
                           static_cast<int32_t>(tri.a[2] * cx0 + tri.b[2] * cy0 + tri.c[2]), lanes.offset[2],
                           draw.needs_z, pixel_mask, in);
  } else if (need_bary) {
    alignas(16) float b1[kBlockLanes], b2[kBlockLanes];
    if (narrow) {
      // Every edge value at a pixel centre of the triangle's blocks is within +-2^30 (DrawTriangleFast):
      // step them in int32 lanes; float(int32) rounds as float(int64) of the same integer does.
      const int32_t base1 = static_cast<int32_t>(tri.a[1] * cx0 + tri.b[1] * cy0 + tri.c[1]);
      const int32_t base2 = static_cast<int32_t>(tri.a[2] * cx0 + tri.b[2] * cy0 + tri.c[2]);
      for (int lane = 0; lane < kBlockLanes; ++lane) {
        b1[lane] = static_cast<float>(base1 + lanes.offset[1][lane]) * tri.inv_area2;
        b2[lane] = static_cast<float>(base2 + lanes.offset[2][lane]) * tri.inv_area2;
      }
    } else {
      for (int lane = 0; lane < kBlockLanes; ++lane) {
        b1[lane] = static_cast<float>(e_center[1][lane]) * tri.inv_area2;
        b2[lane] = static_cast<float>(e_center[2][lane]) * tri.inv_area2;
      }
    }
    if (draw.needs_z) {  // otherwise nothing reads z (PixelShader::ReadsDepth, no depth target)
      for (int lane = 0; lane < kBlockLanes; ++lane)
        in.z[lane] = tri.z[0] + b1[lane] * tri.z[1] + b2[lane] * tri.z[2];
    }
    if (draw.varying_count > 0) {
      alignas(16) float w[kBlockLanes], cb1[kBlockLanes], cb2[kBlockLanes], cw[kBlockLanes];
      for (int lane = 0; lane < kBlockLanes; ++lane)
        w[lane] = 1.0f / (tri.inv_w[0] + b1[lane] * tri.inv_w[1] + b2[lane] * tri.inv_w[2]);
      if (centroid_any) {
        for (int lane = 0; lane < kBlockLanes; ++lane) {
          cb1[lane] = b1[lane], cb2[lane] = b2[lane], cw[lane] = w[lane];
          bool all = true;
          int first = -1;
          for (uint32_t s = 0; s < samples; ++s) {
            const bool c = (sample_mask[s] >> lane) & 1u;
            all &= c;
            if (c && first < 0) first = static_cast<int>(s);
          }
          if (!all && first >= 0) {
            const int64_t ox = sample_offsets[first].x, oy = sample_offsets[first].y;
            cb1[lane] = static_cast<float>(e_center[1][lane] + tri.a[1] * ox + tri.b[1] * oy) * tri.inv_area2;
            cb2[lane] = static_cast<float>(e_center[2][lane] + tri.a[2] * ox + tri.b[2] * oy) * tri.inv_area2;
            if (cb1[lane] != b1[lane] || cb2[lane] != b2[lane])
              cw[lane] = 1.0f / (tri.inv_w[0] + cb1[lane] * tri.inv_w[1] + cb2[lane] * tri.inv_w[2]);
          }
        }
      }
      const float* planes = attributes + tri.attr_offset;
      for (int v = 0; v < draw.varying_count; ++v) {
        const bool centroid = centroid_any && ((draw.state.centroid_mask >> v) & 1u);
        const float* u1 = centroid ? cb1 : b1;
        const float* u2 = centroid ? cb2 : b2;
        const float* ww = centroid ? cw : w;
        for (int c = 0; c < 4; ++c) {
          const float p0 = planes[v * 12 + c * 3], p1 = planes[v * 12 + c * 3 + 1],
                      p2 = planes[v * 12 + c * 3 + 2];
          float* dst = in.varyings[v][c];
          for (int lane = 0; lane < kBlockLanes; ++lane)
            dst[lane] = (p0 + u1[lane] * p1 + u2[lane] * p2) * ww[lane];
        }
      }
    }
  }
  out.discard_mask = 0;
  draw.shader->Shade(in, out);

  uint32_t keep = pixel_mask & ~out.discard_mask;
  if (draw.state.alpha_test.enable) {
    for (int lane = 0; lane < kBlockLanes; ++lane)
      if (!Compare<float>(draw.state.alpha_test.func, out.color[0][3][lane], draw.state.alpha_test.ref))
        keep &= ~(1u << lane);
  }
  for (uint32_t s = 0; s < samples; ++s) sample_mask[s] &= keep;
  if (!draw.early_z && has_depth_work) {
    const bool writes_depth = draw.shader->WritesDepth();
    if (!DepthOnlyBlock1x(band, draw, bx, by, sample_mask[0],
                          [&](int lane) { return writes_depth ? out.depth[lane] : sample_z(lane, 0); })) {
      for (uint32_t s = 0; s < samples; ++s) {
        for (int lane = 0; lane < kBlockLanes; ++lane) {
          if (!((sample_mask[s] >> lane) & 1u)) continue;
          const float z = writes_depth ? out.depth[lane] : sample_z(lane, s);
          if (!DepthStencilSample(band, draw, tri, static_cast<uint32_t>(bx + LaneX(lane)),
                                  static_cast<uint32_t>(by + LaneY(lane)), s, z))
            sample_mask[s] &= ~(1u << lane);
        }
      }
    }
  }

  MergeTargets(band, draw, bx, by, sample_mask, out, /*skip_plain=*/false);
}

}  // namespace

void DrawTriangleFast(const BandContext& band, const DrawRecord& draw, const TriangleSetup& tri,
                      const float* attributes, const BinRect& rect, PixelInputs& in, PixelOutputs& out) {
  const int32_t x0 = std::max(tri.x0_px, rect.x0), y0 = std::max(tri.y0_px, rect.y0);
  const int32_t x1 = std::min(tri.x1_px, rect.x1), y1 = std::min(tri.y1_px, rect.y1);
  if (x0 >= x1 || y0 >= y1) return;
  const uint32_t samples = band.samples;
  const SampleOffset* sample_offsets = band.sample_offsets;
  EdgeLanes lanes;
  for (int e = 0; e < 3; ++e) {
    const int32_t ax = static_cast<int32_t>(tri.a[e] * kSubpixelScale);
    const int32_t by16 = static_cast<int32_t>(tri.b[e] * kSubpixelScale);
#if XS_HAVE_SSE2
    // Quad q holds x = {0, 1, 0, 1} + 2 (q & 1), y = {0, 0, 1, 1} + 2 (q >> 1) (shader.h LaneAt): the same
    // int32 sums as the scalar form below.
    static_assert(LaneX(5) == 3 && LaneY(5) == 0 && LaneX(10) == 0 && LaneY(10) == 3);
    const __m128i x_part = _mm_and_si128(_mm_set1_epi32(ax), _mm_set_epi32(-1, 0, -1, 0));
    const __m128i y_part = _mm_and_si128(_mm_set1_epi32(by16), _mm_set_epi32(-1, -1, 0, 0));
    const __m128i quad = _mm_add_epi32(x_part, y_part);
    for (int q = 0; q < 4; ++q) {
      const int32_t base = ((q & 1) ? ax + ax : 0) + ((q >> 1) ? by16 + by16 : 0);
      _mm_store_si128(reinterpret_cast<__m128i*>(lanes.offset[e] + 4 * q),
                      _mm_add_epi32(_mm_set1_epi32(base), quad));
    }
#else
    const int32_t xs4[4] = {0, ax, ax + ax, ax + ax + ax};
    const int32_t ys4[4] = {0, by16, by16 + by16, by16 + by16 + by16};
    for (int lane = 0; lane < kBlockLanes; ++lane)
      lanes.offset[e][lane] = xs4[LaneX(lane)] + ys4[LaneY(lane)];
#endif
    for (uint32_t s = 0; s < samples; ++s)
      lanes.sample_delta[e][s] = tri.a[e] * sample_offsets[s].x + tri.b[e] * sample_offsets[s].y;
  }
  // Classify the whole rectangle of blocks once. An edge negative over all its samples rejects the triangle
  // here; when every edge is non-negative over all of them, every block is fully covered and the per-block
  // edge tests are skipped (the same decision the per-block test would take).
  const int64_t x_lo = int64_t{x0 & ~(kBlockSizePx - 1)} * kSubpixelScale;
  const int64_t y_lo = int64_t{y0 & ~(kBlockSizePx - 1)} * kSubpixelScale;
  const int64_t x_hi = (int64_t{(x1 + kBlockSizePx - 1) & ~(kBlockSizePx - 1)}) * kSubpixelScale - 1;
  const int64_t y_hi = (int64_t{(y1 + kBlockSizePx - 1) & ~(kBlockSizePx - 1)}) * kSubpixelScale - 1;
  bool rect_full = true;
  // `narrow`: the edge values (bias included, so E itself lies in [min_v, max_v + 1]) stay within +-2^30 over
  // every sample position of the blocks, pixel centres included; then DrawBlockFast steps them in int32.
  bool narrow = true;
  constexpr int64_t kNarrow = int64_t{1} << 30;
  for (int e = 0; e < 3; ++e) {
    const int64_t base = tri.a[e] * x_lo + tri.b[e] * y_lo + tri.c[e] + tri.bias[e];
    const int64_t da = tri.a[e] * (x_hi - x_lo), db = tri.b[e] * (y_hi - y_lo);
    const int64_t min_v = base + std::min<int64_t>(da, 0) + std::min<int64_t>(db, 0);
    const int64_t max_v = base + std::max<int64_t>(da, 0) + std::max<int64_t>(db, 0);
    if (max_v < 0) return;
    if (min_v < 0) rect_full = false;
    if (min_v < -kNarrow || max_v > kNarrow) narrow = false;
  }
  const BinRect clip{x0, y0, x1, y1};
  const auto draw_block = HasDepthWork(band, draw) ? DrawBlockFast<true> : DrawBlockFast<false>;
  // Flat draws over a rectangle at least two blocks wide: the fully covered blocks inside it in runs along
  // each row of blocks, as row spans (flat_spans.h); the other blocks as below. When every block is fully
  // covered (rect_full), so is every pixel of the rectangle.
  if (x1 - x0 >= 2 * kBlockSizePx && FlatSpansApply(band, draw)) {
    if (rect_full) {
      FlatSpans(band, draw, x0, y0, x1, y1);
      return;
    }
    for (int32_t by = y0 & ~(kBlockSizePx - 1); by < y1; by += kBlockSizePx) {
      const bool rows_inside = by >= y0 && by + kBlockSizePx <= y1;
      int32_t run_x0 = 0, run_x1 = 0;  // the run of fully covered blocks, [run_x0, run_x1); empty if equal
      for (int32_t bx = x0 & ~(kBlockSizePx - 1); bx < x1; bx += kBlockSizePx) {
        if (rows_inside && bx >= x0 && bx + kBlockSizePx <= x1 && BlockFullyCovered(tri, bx, by)) {
          if (run_x0 == run_x1) run_x0 = bx;
          run_x1 = bx + kBlockSizePx;
          continue;
        }
        if (run_x0 != run_x1) FlatSpans(band, draw, run_x0, by, run_x1, by + kBlockSizePx);
        run_x0 = run_x1 = 0;
        draw_block(band, draw, tri, attributes, lanes, clip, bx, by, false, narrow, in, out);
      }
      if (run_x0 != run_x1) FlatSpans(band, draw, run_x0, by, run_x1, by + kBlockSizePx);
    }
    return;
  }
  for (int32_t by = y0 & ~(kBlockSizePx - 1); by < y1; by += kBlockSizePx)
    for (int32_t bx = x0 & ~(kBlockSizePx - 1); bx < x1; bx += kBlockSizePx)
      draw_block(band, draw, tri, attributes, lanes, clip, bx, by, rect_full, narrow, in, out);
}

}  // namespace xs::raster
