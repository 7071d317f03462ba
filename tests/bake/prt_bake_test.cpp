// Tests for bake/prt_bake.h: unshadowed transfer of an isolated quad, self-shadowing at the bottom of a deep
// box against the analytic point-to-rectangle form factor, shadowing by another mesh, determinism across runs
// and thread counts, errors as values.
#include "bake/prt_bake.h"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <vector>

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include "shaders_cpp/math/prt.h"
#include "shaders_cpp/math/sh_basis.h"

#include "tests/bake/bake_test_mesh.h"

namespace xs::bake {
namespace {

using test::Mesh;

// Point-to-parallel-rectangle form factor with the rectangle's corner above the point (X = a/c, Y = b/c).
double CornerFormFactor(double x, double y) {
  const double sx = std::sqrt(1 + x * x), sy = std::sqrt(1 + y * y);
  return (x / sx * std::atan(y / sx) + y / sy * std::atan(x / sy)) / (2 * std::numbers::pi);
}

// A 1 × 1 floor at z = 0 as a 3 × 3 vertex grid (vertex 4 at the centre, normal +z) with four walls of
// height `h` in the same mesh, open at the top.
Mesh DeepBox(float h) {
  Mesh m;
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < 3; ++i) {
      m.positions.emplace_back(-0.5f + 0.5f * static_cast<float>(i), -0.5f + 0.5f * static_cast<float>(j),
                               0.0f);
      m.normals.emplace_back(0.0f, 0.0f, 1.0f);
    }
  }
  for (uint32_t j = 0; j < 2; ++j) {
    for (uint32_t i = 0; i < 2; ++i) {
      const uint32_t a = j * 3 + i;
      for (uint32_t k : {a, a + 1, a + 4, a, a + 4, a + 3}) m.indices.push_back(k);
    }
  }
  const float s = 0.5f;
  m.AddQuad({-s, -s, 0}, {s, -s, 0}, {s, -s, h}, {-s, -s, h});
  m.AddQuad({s, -s, 0}, {s, s, 0}, {s, s, h}, {s, -s, h});
  m.AddQuad({s, s, 0}, {-s, s, 0}, {-s, s, h}, {s, s, h});
  m.AddQuad({-s, s, 0}, {-s, -s, 0}, {-s, -s, h}, {-s, s, h});
  return m;
}

// Max |T_k − T_unshadowed,k| over the 9 coefficients and the quad's 4 vertices.
double QuadError(const Mesh& quad, uint32_t strata, uint64_t seed) {
  PrtBakeOptions options;
  options.strata = strata;
  options.seed = seed;
  auto r = BakePrtTransfer(quad.View("quad"), {}, options);
  EXPECT_TRUE(r.has_value());
  if (!r) return 1e9;
  const shaders::PrtQuadratic expected =
      shaders::UnshadowedTransfer<9>(shaders::ShVec3T<double>(quad.normals[0]));
  double max_err = 0;
  for (const shaders::PrtQuadratic& t : r->transfer) {
    EXPECT_NEAR(t.t[0] * 2 * std::sqrt(std::numbers::pi), 1.0, 1e-12);  // exact for cosine-weighted sampling
    for (int k = 0; k < 9; ++k) max_err = std::max(max_err, std::abs(t.t[k] - expected.t[k]));
  }
  return max_err;
}

TEST(PrtBake, IsolatedQuadGivesUnshadowedTransfer) {
  Mesh quad;
  quad.AddQuad({-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0});
  const shaders::PrtQuadratic expected = shaders::UnshadowedTransfer<9>(shaders::ShVec3T<double>(0, 0, 1));
  EXPECT_NEAR(expected.t[0], 0.282095, 1e-6);
  EXPECT_NEAR(expected.t[2], 0.325735, 1e-6);
  EXPECT_NEAR(expected.t[6], 0.157696, 1e-6);
  // Stated sampling error: max over coefficients and vertices < 2e-2 at 16 × 16 strata, < 4e-3 at 32 × 32, <
  // 1e-3 at 64 × 64 (jittered stratification of a smooth integrand: the error falls about as strata^-2).
  double worst16 = 0, worst32 = 0, worst64 = 0;
  for (uint64_t seed = 1; seed <= 8; ++seed) {
    worst16 = std::max(worst16, QuadError(quad, 16, seed));
    worst32 = std::max(worst32, QuadError(quad, 32, seed));
    worst64 = std::max(worst64, QuadError(quad, 64, seed));
  }
  std::printf("isolated quad, 8 seeds: max |T - T_unshadowed| = %.3g (16x16), %.3g (32x32), %.3g (64x64)\n",
              worst16, worst32, worst64);
  EXPECT_LT(worst16, 2e-2);
  EXPECT_LT(worst32, 4e-3);
  EXPECT_LT(worst64, 1e-3);
}

TEST(PrtBake, TiltedQuadMatchesUnshadowedTransferAtItsNormal) {
  const glm::vec3 n = glm::normalize(glm::vec3(1, 2, 3));
  const glm::vec3 t = glm::normalize(glm::cross(n, glm::vec3(0, 0, 1)));
  const glm::vec3 b = glm::cross(n, t);
  Mesh quad;
  quad.AddQuad(-t - b, t - b, t + b, -t + b);
  const double err16 = QuadError(quad, 16, 1), err64 = QuadError(quad, 64, 1);
  std::printf("tilted quad: max |T - T_unshadowed| = %.3g (16x16), %.3g (64x64)\n", err16, err64);
  EXPECT_LT(err16, 1e-2);
  EXPECT_LT(err64, 1e-3);
}

TEST(PrtBake, BottomOfDeepBoxIsShadowedBySameMesh) {
  const Mesh box = DeepBox(4.0f);
  PrtBakeOptions options;
  options.strata = 32;
  auto r = BakePrtTransfer(box.View("box"), {}, options);
  ASSERT_TRUE(r.has_value()) << r.error().message;
  const shaders::PrtQuadratic& centre = r->transfer[4];
  const double visible = 4 * CornerFormFactor(0.125, 0.125);  // cosine-weighted visible fraction
  std::printf("deep box centre: T0/K0 = %.5f, analytic form factor %.5f\n", centre.t[0] / shaders::kHaloPrtC0,
              visible);
  EXPECT_NEAR(centre.t[0] / shaders::kHaloPrtC0, visible, 0.006);
  EXPECT_LT(centre.t[0], 0.1 * shaders::kHaloPrtC0);
  // Visible directions are all near the zenith: T2 ≈ K1·F.
  EXPECT_NEAR(centre.t[2], shaders::kShK1 * visible, 0.005);
  // Ratio under constant and sky-like lighting.
  const shaders::ShCoefficients9 constant{1, 0, 0, 0, 0, 0, 0, 0, 0};
  const shaders::ShVec3T<double> up(0, 0, 1);
  const auto ambient = shaders::PrtVertexAmbient(TruncateTransfer<1>(centre), constant, up, up);
  EXPECT_LT(ambient.ratio, 0.1);
  const shaders::ShCoefficients9 sky{1.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.1, 0.0, 0.0};
  const auto quadratic = shaders::PrtVertex(centre, sky, up, up);
  const auto linear = shaders::PrtVertex(TruncateTransfer<4>(centre), sky, up, up);
  EXPECT_LT(quadratic.ratio, 1.0);
  EXPECT_LT(linear.ratio, 1.0);
  // A shallow box shadows less.
  auto shallow = BakePrtTransfer(DeepBox(0.25f).View("shallow"), {}, options);
  ASSERT_TRUE(shallow.has_value());
  EXPECT_GT(shallow->transfer[4].t[0], 5 * centre.t[0]);
}

TEST(PrtBake, LargePlaneAboveShadowsAnotherMesh) {
  Mesh quad;
  quad.AddQuad({-0.5f, -0.5f, 0}, {0.5f, -0.5f, 0}, {0.5f, 0.5f, 0}, {-0.5f, 0.5f, 0});
  Mesh plane;
  plane.AddQuad({-50, -50, 1}, {-50, 50, 1}, {50, 50, 1}, {50, -50, 1});  // faces down
  const PrtMeshView occluders[] = {plane.View("plane")};
  auto shadowed = BakePrtTransfer(quad.View("quad"), occluders);
  auto open = BakePrtTransfer(quad.View("quad"));
  ASSERT_TRUE(shadowed.has_value()) << shadowed.error().message;
  ASSERT_TRUE(open.has_value());
  for (std::size_t v = 0; v < 4; ++v) {
    EXPECT_LT(shadowed->transfer[v].t[0], 0.02 * open->transfer[v].t[0]);
  }
}

TEST(PrtBake, DeterministicAndThreadCountIndependent) {
  const Mesh box = DeepBox(2.0f);
  PrtBakeOptions options;
  options.seed = 42;
  auto a = BakePrtTransfer(box.View("box"), {}, options);
  auto b = BakePrtTransfer(box.View("box"), {}, options);
  PrtBakeOptions serial = options;
  serial.parallel = false;
  auto c = BakePrtTransfer(box.View("box"), {}, serial);
  std::optional<core::Expected<PrtBakeResult>> d;
  {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    d.emplace(BakePrtTransfer(box.View("box"), {}, options));
  }
  ASSERT_TRUE(a && b && c && d->has_value());
  for (std::size_t v = 0; v < box.positions.size(); ++v) {
    for (int k = 0; k < 9; ++k) {
      EXPECT_EQ(a->transfer[v].t[k], b->transfer[v].t[k]);
      EXPECT_EQ(a->transfer[v].t[k], c->transfer[v].t[k]);
      EXPECT_EQ(a->transfer[v].t[k], (*d)->transfer[v].t[k]);
    }
  }
  // Another seed moves the estimate, but only within the sampling error.
  PrtBakeOptions other = options;
  other.seed = 43;
  auto e = BakePrtTransfer(box.View("box"), {}, other);
  ASSERT_TRUE(e.has_value());
  bool differs = false;
  for (std::size_t v = 0; v < box.positions.size(); ++v) {
    for (int k = 0; k < 9; ++k) {
      differs |= a->transfer[v].t[k] != e->transfer[v].t[k];
      EXPECT_NEAR(a->transfer[v].t[k], e->transfer[v].t[k], 0.03);
    }
  }
  EXPECT_TRUE(differs);
}

TEST(PrtBake, MalformedMeshesAreErrors) {
  Mesh quad;
  quad.AddQuad({-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0});
  Mesh bad = quad;
  bad.indices[5] = 9;
  auto r = BakePrtTransfer(bad.View("bad"));
  ASSERT_FALSE(r.has_value());
  EXPECT_NE(r.error().message.find("index 5"), std::string::npos) << r.error().message;
  EXPECT_NE(r.error().message.find("is 9"), std::string::npos) << r.error().message;
  EXPECT_NE(r.error().message.find("'bad'"), std::string::npos) << r.error().message;

  // Also in an occluder.
  const PrtMeshView occluders[] = {bad.View("occ")};
  auto ro = BakePrtTransfer(quad.View("quad"), occluders);
  ASSERT_FALSE(ro.has_value());
  EXPECT_NE(ro.error().message.find("'occ'"), std::string::npos);

  Mesh nan = quad;
  nan.positions[2].y = std::nanf("");
  auto rn = BakePrtTransfer(nan.View("nan"));
  ASSERT_FALSE(rn.has_value());
  EXPECT_NE(rn.error().message.find("position 2"), std::string::npos) << rn.error().message;

  Mesh nan_normal = quad;
  nan_normal.normals[1].x = std::nanf("");
  EXPECT_FALSE(BakePrtTransfer(nan_normal.View("n")).has_value());

  Mesh short_indices = quad;
  short_indices.indices.pop_back();
  EXPECT_FALSE(BakePrtTransfer(short_indices.View("s")).has_value());

  Mesh few_normals = quad;
  few_normals.normals.pop_back();
  EXPECT_FALSE(BakePrtTransfer(few_normals.View("f")).has_value());

  PrtBakeOptions zero;
  zero.strata = 0;
  EXPECT_FALSE(BakePrtTransfer(quad.View("q"), {}, zero).has_value());

  // A zero normal is not an error: zero transfer, counted.
  Mesh zn = quad;
  zn.normals[3] = glm::vec3(0);
  auto rz = BakePrtTransfer(zn.View("zn"));
  ASSERT_TRUE(rz.has_value());
  EXPECT_EQ(rz->zero_normal_vertices, 1u);
  EXPECT_EQ(rz->transfer[3].t[0], 0.0);

  // Empty mesh: empty result.
  Mesh empty;
  auto re = BakePrtTransfer(empty.View("empty"));
  ASSERT_TRUE(re.has_value());
  EXPECT_TRUE(re->transfer.empty());
}

TEST(PrtBake, MeshInstanceView) {
  scenes::MeshInstance mi;
  mi.name = "node/mesh/0";
  mi.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  mi.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  mi.indices = {0, 1, 2};
  auto r = BakePrtTransfer(MakePrtMeshView(mi));
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->transfer.size(), 3u);
  mi.indices[1] = 3;
  auto bad = BakePrtTransfer(MakePrtMeshView(mi));
  ASSERT_FALSE(bad.has_value());
  EXPECT_NE(bad.error().message.find("node/mesh/0"), std::string::npos);
}

}  // namespace
}  // namespace xs::bake
