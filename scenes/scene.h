// The Scene value every later stage consumes: triangle-list meshes already placed in world space,
// glTF PBR materials as stored (factors, texture references), decoded images, samplers, the camera, punctual
// lights, and the warnings produced while building it. Owns: these types, their units and conventions, the
// scene bounds and the documented default camera. Does not own: reading files (gltf_loader.h), the mapping
// of SceneMaterial to shader MaterialParams, or any rendering.
//
// Conventions are glTF 2.0's throughout (spec section 3.4 "Coordinate System and Units"): right-handed,
// +Y up, +Z towards the viewer of the default camera, 1 unit = 1 metre, angles in radians, front faces
// counter-clockwise when seen from the front, colours linear RGB except where noted (base colour and
// emissive textures hold sRGB-encoded codes, decoded by whoever samples them). Matrices are glm
// column-major, applied to column vectors: world = world_from_local * local.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/image_io.h"
#include "scenes/environment_map.h"

namespace xs::scenes {

// Sampler filters, numbered as in glTF (= OpenGL enums).
enum class GltfFilter : int {
  kUnset = -1,  // the file leaves it to the renderer
  kNearest = 9728,
  kLinear = 9729,
  kNearestMipmapNearest = 9984,
  kLinearMipmapNearest = 9985,
  kNearestMipmapLinear = 9986,
  kLinearMipmapLinear = 9987,
};

// Sampler wrap modes, numbered as in glTF (= OpenGL enums).
enum class GltfWrap : int {
  kClampToEdge = 33071,
  kMirroredRepeat = 33648,
  kRepeat = 10497,
};

struct SceneSampler {
  std::string name;
  GltfFilter mag_filter = GltfFilter::kUnset;  // only kUnset, kNearest, kLinear
  GltfFilter min_filter = GltfFilter::kUnset;
  GltfWrap wrap_s = GltfWrap::kRepeat;  // along u
  GltfWrap wrap_t = GltfWrap::kRepeat;  // along v
};

// A decoded image: RGBA8, top row first, codes as stored in the file (no colour conversion). Images that
// could not be decoded are kept with width 0 so indices stay those of the file, and no texture refers to
// them (the loader resets such references and warns).
struct SceneImage {
  std::string name;  // glTF name, else the uri (not for data: URIs), else "image <index>"
  core::ImageRgba8 pixels;
};

// KHR_texture_transform: uv' = T(offset) * R(rotation) * S(scale) * uv, with R rotating counter-clockwise
// in UV space. Identity when the extension is absent. See UvTransformMatrix.
struct TextureTransform {
  glm::vec2 offset{0.0f, 0.0f};
  float rotation_rad = 0.0f;
  glm::vec2 scale{1.0f, 1.0f};
};

// A material's use of a texture. image < 0 means "no texture" (then the factor alone applies).
struct SceneTextureRef {
  int image = -1;      // index into Scene::images
  int sampler = -1;    // index into Scene::samplers; -1 = glTF default (repeat, filters unset)
  int texcoord = 0;    // 0 = TEXCOORD_0, 1 = TEXCOORD_1 (KHR_texture_transform's texCoord already applied)
  float scale = 1.0f;  // normalTexture.scale or occlusionTexture.strength; 1 for the others
  TextureTransform transform;

  bool present() const { return image >= 0; }
};

enum class AlphaMode { kOpaque, kMask, kBlend };

// A glTF metallic-roughness material as stored, defaults as in the glTF spec.
struct SceneMaterial {
  std::string name;
  glm::vec4 base_color_factor{1.0f, 1.0f, 1.0f, 1.0f};  // linear RGBA
  SceneTextureRef base_color_texture;                   // sRGB-encoded RGB, linear alpha
  float metallic_factor = 1.0f;
  float roughness_factor = 1.0f;
  SceneTextureRef metallic_roughness_texture;   // G = roughness, B = metallic (linear)
  SceneTextureRef normal_texture;               // tangent-space normal, scale in SceneTextureRef::scale
  SceneTextureRef occlusion_texture;            // R = occlusion, strength in SceneTextureRef::scale
  glm::vec3 emissive_factor{0.0f, 0.0f, 0.0f};  // linear RGB
  SceneTextureRef emissive_texture;             // sRGB-encoded RGB
  float emissive_strength = 1.0f;               // KHR_materials_emissive_strength: multiplies emissive_factor
  AlphaMode alpha_mode = AlphaMode::kOpaque;
  float alpha_cutoff = 0.5f;  // used by kMask only
  bool double_sided = false;
  bool unlit = false;  // KHR_materials_unlit: drawn as emission (material_mapping.h)
};

// One glTF primitive instanced by one node, as a triangle list in world space. Every per-vertex vector
// has positions.size() entries, or is empty where noted.
struct MeshInstance {
  std::string name;  // "<node name or node N>/<mesh name or mesh M>/<primitive P>"
  int node = -1;
  int mesh = -1;
  int primitive = -1;
  glm::mat4 world_from_local{1.0f};   // the node's world matrix, kept for consumers that need local space
  std::vector<glm::vec3> positions;   // world space, metres
  std::vector<glm::vec3> normals;     // world space, unit (zero where the file's normal or the transform is
                                      // degenerate); when the file has none, flat normals (vertices unwelded
                                      // per triangle)
  std::vector<glm::vec4> tangents;    // world xyz (unit) + handedness w = +-1; empty when absent (also
                                      // when normals were absent: the spec says to ignore them then)
  std::vector<glm::vec2> texcoords0;  // empty when absent; (0,0) = top-left of the image
  std::vector<glm::vec2> texcoords1;  // empty when absent
  std::vector<glm::vec4> colors;      // COLOR_0, linear RGBA; white when absent
  std::vector<uint32_t> indices;      // 3 per triangle, counter-clockwise front faces in world space (the
                                      // order is flipped under a mirroring world matrix)
  int material = 0;                   // always a valid index into Scene::materials
  bool is_static = true;              // false for movable objects (the hangar's figure): left out of the
                                      // light-map bake (bake/lightmap/), lit by PRT x probe
};

enum class CameraProjection { kPerspective, kOrthographic };

struct SceneCamera {
  std::string name;
  bool from_file = false;  // false: DefaultCamera
  CameraProjection projection = CameraProjection::kPerspective;
  float yfov_rad = 0.78539816f;          // perspective: vertical field of view
  float aspect_ratio = 0.0f;             // perspective: width / height; 0 = take the viewport's
  float xmag = 1.0f;                     // orthographic: half width of the view volume, metres
  float ymag = 1.0f;                     // orthographic: half height
  float znear_m = 0.1f;                  // > 0
  float zfar_m = 0.0f;                   // 0 = infinite (perspective only; glTF leaves zfar out for that)
  glm::mat4 world_from_camera{1.0f};     // the camera looks down its local -Z with +Y up
  glm::vec3 position{0.0f, 0.0f, 0.0f};  // world
  glm::vec3 forward{0.0f, 0.0f, -1.0f};  // world, unit
  glm::vec3 up{0.0f, 1.0f, 0.0f};        // world, unit
};

enum class LightType { kDirectional, kPoint, kSpot };

// KHR_lights_punctual, placed in the world by its node.
struct SceneLight {
  std::string name;
  int node = -1;
  LightType type = LightType::kPoint;
  glm::vec3 color{1.0f, 1.0f, 1.0f};       // linear RGB
  float intensity = 1.0f;                  // point and spot: candela (lm/sr); directional: lux (lm/m^2)
  float range_m = 0.0f;                    // 0 = infinite
  float inner_cone_rad = 0.0f;             // spot: full intensity inside this angle from the axis
  float outer_cone_rad = 0.78539816f;      // spot: zero outside this angle (pi/4 by default)
  glm::vec3 position{0.0f, 0.0f, 0.0f};    // world; meaningless for directional lights
  glm::vec3 direction{0.0f, 0.0f, -1.0f};  // world, unit: where the light shines (its node's -Z)
};

// Axis-aligned box of all world-space positions.
struct SceneBounds {
  bool empty = true;
  glm::vec3 min{0.0f, 0.0f, 0.0f};
  glm::vec3 max{0.0f, 0.0f, 0.0f};
};

// The light the scene sits in, used for the static-lighting SH probe, the prefiltered environment map and the
// visible background (frame/). Scene radiance is in cd/m^2 (nits), illuminance in lux, as everywhere in a
// Scene. glTF files carry no environment; the loader leaves the default (a Preetham sky, sun 45 degrees up).
// kPreetham and kCieClear share turbidity, the sun and the ground.
//
// Turbidity: one range everywhere, [kMinTurbidity, kMaxTurbidity] = [1, 30], the range sky_preetham.h's
// MakePreethamSky accepts (the reference port's; Preetham's fit is best for 2..6, outside that the sky is
// an extrapolation). frame/prepare.cpp rejects a scene outside it, `--turbidity` and `bake sky` an option.
inline constexpr double kMinTurbidity = 1.0;
inline constexpr double kMaxTurbidity = 30.0;
enum class EnvironmentKind {
  kUniform,   // constant radiance `uniform_radiance` from every direction
  kPreetham,  // Preetham sky (shaders_cpp/math/sky_preetham.h) + optional sun disk, Rec.709 linear
  kCieClear,  // CIE clear sky (shaders_cpp/math/sky_cie_clear.h, grey, zenith luminance Preetham's) + sun as
              // above
  kMap,       // an environment map (`map`), turned by map_rotation_rad about +Y; no sun
};

struct SceneEnvironment {
  EnvironmentKind kind = EnvironmentKind::kPreetham;
  glm::vec3 uniform_radiance{1000.0f, 1000.0f, 1000.0f};  // kUniform only, cd/m^2
  double turbidity = 3.0;  // kPreetham, kCieClear: in [kMinTurbidity, kMaxTurbidity] (above)
  glm::dvec3 sun_direction{0.0, 0.70710678118654752, 0.70710678118654752};  // unit, towards the sun
  bool sun_disk = true;   // draw the sun's disk into the sky (background and environment map)
  bool sun_light = true;  // add the sun as a directional light (illuminance from the disk, per-vertex
                          // visibility baked with Embree so objects shadow it)
  glm::vec3 ground_radiance{0.0f, 0.0f, 0.0f};  // kPreetham: radiance of every direction below the horizon,
                                                // cd/m^2 (the sky model has none: black by default)
  float radiance_scale = 1.0f;  // multiplies every sky radiance and the sun (an artist's knob); kMap: the
                                // file's values times this are cd/m^2
  std::shared_ptr<const EnvironmentMapImage> map;  // kMap only
  double map_rotation_rad = 0.0;   // kMap: the map turned about +Y, right-handed (+Z towards +X)
  bool background_visible = true;  // draw the sky where no geometry covers the screen
  // Set: the background is this constant radiance (cd/m^2, linear Rec.709) instead of the sky; the lighting
  // still comes from the environment.
  std::optional<glm::vec3> background_radiance;
};

struct Scene {
  std::string source;  // the file it was loaded from, or the built-in scene's name
  std::vector<MeshInstance> meshes;
  std::vector<SceneMaterial> materials;
  std::vector<SceneImage> images;
  std::vector<SceneSampler> samplers;
  std::vector<SceneCamera> cameras;  // every camera instanced by a node, in node traversal order
  SceneCamera camera;                // cameras[0], or DefaultCamera(bounds) when there is none
  std::vector<SceneLight> lights;
  SceneEnvironment environment;
  SceneBounds bounds;
  std::vector<std::string> warnings;  // one line each, for the CLI to print
};

SceneBounds ComputeBounds(const std::vector<MeshInstance>& meshes);

// The environment of `--envmap` and a golden case's "envmap" (one rule): kMap with `map`, turned by
// rotation_deg about +Y, radiance x 2^scale_stops, no sun disk or sun light; the background and the other
// fields as `base` had them.
SceneEnvironment MapEnvironment(const SceneEnvironment& base, std::shared_ptr<const EnvironmentMapImage> map,
                                double rotation_deg, double scale_stops);

// The camera used when the file has none: perspective, 45 degree vertical field of view, aspect from the
// viewport, looking along -Z (from the +Z side) at the centre of the bounds, +Y up, at the distance where
// the bounding sphere (centre of the box, radius half its diagonal) just fits the vertical field of view:
// d = r / sin(yfov / 2). znear = (d - r) / 2, zfar = 2 (d + r). Empty or single-point bounds use r = 1 at
// the origin or the point.
SceneCamera DefaultCamera(const SceneBounds& bounds);

// The 3x3 matrix of KHR_texture_transform (extension README): uv' = (M * vec3(uv, 1)).xy with
// M = T(offset) * R(rotation) * S(scale), R = mat3(cos, sin, 0, -sin, cos, 0, 0, 0, 1) in GLSL column order.
glm::mat3 UvTransformMatrix(const TextureTransform& transform);

}  // namespace xs::scenes
