// Offline bake of Halo 3's per-vertex monochrome PRT transfer vectors (docs/evidence/halo3.md §6; SKS02 eq.
// 5) with Embree 3 visibility: T_i = (ρ/π)∫ y_i(s)·V(s)·max(N·s, 0) ds at each vertex of a triangle mesh,
// shadowed by the mesh itself and optionally by other meshes. Owns: the direction set, the ray offset, the
// estimator, input validation. Does not own: the transfer types and the unshadowed transfer
// (shaders_cpp/math/prt.h), the SH basis (shaders_cpp/math/sh_basis.h), interreflection (not computed: direct
// visibility only), vertex packing.
//
// Frame: the transfer is expressed in the frame of the given positions/normals (world space for a
// MeshInstance), CS-phase real SH (sh_basis.h). Ambient and linear transfer are the first 1 and 4 quadratic
// coefficients (the same integral truncated), see TruncateTransfer.
//
// Directions: cosine-weighted, jittered-stratified on the hemisphere about the (normalised) vertex normal.
// strata × strata cells over the unit square (u1, u2); one sample per cell at (i + ξ1, j + ξ2)/strata;
// Malley's map r = √u1, φ = 2π u2, s_local = (r cos φ, r sin φ, √(1 − u1)), rotated into the frame of Duff
// et al. 2017 ("Building an Orthonormal Basis, Revisited"). With pdf cosθ/π the estimator is
// T_i = (ρ/M)·Σ_k y_i(s_k)V(s_k): for an unoccluded vertex T0 = ρ/(2√π) up to rounding (no sampling error);
// the other coefficients carry the stratified error, falling about as strata^-2. Measured in
// tests/bake/prt_bake_test.cpp on an isolated quad, worst |ΔT_k| over 9 coefficients, 4 vertices and 8 seeds:
// 1.2e-2 at the default 16 × 16, 2.8e-3 at 32 × 32, 4.5e-4 at 64 × 64; at the centre of the floor of a
// 1 × 1 × 4 open box, T0/K0 = 0.0205 at 32 × 32 against the analytic form factor 0.0195.
// Jitter ξ: splitmix64 of (seed, vertex index, cell), so a vertex's directions depend only on the seed and
// its index — results are identical across runs and independent of thread count (TBB over vertices; every
// vertex is an independent serial sum in a fixed order; the Embree device is built with threads=1 and
// visibility is a boolean per ray, independent of the BVH's traversal order).
//
// Rays: origin p + ε·N̂, tnear = ε, tfar = +∞, with ε = ray_epsilon_relative × the diagonal of the bounding
// box of all baked geometry (receiver and occluders; 1e-4 by default, at least 1e-7 m absolute). Every
// triangle occludes from both sides (no back-face culling). Directions lie in the hemisphere of the
// shading normal N, not of the faces: an adjacent face that N's hemisphere sees does shadow the vertex.
//
// Errors (values, never a crash): index count not a multiple of 3, an index ≥ vertex count (the message names
// the index, its triangle and its value), normals.size() ≠ positions.size(), a NaN/∞ position or normal,
// strata of 0 or > 1024, a non-finite albedo or epsilon, an Embree device/scene failure. A zero-length normal
// is not an error (scene loaders emit them for degenerate data): that vertex gets zero transfer and is
// counted.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/expected.h"
#include "scenes/scene.h"
#include "shaders_cpp/math/prt.h"

namespace xs::bake {

// A triangle list by reference: 3 indices per triangle into positions; normals per vertex (may be empty for
// an occluder-only mesh).
struct PrtMeshView {
  std::string name;  // for error messages
  std::span<const glm::vec3> positions;
  std::span<const glm::vec3> normals;
  std::span<const uint32_t> indices;
};

PrtMeshView MakePrtMeshView(const scenes::MeshInstance& mesh);

struct PrtBakeOptions {
  uint32_t strata = 16;                // strata × strata directions per vertex (default 256)
  uint64_t seed = 1;                   // jitter seed
  double albedo = 1.0;                 // ρ
  double ray_epsilon_relative = 1e-4;  // × bounding-box diagonal, see above
  bool parallel = true;                // TBB over vertices (results identical either way)
};

struct PrtBakeResult {
  std::vector<shaders::PrtQuadratic> transfer;  // one per receiver vertex
  std::size_t zero_normal_vertices = 0;         // vertices given zero transfer for a zero-length normal
  double ray_epsilon = 0.0;                     // the absolute ε used, metres
};

// Bakes quadratic transfer at every vertex of `receiver`, shadowed by `receiver` and every mesh in
// `occluders` (whose normals are not used).
core::Expected<PrtBakeResult> BakePrtTransfer(const PrtMeshView& receiver,
                                              std::span<const PrtMeshView> occluders = {},
                                              const PrtBakeOptions& options = {});

// The first N coefficients (N = 1 ambient, 4 linear, 9 quadratic).
template <std::size_t N>
shaders::PrtTransferT<double, N> TruncateTransfer(const shaders::PrtQuadratic& q) {
  shaders::PrtTransferT<double, N> out;
  for (std::size_t i = 0; i < N; ++i) out.t[i] = q.t[i];
  return out;
}

}  // namespace xs::bake
