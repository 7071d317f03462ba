// The `bake_lightmap_hangar` case of `xenoscope bench`: the built-in hangar's SH light-map bake at the
// default quality (bake/lightmap/lightmap_options.h: low, 64 samples, 3 bounces, 4 texels per metre, the
// denoiser and seam blending on), planned, traced and finished in memory (no files). Owns: the timing and
// the line format. One repetition per --reps (a bake is seconds long: no calibration); the median is printed.
#pragma once

namespace xs::cli {

struct BakeBenchOptions {
  int reps = 3;
  int threads = 2;  // the bake's worker threads (0: TBB's default); never changes the result
};

// Prints `case=bake_lightmap_hangar value=MRAYS unit=Mrays/s seconds=S cpu_seconds=C rays=N texels=T
// threads=T reps=R` (wall seconds of the median repetition; CPU seconds of this process over it). Returns
// 0, or 1 after one error line.
int RunBakeBenchCase(const BakeBenchOptions& options);

}  // namespace xs::cli
