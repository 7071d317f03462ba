// The one Embree 3 set-up of the bakes (embree_occlusion.h's OcclusionScene, the light-map tracer
// lightmap/lightmap_tracer.h): a device and a scene built the deterministic way, triangle meshes attached,
// the scene committed. Owns: the device configuration (threads=1), the scene flags (RTC_SCENE_FLAG_ROBUST),
// the buffer copying and the error texts. Internal to bake/ (it includes Embree's header; the public bake
// headers keep it out).
#pragma once

#include <embree3/rtcore.h>

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include <glm/glm.hpp>

#include "core/expected.h"
#include "core/status.h"

namespace xs::bake {

// Owns a device and its scene; releases both.
struct EmbreeScene {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  EmbreeScene() = default;
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;
  ~EmbreeScene();
};

// Fills an empty `scene` with a new device ("threads=1": the BVH is the same on every run) and an empty
// robust scene. Errors "<what>: Embree device creation failed" / "... scene creation failed".
core::Status OpenEmbreeScene(EmbreeScene& scene, std::string_view what);

// Attaches one triangle mesh (positions copied as float3, indices as uint3), at geometry id `id` when given
// (else Embree's next id). An empty index list attaches nothing. Errors name `what` and `mesh_name`.
core::Status AttachEmbreeTriangles(EmbreeScene& scene, std::span<const glm::vec3> positions,
                                   std::span<const uint32_t> indices, std::optional<unsigned> id,
                                   std::string_view what, std::string_view mesh_name);

// Commits the scene; "<what>: Embree error N building the scene" when the device reports one.
core::Status CommitEmbreeScene(EmbreeScene& scene, std::string_view what);

}  // namespace xs::bake
