// Test geometry for the frame tests (frame_test, lightmap_frame_test): a quad from four corners,
// counter-clockwise seen from the side its normal points to, white vertex colour, UV 0. Test-only.
#pragma once

#include <cstdint>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "scenes/scene.h"

namespace xs::frame::frame_test {

inline void AddQuad(scenes::MeshInstance& mesh, glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d) {
  const glm::vec3 n = glm::normalize(glm::cross(b - a, c - a));
  const uint32_t base = static_cast<uint32_t>(mesh.positions.size());
  for (const glm::vec3& p : {a, b, c, d}) {
    mesh.positions.push_back(p);
    mesh.normals.push_back(n);
    mesh.texcoords0.push_back(glm::vec2(0.0f));
    mesh.colors.push_back(glm::vec4(1.0f));
  }
  mesh.indices.insert(mesh.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
}

}  // namespace xs::frame::frame_test
