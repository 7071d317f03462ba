#include "scenes/builtin_assembly.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "scenes/builtin_textures.h"
#include "scenes/mesh_builder.h"
#include "shaders_cpp/math/sky_preetham.h"
#include "shaders_cpp/math/sun_disk.h"
#include "shaders_cpp/math/transcendentals_f64.h"

namespace xs::scenes::builtin_detail {

// --- Scene assembly ----------------------------------------------------------------------------------------

void AddTextureSet(Scene& scene, Image last) {
  scene.images.push_back(ConcreteAlbedo());
  if (last >= kTileImage) scene.images.push_back(TileAlbedo());
  if (last >= kPanelNormalImage) scene.images.push_back(PanelNormal());
  if (last >= kPanelMrImage) scene.images.push_back(PanelMetalRoughness());
  SceneSampler sampler;
  sampler.name = "repeat trilinear";
  sampler.mag_filter = GltfFilter::kLinear;
  sampler.min_filter = GltfFilter::kLinearMipmapLinear;
  scene.samplers.push_back(sampler);
}

SceneTextureRef Texture(int image) {
  SceneTextureRef ref;
  ref.image = image;
  ref.sampler = 0;
  return ref;
}

SceneMaterial Material(std::string name, glm::vec3 base_color, float metallic, float roughness) {
  SceneMaterial m;
  m.name = std::move(name);
  m.base_color_factor = glm::vec4(base_color, 1.0f);
  m.metallic_factor = metallic;
  m.roughness_factor = roughness;
  return m;
}

SceneMaterial Glass(std::string name, glm::vec3 tint, float alpha) {
  SceneMaterial m = Material(std::move(name), tint, 0.0f, 0.05f);
  m.base_color_factor.a = alpha;
  m.alpha_mode = AlphaMode::kBlend;
  m.double_sided = true;
  return m;
}

SceneMaterial Emissive(std::string name, glm::vec3 color, float luminance_cd_m2) {
  SceneMaterial m = Material(std::move(name), glm::vec3(0.02f), 0.0f, 0.5f);
  m.emissive_factor = color;
  const float luminance = 0.2126f * color.r + 0.7152f * color.g + 0.0722f * color.b;
  m.emissive_strength = luminance_cd_m2 / luminance;
  return m;
}

int AddMaterial(Scene& scene, SceneMaterial material) {
  scene.materials.push_back(std::move(material));
  return static_cast<int>(scene.materials.size()) - 1;
}

MeshInstance NewMesh(const Scene& scene, std::string name, int material) {
  MeshInstance mesh;
  mesh.name = std::move(name);
  mesh.node = static_cast<int>(scene.meshes.size());
  mesh.mesh = mesh.node;
  mesh.primitive = 0;
  mesh.material = material;
  return mesh;
}

void PushMesh(Scene& scene, MeshInstance mesh) {
  if (mesh.indices.empty()) return;
  const bool normal_mapped = scene.materials.at(static_cast<size_t>(mesh.material)).normal_texture.present();
  mesh::FinishMesh(mesh, normal_mapped);
  scene.meshes.push_back(std::move(mesh));
}

void AppendRect(MeshInstance& mesh, glm::vec3 lo, glm::vec3 hi, glm::vec3 normal, float cell_m,
                float metres_per_unit, std::initializer_list<Box3> holes) {
  const int axis_n = std::abs(normal.x) > 0.5f ? 0 : std::abs(normal.y) > 0.5f ? 1 : 2;
  int axis_a = (axis_n + 1) % 3, axis_b = (axis_n + 2) % 3;
  glm::vec3 a(0.0f), b(0.0f);
  a[axis_a] = 1.0f;
  b[axis_b] = 1.0f;
  if (glm::dot(glm::cross(a, b), normal) < 0.0f) {
    std::swap(a, b);
    std::swap(axis_a, axis_b);
  }
  mesh::GridQuad quad =
      mesh::MakeGridQuad(lo, a * (hi[axis_a] - lo[axis_a]), b * (hi[axis_b] - lo[axis_b]), cell_m);
  for (const Box3& hole : holes) {
    quad.holes.push_back({hole.lo[axis_a] - lo[axis_a], hole.lo[axis_b] - lo[axis_b],
                          hole.hi[axis_a] - lo[axis_a], hole.hi[axis_b] - lo[axis_b]});
  }
  mesh::PlanarUv uv;
  uv.metres_per_unit = metres_per_unit;
  if (axis_n == 1) {
    uv.u_axis = {1.0f, 0.0f, 0.0f};
    uv.v_axis = {0.0f, 0.0f, normal.y > 0.0f ? 1.0f : -1.0f};
  } else {
    uv.u_axis = glm::cross(glm::vec3(0.0f, 1.0f, 0.0f), normal);
    uv.v_axis = {0.0f, -1.0f, 0.0f};
  }
  mesh::AppendGridQuad(mesh, quad, uv);
}

SceneCamera LookAtCamera(std::string name, glm::vec3 position, glm::vec3 target, float yfov_rad,
                         float znear_m, float zfar_m) {
  SceneCamera camera;
  camera.name = std::move(name);
  camera.from_file = false;
  camera.projection = CameraProjection::kPerspective;
  camera.yfov_rad = yfov_rad;
  camera.aspect_ratio = 0.0f;
  camera.znear_m = znear_m;
  camera.zfar_m = zfar_m;
  camera.position = position;
  camera.forward = glm::normalize(target - position);
  const glm::vec3 right = glm::normalize(glm::cross(camera.forward, glm::vec3(0.0f, 1.0f, 0.0f)));
  camera.up = glm::cross(right, camera.forward);
  camera.world_from_camera = glm::mat4(1.0f);
  camera.world_from_camera[0] = glm::vec4(right, 0.0f);
  camera.world_from_camera[1] = glm::vec4(camera.up, 0.0f);
  camera.world_from_camera[2] = glm::vec4(-camera.forward, 0.0f);
  camera.world_from_camera[3] = glm::vec4(position, 1.0f);
  return camera;
}

glm::dvec3 SunDirection(double elevation_deg, double azimuth_deg) {
  const double el = elevation_deg * std::numbers::pi / 180.0, az = azimuth_deg * std::numbers::pi / 180.0;
  return glm::normalize(glm::dvec3(shaders::CosD(el) * shaders::SinD(az), shaders::SinD(el),
                                   -shaders::CosD(el) * shaders::CosD(az)));
}

SceneLight PointLight(std::string name, glm::vec3 position, glm::vec3 color, float candela) {
  constexpr float kRangeCutoffLux = 30.0f;
  SceneLight light;
  light.name = std::move(name);
  light.type = LightType::kPoint;
  light.position = position;
  light.color = color;
  light.intensity = candela;
  light.range_m = std::sqrt(candela / kRangeCutoffLux);
  return light;
}

glm::vec3 MeanLinearColor(const SceneImage& image) {
  // The sRGB decode of each of the 256 codes, computed once (the same expression on the same code, so the
  // same double as decoding per pixel); the sum runs in pixel order as before.
  std::array<double, 256> decoded{};
  for (size_t code = 0; code < decoded.size(); ++code) {
    const double e = static_cast<double>(code) / 255.0;
    decoded[code] = e <= 0.04045 ? e / 12.92 : shaders::PowD((e + 0.055) / 1.055, 2.4);
  }
  glm::dvec3 sum(0.0);
  const std::vector<uint8_t>& px = image.pixels.pixels;
  for (size_t i = 0; i < px.size(); i += 4) {
    for (int c = 0; c < 3; ++c) sum[c] += decoded[px[i + static_cast<size_t>(c)]];
  }
  return glm::vec3(sum / static_cast<double>(px.size() / 4));
}

glm::vec3 OpenGroundRadiance(const SceneEnvironment& env, glm::vec3 albedo) {
  const shaders::PreethamSky sky = shaders::MakePreethamSky(env.turbidity, env.sun_direction);
  constexpr int kTheta = 32, kPhi = 128;
  const double d_theta = 0.5 * std::numbers::pi / kTheta, d_phi = 2.0 * std::numbers::pi / kPhi;
  glm::dvec3 e_sky(0.0);
  for (int i = 0; i < kTheta; ++i) {
    const double theta = (i + 0.5) * d_theta;
    for (int j = 0; j < kPhi; ++j) {
      const double phi = (j + 0.5) * d_phi;
      const glm::dvec3 dir(shaders::SinD(theta) * shaders::CosD(phi), shaders::CosD(theta),
                           shaders::SinD(theta) * shaders::SinD(phi));
      e_sky += shaders::PreethamSkyRgbKcdM2(sky, dir) *
               (shaders::CosD(theta) * shaders::SinD(theta) * d_theta * d_phi);
    }
  }
  const double e_sun = shaders::kSunNoonLuminanceKcdM2 *
                       shaders::SunDiskSolidAngleSr(shaders::kSunMeanAngularRadiusRad) *
                       std::max(0.0, glm::normalize(env.sun_direction).y);
  const glm::dvec3 e =
      (e_sky + glm::dvec3(e_sun)) * shaders::kSceneRadiancePerKcdM2 * double{env.radiance_scale};
  return glm::vec3(glm::dvec3(albedo) * e / std::numbers::pi);
}

void Finish(Scene& scene, SceneCamera camera) {
  scene.bounds = ComputeBounds(scene.meshes);
  scene.cameras = {camera};
  scene.camera = std::move(camera);
  for (size_t i = 0; i < scene.lights.size(); ++i)
    scene.lights[i].node = static_cast<int>(scene.meshes.size() + i);
}

}  // namespace xs::scenes::builtin_detail
