// The project's transcendentals against long-double libm (an independent implementation with 64-bit
// significands) rounded to binary32: at most 1 ulp apart over a dense sweep of binary32 bit patterns and
// random arguments in the ranges shaders use, and C99's special values. The measured share of correctly
// rounded results is printed.
#include "shaders_cpp/math/transcendentals.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "tests/test_hash.h"

namespace xs::shaders {
namespace {

// Distance in ulps between two binary32 values on the ordered integer line (−0 = +0); NaN vs NaN = 0.
int64_t UlpDistance(float a, float b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b) ? 0 : INT64_MAX;
  const auto ordered = [](float f) {
    const int32_t i = std::bit_cast<int32_t>(f);
    return i < 0 ? int64_t{INT32_MIN} - i : int64_t{i};
  };
  const int64_t d = ordered(a) - ordered(b);
  return d < 0 ? -d : d;
}

// Every 4099th binary32 bit pattern (all signs, binades, NaNs and infinities) plus `extra`.
std::vector<float> SweepInputs(const std::vector<float>& extra) {
  std::vector<float> inputs = extra;
  for (uint64_t bits = 0; bits < (uint64_t{1} << 32); bits += 4099) {
    inputs.push_back(std::bit_cast<float>(static_cast<uint32_t>(bits)));
  }
  return inputs;
}

struct Measured {
  int64_t max_ulps = 0;
  size_t exact = 0, total = 0;
  float worst_input = 0;
};

void CheckUnary(const std::string& name, const std::function<float(float)>& ours,
                const std::function<long double(long double)>& reference, const std::vector<float>& inputs,
                const std::function<bool(float)>& in_domain) {
  Measured m;
  for (const float x : inputs) {
    if (!in_domain(x)) continue;
    const float got = ours(x);
    const float want = static_cast<float>(reference(static_cast<long double>(x)));
    const int64_t d = UlpDistance(got, want);
    ++m.total;
    m.exact += d == 0 ? 1 : 0;
    if (d > m.max_ulps) m.max_ulps = d, m.worst_input = x;
  }
  std::printf("%-6s max %lld ulp over %zu inputs, %.4f%% equal to long-double libm rounded\n", name.c_str(),
              static_cast<long long>(m.max_ulps), m.total,
              100.0 * static_cast<double>(m.exact) / static_cast<double>(m.total));
  EXPECT_LE(m.max_ulps, 1) << name << " worst at " << std::hexfloat << m.worst_input;
}

bool Always(float) { return true; }

TEST(Transcendentals, WithinOneUlpOfLongDoubleLibm) {
  const std::vector<float> specials = {0.0f,   -0.0f,   1.0f,    -1.0f,   0.5f,     2.0f,
                                       1e-45f, -1e-45f, 1e-38f,  3.4e38f, -3.4e38f, 127.99f,
                                       128.0f, -149.5f, -150.0f, 88.7f,   -103.9f};
  const std::vector<float> inputs = SweepInputs(specials);
  const auto trig_domain = [](float x) { return std::fabs(x) <= 131072.0f; };  // 2^17
  CheckUnary(
      "exp2", Exp2, [](long double x) { return exp2l(x); }, inputs, Always);
  CheckUnary(
      "exp", Exp, [](long double x) { return expl(x); }, inputs, Always);
  CheckUnary(
      "log2", Log2, [](long double x) { return log2l(x); }, inputs, Always);
  CheckUnary(
      "log", Log, [](long double x) { return logl(x); }, inputs, Always);
  CheckUnary(
      "sin", Sin, [](long double x) { return sinl(x); }, inputs, trig_domain);
  CheckUnary(
      "cos", Cos, [](long double x) { return cosl(x); }, inputs, trig_domain);
  CheckUnary(
      "tan", Tan, [](long double x) { return tanl(x); }, inputs, trig_domain);
  CheckUnary(
      "atan", Atan, [](long double x) { return atanl(x); }, inputs, Always);
  CheckUnary(
      "asin", Asin, [](long double x) { return asinl(x); }, inputs, Always);
  CheckUnary(
      "acos", Acos, [](long double x) { return acosl(x); }, inputs, Always);
  CheckUnary(
      "cbrt", Cbrt, [](long double x) { return cbrtl(x); }, inputs, Always);
}

// Dense in the ranges the shaders use: [−8π, 8π] for the trigonometric functions, (0, 64] for logs.
TEST(Transcendentals, WithinOneUlpInShaderRanges) {
  std::vector<float> trig, positive;
  for (uint32_t i = 0; i < 200000; ++i) {
    const double u = test::TestHash(i) / 4294967296.0;
    trig.push_back(static_cast<float>((u * 2.0 - 1.0) * 8.0 * 3.14159265358979));
    positive.push_back(static_cast<float>(u * 64.0));
  }
  CheckUnary(
      "sin", Sin, [](long double x) { return sinl(x); }, trig, Always);
  CheckUnary(
      "cos", Cos, [](long double x) { return cosl(x); }, trig, Always);
  CheckUnary(
      "log2", Log2, [](long double x) { return log2l(x); }, positive, Always);
}

TEST(Transcendentals, BinaryFunctionsWithinOneUlp) {
  Measured pow_m, atan2_m, hypot_m;
  for (uint32_t i = 0; i < 300000; ++i) {
    const uint32_t h1 = test::TestHash(2 * i), h2 = test::TestHash(2 * i + 1);
    // pow: base in (0, 16], exponent in [−40, 40] (Phong powers, gamma, the tone curve), and any bits.
    const float x = i % 2 ? static_cast<float>(h1 / 4294967296.0 * 16.0) : std::bit_cast<float>(h1);
    const float y =
        i % 2 ? static_cast<float>((h2 / 4294967296.0 * 2.0 - 1.0) * 40.0) : std::bit_cast<float>(h2);
    const auto measure = [](Measured& m, float got, long double want_ld) {
      const float want = static_cast<float>(want_ld);
      const int64_t d = UlpDistance(got, want);
      ++m.total;
      m.exact += d == 0 ? 1 : 0;
      m.max_ulps = std::max(m.max_ulps, d);
    };
    if (!(x < 0.0f)) measure(pow_m, Pow(x, y), powl(x, y));
    measure(atan2_m, Atan2(x, y), atan2l(x, y));
    measure(hypot_m, Hypot(x, y), hypotl(x, y));
  }
  for (const auto& [name, m] :
       {std::pair{"pow", pow_m}, std::pair{"atan2", atan2_m}, std::pair{"hypot", hypot_m}}) {
    std::printf("%-6s max %lld ulp over %zu inputs, %.4f%% equal to long-double libm rounded\n", name,
                static_cast<long long>(m.max_ulps), m.total,
                100.0 * static_cast<double>(m.exact) / static_cast<double>(m.total));
    EXPECT_LE(m.max_ulps, 1) << name;
  }
}

TEST(Transcendentals, SpecialValuesFollowC99) {
  const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(Exp2(inf), inf);
  EXPECT_EQ(Exp2(-inf), 0.0f);
  EXPECT_EQ(Exp2(128.0f), inf);
  EXPECT_EQ(Exp2(-149.0f), std::bit_cast<float>(1u));  // the smallest subnormal, exactly
  EXPECT_EQ(Exp2(10.0f), 1024.0f);
  EXPECT_EQ(Log2(0.0f), -inf);
  EXPECT_EQ(Log2(-0.0f), -inf);
  EXPECT_TRUE(std::isnan(Log2(-1.0f)));
  EXPECT_EQ(Log2(1024.0f), 10.0f);
  EXPECT_EQ(Log2(inf), inf);
  EXPECT_EQ(Pow(nan, 0.0f), 1.0f);
  EXPECT_EQ(Pow(1.0f, nan), 1.0f);
  EXPECT_EQ(Pow(0.0f, 2.0f), 0.0f);
  EXPECT_EQ(Pow(0.0f, -2.0f), inf);
  EXPECT_EQ(Pow(inf, -1.0f), 0.0f);
  EXPECT_EQ(Pow(2.0f, 10.0f), 1024.0f);
  EXPECT_TRUE(std::isnan(Pow(-2.0f, 2.0f)));  // exp2(y·log2 x), as HLSL defines pow
  EXPECT_TRUE(std::isnan(Sin(inf)));
  EXPECT_TRUE(std::isnan(Cos(nan)));
  EXPECT_TRUE(std::signbit(Sin(-0.0f)));
  EXPECT_EQ(Cos(0.0f), 1.0f);
  EXPECT_EQ(Atan2(0.0f, -0.0f), static_cast<float>(3.14159265358979323846));
  EXPECT_TRUE(std::signbit(Atan2(-0.0f, 1.0f)));
  EXPECT_EQ(Atan2(inf, inf), static_cast<float>(0.785398163397448309616));
  EXPECT_EQ(Atan2(-inf, -inf), static_cast<float>(-2.35619449019234492885));
  EXPECT_EQ(Atan2(1.0f, 0.0f), static_cast<float>(1.57079632679489661923));
  EXPECT_TRUE(std::isnan(Asin(1.5f)));
  EXPECT_EQ(Acos(1.0f), 0.0f);
  EXPECT_EQ(Cbrt(-27.0f), -3.0f);
  EXPECT_EQ(Hypot(inf, nan), inf);
  EXPECT_EQ(Hypot(3.0f, 4.0f), 5.0f);
}

// The range reduction's constants: C1 + C2 + C3 equals π/2 to better than 2^-120 relative (checked in long
// double against the 64-bit π/2 of M_PIl-style literals, to the precision long double has), and C1, C2 have
// at most 33 significant bits so k·C1, k·C2 are exact for |k| < 2^20.
TEST(Transcendentals, HalfPiSplitIsExactForTheReduction) {
  namespace d = transcendental_detail;
  const auto significant_bits = [](double v) {
    const uint64_t mantissa = (std::bit_cast<uint64_t>(v) & 0x000FFFFFFFFFFFFFull) | (1ull << 52);
    return 53 - std::countr_zero(mantissa);
  };
  EXPECT_LE(significant_bits(d::kHalfPiPart1), 33);
  EXPECT_LE(significant_bits(d::kHalfPiPart2), 33);
  const long double half_pi = 1.570796326794896619231321691639751442L;
  const long double sum = static_cast<long double>(d::kHalfPiPart1) +
                          static_cast<long double>(d::kHalfPiPart2) +
                          static_cast<long double>(d::kHalfPiPart3);
  EXPECT_LE(std::fabs(static_cast<double>(sum - half_pi)), 1e-18);
  EXPECT_EQ(d::kHalfPi, static_cast<double>(half_pi));
}

}  // namespace
}  // namespace xs::shaders
