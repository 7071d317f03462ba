// Helpers shared by the raster tests: draws from screen-space triangles and byte comparisons of frames.
#pragma once

#include <algorithm>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "raster/renderer.h"

namespace xs::raster::test {

// A vertex given in window pixels (x right, y down) with z in [0, 1] and w = 1, plus varying 0.
struct ScreenVertex {
  float x_px, y_px, z = 0.5f;
  Vec4 color = {1.0f, 1.0f, 1.0f, 1.0f};
};

// Clip-space position of a window position for a target of the given size, for the D3D9 pixel-centre rule
// (window x = (ndc_x * 0.5 + 0.5) * W + 0.5).
inline Vec4 ClipFromWindow(float x_px, float y_px, float z, uint32_t width, uint32_t height) {
  const float ndc_x = ((x_px - 0.5f) / static_cast<float>(width) - 0.5f) * 2.0f;
  const float ndc_y = (0.5f - (y_px - 0.5f) / static_cast<float>(height)) * 2.0f;
  return {ndc_x, ndc_y, z, 1.0f};
}

struct TriangleSoup {
  std::vector<ScreenVertex> vertices;  // three per triangle
};

inline DrawCall MakeDraw(const TriangleSoup& soup, uint32_t width, uint32_t height, const PixelShader* shader,
                         PipelineState state = {}) {
  DrawCall draw;
  draw.topology = Topology::kTriangleList;
  draw.vertex_count = static_cast<uint32_t>(soup.vertices.size());
  const std::vector<ScreenVertex>* vertices = &soup.vertices;
  draw.vertex_stage = [vertices, width, height](uint32_t i, VertexOutput& out) {
    const ScreenVertex& v = (*vertices)[i];
    out.position = ClipFromWindow(v.x_px, v.y_px, v.z, width, height);
    out.varyings[0] = v.color;
  };
  draw.varying_count = 1;
  draw.pixel_shader = shader;
  draw.state = state;
  return draw;
}

// A draw from clip-space positions, three per triangle (triangle list); varying 0 is opaque white. The vertex
// stage runs inside Renderer::Draw, so `positions` must outlive that call.
inline DrawCall MakeClipDraw(const std::vector<Vec4>& positions, const PixelShader* shader,
                             PipelineState state = {}) {
  DrawCall draw;
  draw.topology = Topology::kTriangleList;
  draw.vertex_count = static_cast<uint32_t>(positions.size());
  const std::vector<Vec4>* p = &positions;
  draw.vertex_stage = [p](uint32_t i, VertexOutput& out) {
    out.position = (*p)[i];
    out.varyings[0] = {1.0f, 1.0f, 1.0f, 1.0f};
  };
  draw.varying_count = 1;
  draw.pixel_shader = shader;
  draw.state = state;
  return draw;
}

// A shader that writes a per-pixel colour from a row-major table of the target's pixels (the pixel is found
// from PixelInputs::x_px / y_px, the exact pixel centre), one table per target it writes.
class PixelTableShader final : public PixelShader {
 public:
  PixelTableShader(uint32_t width_px, uint32_t height_px, std::vector<std::vector<Vec4>> tables)
      : width_(width_px), height_(height_px), tables_(std::move(tables)) {}
  void Shade(const PixelInputs& in, PixelOutputs& out) const override {
    for (int lane = 0; lane < kBlockLanes; ++lane) {
      // Helper lanes may lie outside the target: clamp them to a valid entry (their result is unused).
      const auto x =
          static_cast<uint32_t>(std::clamp(in.x_px[lane] - 0.5f, 0.0f, static_cast<float>(width_ - 1)));
      const auto y =
          static_cast<uint32_t>(std::clamp(in.y_px[lane] - 0.5f, 0.0f, static_cast<float>(height_ - 1)));
      for (std::size_t t = 0; t < tables_.size(); ++t) {
        const Vec4& c = tables_[t][y * width_ + x];
        for (int k = 0; k < 4; ++k) out.color[t][k][lane] = c[k];
      }
    }
  }
  int ColorOutputs() const override { return static_cast<int>(tables_.size()); }

 private:
  uint32_t width_, height_;
  std::vector<std::vector<Vec4>> tables_;
};

inline TargetSetup SingleTarget(uint32_t width, uint32_t height, formats::ColorFormat format,
                                formats::MsaaSamples msaa = formats::MsaaSamples::k1x,
                                std::optional<formats::DepthFormat> depth = {}) {
  TargetSetup setup;
  setup.width_px = width;
  setup.height_px = height;
  setup.msaa = msaa;
  setup.colors.push_back({format, 0});
  setup.depth = depth;
  return setup;
}

}  // namespace xs::raster::test
