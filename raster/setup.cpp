#include "raster/setup.h"

#include <algorithm>
#include <array>
#include <climits>
#include <cmath>

#include "raster/renderer.h"
#include "xenos_formats/f32_bits.h"

namespace xs::raster {
namespace {

constexpr int64_t FloorDiv(int64_t a, int64_t b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

struct ClipVertex {
  Vec4 position;
  std::array<Vec4, kMaxVaryings> varyings;
};

float PlaneDistance(const Vec4& plane, const Vec4& p) {
  return plane[0] * p[0] + plane[1] * p[1] + plane[2] * p[2] + plane[3] * p[3];
}

ClipVertex Lerp(const ClipVertex& a, const ClipVertex& b, float t, int varying_count) {
  ClipVertex out;
  for (int c = 0; c < 4; ++c) out.position[c] = a.position[c] + t * (b.position[c] - a.position[c]);
  for (int v = 0; v < varying_count; ++v)
    for (int c = 0; c < 4; ++c)
      out.varyings[v][c] = a.varyings[v][c] + t * (b.varyings[v][c] - a.varyings[v][c]);
  return out;
}

bool Finite(const Vec4& p) {
  return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]) && std::isfinite(p[3]);
}

// Planes (bit p = plane p of SetupContext::planes) that clip position q lies outside of. The planes'
// distances with their zero coefficients dropped: the same values as PlaneDistance up to the sign of a zero,
// which the >= 0 test ignores.
uint32_t OutsidePlanes(const SetupContext& context, const Vec4& q) {
  const std::array<Vec4, 6>& planes = context.planes;
  const float distance[6] = {q[2],
                             q[3] - q[2],
                             q[0] + planes[2][3] * q[3],
                             planes[3][3] * q[3] - q[0],
                             q[1] + planes[4][3] * q[3],
                             planes[5][3] * q[3] - q[1]};
  uint32_t outside = 0;
  for (int p = 0; p < 6; ++p)
    if (!(distance[p] >= 0.0f)) outside |= 1u << p;
  return outside;
}

// Perspective divide, viewport, snap; false for w <= 0 (or NaN).
bool Project(const SetupContext& context, const Vec4& p, ProjectedVertex& out) {
  if (!(p[3] > 0.0f)) return false;
  const PipelineState& state = *context.state;
  const float inv_w = 1.0f / p[3];
  const float ndc_x = p[0] * inv_w, ndc_y = p[1] * inv_w, ndc_z = p[2] * inv_w;
  const float win_x = context.vp_x + (ndc_x * 0.5f + 0.5f) * context.vp_w + context.center_offset;
  const float win_y = context.vp_y + (0.5f - ndc_y * 0.5f) * context.vp_h + context.center_offset;
  if (context.snap.quantization == VertexQuantization::k1_16 &&
      context.snap.rounding == VertexRounding::kRoundToEven) {  // the default: SnapToGrid inlined
    out.x = static_cast<int64_t>((static_cast<double>(win_x) * kSubpixelScale + 6755399441055744.0) -
                                 6755399441055744.0);
    out.y = static_cast<int64_t>((static_cast<double>(win_y) * kSubpixelScale + 6755399441055744.0) -
                                 6755399441055744.0);
  } else {
    out.x = SnapToGrid(win_x, context.snap.quantization, context.snap.rounding);
    out.y = SnapToGrid(win_y, context.snap.quantization, context.snap.rounding);
  }
  out.z = state.viewport.min_z + ndc_z * (state.viewport.max_z - state.viewport.min_z);
  out.inv_w = inv_w;
  return true;
}

// Whether any sample of a pixel of the triangle's box is covered: E_e + bias_e >= 0 for the three edges at
// X = 16 x + 8 + offset.x, Y = 16 y + 8 + offset.y (setup.h).
[[gnu::noinline]] bool CoversASample(const SetupContext& context, const TriangleSetup& tri) {
  static constexpr SampleOffset kCentre{0, 0};
  const SampleOffset* offsets = context.sample_offsets != nullptr ? context.sample_offsets : &kCentre;
  const uint32_t samples = context.sample_offsets != nullptr ? context.samples : 1u;
  for (int32_t y = tri.y0_px; y < tri.y1_px; ++y) {
    for (int32_t x = tri.x0_px; x < tri.x1_px; ++x) {
      for (uint32_t s = 0; s < samples; ++s) {
        const int64_t sx = int64_t{x} * kSubpixelScale + kSubpixelScale / 2 + offsets[s].x;
        const int64_t sy = int64_t{y} * kSubpixelScale + kSubpixelScale / 2 + offsets[s].y;
        bool inside = true;
        for (int e = 0; e < 3 && inside; ++e)
          inside = tri.a[e] * sx + tri.b[e] * sy + tri.c[e] + tri.bias[e] >= 0;
        if (inside) return true;
      }
    }
  }
  return false;
}

}  // namespace

ProjectedVertex ProjectVertex(const SetupContext& context, const Vec4& clip_position) {
  ProjectedVertex v{0, 0, 0.0f, 0.0f, false};
  v.inside = Finite(clip_position) && OutsidePlanes(context, clip_position) == 0 &&
             Project(context, clip_position, v);
  return v;
}

SetupContext MakeSetupContext(uint32_t target_width_px, uint32_t target_height_px, const SnapSettings& snap,
                              const PipelineState* state, int varying_count) {
  SetupContext c;
  c.target_width_px = target_width_px;
  c.target_height_px = target_height_px;
  c.snap = snap;
  c.state = state;
  c.varying_count = varying_count;
  const Viewport& vp = state->viewport;
  c.vp_w = vp.width > 0.0f ? vp.width : static_cast<float>(target_width_px);
  c.vp_h = vp.height > 0.0f ? vp.height : static_cast<float>(target_height_px);
  c.vp_x = vp.width > 0.0f ? vp.x : 0.0f;
  c.vp_y = vp.height > 0.0f ? vp.y : 0.0f;
  c.center_offset = snap.pixel_center == PixelCenter::kD3D9 ? 0.5f : 0.0f;
  // Guard band: window coordinates within +-kGuardBandClipPx (limits.h), expressed as NDC bounds.
  const float lo = -kGuardBandClipPx, hi = kGuardBandClipPx;
  const float x_lo = ((lo - c.vp_x - c.center_offset) / c.vp_w - 0.5f) * 2.0f;
  const float x_hi = ((hi - c.vp_x - c.center_offset) / c.vp_w - 0.5f) * 2.0f;
  const float y_hi = (0.5f - (lo - c.vp_y - c.center_offset) / c.vp_h) * 2.0f;  // y is flipped
  const float y_lo = (0.5f - (hi - c.vp_y - c.center_offset) / c.vp_h) * 2.0f;
  c.planes[0] = {0.0f, 0.0f, 1.0f, 0.0f};   // near: z >= 0
  c.planes[1] = {0.0f, 0.0f, -1.0f, 1.0f};  // far: z <= w
  c.planes[2] = {1.0f, 0.0f, 0.0f, -x_lo};  // x >= x_lo * w
  c.planes[3] = {-1.0f, 0.0f, 0.0f, x_hi};  // x <= x_hi * w
  c.planes[4] = {0.0f, 1.0f, 0.0f, -y_lo};  // y >= y_lo * w
  c.planes[5] = {0.0f, -1.0f, 0.0f, y_hi};  // y <= y_hi * w
  c.clip_x1 = static_cast<int32_t>(target_width_px);
  c.clip_y1 = static_cast<int32_t>(target_height_px);
  if (state->scissor.enable) {
    c.clip_x0 = std::max(c.clip_x0, state->scissor.x0);
    c.clip_y0 = std::max(c.clip_y0, state->scissor.y0);
    c.clip_x1 = std::min(c.clip_x1, state->scissor.x1);
    c.clip_y1 = std::min(c.clip_y1, state->scissor.y1);
  }
  return c;
}

int32_t SnapToGrid(float window_px, VertexQuantization quantization, VertexRounding rounding) {
  const int32_t step = 1 << static_cast<int>(quantization);                      // in 1/16 px
  const double scaled = static_cast<double>(window_px) * kSubpixelScale / step;  // exact: power-of-two scale
  double rounded = 0.0;
  switch (rounding) {
    case VertexRounding::kTruncate:
      rounded = std::trunc(scaled);
      break;
    case VertexRounding::kRound:
      rounded = std::round(scaled);
      break;  // half away from zero
    case VertexRounding::kRoundToEven:
      // Adding and subtracting 1.5 * 2^52 rounds a double of magnitude < 2^51 to an integer, ties to even
      // (the IEEE roundTiesToEven of the addition); |scaled| <= 2^19 here.
      rounded = (scaled + 6755399441055744.0) - 6755399441055744.0;
      break;
    case VertexRounding::kRoundToOdd: {
      const double f = std::floor(scaled);
      const double frac = scaled - f;
      rounded = frac > 0.5 ? f + 1.0 : (frac < 0.5 ? f : (std::fmod(f, 2.0) != 0.0 ? f : f + 1.0));
      break;
    }
  }
  return static_cast<int32_t>(rounded) * step;
}

void SetupTriangle(const SetupContext& context, const Vec4* v0, const Vec4* v1, const Vec4* v2,
                   std::vector<TriangleSetup>& out, std::vector<float>& attributes,
                   const ProjectedVertex* const* projected_vertices) {
  const PipelineState& state = *context.state;
  if (!Finite(v0[0]) || !Finite(v1[0]) || !Finite(v2[0])) return;  // documented: dropped
  const int varying_count = context.varying_count;
  const int32_t clip_x0 = context.clip_x0, clip_y0 = context.clip_y0;
  const int32_t clip_x1 = context.clip_x1, clip_y1 = context.clip_y1;
  if (clip_x0 >= clip_x1 || clip_y0 >= clip_y1) return;

  int count = 3;
  // Unclipped triangles (the common case) are read in place; clipped ones from the polygon buffers.
  // (Assigned, not brace-initialised: that would zero the other nine entries of each with a `rep stos` per
  // triangle.)
  const Vec4* position[12];
  const Vec4* varyings[12];
  position[0] = v0, position[1] = v1, position[2] = v2;
  varyings[0] = v0 + 1, varyings[1] = v1 + 1, varyings[2] = v2 + 1;
  std::array<ProjectedVertex, 12> projected;
  std::array<ClipVertex, 12> polygon_a, polygon_b;
  if (projected_vertices != nullptr && projected_vertices[0]->inside && projected_vertices[1]->inside &&
      projected_vertices[2]->inside) {
    // Projected once per vertex by the caller (ProjectVertex: the same computation as below).
    for (int i = 0; i < 3; ++i) projected[i] = *projected_vertices[i];
  } else {
    // Clip (Sutherland-Hodgman against the planes a vertex lies outside of).
    const std::array<Vec4, 6>& planes = context.planes;
    const Vec4* input[3] = {v0, v1, v2};
    uint32_t outside_any = 0;
    for (int i = 0; i < 3; ++i) outside_any |= OutsidePlanes(context, input[i][0]);
    if (outside_any != 0) {
      for (int i = 0; i < 3; ++i) {
        polygon_a[i].position = input[i][0];
        for (int v = 0; v < varying_count; ++v) polygon_a[i].varyings[v] = input[i][1 + v];
      }
    }
    ClipVertex* current = polygon_a.data();
    ClipVertex* next = polygon_b.data();
    for (int p = 0; p < 6 && count >= 3; ++p) {
      if ((outside_any & (1u << p)) == 0) continue;
      int next_count = 0;
      for (int i = 0; i < count; ++i) {
        const ClipVertex& a = current[i];
        const ClipVertex& b = current[(i + 1) % count];
        const float da = PlaneDistance(planes[p], a.position);
        const float db = PlaneDistance(planes[p], b.position);
        if (da >= 0.0f) next[next_count++] = a;
        if ((da >= 0.0f) != (db >= 0.0f)) next[next_count++] = Lerp(a, b, da / (da - db), varying_count);
      }
      std::swap(current, next);
      count = next_count;
    }
    if (count < 3) return;
    if (outside_any != 0) {
      for (int i = 0; i < count; ++i)
        position[i] = &current[i].position, varyings[i] = current[i].varyings.data();
    }
    // Project, map to the window, snap.
    for (int i = 0; i < count; ++i)
      if (!Project(context, *position[i], projected[i])) return;  // only a degenerate input reaches w <= 0
  }

  for (int fan = 1; fan + 1 < count; ++fan) {
    int index[3] = {0, fan, fan + 1};
    const auto area_of = [&](const int* idx) {
      const ProjectedVertex &p0 = projected[idx[0]], &p1 = projected[idx[1]], &p2 = projected[idx[2]];
      return (p1.x - p0.x) * (p2.y - p0.y) - (p1.y - p0.y) * (p2.x - p0.x);
    };
    int64_t area2 = area_of(index);
    if (area2 == 0) continue;
    const bool clockwise = area2 > 0;  // y down: positive signed area is clockwise on screen
    if ((state.cull == CullMode::kCw && clockwise) || (state.cull == CullMode::kCcw && !clockwise)) continue;
    if (!clockwise) {
      std::swap(index[1], index[2]);
      area2 = -area2;
    }
    TriangleSetup tri;
    tri.front_facing = clockwise != state.front_counter_clockwise;
    tri.area2 = area2;
    tri.inv_area2 = 1.0f / static_cast<float>(area2);
    int64_t min_x = INT64_MAX, min_y = INT64_MAX, max_x = INT64_MIN, max_y = INT64_MIN;
    for (int e = 0; e < 3; ++e) {
      const ProjectedVertex& a = projected[index[(e + 1) % 3]];
      const ProjectedVertex& b = projected[index[(e + 2) % 3]];
      const int64_t dx = b.x - a.x, dy = b.y - a.y;
      tri.a[e] = -dy;
      tri.b[e] = dx;
      tri.c[e] = dy * a.x - dx * a.y;
      tri.bias[e] = (dy < 0 || (dy == 0 && dx > 0)) ? 0 : -1;
      const ProjectedVertex& p = projected[index[e]];
      min_x = std::min(min_x, p.x);
      min_y = std::min(min_y, p.y);
      max_x = std::max(max_x, p.x);
      max_y = std::max(max_y, p.y);
    }
    // Pixels with a sample X = 16 x + 8 + o (o within the sample offsets) inside [min, max] of the vertices.
    const auto ceil_div = [](int64_t a) { return -FloorDiv(-a, kSubpixelScale); };
    const int64_t half = kSubpixelScale / 2;
    tri.x0_px =
        static_cast<int32_t>(std::max<int64_t>(ceil_div(min_x - half - context.sample_max_x), clip_x0));
    tri.y0_px =
        static_cast<int32_t>(std::max<int64_t>(ceil_div(min_y - half - context.sample_max_y), clip_y0));
    tri.x1_px = static_cast<int32_t>(
        std::min<int64_t>(FloorDiv(max_x - half - context.sample_min_x, kSubpixelScale) + 1, clip_x1));
    tri.y1_px = static_cast<int32_t>(
        std::min<int64_t>(FloorDiv(max_y - half - context.sample_min_y, kSubpixelScale) + 1, clip_y1));
    if (tri.x0_px >= tri.x1_px || tri.y0_px >= tri.y1_px) continue;
    if (tri.x1_px - tri.x0_px <= kSampleTestBoxPx && tri.y1_px - tri.y0_px <= kSampleTestBoxPx &&
        context.drop_sampleless && !CoversASample(context, tri))
      continue;
    const ProjectedVertex &p0 = projected[index[0]], &p1 = projected[index[1]], &p2 = projected[index[2]];
    tri.z[0] = p0.z;
    tri.z[1] = p1.z - p0.z;
    tri.z[2] = p2.z - p0.z;
    tri.inv_w[0] = p0.inv_w;
    tri.inv_w[1] = p1.inv_w - p0.inv_w;
    tri.inv_w[2] = p2.inv_w - p0.inv_w;
    tri.attr_offset = static_cast<uint32_t>(attributes.size());
    if (varying_count > 0)
      attributes.resize(attributes.size() + static_cast<std::size_t>(varying_count) * 12);
    float* plane = attributes.data() + tri.attr_offset;
    for (int v = 0; v < varying_count; ++v) {
      for (int c = 0; c < 4; ++c, plane += 3) {
        const float g0 = varyings[index[0]][v][c] * p0.inv_w;
        const float g1 = varyings[index[1]][v][c] * p1.inv_w;
        const float g2 = varyings[index[2]][v][c] * p2.inv_w;
        plane[0] = g0;
        plane[1] = g1 - g0;
        plane[2] = g2 - g0;
      }
    }
    out.push_back(tri);
  }
}

}  // namespace xs::raster
