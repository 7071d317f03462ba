// Internal to frame/: the definition of PreparedScene (frame.h declares it opaque), written by prepare.cpp
// and read by every pass. Owns: the baked per-scene and per-mesh data a frame draws with. Does not own the
// bakes themselves (bake/) or how a pass uses them (the *_pass.cpp files).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "frame/frame.h"
#include "frame/lightmap_frame.h"
#include "raster/texture.h"
#include "scenes/material_mapping.h"
#include "scenes/scene.h"
#include "shaders_cpp/math/area_specular.h"
#include "shaders_cpp/math/punctual_light.h"
#include "shaders_cpp/math/sh_basis.h"
#include "shaders_cpp/math/sky_map.h"
#include "shaders_cpp/math/sun_disk.h"

namespace xs::frame {

struct MeshPrepared {
  std::vector<float> prt_ratio, specular_occlusion, sun_visibility;  // per vertex
  scenes::MappedMaterial material;
  glm::vec3 bounds_center{0.0f};
  float bounds_radius = 0.0f;  // of the box's bounding sphere
};

struct PreparedScene {
  scenes::Scene scene;
  shaders::SkyMapParams sky;  // without the sun's disk (the sun is a light when sun_light is set)
  std::optional<shaders::SunDisk> sun_disk;
  glm::dvec3 sun_direction{0.0, 1.0, 0.0};
  shaders::ShRgb9f sh{};
  glm::vec3 dominant_light{0.0f, 0.0f, 1.0f};
  shaders::AreaSpecularTables tables;
  raster::Texture environment;
  std::vector<shaders::PunctualLight> static_lights;   // the sun
  std::vector<shaders::PunctualLight> dynamic_lights;  // the scene's punctual lights
  std::vector<MeshPrepared> meshes;
  std::shared_ptr<const FrameLightmap> lightmap;  // PrepareOptions::lightmap
  std::vector<std::string> warnings;              // material mapping
  double seconds = 0.0;
};

}  // namespace xs::frame
