// Highway's run-time dispatch (HWY_DYNAMIC_DISPATCH) picks its target on the first call of the process, from
// whichever thread makes it. The frame's passes make that first call from inside their parallel loops, so
// here several threads make it at the same instant (a latch releases them together), and each checks its
// blocks byte for byte against the scalar reference. Under the tsan preset this is the check that the
// first-call target choice is not a data race (ctest runs each test in a fresh process, so the call below
// really is the process's first). std::thread rather than TBB: TSan sees every access of these threads.
#include <gtest/gtest.h>

#include <cstring>
#include <latch>
#include <thread>
#include <vector>

#include "shaders_cpp/pixel/hdr_split_lanes.h"
#include "tests/test_hash.h"
#include "xenos_formats/hdr_scheme.h"

namespace xs::frame {
namespace {

raster::PixelOutputs RandomBlock(uint32_t seed) {
  raster::PixelOutputs block{};
  for (int c = 0; c < 4; ++c)
    for (int lane = 0; lane < raster::kBlockLanes; ++lane)
      block.color[0][c][lane] = static_cast<float>(test::TestHash(seed++) >> 8) * 0x1p-20f;  // [0, 16)
  return block;
}

TEST(LaneDispatch, FirstCallFromSeveralThreadsAtOnceMatchesTheScalarSplit) {
  constexpr int kThreads = 4;
  constexpr uint32_t kBlocks = 64;
  const formats::HdrScheme scheme =
      formats::AllHdrSchemes().front();  // any scheme: the dispatch is the point
  std::latch start(kThreads);
  std::vector<int> differing(kThreads, 0);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&, t] {
      start.arrive_and_wait();
      for (uint32_t b = 0; b < kBlocks; ++b) {
        raster::PixelOutputs want = RandomBlock((static_cast<uint32_t>(t) * kBlocks + b) * 64u);
        raster::PixelOutputs got = want;
        shaders::SplitRadianceBlockLanes(scheme, got);  // the first of these is the process's first dispatch
        shaders::SplitRadianceBlockScalar(scheme, want);
        for (int target = 0; target < scheme.TargetCount(); ++target)
          differing[t] += std::memcmp(want.color[target], got.color[target], sizeof(want.color[target])) != 0;
      }
    });
  }
  for (std::thread& thread : threads) thread.join();
  for (int t = 0; t < kThreads; ++t) EXPECT_EQ(differing[t], 0) << "thread " << t;
}

}  // namespace
}  // namespace xs::frame
