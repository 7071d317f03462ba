// The SSE2 channel encoders of raster/block_codec_sse2.h against the scalar codecs of xenos_formats, every
// lane bit for bit: the 7e3 encode under both roundings over every binary32 pattern of [2^-12, 0.25 + 2^-13]
// (the 7e3 denormals and their rounding boundaries), a stride over all 2^32 patterns (negatives, NaN, Inf,
// f32 denormals, huge), and EncodeBlock of both 7e3 formats against EncodePixel.
#include <cstdint>
#include <random>

#include <gtest/gtest.h>

#include "raster/block_codec_sse2.h"
#include "raster/output_merger.h"
#include "xenos_formats/f32_bits.h"
#include "xenos_formats/rt_pixel_codec.h"

namespace xs::raster {
namespace {

#if XS_HAVE_SSE2

uint32_t Scalar7e3(float v, formats::Float7e3Rounding rounding) {
  return rounding == formats::Float7e3Rounding::kExactRne
             ? formats::Float7e3::EncodeExactRne(v).Bits()
             : formats::Float7e3::EncodeXeniaShiftThenRne(v).Bits();
}

// Encodes the patterns first, first + step, ... (count of them, four per call) and returns the mismatches.
uint64_t Mismatches7e3(uint64_t first, uint64_t step, uint64_t count, formats::Float7e3Rounding rounding) {
  uint64_t bad = 0;
  alignas(16) float v[4];
  alignas(16) uint32_t got[4];
  for (uint64_t i = 0; i < count; i += 4) {
    for (int k = 0; k < 4; ++k) v[k] = formats::F32FromBits(static_cast<uint32_t>(first + (i + k) * step));
    _mm_store_si128(reinterpret_cast<__m128i*>(got), Encode7e34(v, rounding));
    for (int k = 0; k < 4; ++k) {
      if (i + k >= count) break;
      if (got[k] != Scalar7e3(v[k], rounding)) {
        if (bad < 5)
          ADD_FAILURE() << "7e3 encode of bits 0x" << std::hex << formats::F32Bits(v[k]) << ": lanes "
                        << got[k] << ", scalar " << Scalar7e3(v[k], rounding);
        ++bad;
      }
    }
  }
  return bad;
}

constexpr formats::Float7e3Rounding kRoundings[] = {formats::Float7e3Rounding::kXeniaShiftThenRne,
                                                    formats::Float7e3Rounding::kExactRne};

TEST(EncodeLanes, Float7e3DenormalRangeEveryPatternBothRoundings) {
  const uint64_t first = 0x39800000u, last = 0x3E801000u;  // 2^-12 .. just above 0.25
  for (formats::Float7e3Rounding rounding : kRoundings)
    EXPECT_EQ(Mismatches7e3(first, 1, last - first, rounding), 0u);
}

TEST(EncodeLanes, Float7e3StrideOverAllPatternsBothRoundings) {
  for (formats::Float7e3Rounding rounding : kRoundings) {
    EXPECT_EQ(Mismatches7e3(0, 4099, (uint64_t{1} << 32) / 4099, rounding), 0u);
    EXPECT_EQ(Mismatches7e3(0, 1, 1 << 16, rounding), 0u);            // +0 and the smallest f32 denormals
    EXPECT_EQ(Mismatches7e3(0x80000000u, 1, 1 << 16, rounding), 0u);  // -0 and negative denormals
  }
}

TEST(EncodeLanes, Float7e3SpecialValuesBothRoundings) {
  const float specials[] = {0.0f,
                            -0.0f,
                            formats::Float7e3::kMinDenormal,
                            formats::Float7e3::kMinDenormal * 0.5f,
                            formats::Float7e3::kMinDenormal * 1.5f,
                            formats::Float7e3::kMaxDenormal,
                            0.25f,
                            31.875f,
                            1e30f,
                            -1.0f,
                            formats::F32FromBits(formats::kF32PositiveInfinityBits),
                            formats::F32FromBits(0x7FC00000u),
                            formats::F32FromBits(0xFFC00000u),
                            formats::F32FromBits(0x00000001u)};
  for (formats::Float7e3Rounding rounding : kRoundings)
    for (float s : specials) EXPECT_EQ(Mismatches7e3(formats::F32Bits(s), 0, 1, rounding), 0u) << s;
}

TEST(EncodeLanes, EncodeBlockOf7e3FormatsEqualsEncodePixel) {
  std::mt19937 rng(1234);
  std::uniform_real_distribution<float> dark(0.0f, 0.3f), wide(-1.0f, 40.0f);
  for (formats::ColorFormat format :
       {formats::ColorFormat::k_2_10_10_10_FLOAT, formats::ColorFormat::k_2_10_10_10_FLOAT_AS_16_16_16_16}) {
    for (formats::Float7e3Rounding rounding : kRoundings) {
      formats::XenosUnknowns unknowns;
      unknowns.float7e3_rounding = rounding;
      for (int round = 0; round < 2000; ++round) {
        BlockColor color;
        for (int c = 0; c < 4; ++c)
          for (int lane = 0; lane < kBlockLanes; ++lane)
            color[c][lane] = (round + lane) % 3 == 0 ? wide(rng) : dark(rng);
        uint32_t lo[kBlockLanes], hi[kBlockLanes];
        EncodeBlock(format, color, lo, hi, unknowns);
        for (int lane = 0; lane < kBlockLanes; ++lane) {
          const formats::PackedPixel want = formats::EncodePixel(
              format, {color[0][lane], color[1][lane], color[2][lane], color[3][lane]}, unknowns);
          ASSERT_EQ(lo[lane], want.lo) << "round " << round << " lane " << lane;
        }
      }
    }
  }
}

#endif  // XS_HAVE_SSE2

}  // namespace
}  // namespace xs::raster
