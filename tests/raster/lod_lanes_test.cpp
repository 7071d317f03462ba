// LodFromRhoSquared4 (raster/sampler.h), the four-lane LOD the quads use, against the scalar
// LodFromRhoSquared it must equal bit for bit: a stride through all 2^32 binary32 patterns (every exponent,
// denormals, NaNs, infinities, both zeros, negatives) in every lane position, plus the values around the
// sqrt(2) mantissa split. The scalar rule itself is checked against libm in texture_filter_test.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>

#include "raster/sampler.h"

namespace xs::raster {
namespace {

float FromBits(uint32_t b) {
  float f;
  std::memcpy(&f, &b, 4);
  return f;
}
uint32_t ToBits(float f) {
  uint32_t b;
  std::memcpy(&b, &f, 4);
  return b;
}

void ExpectLanesMatch(const float rho2[4]) {
  float lod[4];
  LodFromRhoSquared4(rho2, lod);
  for (int lane = 0; lane < 4; ++lane) {
    const float want = LodFromRhoSquared(rho2[lane]);
    ASSERT_EQ(ToBits(lod[lane]), ToBits(want))
        << "lane " << lane << " rho2 bits 0x" << std::hex << ToBits(rho2[lane]);
  }
}

TEST(LodLanes, FourLanesEqualTheScalarRule) {
  uint32_t lanes[4] = {};
  int n = 0;
  for (uint64_t b = 0; b <= 0xFFFFFFFFull; b += 997) {
    lanes[n++] = static_cast<uint32_t>(b);
    if (n == 4) {
      // Rotate the four values through the lane positions.
      for (int r = 0; r < 4; ++r) {
        const float rho2[4] = {FromBits(lanes[r % 4]), FromBits(lanes[(r + 1) % 4]),
                               FromBits(lanes[(r + 2) % 4]), FromBits(lanes[(r + 3) % 4])};
        ExpectLanesMatch(rho2);
        if (HasFatalFailure()) return;
      }
      n = 0;
    }
  }
}

TEST(LodLanes, AroundTheMantissaSplitAndSpecials) {
  // Mantissas just below and above sqrt(2) at several exponents, and the special values.
  const float split = 1.41421354f;
  for (const float scale : {1.0f, 0x1p-140f, 0x1p-126f, 0x1p-20f, 0x1p20f, 0x1p127f}) {
    for (int d = -8; d <= 8; ++d) {
      const float r = FromBits(ToBits(split) + static_cast<uint32_t>(d)) * scale;
      const float rho2[4] = {r, std::nextafter(r, 0.0f), std::nextafter(r, 1e38f), r * 2.0f};
      ExpectLanesMatch(rho2);
    }
  }
  const float inf = INFINITY;
  const float specials[4] = {NAN, -0.0f, inf, -inf};
  ExpectLanesMatch(specials);
  const float tiny[4] = {FromBits(1), 0.0f, FromBits(0x007FFFFF), 3.4028235e38f};
  ExpectLanesMatch(tiny);
}

}  // namespace
}  // namespace xs::raster
