#include "raster/renderer.h"

#include "raster/block_codec_sse2.h"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <variant>

#include "xenos_formats/depth_stencil.h"
#include "xenos_formats/format_traits.h"

namespace xs::raster {

std::vector<SampleOffset> SampleOffsets(MsaaSamples msaa, SamplePattern pattern) {
  if (pattern == SamplePattern::kCentered || msaa == MsaaSamples::k1x) {
    return std::vector<SampleOffset>(SampleCount(msaa), SampleOffset{0, 0});
  }
  // Direct3D 10 standard positions in 1/16 px (Xenia draw_util.cc kD3D10StandardSamplePositions*), in EDRAM
  // storage order: 2x sample 0 is the top one, 1 the bottom one (draw_util.h
  // GetD3D10SampleIndexForGuest2xMSAA); 4x guest samples 0,1,2,3 (TL, BL, TR, BR) use host positions 0,2,1,3
  // (dxbc_shader_translator_om.cc).
  if (msaa == MsaaSamples::k2x) return {{-4, -4}, {4, 4}};
  return {{-2, -6}, {-6, 2}, {6, -2}, {2, 6}};
}

namespace {

struct ClearCommand {
  int target;  // -1 = depth/stencil
  PackedPixel bits;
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
  std::array<PackedPixel, kMaxColorTargets> uniform_bits{};
  std::array<BlockColor, kMaxColorTargets> uniform_block{};  // colour * 2^exp_bias in every lane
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

// Writes a copied-out depth/stencil surface back into EDRAM (Halo 3's restore_*_depth shaders do this with a
// full-screen draw; here it is a raw copy of the packed words).
struct RestoreDepthCommand {
  std::shared_ptr<const SurfaceImage> image;
};

using Command = std::variant<ClearCommand, RestoreDepthCommand, DrawRecord>;

struct Rect {
  int32_t x0, y0, x1, y1;
};

// D3D compare functions, for packed depth/stencil codes (uint32) and for the alpha test (float).
template <typename T>
bool Compare(CompareFunc func, T value, T reference) {
  switch (func) {
    case CompareFunc::kNever:
      return false;
    case CompareFunc::kLess:
      return value < reference;
    case CompareFunc::kEqual:
      return value == reference;
    case CompareFunc::kLessEqual:
      return value <= reference;
    case CompareFunc::kGreater:
      return value > reference;
    case CompareFunc::kNotEqual:
      return value != reference;
    case CompareFunc::kGreaterEqual:
      return value >= reference;
    case CompareFunc::kAlways:
      return true;
  }
  return false;
}

uint32_t ApplyStencilOp(StencilOp op, uint32_t stored, uint32_t ref) {
  switch (op) {
    case StencilOp::kKeep:
      return stored;
    case StencilOp::kZero:
      return 0;
    case StencilOp::kReplace:
      return ref & 0xFFu;
    case StencilOp::kIncrSat:
      return stored < 255u ? stored + 1u : 255u;
    case StencilOp::kDecrSat:
      return stored > 0u ? stored - 1u : 0u;
    case StencilOp::kInvert:
      return ~stored & 0xFFu;
    case StencilOp::kIncr:
      return (stored + 1u) & 0xFFu;
    case StencilOp::kDecr:
      return (stored - 1u) & 0xFFu;
  }
  return stored;
}

}  // namespace

struct Renderer::Impl {
  RendererOptions options;
  TargetSetup targets;
  bool in_frame = false;
  std::vector<Command> commands;
  EdramStorage edram;
  std::vector<SampleOffset> sample_offsets;
  uint32_t samples = 1;
  int bins_x = 0, bins_y = 0;
  FrameStats stats;
  std::unique_ptr<tbb::task_arena> arena;
  std::vector<VertexOutput> vertex_scratch;

  // Runs f(0..count-1): on the caller when options.threads <= 0, else on the renderer's own worker arena.
  template <typename F>
  void RunParallel(uint64_t count, const F& f) {
    if (options.threads <= 0 || count <= 1) {
      for (uint64_t i = 0; i < count; ++i) f(i);
      return;
    }
    if (!arena) arena = std::make_unique<tbb::task_arena>(options.threads);
    arena->execute([&] { tbb::parallel_for(uint64_t{0}, count, [&](uint64_t i) { f(i); }); });
  }

  // Per band:
  std::vector<SurfaceAddressing> color_addressing;
  SurfaceAddressing depth_addressing;
  int32_t band_y0 = 0;

  // --- depth/stencil of one sample; returns whether the sample passes. Updates the stored value.
  bool DepthStencilSample(const DrawRecord& draw, const TriangleSetup& tri, uint32_t x, uint32_t y,
                          uint32_t s, float z) {
    const DepthStencilState& ds = draw.state.depth_stencil;
    if (!targets.depth || (!ds.depth_test && !ds.stencil_test)) return true;
    uint32_t& word = edram.Data()[depth_addressing.DwordAddress(x, y - static_cast<uint32_t>(band_y0), s)];
    const uint32_t stored = word;
    uint32_t depth_bits = DepthBitsOf(stored);
    uint32_t stencil = StencilOf(stored);
    const StencilFace& face = tri.front_facing ? ds.front : ds.back;
    bool stencil_pass = true;
    if (ds.stencil_test) {
      stencil_pass =
          Compare<uint32_t>(face.func, ds.stencil_ref & ds.stencil_read_mask, stencil & ds.stencil_read_mask);
    }
    bool depth_pass = true;
    const uint32_t new_depth = EncodeDepth24(*targets.depth, z, options.unknowns.depth20e4_rounding);
    if (stencil_pass && ds.depth_test) depth_pass = Compare<uint32_t>(ds.depth_func, new_depth, depth_bits);
    if (ds.stencil_test) {
      const StencilOp op = !stencil_pass ? face.fail : (!depth_pass ? face.depth_fail : face.pass);
      const uint32_t updated = ApplyStencilOp(op, stencil, ds.stencil_ref);
      stencil = (stencil & ~uint32_t{ds.stencil_write_mask}) | (updated & ds.stencil_write_mask);
    }
    const bool pass = stencil_pass && depth_pass;
    if (pass && ds.depth_test && ds.depth_write) depth_bits = new_depth;
    word = PackDepthStencil(depth_bits, stencil);
    return pass;
  }

  void ClearRect(const ClearCommand& clear, const Rect& rect) {
    const bool depth = clear.target < 0;
    if (depth && !targets.depth) return;
    if (!depth && clear.target >= static_cast<int>(targets.colors.size())) return;
    const SurfaceAddressing& addressing = depth ? depth_addressing : color_addressing[clear.target];
    uint32_t* data = edram.Data();
    for (int32_t y = rect.y0; y < rect.y1; ++y) {
      for (int32_t x = rect.x0; x < rect.x1; ++x) {
        for (uint32_t s = 0; s < samples; ++s) {
          const uint32_t a =
              addressing.DwordAddress(static_cast<uint32_t>(x), static_cast<uint32_t>(y - band_y0), s);
          data[a] = clear.bits.lo;
          if (addressing.Is64bpp()) data[a + 1] = clear.bits.hi;
        }
      }
    }
  }

  void RestoreDepthRect(const SurfaceImage& image, const Rect& rect) {
    if (!targets.depth) return;
    uint32_t* data = edram.Data();
    for (int32_t y = rect.y0; y < rect.y1; ++y)
      for (int32_t x = rect.x0; x < rect.x1; ++x)
        for (uint32_t s = 0; s < samples; ++s)
          data[depth_addressing.DwordAddress(static_cast<uint32_t>(x), static_cast<uint32_t>(y - band_y0),
                                             s)] =
              image.words[image.WordIndex(static_cast<uint32_t>(x), static_cast<uint32_t>(y), s)];
  }

  // Rasterise, shade and merge one triangle inside `rect`, one 4x4 block (fast) or one 2x2 quad (reference)
  // at a time.
  void DrawTriangle(const DrawRecord& draw, const TriangleSetup& tri, const float* attributes,
                    const Rect& rect, PixelInputs& in, PixelOutputs& out) {
    const int32_t x0 = std::max(tri.x0_px, rect.x0), y0 = std::max(tri.y0_px, rect.y0);
    const int32_t x1 = std::min(tri.x1_px, rect.x1), y1 = std::min(tri.y1_px, rect.y1);
    if (x0 >= x1 || y0 >= y1) return;
    const int step = options.reference ? 2 : kBlockSizePx;
    EdgeLanes lanes;
    if (!options.reference) {
      for (int e = 0; e < 3; ++e) {
        const int32_t ax = static_cast<int32_t>(tri.a[e] * kSubpixelScale);
        const int32_t by16 = static_cast<int32_t>(tri.b[e] * kSubpixelScale);
        const int32_t xs4[4] = {0, ax, ax + ax, ax + ax + ax};
        const int32_t ys4[4] = {0, by16, by16 + by16, by16 + by16 + by16};
        for (int lane = 0; lane < kBlockLanes; ++lane)
          lanes.offset[e][lane] = xs4[LaneX(lane)] + ys4[LaneY(lane)];
        for (uint32_t s = 0; s < samples; ++s)
          lanes.sample_delta[e][s] = tri.a[e] * sample_offsets[s].x + tri.b[e] * sample_offsets[s].y;
      }
    }
    // Fast path: classify the whole rectangle of blocks once. An edge negative over all its samples rejects
    // the triangle here; when every edge is non-negative over all of them, every block is fully covered and
    // the per-block edge tests are skipped (the same decision the per-block test would take).
    bool rect_full = false;
    if (!options.reference) {
      const int64_t x_lo = int64_t{x0 & ~(kBlockSizePx - 1)} * kSubpixelScale;
      const int64_t y_lo = int64_t{y0 & ~(kBlockSizePx - 1)} * kSubpixelScale;
      const int64_t x_hi = (int64_t{(x1 + kBlockSizePx - 1) & ~(kBlockSizePx - 1)}) * kSubpixelScale - 1;
      const int64_t y_hi = (int64_t{(y1 + kBlockSizePx - 1) & ~(kBlockSizePx - 1)}) * kSubpixelScale - 1;
      rect_full = true;
      for (int e = 0; e < 3; ++e) {
        const int64_t base = tri.a[e] * x_lo + tri.b[e] * y_lo + tri.c[e] + tri.bias[e];
        const int64_t da = tri.a[e] * (x_hi - x_lo), db = tri.b[e] * (y_hi - y_lo);
        const int64_t min_v = base + std::min<int64_t>(da, 0) + std::min<int64_t>(db, 0);
        const int64_t max_v = base + std::max<int64_t>(da, 0) + std::max<int64_t>(db, 0);
        if (max_v < 0) return;
        if (min_v < 0) rect_full = false;
      }
    }
    for (int32_t by = y0 & ~(step - 1); by < y1; by += step) {
      for (int32_t bx = x0 & ~(step - 1); bx < x1; bx += step) {
        if (options.reference) {
          DrawBlock(draw, tri, attributes, Rect{x0, y0, x1, y1}, bx, by, step, in, out);
        } else {
          DrawBlockFast(draw, tri, attributes, lanes, Rect{x0, y0, x1, y1}, bx, by, rect_full, in, out);
        }
      }
    }
  }

  void DrawBlock(const DrawRecord& draw, const TriangleSetup& tri, const float* attributes, const Rect& r,
                 int32_t bx, int32_t by, int size, PixelInputs& in, PixelOutputs& out) {
    // Coverage per sample, lanes in the shader's quad order. The reference size-2 block fills lanes 0..3.
    uint32_t sample_mask[kMaxSamples] = {0, 0, 0, 0};
    uint32_t valid = 0;
    const int lanes = size * size;
    int64_t e_center[3][kBlockLanes];
    for (int lane = 0; lane < lanes; ++lane) {
      const int32_t px = bx + LaneX(lane), py = by + LaneY(lane);
      const bool inside = px >= r.x0 && px < r.x1 && py >= r.y0 && py < r.y1;
      if (inside) valid |= 1u << lane;
      const int64_t cx = int64_t{px} * kSubpixelScale + kSubpixelScale / 2;
      const int64_t cy = int64_t{py} * kSubpixelScale + kSubpixelScale / 2;
      for (int e = 0; e < 3; ++e) e_center[e][lane] = tri.a[e] * cx + tri.b[e] * cy + tri.c[e];
      if (!inside) continue;
      for (uint32_t s = 0; s < samples; ++s) {
        const int64_t sx = cx + sample_offsets[s].x, sy = cy + sample_offsets[s].y;
        bool covered = true;
        for (int e = 0; e < 3; ++e) covered &= tri.a[e] * sx + tri.b[e] * sy + tri.c[e] + tri.bias[e] >= 0;
        if (covered) sample_mask[s] |= 1u << lane;
      }
    }
    uint32_t pixel_mask = 0;
    for (uint32_t s = 0; s < samples; ++s) pixel_mask |= sample_mask[s];
    if (pixel_mask == 0) return;

    const auto sample_z = [&](int lane, uint32_t s) {
      const int32_t px = bx + LaneX(lane), py = by + LaneY(lane);
      const int64_t sx = int64_t{px} * kSubpixelScale + kSubpixelScale / 2 + sample_offsets[s].x;
      const int64_t sy = int64_t{py} * kSubpixelScale + kSubpixelScale / 2 + sample_offsets[s].y;
      const float b1 = static_cast<float>(tri.a[1] * sx + tri.b[1] * sy + tri.c[1]) * tri.inv_area2;
      const float b2 = static_cast<float>(tri.a[2] * sx + tri.b[2] * sy + tri.c[2]) * tri.inv_area2;
      return tri.z[0] + b1 * tri.z[1] + b2 * tri.z[2];
    };
    const bool has_depth_work =
        targets.depth && (draw.state.depth_stencil.depth_test || draw.state.depth_stencil.stencil_test);
    const bool early = draw.early_z && !options.reference;
    if (early && has_depth_work) {
      pixel_mask = 0;
      for (uint32_t s = 0; s < samples; ++s) {
        for (int lane = 0; lane < lanes; ++lane) {
          if (!((sample_mask[s] >> lane) & 1u)) continue;
          const uint32_t px = static_cast<uint32_t>(bx + LaneX(lane)),
                         py = static_cast<uint32_t>(by + LaneY(lane));
          if (!DepthStencilSample(draw, tri, px, py, s, sample_z(lane, s))) sample_mask[s] &= ~(1u << lane);
        }
        pixel_mask |= sample_mask[s];
      }
      if (pixel_mask == 0) return;
    }

    // Shader inputs for every lane (helpers included).
    in.varying_count = draw.varying_count;
    in.live_mask = pixel_mask;
    in.front_facing = tri.front_facing;
    const float* planes = attributes + tri.attr_offset;
    for (int lane = 0; lane < kBlockLanes; ++lane) {
      const int src_lane = lane < lanes ? lane : (lane & 3);  // reference: lanes beyond the quad copy it
      const int32_t px = bx + LaneX(src_lane), py = by + LaneY(src_lane);
      in.x_px[lane] = static_cast<float>(px) + 0.5f;
      in.y_px[lane] = static_cast<float>(py) + 0.5f;
      float b1 = static_cast<float>(e_center[1][src_lane]) * tri.inv_area2;
      float b2 = static_cast<float>(e_center[2][src_lane]) * tri.inv_area2;
      in.z[lane] = tri.z[0] + b1 * tri.z[1] + b2 * tri.z[2];
      float cb1 = b1, cb2 = b2;
      if (draw.state.centroid_mask != 0 && samples > 1) {
        // Centroid: the pixel centre when every sample is covered, else the first covered sample in sample
        // order ([unknown] on Xenos; Direct3D only requires a covered location).
        bool all = true;
        int first = -1;
        for (uint32_t s = 0; s < samples; ++s) {
          const bool c = (sample_mask[s] >> src_lane) & 1u;
          all &= c;
          if (c && first < 0) first = static_cast<int>(s);
        }
        if (!all && first >= 0) {
          const int64_t sx = int64_t{px} * kSubpixelScale + kSubpixelScale / 2 + sample_offsets[first].x;
          const int64_t sy = int64_t{py} * kSubpixelScale + kSubpixelScale / 2 + sample_offsets[first].y;
          cb1 = static_cast<float>(tri.a[1] * sx + tri.b[1] * sy + tri.c[1]) * tri.inv_area2;
          cb2 = static_cast<float>(tri.a[2] * sx + tri.b[2] * sy + tri.c[2]) * tri.inv_area2;
        }
      }
      const float w_center = 1.0f / (tri.inv_w[0] + b1 * tri.inv_w[1] + b2 * tri.inv_w[2]);
      const float w_centroid = (cb1 == b1 && cb2 == b2)
                                   ? w_center
                                   : 1.0f / (tri.inv_w[0] + cb1 * tri.inv_w[1] + cb2 * tri.inv_w[2]);
      for (int v = 0; v < draw.varying_count; ++v) {
        const bool centroid = (draw.state.centroid_mask >> v) & 1u;
        const float u1 = centroid ? cb1 : b1, u2 = centroid ? cb2 : b2;
        const float w = centroid ? w_centroid : w_center;
        const float* p = planes + v * 12;
        for (int c = 0; c < 4; ++c)
          in.varyings[v][c][lane] = (p[c * 3] + u1 * p[c * 3 + 1] + u2 * p[c * 3 + 2]) * w;
      }
    }
    out.discard_mask = 0;
    draw.shader->Shade(in, out);

    // Discard and alpha test (RT0 alpha, before the exponent bias).
    uint32_t keep = pixel_mask & ~out.discard_mask;
    if (draw.state.alpha_test.enable) {
      for (int lane = 0; lane < lanes; ++lane) {
        if (!Compare<float>(draw.state.alpha_test.func, out.color[0][3][lane], draw.state.alpha_test.ref))
          keep &= ~(1u << lane);
      }
    }
    for (uint32_t s = 0; s < samples; ++s) sample_mask[s] &= keep;
    if (!early && has_depth_work) {
      for (uint32_t s = 0; s < samples; ++s) {
        for (int lane = 0; lane < lanes; ++lane) {
          if (!((sample_mask[s] >> lane) & 1u)) continue;
          const uint32_t px = static_cast<uint32_t>(bx + LaneX(lane)),
                         py = static_cast<uint32_t>(by + LaneY(lane));
          const float z = draw.shader->WritesDepth() ? out.depth[lane] : sample_z(lane, s);
          if (!DepthStencilSample(draw, tri, px, py, s, z)) sample_mask[s] &= ~(1u << lane);
        }
      }
    }

    // Output merger.
    uint32_t* data = edram.Data();
    const Float4 constant = {draw.state.blend_constant[0], draw.state.blend_constant[1],
                             draw.state.blend_constant[2], draw.state.blend_constant[3]};
    const int target_count = std::min<int>(draw.color_outputs, static_cast<int>(targets.colors.size()));
    for (int t = 0; t < target_count; ++t) {
      const ColorTargetSetup& target = targets.colors[t];
      const BlendState& blend = draw.state.blend[t];
      if ((blend.write_mask & 0xF) == 0) continue;
      const SurfaceAddressing& addressing = color_addressing[t];
      const bool plain = !blend.enable && (blend.write_mask & 0xF) == 0xF && !options.reference;
      for (int lane = 0; lane < lanes; ++lane) {
        const Float4 src = {out.color[t][0][lane], out.color[t][1][lane], out.color[t][2][lane],
                            out.color[t][3][lane]};
        const uint32_t px = static_cast<uint32_t>(bx + LaneX(lane));
        const uint32_t py = static_cast<uint32_t>(by + LaneY(lane) - band_y0);
        bool have_plain = false;
        PackedPixel plain_bits;
        for (uint32_t s = 0; s < samples; ++s) {
          if (!((sample_mask[s] >> lane) & 1u)) continue;
          const uint32_t a = addressing.DwordAddress(px, py, s);
          if (plain) {  // fast path: no read needed, one encode per pixel
            if (!have_plain) {
              plain_bits = OutputMergeSample(target.format, blend, target.exp_bias, src, {}, constant,
                                             options.unknowns);
              have_plain = true;
            }
            data[a] = plain_bits.lo;
            if (addressing.Is64bpp()) data[a + 1] = plain_bits.hi;
            continue;
          }
          const PackedPixel old_bits{data[a], addressing.Is64bpp() ? data[a + 1] : 0u};
          const PackedPixel bits = OutputMergeSample(target.format, blend, target.exp_bias, src, old_bits,
                                                     constant, options.unknowns);
          data[a] = bits.lo;
          if (addressing.Is64bpp()) data[a + 1] = bits.hi;
        }
      }
    }
  }

  // The fast path for one 4x4 block: block-level trivial accept/reject, incremental edge stepping, inputs
  // only as the draw needs them, and the structure-of-arrays encode/blend of output_merger.h.
  // Per-triangle lane offsets of the edge functions for the fast path (int32: see DrawBlockFast).
  struct EdgeLanes {
    alignas(16) int32_t offset[3][kBlockLanes];
    int64_t sample_delta[3][kMaxSamples];
  };

  void DrawBlockFast(const DrawRecord& draw, const TriangleSetup& tri, const float* attributes,
                     const EdgeLanes& lanes, const Rect& r, int32_t bx, int32_t by, bool known_full,
                     PixelInputs& in, PixelOutputs& out) {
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
      static_assert(((kColumnLanes[2] >> LaneAt(2, 3)) & 1u) && ((kRowLanes[3] >> LaneAt(2, 3)) & 1u) &&
                    ((kColumnLanes[1] >> LaneAt(1, 0)) & 1u) && ((kRowLanes[0] >> LaneAt(1, 0)) & 1u));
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
    if (need_bary) {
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
    const bool has_depth_work =
        targets.depth && (draw.state.depth_stencil.depth_test || draw.state.depth_stencil.stencil_test);
    if (draw.early_z && has_depth_work) {
      pixel_mask = 0;
      for (uint32_t s = 0; s < samples; ++s) {
        for (int lane = 0; lane < kBlockLanes; ++lane) {
          if (!((sample_mask[s] >> lane) & 1u)) continue;
          if (!DepthStencilSample(draw, tri, static_cast<uint32_t>(bx + LaneX(lane)),
                                  static_cast<uint32_t>(by + LaneY(lane)), s, sample_z(lane, s)))
            sample_mask[s] &= ~(1u << lane);
        }
        pixel_mask |= sample_mask[s];
      }
      if (pixel_mask == 0) return;
    }

    if (draw.uniform) {
      MergeUniform(draw, bx, by, sample_mask, out);
      return;
    }
    in.varying_count = draw.varying_count;
    in.live_mask = pixel_mask;
    in.front_facing = tri.front_facing;
    for (int lane = 0; lane < kBlockLanes; ++lane) {
      in.x_px[lane] = static_cast<float>(bx + LaneX(lane)) + 0.5f;
      in.y_px[lane] = static_cast<float>(by + LaneY(lane)) + 0.5f;
    }
    if (need_bary) {
      float b1[kBlockLanes], b2[kBlockLanes];
      for (int lane = 0; lane < kBlockLanes; ++lane) {
        b1[lane] = static_cast<float>(e_center[1][lane]) * tri.inv_area2;
        b2[lane] = static_cast<float>(e_center[2][lane]) * tri.inv_area2;
        in.z[lane] = tri.z[0] + b1[lane] * tri.z[1] + b2[lane] * tri.z[2];
      }
      if (draw.varying_count > 0) {
        const bool centroid_any = draw.state.centroid_mask != 0 && samples > 1;
        float w[kBlockLanes], cb1[kBlockLanes], cb2[kBlockLanes], cw[kBlockLanes];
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
              cb1[lane] =
                  static_cast<float>(e_center[1][lane] + tri.a[1] * ox + tri.b[1] * oy) * tri.inv_area2;
              cb2[lane] =
                  static_cast<float>(e_center[2][lane] + tri.a[2] * ox + tri.b[2] * oy) * tri.inv_area2;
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
      for (uint32_t s = 0; s < samples; ++s) {
        for (int lane = 0; lane < kBlockLanes; ++lane) {
          if (!((sample_mask[s] >> lane) & 1u)) continue;
          const float z = draw.shader->WritesDepth() ? out.depth[lane] : sample_z(lane, s);
          if (!DepthStencilSample(draw, tri, static_cast<uint32_t>(bx + LaneX(lane)),
                                  static_cast<uint32_t>(by + LaneY(lane)), s, z))
            sample_mask[s] &= ~(1u << lane);
        }
      }
    }

    MergeTargets(draw, bx, by, sample_mask, out, /*skip_plain=*/false);
  }

  // The general output merger of one block: exponent bias, optional source quantisation, blend, encode, mask.
  // `uniform_sources`: for flat draws, the draw's colour broadcast to a block with the exponent bias already
  // applied (DrawRecord::uniform_block); otherwise the shader's outputs in `out`, biased here in place.
  void MergeTargets(const DrawRecord& draw, int32_t bx, int32_t by, const uint32_t* sample_mask,
                    PixelOutputs& out, bool skip_plain, bool uniform_sources = false) {
    uint32_t* data = edram.Data();
    const Float4 constant = {draw.state.blend_constant[0], draw.state.blend_constant[1],
                             draw.state.blend_constant[2], draw.state.blend_constant[3]};
    const int target_count = std::min<int>(draw.color_outputs, static_cast<int>(targets.colors.size()));
    for (int t = 0; t < target_count; ++t) {
      const ColorTargetSetup& target = targets.colors[t];
      const BlendState& blend = draw.state.blend[t];
      if ((blend.write_mask & 0xF) == 0) continue;
      const SurfaceAddressing& addressing = color_addressing[t];
      const bool wide = addressing.Is64bpp();
      BlockColor& shader_out = out.color[t];
      if (target.exp_bias != 0 && !uniform_sources) {  // biased in place: the shader's output is consumed
        const float scale = ExpBiasScale(target.exp_bias);
        for (int c = 0; c < 4; ++c)
          for (int lane = 0; lane < kBlockLanes; ++lane) shader_out[c][lane] *= scale;
      }
      const BlockColor& src = uniform_sources ? draw.uniform_block[t] : shader_out;
      const bool plain = !blend.enable && (blend.write_mask & 0xF) == 0xF;
      if (plain && skip_plain) continue;
      uint32_t lo[kBlockLanes], hi[kBlockLanes];
      if (plain) EncodeBlock(target.format, src, lo, hi, options.unknowns);
      uint32_t row_start[4];
      if (plain && samples == 1 && sample_mask[0] != 0 &&
          addressing.BlockRowStarts(static_cast<uint32_t>(bx), static_cast<uint32_t>(by - band_y0),
                                    row_start)) {
        // Unblended 1x 32bpp: write the covered lanes row by row (the rows are contiguous dwords).
        const uint32_t m = sample_mask[0];
        for (int row = 0; row < 4; ++row) {
          uint32_t* dst = data + row_start[row];
          for (int x = 0; x < 4; ++x) {
            const int lane = LaneAt(x, row);
            if ((m >> lane) & 1u) dst[x] = lo[lane];
          }
        }
        continue;
      }
      if (samples == 1 && sample_mask[0] != 0 && !plain &&
          addressing.BlockRowStarts(static_cast<uint32_t>(bx), static_cast<uint32_t>(by - band_y0),
                                    row_start)) {
        // Contiguous rows: load the 4x4 destination as 4 row vectors into lane order, merge, store back the
        // merged lanes and the old value of the others (the block lies inside this thread's bin).
        alignas(16) uint32_t old_lo[kBlockLanes];
        uint32_t old_hi[kBlockLanes] = {};
#if XS_HAVE_SSE2
        // Rows r0..r3 of 4 dwords -> lane order: lanes 0-3 = (r0.x0, r0.x1, r1.x0, r1.x1), 4-7 = the x2, x3
        // halves, 8-15 the same for rows 2 and 3 (shader.h LaneAt).
        {
          __m128i row_v[4];
          for (int row = 0; row < 4; ++row)
            row_v[row] = _mm_loadu_si128(reinterpret_cast<const __m128i*>(data + row_start[row]));
          _mm_store_si128(reinterpret_cast<__m128i*>(old_lo + 0), _mm_unpacklo_epi64(row_v[0], row_v[1]));
          _mm_store_si128(reinterpret_cast<__m128i*>(old_lo + 4), _mm_unpackhi_epi64(row_v[0], row_v[1]));
          _mm_store_si128(reinterpret_cast<__m128i*>(old_lo + 8), _mm_unpacklo_epi64(row_v[2], row_v[3]));
          _mm_store_si128(reinterpret_cast<__m128i*>(old_lo + 12), _mm_unpackhi_epi64(row_v[2], row_v[3]));
        }
#else
        for (int row = 0; row < 4; ++row)
          for (int x = 0; x < 4; ++x)
            old_lo[LaneAt(x, row)] = data[row_start[row] + static_cast<uint32_t>(x)];
#endif
        if (!BlendMergeBlockFused(target.format, blend, src, old_lo, old_hi, constant, options.unknowns, lo,
                                  hi)) {
          goto general;  // the generic chain below handles every other case
        }
        const uint32_t m = sample_mask[0];
        alignas(16) uint32_t merged[kBlockLanes];
        for (int lane = 0; lane < kBlockLanes; ++lane)
          merged[lane] = ((m >> lane) & 1u) ? lo[lane] : old_lo[lane];
#if XS_HAVE_SSE2
        {
          const __m128i g0 = _mm_load_si128(reinterpret_cast<const __m128i*>(merged + 0));
          const __m128i g1 = _mm_load_si128(reinterpret_cast<const __m128i*>(merged + 4));
          const __m128i g2 = _mm_load_si128(reinterpret_cast<const __m128i*>(merged + 8));
          const __m128i g3 = _mm_load_si128(reinterpret_cast<const __m128i*>(merged + 12));
          _mm_storeu_si128(reinterpret_cast<__m128i*>(data + row_start[0]), _mm_unpacklo_epi64(g0, g1));
          _mm_storeu_si128(reinterpret_cast<__m128i*>(data + row_start[1]), _mm_unpackhi_epi64(g0, g1));
          _mm_storeu_si128(reinterpret_cast<__m128i*>(data + row_start[2]), _mm_unpacklo_epi64(g2, g3));
          _mm_storeu_si128(reinterpret_cast<__m128i*>(data + row_start[3]), _mm_unpackhi_epi64(g2, g3));
        }
#else
        for (int row = 0; row < 4; ++row)
          for (int x = 0; x < 4; ++x)
            data[row_start[row] + static_cast<uint32_t>(x)] = merged[LaneAt(x, row)];
#endif
        continue;
      }
    general:
      for (uint32_t s = 0; s < samples; ++s) {
        const uint32_t m = sample_mask[s];
        if (m == 0) continue;
        uint32_t address[kBlockLanes];
        addressing.BlockAddresses(static_cast<uint32_t>(bx), static_cast<uint32_t>(by - band_y0), s, address);
        if (!plain) {
          uint32_t old_lo[kBlockLanes] = {}, old_hi[kBlockLanes] = {};
          for (int lane = 0; lane < kBlockLanes; ++lane) {
            if (!((m >> lane) & 1u)) continue;
            old_lo[lane] = data[address[lane]];
            if (wide) old_hi[lane] = data[address[lane] + 1];
          }
          if (BlendMergeBlockFused(target.format, blend, src, old_lo, old_hi, constant, options.unknowns, lo,
                                   hi)) {
            // fused decode-blend-encode-mask (output_merger.h)
          } else {
            BlockColor blended;
            for (int c = 0; c < 4; ++c)
              for (int lane = 0; lane < kBlockLanes; ++lane) blended[c][lane] = src[c][lane];
            if (blend.enable) {
              if (options.unknowns.quantize_source_before_blend) {
                uint32_t qlo[kBlockLanes], qhi[kBlockLanes];
                EncodeBlock(target.format, blended, qlo, qhi, options.unknowns);
                DecodeBlock(target.format, qlo, qhi, blended);
              }
              BlockColor dst;
              DecodeBlock(target.format, old_lo, old_hi, dst);
              BlendBlock(target.format, blend, blended, dst, constant);
            }
            EncodeBlock(target.format, blended, lo, hi, options.unknowns);
            if ((blend.write_mask & 0xF) != 0xF) {
              for (int lane = 0; lane < kBlockLanes; ++lane) {
                const PackedPixel merged = MergeWriteMask(target.format, blend.write_mask,
                                                          {lo[lane], hi[lane]}, {old_lo[lane], old_hi[lane]});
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
  }

  // The output merger of a flat draw: unblended targets store the draw's pre-encoded bits; blended or masked
  // ones get the uniform colour in `out` and go through the general merge.
  void MergeUniform(const DrawRecord& draw, int32_t bx, int32_t by, const uint32_t* sample_mask,
                    PixelOutputs& out) {
    uint32_t* data = edram.Data();
    const int target_count = std::min<int>(draw.color_outputs, static_cast<int>(targets.colors.size()));
    bool any_general = false;
    for (int t = 0; t < target_count; ++t) {
      const BlendState& blend = draw.state.blend[t];
      if ((blend.write_mask & 0xF) == 0) continue;
      if (blend.enable || (blend.write_mask & 0xF) != 0xF) {
        any_general = true;
        continue;
      }
      const SurfaceAddressing& addressing = color_addressing[t];
      const PackedPixel bits = draw.uniform_bits[t];
      uint32_t row_start[4];
      if (samples == 1 && sample_mask[0] == 0xFFFFu &&
          addressing.BlockRowStarts(static_cast<uint32_t>(bx), static_cast<uint32_t>(by - band_y0),
                                    row_start)) {
        for (int row = 0; row < 4; ++row)
          for (uint32_t x = 0; x < 4; ++x) data[row_start[row] + x] = bits.lo;
        continue;
      }
      for (uint32_t s = 0; s < samples; ++s) {
        const uint32_t m = sample_mask[s];
        if (m == 0) continue;
        uint32_t address[kBlockLanes];
        addressing.BlockAddresses(static_cast<uint32_t>(bx), static_cast<uint32_t>(by - band_y0), s, address);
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
      MergeTargets(draw, bx, by, sample_mask, out, /*skip_plain=*/true, /*uniform_sources=*/true);
  }

  void ExecuteBin(int bin, int32_t band_begin, int32_t band_end) {
    const int bin_px = options.bin_tile_px;
    const int bxi = bin % bins_x, byi = bin / bins_x;
    Rect rect{bxi * bin_px, byi * bin_px,
              std::min<int32_t>((bxi + 1) * bin_px, static_cast<int32_t>(targets.width_px)),
              std::min<int32_t>((byi + 1) * bin_px, static_cast<int32_t>(targets.height_px))};
    rect.y0 = std::max(rect.y0, band_begin);
    rect.y1 = std::min(rect.y1, band_end);
    if (rect.y0 >= rect.y1) return;
    // Per-thread shader I/O blocks, reused across bins and frames (their contents are rewritten per block).
    thread_local std::unique_ptr<PixelInputs> in = std::make_unique<PixelInputs>();
    thread_local std::unique_ptr<PixelOutputs> out = std::make_unique<PixelOutputs>();
    for (const Command& command : commands) {
      if (const auto* clear = std::get_if<ClearCommand>(&command)) {
        ClearRect(*clear, rect);
        continue;
      }
      if (const auto* restore = std::get_if<RestoreDepthCommand>(&command)) {
        RestoreDepthRect(*restore->image, rect);
        continue;
      }
      const DrawRecord& draw = std::get<DrawRecord>(command);
      for (const DrawRecord::Chunk& chunk : draw.chunks) {
        for (uint32_t k = chunk.bin_start[bin]; k < chunk.bin_start[bin + 1]; ++k)
          DrawTriangle(draw, chunk.triangles[chunk.bin_triangles[k]], chunk.attributes.data(), rect, *in,
                       *out);
      }
    }
  }
};

Renderer::Renderer(RendererOptions options) : options_(options), impl_(std::make_unique<Impl>()) {
  impl_->options = options_;
}
Renderer::~Renderer() = default;

const EdramStorage& Renderer::Edram() const { return impl_->edram; }

Expected<bool> Renderer::BeginFrame(const TargetSetup& targets) {
  if (targets.width_px == 0 || targets.height_px == 0 || targets.width_px > kMaxTargetSizePx ||
      targets.height_px > kMaxTargetSizePx) {
    return MakeError("render target size " + std::to_string(targets.width_px) + "x" +
                     std::to_string(targets.height_px) + " is outside 1..8192");
  }
  if (targets.colors.size() > kMaxColorTargets) return MakeError("more than 4 colour targets");
  if (targets.colors.empty() && !targets.depth) return MakeError("a frame needs a colour or depth target");
  for (const ColorTargetSetup& c : targets.colors) {
    if (c.exp_bias < -32 || c.exp_bias > 31) return MakeError("color_exp_bias outside -32..31");
  }
  if (options_.bin_tile_px < kBlockSizePx || options_.bin_tile_px > kMaxBinTilePx ||
      options_.bin_tile_px % kBlockSizePx != 0) {
    return MakeError("bin tile size must be a multiple of 4 in 4..256");
  }
  Impl& impl = *impl_;
  impl.targets = targets;
  impl.commands.clear();
  impl.in_frame = true;
  impl.sample_offsets = SampleOffsets(targets.msaa, options_.sample_pattern);
  impl.samples = SampleCount(targets.msaa);
  impl.bins_x = static_cast<int>((targets.width_px + options_.bin_tile_px - 1) / options_.bin_tile_px);
  impl.bins_y = static_cast<int>((targets.height_px + options_.bin_tile_px - 1) / options_.bin_tile_px);
  impl.stats = {};
  return true;
}

void Renderer::ClearColor(int target, PackedPixel bits) {
  impl_->commands.emplace_back(ClearCommand{target, bits});
}
void Renderer::ClearDepthStencil(uint32_t packed_bits) {
  impl_->commands.emplace_back(ClearCommand{-1, {packed_bits, 0}});
}

Expected<bool> Renderer::RestoreDepthStencil(SurfaceImage image) {
  if (!impl_->in_frame) return MakeError("RestoreDepthStencil outside BeginFrame/EndFrame");
  const TargetSetup& t = impl_->targets;
  if (!t.depth) return MakeError("restore of depth/stencil into a target set without depth");
  if (!image.is_depth || image.depth_format != *t.depth || image.width_px != t.width_px ||
      image.height_px != t.height_px || image.samples != impl_->samples || image.words_per_sample != 1 ||
      image.words.size() != static_cast<std::size_t>(t.width_px) * t.height_px * impl_->samples) {
    return MakeError("restored depth/stencil surface does not match the target set");
  }
  impl_->commands.emplace_back(RestoreDepthCommand{std::make_shared<const SurfaceImage>(std::move(image))});
  return true;
}

Expected<bool> Renderer::Draw(const DrawCall& call) {
  Impl& impl = *impl_;
  if (!impl.in_frame) return MakeError("Draw outside BeginFrame/EndFrame");
  if (call.pixel_shader == nullptr) return MakeError("draw without a pixel shader");
  if (!call.vertex_stage) return MakeError("draw without a vertex stage");
  if (call.varying_count < 0 || call.varying_count > kMaxVaryings)
    return MakeError("varying count outside 0..16");
  if (!call.indices16.empty() && !call.indices32.empty())
    return MakeError("a draw has one index buffer at most");
  const int outputs =
      std::min<int>(call.pixel_shader->ColorOutputs(), static_cast<int>(impl.targets.colors.size()));
  for (int t = 0; t < outputs; ++t) {
    const ColorFormat format = impl.targets.colors[t].format;
    if (call.state.blend[t].enable && !Traits(format).Blendable() &&
        options_.float_blend == FloatBlendPolicy::kRefuse) {
      return MakeError("blending into " + std::string(ColorFormatName(format)) +
                       " is refused: Xenos cannot blend fp16/fp32 targets (use the 'host' float-blend policy "
                       "for a what-if)");
    }
  }
  const uint64_t index_count = !call.indices16.empty()   ? call.indices16.size()
                               : !call.indices32.empty() ? call.indices32.size()
                                                         : call.vertex_count;
  if (index_count > kMaxIndicesPerDraw) return MakeError("draw has more than 2^28 indices");
  const auto index_at = [&](uint64_t i) -> uint32_t {
    if (!call.indices16.empty()) return call.indices16[i];
    if (!call.indices32.empty()) return call.indices32[i];
    return static_cast<uint32_t>(i);
  };
  for (uint64_t i = 0; i < index_count; ++i) {
    if (index_at(i) >= call.vertex_count) {
      return MakeError("index " + std::to_string(index_at(i)) + " at position " + std::to_string(i) +
                       " is not below the vertex count " + std::to_string(call.vertex_count));
    }
  }
  // Vertex stage over every vertex.
  std::vector<VertexOutput>& vertices = impl.vertex_scratch;  // reused: no per-draw allocation or clearing
  if (vertices.size() < call.vertex_count) vertices.resize(call.vertex_count);
  constexpr uint64_t kChunkVertices = 4096;
  impl.RunParallel((call.vertex_count + kChunkVertices - 1) / kChunkVertices, [&](uint64_t c) {
    const uint64_t end = std::min<uint64_t>(call.vertex_count, (c + 1) * kChunkVertices);
    for (uint64_t v = c * kChunkVertices; v < end; ++v)
      call.vertex_stage(static_cast<uint32_t>(v), vertices[v]);
  });

  DrawRecord draw;
  draw.state = call.state;
  draw.shader = call.pixel_shader;
  draw.varying_count = call.varying_count;
  draw.color_outputs = outputs;
  draw.early_z =
      !call.pixel_shader->WritesDepth() && !call.pixel_shader->MayDiscard() && !call.state.alpha_test.enable;
  draw.needs_z = impl.targets.depth.has_value() || call.pixel_shader->ReadsDepth();
  draw.uniform =
      !call.pixel_shader->MayDiscard() && !call.pixel_shader->WritesDepth() && !call.state.alpha_test.enable;
  for (int t = 0; t < outputs && draw.uniform; ++t) {
    const Vec4* color = call.pixel_shader->UniformColor(t);
    if (color == nullptr) {
      draw.uniform = false;
      break;
    }
    const ColorTargetSetup& target = impl.targets.colors[t];
    const Float4 src = {(*color)[0], (*color)[1], (*color)[2], (*color)[3]};
    BlendState plain = call.state.blend[t];
    plain.enable = false;
    plain.write_mask = 0xF;
    const float scale = target.exp_bias != 0 ? ExpBiasScale(target.exp_bias) : 1.0f;
    for (int c = 0; c < 4; ++c)
      for (int lane = 0; lane < kBlockLanes; ++lane)
        draw.uniform_block[t][c][lane] = target.exp_bias != 0 ? src[c] * scale : src[c];
    draw.uniform_bits[t] =
        OutputMergeSample(target.format, plain, target.exp_bias, src, {}, {}, options_.unknowns);
  }
  SetupContext context = MakeSetupContext(impl.targets.width_px, impl.targets.height_px, options_.snap,
                                          &draw.state, call.varying_count);
  for (const SampleOffset& o : impl.sample_offsets) {
    context.sample_min_x = std::min(context.sample_min_x, o.x),
    context.sample_max_x = std::max(context.sample_max_x, o.x);
    context.sample_min_y = std::min(context.sample_min_y, o.y),
    context.sample_max_y = std::max(context.sample_max_y, o.y);
  }
  const uint64_t triangle_count = call.topology == Topology::kTriangleList ? index_count / 3
                                  : index_count >= 3                       ? index_count - 2
                                                                           : 0;
  // Setup and binning in chunks of triangles, in parallel when there are workers. Execution walks the chunks
  // in order, so the result does not depend on the thread count.
  constexpr uint64_t kChunkTriangles = 2048;
  const uint64_t chunk_count = (triangle_count + kChunkTriangles - 1) / kChunkTriangles;
  draw.chunks.resize(chunk_count);
  const int bin_px = options_.bin_tile_px;
  const std::size_t bin_count = static_cast<std::size_t>(impl.bins_x) * impl.bins_y;
  const int bins_x = impl.bins_x;
  const auto setup_chunk = [&](uint64_t c) {
    DrawRecord::Chunk& chunk = draw.chunks[c];
    chunk.triangles.reserve(kChunkTriangles);
    const uint64_t end = std::min(triangle_count, (c + 1) * kChunkTriangles);
    for (uint64_t t = c * kChunkTriangles; t < end; ++t) {
      uint32_t i0, i1, i2;
      if (call.topology == Topology::kTriangleList) {
        i0 = index_at(3 * t), i1 = index_at(3 * t + 1), i2 = index_at(3 * t + 2);
      } else if (t % 2 == 0) {
        i0 = index_at(t), i1 = index_at(t + 1), i2 = index_at(t + 2);
      } else {  // odd strip triangles swap the first two to keep the winding
        i0 = index_at(t + 1), i1 = index_at(t), i2 = index_at(t + 2);
      }
      SetupTriangle(context, vertices[i0], vertices[i1], vertices[i2], chunk.triangles, chunk.attributes);
    }
    // Counting sort of (bin, triangle) pairs: count, prefix-sum, place (stable, so submission order holds).
    chunk.bin_start.assign(bin_count + 1, 0u);
    for (const TriangleSetup& tri : chunk.triangles)
      for (int by = tri.y0_px / bin_px; by <= (tri.y1_px - 1) / bin_px; ++by)
        for (int bx = tri.x0_px / bin_px; bx <= (tri.x1_px - 1) / bin_px; ++bx)
          ++chunk.bin_start[static_cast<std::size_t>(by) * bins_x + bx + 1];
    for (std::size_t b = 0; b < bin_count; ++b) chunk.bin_start[b + 1] += chunk.bin_start[b];
    chunk.bin_triangles.resize(chunk.bin_start[bin_count]);
    std::vector<uint32_t> cursor(chunk.bin_start.begin(), chunk.bin_start.end() - 1);
    for (uint32_t t = 0; t < chunk.triangles.size(); ++t) {
      const TriangleSetup& tri = chunk.triangles[t];
      for (int by = tri.y0_px / bin_px; by <= (tri.y1_px - 1) / bin_px; ++by)
        for (int bx = tri.x0_px / bin_px; bx <= (tri.x1_px - 1) / bin_px; ++bx)
          chunk.bin_triangles[cursor[static_cast<std::size_t>(by) * bins_x + bx]++] = t;
    }
  };
  impl.RunParallel(chunk_count, setup_chunk);
  impl.stats.triangles_in += triangle_count;
  for (const DrawRecord::Chunk& chunk : draw.chunks) impl.stats.triangles_setup += chunk.triangles.size();
  impl.stats.draws += 1;
  impl.commands.emplace_back(std::move(draw));
  return true;
}

FrameOutput Renderer::EndFrame(bool copy_out) {
  Impl& impl = *impl_;
  const TargetSetup& targets = impl.targets;
  FrameOutput output;
  // EDRAM placement: the set's footprint; predicated tiling in horizontal bands when it exceeds the budget.
  RenderTargetSet set;
  set.width_px = targets.width_px;
  set.height_px = targets.height_px;
  set.msaa = targets.msaa;
  set.color_count = static_cast<uint32_t>(targets.colors.size());
  for (std::size_t i = 0; i < targets.colors.size(); ++i) set.color_formats[i] = targets.colors[i].format;
  set.depth_format = targets.depth;
  const EdramFootprint footprint = ComputeEdramFootprint(set);
  const uint32_t budget = std::min<uint32_t>(options_.edram_tiles, kEdramTileCount);
  uint32_t rows_per_band = footprint.tile_rows;
  if (footprint.total_tiles > budget)
    rows_per_band = std::max<uint32_t>(1, budget / footprint.row_pitch_tiles);
  const uint32_t band_height_px = rows_per_band * TileRowHeightPx(targets.msaa);
  const uint32_t passes = (targets.height_px + band_height_px - 1) / band_height_px;
  impl.stats.passes = passes;
  impl.stats.edram_tiles = footprint.total_tiles;

  // Output images.
  const uint32_t samples = impl.samples;
  const bool allocate = copy_out || passes > 1;
  for (const ColorTargetSetup& c : targets.colors) {
    if (!allocate) break;
    SurfaceImage image;
    image.color_format = c.format;
    image.width_px = targets.width_px;
    image.height_px = targets.height_px;
    image.samples = samples;
    image.words_per_sample = Traits(c.format).Is64bpp() ? 2 : 1;
    image.words.assign(
        static_cast<std::size_t>(image.width_px) * image.height_px * samples * image.words_per_sample, 0);
    output.colors.push_back(std::move(image));
  }
  if (targets.depth && allocate) {
    SurfaceImage image;
    image.is_depth = true;
    image.depth_format = *targets.depth;
    image.width_px = targets.width_px;
    image.height_px = targets.height_px;
    image.samples = samples;
    image.words.assign(static_cast<std::size_t>(image.width_px) * image.height_px * samples, 0);
    output.depth = std::move(image);
  }

  const int bin_count = impl.bins_x * impl.bins_y;
  for (uint32_t band = 0; band < passes; ++band) {
    const int32_t band_begin = static_cast<int32_t>(band * band_height_px);
    const int32_t band_end = static_cast<int32_t>(std::min(targets.height_px, (band + 1) * band_height_px));
    const uint32_t band_rows = static_cast<uint32_t>(band_end - band_begin);
    // Surfaces placed consecutively from tile 0, in footprint order (colour 0..3, then depth).
    impl.color_addressing.clear();
    uint32_t base = 0;
    for (std::size_t i = 0; i < footprint.surface_count; ++i) {
      const EdramSurfaceFootprint& f = footprint.surfaces[i];
      EdramSurface surface{base, targets.width_px, targets.msaa, f.is_64bpp, f.is_depth};
      if (f.is_depth) {
        impl.depth_addressing = SurfaceAddressing(surface, band_rows);
      } else {
        impl.color_addressing.emplace_back(surface, band_rows);
      }
      base += f.pitch_tiles * rows_per_band;
    }
    impl.band_y0 = band_begin;
    impl.RunParallel(static_cast<uint64_t>(bin_count),
                     [&](uint64_t bin) { impl.ExecuteBin(static_cast<int>(bin), band_begin, band_end); });
    if (!copy_out && passes == 1) break;
    // Raw copy-out of the band (a 1-sample, no-conversion resolve of every sample).
    const uint32_t* data = impl.edram.Data();
    for (std::size_t t = 0; t < output.colors.size(); ++t) {
      SurfaceImage& image = output.colors[t];
      for (uint32_t y = static_cast<uint32_t>(band_begin); y < static_cast<uint32_t>(band_end); ++y)
        for (uint32_t x = 0; x < image.width_px; ++x)
          for (uint32_t s = 0; s < samples; ++s) {
            const uint32_t a =
                impl.color_addressing[t].DwordAddress(x, y - static_cast<uint32_t>(band_begin), s);
            const uint32_t w = image.WordIndex(x, y, s);
            image.words[w] = data[a];
            if (image.words_per_sample == 2) image.words[w + 1] = data[a + 1];
          }
    }
    if (output.depth) {
      SurfaceImage& image = *output.depth;
      for (uint32_t y = static_cast<uint32_t>(band_begin); y < static_cast<uint32_t>(band_end); ++y)
        for (uint32_t x = 0; x < image.width_px; ++x)
          for (uint32_t s = 0; s < samples; ++s)
            image.words[image.WordIndex(x, y, s)] =
                data[impl.depth_addressing.DwordAddress(x, y - static_cast<uint32_t>(band_begin), s)];
    }
  }
  output.stats = impl.stats;
  impl.commands.clear();
  impl.in_frame = false;
  return output;
}

}  // namespace xs::raster
