// Helpers shared by the built-in scene tests (builtin_scenes_test.cpp, builtin_hangar_test.cpp,
// mesh_builder_test.cpp): mesh look-up and triangle counts, brute-force ray casting over the opaque meshes
// (no Embree), the tangent-frame check and the in-view check of the default frame. Test-only.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "scenes/scene.h"
#include "scenes/unlit_draw.h"

namespace xs::scenes::builtin_test {

inline constexpr float kFrameAspect = 1152.0f / 640.0f;

inline size_t Triangles(const Scene& scene) {
  size_t n = 0;
  for (const MeshInstance& m : scene.meshes) n += m.indices.size() / 3;
  return n;
}

inline const MeshInstance* FindMesh(const Scene& scene, const std::string& name) {
  for (const MeshInstance& m : scene.meshes) {
    if (m.name == name) return &m;
  }
  return nullptr;
}

// --- brute-force ray casting over the opaque meshes --------------------------------------------------------

struct Triangle {
  glm::dvec3 a, b, c;
};

// Every triangle of the opaque meshes, except the mesh named `except`.
inline std::vector<Triangle> OpaqueTriangles(const Scene& scene, const std::string& except = "") {
  std::vector<Triangle> out;
  for (const MeshInstance& m : scene.meshes) {
    if (scene.materials[static_cast<size_t>(m.material)].alpha_mode == AlphaMode::kBlend) continue;
    if (m.name == except) continue;
    for (size_t i = 0; i + 2 < m.indices.size(); i += 3) {
      out.push_back({glm::dvec3(m.positions[m.indices[i]]), glm::dvec3(m.positions[m.indices[i + 1]]),
                     glm::dvec3(m.positions[m.indices[i + 2]])});
    }
  }
  return out;
}

// Nearest hit distance of origin + t * dir (t > t_min) with any triangle (both sides), Moller-Trumbore.
inline std::optional<double> Cast(const std::vector<Triangle>& tris, glm::dvec3 origin, glm::dvec3 dir,
                                  double t_min = 1e-6) {
  std::optional<double> best;
  for (const Triangle& tri : tris) {
    const glm::dvec3 e1 = tri.b - tri.a, e2 = tri.c - tri.a;
    const glm::dvec3 p = glm::cross(dir, e2);
    const double det = glm::dot(e1, p);
    if (std::abs(det) < 1e-14) continue;
    const double inv = 1.0 / det;
    const glm::dvec3 s = origin - tri.a;
    const double u = glm::dot(s, p) * inv;
    if (u < 0.0 || u > 1.0) continue;
    const glm::dvec3 q = glm::cross(s, e1);
    const double v = glm::dot(dir, q) * inv;
    if (v < 0.0 || u + v > 1.0) continue;
    const double t = glm::dot(e2, q) * inv;
    if (t > t_min && (!best || t < *best)) best = t;
  }
  return best;
}

// Deterministic directions over the unit sphere (a Fibonacci spiral).
inline std::vector<glm::dvec3> SphereDirections(int count) {
  std::vector<glm::dvec3> out;
  const double golden = 3.14159265358979323846 * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < count; ++i) {
    const double y = 1.0 - 2.0 * (i + 0.5) / count;
    const double r = std::sqrt(1.0 - y * y);
    out.push_back({r * std::cos(golden * i), y, r * std::sin(golden * i)});
  }
  return out;
}

// The tangent frames follow the texture (glTF): per triangle, with dP/du and dP/dv solved from its
// positions and texture coordinates, every vertex's tangent points along +u and its bitangent
// cross(n, t) * w along -v (up in the image). Triangles whose UVs are degenerate are skipped.
inline void ExpectTangentsFollowTheTexture(const MeshInstance& m) {
  ASSERT_EQ(m.tangents.size(), m.positions.size()) << m.name;
  int checked = 0;
  for (size_t i = 0; i < m.indices.size(); i += 3) {
    const uint32_t ia = m.indices[i], ib = m.indices[i + 1], ic = m.indices[i + 2];
    const glm::dvec3 e1 = glm::dvec3(m.positions[ib] - m.positions[ia]);
    const glm::dvec3 e2 = glm::dvec3(m.positions[ic] - m.positions[ia]);
    const glm::dvec2 d1 = glm::dvec2(m.texcoords0[ib] - m.texcoords0[ia]);
    const glm::dvec2 d2 = glm::dvec2(m.texcoords0[ic] - m.texcoords0[ia]);
    const double det = d1.x * d2.y - d2.x * d1.y;
    if (std::abs(det) < 1e-12) continue;
    const glm::dvec3 dp_du = (e1 * d2.y - e2 * d1.y) / det;
    const glm::dvec3 dp_dv = (e2 * d1.x - e1 * d2.x) / det;
    for (uint32_t v : {ia, ib, ic}) {
      const glm::dvec3 n(m.normals[v]), t(m.tangents[v]);
      const glm::dvec3 bitangent = glm::cross(n, t) * static_cast<double>(m.tangents[v].w);
      ASSERT_GT(glm::dot(t, dp_du), 0.0) << m.name << " triangle " << i / 3;
      ASSERT_LT(glm::dot(bitangent, dp_dv), 0.0) << m.name << " triangle " << i / 3;
    }
    ++checked;
  }
  EXPECT_GT(checked, 0) << m.name;
}

// Every mesh but the big enclosing ones has its bounding-box centre in front of the camera and inside the
// default 1152x640 frame (the scene's objects are in view).
inline void ExpectInView(const Scene& scene, const std::vector<std::string>& names) {
  const glm::mat4 clip_from_world = *ClipFromWorld(scene.camera, kFrameAspect);
  for (const std::string& name : names) {
    const MeshInstance* m = FindMesh(scene, name);
    ASSERT_NE(m, nullptr) << name;
    const SceneBounds b = ComputeBounds({*m});
    const glm::vec4 clip = clip_from_world * glm::vec4((b.min + b.max) * 0.5f, 1.0f);
    ASSERT_GT(clip.w, 0.0f) << name;
    EXPECT_LT(std::abs(clip.x / clip.w), 1.0f) << name;
    EXPECT_LT(std::abs(clip.y / clip.w), 1.0f) << name;
  }
}

}  // namespace xs::scenes::builtin_test
