// The binary64 entry points of the project's transcendentals against long-double libm (64-bit significands,
// an independent implementation): relative error at most 1e-13 over random arguments across the ranges the
// bakes and sky maps use and beyond (sin/cos/tan and the inverse trigonometric functions also allow an
// absolute 1e-15, where the result crosses zero), plus C99's special values. The measured worst case per
// function is printed.
#include "shaders_cpp/math/transcendentals_f64.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <limits>
#include <string>

namespace xs::shaders {
namespace {

uint64_t SplitMix(uint64_t& state) {
  uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// Uniform in [lo, hi).
double Uniform(uint64_t& state, double lo, double hi) {
  return lo + (hi - lo) * (static_cast<double>(SplitMix(state) >> 11) * 0x1p-53);
}

// A magnitude spread over binades: ±2^e·m with e uniform in [e_lo, e_hi].
double LogUniform(uint64_t& state, int e_lo, int e_hi, bool signed_result) {
  const double e = Uniform(state, e_lo, e_hi);
  const double v = std::exp2(e);  // the argument generator only; not under test
  return signed_result && (SplitMix(state) & 1) ? -v : v;
}

void Check(const std::string& name, const std::function<double(uint64_t&)>& argument,
           const std::function<double(double)>& ours,
           const std::function<long double(long double)>& reference, double absolute_allowance) {
  uint64_t state = std::hash<std::string>{}(name) | 1u;
  double worst = 0, worst_x = 0;
  for (int i = 0; i < 200000; ++i) {
    const double x = argument(state);
    const long double want = reference(static_cast<long double>(x));
    const double got = ours(x);
    const long double err = std::fabs(static_cast<long double>(got) - want);
    const long double scale = std::fabs(want);
    const double rel = static_cast<double>(err <= absolute_allowance ? 0.0L : err / scale);
    if (rel > worst || std::isnan(got) != std::isnan(static_cast<double>(want))) worst = rel, worst_x = x;
  }
  std::printf("%-7s worst relative error %.3g (at %a)\n", name.c_str(), worst, worst_x);
  EXPECT_LE(worst, 1e-13) << name << " at " << std::hexfloat << worst_x;
}

TEST(TranscendentalsF64, WithinBoundOfLongDoubleLibm) {
  const auto wide = [](uint64_t& s) { return LogUniform(s, -60, 9, true); };
  Check(
      "exp2", [](uint64_t& s) { return Uniform(s, -1020.0, 1023.0); }, Exp2D,
      [](long double x) { return exp2l(x); }, 0.0);
  Check(
      "exp", [](uint64_t& s) { return Uniform(s, -700.0, 709.0); }, ExpD,
      [](long double x) { return expl(x); }, 0.0);
  Check(
      "log2", [](uint64_t& s) { return LogUniform(s, -1000, 1000, false); }, Log2D,
      [](long double x) { return log2l(x); }, 0.0);
  Check(
      "log", [](uint64_t& s) { return LogUniform(s, -1000, 1000, false); }, LogD,
      [](long double x) { return logl(x); }, 0.0);
  Check(
      "sin", [](uint64_t& s) { return Uniform(s, -131072.0, 131072.0); }, SinD,
      [](long double x) { return sinl(x); }, 1e-15);
  Check(
      "sin_tiny", wide, SinD, [](long double x) { return sinl(x); }, 1e-15);
  Check(
      "cos", [](uint64_t& s) { return Uniform(s, -131072.0, 131072.0); }, CosD,
      [](long double x) { return cosl(x); }, 1e-15);
  Check(
      "tan", [](uint64_t& s) { return Uniform(s, -1000.0, 1000.0); }, TanD,
      [](long double x) { return tanl(x); }, 1e-15);
  Check(
      "atan", [](uint64_t& s) { return LogUniform(s, -60, 60, true); }, AtanD,
      [](long double x) { return atanl(x); }, 1e-15);
  Check(
      "asin", [](uint64_t& s) { return Uniform(s, -1.0, 1.0); }, AsinD,
      [](long double x) { return asinl(x); }, 1e-15);
  Check(
      "acos", [](uint64_t& s) { return Uniform(s, -1.0, 1.0); }, AcosD,
      [](long double x) { return acosl(x); }, 1e-15);
  Check(
      "cbrt", [](uint64_t& s) { return LogUniform(s, -1000, 1000, true); }, CbrtD,
      [](long double x) { return cbrtl(x); }, 0.0);
  Check(
      "pow", [](uint64_t& s) { return LogUniform(s, -20, 20, false); }, [](double x) { return PowD(x, 2.4); },
      [](long double x) { return powl(x, 2.4L); }, 0.0);
  Check(
      "pow_inv", [](uint64_t& s) { return LogUniform(s, -20, 20, false); },
      [](double x) { return PowD(x, 1.0 / 2.4); }, [](long double x) { return powl(x, 1.0L / 2.4L); }, 0.0);
  Check(
      "atan2", [](uint64_t& s) { return Uniform(s, -10.0, 10.0); }, [](double y) { return Atan2D(y, -3.25); },
      [](long double y) { return atan2l(y, -3.25L); }, 1e-15);
  Check(
      "atan2x", [](uint64_t& s) { return Uniform(s, -10.0, 10.0); }, [](double x) { return Atan2D(0.75, x); },
      [](long double x) { return atan2l(0.75L, x); }, 1e-15);
  Check(
      "hypot", [](uint64_t& s) { return LogUniform(s, -500, 500, true); },
      [](double x) { return HypotD(x, 3.0); }, [](long double x) { return hypotl(x, 3.0L); }, 0.0);
}

TEST(TranscendentalsF64, SpecialValues) {
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(std::isnan(SinD(nan)) && std::isnan(SinD(inf)) && std::isnan(CosD(-inf)));
  EXPECT_TRUE(std::signbit(SinD(-0.0)) && SinD(-0.0) == 0.0);
  EXPECT_EQ(CosD(0.0), 1.0);
  EXPECT_EQ(Exp2D(0.0), 1.0);
  EXPECT_EQ(Exp2D(10.0), 1024.0);
  EXPECT_EQ(Exp2D(inf), inf);
  EXPECT_EQ(Exp2D(-inf), 0.0);
  EXPECT_EQ(Log2D(0.0), -inf);
  EXPECT_EQ(Log2D(1024.0), 10.0);
  EXPECT_TRUE(std::isnan(Log2D(-1.0)) && std::isnan(LogD(nan)));
  EXPECT_EQ(PowD(nan, 0.0), 1.0);
  EXPECT_EQ(PowD(1.0, nan), 1.0);
  EXPECT_TRUE(std::isnan(PowD(-2.0, 2.0)));
  EXPECT_EQ(PowD(0.0, 2.0), 0.0);
  EXPECT_EQ(PowD(0.0, -2.0), inf);
  EXPECT_EQ(Atan2D(0.0, -1.0), Atan2D(1.0, 0.0) * 2.0);
  EXPECT_TRUE(std::signbit(Atan2D(-0.0, 1.0)));
  EXPECT_TRUE(std::isnan(AsinD(1.5)) && std::isnan(AcosD(-1.0000001)));
  EXPECT_NEAR(CbrtD(-27.0), -3.0, 1e-14);
  EXPECT_EQ(CbrtD(-inf), -inf);
  EXPECT_EQ(HypotD(nan, inf), inf);
  EXPECT_EQ(HypotD(3.0, 4.0), 5.0);
}

}  // namespace
}  // namespace xs::shaders
