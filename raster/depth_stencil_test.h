// The depth/stencil stage of one sample, shared by the fast and the reference paths: the D3D compare
// functions, the stencil operations and the read-test-update of a packed depth/stencil word in EDRAM. Owns:
// those rules. Does not own: the depth codes (xenos_formats/depth_stencil.h) or when the test runs (early
// in the fast path for draws that cannot discard or write depth, late otherwise; block_execute.h).
#pragma once

#include <cstdint>

#include "raster/band_context.h"
#include "raster/pass_commands.h"
#include "raster/setup.h"
#include "raster/state.h"
#include "xenos_formats/depth_stencil.h"

namespace xs::raster {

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

inline uint32_t ApplyStencilOp(StencilOp op, uint32_t stored, uint32_t ref) {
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

// Whether the draw has depth/stencil work at all on this target set.
inline bool HasDepthWork(const BandContext& band, const DrawRecord& draw) {
  return band.targets->depth &&
         (draw.state.depth_stencil.depth_test || draw.state.depth_stencil.stencil_test);
}

// Depth/stencil test of sample s of pixel (x, y) at depth z; updates the stored word and returns whether the
// sample passes.
inline bool DepthStencilSample(const BandContext& band, const DrawRecord& draw, const TriangleSetup& tri,
                               uint32_t x, uint32_t y, uint32_t s, float z) {
  const DepthStencilState& ds = draw.state.depth_stencil;
  if (!band.targets->depth || (!ds.depth_test && !ds.stencil_test)) return true;
  uint32_t& word =
      band.edram[band.depth_addressing.DwordAddress(x, y - static_cast<uint32_t>(band.band_y0), s)];
  const uint32_t stored = word;
  uint32_t depth_bits = formats::DepthBitsOf(stored);
  uint32_t stencil = formats::StencilOf(stored);
  const StencilFace& face = tri.front_facing ? ds.front : ds.back;
  bool stencil_pass = true;
  if (ds.stencil_test) {
    stencil_pass =
        Compare<uint32_t>(face.func, ds.stencil_ref & ds.stencil_read_mask, stencil & ds.stencil_read_mask);
  }
  bool depth_pass = true;
  const uint32_t new_depth =
      formats::EncodeDepth24(*band.targets->depth, z, band.options->unknowns.depth20e4_rounding);
  if (stencil_pass && ds.depth_test) depth_pass = Compare<uint32_t>(ds.depth_func, new_depth, depth_bits);
  if (ds.stencil_test) {
    const StencilOp op = !stencil_pass ? face.fail : (!depth_pass ? face.depth_fail : face.pass);
    const uint32_t updated = ApplyStencilOp(op, stencil, ds.stencil_ref);
    stencil = (stencil & ~uint32_t{ds.stencil_write_mask}) | (updated & ds.stencil_write_mask);
  }
  const bool pass = stencil_pass && depth_pass;
  if (pass && ds.depth_test && ds.depth_write) depth_bits = new_depth;
  word = formats::PackDepthStencil(depth_bits, stencil);
  return pass;
}

}  // namespace xs::raster
