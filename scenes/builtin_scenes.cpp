#include "scenes/builtin_scenes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <initializer_list>
#include <numbers>
#include <utility>

#include <glm/gtc/matrix_transform.hpp>

#include "scenes/mesh_builder.h"
#include "scenes/stops_wedge.h"
#include "shaders_cpp/math/sky_preetham.h"
#include "shaders_cpp/math/sun_disk.h"
#include "shaders_cpp/math/transcendentals_f64.h"

namespace xs {
namespace {

constexpr float kDegToRad = std::numbers::pi_v<float> / 180.0f;

// --- Deterministic noise for the procedural textures -------------------------------------------------------

uint64_t SplitMix64(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// A uniform value in [0, 1) for a lattice point of one seed.
float Hash01(uint32_t seed, int x, int y) {
  const uint64_t key = (uint64_t{seed} << 40) ^ (uint64_t{static_cast<uint32_t>(x)} << 20) ^
                       uint64_t { static_cast<uint32_t>(y) };
  return static_cast<float>(SplitMix64(key) >> 40) / static_cast<float>(uint64_t{1} << 24);
}

// Value noise with `period` lattice cells across a `size` pixel texture, wrapping (so the texture tiles).
float PeriodicValueNoise(uint32_t seed, int period, int size, int px, int py) {
  const float fx = static_cast<float>(px) * static_cast<float>(period) / static_cast<float>(size);
  const float fy = static_cast<float>(py) * static_cast<float>(period) / static_cast<float>(size);
  const int x0 = static_cast<int>(std::floor(fx)), y0 = static_cast<int>(std::floor(fy));
  const float tx = fx - static_cast<float>(x0), ty = fy - static_cast<float>(y0);
  const float sx = tx * tx * (3.0f - 2.0f * tx), sy = ty * ty * (3.0f - 2.0f * ty);
  const auto at = [&](int x, int y) {
    return Hash01(seed, ((x % period) + period) % period, ((y % period) + period) % period);
  };
  const float a = at(x0, y0) + (at(x0 + 1, y0) - at(x0, y0)) * sx;
  const float b = at(x0, y0 + 1) + (at(x0 + 1, y0 + 1) - at(x0, y0 + 1)) * sx;
  return a + (b - a) * sy;
}

// Fractal sum of octaves from `base_period` doubling, amplitudes halving; normalised to [0, 1].
float PeriodicFbm(uint32_t seed, int base_period, int octaves, int size, int px, int py) {
  float sum = 0.0f, weight = 0.0f, amplitude = 1.0f;
  int period = base_period;
  for (int o = 0; o < octaves; ++o) {
    sum += amplitude * PeriodicValueNoise(seed + static_cast<uint32_t>(o) * 7919u, period, size, px, py);
    weight += amplitude;
    amplitude *= 0.5f;
    period *= 2;
  }
  return sum / weight;
}

uint8_t LinearToSrgbCode(float linear) {
  const float c = std::clamp(linear, 0.0f, 1.0f);
  const float encoded = c <= 0.0031308f ? 12.92f * c : 1.055f * shaders::Pow(c, 1.0f / 2.4f) - 0.055f;
  return static_cast<uint8_t>(std::lround(encoded * 255.0f));
}

uint8_t UnormCode(float value) {
  return static_cast<uint8_t>(std::lround(std::clamp(value, 0.0f, 1.0f) * 255.0f));
}

constexpr int kTexturePx = 256;

SceneImage MakeImage(std::string name) {
  SceneImage image;
  image.name = std::move(name);
  image.pixels.width = kTexturePx;
  image.pixels.height = kTexturePx;
  image.pixels.pixels.assign(size_t{kTexturePx} * kTexturePx * 4, 255);
  return image;
}

void PutPixel(SceneImage& image, int x, int y, uint8_t r, uint8_t g, uint8_t b, uint8_t a = 255) {
  const size_t i =
      (static_cast<size_t>(y) * static_cast<size_t>(image.pixels.width) + static_cast<size_t>(x)) * 4;
  image.pixels.pixels[i + 0] = r;
  image.pixels.pixels[i + 1] = g;
  image.pixels.pixels[i + 2] = b;
  image.pixels.pixels[i + 3] = a;
}

// Cast concrete, sRGB-encoded: a mottled grey (linear albedo about 0.22 ... 0.46) with darker speckles and
// broad stains; tiles seamlessly.
SceneImage ConcreteAlbedo() {
  SceneImage image = MakeImage("concrete albedo (procedural)");
  for (int y = 0; y < kTexturePx; ++y) {
    for (int x = 0; x < kTexturePx; ++x) {
      const float mottle = PeriodicFbm(101u, 8, 5, kTexturePx, x, y);
      const float stain = PeriodicFbm(202u, 2, 2, kTexturePx, x, y);
      const float grain = Hash01(305u, x, y) - 0.5f;
      float albedo = 0.34f * (1.0f + 0.45f * (mottle - 0.5f) + 0.12f * grain) * (0.85f + 0.25f * stain);
      if (Hash01(303u, x, y) < 0.025f) albedo *= 0.55f;
      if (Hash01(304u, x, y) < 0.01f) albedo *= 1.35f;
      PutPixel(image, x, y, LinearToSrgbCode(albedo * 1.02f), LinearToSrgbCode(albedo),
               LinearToSrgbCode(albedo * 0.95f));
    }
  }
  return image;
}

// Polished dark stone floor tiles, sRGB-encoded: 2 x 2 tiles of 128 px, each with its own shade and veining,
// separated by light grout 3 px either side of the joint.
SceneImage TileAlbedo() {
  SceneImage image = MakeImage("floor tile albedo (procedural)");
  constexpr int kTile = 128;
  for (int y = 0; y < kTexturePx; ++y) {
    for (int x = 0; x < kTexturePx; ++x) {
      const int tx = x % kTile, ty = y % kTile;
      const int edge = std::min(std::min(tx, kTile - 1 - tx), std::min(ty, kTile - 1 - ty));
      glm::vec3 linear;
      if (edge < 3) {
        linear = glm::vec3(0.16f, 0.155f, 0.15f);
      } else {
        const float shade = 0.8f + 0.4f * Hash01(405u, x / kTile, y / kTile);
        const float warp = PeriodicFbm(406u, 4, 4, kTexturePx, x, y);
        const float vein =
            shaders::Pow(std::abs(shaders::Sin(0.045f * static_cast<float>(x + y) + 9.0f * warp)), 24.0f);
        const float grain = PeriodicFbm(407u, 32, 2, kTexturePx, x, y);
        linear =
            shade * (glm::vec3(0.045f, 0.05f, 0.055f) * (0.85f + 0.3f * grain) + vein * glm::vec3(0.12f));
      }
      PutPixel(image, x, y, LinearToSrgbCode(linear.r), LinearToSrgbCode(linear.g),
               LinearToSrgbCode(linear.b));
    }
  }
  return image;
}

// Distance in pixels from (x, y) to the nearest joint of the 128 px panel grid.
int PanelEdgeDistance(int x, int y) {
  constexpr int kPanel = 128;
  const int tx = x % kPanel, ty = y % kPanel;
  return std::min(std::min(tx, kPanel - tx), std::min(ty, kPanel - ty));
}

// Height of the metal panels: a 2 px groove at every joint, a 4 px bevel up to the panel face, and domed
// rivets every 32 px along each edge, 12 px inside it. Wraps.
float PanelHeight(int x, int y) {
  x = ((x % kTexturePx) + kTexturePx) % kTexturePx;
  y = ((y % kTexturePx) + kTexturePx) % kTexturePx;
  const int d = PanelEdgeDistance(x, y);
  float h = d < 2 ? -1.0f : d < 6 ? -1.0f + static_cast<float>(d - 2) / 4.0f : 0.0f;
  constexpr int kPanel = 128, kInset = 12, kPitch = 32;
  const int tx = x % kPanel, ty = y % kPanel;
  for (int line : {kInset, kPanel - kInset}) {
    for (int along = kInset; along <= kPanel - kInset; along += kPitch) {
      for (const auto& [cx, cy] : {std::pair{line, along}, std::pair{along, line}}) {
        const float r2 = static_cast<float>((tx - cx) * (tx - cx) + (ty - cy) * (ty - cy));
        if (r2 < 16.0f) h = std::max(h, 0.6f * (1.0f - r2 / 16.0f));
      }
    }
  }
  return h;
}

// Tangent-space normal map of the panels (glTF: rgb = n * 0.5 + 0.5, +X = +u, +Y = up in the image): from
// the height field h(x, y) with y down the image, n = normalize(-k dh/dx, +k dh/dy, 1).
SceneImage PanelNormal() {
  SceneImage image = MakeImage("metal panel normal (procedural)");
  constexpr float kSlope = 0.45f;
  for (int y = 0; y < kTexturePx; ++y) {
    for (int x = 0; x < kTexturePx; ++x) {
      const float dhdx = 0.5f * (PanelHeight(x + 1, y) - PanelHeight(x - 1, y));
      const float dhdy = 0.5f * (PanelHeight(x, y + 1) - PanelHeight(x, y - 1));
      const glm::vec3 n = glm::normalize(glm::vec3(-kSlope * dhdx, kSlope * dhdy, 1.0f));
      PutPixel(image, x, y, UnormCode(n.x * 0.5f + 0.5f), UnormCode(n.y * 0.5f + 0.5f),
               UnormCode(n.z * 0.5f + 0.5f));
    }
  }
  return image;
}

// glTF metallic-roughness texture of the panels (linear: G = roughness, B = metallic, R unused = 255):
// glossy paint (metallic 0, roughness about 0.2 ... 0.35 with vertical streaks) worn through to bare,
// polished metal (metallic 1, roughness 0.15) on the bevels, the rivets and in scattered scratches.
SceneImage PanelMetalRoughness() {
  SceneImage image = MakeImage("metal panel metallic-roughness (procedural)");
  for (int y = 0; y < kTexturePx; ++y) {
    for (int x = 0; x < kTexturePx; ++x) {
      const float blotch = PeriodicFbm(509u, 4, 4, kTexturePx, x, y);
      const float streak = PeriodicValueNoise(510u, 64, kTexturePx, x, y / 16) - 0.5f;
      const float wear = PeriodicFbm(511u, 16, 3, kTexturePx, x, y);
      float roughness = 0.22f + 0.14f * blotch + 0.05f * streak;
      float metallic = 0.0f;
      const int d = PanelEdgeDistance(x, y);
      if ((d >= 2 && d < 6) || PanelHeight(x, y) > 0.05f || wear > 0.74f) {
        roughness = 0.15f;
        metallic = 1.0f;
      } else if (d < 2) {
        roughness = 0.6f;  // grime in the groove
      }
      PutPixel(image, x, y, 255, UnormCode(roughness), UnormCode(metallic));
    }
  }
  return image;
}

// --- Scene assembly ----------------------------------------------------------------------------------------

enum Image : int { kConcreteImage, kTileImage, kPanelNormalImage, kPanelMrImage };

// The images up to and including `last` (in Image order) and the one sampler every texture uses.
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

// An emitter of linear colour `color` (components <= 1) whose emission has luminance `luminance_cd_m2`
// when emissive_factor x emissive_strength is read as cd/m^2 (scenes/material_mapping.h with its default
// emissive_scale = 1).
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

// Starts a mesh of `material`; finish it with PushMesh.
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

// A world-space axis-aligned box.
struct Box3 {
  glm::vec3 lo, hi;
};

// Appends the axis-aligned rectangle from lo to hi (equal in the normal's axis) facing `normal` (a signed
// axis), tessellated into cells of about cell_m, leaving out the cells whose centres lie in `holes`. The
// texture repeats every metres_per_unit and reads unmirrored from the front: on walls the image's up is +Y;
// on floors and ceilings u runs along +X.

void AppendRect(MeshInstance& mesh, glm::vec3 lo, glm::vec3 hi, glm::vec3 normal, float cell_m,
                float metres_per_unit, std::initializer_list<Box3> holes = {}) {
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

// Towards the sun from its elevation above the horizon and its azimuth, measured from -Z towards +X.
glm::dvec3 SunDirection(double elevation_deg, double azimuth_deg) {
  const double el = elevation_deg * std::numbers::pi / 180.0, az = azimuth_deg * std::numbers::pi / 180.0;
  return glm::normalize(glm::dvec3(shaders::CosD(el) * shaders::SinD(az), shaders::SinD(el),
                                   -shaders::CosD(el) * shaders::CosD(az)));
}

// A point light with a KHR_lights_punctual range: where its illuminance has fallen to 30 lux (a diffuse
// surface of albedo 0.5 there is ~5 cd/m^2, under one 8-bit code at the hangar's metered exposure), so the
// frame can cull and scissor it; the range window (1 - (d/r)^4) dims it by 6 % at half the range.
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

// The mean linear colour of an sRGB-encoded image (IEC 61966-2-1 decode).
glm::vec3 MeanLinearColor(const SceneImage& image) {
  glm::dvec3 sum(0.0);
  const std::vector<uint8_t>& px = image.pixels.pixels;
  for (size_t i = 0; i < px.size(); i += 4) {
    for (int c = 0; c < 3; ++c) {
      const double e = px[i + static_cast<size_t>(c)] / 255.0;
      sum[c] += e <= 0.04045 ? e / 12.92 : shaders::PowD((e + 0.055) / 1.055, 2.4);
    }
  }
  return glm::vec3(sum / static_cast<double>(px.size() / 4));
}

// The radiance (cd/m^2) of flat Lambertian ground of linear albedo `albedo` in the open under the scene's
// sky and sun: albedo (E_sun + E_sky) / pi, E_sun from the default sun disk (sun_disk.h) at the sun's
// elevation, E_sky the Preetham sky's irradiance on a horizontal plane (midpoint rule, 32 x 128). Used as
// SceneEnvironment::ground_radiance, so that the sky probe and the background below the horizon continue
// the ground plane instead of being black.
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

// --- hangar ------------------------------------------------------------------------------------------------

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

// --- outdoor -----------------------------------------------------------------------------------------------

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

}  // namespace

const std::vector<BuiltinSceneInfo>& BuiltinScenes() {
  static const std::vector<BuiltinSceneInfo> kScenes = {
      {"hangar",
       "interior 24x9x36 m, one 10x6 m opening onto a sunlit apron and Preetham sky; armoured figure "
       "silhouetted, dark side bays, polished and metal surfaces, 4 point lights + a ceiling spot, "
       "glass panes, emissive strips; the sun's bounce light comes from the light map"},
      {"outdoor",
       "60 m walled yard under a Preetham sky, sun 35 deg up: spheres of varying roughness (dielectric and "
       "gold), "
       "boxes, chrome ring, metal post, glass ball and cube; eye-height camera"},
      {"stops",
       "exposure wedge: emissive gradient bands, one per stop from -24 to +8 relative to white (1 cd/m^2 "
       "at exposure 0), and red, green and blue ramps; orthographic (scenes/stops_wedge.h)"},
  };
  return kScenes;
}

std::optional<Scene> MakeBuiltinScene(std::string_view name) {
  if (name == "hangar") return MakeHangar();
  if (name == "outdoor") return MakeOutdoor();
  if (name == "stops") return MakeStopsWedgeScene();
  return std::nullopt;
}

}  // namespace xs
