// Cook-Torrance as Halo ships it (shaders_cpp/cook_torrance.h) and punctual lights (punctual_light.h):
// docs/evidence/halo3.md §9 rows 12, 13, 16, 18; Helmholtz reciprocity; the white-furnace bound rho <= 4.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "shaders_cpp/cook_torrance.h"
#include "shaders_cpp/punctual_light.h"

namespace xs::shaders {
namespace {

constexpr double kPi = std::numbers::pi;

// A value printed with `decimals` digits in an evidence table: half a unit of the last digit, plus the
// 1e-6 relative tolerance of docs/evidence/halo3.md §9 for closed forms.
void ExpectTable(double actual, double printed, int decimals) {
  const double tolerance = 0.5 * std::pow(10.0, -decimals) + 1e-6 * std::fabs(printed);
  EXPECT_NEAR(actual, printed, tolerance);
}

// The dielectric Fresnel from F0 in double, transcribed from docs/evidence/halo3.md §4.1 (the float code's
// reference).
double ReferenceFresnel(double f0, double c) {
  const double s = std::sqrt(f0);
  const double n = (1.0 + s) / (1.0 - s);
  const double g = std::sqrt(n * n + c * c - 1.0);
  const double a = (g - c) / (g + c);
  const double b = (c * (g + c) - 1.0) / (c * (g - c) + 1.0);
  return 0.5 * a * a * (1.0 + b * b);
}

glm::vec3 ViewAt(double theta_v) {
  return {static_cast<float>(std::sin(theta_v)), 0.0f, static_cast<float>(std::cos(theta_v))};
}

const glm::vec3 kNormal{0.0f, 0.0f, 1.0f};
const glm::vec3 kWhite{1.0f, 1.0f, 1.0f};

// The BRDF with F = 1 exactly (Schlick with F0 = 1), green channel.
double BrdfF1(const glm::vec3& v, const glm::vec3& l, float m) {
  return CookTorranceBrdfHalo(kNormal, v, l, m, kWhite, FresnelModel::kSchlick).y;
}

// rho(V) = integral over the upper hemisphere of L of f (N.L) dw_L: midpoint rule in (theta_l, phi_l).
double AlbedoOverL(float m, double theta_v, int n_theta, int n_phi) {
  const glm::vec3 v = ViewAt(theta_v);
  const double d_theta = 0.5 * kPi / n_theta;
  const double d_phi = 2.0 * kPi / n_phi;
  double sum = 0.0;
  for (int i = 0; i < n_theta; ++i) {
    const double theta = (i + 0.5) * d_theta;
    for (int j = 0; j < n_phi; ++j) {
      const double phi = (j + 0.5) * d_phi;
      const glm::vec3 l(static_cast<float>(std::sin(theta) * std::cos(phi)),
                        static_cast<float>(std::sin(theta) * std::sin(phi)),
                        static_cast<float>(std::cos(theta)));
      sum += BrdfF1(v, l, m) * std::cos(theta) * std::sin(theta);
    }
  }
  return sum * d_theta * d_phi;
}

// The half-vector parametrisation H(theta_h, phi) with theta_h = atan(m s), s in [0, 8] (D ~ exp(-s^2)), so
// that the lobe is resolved for any m. Calls visit(h, weight) with weight = dw_H.
template <typename Visit>
void ForEachHalfVector(float m, int n_s, int n_phi, Visit&& visit) {
  const double mc = static_cast<double>(ClampBeckmannRoughness(m));
  const double s_max = 8.0;
  const double d_s = s_max / n_s;
  const double d_phi = 2.0 * kPi / n_phi;
  for (int i = 0; i < n_s; ++i) {
    const double s = (i + 0.5) * d_s;
    const double theta = std::atan(mc * s);
    const double d_theta = mc / (1.0 + mc * mc * s * s) * d_s;
    for (int j = 0; j < n_phi; ++j) {
      const double phi = (j + 0.5) * d_phi;
      const glm::dvec3 h(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
      visit(h, std::sin(theta) * d_theta * d_phi);
    }
  }
}

// rho(V) in H space: dw_L = 4 (V.H) dw_H.
double AlbedoOverH(float m, double theta_v, int n_s, int n_phi) {
  const glm::dvec3 v(std::sin(theta_v), 0.0, std::cos(theta_v));
  double sum = 0.0;
  ForEachHalfVector(m, n_s, n_phi, [&](const glm::dvec3& h, double weight) {
    const double v_dot_h = glm::dot(v, h);
    if (v_dot_h <= 0.0) return;
    const glm::dvec3 l = 2.0 * v_dot_h * h - v;
    if (l.z <= 0.0) return;
    sum += BrdfF1(glm::vec3(v), glm::vec3(glm::normalize(l)), m) * l.z * 4.0 * v_dot_h * weight;
  });
  return sum;
}

// Fresnel: docs/evidence/halo3.md §9 row 12.
TEST(CookTorranceTest, DielectricFresnelFromF0MatchesRow12) {
  const double c[] = {1.0, 0.5, 0.2};
  const double exact[] = {0.040000, 0.089187, 0.338894};
  const double schlick[] = {0.04, 0.07, 0.354573};
  for (int i = 0; i < 3; ++i) {
    const float fresnel = FresnelDielectricFromF0(0.04f, static_cast<float>(c[i]));
    ExpectTable(fresnel, exact[i], 6);
    EXPECT_NEAR(fresnel, ReferenceFresnel(0.04, c[i]), 1e-6 * ReferenceFresnel(0.04, c[i]));
    ExpectTable(FresnelSchlick(0.04f, static_cast<float>(c[i])), schlick[i], 6);
  }
  std::printf("row 12: F(0.04; 1, 0.5, 0.2) = %.7f %.7f %.7f (Schlick %.7f %.7f %.7f)\n",
              FresnelDielectricFromF0(0.04f, 1.0f), FresnelDielectricFromF0(0.04f, 0.5f),
              FresnelDielectricFromF0(0.04f, 0.2f), FresnelSchlick(0.04f, 1.0f), FresnelSchlick(0.04f, 0.5f),
              FresnelSchlick(0.04f, 0.2f));
}

TEST(CookTorranceTest, FresnelLimitsAndModels) {
  for (float f0 : {0.02f, 0.04f, 0.5f, 0.9f}) {
    EXPECT_NEAR(FresnelDielectricFromF0(f0, 1.0f), f0, 2e-6f * f0) << f0;
    EXPECT_NEAR(FresnelDielectricFromF0(f0, 0.0f), 1.0f, 1e-6f) << f0;
    EXPECT_NEAR(FresnelDielectricFromF0(f0, -0.5f), 1.0f, 1e-6f) << "clamped to c = 0";
  }
  EXPECT_EQ(FresnelDielectricFromF0(0.0f, 0.0f), 0.0f);
  EXPECT_EQ(FresnelDielectricFromF0(0.0f, 0.7f), 0.0f);
  EXPECT_FLOAT_EQ(IorFromF0(0.04f), 1.5f);
  EXPECT_EQ(IorFromF0(5.0f), IorFromF0(kFresnelMaxF0));
  const glm::vec3 f0(0.04f, 0.5f, 0.9f);
  const glm::vec3 exact = Fresnel(f0, 0.3f, FresnelModel::kDielectricFromF0);
  const glm::vec3 schlick = Fresnel(f0, 0.3f, FresnelModel::kSchlick);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(exact[i], FresnelDielectricFromF0(f0[i], 0.3f));
    EXPECT_EQ(schlick[i], FresnelSchlick(f0[i], 0.3f));
  }
}

TEST(CookTorranceTest, BeckmannWithoutPiAndRoughnessFloor) {
  EXPECT_FLOAT_EQ(BeckmannDistributionHalo(1.0f, 0.5f), 4.0f);
  EXPECT_EQ(BeckmannDistributionHalo(1.0f, 0.01f), BeckmannDistributionHalo(1.0f, 0.05f));
  EXPECT_FLOAT_EQ(BeckmannDistributionHalo(1.0f, 0.0f), 400.0f);
  EXPECT_FLOAT_EQ(BeckmannDistributionHalo(1.0f, std::nanf("")), 400.0f);
  EXPECT_EQ(BeckmannDistributionHalo(0.0f, 0.5f), 0.0f);
  EXPECT_EQ(BeckmannDistributionHalo(-0.5f, 0.5f), 0.0f);
  // exp(-tan^2 a / m^2) / (m^2 cos^4 a) at a = 30 degrees, m = 0.4.
  const double c = std::cos(kPi / 6.0);
  const double tan2 = 1.0 / 3.0;
  EXPECT_NEAR(BeckmannDistributionHalo(static_cast<float>(c), 0.4f),
              std::exp(-tan2 / 0.16) / (0.16 * c * c * c * c), 1e-5);
  // The integral of D cos a over the hemisphere is pi (Halo drops the 1/pi).
  for (float m : {0.05f, 0.3f, 1.0f}) {
    double integral = 0.0;
    ForEachHalfVector(m, 4000, 1, [&](const glm::dvec3& h, double weight) {
      integral += BeckmannDistributionHalo(static_cast<float>(h.z), m) * h.z * weight;
    });
    EXPECT_NEAR(integral, kPi, 1e-4) << m;
  }
}

TEST(CookTorranceTest, GeometryTerm) {
  EXPECT_EQ(CookTorranceGeometry(1.0f, 1.0f, 1.0f, 1.0f), 1.0f);
  EXPECT_FLOAT_EQ(CookTorranceGeometry(0.9f, 0.3f, 0.6f, 0.8f), 2.0f * 0.9f * 0.3f / 0.8f);
  EXPECT_FLOAT_EQ(CookTorranceGeometry(0.9f, 0.6f, 0.2f, 0.8f), 2.0f * 0.9f * 0.2f / 0.8f);
  EXPECT_EQ(CookTorranceGeometry(0.9f, 0.3f, 0.6f, 0.0f), 0.0f);
}

// docs/evidence/halo3.md §9 row 13: F0/(pi m^2) at N = V = L; the mirrored 45-degree pair.
TEST(CookTorranceTest, SpecularPerUnitLightMatchesRow13) {
  const glm::vec3 f0(0.04f);
  const glm::vec3 at_normal = CookTorranceSpecularPerUnitLight(kNormal, kNormal, kNormal, 0.5f, f0, 1.0f);
  const double s = std::sqrt(0.5);
  const glm::vec3 v(static_cast<float>(s), 0.0f, static_cast<float>(s));
  const glm::vec3 l(static_cast<float>(-s), 0.0f, static_cast<float>(s));
  const glm::vec3 mirrored = CookTorranceSpecularPerUnitLight(kNormal, v, l, 0.3f, f0, l.z);
  for (int i = 0; i < 3; ++i) {
    ExpectTable(at_normal[i], 0.0509296, 7);
    ExpectTable(mirrored[i], 0.251288, 6);
  }
  std::printf("row 13: %.7f (expected 0.0509296), %.7f (expected 0.251288)\n", at_normal.x, mirrored.x);
  // Per unit light = BRDF * N.L.
  const glm::vec3 brdf = CookTorranceBrdfHalo(kNormal, v, l, 0.3f, f0);
  EXPECT_NEAR(brdf.x * l.z, mirrored.x, 1e-6f * mirrored.x);
}

TEST(CookTorranceTest, ZeroBelowHorizonAndVertexClamp) {
  const glm::vec3 f0(0.04f, 0.5f, 0.9f);
  const glm::vec3 below(0.0f, 0.6f, -0.8f);
  const glm::vec3 above(0.0f, -0.6f, 0.8f);
  EXPECT_EQ(CookTorranceSpecularPerUnitLight(kNormal, above, below, 0.3f, f0, 0.5f), glm::vec3(0.0f));
  EXPECT_EQ(CookTorranceSpecularPerUnitLight(kNormal, below, above, 0.3f, f0, 0.5f), glm::vec3(0.0f));
  EXPECT_EQ(CookTorranceBrdfHalo(kNormal, below, above, 0.3f, f0), glm::vec3(0.0f));
  // At N = V = L with m = 0.05: F0 * 400 / pi, clamped per channel to vertex N.L + 1.
  const glm::vec3 unclamped = CookTorranceSpecularPerUnitLight(kNormal, kNormal, kNormal, 0.05f, f0, 1.0f,
                                                               {FresnelModel::kDielectricFromF0, false});
  EXPECT_NEAR(unclamped.y, 0.5 * 400.0 / kPi, 1e-5 * 0.5 * 400.0 / kPi);
  const glm::vec3 clamped = CookTorranceSpecularPerUnitLight(kNormal, kNormal, kNormal, 0.05f, f0, 0.25f);
  EXPECT_EQ(clamped, glm::vec3(1.25f));  // every channel (5.09, 63.7, 115) is above 0.25 + 1
  const glm::vec3 loose = CookTorranceSpecularPerUnitLight(kNormal, kNormal, kNormal, 0.5f, f0, 1.0f);
  EXPECT_NEAR(loose.x, 0.04 * 4.0 / kPi, 1e-7);  // below vertex N.L + 1 = 2: the clamp does not bind
  EXPECT_NEAR(loose.z, 0.9 * 4.0 / kPi, 1e-6);
}

// docs/evidence/halo3.md §9 row 16: directional albedo with F = 1 under constant radiance, m = 0.3, theta_v =
// 0.
TEST(CookTorranceTest, DirectionalAlbedoMatchesRow16) {
  const double over_l = AlbedoOverL(0.3f, 0.0, 3000, 64);
  const double over_h = AlbedoOverH(0.3f, 0.0, 3000, 64);
  std::printf("row 16: albedo(m = 0.3, theta_v = 0) = %.6f over L, %.6f over H (expected 3.98232)\n", over_l,
              over_h);
  EXPECT_NEAR(over_l, 3.98232, 1e-3 * 3.98232);
  EXPECT_NEAR(over_h, 3.98232, 1e-3 * 3.98232);
}

// Helmholtz reciprocity f(V, L) = f(L, V) over random pairs, roughness and F0, both Fresnel models. H is the
// same bits both ways (v + l = l + v), but it carries the rounding of v + l, an absolute error of about
// 2^-24 in a vector of length |v + l| = 2 V.H, so the computed h is off the true half-vector by ~2^-24 / (2
// V.H). (v - l).h, which is 0 exactly, then comes out ~2^-24 / V.H instead, i.e. V.H and L.H differ by a
// relative ~2^-24 / (V.H)^2, and G and F inherit that. The tolerance is 4e-6 (a few ulp through F and G) +
// 2e-7 / (V.H)^2 (~3.4x the estimate).
TEST(CookTorranceTest, HelmholtzReciprocity) {
  std::mt19937 rng(20080225u);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  auto random_upper = [&]() {
    const float z = unit(rng);
    const float phi = 6.2831853f * unit(rng);
    const float r = std::sqrt(1.0f - z * z);
    return glm::vec3(r * std::cos(phi), r * std::sin(phi), z);
  };
  double worst = 0.0;
  double worst_over_tolerance = 0.0;
  int compared = 0;
  for (int i = 0; i < 20000; ++i) {
    const glm::vec3 v = random_upper();
    const glm::vec3 l = random_upper();
    const float m = 0.02f + unit(rng);
    const glm::vec3 f0(unit(rng), unit(rng), 0.02f + 0.1f * unit(rng));
    const FresnelModel model = (i & 1) ? FresnelModel::kSchlick : FresnelModel::kDielectricFromF0;
    const glm::vec3 forward = CookTorranceBrdfHalo(kNormal, v, l, m, f0, model);
    const glm::vec3 backward = CookTorranceBrdfHalo(kNormal, l, v, m, f0, model);
    const glm::dvec3 vd(v), ld(l);
    const double v_dot_h = std::sqrt(std::max(0.5 * (1.0 + glm::dot(vd, ld)), 0.0));
    const double tolerance = 4e-6 + 2e-7 / std::max(v_dot_h * v_dot_h, 1e-6);
    for (int c = 0; c < 3; ++c) {
      if (forward[c] == 0.0f && backward[c] == 0.0f) continue;
      const double scale = std::max(std::fabs(static_cast<double>(forward[c])), 1e-30);
      const double relative = std::fabs(static_cast<double>(forward[c]) - backward[c]) / scale;
      worst = std::max(worst, relative);
      worst_over_tolerance = std::max(worst_over_tolerance, relative / tolerance);
      ++compared;
      ASSERT_LE(relative, tolerance) << "v = (" << v.x << ", " << v.y << ", " << v.z << "), l = (" << l.x
                                     << ", " << l.y << ", " << l.z << "), m = " << m << ", channel " << c;
    }
  }
  std::printf("reciprocity: %d values, worst relative difference %.3g (%.2f of its tolerance)\n", compared,
              worst, worst_over_tolerance);
  EXPECT_GT(compared, 50000);
}

// The V-cavity identity behind the bound: integral of D_n G1(V, H) (V.H)+ dw_H = N.V.
TEST(CookTorranceTest, VCavityProjectedAreaIdentity) {
  for (float m : {0.1f, 0.5f, 1.0f}) {
    for (double theta_v : {0.0, 0.7, 1.3, 1.5}) {
      const glm::dvec3 v(std::sin(theta_v), 0.0, std::cos(theta_v));
      double sum = 0.0;
      ForEachHalfVector(m, 1500, 256, [&](const glm::dvec3& h, double weight) {
        const double v_dot_h = glm::dot(v, h);
        if (v_dot_h <= 0.0) return;
        const double g1 = std::min(1.0, 2.0 * h.z * v.z / v_dot_h);
        sum += BeckmannDistributionHalo(static_cast<float>(h.z), m) / kPi * g1 * v_dot_h * weight;
      });
      EXPECT_NEAR(sum / v.z, 1.0, 2e-3) << "m = " << m << ", theta_v = " << theta_v;
    }
  }
}

// White furnace: with F = 1, rho(V) <= 4 (cook_torrance.h), and it approaches 4 for smooth surfaces. The
// H-space midpoint rule overestimates by O(1/n_s^2): ~6e-5 at n_s = 600, ~1.5e-5 at 1200, ~4e-6 at 2400 (the
// same in a double transcription of the BRDF), and binary32 shading adds up to ~5e-6 relative at m = 0.05, so
// the slack is 2e-5 relative at n_s = 1200.
TEST(CookTorranceTest, WhiteFurnaceBound) {
  double highest = 0.0;
  for (float m : {0.05f, 0.1f, 0.2f, 0.3f, 0.5f, 0.7f, 1.0f}) {
    for (double degrees : {0.0, 15.0, 30.0, 45.0, 60.0, 75.0, 85.0, 89.0}) {
      const double rho = AlbedoOverH(m, degrees * kPi / 180.0, 1200, 256);
      highest = std::max(highest, rho);
      EXPECT_LE(rho, 4.0 * (1.0 + 2e-5)) << "m = " << m << ", theta_v = " << degrees;
      EXPECT_GT(rho, 0.0);
    }
  }
  const double smooth = AlbedoOverH(0.05f, 0.0, 2000, 64);
  std::printf("white furnace: max rho = %.5f (bound 4), rho(m = 0.05, theta_v = 0) = %.5f\n", highest,
              smooth);
  EXPECT_GT(smooth, 3.99);
}

// docs/evidence/halo3.md §9 row 18.
TEST(CookTorranceTest, SimpleLightPowerMatchesRow18) {
  ExpectTable(SimpleLightSpecularPower(0.1f), 42.98525, 5);
  ExpectTable(SimpleLightSpecularPower(0.3f), 3.84539, 5);
  ExpectTable(SimpleLightSpecularPower(0.5f), 1.25162, 5);
  ExpectTable(SimpleLightSpecularPower(1.0f), 0.27291, 5);
  EXPECT_EQ(SimpleLightSpecularPower(0.0f), SimpleLightSpecularPower(kBeckmannMinRoughness));
  std::printf("row 18: p = %.5f %.5f %.5f %.5f\n", SimpleLightSpecularPower(0.1f),
              SimpleLightSpecularPower(0.3f), SimpleLightSpecularPower(0.5f), SimpleLightSpecularPower(1.0f));
}

TEST(PunctualLightTest, DistanceLaws) {
  EXPECT_FLOAT_EQ(InverseSquareAttenuation(2.0f), 0.25f);
  EXPECT_FLOAT_EQ(InverseSquareAttenuation(0.0f), 1.0f / kMinLightDistanceSquared);
  EXPECT_EQ(RangeWindow(3.0f, 0.0f), 1.0f);
  EXPECT_EQ(RangeWindow(0.0f, 5.0f), 1.0f);
  EXPECT_EQ(RangeWindow(5.0f, 5.0f), 0.0f);
  EXPECT_EQ(RangeWindow(7.0f, 5.0f), 0.0f);
  EXPECT_FLOAT_EQ(RangeWindow(2.5f, 5.0f), 1.0f - 0.0625f);
  EXPECT_FLOAT_EQ(DistanceAttenuationFactor(2.5f, 5.0f, DistanceAttenuation::kInverseSquare), 0.16f);
  EXPECT_FLOAT_EQ(DistanceAttenuationFactor(2.5f, 5.0f, DistanceAttenuation::kInverseSquareRangeWindow),
                  0.16f * 0.9375f);
  EXPECT_FLOAT_EQ(DistanceAttenuationFactor(2.5f, 0.0f, DistanceAttenuation::kInverseSquareRangeWindow),
                  0.16f);
}

TEST(PunctualLightTest, SpotCone) {
  const float cos_inner = std::cos(0.2f);
  const float cos_outer = std::cos(0.5f);
  EXPECT_EQ(SpotConeAttenuation(1.0f, cos_inner, cos_outer), 1.0f);
  EXPECT_EQ(SpotConeAttenuation(cos_inner, cos_inner, cos_outer), 1.0f);
  EXPECT_EQ(SpotConeAttenuation(cos_outer, cos_inner, cos_outer), 0.0f);
  EXPECT_EQ(SpotConeAttenuation(0.0f, cos_inner, cos_outer), 0.0f);
  const float mid = 0.5f * (cos_inner + cos_outer);
  EXPECT_NEAR(SpotConeAttenuation(mid, cos_inner, cos_outer), 0.25f, 1e-5f);
}

TEST(PunctualLightTest, EvaluateKinds) {
  PunctualLight directional;
  directional.kind = PunctualLightKind::kDirectional;
  directional.direction = glm::vec3(0.0f, 0.0f, -1.0f);
  directional.color = glm::vec3(1.0f, 0.5f, 0.25f);
  directional.intensity = 3.0f;
  const LightSample sun = EvaluatePunctualLight(directional, glm::vec3(5.0f, 6.0f, 7.0f));
  EXPECT_EQ(sun.to_light, glm::vec3(0.0f, 0.0f, 1.0f));
  EXPECT_EQ(sun.irradiance, glm::vec3(3.0f, 1.5f, 0.75f));
  EXPECT_TRUE(std::isinf(sun.distance_m));

  PunctualLight point;
  point.position = glm::vec3(0.0f, 0.0f, 4.0f);
  point.intensity = 32.0f;
  point.range_m = 8.0f;
  const LightSample lamp = EvaluatePunctualLight(point, glm::vec3(0.0f));
  EXPECT_EQ(lamp.distance_m, 4.0f);
  EXPECT_EQ(lamp.to_light, glm::vec3(0.0f, 0.0f, 1.0f));
  EXPECT_FLOAT_EQ(lamp.irradiance.x, 2.0f);
  const LightSample windowed =
      EvaluatePunctualLight(point, glm::vec3(0.0f), DistanceAttenuation::kInverseSquareRangeWindow);
  EXPECT_FLOAT_EQ(windowed.irradiance.x, 2.0f * (1.0f - 0.0625f));

  PunctualLight spot = point;
  spot.kind = PunctualLightKind::kSpot;
  spot.direction = glm::vec3(0.0f, 0.0f, -1.0f);
  spot.inner_cone_rad = 0.1f;
  spot.outer_cone_rad = 0.3f;
  EXPECT_FLOAT_EQ(EvaluatePunctualLight(spot, glm::vec3(0.0f)).irradiance.x, 2.0f);        // on the axis
  EXPECT_EQ(EvaluatePunctualLight(spot, glm::vec3(4.0f, 0.0f, 0.0f)).irradiance.x, 0.0f);  // 45 degrees off

  // One light through the BRDF: the per-unit-light value times E_L.
  const glm::vec3 f0(0.04f);
  const glm::vec3 radiance = CookTorranceLightRadiance(kNormal, kNormal, kNormal, lamp, 0.5f, f0);
  EXPECT_FLOAT_EQ(radiance.x,
                  CookTorranceSpecularPerUnitLight(kNormal, kNormal, kNormal, 0.5f, f0, 1.0f).x * 2.0f);
}

}  // namespace
}  // namespace xs::shaders
