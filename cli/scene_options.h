// The options that change the light a scene sits in, shared by `render` and `compare` (and meant for golden
// cases: a case fills SceneLightingOptions and calls ApplySceneLightingOptions). Owns: their names, parsing,
// ranges, units and how they rewrite Scene::environment. Does not own: the environment's rendering
// (frame/environment.h, frame/prepare.cpp) or the map reader (scenes/environment_map.h).
//   --envmap FILE            HDR environment map (.exr/.hdr; the layouts of scenes/environment_map.h, as
//                            `sh --layout auto`): background, SH probe and reflections. Its values x
//                            2^(--envmap-scale) are taken as radiance in cd/m^2 (nits). Replaces the sky and
//                            the sun.
//   --envmap-rotation DEG    turns the map about +Y (right-handed: +Z towards +X), default 0
//   --envmap-scale STOPS     multiplies the map by 2^STOPS, default 0
//   --sky preetham|cie|none  the built-in sky model (none: black all round and no sun: the file's lights)
//   --turbidity T            Preetham turbidity (also the CIE sky's zenith luminance), [1, 30]
//   --sun-elevation DEG      the sun above the horizon, [-90, 90]
//   --sun-azimuth DEG        from +Z towards +X, as `bake sky` (0 = +Z, the glTF default sun's azimuth)
//   --sun on|off             off: no sun disk and no sun light
//   --ground-albedo A        [0, 1]: the ground below the horizon is a Lambertian plane of albedo A under
//                            the sky and sun (radiance A E / pi, E the horizontal illuminance)
//   --background environment|none|R,G,B   what is drawn behind the geometry: the environment (default),
//                            nothing (black), or constant linear Rec.709 radiance R,G,B in cd/m^2
//   --camera N|NAME          one of the file's cameras, by index (node order) or name
//   --camera-orbit YAW,PITCH the default camera (scenes/default_camera.h OrbitCamera) turned around the
//                            model: degrees, yaw about +Y from +Z towards +X, pitch upwards
#pragma once

#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "core/status.h"
#include "scenes/scene.h"

namespace xs::cli {

struct SceneLightingOptions {
  std::string envmap;
  double envmap_rotation_deg = 0.0;
  double envmap_scale_stops = 0.0;
  std::string sky;  // empty: the scene's
  std::optional<double> turbidity;
  std::optional<double> sun_elevation_deg;
  std::optional<double> sun_azimuth_deg;
  std::string sun;  // empty, "on" or "off"
  std::optional<double> ground_albedo;
  std::string background;    // empty or "environment": the environment
  std::string camera;        // empty: the scene's
  std::string camera_orbit;  // "YAW,PITCH" degrees; empty: none
};

void AddSceneLightingOptions(CLI::App& command, SceneLightingOptions& options);

// Rewrites scene.environment; errors name the option (and the file).
core::Status ApplySceneLightingOptions(const SceneLightingOptions& options, scenes::Scene& scene);

// Rewrites scene.camera for --camera / --camera-orbit, and for a scene on the default camera (no camera of
// its own) refits it to the viewport's aspect (width / height) so a portrait frame holds the whole model.
core::Status ApplySceneCameraOptions(const SceneLightingOptions& options, double aspect,
                                     scenes::Scene& scene);

// Both of the above, lighting first, for a width_px x height_px frame (what render and compare run).
core::Status ApplySceneOptions(const SceneLightingOptions& options, uint32_t width_px, uint32_t height_px,
                               scenes::Scene& scene);

}  // namespace xs::cli
