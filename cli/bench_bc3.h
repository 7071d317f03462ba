// The `bc3_encode` case of `xenoscope bench`: the project's DXT5 encoder (bake/dxt/bc3_encoder.h) beside
// libsquish's cluster fit and stb_dxt's high-quality mode on the same images, in the same run. Owns: the
// inputs (a built-in light-map-like image, or files given with --bc3-image), the timing loop and the line
// format. Not a WORKLOADS.md case (llvmpipe has no encoder). Does not own: the encoders.
#pragma once

#include <string>
#include <vector>

namespace xs::cli {

struct Bc3BenchOptions {
  double seconds = 1.0;  // minimum seconds per repetition (at least one image)
  int reps = 3;          // repetitions; the median is printed
  int threads = 2;       // threads of the project's encoder (the references are single-threaded)
  std::vector<std::string> image_paths;  // none: the built-in 512x512 light-map-like image
};

// Prints, per image and encoder, `case=bc3_encode encoder=E image=NAME value=V unit=Mpix/s threads=T
// psnr_rgb=P psnr_alpha=Q` with PSNR in dB after decoding with the Xenos palette rule, and the project's
// encoder also at 1 thread (so the per-thread comparison is fair). Returns 0, or 2 after one error line.
int RunBc3BenchCase(const Bc3BenchOptions& options);

}  // namespace xs::cli
