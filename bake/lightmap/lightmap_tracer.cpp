#include "bake/lightmap/lightmap_tracer.h"

#include "bake/embree_scene.h"

#include <algorithm>
#include <limits>
#include <string>
#include <utility>

namespace xs::bake {

struct LightmapTracer::Handles : EmbreeScene {
  const scenes::Scene* source = nullptr;
};

LightmapTracer::LightmapTracer(std::unique_ptr<Handles> handles) : handles_(std::move(handles)) {}
LightmapTracer::LightmapTracer(LightmapTracer&&) noexcept = default;
LightmapTracer& LightmapTracer::operator=(LightmapTracer&&) noexcept = default;
LightmapTracer::~LightmapTracer() = default;

core::Expected<LightmapTracer> LightmapTracer::Build(const scenes::Scene& scene,
                                                     const std::vector<bool>& include) {
  constexpr std::string_view kWhat = "light-map bake";
  auto handles = std::make_unique<Handles>();
  if (core::Status s = OpenEmbreeScene(*handles, kWhat); !s) return s.error();
  handles->source = &scene;
  glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
  for (size_t m = 0; m < scene.meshes.size(); ++m) {
    const scenes::MeshInstance& mesh = scene.meshes[m];
    if (!include[m] || mesh.indices.empty()) continue;
    if (core::Status s = AttachEmbreeTriangles(*handles, mesh.positions, mesh.indices,
                                               static_cast<unsigned>(m), kWhat, mesh.name);
        !s)
      return s.error();
    for (const glm::vec3& p : mesh.positions) {
      lo = glm::min(lo, glm::dvec3(p));
      hi = glm::max(hi, glm::dvec3(p));
    }
  }
  if (core::Status s = CommitEmbreeScene(*handles, kWhat); !s) return s.error();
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
  const scenes::MeshInstance& mesh = handles_->source->meshes[hit.mesh];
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
