// The golden scenes' independent checks, one test per case: the analytic oracle of
// golden_oracle_test_util.h (which samples each shape covers, what colour they must hold), plus
// byte-identity of the threaded and reference paths. The checksums against tests/golden/manifest.json are in
// golden_test.cpp.
#include <gtest/gtest.h>

#include <cstddef>
#include <utility>

#include "raster/renderer.h"
#include "tests/scenes/golden_cases_test_util.h"

namespace xs::scenes {
namespace {

using golden_test::AllCases;
using golden_test::GoldenCase;
using golden_test::GoldenScene;
using golden_test::Render;

// ---------------------------------------------------------------------------------------------------------
// Independent checks, one test per case.

class GoldenProperties : public testing::TestWithParam<int> {};

TEST_P(GoldenProperties, Hold) {
  ASSERT_EQ(raster::RendererOptions{}.snap.pixel_center, raster::PixelCenter::kD3D9);  // WorldX's premise
  const GoldenCase c = AllCases()[static_cast<std::size_t>(GetParam())];
  GoldenScene g;
  c.build(g);
  const raster::PassOutput frame = Render(c, g);
  ASSERT_EQ(frame.colors.size(), 1u);
  c.check(c, g, frame.colors[0]);
  // The fast path's bytes do not depend on threads, and equal the reference path's.
  for (const auto& [threads, reference] : {std::pair{2, false}, std::pair{0, true}}) {
    raster::RendererOptions options;
    options.threads = threads;
    options.reference = reference;
    GoldenScene again;
    c.build(again);
    const raster::PassOutput other = Render(c, again, options);
    ASSERT_EQ(other.colors.size(), 1u);
    EXPECT_EQ(other.colors[0].words, frame.colors[0].words)
        << "threads " << threads << " reference " << reference;
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, GoldenProperties, testing::Range(0, static_cast<int>(AllCases().size())),
                         [](const testing::TestParamInfo<int>& param_info) {
                           return AllCases()[static_cast<std::size_t>(param_info.param)].name;
                         });

}  // namespace
}  // namespace xs::scenes
