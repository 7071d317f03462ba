// The built-in scenes (issue 5): Scenes made in code, so that `xenoscope compare` and the tests need no file.
// Owns: each scene's geometry, materials (glTF metallic-roughness semantics, scene.h), procedural textures,
// camera, punctual lights and sky, and the list `xenoscope scenes` prints. Does not own: the Scene types
// (scene.h), tessellation helpers (mesh_builder.h), material mapping or rendering (frame/).
// The code: builtin_textures.h (procedural images), builtin_assembly.h (shared helpers), builtin_hangar.cpp,
// builtin_outdoor.cpp, stops_wedge.h; builtin_scenes.cpp holds only this registry.
//
// Every scene is deterministic (no clock, no unseeded randomness: the textures hash fixed seeds), in glTF
// conventions (+Y up, metres, counter-clockwise front faces), with unit normals, white COLOR_0, TEXCOORD_0
// on every mesh and tangents on the normal-mapped ones. Units as everywhere in a Scene: point and spot
// intensity in candela, the sky in cd/m^2 (SceneEnvironment); emission is chosen so that emissive_factor x
// emissive_strength is the emitter's radiance in cd/m^2 (material_mapping.h with emissive_scale = 1).
//
//   hangar   an interior 24 m wide x 9 m high x 36 m deep (HangarLayout), closed but for a 10 m x 6 m opening
//            in the far wall onto a sunlit apron and a Preetham sky (turbidity 3, sun 25 degrees up, shining
//            in through the opening onto the floor); a glossy armoured figure silhouetted in front of the
//            opening, two deep dark side bays, polished floor tiles, metal wall panels (normal and
//            metallic-roughness maps), rough concrete, four point lights (warm, cool, a floor lamp and a
//            bright one 0.3 m from a wall), a ceiling spot, three alpha-blended glass panes and emissive
//            strips. The sunlit floor patch's bounce light comes from the light map (frame/lightmap_frame.h);
//            an upward spot stood in for it before light maps.
//   outdoor  a 60 m rough ground, walled just above eye height, under a Preetham sky with the sun 35 degrees
//            up: two rows of spheres (dielectric and gold, roughness 0.05 ... 1), boxes, a chrome ring, a
//            brushed metal post and two transparent objects; camera at eye height.
//   stops    an exposure wedge, one emissive gradient band per stop from -24 to +8 relative to white, and
//            three saturated ramps (scenes/stops_wedge.h has its layout).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "scenes/scene.h"

namespace xs::scenes {

struct BuiltinSceneInfo {
  std::string name, description;
};

// Every built-in scene, in the order `xenoscope scenes` lists them (the first is the default).
const std::vector<BuiltinSceneInfo>& BuiltinScenes();

// The named scene, or nullopt for an unknown name. Scene::source is the name.
std::optional<Scene> MakeBuiltinScene(std::string_view name);

// Whether MakeBuiltinScene(name) makes a scene, without making it (no geometry, no textures).
bool IsBuiltinScene(std::string_view name);

// The hangar's shell in world metres (tests and documentation): x in [-half_width, half_width], y in
// [0, height], z in [-half_depth, half_depth]; the opening is in the far wall z = -half_depth, x in
// [-opening_half_width, opening_half_width], y in [0, opening_height]. The side bays extend the side walls
// outwards by bay_depth for z in [bay_z0, bay_z1], y in [0, bay_height].
struct HangarLayout {
  static constexpr float kHalfWidthM = 12.0f;
  static constexpr float kHeightM = 9.0f;
  static constexpr float kHalfDepthM = 18.0f;
  static constexpr float kOpeningHalfWidthM = 5.0f;
  static constexpr float kOpeningHeightM = 6.0f;
  static constexpr float kBayDepthM = 6.0f;
  static constexpr float kBayZ0M = -15.0f;
  static constexpr float kBayZ1M = -8.0f;
  static constexpr float kBayHeightM = 5.0f;
};

}  // namespace xs::scenes
