// Limits of the raster module, each with the derivation that keeps its integer arithmetic exact
// (docs/architecture.md; the shape of llvmpipe's lp_limits.h). Owns: sizes, sub-pixel precision, guard band,
// block and bin sizes. Does not own: EDRAM limits (xenos_formats/edram.h).
#pragma once

#include <cstdint>

namespace xs::raster {

// Vertex positions snap to 1/16 px (PA_SU_VTX_CNTL.quant_mode default "1/16th", docs/evidence/xenos.md §5).
inline constexpr int kSubpixelBits = 4;
inline constexpr int32_t kSubpixelScale = 1 << kSubpixelBits;

// Render targets up to 8192 x 8192 px (the EDRAM surface limit).
inline constexpr uint32_t kMaxTargetSizePx = 8192;

// Guard band: after clipping, every vertex's window coordinate lies in [-kGuardBandPx, kGuardBandPx]. The
// Xenos guard-band registers (PA_CL_GB_*) exist but their use is unknown (docs/evidence/xenos.md §5); this is
// the model's own choice, wide enough that triangles are clipped only when far off screen.
//   coordinates in 1/16 px:  |x| <= 2^14 * 2^4 = 2^18
//   edge coefficients A = dy, B = dx:  |A|, |B| <= 2^19
//   an edge value at a sample: E = A*(x - x0) + B*(y - y0), |x - x0| <= 2^19  ->  |E| <= 2^39 < 2^63 (int64)
//   twice the signed area: same bound, 2^39.
inline constexpr int32_t kGuardBandPx = 16384;
// Clip against a slightly smaller band so that rounding of the clipped vertices stays inside the bound.
inline constexpr float kGuardBandClipPx = 16000.0f;

// The shading block: 4x4 pixels = 16 lanes, four 2x2 quads (docs/architecture.md: batches of lanes, SoA).
inline constexpr int kBlockSizePx = 4;
inline constexpr int kBlockLanes = kBlockSizePx * kBlockSizePx;

// Bin (scheduling) tiles: a multiple of the block, at most 256 px. Default 64 x 64 (llvmpipe's tile size).
// Unrelated to the EDRAM storage tile (80 x 16 samples).
inline constexpr int kDefaultBinTilePx = 64;
inline constexpr int kMaxBinTilePx = 256;

// Up to 16 vec4 varyings (Xenos interpolators) and 4 colour targets + depth.
inline constexpr int kMaxVaryings = 16;
inline constexpr int kMaxColorTargets = 4;
inline constexpr int kMaxSamples = 4;

// Refuse draws larger than this many indices in one call (keeps setup arrays bounded).
inline constexpr uint64_t kMaxIndicesPerDraw = uint64_t{1} << 28;

}  // namespace xs::raster
