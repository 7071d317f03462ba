// What the codec tests share (codecs_test.cpp, codec_vectors_test.cpp, pixel_codec_test.cpp): the names of
// the sweep helpers, the default suite's pattern sample and binary32 bit helpers. Test-only.
#pragma once

#include <cstdint>
#include <limits>

#include "tests/test_hash.h"
#include "tests/xenos_formats/encode_cases.h"
#include "tests/xenos_formats/float_sweep.h"
#include "tests/xenos_formats/reference_codecs.h"

namespace xs::codec_test {

using test::CompareCodes;
using test::ComparePatterns;
using test::ComparePoints;
using test::EncodeCase;
using test::InputKind;
using test::PatternSweep;
using test::SplitMix64;
using test::SweepPassed;

// The default suite's sample of all 2^32 patterns: every 1031st (a prime), 4,165,827 patterns per encoder.
inline constexpr PatternSweep kSampledPatterns{1031, 0};

inline uint32_t Bits(float value) { return ref::BitsOf(value); }
inline float FloatOf(uint32_t bits) { return ref::FloatOf(bits); }
inline const float kNan = std::numeric_limits<float>::quiet_NaN();
inline const float kInf = std::numeric_limits<float>::infinity();

}  // namespace xs::codec_test
