#include "bake/lightmap/lightmap_tracer.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <limits>
#include <string>
#include <utility>

namespace xs::bake {

struct LightmapTracer::Handles {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  const Scene* source = nullptr;
  Handles() = default;
  Handles(const Handles&) = delete;
  Handles& operator=(const Handles&) = delete;
  ~Handles() {
    if (scene != nullptr) rtcReleaseScene(scene);
    if (device != nullptr) rtcReleaseDevice(device);
  }
};

LightmapTracer::LightmapTracer(std::unique_ptr<Handles> handles) : handles_(std::move(handles)) {}
LightmapTracer::LightmapTracer(LightmapTracer&&) noexcept = default;
LightmapTracer& LightmapTracer::operator=(LightmapTracer&&) noexcept = default;
LightmapTracer::~LightmapTracer() = default;

Expected<LightmapTracer> LightmapTracer::Build(const Scene& scene, const std::vector<bool>& include) {
  auto handles = std::make_unique<Handles>();
  handles->source = &scene;
  handles->device = rtcNewDevice("threads=1");
  if (handles->device == nullptr) return MakeError("light-map bake: Embree device creation failed");
  handles->scene = rtcNewScene(handles->device);
  if (handles->scene == nullptr) return MakeError("light-map bake: Embree scene creation failed");
  rtcSetSceneFlags(handles->scene, RTC_SCENE_FLAG_ROBUST);
  glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
  for (size_t m = 0; m < scene.meshes.size(); ++m) {
    const MeshInstance& mesh = scene.meshes[m];
    if (!include[m] || mesh.indices.empty()) continue;
    RTCGeometry geom = rtcNewGeometry(handles->device, RTC_GEOMETRY_TYPE_TRIANGLE);
    if (geom == nullptr) return MakeError("light-map bake: Embree could not create a geometry");
    auto* vb = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                           3 * sizeof(float), mesh.positions.size()));
    auto* ib = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
        geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), mesh.indices.size() / 3));
    if (vb == nullptr || ib == nullptr) {
      rtcReleaseGeometry(geom);
      return MakeError("light-map bake: Embree could not allocate buffers for mesh '" + mesh.name + "'");
    }
    for (size_t v = 0; v < mesh.positions.size(); ++v) {
      for (int c = 0; c < 3; ++c) vb[3 * v + static_cast<size_t>(c)] = mesh.positions[v][c];
      lo = glm::min(lo, glm::dvec3(mesh.positions[v]));
      hi = glm::max(hi, glm::dvec3(mesh.positions[v]));
    }
    std::copy(mesh.indices.begin(), mesh.indices.end(), ib);
    rtcCommitGeometry(geom);
    rtcAttachGeometryByID(handles->scene, geom, static_cast<unsigned>(m));
    rtcReleaseGeometry(geom);
  }
  rtcCommitScene(handles->scene);
  if (const RTCError err = rtcGetDeviceError(handles->device); err != RTC_ERROR_NONE) {
    return MakeError("light-map bake: Embree error " + std::to_string(static_cast<int>(err)) +
                     " building the scene");
  }
  LightmapTracer tracer(std::move(handles));
  const double diagonal = lo.x <= hi.x ? glm::length(hi - lo) : 0.0;
  tracer.epsilon_ = std::max(1e-5 * diagonal, 1e-5);
  return tracer;
}

namespace {

RTCRay MakeRay(const glm::dvec3& origin, const glm::dvec3& direction, double tfar) {
  RTCRay ray{};
  ray.org_x = static_cast<float>(origin.x);
  ray.org_y = static_cast<float>(origin.y);
  ray.org_z = static_cast<float>(origin.z);
  ray.tnear = 0.0f;
  ray.dir_x = static_cast<float>(direction.x);
  ray.dir_y = static_cast<float>(direction.y);
  ray.dir_z = static_cast<float>(direction.z);
  ray.tfar = static_cast<float>(tfar);
  ray.mask = 0xFFFFFFFFu;
  return ray;
}

}  // namespace

LightmapHit LightmapTracer::Intersect(const glm::dvec3& origin, const glm::dvec3& direction,
                                      double tfar) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rayhit{};
  rayhit.ray = MakeRay(origin, direction, tfar);
  rayhit.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(handles_->scene, &context, &rayhit);
  LightmapHit hit;
  if (rayhit.hit.geomID == RTC_INVALID_GEOMETRY_ID) return hit;
  hit.hit = true;
  hit.mesh = rayhit.hit.geomID;
  hit.triangle = rayhit.hit.primID;
  hit.t = rayhit.ray.tfar;
  hit.b1 = rayhit.hit.u;
  hit.b2 = rayhit.hit.v;
  const MeshInstance& mesh = handles_->source->meshes[hit.mesh];
  const glm::dvec3 a(mesh.positions[mesh.indices[3 * hit.triangle]]);
  const glm::dvec3 b(mesh.positions[mesh.indices[3 * hit.triangle + 1]]);
  const glm::dvec3 c(mesh.positions[mesh.indices[3 * hit.triangle + 2]]);
  hit.front = glm::dot(glm::cross(b - a, c - a), direction) < 0.0;
  return hit;
}

bool LightmapTracer::Occluded(const glm::dvec3& origin, const glm::dvec3& direction, double tfar) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRay ray = MakeRay(origin, direction, tfar);
  rtcOccluded1(handles_->scene, &context, &ray);
  return ray.tfar < 0.0f;
}

}  // namespace xs::bake
