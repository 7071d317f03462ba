// Random shader inputs for the lane-vs-scalar tests (material_lanes_test, light_only_shader_test): uniform
// values with, when `edges`, one in `edge_one_in` drawn from the edge cases (±0, denormals, huge, tiny, ±inf,
// NaN); and the bit pattern of a float for bit-for-bit comparisons. Test-only.
#pragma once

#include <cstdint>
#include <cstring>
#include <limits>
#include <random>

#include <glm/vec3.hpp>

namespace xs::shaders::shader_test {

inline uint32_t Bits(float f) {
  uint32_t u;
  std::memcpy(&u, &f, sizeof u);
  return u;
}

struct Gen {
  std::mt19937 rng;
  bool edges = false;
  int edge_one_in = 8;
  float Uniform(float lo, float hi) { return std::uniform_real_distribution<float>(lo, hi)(rng); }
  float Value(float lo, float hi) {
    if (edges && std::uniform_int_distribution<int>(0, edge_one_in - 1)(rng) == 0) {
      static const float kEdges[] = {0.0f,
                                     -0.0f,
                                     1e-40f,
                                     -1e-40f,
                                     1e30f,
                                     -1e30f,
                                     1e-30f,
                                     std::numeric_limits<float>::infinity(),
                                     -std::numeric_limits<float>::infinity(),
                                     std::numeric_limits<float>::quiet_NaN(),
                                     1.0f,
                                     -1.0f};
      return kEdges[std::uniform_int_distribution<int>(0, 11)(rng)];
    }
    return Uniform(lo, hi);
  }
  glm::vec3 Vec(float lo, float hi) { return {Value(lo, hi), Value(lo, hi), Value(lo, hi)}; }
  bool Coin() { return std::uniform_int_distribution<int>(0, 1)(rng) == 1; }
  int Int(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); }
};

}  // namespace xs::shaders::shader_test
