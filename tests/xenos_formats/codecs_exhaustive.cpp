// The exhaustive suite (CTest label `exhaustive`): every encoder of encode_cases.h marked exhaustive — 7e3
// (both rules), Xenos fp16 (both ranges x both roundings) and 20e4 (RNE and truncating) — against its
// reference over ALL 2^32 float patterns. The same body runs sampled in codecs_test.cpp. Run with `ctest
// --preset exhaustive`.
#include <gtest/gtest.h>

#include "tests/xenos_formats/encode_cases.h"
#include "tests/xenos_formats/float_sweep.h"

namespace xs::formats {
namespace {

class ExhaustiveEncode : public ::testing::TestWithParam<test::EncodeCase> {};

TEST_P(ExhaustiveEncode, MatchesReferenceOnAllPatterns) {
  test::ExpectEncoderMatchesReferenceOver(GetParam(), test::kEveryPattern);
}

INSTANTIATE_TEST_SUITE_P(AllPatterns, ExhaustiveEncode, ::testing::ValuesIn(test::ExhaustiveEncodeCases()),
                         test::EncodeCaseName);

}  // namespace
}  // namespace xs::formats
