#include "bake/embree_scene.h"

#include <algorithm>

namespace xs::bake {

EmbreeScene::~EmbreeScene() {
  if (scene != nullptr) rtcReleaseScene(scene);
  if (device != nullptr) rtcReleaseDevice(device);
}

core::Status OpenEmbreeScene(EmbreeScene& s, std::string_view what) {
  s.device = rtcNewDevice("threads=1");
  if (s.device == nullptr) return core::MakeError(std::string(what) + ": Embree device creation failed");
  s.scene = rtcNewScene(s.device);
  if (s.scene == nullptr) return core::MakeError(std::string(what) + ": Embree scene creation failed");
  rtcSetSceneFlags(s.scene, RTC_SCENE_FLAG_ROBUST);
  return core::OkStatus();
}

core::Status AttachEmbreeTriangles(EmbreeScene& scene, std::span<const glm::vec3> positions,
                                   std::span<const uint32_t> indices, std::optional<unsigned> id,
                                   std::string_view what, std::string_view mesh_name) {
  if (indices.empty()) return core::OkStatus();
  RTCGeometry geom = rtcNewGeometry(scene.device, RTC_GEOMETRY_TYPE_TRIANGLE);
  if (geom == nullptr) return core::MakeError(std::string(what) + ": Embree could not create a geometry");
  auto* vb = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                         3 * sizeof(float), positions.size()));
  auto* ib = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                            3 * sizeof(unsigned), indices.size() / 3));
  if (vb == nullptr || ib == nullptr) {
    rtcReleaseGeometry(geom);
    return core::MakeError(std::string(what) + ": Embree could not allocate buffers for mesh '" +
                           std::string(mesh_name) + "'");
  }
  for (size_t v = 0; v < positions.size(); ++v) {
    vb[3 * v + 0] = positions[v].x;
    vb[3 * v + 1] = positions[v].y;
    vb[3 * v + 2] = positions[v].z;
  }
  std::copy(indices.begin(), indices.end(), ib);
  rtcCommitGeometry(geom);
  if (id)
    rtcAttachGeometryByID(scene.scene, geom, *id);
  else
    rtcAttachGeometry(scene.scene, geom);
  rtcReleaseGeometry(geom);
  return core::OkStatus();
}

core::Status CommitEmbreeScene(EmbreeScene& scene, std::string_view what) {
  rtcCommitScene(scene.scene);
  if (const RTCError err = rtcGetDeviceError(scene.device); err != RTC_ERROR_NONE) {
    return core::MakeError(std::string(what) + ": Embree error " + std::to_string(static_cast<int>(err)) +
                           " building the scene");
  }
  return core::OkStatus();
}

}  // namespace xs::bake
