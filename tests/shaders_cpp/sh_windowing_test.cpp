// SH windowing (shaders_cpp/sh_windowing.h): band 0 is never changed, each band is scaled by its factor,
// the windows' closed forms (docs/evidence/halo3.md §3.4), and the λ search meets its target.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "shaders_cpp/sh_windowing.h"
#include "tests/shaders_cpp/sh_test_util.h"

namespace xs::shaders {
namespace {

using sh_test::kPi;

TEST(ShWindowing, WindowsHaveTheirClosedForms) {
  const ShBandWindow hanning = HanningWindow();
  EXPECT_DOUBLE_EQ(hanning[0], 1.0);
  EXPECT_DOUBLE_EQ(hanning[1], 0.75);
  EXPECT_NEAR(hanning[2], 0.25, 1e-15);
  const ShBandWindow hanning2 = HanningWindow(2.0);  // band 2 sits at the width: cut
  EXPECT_DOUBLE_EQ(hanning2[1], 0.5);
  EXPECT_EQ(hanning2[2], 0.0);
  const ShBandWindow lanczos = LanczosWindow();
  EXPECT_EQ(lanczos[0], 1.0);
  EXPECT_NEAR(lanczos[1], std::sin(kPi / 3.0) / (kPi / 3.0), 1e-15);
  EXPECT_NEAR(lanczos[1], 0.826993, 1e-6);
  EXPECT_NEAR(lanczos[2], 0.413497, 1e-6);
  const ShBandWindow sloan = SloanLambdaWindow(0.1);
  EXPECT_EQ(sloan[0], 1.0);
  EXPECT_DOUBLE_EQ(sloan[1], 1.0 / (1.0 + 0.1 * 4.0));   // l²(l+1)² = 4
  EXPECT_DOUBLE_EQ(sloan[2], 1.0 / (1.0 + 0.1 * 36.0));  // = 36
  EXPECT_EQ(SloanLambdaWindow(0.0), (ShBandWindow{1.0, 1.0, 1.0}));
  EXPECT_EQ(SloanLambdaWindow(std::numeric_limits<double>::infinity()), (ShBandWindow{1.0, 0.0, 0.0}));
}

TEST(ShWindowing, BandZeroIsUnchangedAndEachBandIsScaled) {
  std::mt19937_64 rng(51);
  const ShRgb9 c = sh_test::RandomRgb(rng);
  for (const ShBandWindow& h : {HanningWindow(), HanningWindow(1.5), HanningWindow(7.0), LanczosWindow(),
                                LanczosWindow(4.0), SloanLambdaWindow(0.02), SloanLambdaWindow(10.0)}) {
    EXPECT_EQ(h[0], 1.0);
    const ShRgb9 w = ApplyShWindow(c, h);
    EXPECT_EQ(w[0], c[0]);
    for (std::size_t i = 1; i < 9; ++i) EXPECT_EQ(w[i], c[i] * h[static_cast<std::size_t>(ShBand(int(i)))]);
    // A window never raises a band.
    EXPECT_LE(h[1], 1.0);
    EXPECT_LE(h[2], h[1]);
  }
  const ShCoefficients9f cf = ShCast<float>(ShChannel(c, 0));
  const ShCoefficients9f wf = ApplyShWindow(cf, HanningWindow());
  EXPECT_EQ(wf[0], cf[0]);
  EXPECT_EQ(wf[2], cf[2] * 0.75f);
}

TEST(ShWindowing, LambdaSearchMeetsTheTarget) {
  std::mt19937_64 rng(52);
  for (int k = 0; k < 20; ++k) {
    const ShCoefficients9 c = sh_test::RandomCoefficients(rng);
    const double unwindowed = ShSquaredLaplacian(c);
    for (double fraction : {0.9, 0.5, 0.1, 0.001}) {
      const double target = fraction * unwindowed;
      const double lambda = FindSloanWindowLambda(c, target);
      EXPECT_GT(lambda, 0.0);
      EXPECT_NEAR(ShSquaredLaplacian(c, SloanLambdaWindow(lambda)), target, 1e-10 * target);
    }
    EXPECT_EQ(FindSloanWindowLambda(c, unwindowed), 0.0);
    EXPECT_EQ(FindSloanWindowLambda(c, 2.0 * unwindowed), 0.0);
    EXPECT_TRUE(std::isinf(FindSloanWindowLambda(c, 0.0)));
  }
  // The squared Laplacian by hand: band 1 weighs 4, band 2 weighs 36.
  ShCoefficients9 c{};
  c[0] = 5.0;
  c[2] = 1.0;
  c[8] = 2.0;
  EXPECT_DOUBLE_EQ(ShSquaredLaplacian(c), 4.0 * 1.0 + 36.0 * 4.0);
  EXPECT_DOUBLE_EQ(ShSquaredLaplacian(c, {1.0, 0.5, 0.25}), 4.0 * 0.25 + 36.0 * 4.0 / 16.0);
}

}  // namespace
}  // namespace xs::shaders
