// The `hangar` built-in scene (described in scenes/builtin_scenes.h; its shell is HangarLayout there).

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
namespace {

constexpr float kCellM = 0.5f;

// The armoured figure, standing at `feet` and facing +Z turned by `yaw_rad` about +Y: boots, legs, torso,
// arms and helmet from capsules, ellipsoids and boxes in three materials.
void AddFigure(Scene& scene, glm::vec3 feet, float yaw_rad, int paint, int suit, int metal) {
  const glm::mat4 frame = mesh::RigidTransform(feet, {0.0f, 1.0f, 0.0f}, yaw_rad);
  const auto at = [&](glm::vec3 p) { return glm::vec3(frame * glm::vec4(p, 1.0f)); };
  const auto ellipsoid = [&](MeshInstance& m, glm::vec3 centre, glm::vec3 radii) {
    mesh::AppendEllipsoid(m, glm::scale(glm::translate(frame, centre), radii), 24, 12);
  };
  constexpr int kSeg = 20, kCap = 5;
  MeshInstance armour = NewMesh(scene, "hangar/figure armour", paint);
  MeshInstance body = NewMesh(scene, "hangar/figure undersuit", suit);
  MeshInstance trim = NewMesh(scene, "hangar/figure visor and metal", metal);
  for (float s : {-1.0f, 1.0f}) {
    mesh::AppendBox(armour, glm::translate(frame, {s * 0.16f, 0.075f, 0.04f}), {0.09f, 0.075f, 0.16f}, 1.0f,
                    1.0f);
    mesh::AppendCapsule(armour, at({s * 0.16f, 0.2f, 0.0f}), at({s * 0.16f, 0.5f, 0.01f}), 0.085f, kSeg,
                        kCap);
    ellipsoid(trim, {s * 0.16f, 0.56f, 0.06f}, {0.075f, 0.08f, 0.06f});  // knee plates
    mesh::AppendCapsule(body, at({s * 0.155f, 0.62f, 0.0f}), at({s * 0.14f, 0.93f, 0.0f}), 0.105f, kSeg,
                        kCap);
    ellipsoid(armour, {s * 0.15f, 0.86f, 0.05f}, {0.1f, 0.13f, 0.07f});  // thigh plates
    ellipsoid(armour, {s * 0.34f, 1.6f, 0.0f}, {0.15f, 0.11f, 0.15f});   // pauldrons
    mesh::AppendCapsule(body, at({s * 0.36f, 1.55f, 0.0f}), at({s * 0.4f, 1.28f, 0.0f}), 0.072f, kSeg, kCap);
    mesh::AppendCapsule(armour, at({s * 0.4f, 1.25f, 0.0f}), at({s * 0.38f, 0.99f, 0.08f}), 0.08f, kSeg,
                        kCap);
    ellipsoid(body, {s * 0.38f, 0.92f, 0.1f}, {0.055f, 0.07f, 0.06f});  // hands
  }
  mesh::AppendBox(body, glm::translate(frame, {0.0f, 1.02f, 0.0f}), {0.2f, 0.1f, 0.13f}, 1.0f,
                  1.0f);                                                                           // pelvis
  mesh::AppendCapsule(body, at({0.0f, 1.08f, 0.0f}), at({0.0f, 1.24f, 0.0f}), 0.15f, kSeg, kCap);  // abdomen
  ellipsoid(armour, {0.0f, 1.45f, 0.02f}, {0.28f, 0.22f, 0.17f});                                  // chest
  mesh::AppendBox(trim, glm::translate(frame, {0.0f, 1.46f, -0.2f}), {0.19f, 0.21f, 0.07f}, 1.0f,
                  1.0f);                                                                           // pack
  mesh::AppendCapsule(body, at({0.0f, 1.64f, 0.0f}), at({0.0f, 1.72f, 0.0f}), 0.07f, kSeg, kCap);  // neck
  ellipsoid(armour, {0.0f, 1.86f, 0.0f}, {0.14f, 0.16f, 0.15f});                                   // helmet
  ellipsoid(trim, {0.0f, 1.87f, 0.105f}, {0.11f, 0.06f, 0.06f});                                   // visor
  for (MeshInstance* figure : {&armour, &body, &trim}) figure->is_static = false;  // not in the light map
  PushMesh(scene, std::move(armour));
  PushMesh(scene, std::move(body));
  PushMesh(scene, std::move(trim));
}

// A vertical glass pane of width x height (metres) centred at `centre`, facing +Z turned by yaw about +Y.
void AddPane(Scene& scene, std::string name, int material, glm::vec3 centre, float width_m, float height_m,
             float yaw_rad) {
  MeshInstance pane = NewMesh(scene, std::move(name), material);
  const glm::vec3 u(shaders::Cos(yaw_rad), 0.0f, -shaders::Sin(yaw_rad));
  const glm::vec3 up(0.0f, 1.0f, 0.0f);
  mesh::GridQuad quad;
  quad.origin = centre - u * (0.5f * width_m) - up * (0.5f * height_m);
  quad.edge_u = u * width_m;
  quad.edge_v = up * height_m;
  mesh::AppendGridQuad(pane, quad, mesh::PlanarUv{u, -up, 1.0f});
  PushMesh(scene, std::move(pane));
}

// Emitter luminances (cd/m^2). For comparison: the sky through the opening is about 4 ... 10 kcd/m^2, the
// sunlit floor about 4 kcd/m^2, lamp-lit walls a few hundred. The bulbs are diffusers much dimmer than the
// candela of their lights would make a 6 cm sphere (I / (pi r^2) ~ 7e5 cd/m^2 for 8000 cd).
constexpr float kStripNits = 6000.0f, kSignNits = 1500.0f, kBulbNits = 20000.0f;

}  // namespace

Scene MakeHangar() {
  using L = HangarLayout;
  Scene scene;
  scene.source = "hangar";
  AddTextureSet(scene, kPanelMrImage);

  SceneMaterial floor_m = Material("concrete floor", glm::vec3(0.85f), 0.0f, 0.9f);
  floor_m.base_color_texture = Texture(kConcreteImage);
  SceneMaterial tiles_m = Material("polished floor tiles", glm::vec3(1.0f), 0.0f, 0.18f);
  tiles_m.base_color_texture = Texture(kTileImage);
  SceneMaterial wall_m = Material("concrete wall", glm::vec3(0.95f, 0.92f, 0.88f), 0.0f, 0.95f);
  wall_m.base_color_texture = Texture(kConcreteImage);
  SceneMaterial ceiling_m = Material("concrete ceiling", glm::vec3(0.6f), 0.0f, 0.9f);
  ceiling_m.base_color_texture = Texture(kConcreteImage);
  SceneMaterial panels_m = Material("painted metal wall panels", glm::vec3(0.2f, 0.25f, 0.3f), 1.0f, 1.0f);
  panels_m.normal_texture = Texture(kPanelNormalImage);
  panels_m.metallic_roughness_texture = Texture(kPanelMrImage);
  SceneMaterial apron_m = Material("sunlit apron", glm::vec3(1.0f, 0.97f, 0.9f), 0.0f, 0.95f);
  apron_m.base_color_texture = Texture(kConcreteImage);

  const int floor_mat = AddMaterial(scene, floor_m);
  const int tiles_mat = AddMaterial(scene, tiles_m);
  const int wall_mat = AddMaterial(scene, wall_m);
  const int ceiling_mat = AddMaterial(scene, ceiling_m);
  const int panels_mat = AddMaterial(scene, panels_m);
  const int apron_mat = AddMaterial(scene, apron_m);
  const int column_mat =
      AddMaterial(scene, Material("painted steel columns", {0.5f, 0.33f, 0.04f}, 0.0f, 0.5f));
  const int fixture_mat =
      AddMaterial(scene, Material("dark metal fixture", {0.25f, 0.25f, 0.26f}, 1.0f, 0.45f));
  const int paint_mat =
      AddMaterial(scene, Material("glossy armour paint", {0.11f, 0.2f, 0.06f}, 0.0f, 0.22f));
  const int suit_mat = AddMaterial(scene, Material("undersuit", {0.035f, 0.035f, 0.04f}, 0.0f, 0.7f));
  const int gold_mat = AddMaterial(scene, Material("gold visor metal", {1.0f, 0.76f, 0.33f}, 1.0f, 0.12f));
  const int clear_mat = AddMaterial(scene, Glass("clear glass", {0.9f, 0.95f, 1.0f}, 0.25f));
  const int teal_mat = AddMaterial(scene, Glass("teal glass", {0.15f, 0.6f, 0.55f}, 0.45f));
  const int amber_mat = AddMaterial(scene, Glass("amber glass", {0.9f, 0.5f, 0.12f}, 0.35f));
  const int strip_mat =
      AddMaterial(scene, Emissive("orange emissive strip", {1.0f, 0.42f, 0.1f}, kStripNits));
  const int sign_mat = AddMaterial(scene, Emissive("green emissive sign", {0.2f, 1.0f, 0.55f}, kSignNits));

  const float w = L::kHalfWidthM, h = L::kHeightM, d = L::kHalfDepthM;
  const float ow = L::kOpeningHalfWidthM, oh = L::kOpeningHeightM;
  const float bay_x = w + L::kBayDepthM, bz0 = L::kBayZ0M, bz1 = L::kBayZ1M, bh = L::kBayHeightM;
  constexpr float kStripHalfWidthM = 2.0f, kPanelTopM = 3.0f, kRevealM = 0.6f, kRevealCellM = 0.3f;

  // Floor: concrete with a polished tile strip down the middle; the bays' floors with it.
  MeshInstance floor = NewMesh(scene, "hangar/floor", floor_mat);
  AppendRect(floor, {-w, 0, -d}, {w, 0, d}, {0, 1, 0}, kCellM, 2.0f,
             {{{-kStripHalfWidthM, -1, -d - 1}, {kStripHalfWidthM, 1, d + 1}}});
  AppendRect(floor, {-bay_x, 0, bz0}, {-w, 0, bz1}, {0, 1, 0}, kCellM, 2.0f);
  AppendRect(floor, {w, 0, bz0}, {bay_x, 0, bz1}, {0, 1, 0}, kCellM, 2.0f);
  PushMesh(scene, std::move(floor));
  MeshInstance strip = NewMesh(scene, "hangar/polished strip", tiles_mat);
  AppendRect(strip, {-kStripHalfWidthM, 0, -d}, {kStripHalfWidthM, 0, d}, {0, 1, 0}, kCellM, 2.0f);
  PushMesh(scene, std::move(strip));

  // Walls: metal panels up to 3 m on the side walls, concrete above and elsewhere; holes for the bays and
  // the opening; the opening's reveals (0.6 m deep) and the bays' walls and ceilings.
  const Box3 left_bay{{-w - 1, -1, bz0}, {-w + 1, bh, bz1}}, right_bay{{w - 1, -1, bz0}, {w + 1, bh, bz1}};
  MeshInstance panels = NewMesh(scene, "hangar/metal wall panels", panels_mat);
  AppendRect(panels, {-w, 0, -d}, {-w, kPanelTopM, d}, {1, 0, 0}, kCellM, 3.0f, {left_bay});
  AppendRect(panels, {w, 0, -d}, {w, kPanelTopM, d}, {-1, 0, 0}, kCellM, 3.0f, {right_bay});
  PushMesh(scene, std::move(panels));
  MeshInstance walls = NewMesh(scene, "hangar/concrete walls", wall_mat);
  AppendRect(walls, {-w, kPanelTopM, -d}, {-w, h, d}, {1, 0, 0}, kCellM, 2.0f, {left_bay});
  AppendRect(walls, {w, kPanelTopM, -d}, {w, h, d}, {-1, 0, 0}, kCellM, 2.0f, {right_bay});
  AppendRect(walls, {-w, 0, d}, {w, h, d}, {0, 0, -1}, kCellM, 2.0f);
  AppendRect(walls, {-w, 0, -d}, {w, h, -d}, {0, 0, 1}, kCellM, 2.0f,
             {{{-ow, -1, -d - 1}, {ow, oh, -d + 1}}});
  AppendRect(walls, {-ow, 0, -d - kRevealM}, {-ow, oh, -d}, {1, 0, 0}, kRevealCellM, 2.0f);
  AppendRect(walls, {ow, 0, -d - kRevealM}, {ow, oh, -d}, {-1, 0, 0}, kRevealCellM, 2.0f);
  AppendRect(walls, {-ow, oh, -d - kRevealM}, {ow, oh, -d}, {0, -1, 0}, kRevealCellM, 2.0f);
  for (float s : {-1.0f, 1.0f}) {
    const float x_in = s * w, x_out = s * bay_x;
    const float x_lo = std::min(x_in, x_out), x_hi = std::max(x_in, x_out);
    AppendRect(walls, {x_out, 0, bz0}, {x_out, bh, bz1}, {-s, 0, 0}, kCellM, 2.0f);  // bay back wall
    AppendRect(walls, {x_lo, 0, bz0}, {x_hi, bh, bz0}, {0, 0, 1}, kCellM, 2.0f);     // bay sides
    AppendRect(walls, {x_lo, 0, bz1}, {x_hi, bh, bz1}, {0, 0, -1}, kCellM, 2.0f);
  }
  PushMesh(scene, std::move(walls));
  MeshInstance ceiling = NewMesh(scene, "hangar/ceiling", ceiling_mat);
  AppendRect(ceiling, {-w, h, -d}, {w, h, d}, {0, -1, 0}, kCellM, 3.0f);
  AppendRect(ceiling, {-bay_x, bh, bz0}, {-w, bh, bz1}, {0, -1, 0}, kCellM, 3.0f);
  AppendRect(ceiling, {w, bh, bz0}, {bay_x, bh, bz1}, {0, -1, 0}, kCellM, 3.0f);
  PushMesh(scene, std::move(ceiling));

  // The exterior: a closed skin around the shell and its bays (the far face flush with the reveals, the
  // opening cut out), two triangles per rectangle. It keeps per-vertex sun and sky visibility rays that start
  // exactly in an inner corner (where they leave through the neighbouring wall's plane at t = 0) from
  // escaping to the sky.
  MeshInstance skin = NewMesh(scene, "hangar/exterior", wall_mat);
  {
    constexpr float kSkinM = 0.3f, kOne = 1000.0f;  // kOne: one cell per rectangle
    const float sx = bay_x + kSkinM, sy0 = -kSkinM, sy1 = h + kSkinM, sz0 = -d - kRevealM, sz1 = d + kSkinM;
    AppendRect(skin, {-sx, sy0, sz0}, {-sx, sy1, sz1}, {-1, 0, 0}, kOne, 4.0f);
    AppendRect(skin, {sx, sy0, sz0}, {sx, sy1, sz1}, {1, 0, 0}, kOne, 4.0f);
    AppendRect(skin, {-sx, sy1, sz0}, {sx, sy1, sz1}, {0, 1, 0}, kOne, 4.0f);
    AppendRect(skin, {-sx, sy0, sz0}, {sx, sy0, sz1}, {0, -1, 0}, kOne, 4.0f);
    AppendRect(skin, {-sx, sy0, sz1}, {sx, sy1, sz1}, {0, 0, 1}, kOne, 4.0f);
    AppendRect(skin, {-sx, sy0, sz0}, {-ow, sy1, sz0}, {0, 0, -1}, kOne, 4.0f);
    AppendRect(skin, {ow, sy0, sz0}, {sx, sy1, sz0}, {0, 0, -1}, kOne, 4.0f);
    AppendRect(skin, {-ow, sy0, sz0}, {ow, 0, sz0}, {0, 0, -1}, kOne, 4.0f);
    AppendRect(skin, {-ow, oh, sz0}, {ow, sy1, sz0}, {0, 0, -1}, kOne, 4.0f);
  }
  PushMesh(scene, std::move(skin));

  // Outside: the sunlit apron the opening looks out on, 60 m x 40 m.
  MeshInstance apron = NewMesh(scene, "hangar/apron", apron_mat);
  AppendRect(apron, {-30, 0, -d - 40}, {30, 0, -d}, {0, 1, 0}, 1.0f, 2.0f);
  PushMesh(scene, std::move(apron));

  // Columns along both sides.
  MeshInstance columns = NewMesh(scene, "hangar/columns", column_mat);
  for (float x : {-7.5f, 7.5f}) {
    for (float z : {-12.0f, -4.0f, 4.0f}) {
      mesh::AppendBox(columns, glm::translate(glm::mat4(1.0f), {x, 0.5f * h, z}), {0.35f, 0.5f * h, 0.35f},
                      kCellM, 1.0f);
    }
  }
  PushMesh(scene, std::move(columns));

  AddFigure(scene, {0.0f, 0.0f, -2.0f}, 15.0f * kDegToRad, paint_mat, suit_mat, gold_mat);

  // Lights: warm and cool lamps high on the walls, a floor lamp, a small bright one 0.3 m from the right
  // wall (a hotspot of ~2 kcd/m^2 on the concrete), and a ceiling spot; each point light with a small
  // emissive bulb around it (the bulb faces away from its light, so the light does not light it).
  scene.lights.push_back(PointLight("warm wall lamp", {-10.5f, 7.0f, -5.5f}, {1.0f, 0.72f, 0.42f}, 8000.0f));
  scene.lights.push_back(PointLight("cool wall lamp", {10.0f, 7.5f, -14.0f}, {0.55f, 0.72f, 1.0f}, 8000.0f));
  scene.lights.push_back(PointLight("floor lamp", {-6.0f, 1.2f, 6.0f}, {1.0f, 0.55f, 0.3f}, 2500.0f));
  scene.lights.push_back(PointLight("hotspot", {11.7f, 6.0f, -6.5f}, {1.0f, 0.93f, 0.85f}, 1500.0f));
  SceneLight spot;
  spot.name = "ceiling spot";
  spot.type = LightType::kSpot;
  spot.position = {-2.5f, 8.6f, 2.0f};
  spot.direction = {0.0f, -1.0f, 0.0f};
  spot.color = {1.0f, 0.95f, 0.88f};
  spot.intensity = 150000.0f;
  spot.inner_cone_rad = 12.0f * kDegToRad;
  spot.outer_cone_rad = 22.0f * kDegToRad;
  spot.range_m = 20.0f;  // the floor is 8.6 m below: the range window dims it there by 3 %
  scene.lights.push_back(spot);
  for (size_t i = 0; i + 1 < scene.lights.size(); ++i) {
    const SceneLight& light = scene.lights[i];
    const int bulb_mat = AddMaterial(scene, Emissive(light.name + " bulb", light.color, kBulbNits));
    MeshInstance bulb = NewMesh(scene, "hangar/" + light.name + " bulb", bulb_mat);
    mesh::AppendSphere(bulb, light.position, 0.06f, 16, 8);
    PushMesh(scene, std::move(bulb));
  }
  MeshInstance fixture = NewMesh(scene, "hangar/spot fixture", fixture_mat);
  mesh::AppendBox(fixture, glm::translate(glm::mat4(1.0f), {-2.5f, 8.8f, 2.0f}), {0.25f, 0.1f, 0.25f}, 1.0f,
                  1.0f);
  PushMesh(scene, std::move(fixture));
  const int lens_mat = AddMaterial(scene, Emissive("ceiling spot lens", spot.color, kBulbNits));
  MeshInstance lens = NewMesh(scene, "hangar/spot lens", lens_mat);
  AppendRect(lens, {-2.68f, 8.69f, 1.82f}, {-2.32f, 8.69f, 2.18f}, {0, -1, 0}, 1.0f, 1.0f);
  PushMesh(scene, std::move(lens));

  // Emissive strip over the opening and a sign over the left bay (strength > 1: bloom).
  MeshInstance strip_light = NewMesh(scene, "hangar/emissive strip", strip_mat);
  mesh::AppendBox(strip_light, glm::translate(glm::mat4(1.0f), {0.0f, oh + 0.55f, -d + 0.1f}),
                  {ow, 0.08f, 0.08f}, 1.0f, 1.0f);
  PushMesh(scene, std::move(strip_light));
  MeshInstance sign = NewMesh(scene, "hangar/emissive sign", sign_mat);
  mesh::AppendBox(sign, glm::translate(glm::mat4(1.0f), {-w + 0.06f, 5.9f, 0.5f * (bz0 + bz1)}),
                  {0.05f, 0.3f, 2.0f}, 1.0f, 1.0f);
  PushMesh(scene, std::move(sign));

  // Transparents between the camera and the figure.
  AddPane(scene, "hangar/clear pane", clear_mat, {-2.4f, 1.4f, 7.0f}, 2.4f, 2.6f, 18.0f * kDegToRad);
  AddPane(scene, "hangar/teal pane", teal_mat, {3.2f, 1.5f, 5.5f}, 2.4f, 2.8f, -25.0f * kDegToRad);
  AddPane(scene, "hangar/amber pane", amber_mat, {0.9f, 1.25f, 2.5f}, 1.6f, 2.3f, 0.0f);

  scene.environment.kind = EnvironmentKind::kPreetham;
  scene.environment.turbidity = 3.0;
  scene.environment.sun_direction = SunDirection(25.0, 20.0);
  scene.environment.sun_disk = true;
  scene.environment.sun_light = true;
  scene.environment.ground_radiance =
      OpenGroundRadiance(scene.environment, MeanLinearColor(scene.images[kConcreteImage]) *
                                                glm::vec3(apron_m.base_color_factor));
  Finish(scene, LookAtCamera("hangar camera", {1.0f, 1.75f, 13.0f}, {0.0f, 2.3f, -d}, 40.0f * kDegToRad, 0.1f,
                             250.0f));
  return scene;
}

}  // namespace xs::scenes::builtin_detail
