// Helpers the built-in scenes (scenes/builtin_scenes.h) are assembled from, and the scene makers that use
// them. Owns: the texture set and its one sampler, material shorthands (plain, glass, emitter in cd/m^2),
// mesh start/finish, tessellated axis-aligned rectangles with holes, the look-at camera, sun direction,
// ranged point lights, the open-ground radiance under the sky, and the final bounds/camera/light-node step.
// Does not own: the textures (builtin_textures.h), tessellation primitives (mesh_builder.h), the
// registry of names (builtin_scenes.cpp); the scenes themselves are builtin_hangar.cpp and
// builtin_outdoor.cpp.
#pragma once

#include <initializer_list>
#include <numbers>
#include <string>

#include <glm/glm.hpp>

#include "scenes/scene.h"

namespace xs::scenes::builtin_detail {

constexpr float kDegToRad = std::numbers::pi_v<float> / 180.0f;

enum Image : int { kConcreteImage, kTileImage, kPanelNormalImage, kPanelMrImage };

// The images up to and including `last` (in Image order) and the one sampler every texture uses.
void AddTextureSet(Scene& scene, Image last);

// A reference to image `image` through the set's one sampler (texcoord 0).
SceneTextureRef Texture(int image);

// An opaque metallic-roughness material (glTF semantics) of linear `base_color` and alpha 1.
SceneMaterial Material(std::string name, glm::vec3 base_color, float metallic, float roughness);

// An alpha-blended, double-sided, nearly smooth (roughness 0.05) dielectric of linear `tint`.
SceneMaterial Glass(std::string name, glm::vec3 tint, float alpha);

// An emitter of linear colour `color` (components <= 1) whose emission has luminance `luminance_cd_m2`
// when emissive_factor x emissive_strength is read as cd/m^2 (scenes/material_mapping.h with its default
// emissive_scale = 1).
SceneMaterial Emissive(std::string name, glm::vec3 color, float luminance_cd_m2);

// Appends `material` to the scene; returns its index.
int AddMaterial(Scene& scene, SceneMaterial material);

// Starts a mesh of `material`; finish it with PushMesh.
MeshInstance NewMesh(const Scene& scene, std::string name, int material);

// Finishes `mesh` (white COLOR_0; tangents kept only when its material is normal-mapped) and appends it;
// an empty mesh is dropped.
void PushMesh(Scene& scene, MeshInstance mesh);

// A world-space axis-aligned box.
struct Box3 {
  glm::vec3 lo, hi;
};

// Appends the axis-aligned rectangle from lo to hi (equal in the normal's axis) facing `normal` (a signed
// axis), tessellated into cells of about cell_m, leaving out the cells whose centres lie in `holes`. The
// texture repeats every metres_per_unit and reads unmirrored from the front: on walls the image's up is +Y;
// on floors and ceilings u runs along +X.
void AppendRect(MeshInstance& mesh, glm::vec3 lo, glm::vec3 hi, glm::vec3 normal, float cell_m,
                float metres_per_unit, std::initializer_list<Box3> holes = {});

// A perspective camera at `position` looking at `target` with +Y up (aspect ratio 0: the viewport's).
SceneCamera LookAtCamera(std::string name, glm::vec3 position, glm::vec3 target, float yfov_rad,
                         float znear_m, float zfar_m);

// Towards the sun from its elevation above the horizon and its azimuth, measured from -Z towards +X.
glm::dvec3 SunDirection(double elevation_deg, double azimuth_deg);

// A point light with a KHR_lights_punctual range: where its illuminance has fallen to 30 lux (a diffuse
// surface of albedo 0.5 there is ~5 cd/m^2, under one 8-bit code at the hangar's metered exposure), so the
// frame can cull and scissor it; the range window (1 - (d/r)^4) dims it by 6 % at half the range.
SceneLight PointLight(std::string name, glm::vec3 position, glm::vec3 color, float candela);

// The mean linear colour of an sRGB-encoded image (IEC 61966-2-1 decode).
glm::vec3 MeanLinearColor(const SceneImage& image);

// The radiance (cd/m^2) of flat Lambertian ground of linear albedo `albedo` in the open under the scene's
// sky and sun: albedo (E_sun + E_sky) / pi, E_sun from the default sun disk (sun_disk.h) at the sun's
// elevation, E_sky the Preetham sky's irradiance on a horizontal plane (midpoint rule, 32 x 128). Used as
// SceneEnvironment::ground_radiance, so that the sky probe and the background below the horizon continue
// the ground plane instead of being black.
glm::vec3 OpenGroundRadiance(const SceneEnvironment& env, glm::vec3 albedo);

// The last step of every built-in scene: its bounds, `camera` as its one camera, and the lights' node
// numbers (after the meshes').
void Finish(Scene& scene, SceneCamera camera);

// The scenes (their registry is builtin_scenes.cpp).
Scene MakeHangar();   // builtin_hangar.cpp
Scene MakeOutdoor();  // builtin_outdoor.cpp

}  // namespace xs::scenes::builtin_detail
