// How far one HDR scheme's frame is from the fp32 reference frame: pure functions over two scene-referred
// radiance images (frame/frame.h FrameResult::radiance) rendered at the same exposure. Owns: the definitions
// below, the error heat map and its colour ramp. Does not own: rendering, the scheme's range (the caller
// passes it, from RoundTripRadiance of a huge value), files, the report layout (compare_run.h).
//
// Notation, per pixel: r = reference RGB, t = scheme RGB (scene radiance, alpha ignored), E =
// 2^exposure_stops, so E r is exposed radiance with display white = 1 (docs/evidence/halo3.md §1.6). Y(c) =
// 0.2126 R + 0.7152 G + 0.0722 B (Rec. 709 luminance of linear RGB), max(c) = the largest channel.
//   Relative error  e = max_c |t_c - r_c| / max(max(r), floor / E),   floor = 2^-12 (exposed).
//                   Normalised by the pixel's brightest reference channel, so a float format with m mantissa
//                   bits gives e <= 2^-(m+1) (round to nearest) wherever it is in range, and a black
//                   reference pixel divides by 2^-12 display white rather than by zero. e = 1 where a value
//                   is crushed to 0; e > 1 where a tiny one is rounded (or blended, pass by pass) upwards.
//   Clipped         some channel c has E r_c > S_c (S = the scheme's largest exposed value per channel). This
//                   includes every pixel where the scheme sits at its maximum while the reference is above it
//                   (E r_c > E t_c >= S_c implies E r_c > S_c). E r_c is rounded to binary32 before
//                   comparing.
//   Lit             E Y(r) > floor.
//   Error per stop  the pixels binned by k = floor(log2(E Y(r))), one bin per k in [min_stop, max_stop]
//                   (k = 0 is [1, 2) x display white); each bin has a pixel count and the mean and max e of
//                   its pixels. Pixels below 2^min_stop (incl. black) and at or above 2^(max_stop+1) are
//                   counted in below_range_px / above_range_px only.
//   Banding         per stop on smooth pixels: compare/banding.h (SchemeMetrics::banding).
//   Distinct RGB    (the older count, kept as distinct_rgb_dark / distinct_rgb_bright: on textured scenes
//                   texture and noise dominate it) two pixel sets chosen from the reference and S: dark = lit
//                   pixels with Y(r) in [P1, P10] of the lit pixels' Y(r) (the same set for every scheme);
//                   bright = lit, unclipped pixels with Y(r) in [P90, P99] of those pixels' Y(r) (depends on
//                   S, so its reference count differs between schemes that clip differently). P_q is the
//                   nearest-rank percentile (the ceil(q n / 100)-th smallest of n values). A set's "levels"
//                   is the number of distinct RGB triples (binary32 bit patterns, -0 counted as +0) among its
//                   pixels, for t (levels) and for r (reference_levels): a smooth gradient has about one
//                   level per pixel in fp32, and a scheme that quantises it has fewer.
//   Non-finite      a pixel with a NaN or infinite channel in t (or r) is counted in nonfinite_px and left
//                   out of every statistic above except the pixel total.
// mean_relative_error is over every finite pixel, clipped ones included (clipping is an error of the scheme);
// mean_relative_error_unclipped leaves the clipped pixels out. Means are accumulated in double in pixel order
// (deterministic).
//
// Heat map (ErrorHeatMap): e on a log2 scale, 2 stops per colour, linear between the stops:
//   e <= 2^-12 black, 2^-10 blue, 2^-8 cyan, 2^-6 green, 2^-4 yellow, 2^-2 red, >= 2^0 white;
//   clipped or non-finite pixels magenta (255, 0, 255). For scale: rounding to 8-bit unorm errs by at most
//   2^-9 of white (between blue and cyan at display white, brighter below it), 7e3 (7 mantissa bits) by at
//   most 2^-8 of the value (cyan), fp16 (10 bits) by 2^-11 (near black).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "compare/banding.h"
#include "core/image_io.h"

namespace xs::compare {

// The exposed floor under which a reference value counts as black (2^-12 of display white).
inline constexpr double kExposedFloor = 1.0 / 4096.0;

struct MetricParams {
  float exposure_stops = 0.0f;                // the exposure both frames were rendered with
  std::array<float, 3> scheme_max_exposed{};  // S: the largest exposed value the scheme holds, per channel
  int min_stop = -12;                         // error-per-stop bins, in stops relative to display white
  int max_stop = 6;
};

struct StopBin {
  int stop = 0;  // k: exposed luminance in [2^k, 2^(k+1))
  uint64_t pixels = 0;
  double mean_relative_error = 0.0;  // 0 when empty
  double max_relative_error = 0.0;
};

struct BandLevels {
  uint64_t pixels = 0;            // size of the set
  uint64_t levels = 0;            // distinct scheme RGB triples in it
  uint64_t reference_levels = 0;  // distinct reference RGB triples in it
  double low_luminance = 0.0;     // the band's percentile bounds, exposed luminance (0 when empty)
  double high_luminance = 0.0;
};

struct SchemeMetrics {
  uint64_t pixels = 0;
  uint64_t nonfinite_px = 0;
  double mean_relative_error = 0.0;
  double max_relative_error = 0.0;
  double mean_relative_error_unclipped = 0.0;  // over the finite pixels that are not clipped
  uint64_t clipped_px = 0;
  double clipped_fraction = 0.0;  // clipped_px / pixels
  uint64_t lit_px = 0;
  std::vector<StopBin> stops;  // min_stop .. max_stop
  uint64_t below_range_px = 0;
  uint64_t above_range_px = 0;
  BandLevels dark;                  // reported as distinct_rgb_dark
  BandLevels bright;                // reported as distinct_rgb_bright
  std::vector<BandingBin> banding;  // min_stop .. max_stop, smooth pixels only (banding.h)
};

// Rec. 709 luminance of linear RGB, in double.
double Luminance(float r, float g, float b);

// e for one pixel (see the header comment); `floor_scene` = kExposedFloor / E.
double PixelRelativeError(const std::array<float, 3>& reference, const std::array<float, 3>& test,
                          double floor_scene);

// Whether a pixel is clipped, from its exposed reference value (see the header comment).
bool PixelClipped(const std::array<float, 3>& reference_exposed,
                  const std::array<float, 3>& scheme_max_exposed);

// The nearest-rank percentile q in (0, 100] of `sorted` (ascending, non-empty).
double NearestRankPercentile(const std::vector<double>& sorted, double q);

// Every metric of `test` against `reference` (same size: a mismatch is a programmer error and aborts).
SchemeMetrics ComputeMetrics(const core::ImageRgba32f& reference, const core::ImageRgba32f& test,
                             const MetricParams& params);

// The heat-map colour of a relative error (see the header comment), RGB.
std::array<uint8_t, 3> HeatMapColor(double relative_error);

// The heat map of `test` against `reference`, opaque RGBA8, same size.
core::ImageRgba8 ErrorHeatMap(const core::ImageRgba32f& reference, const core::ImageRgba32f& test,
                              const MetricParams& params);

}  // namespace xs::compare
