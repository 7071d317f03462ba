// The whole-frame cases of `xenoscope bench`: frame_hangar_<scheme>, one Halo 3 frame (frame/frame.h
// RenderFrame, auto exposure included) of the built-in hangar at 1152x640 under each HDR scheme of
// AllHdrSchemes. Not one of the shared llvmpipe cases (no llvmpipe counterpart). Owns: the case names, the
// one PrepareScene they share (not timed) and their timing loop. Does not own: the raster cases
// (bench_workloads.h) or option parsing (bench_command.cpp).
#pragma once

#include <string>
#include <vector>

namespace xs::cli {

// "frame_hangar_fp32", "frame_hangar_16f", ... in AllHdrSchemes order.
std::vector<std::string> FrameBenchCaseNames();

struct FrameBenchOptions {
  double seconds = 1.0;  // minimum seconds per repetition (at least one frame)
  int reps = 3;          // repetitions; the median is printed
  int threads = 2;       // FrameOptions::threads (0 = synchronous)
  unsigned frames = 0;   // > 0: exactly this many frames, no warm-up, time printed
};

// Runs the named cases (names from FrameBenchCaseNames, in that order; none: nothing, no PrepareScene).
// Prints `prepare=hangar seconds=S` once, then one `case=... value=... unit=ms/frame ...` line per case.
// Returns 0, or 2 after one error line on stderr.
int RunFrameBenchCases(const std::vector<std::string>& names, const FrameBenchOptions& options);

}  // namespace xs::cli
