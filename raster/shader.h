// The shader contract between raster and the shaders of shaders_cpp/. Owns: what a vertex stage returns and
// what a pixel shader receives and writes. Does not own any shading.
//
// Pixel shaders run on a block of 4x4 pixels = 16 lanes in structure-of-arrays form. Lanes are grouped in
// 2x2 quads so that derivatives exist: quad q (0..3) holds lanes 4q..4q+3 in the order top-left, top-right,
// bottom-left, bottom-right, and the quads themselves are ordered top-left, top-right, bottom-left,
// bottom-right in the block. ddx of lane i = value[i | 1] - value[i & ~1]; ddy = value[i | 2] - value[i &
// ~2]. Every lane of a quad with a live pixel has valid inputs (its uncovered "helper" lanes too); the lanes
// of quads without one may read 0 for every varying and z (the fast path skips them). Only lanes in
// `live_mask` are written. A shader must compute each lane from that lane's inputs (and its quad's, for
// derivatives) only, so that the result does not depend on which other lanes share the block: the reference
// path shades one quad at a time.
#pragma once

#include <array>
#include <cstdint>
#include <functional>

#include "raster/limits.h"

namespace xs::raster {

using Vec4 = std::array<float, 4>;

struct VertexOutput {
  Vec4 position{};  // clip space: D3D conventions, visible where -w <= x, y <= w and 0 <= z <= w
  std::array<Vec4, kMaxVaryings> varyings{};
};

// Called once per referenced vertex index (in increasing index order, possibly from several threads).
using VertexStage = std::function<void(uint32_t vertex_index, VertexOutput& out)>;

// Lane order helpers.
constexpr int LaneX(int lane) { return ((lane >> 2) & 1) * 2 + (lane & 1); }  // 0..3 within the block
constexpr int LaneY(int lane) { return ((lane >> 3) & 1) * 2 + ((lane >> 1) & 1); }
constexpr int LaneAt(int x, int y) { return ((y >> 1) << 3) | ((x >> 1) << 2) | ((y & 1) << 1) | (x & 1); }
static_assert(LaneAt(LaneX(13), LaneY(13)) == 13 && LaneAt(3, 3) == 15 && LaneAt(1, 0) == 1 &&
              LaneAt(2, 0) == 4);

struct PixelInputs {
  int varying_count = 0;
  // varyings[v][component][lane], perspective-correct at the pixel centre (or centroid where requested).
  alignas(64) float varyings[kMaxVaryings][4][kBlockLanes];
  float x_px[kBlockLanes];  // window position of the pixel centre, in the render target's pixel units
  float y_px[kBlockLanes];
  float z[kBlockLanes];    // interpolated depth at the pixel centre (viewport-mapped, before encode)
  uint32_t live_mask = 0;  // lanes with at least one covered sample
  bool front_facing = true;
};

struct PixelOutputs {
  alignas(64) float color[kMaxColorTargets][4][kBlockLanes];
  float depth[kBlockLanes];   // read only if the shader writes depth
  uint32_t discard_mask = 0;  // lanes the shader killed (texkill / clip / alpha kill)
};

class PixelShader {
 public:
  virtual ~PixelShader() = default;
  virtual void Shade(const PixelInputs& in, PixelOutputs& out) const = 0;
  virtual bool WritesDepth() const { return false; }
  virtual bool MayDiscard() const { return false; }
  // Whether Shade reads PixelInputs::z (the fast path skips interpolating it otherwise).
  virtual bool ReadsDepth() const { return false; }
  // Number of colour targets the shader writes (the rest of a bound target set is left untouched).
  virtual int ColorOutputs() const { return 1; }
  // The colour written to `target` when it is the same for every lane of every block (a flat shader), else
  // nullptr. The fast path then encodes it once per draw; the result is the same as encoding every lane.
  virtual const Vec4* UniformColor(int /*target*/) const { return nullptr; }
};

// A shader that writes one constant colour to every target it outputs.
class ConstantColorShader final : public PixelShader {
 public:
  explicit ConstantColorShader(Vec4 color, int outputs = 1) : color_(color), outputs_(outputs) {}
  void Shade(const PixelInputs&, PixelOutputs& out) const override {
    for (int t = 0; t < outputs_; ++t)
      for (int c = 0; c < 4; ++c)
        for (int lane = 0; lane < kBlockLanes; ++lane) out.color[t][c][lane] = color_[c];
  }
  int ColorOutputs() const override { return outputs_; }
  const Vec4* UniformColor(int) const override { return &color_; }
  const Vec4& Color() const { return color_; }

 private:
  Vec4 color_;
  int outputs_;
};

// Writes varying 0 (RGBA) to target 0: vertex colours.
class VaryingColorShader final : public PixelShader {
 public:
  void Shade(const PixelInputs& in, PixelOutputs& out) const override {
    for (int c = 0; c < 4; ++c)
      for (int lane = 0; lane < kBlockLanes; ++lane) out.color[0][c][lane] = in.varyings[0][c][lane];
  }
};

}  // namespace xs::raster
