#include "scenes/mesh_builder.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <numbers>

#include <glm/gtc/matrix_transform.hpp>
#include "shaders_cpp/math/transcendentals_f64.h"

namespace xs::scenes::mesh {
namespace {

void Check(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "mesh_builder: check failed: %s\n", what);
    std::abort();
  }
}

uint32_t AddVertex(MeshInstance& mesh, glm::vec3 p, glm::vec3 n, glm::vec4 t, glm::vec2 uv) {
  const auto index = static_cast<uint32_t>(mesh.positions.size());
  mesh.positions.push_back(p);
  mesh.normals.push_back(n);
  mesh.tangents.push_back(t);
  mesh.texcoords0.push_back(uv);
  return index;
}

// Emits (a, b, c) counter-clockwise about the vertex normals' sum; skips degenerate triangles.
void EmitTriangle(MeshInstance& mesh, uint32_t a, uint32_t b, uint32_t c) {
  const glm::vec3 pa = mesh.positions[a], pb = mesh.positions[b], pc = mesh.positions[c];
  const glm::vec3 geometric = glm::cross(pb - pa, pc - pa);
  if (glm::length(geometric) < kMinDoubledAreaM2) return;
  const glm::vec3 normal_sum = mesh.normals[a] + mesh.normals[b] + mesh.normals[c];
  if (glm::dot(geometric, normal_sum) < 0.0f) std::swap(b, c);
  mesh.indices.insert(mesh.indices.end(), {a, b, c});
}

// The tangent along `u_dir` made orthogonal to `n`, and the handedness that puts cross(n, t) * w along
// `image_up` (the direction of decreasing v).
glm::vec4 TangentFrame(glm::vec3 n, glm::vec3 u_dir, glm::vec3 image_up) {
  glm::vec3 t = u_dir - n * glm::dot(n, u_dir);
  const float length = glm::length(t);
  if (length < 1e-6f) {  // u_dir along n: any perpendicular
    t = std::abs(n.x) < 0.9f ? glm::cross(n, glm::vec3(1.0f, 0.0f, 0.0f))
                             : glm::cross(n, glm::vec3(0.0f, 1.0f, 0.0f));
    t = glm::normalize(t);
  } else {
    t /= length;
  }
  const float w = glm::dot(glm::cross(n, t), image_up) >= 0.0f ? 1.0f : -1.0f;
  return {t, w};
}

}  // namespace

int CellsFor(float length_m, float cell_m) {
  Check(cell_m > 0.0f && length_m >= 0.0f, "CellsFor: positive sizes");
  return std::max(1, static_cast<int>(std::lround(length_m / cell_m)));
}

std::vector<float> GradedStops(std::span<const GridSpan> spans) {
  std::vector<float> stops = {0.0f};
  double start = 0.0;
  for (const GridSpan& span : spans) {
    const int cells = CellsFor(span.length_m, span.cell_m);
    for (int i = 1; i <= cells; ++i) {
      stops.push_back(static_cast<float>(start + double{span.length_m} * i / cells));
    }
    start += span.length_m;
  }
  return stops;
}

GridQuad MakeGridQuad(glm::vec3 origin, glm::vec3 edge_u, glm::vec3 edge_v, float cell_m) {
  GridQuad quad;
  quad.origin = origin;
  quad.edge_u = edge_u;
  quad.edge_v = edge_v;
  quad.cells_u = CellsFor(glm::length(edge_u), cell_m);
  quad.cells_v = CellsFor(glm::length(edge_v), cell_m);
  return quad;
}

// Grid lines along an edge: the given stops (checked), else `cells` equal cells.
std::vector<float> GridLines(const std::vector<float>& stops, int cells, float length) {
  if (stops.empty()) {
    Check(cells >= 1, "AppendGridQuad: at least one cell");
    std::vector<float> lines;
    for (int i = 0; i <= cells; ++i)
      lines.push_back(length * static_cast<float>(i) / static_cast<float>(cells));
    lines.back() = length;
    return lines;
  }
  Check(stops.size() >= 2 && stops.front() == 0.0f, "AppendGridQuad: stops from 0");
  for (size_t i = 1; i < stops.size(); ++i)
    Check(stops[i] > stops[i - 1], "AppendGridQuad: increasing stops");
  Check(std::abs(stops.back() - length) <= 1e-4f * std::max(1.0f, length),
        "AppendGridQuad: stops end at the edge");
  return stops;
}

void AppendGridQuad(MeshInstance& mesh, const GridQuad& quad, const PlanarUv& uv) {
  const glm::vec3 cross_uv = glm::cross(quad.edge_u, quad.edge_v);
  Check(glm::length(cross_uv) > kMinDoubledAreaM2, "AppendGridQuad: edges span a plane");
  const glm::vec3 n = glm::normalize(cross_uv);
  const glm::vec4 tangent = TangentFrame(n, uv.u_axis, -uv.v_axis);
  const float length_u = glm::length(quad.edge_u), length_v = glm::length(quad.edge_v);
  const std::vector<float> lines_u = GridLines(quad.u_stops_m, quad.cells_u, length_u);
  const std::vector<float> lines_v = GridLines(quad.v_stops_m, quad.cells_v, length_v);
  const size_t cu = lines_u.size() - 1, cv = lines_v.size() - 1;

  const auto in_hole = [&](size_t i, size_t j) {
    const float su = 0.5f * (lines_u[i] + lines_u[i + 1]);
    const float sv = 0.5f * (lines_v[j] + lines_v[j + 1]);
    for (const GridHole& hole : quad.holes) {
      if (su > hole.u0_m && su < hole.u1_m && sv > hole.v0_m && sv < hole.v1_m) return true;
    }
    return false;
  };
  constexpr uint32_t kNone = std::numeric_limits<uint32_t>::max();
  std::vector<uint32_t> vertex((cu + 1) * (cv + 1), kNone);
  const auto vertex_at = [&](size_t i, size_t j) {
    uint32_t& slot = vertex[j * (cu + 1) + i];
    if (slot == kNone) {
      const glm::vec3 p =
          quad.origin + quad.edge_u * (lines_u[i] / length_u) + quad.edge_v * (lines_v[j] / length_v);
      const glm::vec2 texcoord(glm::dot(p, uv.u_axis) / uv.metres_per_unit,
                               glm::dot(p, uv.v_axis) / uv.metres_per_unit);
      slot = AddVertex(mesh, p, n, tangent, texcoord);
    }
    return slot;
  };
  for (size_t j = 0; j < cv; ++j) {
    for (size_t i = 0; i < cu; ++i) {
      if (in_hole(i, j)) continue;
      const uint32_t v00 = vertex_at(i, j), v10 = vertex_at(i + 1, j);
      const uint32_t v11 = vertex_at(i + 1, j + 1), v01 = vertex_at(i, j + 1);
      EmitTriangle(mesh, v00, v10, v11);
      EmitTriangle(mesh, v00, v11, v01);
    }
  }
}

void AppendBox(MeshInstance& mesh, const glm::mat4& world_from_local, glm::vec3 half_m, float cell_m,
               float metres_per_unit) {
  struct Face {
    glm::vec3 n, u, up;  // cross(u, up) = n
  };
  static constexpr Face kFaces[6] = {
      {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}}, {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
      {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},  {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
      {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}}, {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
  };
  const glm::mat3 rotation(world_from_local);
  const glm::vec3 centre(world_from_local[3]);
  for (const Face& face : kFaces) {
    const float hn = glm::dot(glm::abs(face.n), half_m);
    const float hu = glm::dot(glm::abs(face.u), half_m);
    const float hup = glm::dot(glm::abs(face.up), half_m);
    const glm::vec3 local_origin = face.n * hn - face.u * hu - face.up * hup;
    const glm::vec3 u_world = glm::normalize(rotation * face.u);
    const glm::vec3 up_world = glm::normalize(rotation * face.up);
    GridQuad quad = MakeGridQuad(centre + rotation * local_origin, u_world * (2.0f * hu),
                                 up_world * (2.0f * hup), cell_m);
    AppendGridQuad(mesh, quad, PlanarUv{u_world, -up_world, metres_per_unit});
  }
}

void AppendLathe(MeshInstance& mesh, const glm::mat4& world_from_local, std::span<const ProfilePoint> profile,
                 int segments) {
  Check(profile.size() >= 2 && segments >= 3, "AppendLathe: >= 2 profile points and >= 3 segments");
  const glm::mat3 linear(world_from_local);
  Check(glm::determinant(linear) > 0.0f, "AppendLathe: transform with positive determinant");
  const glm::mat3 normal_matrix = glm::transpose(glm::inverse(linear));
  const size_t points = profile.size();
  const auto seg = static_cast<size_t>(segments);
  const uint32_t first = static_cast<uint32_t>(mesh.positions.size());
  for (size_t k = 0; k < points; ++k) {
    const ProfilePoint& pp = profile[k];
    const ProfilePoint& prev = profile[k == 0 ? 0 : k - 1];
    const ProfilePoint& next = profile[k + 1 == points ? k : k + 1];
    const float dr = next.radius_m - prev.radius_m, dh = next.height_m - prev.height_m;
    // cross(n, t) . dP/dk = dr * n_y - dh * n_r (see the derivation in the header's tangent rule): w puts
    // the bitangent against increasing v.
    const float w = dr * pp.normal.y - dh * pp.normal.x > 0.0f ? -1.0f : 1.0f;
    const float v = static_cast<float>(k) / static_cast<float>(points - 1);
    for (size_t j = 0; j <= seg; ++j) {
      const double phi = 2.0 * std::numbers::pi * static_cast<double>(j) / static_cast<double>(seg);
      const auto c = static_cast<float>(shaders::CosD(phi)), s = static_cast<float>(shaders::SinD(phi));
      const glm::vec3 p_local(pp.radius_m * c, pp.height_m, pp.radius_m * s);
      const glm::vec3 n_local(pp.normal.x * c, pp.normal.y, pp.normal.x * s);
      const glm::vec3 t_local(-s, 0.0f, c);
      const glm::vec3 p = glm::vec3(world_from_local * glm::vec4(p_local, 1.0f));
      const glm::vec3 n = glm::normalize(normal_matrix * n_local);
      glm::vec3 t = linear * t_local;
      t = glm::normalize(t - n * glm::dot(n, t));
      AddVertex(mesh, p, n, glm::vec4(t, w), {static_cast<float>(j) / static_cast<float>(seg), v});
    }
  }
  const auto at = [&](size_t k, size_t j) { return first + static_cast<uint32_t>(k * (seg + 1) + j); };
  for (size_t k = 0; k + 1 < points; ++k) {
    for (size_t j = 0; j < seg; ++j) {
      EmitTriangle(mesh, at(k, j), at(k + 1, j), at(k + 1, j + 1));
      EmitTriangle(mesh, at(k, j), at(k + 1, j + 1), at(k, j + 1));
    }
  }
}

void AppendEllipsoid(MeshInstance& mesh, const glm::mat4& world_from_unit, int segments, int rings) {
  Check(rings >= 2, "AppendEllipsoid: rings >= 2");
  std::vector<ProfilePoint> profile;
  for (int k = 0; k <= rings; ++k) {
    const double theta = std::numbers::pi * k / rings;
    const float r = (k == 0 || k == rings) ? 0.0f : static_cast<float>(shaders::SinD(theta));
    const auto h = static_cast<float>(shaders::CosD(theta));
    profile.push_back({r, h, {r, h}});
  }
  AppendLathe(mesh, world_from_unit, profile, segments);
}

void AppendSphere(MeshInstance& mesh, glm::vec3 centre, float radius_m, int segments, int rings) {
  glm::mat4 m = glm::translate(glm::mat4(1.0f), centre);
  m = glm::scale(m, glm::vec3(radius_m));
  AppendEllipsoid(mesh, m, segments, rings);
}

void AppendCapsule(MeshInstance& mesh, glm::vec3 a, glm::vec3 b, float radius_m, int segments,
                   int cap_rings) {
  Check(cap_rings >= 1 && radius_m > 0.0f, "AppendCapsule: cap_rings >= 1, radius > 0");
  const float length = glm::length(b - a);
  Check(length > 0.0f, "AppendCapsule: distinct end points");
  std::vector<ProfilePoint> profile;
  for (int k = 0; k <= cap_rings; ++k) {  // top cap, pole to equator
    const double theta = 0.5 * std::numbers::pi * k / cap_rings;
    const float r = k == 0 ? 0.0f : static_cast<float>(shaders::SinD(theta));
    const auto h = k == cap_rings ? 0.0f : static_cast<float>(shaders::CosD(theta));
    profile.push_back({radius_m * r, length + radius_m * h, {r, h}});
  }
  for (int k = 0; k <= cap_rings; ++k) {  // bottom cap, equator to pole
    const double theta = 0.5 * std::numbers::pi * (1.0 + static_cast<double>(k) / cap_rings);
    const float r = k == cap_rings ? 0.0f : static_cast<float>(shaders::SinD(theta));
    const auto h = k == 0 ? 0.0f : static_cast<float>(shaders::CosD(theta));
    profile.push_back({radius_m * r, radius_m * h, {r, h}});
  }
  AppendLathe(mesh, FrameAlongY(a, (b - a) / length), profile, segments);
}

void AppendTorus(MeshInstance& mesh, const glm::mat4& world_from_local, float major_radius_m,
                 float tube_radius_m, int segments, int tube_segments) {
  Check(tube_segments >= 3 && tube_radius_m > 0.0f && major_radius_m > tube_radius_m,
        "AppendTorus: tube_segments >= 3, 0 < tube radius < major radius");
  std::vector<ProfilePoint> profile;
  for (int k = 0; k <= tube_segments; ++k) {
    const double alpha = 2.0 * std::numbers::pi * k / tube_segments;
    const auto c = static_cast<float>(shaders::CosD(alpha)), s = static_cast<float>(shaders::SinD(alpha));
    profile.push_back({major_radius_m + tube_radius_m * c, tube_radius_m * s, {c, s}});
  }
  AppendLathe(mesh, world_from_local, profile, segments);
}

void FinishMesh(MeshInstance& mesh, bool keep_tangents) {
  mesh.colors.assign(mesh.positions.size(), glm::vec4(1.0f));
  if (!keep_tangents) mesh.tangents.clear();
}

glm::mat4 RigidTransform(glm::vec3 translation, glm::vec3 axis, float angle_rad) {
  // Rodrigues' rotation about the normalised axis (glm::rotate's formula) with the project's sin and cos.
  const float c = shaders::Cos(angle_rad), s = shaders::Sin(angle_rad);
  const glm::vec3 a = glm::normalize(axis);
  const glm::vec3 t = (1.0f - c) * a;
  glm::mat4 m(1.0f);  // column-major: m[column][row]
  m[0] = glm::vec4(c + t.x * a.x, t.x * a.y + s * a.z, t.x * a.z - s * a.y, 0.0f);
  m[1] = glm::vec4(t.y * a.x - s * a.z, c + t.y * a.y, t.y * a.z + s * a.x, 0.0f);
  m[2] = glm::vec4(t.z * a.x + s * a.y, t.z * a.y - s * a.x, c + t.z * a.z, 0.0f);
  m[3] = glm::vec4(translation, 1.0f);
  return m;
}

glm::mat4 FrameAlongY(glm::vec3 origin, glm::vec3 direction) {
  const glm::vec3 y = glm::normalize(direction);
  const glm::vec3 helper = std::abs(y.x) < 0.9f ? glm::vec3(1.0f, 0.0f, 0.0f) : glm::vec3(0.0f, 0.0f, 1.0f);
  const glm::vec3 z = glm::normalize(glm::cross(helper, y));
  const glm::vec3 x = glm::cross(y, z);
  glm::mat4 m(1.0f);
  m[0] = glm::vec4(x, 0.0f);
  m[1] = glm::vec4(y, 0.0f);
  m[2] = glm::vec4(z, 0.0f);
  m[3] = glm::vec4(origin, 1.0f);
  return m;
}

}  // namespace xs::scenes::mesh
