#include "bake/embree_occlusion.h"

#include "bake/embree_scene.h"

#include <cmath>
#include <limits>
#include <utility>

namespace xs::bake {
namespace {

bool Finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

std::string MeshLabel(const PrtMeshView& mesh) {
  return mesh.name.empty() ? std::string("<unnamed>") : mesh.name;
}

}  // namespace

OrthonormalFrame FrameAbout(const glm::dvec3& n) {
  const double sign = std::copysign(1.0, n.z);
  const double a = -1.0 / (sign + n.z);
  const double b = n.x * n.y * a;
  return OrthonormalFrame{glm::dvec3(1.0 + sign * n.x * n.x * a, sign * b, -sign * n.x),
                          glm::dvec3(b, sign + n.y * n.y * a, -n.y)};
}

std::string ValidateBakeMesh(const PrtMeshView& mesh, bool need_normals, std::string_view what) {
  const std::string label = std::string(what) + ": mesh '" + MeshLabel(mesh) + "': ";
  if (mesh.indices.size() % 3 != 0) {
    return label + "index count " + std::to_string(mesh.indices.size()) + " is not a multiple of 3";
  }
  for (std::size_t i = 0; i < mesh.indices.size(); ++i) {
    if (mesh.indices[i] >= mesh.positions.size()) {
      return label + "index " + std::to_string(i) + " (triangle " + std::to_string(i / 3) + ") is " +
             std::to_string(mesh.indices[i]) + ", out of range for " + std::to_string(mesh.positions.size()) +
             " vertices";
    }
  }
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    if (!Finite(mesh.positions[v])) return label + "position " + std::to_string(v) + " is not finite";
  }
  if (need_normals) {
    if (mesh.normals.size() != mesh.positions.size()) {
      return label + std::to_string(mesh.normals.size()) + " normals for " +
             std::to_string(mesh.positions.size()) + " positions";
    }
    for (std::size_t v = 0; v < mesh.normals.size(); ++v) {
      if (!Finite(mesh.normals[v])) return label + "normal " + std::to_string(v) + " is not finite";
    }
  }
  return {};
}

double BoundsDiagonal(std::span<const PrtMeshView> meshes) {
  glm::dvec3 lo(std::numeric_limits<double>::infinity());
  glm::dvec3 hi(-std::numeric_limits<double>::infinity());
  for (const PrtMeshView& mesh : meshes) {
    for (const glm::vec3& p : mesh.positions) {
      lo = glm::min(lo, glm::dvec3(p));
      hi = glm::max(hi, glm::dvec3(p));
    }
  }
  return lo.x <= hi.x ? glm::length(hi - lo) : 0.0;
}

struct OcclusionScene::Handles : EmbreeScene {};

OcclusionScene::OcclusionScene(std::unique_ptr<Handles> handles) : handles_(std::move(handles)) {}
OcclusionScene::OcclusionScene(OcclusionScene&&) noexcept = default;
OcclusionScene& OcclusionScene::operator=(OcclusionScene&&) noexcept = default;
OcclusionScene::~OcclusionScene() = default;

core::Expected<OcclusionScene> OcclusionScene::Build(std::span<const PrtMeshView> meshes,
                                                     std::string_view what) {
  auto handles = std::make_unique<Handles>();
  if (core::Status s = OpenEmbreeScene(*handles, what); !s) return s.error();
  for (const PrtMeshView& mesh : meshes) {
    if (core::Status s = AttachEmbreeTriangles(*handles, mesh.positions, mesh.indices, std::nullopt, what,
                                               MeshLabel(mesh));
        !s)
      return s.error();
  }
  if (core::Status s = CommitEmbreeScene(*handles, what); !s) return s.error();
  return OcclusionScene(std::move(handles));
}

bool OcclusionScene::Occluded(const glm::dvec3& origin, const glm::dvec3& direction, double tnear) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRay ray{};
  ray.org_x = static_cast<float>(origin.x);
  ray.org_y = static_cast<float>(origin.y);
  ray.org_z = static_cast<float>(origin.z);
  ray.tnear = static_cast<float>(tnear);
  ray.dir_x = static_cast<float>(direction.x);
  ray.dir_y = static_cast<float>(direction.y);
  ray.dir_z = static_cast<float>(direction.z);
  ray.time = 0.0f;
  ray.tfar = std::numeric_limits<float>::infinity();
  ray.mask = 0xFFFFFFFFu;
  ray.id = 0;
  ray.flags = 0;
  rtcOccluded1(handles_->scene, &context, &ray);
  return ray.tfar < 0.0f;  // occluded: Embree sets tfar = -inf
}

}  // namespace xs::bake
