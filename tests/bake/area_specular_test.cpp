// Area-specular tables (bake/area_specular_tables.h) and their shader-side evaluation
// (shaders_cpp/math/area_specular.h): docs/evidence/halo3.md §9 rows 14, 15, 16, 17, 23; the texel-centre
// convention of §4.2/§4.3; determinism of the parallel bake; and a brute-force check of the whole path
// (table bake -> bilinear lookup -> local-frame rotation -> F0·ΣCλ + (1 − F0)·ΣDλ) against a direct
// integral of Halo's BRDF (cook_torrance.h, Schlick Fresnel) times an SH-reconstructed lighting environment.
#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include "bake/area_specular_frame_tables.h"
#include "bake/area_specular_tables.h"
#include "core/image_io.h"
#include "shaders_cpp/math/area_specular.h"
#include "shaders_cpp/math/cook_torrance.h"
#include "shaders_cpp/math/sh_basis.h"

namespace xs::bake {
namespace {

namespace sh = xs::shaders;
constexpr double kPi = std::numbers::pi;
constexpr double kDegree = kPi / 180.0;

// Quadrature for single entries (rows 14-16): the default 512 x 512. Measured convergence at m = 0.5,
// θ_v = 45° (C0, C7): 256² -> 0.9803602, 0.7784146; 512² -> 0.9803631, 0.7784322; 2048² -> 0.9803642,
// 0.7784378 (O(h²)), so 512² is within 6e-6 of the limit; docs/evidence/halo3.md §9 (1500 x 1500 (θ, φ), 5
// digits) prints 0.98037, 0.77844. Asserted: half the printed last digit plus 2e-5.
constexpr AreaSpecularQuadrature kEntryQuadrature{512, 512};
// Tables in the shader tests: 256² (error ≈ 2e-5 absolute per entry), to keep the runtime low.
constexpr AreaSpecularQuadrature kTestQuadrature{256, 256};

void ExpectPrinted(double actual, double printed, int decimals, const char* what, int i) {
  const double tolerance = 0.5 * std::pow(10.0, -decimals) + 2e-5;
  EXPECT_NEAR(actual, printed, tolerance) << what << "[" << i << "]";
}

// docs/evidence/halo3.md §9 prints RH-basis values; the tables are CS: elements 3 and 7 (and 1, 5, which are
// zero) flip.
void ExpectRowRh(const sh::ShCoefficients9& cs, const std::array<double, 9>& rh, int decimals,
                 const char* what) {
  const sh::ShCoefficients9 as_rh = sh::ShRhFromCs(cs);
  for (int i = 0; i < 9; ++i)
    ExpectPrinted(as_rh[static_cast<std::size_t>(i)], rh[static_cast<std::size_t>(i)], decimals, what, i);
}

TEST(AreaSpecularTables, EvidenceRow14RoughnessHalf) {
  // m = 0.5, θ_v = 0: C = (1.00699, 0, 1.23640, 0, 0, 0, 0.71421, 0, 0), D0 ≈ 4e-5.
  const AreaSpecularEntry e0 = IntegrateAreaSpecularEntry(0.5, 0.0, kEntryQuadrature);
  ExpectRowRh(e0.c, {1.00699, 0, 1.23640, 0, 0, 0, 0.71421, 0, 0}, 5, "C(0deg)");
  EXPECT_NEAR(e0.d[0], 4e-5, 0.5e-5);
  // θ_v = 45°, RH printed: C3 = −0.67692 and C7 = −0.77844 become positive in the CS basis.
  const AreaSpecularEntry e45 = IntegrateAreaSpecularEntry(0.5, std::sin(45.0 * kDegree), kEntryQuadrature);
  ExpectRowRh(e45.c, {0.98037, 0, 1.14983, -0.67692, 0, 0, 0.59397, -0.77844, 0.29536}, 5, "C(45deg)");
  ExpectRowRh(e45.d, {0.00503, 0, 0.00271, -0.00754, 0, 0, -0.00349, -0.00496, 0.00641}, 5, "D(45deg)");
  EXPECT_GT(e45.c[3], 0.6);
  EXPECT_GT(e45.c[7], 0.7);
}

TEST(AreaSpecularTables, EvidenceRow15RoughnessOne) {
  const AreaSpecularEntry e = IntegrateAreaSpecularEntry(1.0, std::sin(75.0 * kDegree), kEntryQuadrature);
  ExpectRowRh(e.c, {1.02260, 0, 1.09395, -0.68833, 0, 0, 0.38371, -0.65694, 0.27055}, 5, "C");
  ExpectRowRh(e.d, {0.04643, 0, 0.02430, -0.06913, 0, 0, -0.03206, -0.04308, 0.05795}, 5, "D");
}

TEST(AreaSpecularTables, EvidenceRow16WhiteFurnaceAlbedo) {
  const AreaSpecularEntry e = IntegrateAreaSpecularEntry(0.3, 0.0, kEntryQuadrature);
  ExpectPrinted(e.c[0] * 2.0 * std::sqrt(kPi), 3.98232, 5, "albedo", 0);
}

TEST(AreaSpecularTables, EvidenceRow17SymmetryZeros) {
  for (double m : {0.05, 0.2, 0.5, 1.0})
    for (double sin_v : {0.0, 0.3, 0.7, 0.95}) {
      const AreaSpecularEntry e = IntegrateAreaSpecularEntry(m, sin_v, {128, 128});
      for (std::size_t i : {1u, 4u, 5u}) {
        EXPECT_NEAR(e.c[i], 0.0, 1e-12) << "m " << m << " sin " << sin_v << " C" << i;
        EXPECT_NEAR(e.d[i], 0.0, 1e-12) << "m " << m << " sin " << sin_v << " D" << i;
      }
      if (sin_v == 0.0)
        for (std::size_t i : {3u, 7u, 8u}) {
          EXPECT_NEAR(e.c[i], 0.0, 1e-6) << "m " << m << " C" << i;
          EXPECT_NEAR(e.d[i], 0.0, 1e-6) << "m " << m << " D" << i;
        }
    }
}

TEST(AreaSpecularTables, TexelsHoldTheSamplePointsAndDScaled) {
  const AreaSpecularTableResolution resolution{4, 5};
  const AreaSpecularQuadrature quadrature{64, 64};
  const sh::AreaSpecularTables tables = BakeAreaSpecularTables(resolution, quadrature);
  ASSERT_TRUE(tables.Valid());
  for (int j = 0; j < 5; ++j)
    for (int i = 0; i < 4; ++i) {
      const double m = std::max((j + 0.5) / 5.0, 0.05);
      const AreaSpecularEntry e = IntegrateAreaSpecularEntry(m, i / 4.0, quadrature);
      const float* texel = tables.Texel(i, j);
      for (std::size_t s = 0; s < 6; ++s) {
        const auto index = static_cast<std::size_t>(sh::kAreaSpecularStoredIndices[s]);
        EXPECT_EQ(texel[s], static_cast<float>(e.c[index]));
        EXPECT_EQ(texel[s + 6], static_cast<float>(e.d[index] * 100.0));
      }
    }
}

TEST(AreaSpecularTables, BakeIndependentOfThreadCount) {
  const AreaSpecularTableResolution resolution{6, 7};
  const AreaSpecularQuadrature quadrature{48, 48};
  const sh::AreaSpecularTables parallel = BakeAreaSpecularTables(resolution, quadrature);
  sh::AreaSpecularTables serial;
  {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    serial = BakeAreaSpecularTables(resolution, quadrature);
  }
  EXPECT_EQ(parallel.texels, serial.texels);
}

std::vector<uint32_t> TexelBits(const sh::AreaSpecularTables& tables) {
  std::vector<uint32_t> bits;
  for (float f : tables.texels) bits.push_back(std::bit_cast<uint32_t>(f));
  return bits;
}

// The tables embedded at build time (bake/area_specular_frame_tables.h) against the integrator run here, bit
// for bit, at both frame resolutions; another resolution is integrated on the spot.
TEST(AreaSpecularFrameTables, EmbeddedTablesEqualAFreshBakeBitForBit) {
  for (const AreaSpecularTableResolution& resolution :
       {kAreaSpecularTalkResolution, kAreaSpecularDefaultResolution}) {
    ASSERT_TRUE(HasEmbeddedFrameAreaSpecularTables(resolution));
    const sh::AreaSpecularTables embedded = FrameAreaSpecularTables(resolution);
    const sh::AreaSpecularTables fresh = BakeAreaSpecularTables(resolution, kFrameAreaSpecularQuadrature);
    ASSERT_TRUE(embedded.Valid());
    EXPECT_EQ(embedded.view_count, fresh.view_count);
    EXPECT_EQ(embedded.roughness_count, fresh.roughness_count);
    EXPECT_EQ(TexelBits(embedded), TexelBits(fresh))
        << resolution.view_count << "x" << resolution.roughness_count;
  }
  const AreaSpecularTableResolution other{3, 2};
  EXPECT_FALSE(HasEmbeddedFrameAreaSpecularTables(other));
  EXPECT_EQ(TexelBits(FrameAreaSpecularTables(other)),
            TexelBits(BakeAreaSpecularTables(other, kFrameAreaSpecularQuadrature)));
}

TEST(AreaSpecularTables, ImagesAndExrRoundTrip) {
  const sh::AreaSpecularTables tables = BakeAreaSpecularTables({3, 2}, {32, 32});
  const std::array<core::ImageRgba32f, 3> images = AreaSpecularTableImages(tables);
  // c78d78 pixel (2, 1) = (C7, C8, 100·D7, 100·D8) of texel (2, 1).
  EXPECT_EQ(images[2].pixels[(1 * 3 + 2) * 4 + 0], tables.Texel(2, 1)[4]);
  EXPECT_EQ(images[2].pixels[(1 * 3 + 2) * 4 + 3], tables.Texel(2, 1)[11]);
  EXPECT_EQ(images[1].pixels[(1 * 3 + 2) * 4 + 0], tables.Texel(2, 1)[6]);
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "xs_area_specular_test";
  std::filesystem::create_directories(dir);
  const std::string prefix = (dir / "tables").string();
  ASSERT_TRUE(WriteAreaSpecularTablesExr(prefix, tables));
  const core::Expected<core::ImageRgba32f> back = core::ReadImage(prefix + "_cc0236.exr");
  ASSERT_TRUE(back);
  EXPECT_EQ(back.value().pixels, images[0].pixels);
  std::filesystem::remove_all(dir);
}

// --- Shader side
// --------------------------------------------------------------------------------------------

// A synthetic table whose texel (i, j) float k is 1000 j + 10 i + k.
sh::AreaSpecularTables SyntheticTables(int n, int m) {
  sh::AreaSpecularTables t;
  t.view_count = n;
  t.roughness_count = m;
  t.texels.resize(static_cast<std::size_t>(n * m * sh::kAreaSpecularFloatsPerTexel));
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < n; ++i)
      for (int k = 0; k < sh::kAreaSpecularFloatsPerTexel; ++k)
        t.Texel(i, j)[k] = static_cast<float>(1000 * j + 10 * i + k);
  return t;
}

TEST(AreaSpecularLookup, TexelCentresMatchTheShaderLookup) {
  const sh::AreaSpecularTables t = SyntheticTables(8, 16);
  for (int j = 1; j < 16; ++j)  // j = 0 is m = 1/32 < 0.05, clamped by the lookup
    for (int i = 0; i < 8; ++i) {
      const sh::AreaSpecularCoefficients c =
          sh::LookupAreaSpecular(t, static_cast<float>(i) / 8.0f, (static_cast<float>(j) + 0.5f) / 16.0f);
      EXPECT_FLOAT_EQ(c.c[0], static_cast<float>(1000 * j + 10 * i));
      EXPECT_FLOAT_EQ(c.c[8], static_cast<float>(1000 * j + 10 * i + 5));
      EXPECT_FLOAT_EQ(c.d[0], 0.01f * static_cast<float>(1000 * j + 10 * i + 6));
      EXPECT_FLOAT_EQ(c.d[7], 0.01f * static_cast<float>(1000 * j + 10 * i + 10));
      EXPECT_EQ(c.c[1], 0.0f);
      EXPECT_EQ(c.c[4], 0.0f);
      EXPECT_EQ(c.d[5], 0.0f);
    }
  // Halfway between views 2 and 3, roughness 5: bilinear.
  const sh::AreaSpecularCoefficients mid = sh::LookupAreaSpecular(t, 2.5f / 8.0f, 5.5f / 16.0f);
  EXPECT_FLOAT_EQ(mid.c[0], 5025.0f);
  // v = max(m, 0.05): m = 0 looks up v = 0.05, i.e. 0.3 of the way from texel 0 (1/32) to texel 1 (3/32).
  const sh::AreaSpecularCoefficients floor = sh::LookupAreaSpecular(t, 0.0f, 0.0f);
  EXPECT_NEAR(floor.c[0], 1000.0f * (0.05f * 16.0f - 0.5f), 1e-2f);
  // Beyond the last view texel (sin θ_v -> 1): clamp to the edge.
  EXPECT_FLOAT_EQ(sh::LookupAreaSpecular(t, 1.0f, 5.5f / 16.0f).c[0], 5070.0f);
}

TEST(AreaSpecularShader, RDotLRangeEvidenceRow23) {
  const glm::vec3 n(0, 0, 1);
  const glm::vec3 v = glm::normalize(glm::vec3(0.6f, 0.0f, 0.8f));
  const glm::vec3 r(-0.6f, 0.0f, 0.8f);
  EXPECT_NEAR(sh::AreaSpecularRDotL(r, n, v), 1.0f, 1e-6f);
  EXPECT_NEAR(sh::AreaSpecularRDotL(-r, n, v), 0.35f, 1e-6f);
  EXPECT_NEAR(sh::AreaSpecularRDotL(glm::vec3(0, 1, 0), n, v), 0.35f, 1e-6f);
}

// --- Brute force -------------------------------------------------------------------------------------------

// ∫_{N·L > 0} f(V, L) (N·L) Lighting(L) dω_L with Halo's BRDF (Schlick Fresnel, cook_torrance.h) and
// Lighting = Σ c_i y_i, by a (θ, φ) midpoint grid about N in a frame unrelated to Halo's local frame.
glm::dvec3 BruteForce(const sh::ShRgb9& lighting, const glm::vec3& n, const glm::vec3& v, float m,
                      const glm::vec3& f0) {
  const glm::dvec3 nd(n);
  const glm::dvec3 helper = std::fabs(nd.z) < 0.9 ? glm::dvec3(0, 0, 1) : glm::dvec3(1, 0, 0);
  const glm::dvec3 t1 = glm::normalize(glm::cross(helper, nd));
  const glm::dvec3 t2 = glm::cross(nd, t1);
  constexpr int kTheta = 1200, kPhi = 2400;
  const double dtheta = 0.5 * kPi / kTheta, dphi = 2.0 * kPi / kPhi;
  glm::dvec3 sum(0.0);
  for (int a = 0; a < kTheta; ++a) {
    const double theta = (a + 0.5) * dtheta;
    const double st = std::sin(theta), ct = std::cos(theta);
    glm::dvec3 row(0.0);
    for (int b = 0; b < kPhi; ++b) {
      const double phi = (b + 0.5) * dphi;
      const glm::dvec3 l = (st * std::cos(phi)) * t1 + (st * std::sin(phi)) * t2 + ct * nd;
      const glm::vec3 f = sh::CookTorranceBrdfHalo(n, v, glm::vec3(l), m, f0, sh::FresnelModel::kSchlick);
      row += glm::dvec3(f) * ct * sh::ShEvaluate<double>(lighting, l);
    }
    sum += row * st;
  }
  return sum * (dtheta * dphi);
}

// Some lighting: a sky-ish RGB set, positive everywhere on the sphere (a constant plus a directional light
// projected to order 2 and a weaker band 2), with all nine coefficients non-zero.
sh::ShRgb9 TestLighting() {
  sh::ShRgb9 c{};
  const glm::dvec3 d = glm::normalize(glm::dvec3(0.3, -0.5, 0.8));
  const sh::ShCoefficients9 y = sh::ShBasis9(d);
  for (std::size_t i = 0; i < 9; ++i) c[i] = glm::dvec3(1.5, 1.2, 0.9) * y[i];
  c[0] += glm::dvec3(1.0, 1.1, 1.4);
  c[4] += glm::dvec3(0.05, -0.03, 0.02);
  c[5] += glm::dvec3(-0.04, 0.02, 0.03);
  return c;
}

struct BruteCase {
  double m;
  double theta_v_degrees;
  glm::vec3 n;
  float view_azimuth;  // azimuth of V about N in the brute-force frame
};

glm::vec3 ViewAt(const glm::vec3& n, double theta_v, float azimuth) {
  const glm::vec3 helper = std::fabs(n.z) < 0.9f ? glm::vec3(0, 0, 1) : glm::vec3(1, 0, 0);
  const glm::vec3 t1 = glm::normalize(glm::cross(helper, n));
  const glm::vec3 t2 = glm::cross(n, t1);
  const auto s = static_cast<float>(std::sin(theta_v)), c = static_cast<float>(std::cos(theta_v));
  return glm::normalize(s * (std::cos(azimuth) * t1 + std::sin(azimuth) * t2) + c * n);
}

double MaxRelativeError(const glm::vec3& shader, const glm::dvec3& reference) {
  double worst = 0.0;
  for (int k = 0; k < 3; ++k)
    worst = std::max(worst, std::fabs(shader[k] - reference[k]) / std::fabs(reference[k]));
  return worst;
}

// At the table's own sample points (texel centres: m = (j + 0.5)/16, sin θ_v = i/16) the lookup returns the
// texel, so the comparison measures quadrature + float storage + the float rotation only.
// Measured (16 x 16 table, 256² quadrature; brute force 1200 x 2400 (θ, φ) midpoints): max relative error
// over RGB 3.4e-6, 2.5e-6, 7.5e-6, 8.1e-5 for the four cases below (the last, m ≈ 0.97 at θ_v ≈ 61°, is
// limited by the brute-force grid and float storage); asserted < 3e-4.
TEST(AreaSpecularShader, BruteForceAtTexelCentres) {
  const sh::AreaSpecularTables tables = BakeAreaSpecularTables({16, 16}, kTestQuadrature);
  const sh::ShRgb9 lighting = TestLighting();
  const sh::ShRgb9f lighting_f = sh::ShCast<float>(lighting);
  const glm::vec3 f0(0.04f, 0.5f, 0.9f);
  sh::AreaSpecularOptions options;
  options.apply_r_dot_l = false;
  const BruteCase cases[] = {
      {4.5 / 16.0, std::asin(8.0 / 16.0) / kDegree, glm::vec3(0, 0, 1), 0.7f},
      {9.5 / 16.0, std::asin(12.0 / 16.0) / kDegree, glm::normalize(glm::vec3(0.4f, -0.3f, 0.8f)), 2.1f},
      {6.5 / 16.0, 0.0, glm::normalize(glm::vec3(-0.5f, 0.6f, 0.2f)), 0.0f},
      {15.5 / 16.0, std::asin(14.0 / 16.0) / kDegree, glm::normalize(glm::vec3(0.1f, 0.9f, -0.3f)), 4.0f},
  };
  for (const BruteCase& bc : cases) {
    const glm::vec3 v = ViewAt(bc.n, bc.theta_v_degrees * kDegree, bc.view_azimuth);
    const auto m = static_cast<float>(bc.m);
    const glm::vec3 shader = sh::AreaSpecularRadiance(tables, lighting_f, bc.n, v, m, f0, options);
    const glm::dvec3 reference = BruteForce(lighting, bc.n, v, m, f0);
    const double error = MaxRelativeError(shader, reference);
    std::printf("texel centre m=%.4f theta_v=%.2f: max rel error %.2e\n", bc.m, bc.theta_v_degrees, error);
    EXPECT_LT(error, 3e-4) << "m " << bc.m << " theta_v " << bc.theta_v_degrees;
  }
}

// Between texel centres the bilinear interpolation of a 16 x 16 table dominates. Measured max relative
// error over RGB: 4.2e-4 at m = 0.4, θ_v = 40°; 1.7e-2 at m = 0.75, θ_v = 65° (the tables are steep in
// sin θ_v near grazing, 1/N·V); asserted < 3e-2.
TEST(AreaSpecularShader, BruteForceBetweenTexels) {
  const sh::AreaSpecularTables tables = BakeAreaSpecularTables({16, 16}, kTestQuadrature);
  const sh::ShRgb9 lighting = TestLighting();
  const sh::ShRgb9f lighting_f = sh::ShCast<float>(lighting);
  const glm::vec3 f0(0.04f, 0.3f, 0.9f);
  sh::AreaSpecularOptions options;
  options.apply_r_dot_l = false;
  const BruteCase cases[] = {
      {0.4, 40.0, glm::normalize(glm::vec3(0.2f, 0.1f, 0.9f)), 1.0f},
      {0.75, 65.0, glm::normalize(glm::vec3(-0.3f, 0.5f, 0.6f)), 3.0f},
  };
  for (const BruteCase& bc : cases) {
    const glm::vec3 v = ViewAt(bc.n, bc.theta_v_degrees * kDegree, bc.view_azimuth);
    const auto m = static_cast<float>(bc.m);
    const glm::vec3 shader = sh::AreaSpecularRadiance(tables, lighting_f, bc.n, v, m, f0, options);
    const glm::dvec3 reference = BruteForce(lighting, bc.n, v, m, f0);
    const double error = MaxRelativeError(shader, reference);
    std::printf("between texels m=%.4f theta_v=%.2f: max rel error %.2e\n", bc.m, bc.theta_v_degrees, error);
    EXPECT_LT(error, 3e-2) << "m " << bc.m << " theta_v " << bc.theta_v_degrees;
  }
}

// r·l scales λ1…λ8 only: constant lighting is unaffected; otherwise the result is the unscaled evaluation of
// the manually scaled lighting.
TEST(AreaSpecularShader, RDotLScalesOnlyTheDirectionalPart) {
  const sh::AreaSpecularTables tables = BakeAreaSpecularTables({8, 8}, {64, 64});
  const glm::vec3 n = glm::normalize(glm::vec3(0.1f, 0.2f, 0.9f));
  const glm::vec3 v = ViewAt(n, 50.0 * kDegree, 0.3f);
  const glm::vec3 f0(0.04f);
  sh::AreaSpecularOptions on;
  on.dominant_light = glm::normalize(glm::vec3(0.0f, 1.0f, 0.3f));
  sh::AreaSpecularOptions off;
  off.apply_r_dot_l = false;
  sh::ShRgb9f constant{};
  constant[0] = glm::vec3(2.0f);
  const glm::vec3 a = sh::AreaSpecularRadiance(tables, constant, n, v, 0.4f, f0, on);
  const glm::vec3 b = sh::AreaSpecularRadiance(tables, constant, n, v, 0.4f, f0, off);
  EXPECT_EQ(a, b);
  const sh::ShRgb9f lighting = sh::ShCast<float>(TestLighting());
  const float k = sh::AreaSpecularRDotL(on.dominant_light, n, v);
  EXPECT_GE(k, 0.35f);
  EXPECT_LE(k, 1.0f);
  sh::ShRgb9f scaled = lighting;
  for (std::size_t i = 1; i < 9; ++i) scaled[i] *= k;
  const glm::vec3 with = sh::AreaSpecularRadiance(tables, lighting, n, v, 0.4f, f0, on);
  const glm::vec3 manual = sh::AreaSpecularRadiance(tables, scaled, n, v, 0.4f, f0, off);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(with[c], manual[c], 1e-5f * std::fabs(manual[c]) + 1e-7f);
}

// Interpolation error of the talk's 16 roughness x 8 view resolution and of the 32 x 32 default, at points
// between texel centres (bakes: 256² quadrature for 16 x 8, 128² for 32 x 32). Measured max relative error
// over RGB, talk / default: m = 0.4, θ_v = 40°: 7.3e-4 / 2.6e-4; m = 0.75, θ_v = 67°: 7.8e-2 / 6.1e-3 (near
// grazing the tables are steep in sin θ_v and 8 views are coarse); m = 0.2, θ_v = 20°: 1.6e-4 / 8.5e-5.
// Asserted: talk < 0.12, default < 1.5e-2.
TEST(AreaSpecularShader, BruteForceResolutions) {
  const sh::ShRgb9 lighting = TestLighting();
  const sh::ShRgb9f lighting_f = sh::ShCast<float>(lighting);
  const glm::vec3 f0(0.04f, 0.3f, 0.9f);
  sh::AreaSpecularOptions options;
  options.apply_r_dot_l = false;
  const sh::AreaSpecularTables talk = BakeAreaSpecularTables(kAreaSpecularTalkResolution, kTestQuadrature);
  EXPECT_EQ(talk.view_count, 8);
  EXPECT_EQ(talk.roughness_count, 16);
  const sh::AreaSpecularTables fine = BakeAreaSpecularTables(kAreaSpecularDefaultResolution, {128, 128});
  const BruteCase cases[] = {
      {0.4, 40.0, glm::normalize(glm::vec3(0.2f, 0.1f, 0.9f)), 1.0f},
      {0.75, 67.0, glm::normalize(glm::vec3(-0.3f, 0.5f, 0.6f)), 3.0f},
      {0.2, 20.0, glm::normalize(glm::vec3(0.5f, 0.5f, 0.5f)), 5.0f},
  };
  for (const BruteCase& bc : cases) {
    const glm::vec3 v = ViewAt(bc.n, bc.theta_v_degrees * kDegree, bc.view_azimuth);
    const auto m = static_cast<float>(bc.m);
    const glm::dvec3 reference = BruteForce(lighting, bc.n, v, m, f0);
    const double e_talk =
        MaxRelativeError(sh::AreaSpecularRadiance(talk, lighting_f, bc.n, v, m, f0, options), reference);
    const double e_fine =
        MaxRelativeError(sh::AreaSpecularRadiance(fine, lighting_f, bc.n, v, m, f0, options), reference);
    std::printf("m=%.2f theta_v=%.0f: talk 16x8 %.2e, default 32x32 %.2e\n", bc.m, bc.theta_v_degrees, e_talk,
                e_fine);
    EXPECT_LT(e_talk, 0.12) << "m " << bc.m << " theta_v " << bc.theta_v_degrees;
    EXPECT_LT(e_fine, 1.5e-2) << "m " << bc.m << " theta_v " << bc.theta_v_degrees;
  }
}
}  // namespace
}  // namespace xs::bake
