// Fixed-function pipeline state of one draw: culling, vertex snapping, depth/stencil, alpha test, blending
// and per-target write masks, in Direct3D 9 terms as the Xenos registers express them. Owns: the enums and
// plain structs. Does not own: their evaluation (setup.h, output_merger.h).
#pragma once

#include <array>
#include <cstdint>
#include <memory>

#include "raster/limits.h"
#include "raster/tile_mask.h"

namespace xs::raster {

// Which windings to cull, as seen on screen (D3DCULL_NONE / D3DCULL_CW / D3DCULL_CCW). glTF's front faces are
// counter-clockwise, so single-sided glTF materials use kCw.
enum class CullMode : uint8_t { kNone, kCw, kCcw };

// PA_SU_VTX_CNTL.pix_center: 0 = D3D9 integer pixel centres (default; Xenia adds +0.5 to window coordinates),
// 1 = OpenGL half-integer centres (docs/evidence/xenos.md §5, xenos.h PixelCenter).
enum class PixelCenter : uint8_t { kD3D9 = 0, kOpenGL = 1 };

// PA_SU_VTX_CNTL.quant_mode: snapping grid (xenos.h VertexQuantization); games normally use 1/16.
enum class VertexQuantization : uint8_t { k1_16 = 0, k1_8 = 1, k1_4 = 2, k1_2 = 3, k1 = 4 };

// PA_SU_VTX_CNTL.round_mode (xenos.h VertexRounding): round-to-even is "Direct3D. Common in Xbox 360 games".
enum class VertexRounding : uint8_t { kTruncate = 0, kRound = 1, kRoundToEven = 2, kRoundToOdd = 3 };

enum class CompareFunc : uint8_t {
  kNever,
  kLess,
  kEqual,
  kLessEqual,
  kGreater,
  kNotEqual,
  kGreaterEqual,
  kAlways
};

enum class StencilOp : uint8_t { kKeep, kZero, kReplace, kIncrSat, kDecrSat, kInvert, kIncr, kDecr };

struct StencilFace {
  CompareFunc func = CompareFunc::kAlways;
  StencilOp fail = StencilOp::kKeep;
  StencilOp depth_fail = StencilOp::kKeep;
  StencilOp pass = StencilOp::kKeep;
};

struct DepthStencilState {
  bool depth_test = false;
  bool depth_write = false;
  CompareFunc depth_func = CompareFunc::kLessEqual;
  bool stencil_test = false;
  StencilFace front;
  StencilFace back;  // used for back faces (two-sided stencil); same as front when not two-sided
  uint8_t stencil_ref = 0;
  uint8_t stencil_read_mask = 0xFF;
  uint8_t stencil_write_mask = 0xFF;
};

// D3DBLEND (the Xenos RB_BLENDCONTROL factors).
enum class BlendFactor : uint8_t {
  kZero,
  kOne,
  kSrcColor,
  kInvSrcColor,
  kSrcAlpha,
  kInvSrcAlpha,
  kDestColor,
  kInvDestColor,
  kDestAlpha,
  kInvDestAlpha,
  kConstantColor,
  kInvConstantColor,
  kConstantAlpha,
  kInvConstantAlpha,
  kSrcAlphaSaturate,
};

// D3DBLENDOP.
enum class BlendOp : uint8_t { kAdd, kSubtract, kReverseSubtract, kMin, kMax };

struct BlendState {
  bool enable = false;
  BlendFactor src_color = BlendFactor::kOne;
  BlendFactor dst_color = BlendFactor::kZero;
  BlendOp color_op = BlendOp::kAdd;
  BlendFactor src_alpha = BlendFactor::kOne;
  BlendFactor dst_alpha = BlendFactor::kZero;
  BlendOp alpha_op = BlendOp::kAdd;
  uint8_t write_mask = 0xF;  // bit 0 = R ... bit 3 = A
};

// Standard alpha blending: src*alpha + dst*(1 - alpha).
constexpr BlendState AlphaBlend() {
  return {true,
          BlendFactor::kSrcAlpha,
          BlendFactor::kInvSrcAlpha,
          BlendOp::kAdd,
          BlendFactor::kSrcAlpha,
          BlendFactor::kInvSrcAlpha,
          BlendOp::kAdd,
          0xF};
}
// Additive: src + dst.
constexpr BlendState AdditiveBlend() {
  return {true,
          BlendFactor::kOne,
          BlendFactor::kOne,
          BlendOp::kAdd,
          BlendFactor::kOne,
          BlendFactor::kOne,
          BlendOp::kAdd,
          0xF};
}

struct AlphaTest {
  bool enable = false;
  CompareFunc func = CompareFunc::kAlways;
  float ref = 0.0f;
};

struct Viewport {
  float x = 0.0f, y = 0.0f, width = 0.0f, height = 0.0f;  // px; (0, 0, 0, 0) = the whole target
  float min_z = 0.0f, max_z = 1.0f;
};

struct Scissor {
  bool enable = false;
  int32_t x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // [x0, x1) x [y0, y1) px
};

struct PipelineState {
  CullMode cull = CullMode::kNone;
  // Which winding is the front face, for the pixel shader's front_facing and two-sided stencil. Direct3D 9's
  // default is clockwise; glTF's is counter-clockwise.
  bool front_counter_clockwise = false;
  Viewport viewport;
  Scissor scissor;
  DepthStencilState depth_stencil;
  AlphaTest alpha_test;  // applies to RT0's alpha only (docs/evidence/xenos.md §4.2: "alpha test applies only
                         // to RT 0")
  std::array<BlendState, kMaxColorTargets> blend{};
  std::array<float, 4> blend_constant = {0.0f, 0.0f, 0.0f, 0.0f};
  uint32_t centroid_mask = 0;  // bit v: varying v is interpolated at the centroid (SQ_INTERPOLATOR_CNTL)
  // Host-side: null = none; else only the on tiles are drawn (tile_mask.h). Its size must match the target.
  std::shared_ptr<const TileMask> tile_mask;
};

}  // namespace xs::raster
