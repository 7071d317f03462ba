// Banding: how many distinct levels a scheme leaves in each exposure stop, counted only where the fp32
// reference is a smooth gradient, so that texture and noise (which give every pixel its own value at any
// precision) do not dominate the count. Owns: the smoothness criterion and the per-stop count. Does not own:
// the other metrics (metrics.h), the report (compare_run.h).
//
// Smooth pixel (a property of the reference only, so the same pixel set for every scheme): not on the image
// border; the pixel and its four neighbours are finite in the reference and the test, with exposed
// luminance E Y(r) > kExposedFloor (metrics.h); and every neighbour's reference luminance differs from the
// pixel's by at most kSmoothRelativeGradient = 2 % of the pixel's: |Y(n) - Y(p)| <= 0.02 Y(p). (A sky or a
// light falloff changes by well under 1 % per pixel; textures, edges and noise by more.)
// Per stop k in [min_stop, max_stop] (the error-per-stop bins: E Y(r) in [2^k, 2^(k+1))): smooth_px, and the
// number of distinct RGB triples (binary32 bit patterns, -0 counted as +0) among those pixels in the test
// (levels) and in the reference (reference_levels). On a smooth gradient fp32 has about one level per pixel;
// a scheme that quantises it has fewer, and levels / reference_levels is the fraction of the gradation kept.
#pragma once

#include <cstdint>
#include <vector>

#include "core/image_io.h"

namespace xs::compare {

inline constexpr double kSmoothRelativeGradient = 0.02;

struct BandingBin {
  int stop = 0;
  uint64_t smooth_px = 0;
  uint64_t levels = 0;
  uint64_t reference_levels = 0;
};

// Whether pixel (x, y) is smooth (see the header comment); `exposure_scale` = 2^exposure_stops.
bool LocallySmooth(const core::ImageRgba32f& reference, const core::ImageRgba32f& test, int x, int y,
                   double exposure_scale);

// One bin per stop min_stop ... max_stop (same-size images; the caller checks).
std::vector<BandingBin> SmoothLevelsPerStop(const core::ImageRgba32f& reference,
                                            const core::ImageRgba32f& test, float exposure_stops,
                                            int min_stop, int max_stop);

}  // namespace xs::compare
