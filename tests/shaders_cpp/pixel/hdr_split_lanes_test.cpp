// The HDR split on lanes (shaders_cpp/pixel/hdr_split_lanes.h) against its scalar reference (SplitRadiance
// per lane), byte for byte, for every HDR scheme on every Highway target compiled in, over blocks of random
// and special colours (NaN, ±Inf, −0, denormals, huge, values around 1 and the dual multiplier).
#include "shaders_cpp/pixel/hdr_split_lanes.h"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include "hwy/targets.h"
#include "shaders_cpp/pixel/hdr_split_shader.h"
#include "tests/test_hash.h"
#include "xenos_formats/hdr_scheme.h"

namespace xs::shaders {
namespace {

float Value(uint32_t seed) {
  static const float kSpecials[] = {0.0f,
                                    -0.0f,
                                    1.0f,
                                    0.99999994f,
                                    1.0000001f,
                                    128.0f,
                                    1e-45f,
                                    -1e-45f,
                                    1e-38f,
                                    3e38f,
                                    -3e38f,
                                    std::numeric_limits<float>::infinity(),
                                    -std::numeric_limits<float>::infinity(),
                                    std::numeric_limits<float>::quiet_NaN(),
                                    -std::numeric_limits<float>::quiet_NaN(),
                                    0.5f};
  const uint32_t h = test::TestHash(seed);
  if ((h & 7u) == 0) return kSpecials[(h >> 3) % 16];
  if ((h & 7u) == 1) return std::bit_cast<float>(test::TestHash(h));  // any bit pattern
  return static_cast<float>(h >> 8) * 0x1p-20f - 2.0f;                // [-2, 14)
}

TEST(HdrSplitLanes, EqualsTheScalarSplitForEverySchemeAndTarget) {
  const std::vector<int64_t> targets = hwy::SupportedAndGeneratedTargets();
  ASSERT_GE(targets.size(), 2u);  // at least one SIMD target and the portable fallback
  for (const formats::HdrScheme& scheme : formats::AllHdrSchemes()) {
    const int outputs = HdrSchemeTargetCount(scheme);
    for (const int64_t target : targets) {
      hwy::SetSupportedTargetsForTest(target);
      size_t differing = 0;
      for (uint32_t block = 0; block < 2000; ++block) {
        raster::PixelOutputs want{};
        for (int c = 0; c < 4; ++c)
          for (int lane = 0; lane < raster::kBlockLanes; ++lane)
            want.color[0][c][lane] = Value(block * 64u + static_cast<uint32_t>(c * 16 + lane));
        raster::PixelOutputs got = want;
        SplitRadianceBlockScalar(scheme, want);
        SplitRadianceBlockLanes(scheme, got);
        for (int t = 0; t < outputs; ++t) {
          if (std::memcmp(want.color[t], got.color[t], sizeof(want.color[t])) != 0) ++differing;
        }
      }
      EXPECT_EQ(differing, 0u) << scheme.Name() << " on " << hwy::TargetName(target);
    }
  }
  hwy::SetSupportedTargetsForTest(0);
}

}  // namespace
}  // namespace xs::shaders
