// The `outdoor` built-in scene (described in scenes/builtin_scenes.h).

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <initializer_list>
#include <numbers>
#include <string>
#include <utility>

#include <glm/gtc/matrix_transform.hpp>

#include "scenes/builtin_assembly.h"
#include "scenes/builtin_scenes.h"
#include "scenes/mesh_builder.h"
#include "shaders_cpp/math/transcendentals.h"
#include "shaders_cpp/math/transcendentals_f64.h"

namespace xs::scenes::builtin_detail {

Scene MakeOutdoor() {
  Scene scene;
  scene.source = "outdoor";
  AddTextureSet(scene, kConcreteImage);

  SceneMaterial ground_m = Material("rough ground", {0.8f, 0.74f, 0.62f}, 0.0f, 0.95f);
  ground_m.base_color_texture = Texture(kConcreteImage);
  const int ground_mat = AddMaterial(scene, ground_m);
  MeshInstance ground = NewMesh(scene, "outdoor/ground", ground_mat);
  {
    // 1 m cells, 0.25 m where the objects stand and cast their shadows (per-vertex sun visibility), as one
    // graded lattice: u runs along +Z, v along +X (cross = +Y).
    mesh::GridQuad quad;
    quad.origin = {-30.0f, 0.0f, -30.0f};
    quad.edge_u = {0.0f, 0.0f, 60.0f};
    quad.edge_v = {60.0f, 0.0f, 0.0f};
    const mesh::GridSpan along_z[] = {
        {25.5f, 1.0f}, {8.5f, 0.25f}, {26.0f, 1.0f}};  // fine for z in [-4.5, 4]
    const mesh::GridSpan along_x[] = {
        {24.0f, 1.0f}, {13.5f, 0.25f}, {22.5f, 1.0f}};  // fine for x in [-6, 7.5]
    quad.u_stops_m = mesh::GradedStops(along_z);
    quad.v_stops_m = mesh::GradedStops(along_x);
    mesh::AppendGridQuad(ground, quad, mesh::PlanarUv{{1.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 1.0f}, 2.0f});
  }
  PushMesh(scene, std::move(ground));
  // A wall around the yard, a little above eye height: it hides the ground plane's edge (beyond it the sky
  // map's ground_radiance would show as a band below the horizon, flat where the plane has grazing sheen).
  SceneMaterial yard_wall_m = Material("yard wall", glm::vec3(0.9f), 0.0f, 0.9f);
  yard_wall_m.base_color_texture = Texture(kConcreteImage);
  const int yard_wall_mat = AddMaterial(scene, yard_wall_m);
  MeshInstance yard_wall = NewMesh(scene, "outdoor/yard wall", yard_wall_mat);
  constexpr float kWallM = 2.2f;
  AppendRect(yard_wall, {-30, 0, -30}, {30, kWallM, -30}, {0, 0, 1}, 1.0f, 2.0f);
  AppendRect(yard_wall, {-30, 0, 30}, {30, kWallM, 30}, {0, 0, -1}, 1.0f, 2.0f);
  AppendRect(yard_wall, {-30, 0, -30}, {-30, kWallM, 30}, {1, 0, 0}, 1.0f, 2.0f);
  AppendRect(yard_wall, {30, 0, -30}, {30, kWallM, 30}, {-1, 0, 0}, 1.0f, 2.0f);
  PushMesh(scene, std::move(yard_wall));

  // Two rows of spheres: red dielectric in front, gold metal behind, roughness 0.05 ... 1 left to right.
  constexpr std::array<float, 5> kRoughness = {0.05f, 0.25f, 0.5f, 0.75f, 1.0f};
  constexpr float kRadius = 0.45f;
  for (int row = 0; row < 2; ++row) {
    for (size_t i = 0; i < kRoughness.size(); ++i) {
      const bool metal = row == 1;
      char name[64];
      std::snprintf(name, sizeof name, "%s roughness %.2f", metal ? "gold" : "red paint",
                    static_cast<double>(kRoughness[i]));
      const int mat = AddMaterial(
          scene, Material(name, metal ? glm::vec3(1.0f, 0.76f, 0.33f) : glm::vec3(0.6f, 0.05f, 0.035f),
                          metal ? 1.0f : 0.0f, kRoughness[i]));
      MeshInstance sphere = NewMesh(scene, std::string("outdoor/sphere ") + name, mat);
      const float x = (static_cast<float>(i) - 2.0f) * 1.2f;
      mesh::AppendSphere(sphere, {x, kRadius, metal ? -1.4f : 0.0f}, kRadius, 40, 20);
      PushMesh(scene, std::move(sphere));
    }
  }

  SceneMaterial block_m = Material("concrete block", glm::vec3(0.9f), 0.0f, 0.9f);
  block_m.base_color_texture = Texture(kConcreteImage);
  const int block_mat = AddMaterial(scene, block_m);
  const int blue_mat = AddMaterial(scene, Material("blue painted box", {0.05f, 0.12f, 0.4f}, 0.0f, 0.4f));
  MeshInstance block = NewMesh(scene, "outdoor/concrete block", block_mat);
  mesh::AppendBox(block, mesh::RigidTransform({-4.2f, 0.4f, -1.0f}, {0, 1, 0}, 25.0f * kDegToRad),
                  {0.6f, 0.4f, 0.4f}, 0.25f, 1.0f);
  PushMesh(scene, std::move(block));
  MeshInstance boxes = NewMesh(scene, "outdoor/painted boxes", blue_mat);
  mesh::AppendBox(boxes, mesh::RigidTransform({4.0f, 0.35f, 0.2f}, {0, 1, 0}, -15.0f * kDegToRad),
                  {0.35f, 0.35f, 0.35f}, 0.25f, 1.0f);
  mesh::AppendBox(boxes, mesh::RigidTransform({4.05f, 0.925f, 0.2f}, {0, 1, 0}, 20.0f * kDegToRad),
                  {0.22f, 0.225f, 0.22f}, 0.25f, 1.0f);
  PushMesh(scene, std::move(boxes));

  // A chrome ring standing upright behind the spheres and a brushed aluminium post.
  const int chrome_mat = AddMaterial(scene, Material("chrome", {0.95f, 0.95f, 0.95f}, 1.0f, 0.04f));
  const int alu_mat = AddMaterial(scene, Material("brushed aluminium", {0.91f, 0.92f, 0.92f}, 1.0f, 0.3f));
  MeshInstance ring = NewMesh(scene, "outdoor/chrome ring", chrome_mat);
  mesh::AppendTorus(ring, mesh::RigidTransform({0.0f, 0.8f, -3.2f}, {1, 0, 0}, 90.0f * kDegToRad), 0.62f,
                    0.18f, 64, 24);
  PushMesh(scene, std::move(ring));
  MeshInstance post = NewMesh(scene, "outdoor/aluminium post", alu_mat);
  mesh::AppendCapsule(post, {-2.9f, 0.22f, -3.4f}, {-2.9f, 2.2f, -3.4f}, 0.22f, 32, 8);
  PushMesh(scene, std::move(post));

  // Transparent: a glass sphere and a green glass cube.
  SceneMaterial glass_ball = Glass("glass ball", {0.85f, 0.92f, 1.0f}, 0.3f);
  glass_ball.double_sided = false;
  const int ball_mat = AddMaterial(scene, glass_ball);
  const int cube_mat = AddMaterial(scene, Glass("green glass cube", {0.3f, 0.75f, 0.4f}, 0.4f));
  MeshInstance ball = NewMesh(scene, "outdoor/glass ball", ball_mat);
  mesh::AppendSphere(ball, {2.3f, 0.55f, 1.6f}, 0.55f, 40, 20);
  PushMesh(scene, std::move(ball));
  MeshInstance cube = NewMesh(scene, "outdoor/glass cube", cube_mat);
  mesh::AppendBox(cube, mesh::RigidTransform({-2.0f, 0.4f, 1.7f}, {0, 1, 0}, 35.0f * kDegToRad),
                  {0.4f, 0.4f, 0.4f}, 1.0f, 1.0f);
  PushMesh(scene, std::move(cube));

  scene.environment.kind = EnvironmentKind::kPreetham;
  scene.environment.turbidity = 3.0;
  scene.environment.sun_direction = SunDirection(35.0, -55.0);
  scene.environment.sun_disk = true;
  scene.environment.sun_light = true;
  scene.environment.ground_radiance =
      OpenGroundRadiance(scene.environment, MeanLinearColor(scene.images[kConcreteImage]) *
                                                glm::vec3(ground_m.base_color_factor));
  Finish(scene, LookAtCamera("outdoor camera", {0.6f, 1.7f, 6.5f}, {0.0f, 0.6f, -1.0f}, 45.0f * kDegToRad,
                             0.1f, 200.0f));
  return scene;
}

}  // namespace xs::scenes::builtin_detail
