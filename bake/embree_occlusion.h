// Machinery shared by the Embree visibility bakes (prt_bake.h, sun_visibility.h): validation of a
// PrtMeshView, the occlusion scene (an Embree 3 device and scene of triangle meshes answering "is this ray
// blocked?"), the ray offset from the bounding box and the orthonormal frame about a unit vector (their
// random numbers: bake_random.h). Owns: these helpers and their determinism guarantees. Does not own: any
// estimator, direction set or option struct (each bake has its own), nor Embree's headers (kept out of this
// interface).
//
// Determinism: the Embree device is built with threads=1, the scene with RTC_SCENE_FLAG_ROBUST, every
// triangle occludes from both sides (no back-face culling), and Occluded() is a boolean, independent of the
// BVH's traversal order; it may be called from any number of threads at once.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>

#include <glm/glm.hpp>

#include "bake/prt_bake.h"
#include "core/expected.h"

namespace xs::bake {

// Duff et al. 2017, "Building an Orthonormal Basis, Revisited": t1, t2 with (t1, t2, n) right-handed
// orthonormal, for a unit n.
struct OrthonormalFrame {
  glm::dvec3 t1;
  glm::dvec3 t2;
};
OrthonormalFrame FrameAbout(const glm::dvec3& n);

// "" when `mesh` is a valid triangle list, else one line starting "<what>: mesh '<name>': ": index count not
// a multiple of 3, an index out of range (naming the index, its triangle and its value), a NaN/inf position;
// with `need_normals` also normals.size() != positions.size() or a NaN/inf normal.
std::string ValidateBakeMesh(const PrtMeshView& mesh, bool need_normals, std::string_view what);

// Diagonal of the bounding box of every position of `meshes` (0 when there is none).
double BoundsDiagonal(std::span<const PrtMeshView> meshes);

// The ray offset: relative x diagonal, at least 1e-7 m.
inline double RayEpsilon(double relative, double diagonal) {
  return relative * diagonal > 1e-7 ? relative * diagonal : 1e-7;
}

// Every triangle of `meshes` (validated by the caller) in one committed Embree scene.
class OcclusionScene {
 public:
  // Errors ("<what>: Embree ...") when Embree cannot create the device, a geometry or its buffers.
  static core::Expected<OcclusionScene> Build(std::span<const PrtMeshView> meshes, std::string_view what);

  OcclusionScene(OcclusionScene&&) noexcept;
  OcclusionScene& operator=(OcclusionScene&&) noexcept;
  ~OcclusionScene();

  // True when the ray origin + t·direction, t in [tnear, +inf), hits a triangle. Origin, direction and tnear
  // are rounded to float for Embree.
  bool Occluded(const glm::dvec3& origin, const glm::dvec3& direction, double tnear) const;

 private:
  struct Handles;
  explicit OcclusionScene(std::unique_ptr<Handles> handles);
  std::unique_ptr<Handles> handles_;
};

}  // namespace xs::bake
