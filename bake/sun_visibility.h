// Offline bake of the per-vertex visibility of a directional light with a finite disk (the sun) through
// Embree 3: V = the fraction of the light's cone, by solid angle, that a vertex sees unblocked. The frame's
// sun term is then E_sun · max(N·L, 0) · V with L the cone's axis. Owns: the sample set over the cone, the
// estimator, input validation, the whole-scene convenience. Does not own: the sun's position or illuminance
// (scene.h SceneEnvironment, shaders_cpp/math/sun_disk.h), the Embree scene and ray offset
// (embree_occlusion.h, shared with prt_bake.h), any soft-shadow filtering in screen space.
//
// Samples: strata × strata cells over the unit square (u1, u2), one sample per cell at (i + ξ1, j +
// ξ2)/strata, mapped uniformly by solid angle onto the cap of half-angle r about L: 1 − cosθ = u1·2sin²(r/2),
// φ = 2π·u2, in the frame of Duff et al. 2017 about L. V = (unblocked samples)/strata², exact when the vertex
// is fully lit or fully shadowed, otherwise with the stratification error of a step function (about
// 1/strata). r = 0 makes every sample L itself (a hard shadow). Jitter ξ: splitmix64 of (seed, vertex index,
// cell) exactly as prt_bake.h — results depend only on the inputs and the seed, are identical across runs and
// for any TBB thread count (each vertex is an independent count; Occluded is a boolean).
//
// Horizon: a vertex whose normal faces away from the light (N̂·L ≤ 0, grazing included) gets V = 0 without
// tracing, and so does a vertex with a zero-length normal (both counted). A sample of a lit vertex's cone
// that falls below its tangent plane (N̂·s ≤ 0, possible only when r is large or L is near grazing) counts
// as blocked: the surface itself hides that part of the disk.
//
// Rays: origin p + ε·N̂, tnear = ε, tfar = +∞, ε = ray_epsilon_relative × the diagonal of the bounding box of
// every mesh in the bake (at least 1e-7 m); both faces of every triangle occlude, the receiver included.
//
// Errors (values, never a crash): everything prt_bake.h rejects in a mesh (index count, index range naming
// the index, normals count, NaN/∞ positions or normals), a zero, NaN or infinite light direction, an angular
// radius outside [0, π/2] or not finite, strata 0 or > 1024, a negative or non-finite epsilon, Embree
// failures.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "bake/prt_bake.h"
#include "core/expected.h"
#include "scenes/scene.h"
#include "shaders_cpp/math/sun_disk.h"

namespace xs::bake {

struct SunVisibilityOptions {
  double angular_radius_rad = shaders::kSunMeanAngularRadiusRad;  // half-angle of the cone, [0, π/2]
  uint32_t strata = 4;                                            // strata × strata samples (default 16)
  uint64_t seed = 1;                                              // jitter seed
  double ray_epsilon_relative = 1e-4;                             // × bounding-box diagonal, see above
  bool parallel = true;  // TBB over vertices (results identical either way)
};

struct SunVisibilityResult {
  std::vector<float> visibility;         // one per receiver vertex, in [0, 1]
  std::size_t facing_away_vertices = 0;  // N̂·L ≤ 0: given 0 without tracing
  std::size_t zero_normal_vertices = 0;  // zero-length normal: given 0
  double ray_epsilon = 0.0;              // the absolute ε used, metres
};

// Visibility of the light in direction `to_light` (towards the light, any non-zero length) at every vertex of
// `receiver`, blocked by `receiver` itself and by every mesh in `occluders` (whose normals are not used).
core::Expected<SunVisibilityResult> BakeDirectionalVisibility(const PrtMeshView& receiver,
                                                              std::span<const PrtMeshView> occluders,
                                                              const glm::dvec3& to_light,
                                                              const SunVisibilityOptions& options = {});

// Every mesh of `scene` against all meshes of the scene (one Embree scene built once, one ε from the scene's
// whole bounding box): result[m][v] is the visibility at vertex v of scene.meshes[m]. `casts_shadow`, when
// not empty, has one entry per mesh and leaves the meshes with 0 out of the occluders (glass, say); they are
// still receivers, shadowed by the others but not by themselves. Errors name the mesh (MeshInstance::name),
// or the size of a `casts_shadow` that does not match.
core::Expected<std::vector<std::vector<float>>> BakeSceneSunVisibility(
    const scenes::Scene& scene, const glm::dvec3& to_sun, const SunVisibilityOptions& options = {},
    std::span<const uint8_t> casts_shadow = {});

}  // namespace xs::bake
