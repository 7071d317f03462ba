// Sky models and sky maps: docs/evidence/halo3.md §9 rows 19 (Preetham) and 20 (CIE clear sky), symmetry and
// circumsolar brightening, the equirect and cube layouts, and the sun disk's integrated solid angle.
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <span>
#include <vector>

#include <gtest/gtest.h>

#include "raster/sampler.h"
#include "shaders_cpp/sky_cie_clear.h"
#include "shaders_cpp/sky_map.h"
#include "shaders_cpp/sky_preetham.h"
#include "shaders_cpp/sun_disk.h"

namespace xs::shaders {
namespace {

constexpr double kPi = std::numbers::pi;
double Rad(double degrees) { return degrees * kPi / 180.0; }

// Deterministic on every standard library: raw 64-bit outputs turned into doubles by hand.
class Random {
 public:
  explicit Random(uint64_t seed) : engine_(seed) {}
  double Uniform() { return static_cast<double>(engine_() >> 11) * 0x1p-53; }
  glm::dvec3 Direction() {  // uniform on the sphere
    const double z = 2.0 * Uniform() - 1.0, phi = 2.0 * kPi * Uniform();
    const double ring = std::sqrt(1.0 - z * z);
    return {ring * std::cos(phi), z, ring * std::sin(phi)};
  }

 private:
  std::mt19937_64 engine_;
};

// Unit direction with zenith angle theta and azimuth phi measured from +Z towards +X.
glm::dvec3 FromZenithAzimuth(double theta, double phi) {
  return {std::sin(theta) * std::sin(phi), std::cos(theta), std::sin(theta) * std::cos(phi)};
}

// --- §9 row 19: Preetham ---------------------------------------------------------------------------------

TEST(PreethamTest, ZenithValuesMatchRow19) {
  struct Case {
    double turbidity, theta_sun_deg, luminance, x, y;
  };
  for (const Case& c :
       {Case{3.0, 0.0, 29.47731, 0.27068, 0.28236}, Case{2.0, 30.0, 5.88674, 0.25142, 0.25592}}) {
    const Xyy z = PreethamZenith(c.turbidity, Rad(c.theta_sun_deg));
    std::printf("[measured] zenith T=%g theta_s=%g: Y=%.6f x=%.6f y=%.6f (expected %.5f %.5f %.5f)\n",
                c.turbidity, c.theta_sun_deg, z.luminance, z.x, z.y, c.luminance, c.x, c.y);
    EXPECT_NEAR(z.luminance, c.luminance, 1e-4);
    EXPECT_NEAR(z.x, c.x, 1e-4);
    EXPECT_NEAR(z.y, c.y, 1e-4);
    // The reference code's matrices differ only in the 5th decimal.
    const Xyy code =
        PreethamZenith(c.turbidity, Rad(c.theta_sun_deg), PreethamPrecision::kReferenceCode5Decimals);
    EXPECT_EQ(code.luminance, z.luminance);
    EXPECT_NEAR(code.x, c.x, 1e-4);
    EXPECT_NEAR(code.y, c.y, 1e-4);
  }
}

TEST(PreethamTest, SkyPointMatchesRow19WithPaperCoefficients) {
  const double t = 3.0, theta_sun = Rad(45.0);
  const Xyy zenith = PreethamZenith(t, theta_sun);
  const Xyy paper =
      PreethamSkyXyyFromAngles(PreethamPerezCoefficients(t), zenith, Rad(80.0), Rad(10.0), theta_sun);
  std::printf(
      "[measured] sky T=3 theta_s=45 theta=80 gamma=10: Y=%.6f x=%.6f y=%.6f (expected 33.02617 0.32583 "
      "0.33748)\n",
      paper.luminance, paper.x, paper.y);
  EXPECT_NEAR(paper.luminance, 33.02617, 1e-4);
  EXPECT_NEAR(paper.x, 0.32583, 1e-4);
  EXPECT_NEAR(paper.y, 0.33748, 1e-4);

  const PreethamPrecision code_precision = PreethamPrecision::kReferenceCode5Decimals;
  const Xyy code =
      PreethamSkyXyyFromAngles(PreethamPerezCoefficients(t, code_precision),
                               PreethamZenith(t, theta_sun, code_precision), Rad(80.0), Rad(10.0), theta_sun);
  const double relative = std::abs(code.luminance / paper.luminance - 1.0);
  std::printf(
      "[measured] same with 5-decimal reference-code constants: Y=%.6f x=%.6f y=%.6f (Y differs by %.2e "
      "relative)\n",
      code.luminance, code.x, code.y, relative);
  EXPECT_LT(relative, 1e-2);
  EXPECT_NEAR(code.x, paper.x, 1e-3);
  EXPECT_NEAR(code.y, paper.y, 1e-3);
}

TEST(PreethamTest, RatioIsExactlyOneAtZenith) {
  for (const PreethamPrecision precision :
       {PreethamPrecision::kPaper4Decimals, PreethamPrecision::kReferenceCode5Decimals}) {
    for (const double t : {1.0, 2.0, 3.0, 6.5, 10.0}) {
      for (const double theta_sun_deg : {0.0, 12.5, 45.0, 80.0, 90.0}) {
        const double theta_sun = Rad(theta_sun_deg);
        const Xyy zenith = PreethamZenith(t, theta_sun, precision);
        const Xyy sky = PreethamSkyXyyFromAngles(PreethamPerezCoefficients(t, precision), zenith, 0.0,
                                                 theta_sun, theta_sun);
        EXPECT_EQ(sky.luminance, zenith.luminance) << t << " " << theta_sun_deg;
        EXPECT_EQ(sky.x, zenith.x);
        EXPECT_EQ(sky.y, zenith.y);
      }
    }
  }
  // Through directions: the zenith view gives the zenith values (atan2 paths may differ in the last bit).
  const PreethamSky sky = MakePreethamSky(3.0, FromZenithAzimuth(Rad(40.0), Rad(70.0)));
  const Xyy up = PreethamSkyXyy(sky, {0.0, 1.0, 0.0});
  EXPECT_NEAR(up.luminance / sky.zenith.luminance, 1.0, 1e-12);
  EXPECT_NEAR(up.x / sky.zenith.x, 1.0, 1e-12);
}

TEST(PreethamTest, D65WhiteMapsToGreyAndNegativesAreClamped) {
  const glm::dvec3 white = XyzToLinearRec709(XyyToXyz({0.3127, 0.3290, 1.0}));
  EXPECT_NEAR(white.x, 1.0, 1e-3);
  EXPECT_NEAR(white.y, 1.0, 1e-3);
  EXPECT_NEAR(white.z, 1.0, 1e-3);
  EXPECT_EQ(XyyToXyz({0.3, 0.0, 1.0}), glm::dvec3(0.0));
  // High turbidity near the horizon leaves the gamut for some directions; RGB never goes negative.
  Random random(19);
  for (const double t : {2.0, 8.0, 20.0, 30.0}) {
    const PreethamSky sky = MakePreethamSky(t, FromZenithAzimuth(Rad(85.0), 0.0));
    for (int i = 0; i < 2000; ++i) {
      glm::dvec3 d = random.Direction();
      d.y = std::abs(d.y);
      const glm::dvec3 rgb = PreethamSkyRgbKcdM2(sky, d);
      ASSERT_TRUE(rgb.x >= 0.0 && rgb.y >= 0.0 && rgb.z >= 0.0) << t;
      ASSERT_TRUE(std::isfinite(rgb.x + rgb.y + rgb.z));
    }
    // At the horizon itself θ is clamped to π/2 − 0.001: finite, and close to the value just above the clamp.
    const glm::dvec3 horizon = PreethamSkyRgbKcdM2(sky, {1.0, 0.0, 0.0});
    const glm::dvec3 above_clamp = PreethamSkyRgbKcdM2(sky, {1.0, std::tan(0.002), 0.0});
    EXPECT_TRUE(std::isfinite(horizon.x + horizon.y + horizon.z));
    EXPECT_NEAR(horizon.y, above_clamp.y, 1e-2 * above_clamp.y);
  }
}

// Reflection across the vertical plane through the sun: up × sun is its normal.
glm::dvec3 MirrorAcrossSunPlane(const glm::dvec3& d, const glm::dvec3& sun) {
  const glm::dvec3 n = glm::normalize(glm::cross(glm::dvec3(0.0, 1.0, 0.0), sun));
  return d - 2.0 * glm::dot(d, n) * n;
}

TEST(PreethamTest, SymmetricAboutTheSunsVerticalPlane) {
  const glm::dvec3 sun = FromZenithAzimuth(Rad(55.0), Rad(30.0));
  const PreethamSky sky = MakePreethamSky(3.0, sun);
  Random random(7);
  double worst = 0.0;
  for (int i = 0; i < 5000; ++i) {
    glm::dvec3 d = random.Direction();
    d.y = std::abs(d.y);
    const glm::dvec3 a = PreethamSkyRgbKcdM2(sky, d),
                     b = PreethamSkyRgbKcdM2(sky, MirrorAcrossSunPlane(d, sun));
    for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(a[c] - b[c]) / std::max(1e-3, a[c]));
    const double cie_a = CieClearSkyLuminance(8.0, d, sun),
                 cie_b = CieClearSkyLuminance(8.0, MirrorAcrossSunPlane(d, sun), sun);
    EXPECT_NEAR(cie_a, cie_b, 1e-12 * cie_a);
  }
  std::printf("[measured] worst relative asymmetry (Preetham RGB): %.2e\n", worst);
  EXPECT_LT(worst, 1e-12);
}

TEST(PreethamTest, BrightensMonotonicallyTowardsTheSunNearIt) {
  for (const double t : {2.0, 3.0, 6.0}) {
    const glm::dvec3 sun = FromZenithAzimuth(Rad(45.0), Rad(-20.0));
    const PreethamSky sky = MakePreethamSky(t, sun);
    const glm::dvec3 e1 = glm::normalize(glm::cross(sun, glm::dvec3(0.0, 1.0, 0.0)));
    const glm::dvec3 e2 = glm::cross(sun, e1);
    for (int k = 0; k < 8; ++k) {
      const double psi = 2.0 * kPi * k / 8;
      const glm::dvec3 away = std::cos(psi) * e1 + std::sin(psi) * e2;
      double previous_y = 0.0, previous_cie = 0.0;
      for (double gamma_deg = 15.0; gamma_deg >= 0.0; gamma_deg -= 0.25) {
        const double gamma = Rad(gamma_deg);
        const glm::dvec3 d = std::cos(gamma) * sun + std::sin(gamma) * away;
        const double y = PreethamSkyXyy(sky, d).luminance;
        const double cie = CieClearSkyLuminance(8.0, d, sun);
        if (gamma_deg < 15.0) {
          EXPECT_GT(y, previous_y) << "T " << t << " psi " << k << " gamma " << gamma_deg;
          EXPECT_GT(cie, previous_cie) << "psi " << k << " gamma " << gamma_deg;
        }
        previous_y = y, previous_cie = cie;
      }
    }
  }
}

// --- §9 row 20: CIE clear sky ----------------------------------------------------------------------------

TEST(CieClearSkyTest, RatioMatchesRow20) {
  const double ratio = CieClearSkyRatio(Rad(60.0), Rad(90.0), Rad(30.0));
  const double s011 = CieClearSkyRatio(Rad(60.0), Rad(90.0), Rad(30.0), CieClearSkyForm::kCieS011Type12);
  std::printf(
      "[measured] CIE clear L/Lz (theta_s=30, theta=60, gamma=90): %.7f (expected 0.518854); S 011 form "
      "%.7f\n",
      ratio, s011);
  EXPECT_NEAR(ratio, 0.518854, 1e-6);
  EXPECT_NEAR(s011, ratio, 1e-3 * ratio);
  EXPECT_EQ(CieClearSkyRatio(0.0, Rad(30.0), Rad(30.0)), 1.0);
  EXPECT_DOUBLE_EQ(CieClearSkyLuminance(12.5, 0.0, Rad(30.0), Rad(30.0)), 12.5);
  EXPECT_NEAR(CieClearSkyIndicatrix(kPi / 2, CieClearSkyForm::kCieS011Type12), 1.0, 1e-15);
  // The horizon is the limit from above, not a division by zero.
  EXPECT_EQ(CieClearSkyGradation(kPi / 2), 1.0);
  EXPECT_NEAR(CieClearSkyGradation(kPi / 2 - 1e-6), 1.0, 1e-12);
}

// --- Equirect layout -------------------------------------------------------------------------------------

void ExpectDirNear(const glm::dvec3& a, const glm::dvec3& b, double tolerance) {
  EXPECT_NEAR(a.x, b.x, tolerance);
  EXPECT_NEAR(a.y, b.y, tolerance);
  EXPECT_NEAR(a.z, b.z, tolerance);
}

TEST(SkyEquirectLayoutTest, AxesFollowImfEnvmap) {
  ExpectDirNear(EquirectDirection(0.5, 0.5), {0, 0, 1}, 1e-15);    // λ = 0, φ = 0: +Z
  ExpectDirNear(EquirectDirection(0.25, 0.5), {1, 0, 0}, 1e-15);   // λ = +π/2: +X
  ExpectDirNear(EquirectDirection(0.75, 0.5), {-1, 0, 0}, 1e-15);  // λ = −π/2: −X
  ExpectDirNear(EquirectDirection(0.0, 0.5), {0, 0, -1}, 1e-15);   // λ = +π: −Z
  ExpectDirNear(EquirectDirection(0.3, 0.0), {0, 1, 0}, 1e-15);    // top edge: +Y
  ExpectDirNear(EquirectDirection(0.3, 1.0), {0, -1, 0}, 1e-15);
  // ImfEnvmap's LatLongMap::direction for pixel position p in a W × H window is d(p.x/(W−1), p.y/(H−1)):
  // lat = −π(p.y/(H−1) − ½), lon = −2π(p.x/(W−1) − ½), (sin lon cos lat, sin lat, cos lon cos lat).
  const double w = 64, h = 32, px = 10, py = 7;
  const double lat = -kPi * (py / (h - 1) - 0.5), lon = -2 * kPi * (px / (w - 1) - 0.5);
  ExpectDirNear(EquirectDirection(px / (w - 1), py / (h - 1)),
                {std::sin(lon) * std::cos(lat), std::sin(lat), std::cos(lon) * std::cos(lat)}, 1e-15);
}

TEST(SkyEquirectLayoutTest, PixelDirectionPixelRoundTrips) {
  for (const glm::uvec2 size :
       {glm::uvec2(64, 32), glm::uvec2(37, 19), glm::uvec2(1, 1), glm::uvec2(512, 256)}) {
    for (uint32_t y = 0; y < size.y; ++y) {
      for (uint32_t x = 0; x < size.x; ++x) {
        const glm::uvec2 back = EquirectPixelOf(EquirectPixelDirection(x, y, size.x, size.y), size.x, size.y);
        ASSERT_EQ(back, glm::uvec2(x, y)) << size.x << "x" << size.y;
      }
    }
  }
}

TEST(SkyEquirectLayoutTest, DirectionPixelDirectionRoundTrips) {
  Random random(3);
  const uint32_t w = 128, h = 64;
  for (int i = 0; i < 20000; ++i) {
    const glm::dvec3 d = random.Direction();
    // Continuous: exact up to rounding.
    const glm::dvec2 uv = EquirectUv(d);
    ASSERT_GE(uv.x, 0.0);
    ASSERT_LE(uv.x, 1.0);
    ExpectDirNear(EquirectDirection(uv.x, uv.y), d, 1e-14);
    // Through a pixel: the pixel's centre is within the cell's half-extent in latitude and longitude.
    const glm::uvec2 pixel = EquirectPixelOf(d, w, h);
    const glm::dvec2 centre((pixel.x + 0.5) / w, (pixel.y + 0.5) / h);
    ASSERT_LE(std::abs(uv.x - centre.x), 0.5 / w + 1e-15);
    ASSERT_LE(std::abs(uv.y - centre.y), 0.5 / h + 1e-15);
    const glm::dvec3 again = EquirectPixelDirection(pixel.x, pixel.y, w, h);
    ASSERT_EQ(EquirectPixelOf(again, w, h), pixel);
  }
  // Seam and poles.
  EXPECT_EQ(EquirectUv({0.0, 0.0, -1.0}).x, 0.0);
  EXPECT_EQ(EquirectUv({-0.0, 0.0, -1.0}).x, 1.0);
  EXPECT_EQ(EquirectPixelOf({-0.0, 0.0, -1.0}, w, h).x, w - 1);
  EXPECT_EQ(EquirectUv({0.0, 1.0, 0.0}), glm::dvec2(0.5, 0.0));
  EXPECT_EQ(EquirectPixelOf({0.0, -1.0, 0.0}, w, h), glm::uvec2(w / 2, h - 1));
}

TEST(SkyEquirectLayoutTest, PixelSolidAnglesSumToTheSphere) {
  for (const glm::uvec2 size : {glm::uvec2(64, 32), glm::uvec2(37, 19), glm::uvec2(2048, 1024)}) {
    double sum = 0.0;
    for (uint32_t y = 0; y < size.y; ++y) sum += size.x * EquirectPixelSolidAngleSr(y, size.x, size.y);
    EXPECT_NEAR(sum, 4.0 * kPi, 1e-11);
  }
}

// --- Cube layout -----------------------------------------------------------------------------------------

TEST(SkyCubeLayoutTest, FaceCentresAndEdgesHaveTheDocumentedOrientation) {
  using raster::CubeFace;
  struct Case {
    CubeFace face;
    glm::dvec3 centre, right, top;  // directions at (½, ½), (1, ½), (½, 0)
  };
  const Case cases[] = {
      {CubeFace::kPositiveX, {1, 0, 0}, {0, 0, -1}, {0, 1, 0}},
      {CubeFace::kNegativeX, {-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
      {CubeFace::kPositiveY, {0, 1, 0}, {1, 0, 0}, {0, 0, -1}},
      {CubeFace::kNegativeY, {0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
      {CubeFace::kPositiveZ, {0, 0, 1}, {1, 0, 0}, {0, 1, 0}},
      {CubeFace::kNegativeZ, {0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
  };
  const double edge = 1.0 / std::sqrt(2.0);
  for (const Case& c : cases) {
    EXPECT_EQ(CubeFaceDirection(c.face, 0.5, 0.5), c.centre);
    EXPECT_EQ(CubePixelDirection(c.face, 2, 2, 5), c.centre);  // odd size: the middle texel is the axis
    ExpectDirNear(CubeFaceDirection(c.face, 1.0, 0.5), edge * (c.centre + c.right), 1e-15);
    ExpectDirNear(CubeFaceDirection(c.face, 0.5, 0.0), edge * (c.centre + c.top), 1e-15);
    // raster's texture unit agrees on face and (u, v).
    const glm::dvec3 d = CubeFaceDirection(c.face, 0.8, 0.3);
    const raster::CubeFaceCoord coord =
        raster::SelectCubeFace(static_cast<float>(d.x), static_cast<float>(d.y), static_cast<float>(d.z));
    EXPECT_EQ(coord.face, c.face);
    EXPECT_NEAR(coord.u, 0.8, 1e-6);
    EXPECT_NEAR(coord.v, 0.3, 1e-6);
  }
}

TEST(SkyCubeLayoutTest, EveryTexelSamplesBackThroughRastersFaceSelection) {
  const uint32_t n = 16;
  for (uint32_t f = 0; f < 6; ++f) {
    const auto face = static_cast<raster::CubeFace>(f);
    for (uint32_t y = 0; y < n; ++y) {
      for (uint32_t x = 0; x < n; ++x) {
        const glm::dvec3 d = CubePixelDirection(face, x, y, n);
        const raster::CubeFaceCoord c =
            raster::SelectCubeFace(static_cast<float>(d.x), static_cast<float>(d.y), static_cast<float>(d.z));
        ASSERT_EQ(c.face, face);
        ASSERT_EQ(static_cast<uint32_t>(c.u * n), x);
        ASSERT_EQ(static_cast<uint32_t>(c.v * n), y);
      }
    }
  }
}

TEST(SkyCubeLayoutTest, FacesCoverTheSphere) {
  // Every direction lands on a face point that gives it back; texel solid angles add up to 4π.
  Random random(11);
  for (int i = 0; i < 20000; ++i) {
    const glm::dvec3 d = random.Direction();
    const raster::CubeFaceCoord c =
        raster::SelectCubeFace(static_cast<float>(d.x), static_cast<float>(d.y), static_cast<float>(d.z));
    ExpectDirNear(CubeFaceDirection(c.face, c.u, c.v), d, 2e-6);
  }
  for (const uint32_t n : {1u, 7u, 64u}) {
    double face_sum = 0.0;
    for (uint32_t y = 0; y < n; ++y) {
      for (uint32_t x = 0; x < n; ++x) face_sum += CubePixelSolidAngleSr(x, y, n);
    }
    EXPECT_NEAR(6.0 * face_sum, 4.0 * kPi, 1e-12) << n;
  }
}

// --- Sun disk --------------------------------------------------------------------------------------------

TEST(SunDiskTest, SolidAngleAndLuminance) {
  for (const double r : {kSunMeanAngularRadiusRad, Rad(5.0), Rad(60.0)}) {
    // 1 − cos r loses ~5 digits to cancellation at the default radius (4e−12 relative here), hence 1e−10.
    EXPECT_NEAR(SunDiskSolidAngleSr(r), 2.0 * kPi * (1.0 - std::cos(r)), 1e-10 * SunDiskSolidAngleSr(r));
  }
  EXPECT_NEAR(kSunMeanAngularRadiusRad, 0.0046548, 1e-7);
  // 1.6 Gcd/m² over the default disk: about 109 klx at normal incidence.
  EXPECT_NEAR(kSunNoonLuminanceKcdM2 * SunDiskSolidAngleSr(kSunMeanAngularRadiusRad), 108.9, 0.1);
  EXPECT_DOUBLE_EQ(SunDiskLuminanceForNormalIlluminance(100.0, Rad(1.0)),
                   100.0 / SunDiskSolidAngleSr(Rad(1.0)));
  const SunDisk disk;
  const glm::dvec3 sun(0.0, 1.0, 0.0);
  EXPECT_EQ(SunDiskRgbKcdM2(disk, sun, sun), glm::dvec3(kSunNoonLuminanceKcdM2));
  EXPECT_EQ(SunDiskRgbKcdM2(disk, FromZenithAzimuth(1.01 * disk.angular_radius_rad, 0.3), sun),
            glm::dvec3(0.0));
  EXPECT_NE(SunDiskRgbKcdM2(disk, FromZenithAzimuth(0.99 * disk.angular_radius_rad, 0.3), sun),
            glm::dvec3(0.0));
  EXPECT_DOUBLE_EQ(Rec709Luminance(disk.rgb_tint), 1.0);
}

double IntegrateGreen(const SkyImageRgb32f& image) {
  double sum = 0.0;
  for (uint32_t y = 0; y < image.height_px; ++y) {
    for (uint32_t x = 0; x < image.width_px; ++x) {
      sum += image.rgb[(static_cast<size_t>(y) * image.width_px + x) * 3 + 1] *
             EquirectPixelSolidAngleSr(y, image.width_px, image.height_px);
    }
  }
  return sum;
}

double IntegrateGreen(const SkyCubeRgb32f& cube) {
  const uint32_t n = cube.face_size_px;
  double sum = 0.0;
  for (uint32_t f = 0; f < 6; ++f) {
    const std::span<const float> face = cube.Face(f);
    for (uint32_t y = 0; y < n; ++y) {
      for (uint32_t x = 0; x < n; ++x)
        sum += face[(size_t{y} * n + x) * 3 + 1] * CubePixelSolidAngleSr(x, y, n);
    }
  }
  return sum;
}

TEST(SunDiskTest, IntegratedSolidAngleOnMaps) {
  struct Case {
    const char* where;
    glm::dvec3 sun;
  };
  const Case suns[] = {
      {"45 deg elevation", FromZenithAzimuth(Rad(45.0), Rad(10.0))},
      {"on the equirect seam (-Z), low", FromZenithAzimuth(Rad(80.0), kPi)},
      {"at a cube corner", glm::dvec3(1.0, 1.0, 1.0)},
      {"on a cube edge", glm::dvec3(0.0, 1.0, -1.0)},
      {"near the zenith (pole)", FromZenithAzimuth(Rad(0.1), Rad(200.0))},
  };
  for (const double radius : {kSunMeanAngularRadiusRad, Rad(5.0)}) {
    SunDisk disk;
    disk.angular_radius_rad = radius;
    disk.luminance_kcd_m2 = 1.0;
    const double expected = 2.0 * kPi * (1.0 - std::cos(radius));
    for (const Case& c : suns) {
      for (const glm::uvec2 size : {glm::uvec2(64, 32), glm::uvec2(1024, 512)}) {
        SkyImageRgb32f image{size.x, size.y, std::vector<float>(size_t{size.x} * size.y * 3, 0.0f)};
        AddSunDiskEquirect(image, c.sun, disk, 1.0);
        const double got = IntegrateGreen(image);
        std::printf("[measured] disk r=%.4f deg equirect %ux%u %s: %.6e sr vs %.6e (rel %.1e)\n",
                    radius * 180 / kPi, size.x, size.y, c.where, got, expected, got / expected - 1.0);
        EXPECT_NEAR(got, expected, 1e-4 * expected) << c.where;
      }
      for (const uint32_t n : {8u, 128u}) {
        SkyCubeRgb32f cube{n, std::vector<float>(size_t{n} * n * 18, 0.0f)};
        AddSunDiskCube(cube, c.sun, disk, 1.0);
        const double got = IntegrateGreen(cube);
        std::printf("[measured] disk r=%.4f deg cube %u %s: %.6e sr vs %.6e (rel %.1e)\n", radius * 180 / kPi,
                    n, c.where, got, expected, got / expected - 1.0);
        EXPECT_NEAR(got, expected, 1e-4 * expected) << c.where;
      }
    }
  }
}

TEST(SunDiskTest, HiddenBelowTheHorizon) {
  SunDisk disk;
  disk.luminance_kcd_m2 = 1.0;
  SkyImageRgb32f image{256, 128, std::vector<float>(size_t{256} * 128 * 3, 0.0f)};
  AddSunDiskEquirect(image, FromZenithAzimuth(kPi / 2, 1.0), disk, 1.0);  // centred on the horizon
  const double half = 0.5 * SunDiskSolidAngleSr(disk.angular_radius_rad);
  EXPECT_NEAR(IntegrateGreen(image), half, 1e-4 * half);
  SkyImageRgb32f below{256, 128, std::vector<float>(size_t{256} * 128 * 3, 0.0f)};
  AddSunDiskEquirect(below, FromZenithAzimuth(Rad(95.0), 1.0), disk, 1.0);
  EXPECT_EQ(IntegrateGreen(below), 0.0);
}

// --- Sky maps --------------------------------------------------------------------------------------------

TEST(SkyMapTest, PixelsHoldTheSkyAtTheirCentreInSceneUnits) {
  SkyMapParams params;
  params.sun_direction = FromZenithAzimuth(Rad(50.0), Rad(120.0));
  params.ground_rgb_kcd_m2 = {0.5, 0.25, 0.125};
  const uint32_t w = 64, h = 32;
  const SkyImageRgb32f image = RenderSkyEquirect(params, w, h);
  ASSERT_EQ(image.rgb.size(), size_t{w} * h * 3);
  const PreethamSky sky = MakePreethamSky(params.turbidity, params.sun_direction);
  for (uint32_t y = 0; y < h; ++y) {
    for (uint32_t x = 0; x < w; ++x) {
      const glm::dvec3 d = EquirectPixelDirection(x, y, w, h);
      const glm::dvec3 expected = d.y < 0.0 ? params.ground_rgb_kcd_m2 * kSceneRadiancePerKcdM2
                                            : PreethamSkyRgbKcdM2(sky, d) * 1000.0;
      for (int c = 0; c < 3; ++c) {
        ASSERT_EQ(image.rgb[(size_t{y} * w + x) * 3 + c], static_cast<float>(expected[c])) << x << " " << y;
      }
    }
  }
  // Mirror symmetry of the whole map for a sun in the +Z azimuth: column x and W−1−x hold the same sky.
  params.sun_direction = FromZenithAzimuth(Rad(50.0), 0.0);
  const SkyImageRgb32f symmetric = RenderSkyEquirect(params, w, h);
  for (uint32_t y = 0; y < h / 2; ++y) {
    for (uint32_t x = 0; x < w; ++x) {
      for (int c = 0; c < 3; ++c) {
        const float a = symmetric.rgb[(size_t{y} * w + x) * 3 + c];
        const float b = symmetric.rgb[(size_t{y} * w + (w - 1 - x)) * 3 + c];
        ASSERT_NEAR(a, b, 1e-5f * a) << x << " " << y;
      }
    }
  }
}

TEST(SkyMapTest, CubeAndEquirectAgreeAndCieIsGrey) {
  SkyMapParams params;
  params.model = SkyModel::kCieClear;
  params.cie_zenith_luminance_kcd_m2 = 6.0;
  const SkyCubeRgb32f cube = RenderSkyCube(params, 8);
  const SkyEvaluator sky(params);
  for (uint32_t f = 0; f < 6; ++f) {
    for (uint32_t y = 0; y < 8; ++y) {
      for (uint32_t x = 0; x < 8; ++x) {
        const float* p = &cube.Face(f)[(size_t{y} * 8 + x) * 3];
        ASSERT_EQ(p[0], p[1]);
        ASSERT_EQ(p[1], p[2]);
        const glm::dvec3 d = CubePixelDirection(static_cast<raster::CubeFace>(f), x, y, 8);
        ASSERT_EQ(p[0], static_cast<float>(sky.RadianceRgb(d).x));
      }
    }
  }
  // Zenith texel of +Y (centre of an odd face) = L_z in scene units.
  const SkyCubeRgb32f odd = RenderSkyCube(params, 5);
  EXPECT_FLOAT_EQ(odd.Face(2)[(2 * 5 + 2) * 3], 6000.0f);
  EXPECT_EQ(odd.rgb.size(), size_t{6 * 5 * 5 * 3});
  EXPECT_EQ(odd.Face(5).data() + odd.Face(5).size(), odd.rgb.data() + odd.rgb.size());
  // Default CIE zenith luminance is Preetham's Y_z for the same turbidity and sun.
  params.cie_zenith_luminance_kcd_m2.reset();
  EXPECT_NEAR(SkyEvaluator(params).RadianceRgb({0, 1, 0}).x,
              1000.0 * PreethamZenithLuminanceKcdM2(3.0, Rad(45.0)), 1e-9);
}

TEST(SkyMapTest, SunDiskAddsItsIlluminanceToTheMap) {
  SkyMapParams params;
  params.sun_disk = SunDisk{};
  const SkyImageRgb32f with_sun = RenderSkyEquirect(params, 256, 128);
  params.sun_disk.reset();
  const SkyImageRgb32f without = RenderSkyEquirect(params, 256, 128);
  double added = 0.0;
  for (uint32_t y = 0; y < 128; ++y) {
    for (uint32_t x = 0; x < 256; ++x) {
      const size_t i = (size_t{y} * 256 + x) * 3 + 1;
      added +=
          (static_cast<double>(with_sun.rgb[i]) - without.rgb[i]) * EquirectPixelSolidAngleSr(y, 256, 128);
    }
  }
  const double expected = kSunNoonLuminanceKcdM2 * 1000.0 * SunDiskSolidAngleSr(kSunMeanAngularRadiusRad);
  std::printf("[measured] default sun disk in a 256x128 map: %.6e cd/m2*sr vs %.6e\n", added, expected);
  EXPECT_NEAR(added, expected, 1e-4 * expected);
}

}  // namespace
}  // namespace xs::shaders
