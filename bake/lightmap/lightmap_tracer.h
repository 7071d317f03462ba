// The ray tracer of the light-map bake: every light-mapped triangle of a Scene in one Embree 3 scene,
// answering closest-hit queries (which mesh, which triangle, where, from which side) and occlusion queries.
// Owns: the Embree device and scene, the mapping from Embree's geometry ids to mesh indices, the facing rule
// and the ray offset. Does not own: which meshes are light-mapped (lightmap_charts.h), any estimator.
//
// Determinism: the device is built with threads=1 and RTC_SCENE_FLAG_ROBUST, so the BVH is the same on every
// run, and queries may come from any number of threads at once. (Embree picks its SIMD kernels per CPU; a
// machine with another ISA may break a tie between two equally near triangles differently: not verified.)
// Facing: a triangle's front is the side its counter-clockwise winding faces (glTF), normal cross(b-a, c-a).
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <glm/glm.hpp>

#include "core/expected.h"
#include "scenes/scene.h"

namespace xs::bake {

struct LightmapHit {
  bool hit = false;
  uint32_t mesh = 0;          // index into Scene::meshes
  uint32_t triangle = 0;      // index of the triangle in that mesh
  double t = 0.0;             // distance along the (unit) direction
  double b1 = 0.0, b2 = 0.0;  // barycentrics of vertices 1 and 2 (Embree's u, v)
  bool front = true;          // the ray met the triangle's front face
};

class LightmapTracer {
 public:
  // Every triangle of every mesh with include[m] set (include.size() == scene.meshes.size()).
  static core::Expected<LightmapTracer> Build(const scenes::Scene& scene, const std::vector<bool>& include);

  LightmapTracer(LightmapTracer&&) noexcept;
  LightmapTracer& operator=(LightmapTracer&&) noexcept;
  ~LightmapTracer();

  // The nearest hit of origin + t·direction, t in [0, tfar) (direction unit). Rounded to float for Embree.
  LightmapHit Intersect(const glm::dvec3& origin, const glm::dvec3& direction, double tfar) const;
  // True when anything lies on origin + t·direction, t in [0, tfar).
  bool Occluded(const glm::dvec3& origin, const glm::dvec3& direction, double tfar) const;

  // Origin offset off a surface: 1e-5 × the scene's bounding-box diagonal, at least 10 µm.
  double Epsilon() const { return epsilon_; }

 private:
  struct Handles;
  explicit LightmapTracer(std::unique_ptr<Handles> handles);
  std::unique_ptr<Handles> handles_;
  double epsilon_ = 1e-5;
};

}  // namespace xs::bake
