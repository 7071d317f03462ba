// The composite's colour steps on lanes (shaders_cpp/post/composite_lanes.h) against the scalar
// ApplyCompositeColor pixel by pixel, bit for bit, on every Highway target compiled in: random colours and
// edge values (±0, denormals, huge, tiny, ±Inf, NaN), random hue/saturation matrices, contrast powers (1, 0,
// negative, NaN among them) and tone curves, spans of every length around the 16-lane block.
#include "shaders_cpp/post/composite_lanes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "hwy/targets.h"
#include "tests/shaders_cpp/shader_input_gen.h"

namespace xs::shaders {
namespace {

using shader_test::Bits;
using shader_test::Gen;

CompositeColorParams RandomParams(Gen& g, int i) {
  CompositeColorParams p;
  if (i % 4 != 0)
    p.hue_saturation =
        HueSaturationMatrix(g.Uniform(-3.0f, 3.0f), g.Uniform(0.0f, 2.0f), {0.2126f, 0.7152f, 0.0722f});
  if (i % 7 == 3)
    for (int k = 0; k < 4; ++k) p.hue_saturation[k] = g.Vec(-1.5f, 1.5f);
  const float powers[] = {1.0f, 0.0f, -0.5f, std::nanf(""), 2.2f};
  p.contrast_power = i % 3 == 0 ? powers[g.Int(0, 4)] : g.Uniform(0.2f, 3.0f);
  if (i % 5 == 1) p.tone_curve = ToneCurveFromWhitePoint(g.Uniform(0.5f, 4.0f), -g.Uniform(0.0f, 0.5f));
  return p;
}

void ExpectSame(float want, float got, int i, size_t k, int c) {
  if (std::isnan(want)) {
    EXPECT_TRUE(std::isnan(got)) << "case " << i << " pixel " << k << " c " << c;
    return;
  }
  ASSERT_EQ(Bits(want), Bits(got)) << "case " << i << " pixel " << k << " c " << c << ": " << want << " vs "
                                   << got;
}

void RunCases(bool edges, uint32_t seed) {
  for (const int64_t target : hwy::SupportedAndGeneratedTargets()) {
    hwy::SetSupportedTargetsForTest(target);
    Gen g{std::mt19937(seed), edges};
    size_t compared = 0;
    for (int i = 0; i < 400; ++i) {
      const CompositeColorParams params = RandomParams(g, i);
      const size_t count = static_cast<size_t>(g.Int(0, 53));
      std::vector<glm::vec3> in(count), out(count, glm::vec3(-9.0f));
      for (glm::vec3& c : in) c = i % 2 == 0 ? g.Vec(0.0f, 2.0f) : g.Vec(-1.0f, 30.0f);
      ApplyCompositeColorSpan(in.data(), out.data(), count, params);
      for (size_t k = 0; k < count; ++k) {
        const glm::vec3 want = ApplyCompositeColor(in[k], params);
        for (int c = 0; c < 3; ++c) ExpectSame(want[c], out[k][c], i, k, c);
        ++compared;
      }
      // In place.
      std::vector<glm::vec3> same = in;
      ApplyCompositeColorSpan(same.data(), same.data(), count, params);
      for (size_t k = 0; k < count; ++k)
        for (int c = 0; c < 3; ++c) ExpectSame(out[k][c], same[k][c], i, k, c);
    }
    EXPECT_GT(compared, 8000u) << hwy::TargetName(target);
  }
  hwy::SetSupportedTargetsForTest(0);
}

TEST(CompositeLanes, EqualsTheScalarCompositeOnRandomInputsOnEveryTarget) { RunCases(false, 31); }
TEST(CompositeLanes, EqualsTheScalarCompositeOnEdgeInputsOnEveryTarget) { RunCases(true, 32); }

}  // namespace
}  // namespace xs::shaders
