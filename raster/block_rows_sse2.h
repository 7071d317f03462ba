// Gather and scatter of one 4x4 block of a 1x 32bpp surface whose four rows are each four consecutive
// dwords (SurfaceAddressing::BlockRowStarts): rows to the shader's lane order (shader.h LaneAt) and back.
// Owns: only that permutation (and a masked store through it), as SSE2 64-bit unpacks where available and as
// the scalar loop elsewhere (the same words either way). Does not own: which blocks qualify (edram_storage.h)
// or the merge (edram_merge.h).
#pragma once

#include <cstdint>

#include "raster/block_codec_sse2.h"
#include "raster/limits.h"
#include "raster/shader.h"

namespace xs::raster {

// lanes[LaneAt(x, row)] = data[row_start[row] + x]. `lanes` is 16-byte aligned.
inline void GatherBlockRows(const uint32_t* data, const uint32_t row_start[4], uint32_t lanes[kBlockLanes]) {
#if XS_HAVE_SSE2
  // Rows r0..r3 of 4 dwords -> lane order: lanes 0-3 = (r0.x0, r0.x1, r1.x0, r1.x1), 4-7 = the x2, x3 halves,
  // 8-15 the same for rows 2 and 3.
  __m128i row_v[4];
  for (int row = 0; row < 4; ++row)
    row_v[row] = _mm_loadu_si128(reinterpret_cast<const __m128i*>(data + row_start[row]));
  _mm_store_si128(reinterpret_cast<__m128i*>(lanes + 0), _mm_unpacklo_epi64(row_v[0], row_v[1]));
  _mm_store_si128(reinterpret_cast<__m128i*>(lanes + 4), _mm_unpackhi_epi64(row_v[0], row_v[1]));
  _mm_store_si128(reinterpret_cast<__m128i*>(lanes + 8), _mm_unpacklo_epi64(row_v[2], row_v[3]));
  _mm_store_si128(reinterpret_cast<__m128i*>(lanes + 12), _mm_unpackhi_epi64(row_v[2], row_v[3]));
#else
  for (int row = 0; row < 4; ++row)
    for (int x = 0; x < 4; ++x) lanes[LaneAt(x, row)] = data[row_start[row] + static_cast<uint32_t>(x)];
#endif
}

// data[row_start[row] + x] = lanes[LaneAt(x, row)]: the inverse of GatherBlockRows. `lanes` is 16-byte
// aligned.
inline void ScatterBlockRows(const uint32_t lanes[kBlockLanes], const uint32_t row_start[4], uint32_t* data) {
#if XS_HAVE_SSE2
  const __m128i g0 = _mm_load_si128(reinterpret_cast<const __m128i*>(lanes + 0));
  const __m128i g1 = _mm_load_si128(reinterpret_cast<const __m128i*>(lanes + 4));
  const __m128i g2 = _mm_load_si128(reinterpret_cast<const __m128i*>(lanes + 8));
  const __m128i g3 = _mm_load_si128(reinterpret_cast<const __m128i*>(lanes + 12));
  _mm_storeu_si128(reinterpret_cast<__m128i*>(data + row_start[0]), _mm_unpacklo_epi64(g0, g1));
  _mm_storeu_si128(reinterpret_cast<__m128i*>(data + row_start[1]), _mm_unpackhi_epi64(g0, g1));
  _mm_storeu_si128(reinterpret_cast<__m128i*>(data + row_start[2]), _mm_unpacklo_epi64(g2, g3));
  _mm_storeu_si128(reinterpret_cast<__m128i*>(data + row_start[3]), _mm_unpackhi_epi64(g2, g3));
#else
  for (int row = 0; row < 4; ++row)
    for (int x = 0; x < 4; ++x) data[row_start[row] + static_cast<uint32_t>(x)] = lanes[LaneAt(x, row)];
#endif
}

// data[row_start[row] + x] = lanes[LaneAt(x, row)] for the lanes whose bit is set in `mask`; the other
// dwords of the four rows keep their value (SSE2: each row is read and written back whole, so the block
// must lie in memory this thread owns). `lanes` is 16-byte aligned.
inline void StoreBlockRowsMasked(const uint32_t lanes[kBlockLanes], uint32_t mask,
                                 const uint32_t row_start[4], uint32_t* data) {
#if XS_HAVE_SSE2
  // The mask as 0 / ~0 lanes in lane order, then the same 64-bit unpacks as ScatterBlockRows.
  const __m128i bits = _mm_set_epi32(8, 4, 2, 1);
  const __m128i m = _mm_set1_epi32(static_cast<int>(mask));
  __m128i mv[4], g[4];
  for (int q = 0; q < 4; ++q) {
    const __m128i b = _mm_slli_epi32(bits, 4 * q);
    mv[q] = _mm_cmpeq_epi32(_mm_and_si128(m, b), b);
    g[q] = _mm_load_si128(reinterpret_cast<const __m128i*>(lanes + 4 * q));
  }
  const __m128i rows[4] = {_mm_unpacklo_epi64(g[0], g[1]), _mm_unpackhi_epi64(g[0], g[1]),
                           _mm_unpacklo_epi64(g[2], g[3]), _mm_unpackhi_epi64(g[2], g[3])};
  const __m128i row_masks[4] = {_mm_unpacklo_epi64(mv[0], mv[1]), _mm_unpackhi_epi64(mv[0], mv[1]),
                                _mm_unpacklo_epi64(mv[2], mv[3]), _mm_unpackhi_epi64(mv[2], mv[3])};
  for (int row = 0; row < 4; ++row) {
    __m128i* dst = reinterpret_cast<__m128i*>(data + row_start[row]);
    const int row_bits = _mm_movemask_ps(_mm_castsi128_ps(row_masks[row]));
    if (row_bits == 0) continue;
    if (row_bits == 0xF) {
      _mm_storeu_si128(dst, rows[row]);
      continue;
    }
    const __m128i old = _mm_loadu_si128(dst);
    _mm_storeu_si128(
        dst, _mm_or_si128(_mm_and_si128(row_masks[row], rows[row]), _mm_andnot_si128(row_masks[row], old)));
  }
#else
  for (int row = 0; row < 4; ++row)
    for (int x = 0; x < 4; ++x) {
      const int lane = LaneAt(x, row);
      if ((mask >> lane) & 1u) data[row_start[row] + static_cast<uint32_t>(x)] = lanes[lane];
    }
#endif
}

}  // namespace xs::raster
