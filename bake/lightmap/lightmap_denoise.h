// The light-map bake's edge-aware denoiser: an edge-avoiding à-trous wavelet filter (Dammertz, Sewtz, Hanika
// and Lensch, "Edge-Avoiding À-Trous Wavelet Transform for fast Global Illumination Filtering", HPG 2010; the
// denoisers of today's bakers, docs/evidence/bake_report.md §2) over each chart of a finished page, guided by
// the texels' position, normal and validity, applied to the 9 × RGB SH after normalisation and before
// dilation. Owns: the filter, its weights and its default strength. Does not own: the texels
// (lightmap_bake.h).
//
// Rule: `passes` rounds (default 3), round k with step s = 2^k texels; in each, every valid texel p becomes
// the normalised weighted mean (double, neighbours in row-major order of the 5 × 5 offsets) of the valid
// texels q = p + s·(i, j), i, j in −2..2, of the previous round, with weight
//   h(i)·h(j)                          the B3-spline taps h = 1/16, 1/4, 3/8, 1/4, 1/16
//   × [q in p's chart]                 the 4-connected island of covered texels p belongs to (charts are
//                                      separated by empty gutters, so the filter never crosses a chart)
//   × [n_p·n_q ≥ 0.9]·(n_p·n_q)^64     never across a normal discontinuity (crease, other face)
//   × exp(−(d/0.25)²)                  d = |n_p·(x_q − x_p)| in texels: never across a step in the surface
//   × exp(−(ΔY/(σ·Ȳ))²)                Y the luminance (Rec. 709) of coefficient 0, Ȳ = (|Y_p| + |Y_q|)/2,
//                                      σ = `range_sigma` (default 0.5): keeps hard shadow edges
// (p itself has weight 9/64 · 1 · 1 · 1), rounded to float once per round. Invalid, empty texels are neither
// read nor written. Every texel of a round depends only on the previous round: the result is independent of
// threads, and a pure function of the normalised page, so shards merged equal the unsharded bake.
#pragma once

#include <cstdint>

#include "bake/lightmap/lightmap_bake.h"

namespace xs::bake {

struct LightmapDenoiseSettings {
  uint32_t passes = 3;       // à-trous rounds (steps 1, 2, 4): a footprint of 29 × 29 texels at most
  double range_sigma = 0.5;  // relative luminance difference at which a neighbour's weight falls to 1/e
  double normal_min_cos = 0.9;
  double plane_sigma_texels = 0.25;
};

// Denoises the valid texels of `page` in place. texel_size_m = 1 / texels per metre.
void DenoiseLightmapPage(LightmapPageImage& page, double texel_size_m,
                         const LightmapDenoiseSettings& settings, uint32_t threads);

}  // namespace xs::bake
