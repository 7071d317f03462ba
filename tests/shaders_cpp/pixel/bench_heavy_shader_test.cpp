// The bench's heavy shader on lanes (shaders_cpp/pixel/bench_heavy_shader.h) against its scalar form, bit for
// bit, on every Highway target compiled in: blocks of the workload's own inputs (the full-screen plane),
// random inputs around them, and special values (NaN, ±Inf, −0, denormals, huge, tiny) in any component.
// Where the scalar result is a NaN the lane result must be a NaN too (which payload propagates is not
// specified, shaders_cpp/lanes/float_lanes-inl.h).
#include "shaders_cpp/pixel/bench_heavy_shader.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "hwy/targets.h"
#include "tests/test_hash.h"

namespace xs::shaders {
namespace {

float Special(uint32_t h) {
  static const float kSpecials[] = {0.0f,
                                    -0.0f,
                                    1.0f,
                                    -1.0f,
                                    3.0f,
                                    0.8f,
                                    1.5f,
                                    1e-45f,
                                    -1e-45f,
                                    1e-38f,
                                    3e38f,
                                    -3e38f,
                                    1e-20f,
                                    std::numeric_limits<float>::infinity(),
                                    -std::numeric_limits<float>::infinity(),
                                    std::numeric_limits<float>::quiet_NaN()};
  return kSpecials[h % 16];
}

// Block `b`'s inputs: kind 0 = the workload's plane (position (1.8u, v, 0), normal (0.5x, 0.5y, 1)) at random
// NDC; 1 = random positions and normals in [-4, 4]; 2 = kind 1 with special values mixed in.
void FillBlock(uint32_t b, int kind, raster::PixelInputs& in) {
  in.varying_count = 2;
  for (int lane = 0; lane < raster::kBlockLanes; ++lane) {
    const uint32_t h = test::TestHash(b * 64u + static_cast<uint32_t>(lane));
    if (kind == 0) {
      const float u = static_cast<float>(h & 0xFFFFu) * 0x1p-15f - 1.0f;
      const float v = static_cast<float>(h >> 16) * 0x1p-15f - 1.0f;
      const float values[2][4] = {{u * 1.8f, v, 0.0f, 1.0f}, {0.5f * u * 1.8f, 0.5f * v, 1.0f, 0.0f}};
      for (int i = 0; i < 2; ++i)
        for (int c = 0; c < 4; ++c) in.varyings[i][c][lane] = values[i][c];
      continue;
    }
    for (int i = 0; i < 2; ++i)
      for (int c = 0; c < 4; ++c) {
        const uint32_t hc = test::TestHash(h + static_cast<uint32_t>(i * 4 + c) * 0x9E3779B9u);
        float value = static_cast<float>(hc >> 8) * 0x1p-21f - 4.0f;
        if (kind == 2 && (hc & 7u) == 0) value = Special(hc >> 3);
        if (kind == 2 && (hc & 15u) == 1)
          value = std::bit_cast<float>(test::TestHash(hc));  // any bit pattern
        in.varyings[i][c][lane] = value;
      }
  }
}

TEST(BenchHeavyShader, LanesEqualTheScalarFormOnEveryTarget) {
  const std::vector<int64_t> targets = hwy::SupportedAndGeneratedTargets();
  ASSERT_GE(targets.size(), 2u);  // at least one SIMD target and the portable fallback
  raster::PixelInputs in{};
  raster::PixelOutputs expected{}, actual{};
  size_t nan_results = 0;
  for (const int64_t target : targets) {
    hwy::SetSupportedTargetsForTest(target);
    size_t differing = 0, compared = 0;
    for (uint32_t b = 0; b < 6000; ++b) {
      const int kind = static_cast<int>(b % 3);
      FillBlock(b, kind, in);
      const BenchHeavyParams params{0.5f + 0.001f * static_cast<float>(b & 7u), kind == 0 ? 1.0f : 0.5f};
      ShadeBenchHeavyScalar(params, in, expected);
      ShadeBenchHeavyLanes(params, in, actual);
      for (int c = 0; c < 4; ++c)
        for (int lane = 0; lane < raster::kBlockLanes; ++lane) {
          const float e = expected.color[0][c][lane], a = actual.color[0][c][lane];
          ++compared;
          if (std::isnan(e)) {
            ++nan_results;
            if (!std::isnan(a)) ++differing;
            continue;
          }
          if (std::bit_cast<uint32_t>(e) != std::bit_cast<uint32_t>(a)) {
            if (++differing <= 5)
              ADD_FAILURE() << hwy::TargetName(target) << " block " << b << " lane " << lane << " channel "
                            << c << ": scalar " << std::hexfloat << e << " lanes " << a;
          }
        }
    }
    EXPECT_EQ(differing, 0u) << "of " << compared << " on " << hwy::TargetName(target);
  }
  hwy::SetSupportedTargetsForTest(0);
  EXPECT_GT(nan_results, 0u);  // the special inputs reached NaN results (the NaN rule was exercised)
}

// The workload's inputs give finite colours in [0, 1] (so the test above compares real values there).
TEST(BenchHeavyShader, TheWorkloadsPlaneGivesColoursInTheUnitRange) {
  raster::PixelInputs in{};
  raster::PixelOutputs out{};
  for (uint32_t b = 0; b < 300; ++b) {
    FillBlock(b * 3u, 0, in);
    ShadeBenchHeavyScalar({}, in, out);
    for (int c = 0; c < 3; ++c)
      for (int lane = 0; lane < raster::kBlockLanes; ++lane) {
        ASSERT_GE(out.color[0][c][lane], 0.0f);
        ASSERT_LE(out.color[0][c][lane], 1.0f);
      }
  }
}

}  // namespace
}  // namespace xs::shaders
