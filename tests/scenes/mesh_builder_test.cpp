// scenes/mesh_builder.h: tangent frames that follow the texture on every shape, grid quads with shared
// vertices and left-out holes, and closed shapes whose signed volume shows they are closed and oriented
// outwards.
#include "scenes/mesh_builder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <set>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "tests/scenes/builtin_scenes_test_util.h"

namespace xs::scenes {
namespace {

using builtin_test::ExpectTangentsFollowTheTexture;
using builtin_test::Triangles;

// --- mesh_builder ----------------------------------------------------------------------------------------

// Signed volume by the divergence theorem: positive when every triangle winds counter-clockwise seen from
// outside, i.e. the surface is closed and oriented outwards.
double SignedVolume(const MeshInstance& m) {
  double volume = 0.0;
  for (size_t i = 0; i < m.indices.size(); i += 3) {
    const glm::dvec3 a(m.positions[m.indices[i]]), b(m.positions[m.indices[i + 1]]),
        c(m.positions[m.indices[i + 2]]);
    volume += glm::dot(a, glm::cross(b, c)) / 6.0;
  }
  return volume;
}

TEST(MeshBuilder, TangentFramesFollowTheTextureOnEveryShape) {
  MeshInstance grid, box, sphere, capsule, torus, ellipsoid;
  mesh::AppendGridQuad(grid, mesh::MakeGridQuad({0, 0, 0}, {0, 0, -3}, {0, 2, 0}, 0.5f),
                       mesh::PlanarUv{{0, 0, -1}, {0, -1, 0}, 1.0f});
  mesh::AppendBox(box, mesh::RigidTransform({0, 1, 0}, {0, 1, 0}, 0.7f), {0.5f, 0.6f, 0.7f}, 0.25f, 1.0f);
  mesh::AppendSphere(sphere, {0, 0, 0}, 1.0f, 24, 12);
  mesh::AppendCapsule(capsule, {0, 0, 0}, {0.3f, 1.0f, 0.2f}, 0.2f, 24, 6);
  mesh::AppendTorus(torus, mesh::RigidTransform({0, 0, 0}, {1, 0, 0}, 1.2f), 1.0f, 0.3f, 32, 16);
  mesh::AppendEllipsoid(ellipsoid, glm::scale(glm::mat4(1.0f), glm::vec3(0.5f, 2.0f, 1.0f)), 24, 12);
  for (const MeshInstance* m : {&grid, &box, &sphere, &capsule, &torus, &ellipsoid}) {
    ExpectTangentsFollowTheTexture(*m);
  }
}

TEST(MeshBuilder, GridQuadSharesVerticesAndLeavesOutHoles) {
  MeshInstance m;
  mesh::GridQuad quad = mesh::MakeGridQuad({0, 0, 0}, {4, 0, 0}, {0, 0, -2}, 0.5f);  // faces +Y
  EXPECT_EQ(quad.cells_u, 8);
  EXPECT_EQ(quad.cells_v, 4);
  quad.holes.push_back({1.0f, 0.5f, 2.0f, 1.5f});  // 2 x 2 cells
  mesh::AppendGridQuad(m, quad, mesh::PlanarUv{});
  EXPECT_EQ(m.indices.size() / 3, 2u * (32 - 4));
  EXPECT_EQ(m.positions.size(), 9u * 5u - 1u);  // the vertex in the middle of the hole is not emitted
  for (const glm::vec3& n : m.normals) EXPECT_EQ(n, glm::vec3(0, 1, 0));
  for (const glm::vec4& t : m.tangents) EXPECT_EQ(t, glm::vec4(1, 0, 0, 1));

  // Graded: 2 cells of 1 m then 4 of 0.25 m along u; the lattice stays regular.
  MeshInstance graded;
  mesh::GridQuad g;
  g.edge_u = {3, 0, 0};
  g.edge_v = {0, 0, -1};
  const mesh::GridSpan spans[] = {{2.0f, 1.0f}, {1.0f, 0.25f}};
  g.u_stops_m = mesh::GradedStops(spans);
  EXPECT_EQ(g.u_stops_m, (std::vector<float>{0.0f, 1.0f, 2.0f, 2.25f, 2.5f, 2.75f, 3.0f}));
  g.cells_v = 2;
  mesh::AppendGridQuad(graded, g, mesh::PlanarUv{});
  EXPECT_EQ(graded.positions.size(), 7u * 3u);
  EXPECT_EQ(graded.indices.size() / 3, 2u * 6u * 2u);
  EXPECT_NE(std::find(graded.positions.begin(), graded.positions.end(), glm::vec3(2.25f, 0.0f, -0.5f)),
            graded.positions.end());
}

TEST(MeshBuilder, ClosedShapesAreOrientedOutwardsWithTheRightVolume) {
  const double pi = 3.14159265358979323846;
  {
    MeshInstance m;
    mesh::AppendSphere(m, {1, 2, 3}, 0.5f, 64, 32);
    EXPECT_NEAR(SignedVolume(m), 4.0 / 3.0 * pi * 0.125, 0.01 * 4.0 / 3.0 * pi * 0.125);
  }
  {
    MeshInstance m;
    mesh::AppendCapsule(m, {0, 0, 0}, {1, 1, 0}, 0.25f, 64, 16);
    const double expected = pi * 0.0625 * std::sqrt(2.0) + 4.0 / 3.0 * pi * 0.015625;
    EXPECT_NEAR(SignedVolume(m), expected, 0.01 * expected);
  }
  {
    MeshInstance m;
    mesh::AppendTorus(m, mesh::RigidTransform({0, 1, 0}, {1, 0, 0}, 1.0f), 1.0f, 0.25f, 96, 48);
    const double expected = 2.0 * pi * pi * 1.0 * 0.0625;
    EXPECT_NEAR(SignedVolume(m), expected, 0.01 * expected);
  }
  {
    MeshInstance m;
    mesh::AppendBox(m, mesh::RigidTransform({5, 0, 0}, {0, 1, 0}, 0.3f), {0.5f, 1.0f, 1.5f}, 0.5f, 1.0f);
    EXPECT_NEAR(SignedVolume(m), 6.0, 1e-4);
  }
  {
    MeshInstance m;
    const glm::mat4 ellipsoid =
        glm::scale(mesh::RigidTransform({0, 0, 0}, {0, 0, 1}, 0.4f), glm::vec3(1, 2, 0.5));
    mesh::AppendEllipsoid(m, ellipsoid, 64, 32);
    EXPECT_NEAR(SignedVolume(m), 4.0 / 3.0 * pi, 0.01 * 4.0 / 3.0 * pi);
    for (const glm::vec3& n : m.normals) EXPECT_NEAR(glm::length(n), 1.0f, 1e-5f);
  }
}

}  // namespace
}  // namespace xs::scenes
