// A triangle list the bake tests build by hand and hand to the bakes as a PrtMeshView. Test-only.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "bake/prt_bake.h"

namespace xs::bake::test {

struct Mesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<uint32_t> indices;
  PrtMeshView View(const char* name) const { return PrtMeshView{name, positions, normals, indices}; }
  // Corners in order around the quad; the normal is cross(b - a, d - a) normalised, shared by all four.
  void AddQuad(glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d) {
    const glm::vec3 n = glm::normalize(glm::cross(b - a, d - a));
    const auto base = static_cast<uint32_t>(positions.size());
    for (const glm::vec3& p : {a, b, c, d}) {
      positions.push_back(p);
      normals.push_back(n);
    }
    for (uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) indices.push_back(base + i);
  }
};

}  // namespace xs::bake::test
