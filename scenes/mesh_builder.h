// Geometry helpers for the built-in scenes (builtin_scenes.h): tessellated planar grids with rectangular
// holes, boxes, and surfaces of revolution (spheres, ellipsoids, capsules, tori), appended to a MeshInstance
// in world space with unit normals, tangents (w = +-1), TEXCOORD_0 and white COLOR_0. Owns: how each shape
// is tessellated and parameterised, and the orientation rule below. Does not own: the Scene types
// (scene.h), materials, or images.
//
// Orientation: every triangle is emitted counter-clockwise seen from the side its vertex normals point to
// (glTF front faces): cross(b - a, c - a) . (n_a + n_b + n_c) > 0. Triangles whose doubled area is below
// kMinDoubledAreaM2 (the collapsed halves of quads at the poles of a sphere) are not emitted.
// Tangent frames follow glTF: the tangent points along increasing u, and the bitangent cross(n, t) * w along
// DECREASING v (towards the top of the image, since v = 0 is the image's top row), so a tangent-space normal
// map's +Y (green) is "up in the image".
#pragma once

#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "scenes/scene.h"

namespace xs::scenes::mesh {

// |cross(b - a, c - a)| below this (m^2) counts as degenerate.
inline constexpr float kMinDoubledAreaM2 = 1e-9f;

// Planar texture coordinates: u = dot(p, u_axis) / metres_per_unit, v = dot(p, v_axis) / metres_per_unit
// (p in world space, so abutting pieces of one plane continue each other's texture). u_axis and v_axis are
// unit and lie in the plane of the surface they map.
struct PlanarUv {
  glm::vec3 u_axis{1.0f, 0.0f, 0.0f};
  glm::vec3 v_axis{0.0f, 0.0f, 1.0f};
  float metres_per_unit = 1.0f;
};

// A rectangle of a grid to leave out, in metres along edge_u and edge_v from the grid's origin. A cell is
// left out when its centre lies inside.
struct GridHole {
  float u0_m = 0.0f, v0_m = 0.0f, u1_m = 0.0f, v1_m = 0.0f;
};

// A parallelogram origin + s * edge_u + t * edge_v (s, t in [0, 1]) cut into cells_u x cells_v cells of two
// triangles each. Its front (normal) is normalize(cross(edge_u, edge_v)). Optionally graded: u_stops_m /
// v_stops_m list every grid line's distance from the origin along edge_u / edge_v (increasing, from 0 to the
// edge's length) and then replace cells_u / cells_v; the grid stays one regular lattice (no T-junctions).
struct GridQuad {
  glm::vec3 origin{0.0f};
  glm::vec3 edge_u{1.0f, 0.0f, 0.0f};
  glm::vec3 edge_v{0.0f, 1.0f, 0.0f};
  int cells_u = 1, cells_v = 1;
  std::vector<GridHole> holes;
  std::vector<float> u_stops_m, v_stops_m;
};

// Cells for `length_m` at about `cell_m` each: max(1, round(length_m / cell_m)).
int CellsFor(float length_m, float cell_m);

// Grid lines for consecutive spans of {length_m, cell_m}: 0, then each span cut into CellsFor(length, cell)
// equal cells (for GridQuad::u_stops_m / v_stops_m).
struct GridSpan {
  float length_m = 1.0f, cell_m = 1.0f;
};
std::vector<float> GradedStops(std::span<const GridSpan> spans);

// A grid quad whose cells are about `cell_m` on each side.
GridQuad MakeGridQuad(glm::vec3 origin, glm::vec3 edge_u, glm::vec3 edge_v, float cell_m);

// Appends the cells of `quad` that are not in a hole (vertices shared between cells; vertices of left-out
// cells are not emitted).
void AppendGridQuad(MeshInstance& mesh, const GridQuad& quad, const PlanarUv& uv);

// A box of half extents `half_m` around the origin of `world_from_local` (rigid: rotation and translation),
// six outward grid faces of cells about `cell_m`, each face mapped with `metres_per_unit` along its own
// edges (image up = the face's edge_v).
void AppendBox(MeshInstance& mesh, const glm::mat4& world_from_local, glm::vec3 half_m, float cell_m,
               float metres_per_unit);

// One point of a profile revolved around the local +Y axis: at distance radius_m from the axis and height
// height_m, with the profile's outward normal (radial, y) (need not be unit). A point with radius 0 is a
// pole.
struct ProfilePoint {
  float radius_m = 0.0f;
  float height_m = 0.0f;
  glm::vec2 normal{1.0f, 0.0f};
};

// Revolves `profile` (at least 2 points, top to bottom or in any order: orientation is fixed by the normals)
// with `segments` >= 3 steps around +Y, then maps it by `world_from_local` (any invertible affine matrix
// with positive determinant; normals by its inverse transpose). u = angle / 2 pi, v = point index /
// (points - 1); the seam's vertices are duplicated.
void AppendLathe(MeshInstance& mesh, const glm::mat4& world_from_local, std::span<const ProfilePoint> profile,
                 int segments);

// A unit sphere mapped by `world_from_unit` (an ellipsoid under non-uniform scale), `rings` >= 2 latitude
// steps from pole to pole.
void AppendEllipsoid(MeshInstance& mesh, const glm::mat4& world_from_unit, int segments, int rings);
void AppendSphere(MeshInstance& mesh, glm::vec3 centre, float radius_m, int segments, int rings);

// A capsule: a cylinder of radius_m from a to b (a != b) with hemispherical caps, `cap_rings` >= 1 latitude
// steps per cap.
void AppendCapsule(MeshInstance& mesh, glm::vec3 a, glm::vec3 b, float radius_m, int segments, int cap_rings);

// A torus around the local +Y axis of `world_from_local`: tube of tube_radius_m at major_radius_m from the
// axis, `tube_segments` >= 3 steps around the tube.
void AppendTorus(MeshInstance& mesh, const glm::mat4& world_from_local, float major_radius_m,
                 float tube_radius_m, int segments, int tube_segments);

// Sets COLOR_0 to white for every vertex and, when `keep_tangents` is false, clears the tangents (glTF
// meshes without a normal map usually carry none).
void FinishMesh(MeshInstance& mesh, bool keep_tangents);

// A rigid transform: rotation of `angle_rad` about `axis` (unit), then translation by `translation`.
glm::mat4 RigidTransform(glm::vec3 translation, glm::vec3 axis, float angle_rad);

// The rotation that takes +Y to `direction` (unit), as a matrix with translation `origin`.
glm::mat4 FrameAlongY(glm::vec3 origin, glm::vec3 direction);

}  // namespace xs::scenes::mesh
