// The fast path's perspective-correct interpolation of one 4x4 block at the pixel centres, for triangles
// whose edge values fit int32 there (DrawTriangleFast's `narrow`) and draws without centroid sampling: the
// barycentrics from the int32 edge values, one reciprocal 1/w per lane (one per block for affine triangles)
// and (v/w plane) * w per varying component, nothing but zeros for quads without a covered pixel, four lanes
// (one quad) at a time as SSE2 where available and as the scalar loop elsewhere. Owns: only that arithmetic,
// which is the reference path's operation for operation (same operands, same order, correctly rounded
// binary32: tests compare the paths byte for byte). Does not own: coverage, the int64 path for wide triangles
// or centroids (block_execute.cpp).
#pragma once

#include <cstdint>

#include "raster/block_codec_sse2.h"
#include "raster/limits.h"
#include "raster/setup.h"
#include "raster/shader.h"

namespace xs::raster {

// e1/e2: the edge values E_1, E_2 at the block's pixel centres, base + offset[lane] (no int32 overflow).
// Writes in.z when `write_z`, and every component of varyings 0..varying_count-1 for all 16 lanes: the
// interpolated values in each quad with a lane in `live_mask`, and 0 in the quads without one (no shader
// output of theirs is stored, and a live lane's result depends only on its own quad: shader.h).
inline void InterpolateBlockNarrow(const TriangleSetup& tri, const float* planes, int varying_count,
                                   int32_t base1, const int32_t* offset1, int32_t base2,
                                   const int32_t* offset2, bool write_z, uint32_t live_mask,
                                   PixelInputs& in) {
  // Affine triangles (the same w at the three vertices: both 1/w plane differences zero, 1/w non-zero):
  // each lane's 1/w sum is inv_w[0] + (+-0) + (+-0) = inv_w[0] exactly (b1, b2 are finite), so its
  // reciprocal is the same correctly rounded quotient in every lane and is computed once.
  const bool affine = tri.inv_w[1] == 0.0f && tri.inv_w[2] == 0.0f && tri.inv_w[0] != 0.0f;
#if XS_HAVE_SSE2
  const __m128 w_affine = _mm_div_ps(_mm_set1_ps(1.0f), _mm_set1_ps(tri.inv_w[0]));
  const __m128 inv_area2 = _mm_set1_ps(tri.inv_area2);
  const __m128i e1_base = _mm_set1_epi32(base1), e2_base = _mm_set1_epi32(base2);
  for (int g = 0; g < kBlockLanes / 4; ++g) {
    if (((live_mask >> (4 * g)) & 0xFu) == 0u) {
      const __m128 zero = _mm_setzero_ps();
      if (write_z) _mm_storeu_ps(in.z + 4 * g, zero);
      for (int v = 0; v < varying_count; ++v)
        for (int c = 0; c < 4; ++c) _mm_store_ps(in.varyings[v][c] + 4 * g, zero);
      continue;
    }
    const __m128i e1 =
        _mm_add_epi32(e1_base, _mm_loadu_si128(reinterpret_cast<const __m128i*>(offset1 + 4 * g)));
    const __m128i e2 =
        _mm_add_epi32(e2_base, _mm_loadu_si128(reinterpret_cast<const __m128i*>(offset2 + 4 * g)));
    const __m128 b1 = _mm_mul_ps(_mm_cvtepi32_ps(e1), inv_area2);
    const __m128 b2 = _mm_mul_ps(_mm_cvtepi32_ps(e2), inv_area2);
    if (write_z) {
      const __m128 z = _mm_add_ps(_mm_add_ps(_mm_set1_ps(tri.z[0]), _mm_mul_ps(b1, _mm_set1_ps(tri.z[1]))),
                                  _mm_mul_ps(b2, _mm_set1_ps(tri.z[2])));
      _mm_storeu_ps(in.z + 4 * g, z);
    }
    if (varying_count == 0) continue;
    const __m128 w = affine ? w_affine
                            : _mm_div_ps(_mm_set1_ps(1.0f),
                                         _mm_add_ps(_mm_add_ps(_mm_set1_ps(tri.inv_w[0]),
                                                               _mm_mul_ps(b1, _mm_set1_ps(tri.inv_w[1]))),
                                                    _mm_mul_ps(b2, _mm_set1_ps(tri.inv_w[2]))));
    for (int v = 0; v < varying_count; ++v) {
      for (int c = 0; c < 4; ++c) {
        const float* p = planes + v * 12 + c * 3;
        const __m128 value = _mm_add_ps(_mm_add_ps(_mm_set1_ps(p[0]), _mm_mul_ps(b1, _mm_set1_ps(p[1]))),
                                        _mm_mul_ps(b2, _mm_set1_ps(p[2])));
        _mm_store_ps(in.varyings[v][c] + 4 * g, _mm_mul_ps(value, w));
      }
    }
  }
#else
  for (int lane = 0; lane < kBlockLanes; ++lane) {
    if (((live_mask >> (lane & ~3)) & 0xFu) == 0u) {
      if (write_z) in.z[lane] = 0.0f;
      for (int v = 0; v < varying_count; ++v)
        for (int c = 0; c < 4; ++c) in.varyings[v][c][lane] = 0.0f;
      continue;
    }
    const float b1 = static_cast<float>(base1 + offset1[lane]) * tri.inv_area2;
    const float b2 = static_cast<float>(base2 + offset2[lane]) * tri.inv_area2;
    if (write_z) in.z[lane] = tri.z[0] + b1 * tri.z[1] + b2 * tri.z[2];
    if (varying_count == 0) continue;
    const float w =
        affine ? 1.0f / tri.inv_w[0] : 1.0f / (tri.inv_w[0] + b1 * tri.inv_w[1] + b2 * tri.inv_w[2]);
    for (int v = 0; v < varying_count; ++v)
      for (int c = 0; c < 4; ++c) {
        const float* p = planes + v * 12 + c * 3;
        in.varyings[v][c][lane] = (p[0] + b1 * p[1] + b2 * p[2]) * w;
      }
  }
#endif
}

}  // namespace xs::raster
