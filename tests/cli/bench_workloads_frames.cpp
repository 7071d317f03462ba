// The benchmark workloads of `xenoscope bench` (cli/bench_workloads.h) give the same EDRAM bytes on the fast
// path as on the reference path (every fast path off, one thread), at 0, 1 and 3 threads and on every Highway
// target compiled in: the fast paths the bench times (flat fills and blends, small triangles, varyings, the
// heavy shader on lanes) change no byte. Frames accumulate in EDRAM as in the bench (no clear), so blended
// cases blend onto the previous frame. (Not named *_test.cpp: it is its own binary, see CMakeLists.txt.)
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "cli/bench_workloads.h"
#include "hwy/targets.h"
#include "raster/renderer.h"

namespace xs::cli {
namespace {

std::vector<uint32_t> RenderFrames(const BenchCase& bench_case, bool reference, int threads,
                                   unsigned frames) {
  raster::RendererOptions options;
  options.reference = reference;
  options.threads = threads;
  options.snap.pixel_center = raster::PixelCenter::kOpenGL;  // as bench_command.cpp
  raster::Renderer renderer(options);
  BenchScene scene(bench_case);
  raster::PassOutput output;
  for (unsigned f = 0; f < frames; ++f) {
    EXPECT_TRUE(renderer.BeginPass(scene.Targets()).has_value());
    scene.DrawFrame(renderer, f * 37u + 3u);
    output = renderer.EndPass(/*copy_out=*/true);
  }
  return output.colors.at(0).words;
}

size_t Differing(const std::vector<uint32_t>& a, const std::vector<uint32_t>& b) {
  if (a.size() != b.size()) return a.size() + b.size();
  size_t n = 0;
  for (size_t i = 0; i < a.size(); ++i) n += a[i] != b[i];
  return n;
}

TEST(BenchWorkloadFrames, FastPathEqualsReferenceAcrossThreadsAndTargets) {
  const std::vector<std::string> names = {
      "fill_rgba8",  "fill_rgba8_blend",  "fill_rgba8_layers", "tris10_rgba8", "tris10_varying_rgba8",
      "heavy_rgba8", "heavy_rgba8_blend", "fill_7e3_blend",    "tris10_7e3",   "heavy_rgba16f"};
  const std::vector<int64_t> targets = hwy::SupportedAndGeneratedTargets();
  ASSERT_GE(targets.size(), 2u);
  size_t found = 0;
  for (const BenchCase& c : AllBenchCases()) {
    bool wanted = false;
    for (const std::string& n : names) wanted |= n == c.name;
    if (!wanted) continue;
    ++found;
    const std::vector<uint32_t> reference = RenderFrames(c, /*reference=*/true, 0, 2);
    // The frame was drawn (EDRAM starts at zero; only dark fp16 pixels of heavy_rgba16f hold zero words).
    size_t zero = 0;
    for (uint32_t w : reference) zero += w == 0u;
    EXPECT_LT(zero, reference.size() / 8) << c.name;
    for (const int threads : {0, 1, 3}) {
      EXPECT_EQ(Differing(RenderFrames(c, false, threads, 2), reference), 0u)
          << c.name << " threads " << threads;
    }
    for (const int64_t target : targets) {
      hwy::SetSupportedTargetsForTest(target);
      EXPECT_EQ(Differing(RenderFrames(c, false, 2, 2), reference), 0u)
          << c.name << " on " << hwy::TargetName(target);
    }
    hwy::SetSupportedTargetsForTest(0);
  }
  EXPECT_EQ(found, names.size());
}

}  // namespace
}  // namespace xs::cli
