#include "raster/block_reference.h"

#include <algorithm>

#include "raster/depth_stencil_test.h"
#include "raster/limits.h"
#include "raster/output_merger.h"

namespace xs::raster {
namespace {

// The 2x2 quad at (bx, by), bx and by even: the shader's lanes 0..3 (shader.h LaneX/LaneY).
void DrawQuad(const BandContext& band, const DrawRecord& draw, const TriangleSetup& tri,
              const float* attributes, const BinRect& r, int32_t bx, int32_t by, PixelInputs& in,
              PixelOutputs& out) {
  const uint32_t samples = band.samples;
  const SampleOffset* sample_offsets = band.sample_offsets;
  // Coverage per sample, lanes in the shader's quad order.
  uint32_t sample_mask[kMaxSamples] = {0, 0, 0, 0};
  constexpr int lanes = 4;
  int64_t e_center[3][kBlockLanes];
  for (int lane = 0; lane < lanes; ++lane) {
    const int32_t px = bx + LaneX(lane), py = by + LaneY(lane);
    const bool inside = px >= r.x0 && px < r.x1 && py >= r.y0 && py < r.y1;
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

  // Shader inputs for every lane (helpers included).
  in.varying_count = draw.varying_count;
  in.live_mask = pixel_mask;
  in.front_facing = tri.front_facing;
  const float* planes = attributes + tri.attr_offset;
  for (int lane = 0; lane < kBlockLanes; ++lane) {
    const int src_lane = lane & 3;  // lanes beyond the quad copy it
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
    const float w_centroid =
        (cb1 == b1 && cb2 == b2) ? w_center : 1.0f / (tri.inv_w[0] + cb1 * tri.inv_w[1] + cb2 * tri.inv_w[2]);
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
  // Depth/stencil, late for every draw (the fast path tests early where the result cannot differ).
  if (HasDepthWork(band, draw)) {
    for (uint32_t s = 0; s < samples; ++s) {
      for (int lane = 0; lane < lanes; ++lane) {
        if (!((sample_mask[s] >> lane) & 1u)) continue;
        const uint32_t px = static_cast<uint32_t>(bx + LaneX(lane)),
                       py = static_cast<uint32_t>(by + LaneY(lane));
        const float z = draw.shader->WritesDepth() ? out.depth[lane] : sample_z(lane, s);
        if (!DepthStencilSample(band, draw, tri, px, py, s, z)) sample_mask[s] &= ~(1u << lane);
      }
    }
  }

  // Output merger.
  uint32_t* data = band.edram;
  const formats::Float4 constant = {draw.state.blend_constant[0], draw.state.blend_constant[1],
                                    draw.state.blend_constant[2], draw.state.blend_constant[3]};
  const int target_count = std::min<int>(draw.color_outputs, static_cast<int>(band.targets->colors.size()));
  for (int t = 0; t < target_count; ++t) {
    const ColorTargetSetup& target = band.targets->colors[t];
    const BlendState& blend = draw.state.blend[t];
    if ((blend.write_mask & 0xF) == 0) continue;
    const SurfaceAddressing& addressing = band.color_addressing[t];
    for (int lane = 0; lane < lanes; ++lane) {
      const formats::Float4 src = {out.color[t][0][lane], out.color[t][1][lane], out.color[t][2][lane],
                                   out.color[t][3][lane]};
      const uint32_t px = static_cast<uint32_t>(bx + LaneX(lane));
      const uint32_t py = static_cast<uint32_t>(by + LaneY(lane) - band.band_y0);
      for (uint32_t s = 0; s < samples; ++s) {
        if (!((sample_mask[s] >> lane) & 1u)) continue;
        const uint32_t a = addressing.DwordAddress(px, py, s);
        const formats::PackedPixel old_bits{data[a], addressing.Is64bpp() ? data[a + 1] : 0u};
        const formats::PackedPixel bits = OutputMergeSample(target.format, blend, target.exp_bias, src,
                                                            old_bits, constant, band.options->unknowns);
        data[a] = bits.lo;
        if (addressing.Is64bpp()) data[a + 1] = bits.hi;
      }
    }
  }
}

}  // namespace

void DrawTriangleReference(const BandContext& band, const DrawRecord& draw, const TriangleSetup& tri,
                           const float* attributes, const BinRect& rect, PixelInputs& in, PixelOutputs& out) {
  const int32_t x0 = std::max(tri.x0_px, rect.x0), y0 = std::max(tri.y0_px, rect.y0);
  const int32_t x1 = std::min(tri.x1_px, rect.x1), y1 = std::min(tri.y1_px, rect.y1);
  if (x0 >= x1 || y0 >= y1) return;
  for (int32_t by = y0 & ~1; by < y1; by += 2)
    for (int32_t bx = x0 & ~1; bx < x1; bx += 2)
      DrawQuad(band, draw, tri, attributes, BinRect{x0, y0, x1, y1}, bx, by, in, out);
}

}  // namespace xs::raster
