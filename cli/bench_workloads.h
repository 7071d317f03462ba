// The benchmark workloads shared with the llvmpipe comparison (docs/benchmarks.md) expressed as raster draws,
// so that `xenoscope bench` times the same work as the llvmpipe harness. Owns: the geometry, the flat
// and varying pixel shaders of those cases and the case list. Does not own: timing or printing
// (bench_command.cpp) or the heavy shader (shaders_cpp/pixel/bench_heavy_shader.h).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "raster/renderer.h"

namespace xs::cli {

struct BenchCase {
  std::string name;   // e.g. "fill_rgba8", "fill_7e3_blend"
  std::string scene;  // tiny | fill | layers | tris | tris_varying | heavy
  formats::ColorFormat format;
  bool blend;
  double work_per_frame;  // pixels, triangles or 1 (per frame)
  std::string unit;       // Mpix/s, Mtris/s, us/frame
};

std::vector<BenchCase> AllBenchCases();

// Everything one case needs to draw frames; frame index f varies the colour as the harness does.
class BenchScene {
 public:
  explicit BenchScene(const BenchCase& bench_case);
  ~BenchScene();
  // Records the draws of frame f into `renderer` (between BeginPass and EndPass).
  void DrawFrame(raster::Renderer& renderer, unsigned f);
  raster::TargetSetup Targets() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace xs::cli
