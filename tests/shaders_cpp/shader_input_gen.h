// Random shader inputs for the lane-vs-scalar tests (material_lanes_test, light_only_shader_test): uniform
// values with, when `edges`, one in `edge_one_in` drawn from the edge cases (±0, denormals, huge, tiny, ±inf,
// NaN); and the bit pattern of a float for bit-for-bit comparisons. Test-only.
#pragma once

#include <cstdint>
#include <cstring>
#include <limits>
#include <random>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "shaders_cpp/math/punctual_light.h"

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

// A random directional, point or spot light (range 0 = unlimited half the time); the lane tests' shared draw.
inline PunctualLight RandomLight(Gen& g) {
  PunctualLight l;
  const int kind = g.Int(0, 2);
  l.kind = kind == 0   ? PunctualLightKind::kDirectional
           : kind == 1 ? PunctualLightKind::kPoint
                       : PunctualLightKind::kSpot;
  l.color = g.Vec(0.0f, 1.0f);
  l.intensity = g.Value(0.0f, 500.0f);
  l.position = g.Vec(-5.0f, 5.0f);
  const glm::vec3 d(g.Uniform(-1, 1), g.Uniform(-1, 1), g.Uniform(-1, 1));
  l.direction = glm::dot(d, d) > 1e-6f ? glm::normalize(d) : glm::vec3(0, 0, -1);
  l.range_m = g.Coin() ? 0.0f : g.Value(0.5f, 12.0f);
  l.inner_cone_rad = g.Uniform(0.0f, 0.5f);
  l.outer_cone_rad = l.inner_cone_rad + g.Uniform(0.0f, 0.8f);
  return l;
}

}  // namespace xs::shaders::shader_test
