// Small scenes for the light-map bake's tests (tests/bake/lightmap_*_test.cpp): quads cut into cells, an
// inward box, materials, a uniform sky, and a whole bake in one call. Test-only.
#pragma once

#include <memory>

#include <gtest/gtest.h>

#include "bake/lightmap/lightmap_bake.h"
#include "scenes/mesh_builder.h"
#include "shaders_cpp/math/sh_basis.h"

namespace xs::bake::test {

// A quad origin + s·u + t·v facing cross(u, v), cut into cells of about `cell` metres.
inline void AddQuad(scenes::MeshInstance& mesh, glm::vec3 origin, glm::vec3 u, glm::vec3 v,
                    float cell = 0.5f) {
  scenes::mesh::AppendGridQuad(mesh, scenes::mesh::MakeGridQuad(origin, u, v, cell),
                               scenes::mesh::PlanarUv{});
}

// The six inward faces of the box [lo, lo + size]; `skip_x_max` leaves out the face at x = lo.x + size.
inline void AddInwardBox(scenes::MeshInstance& mesh, glm::vec3 lo, float size, bool skip_x_max = false) {
  const float s = size;
  AddQuad(mesh, lo, {0, 0, s}, {s, 0, 0});                                        // floor, +y
  AddQuad(mesh, lo + glm::vec3(0, s, 0), {s, 0, 0}, {0, 0, s});                   // ceiling, -y
  AddQuad(mesh, lo, {0, s, 0}, {0, 0, s});                                        // x = lo, +x
  if (!skip_x_max) AddQuad(mesh, lo + glm::vec3(s, 0, 0), {0, 0, s}, {0, s, 0});  // x = hi, -x
  AddQuad(mesh, lo, {s, 0, 0}, {0, s, 0});                                        // z = lo, +z
  AddQuad(mesh, lo + glm::vec3(0, 0, s), {0, s, 0}, {s, 0, 0});                   // z = hi, -z
}

inline int AddMaterial(scenes::Scene& scene, glm::vec3 albedo, glm::vec3 emission) {
  scenes::SceneMaterial m;
  m.base_color_factor = glm::vec4(albedo, 1.0f);
  m.metallic_factor = 0.0f;
  m.emissive_factor = emission;
  scene.materials.push_back(m);
  return static_cast<int>(scene.materials.size()) - 1;
}

inline scenes::Scene UniformSkyScene(float sky) {
  scenes::Scene scene;
  scene.source = "test";
  scene.environment.kind = scenes::EnvironmentKind::kUniform;
  scene.environment.uniform_radiance = glm::vec3(sky);
  return scene;
}

inline void Push(scenes::Scene& scene, scenes::MeshInstance mesh, int material, const char* name) {
  mesh.name = name;
  mesh.material = material;
  mesh.node = mesh.mesh = static_cast<int>(scene.meshes.size());
  mesh.primitive = 0;
  scene.meshes.push_back(std::move(mesh));
}

struct Baked {
  std::unique_ptr<LightmapSession> session;
  LightmapResult result;
};

inline Baked Bake(const scenes::Scene& scene, const LightmapOptions& options) {
  core::Expected<std::unique_ptr<LightmapSession>> session = LightmapSession::Prepare(scene, options);
  EXPECT_TRUE(session) << (session ? "" : session.error().message);
  Baked b;
  b.session = std::move(session.value());
  b.result = FinishLightmap(b.session->Plan(), b.session->BakeShard(0, 1, {}));
  return b;
}

inline shaders::ShRgb9 TexelSh(const LightmapPageImage& page, size_t at) {
  shaders::ShRgb9 sh{};
  for (size_t i = 0; i < 9; ++i)
    sh[i] = glm::dvec3(page.sh[3 * i][at], page.sh[3 * i + 1][at], page.sh[3 * i + 2][at]);
  return sh;
}

}  // namespace xs::bake::test
