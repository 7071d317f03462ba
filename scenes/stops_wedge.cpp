#include "scenes/stops_wedge.h"

#include <cmath>
#include <string>

#include "scenes/mesh_builder.h"
#include "shaders_cpp/math/transcendentals_f64.h"

namespace xs::scenes {
namespace {

constexpr float kRowM = 2.0f * StopsWedge::kHalfHeightM / static_cast<float>(StopsWedge::kRows);

// One emissive rectangle [x0, x1] x [y0, y1] on the wall z = 0, facing +Z, as its own mesh and material.
void AddPatch(Scene& scene, const std::string& name, float x0, float x1, float y0, float y1, glm::vec3 color,
              float strength) {
  SceneMaterial m;
  m.name = name;
  m.base_color_factor = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
  m.metallic_factor = 0.0f;
  m.roughness_factor = 1.0f;
  // glTF keeps emissive_factor <= 1 and KHR_materials_emissive_strength >= 1: values below 1 go into the
  // factor (color is 0 or 1 per channel, so factor x strength is the value exactly either way).
  m.emissive_factor = strength < 1.0f ? color * strength : color;
  m.emissive_strength = strength < 1.0f ? 1.0f : strength;
  scene.materials.push_back(m);
  MeshInstance mesh;
  mesh.name = name;
  mesh.node = static_cast<int>(scene.meshes.size());
  mesh.mesh = mesh.node;
  mesh.primitive = 0;
  mesh.material = static_cast<int>(scene.materials.size()) - 1;
  mesh::GridQuad quad;
  quad.origin = {x0, y0, 0.0f};
  quad.edge_u = {x1 - x0, 0.0f, 0.0f};
  quad.edge_v = {0.0f, y1 - y0, 0.0f};
  mesh::AppendGridQuad(mesh, quad, mesh::PlanarUv{{1.0f, 0.0f, 0.0f}, {0.0f, -1.0f, 0.0f}, 1.0f});
  mesh::FinishMesh(mesh, false);
  scene.meshes.push_back(std::move(mesh));
}

float ColumnX(int column, int columns) {
  return -StopsWedge::kHalfWidthM +
         2.0f * StopsWedge::kHalfWidthM * static_cast<float>(column) / static_cast<float>(columns);
}

}  // namespace

float StopsWedge::BandRadiance(int band, int column) {
  const double stop = static_cast<double>(BandStop(band)) +
                      (static_cast<double>(column) + 0.5) / static_cast<double>(kColumnsPerStop);
  return static_cast<float>(shaders::Exp2D(stop));
}

std::optional<StopsWedge::Pixel> StopsWedge::CellPixel(int row, int column, int columns_in_row,
                                                       uint32_t width_px, uint32_t height_px) {
  const double aspect = static_cast<double>(width_px) / static_cast<double>(height_px);
  if (aspect < static_cast<double>(kHalfWidthM) / static_cast<double>(kHalfHeightM)) return std::nullopt;
  const double px_per_m = static_cast<double>(height_px) / (2.0 * static_cast<double>(kHalfHeightM));
  const double cell_w = 2.0 * static_cast<double>(kHalfWidthM) / columns_in_row * px_per_m;
  const double cell_h = static_cast<double>(kRowM) * px_per_m;
  if (cell_w < 2.0 || cell_h < 2.0) return std::nullopt;
  const double x_m = -static_cast<double>(kHalfWidthM) + (column + 0.5) * 2.0 * kHalfWidthM / columns_in_row;
  const double y_m = static_cast<double>(kHalfHeightM) - (row + 0.5) * static_cast<double>(kRowM);
  // Orthographic, ymag = 1: screen x = (x / aspect * 0.5 + 0.5) * width, y = (0.5 - y * 0.5) * height.
  Pixel p;
  p.x = static_cast<uint32_t>(std::floor((x_m / aspect * 0.5 + 0.5) * width_px));
  p.y = static_cast<uint32_t>(std::floor((0.5 - y_m * 0.5 / kHalfHeightM) * height_px));
  return p;
}

Scene MakeStopsWedgeScene() {
  Scene scene;
  scene.source = "stops";
  for (int band = 0; band < StopsWedge::kBands; ++band) {
    const float y1 = StopsWedge::kHalfHeightM - static_cast<float>(band) * kRowM, y0 = y1 - kRowM;
    for (int c = 0; c < StopsWedge::kColumnsPerStop; ++c) {
      AddPatch(scene, "stops/band " + std::to_string(StopsWedge::BandStop(band)) + "/" + std::to_string(c),
               ColumnX(c, StopsWedge::kColumnsPerStop), ColumnX(c + 1, StopsWedge::kColumnsPerStop), y0, y1,
               glm::vec3(1.0f), StopsWedge::BandRadiance(band, c));
    }
  }
  const glm::vec3 primaries[StopsWedge::kRamps] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int r = 0; r < StopsWedge::kRamps; ++r) {
    const int row = StopsWedge::kBands + r;
    const float y1 = StopsWedge::kHalfHeightM - static_cast<float>(row) * kRowM, y0 = y1 - kRowM;
    for (int c = 0; c < StopsWedge::kRampColumns; ++c) {
      const double stop = StopsWedge::kRampMinStop + (StopsWedge::kRampMaxStop - StopsWedge::kRampMinStop) *
                                                         (c + 0.5) / StopsWedge::kRampColumns;
      AddPatch(scene, "stops/ramp " + std::to_string(r) + "/" + std::to_string(c),
               ColumnX(c, StopsWedge::kRampColumns), ColumnX(c + 1, StopsWedge::kRampColumns), y0, y1,
               primaries[r], static_cast<float>(shaders::Exp2D(stop)));
    }
  }
  SceneCamera camera;
  camera.name = "stops";
  camera.projection = CameraProjection::kOrthographic;
  camera.xmag = StopsWedge::kHalfWidthM;
  camera.ymag = StopsWedge::kHalfHeightM;
  camera.znear_m = 1.0f;
  camera.zfar_m = 20.0f;
  camera.position = {0.0f, 0.0f, 10.0f};
  camera.world_from_camera = glm::mat4(1.0f);
  camera.world_from_camera[3] = glm::vec4(camera.position, 1.0f);
  scene.environment.kind = EnvironmentKind::kUniform;
  scene.environment.uniform_radiance = glm::vec3(0.0f);
  scene.environment.sun_disk = false;
  scene.environment.sun_light = false;
  scene.environment.background_visible = false;
  scene.bounds = ComputeBounds(scene.meshes);
  scene.cameras = {camera};
  scene.camera = camera;
  return scene;
}

}  // namespace xs::scenes
