// Auto-exposure as Halo 3 measures it, plus the control loop around the measurement (
// docs/evidence/halo3.md §1.6; [H3SRC] exposure_downsample.hlsl, hdr_retrieve.hlsl). Owns: the scene meter
// (weighted log-average and log of the weighted mean, mixed in stops), our centre-weighting mask, the target
// exposure with its clamp, the temporal adaptation law, the exposure multiply, and the hdr_retrieve
// pixel-count encoding that carries the meter from GPU to CPU. Does not own: the bloom downsample that
// supplies the intensities (bloom.h's ColorIntensity), the 32-tap footprint of the shader (we meter every
// pixel given), images.
//
// Meter (docs/evidence/halo3.md §1.6), over samples with intensity I_i >= 0 and weight w_i >= 0:
//   A = sum w_i log2(I_i + 1e-5) / sum w_i           (weighted log-average)
//   B = log2(1e-5 + sum w_i I_i / sum w_i)           (log of the weighted mean)
//   meter = s B + (1 - s) A                          (stops; s = ps_postprocess_scale.x)
// The default s = 0.5 is ours: the shader reads s from a constant set on the CPU (not recovered). s = 0 is
// the geometric mean of Reinhard et al. 2002. A constant image of intensity I meters log2(I + 1e-5).
// Per-sample logs are binary32 (log2f); the sums are accumulated in double in sample order (deterministic).
// Zero total weight meters log2(1e-5).
//
// Centre weighting (ours; Halo reads its mask from a weight texture that was not recovered): for a pixel
// centre at (u, v) in [0, 1]^2, with x = 2u - 1 and y = 2v - 1,
//   w = floor + (1 - floor) exp(-(x^2 + y^2) / (2 sigma^2)),  floor = 0.1, sigma = 0.5,
// so the centre counts 1, the middle of an edge 0.1 + 0.9 e^-2 = 0.22, a corner 0.1 + 0.9 e^-4 = 0.116.
//
// Control (ours, not from a source: the CPU side of Halo's auto-exposure was not found). Exposure is in
// stops, the frame buffer is multiplied by 2^exposure (g_exposure.r, docs/evidence/halo3.md §1.6):
//   target = clamp(brightness_target - meter, min, max)     (camera-FX tag fields in stops,
//   docs/evidence/halo3.md §1.6) e(t + dt) = target + (e(t) - target) exp(-dt / tau)      (exponential
//   approach, time constant tau seconds)
// Defaults: brightness_target = log2(0.18) (the 18 % "key" of Reinhard et al. 2002), [min, max] = [-16, 16]
// (wide enough not to bind), tau = 1 s. All are settable.
#pragma once

#include <cstdint>
#include <span>

#include <glm/glm.hpp>

#include "shaders_cpp/bloom.h"

namespace xs::shaders {

// The log epsilon of exposure_downsample.hlsl (docs/evidence/halo3.md §1.6).
inline constexpr float kExposureLogEpsilon = 1.0e-5f;

struct MeterSample {
  float intensity = 0.0f;
  float weight = 1.0f;
};

struct MeterResult {
  float log_average_stops = 0.0f;  // A
  float log_of_mean_stops = 0.0f;  // B
  float stops = 0.0f;              // s B + (1 - s) A
};

// A, B and their mix over `samples` (negative intensities count as 0; negative weights as 0).
MeterResult MeterStops(std::span<const MeterSample> samples, float log_mean_mix);

struct CentreWeighting {
  float floor = 0.1f;
  float sigma = 0.5f;  // in units of the half-width / half-height
};

// The mask value at normalised position (u, v) in [0, 1]^2 (formula above).
float CentreWeight(float u, float v, const CentreWeighting& mask = {});

struct ExposureMeterParams {
  float log_mean_mix = 0.5f;  // s
  IntensityOptions intensity{};
  CentreWeighting mask{};
  bool centre_weighted = true;  // false: every pixel weighs 1
};

// Meters a row-major linear RGB image of width x height pixels; pixel (x, y) sits at
// u = (x + 0.5) / width, v = (y + 0.5) / height. `rgb.size()` must equal width * height.
MeterResult MeterImageStops(std::span<const glm::vec3> rgb, int width, int height,
                            const ExposureMeterParams& params = {});

struct AutoExposureParams {
  float brightness_target_stops = -2.4739312f;  // log2(0.18)
  float min_stops = -16.0f;
  float max_stops = 16.0f;
  float time_constant_s = 1.0f;  // tau
};

// clamp(brightness_target - meter, min, max).
float TargetExposureStops(float meter_stops, const AutoExposureParams& params = {});

// One step of the adaptation law: target + (current - target) exp(-dt / tau). dt <= 0 keeps `current`;
// tau <= 0 jumps to `target`.
float AdaptExposureStops(float current_stops, float target_stops, float dt_s, float time_constant_s);

// The frame-buffer multiplier 2^stops.
float ExposureScale(float exposure_stops);

// hdr_retrieve (docs/evidence/halo3.md §1.6, §9 row 23): a value v in [-8, 16] stops is drawn as a 256x256
// quad whose pixel i (0..65535) survives iff i < N = (v + 8) / 24 * 65536; the occlusion counter returns the
// survivors, ceil(N) clamped to [0, 65536] (our reading of "clipping pixels whose index is >= N"), and the
// CPU decodes v = 24 count / 65536 - 8. The decode is >= v and less than one pixel (24/65536 stop) above it.
inline constexpr float kHdrRetrieveMinStops = -8.0f;
inline constexpr float kHdrRetrieveSpanStops = 24.0f;
inline constexpr uint32_t kHdrRetrievePixels = 256u * 256u;

// N = (clamp(v, -8, 16) + 8) / 24 * 65536 (binary32). NaN -> 0.
float HdrRetrievePixelThreshold(float stops);
// The number of surviving pixels.
uint32_t HdrRetrievePixelCount(float stops);
// v = 24 count / 65536 - 8.
float HdrRetrieveStopsFromPixelCount(uint32_t count);

}  // namespace xs::shaders
