#include "bake/embree_occlusion.h"

#include <embree3/rtcore.h>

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

struct OcclusionScene::Handles {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  Handles() = default;
  Handles(const Handles&) = delete;
  Handles& operator=(const Handles&) = delete;
  ~Handles() {
    if (scene != nullptr) rtcReleaseScene(scene);
    if (device != nullptr) rtcReleaseDevice(device);
  }
};

OcclusionScene::OcclusionScene(std::unique_ptr<Handles> handles) : handles_(std::move(handles)) {}
OcclusionScene::OcclusionScene(OcclusionScene&&) noexcept = default;
OcclusionScene& OcclusionScene::operator=(OcclusionScene&&) noexcept = default;
OcclusionScene::~OcclusionScene() = default;

namespace {

std::string AttachMesh(RTCDevice device, RTCScene scene, const PrtMeshView& mesh, std::string_view what) {
  if (mesh.indices.empty()) return {};
  RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  if (geom == nullptr) return std::string(what) + ": Embree could not create a geometry";
  auto* vb = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                         3 * sizeof(float), mesh.positions.size()));
  auto* ib = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                            3 * sizeof(unsigned), mesh.indices.size() / 3));
  if (vb == nullptr || ib == nullptr) {
    rtcReleaseGeometry(geom);
    return std::string(what) + ": Embree could not allocate buffers for mesh '" + MeshLabel(mesh) + "'";
  }
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    vb[3 * v + 0] = mesh.positions[v].x;
    vb[3 * v + 1] = mesh.positions[v].y;
    vb[3 * v + 2] = mesh.positions[v].z;
  }
  for (std::size_t i = 0; i < mesh.indices.size(); ++i) ib[i] = mesh.indices[i];
  rtcCommitGeometry(geom);
  rtcAttachGeometry(scene, geom);
  rtcReleaseGeometry(geom);
  return {};
}

}  // namespace

Expected<OcclusionScene> OcclusionScene::Build(std::span<const PrtMeshView> meshes, std::string_view what) {
  auto handles = std::make_unique<Handles>();
  handles->device = rtcNewDevice("threads=1");
  if (handles->device == nullptr) return MakeError(std::string(what) + ": Embree device creation failed");
  handles->scene = rtcNewScene(handles->device);
  if (handles->scene == nullptr) return MakeError(std::string(what) + ": Embree scene creation failed");
  rtcSetSceneFlags(handles->scene, RTC_SCENE_FLAG_ROBUST);
  for (const PrtMeshView& mesh : meshes) {
    if (std::string e = AttachMesh(handles->device, handles->scene, mesh, what); !e.empty()) {
      return MakeError(std::move(e));
    }
  }
  rtcCommitScene(handles->scene);
  if (const RTCError err = rtcGetDeviceError(handles->device); err != RTC_ERROR_NONE) {
    return MakeError(std::string(what) + ": Embree error " + std::to_string(static_cast<int>(err)) +
                     " building the scene");
  }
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
