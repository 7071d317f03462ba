// Triangle setup: clip in homogeneous space (near z = 0, far z = w, the guard band), perspective divide,
// viewport with the Xenos pixel-centre rule, snap to the sub-pixel grid, cull, and the integer edge equations
// with the top-left fill rule. Owns: those steps and the per-triangle data execution reads. Does not own:
// binning (pass_recording.cpp) or pixels (block_execute.h, block_reference.h).
//
// Conventions: window coordinates in px with y down; pixel (i, j) covers [i, i+1) x [j, j+1) and its centre
// is (i + 0.5, j + 0.5). Fixed-point coordinates are in 1/16 px. Edge i is opposite vertex i and
//   E_i(X, Y) = A_i * X + B_i * Y + C_i   (int64, X and Y in 1/16 px),  E_0 + E_1 + E_2 = twice the area > 0,
// so E_i / (2 area) is vertex i's screen-space barycentric weight. A sample is covered when every
// E_i + bias_i >= 0, with bias_i = 0 on top and left edges and -1 elsewhere (Direct3D's top-left rule, which
// Xenia assumes for Xenos, docs/evidence/xenos.md §5).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "raster/limits.h"
#include "raster/shader.h"
#include "raster/state.h"

namespace xs::raster {

struct SampleOffset;  // renderer.h

constexpr int32_t kSampleTestBoxPx = 2;

struct SnapSettings {
  PixelCenter pixel_center = PixelCenter::kD3D9;
  VertexQuantization quantization = VertexQuantization::k1_16;
  VertexRounding rounding = VertexRounding::kRoundToEven;
};

// Window coordinate (px) -> fixed point (1/16 px) on the quantisation grid with the rounding mode.
int32_t SnapToGrid(float window_px, VertexQuantization quantization, VertexRounding rounding);

// The data execution needs for one triangle.
struct TriangleSetup {
  int64_t a[3], b[3], c[3];  // edge equations (see header comment)
  int32_t bias[3];           // 0 or -1: the fill rule
  int64_t area2;             // twice the area in (1/16 px)^2, > 0
  float inv_area2;           // 1 / float(area2)
  int32_t x0_px, y0_px, x1_px,
      y1_px;  // pixel bounding box [x0, x1) x [y0, y1), clipped to target and scissor
  bool front_facing;
  // Interpolation planes, value(b1, b2) = v0 + b1 * d1 + b2 * d2 with b_i the barycentrics:
  float z[3];            // z (viewport-mapped): z0, z1 - z0, z2 - z0 (screen-linear)
  float inv_w[3];        // 1/w planes
  uint32_t attr_offset;  // into the draw's attribute array: varying_count * 4 * 3 floats (v/w planes)
};

struct SetupContext {
  uint32_t target_width_px = 0, target_height_px = 0;
  SnapSettings snap;
  const PipelineState* state = nullptr;
  int varying_count = 0;
  // Derived once per draw by MakeSetupContext: the viewport, the pixel-centre offset, the six clip planes
  // (near z >= 0, far z <= w, the guard band in x and y) and the scissor-and-target rectangle.
  float vp_x = 0.0f, vp_y = 0.0f, vp_w = 0.0f, vp_h = 0.0f, center_offset = 0.0f;
  std::array<Vec4, 6> planes{};
  int32_t clip_x0 = 0, clip_y0 = 0, clip_x1 = 0, clip_y1 = 0;
  // Extent of the sample offsets from the pixel centre, in 1/16 px (all 0 at 1x): bounds the pixel box.
  int32_t sample_min_x = 0, sample_max_x = 0, sample_min_y = 0, sample_max_y = 0;
  // The sample offsets themselves (1/16 px from the pixel centre) and whether SetupTriangle drops a small
  // triangle that covers none of them (see SetupTriangle); the reference path keeps every triangle.
  const SampleOffset* sample_offsets = nullptr;
  uint32_t samples = 1;
  bool drop_sampleless = false;
};

SetupContext MakeSetupContext(uint32_t target_width_px, uint32_t target_height_px, const SnapSettings& snap,
                              const PipelineState* state, int varying_count);

// A vertex after the perspective divide, the viewport and the snap, when it needs no clipping: `inside` =
// finite, inside all six clip planes and w > 0 (then x, y in 1/16 px, z viewport-mapped, inv_w = 1/w).
struct ProjectedVertex {  // no member initialisers: SetupTriangle keeps 12 of them on its stack per call
  int64_t x, y;
  float z, inv_w;
  bool inside;
};
ProjectedVertex ProjectVertex(const SetupContext& context, const Vec4& clip_position);

// Clips, sets up and appends the triangle (0, 1 or several after clipping) to `out` / `attributes`. With
// context.drop_sampleless, a triangle whose pixel box spans at most kSampleTestBoxPx x kSampleTestBoxPx
// pixels and which covers none of their samples (the coverage rule above, the one block_execute.cpp and
// block_reference.cpp apply) is not appended: it would produce no pixel, no depth and no stencil update. Each
// vertex is 1 + context.varying_count consecutive Vec4s: the clip-space position, then the varyings.
// `projected_vertices` (optional): ProjectVertex of the three, computed once per vertex of a draw; a
// triangle whose three are inside skips the clip tests and the projection (the same values either way).
void SetupTriangle(const SetupContext& context, const Vec4* v0, const Vec4* v1, const Vec4* v2,
                   std::vector<TriangleSetup>& out, std::vector<float>& attributes,
                   const ProjectedVertex* const* projected_vertices = nullptr);

}  // namespace xs::raster
