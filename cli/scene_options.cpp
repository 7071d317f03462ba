#include "cli/scene_options.h"

#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include "core/parse_number.h"
#include "scenes/default_camera.h"
#include "scenes/environment_map.h"
#include "shaders_cpp/math/sky_map.h"
#include "shaders_cpp/math/sun_disk.h"
#include "shaders_cpp/math/transcendentals_f64.h"

namespace xs::cli {

namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

// Horizontal illuminance (lux) of the environment's sky model above the horizon plus the sun (when it is a
// light or a disk): the sky by a 256 x 64 midpoint sum over the upper hemisphere's equirect rows (the sky is
// smooth), the sun as its disk's normal illuminance times sin(elevation).
double HorizontalIlluminanceLux(const scenes::SceneEnvironment& env) {
  shaders::SkyMapParams params;
  params.model = env.kind == scenes::EnvironmentKind::kCieClear ? shaders::SkyModel::kCieClear
                                                                : shaders::SkyModel::kPreetham;
  params.sun_direction = env.sun_direction;
  params.turbidity = env.turbidity;
  params.scene_radiance_per_kcd_m2 = shaders::kSceneRadiancePerKcdM2 * env.radiance_scale;
  double e = 0.0;
  if (env.kind == scenes::EnvironmentKind::kPreetham || env.kind == scenes::EnvironmentKind::kCieClear) {
    const shaders::SkyEvaluator sky(params);
    constexpr uint32_t kW = 256, kH = 128;  // rows 0 .. 63 are the upper hemisphere
    for (uint32_t y = 0; y < kH / 2; ++y) {
      const double solid_angle = shaders::EquirectPixelSolidAngleSr(y, kW, kH);
      for (uint32_t x = 0; x < kW; ++x) {
        const glm::dvec3 d = shaders::EquirectPixelDirection(x, y, kW, kH);
        const glm::dvec3 l = sky.RadianceRgb(d);
        e += (0.2126 * l.r + 0.7152 * l.g + 0.0722 * l.b) * d.y * solid_angle;
      }
    }
  }
  if ((env.sun_light || env.sun_disk) && env.sun_direction.y > 0.0) {
    const shaders::SunDisk disk;
    e += disk.luminance_kcd_m2 * params.scene_radiance_per_kcd_m2 *
         shaders::SunDiskSolidAngleSr(disk.angular_radius_rad) * env.sun_direction.y /
         glm::length(env.sun_direction);
  }
  return e;
}

core::Expected<glm::vec3> ParseRgb(const std::string& text) {
  glm::vec3 rgb(0.0f);
  size_t begin = 0;
  for (int c = 0; c < 3; ++c) {
    const size_t comma = text.find(',', begin);
    if ((c < 2) == (comma == std::string::npos)) break;
    const core::Expected<float> v =
        core::ParseFloatInput(text.substr(begin, comma == std::string::npos ? comma : comma - begin));
    if (!v || !std::isfinite(*v) || *v < 0.0f) break;
    rgb[c] = *v;
    if (c == 2) return rgb;
    begin = comma + 1;
  }
  return core::MakeError(
      "--background '" + text +
      "': expected environment, none or three linear values R,G,B >= 0 (cd/m^2), e.g. 0,0,0");
}

}  // namespace

void AddSceneLightingOptions(CLI::App& command, SceneLightingOptions& options) {
  command.add_option(
      "--envmap", options.envmap,
      "HDR environment map (.exr/.hdr; equirect 2:1, cube strip 6:1 or cross 4:3): background, "
      "SH probe and reflections; values x 2^scale are cd/m^2");
  command.add_option("--envmap-rotation", options.envmap_rotation_deg,
                     "degrees the map turns about +Y (+Z towards +X)");
  command.add_option("--envmap-scale", options.envmap_scale_stops,
                     "stops: the map's values x 2^STOPS = cd/m^2");
  command.add_option("--sky", options.sky, "built-in sky: preetham, cie or none (black, no sun)")
      ->check(CLI::IsMember({"preetham", "cie", "none"}));
  command.add_option("--turbidity", options.turbidity, "sky turbidity, 1 to 30 (default 3)");
  command.add_option("--sun-elevation", options.sun_elevation_deg, "sun elevation in degrees, -90 to 90");
  command.add_option("--sun-azimuth", options.sun_azimuth_deg,
                     "sun azimuth in degrees from +Z towards +X (as bake sky; the glTF default sun is at 0)");
  command.add_option("--sun", options.sun, "on or off (off: no sun disk, no sun light)")
      ->check(CLI::IsMember({"on", "off"}));
  command.add_option("--ground-albedo", options.ground_albedo,
                     "ground below the horizon: Lambertian albedo 0 to 1 under the sky and sun");
  command.add_option("--background", options.background,
                     "behind the geometry: environment (default), none (black) or R,G,B linear cd/m^2");
  command.add_option("--camera", options.camera, "one of the file's cameras, by index or name");
  command.add_option(
      "--camera-orbit", options.camera_orbit,
      "YAW,PITCH degrees: the default framing camera turned around the model (yaw from +Z towards "
      "+X, pitch up)");
}

core::Status ApplySceneLightingOptions(const SceneLightingOptions& options, scenes::Scene& scene) {
  scenes::SceneEnvironment& env = scene.environment;
  auto finite = [](double v) { return std::isfinite(v); };
  if (!finite(options.envmap_rotation_deg))
    return core::MakeError("--envmap-rotation: expected a finite number of degrees");
  if (!finite(options.envmap_scale_stops) || std::fabs(options.envmap_scale_stops) > 64.0)
    return core::MakeError("--envmap-scale: expected a finite number of stops in [-64, 64]");
  if (!options.envmap.empty() && !options.sky.empty())
    return core::MakeError("--envmap and --sky exclude each other");
  if (options.turbidity &&
      !(*options.turbidity >= scenes::kMinTurbidity && *options.turbidity <= scenes::kMaxTurbidity))
    return core::MakeError("--turbidity: expected a value in [1, 30]");
  if (options.sun_elevation_deg && !(std::fabs(*options.sun_elevation_deg) <= 90.0))
    return core::MakeError("--sun-elevation: expected degrees in [-90, 90]");
  if (options.sun_azimuth_deg && !finite(*options.sun_azimuth_deg))
    return core::MakeError("--sun-azimuth: expected a finite number of degrees");
  if (options.ground_albedo && !(*options.ground_albedo >= 0.0 && *options.ground_albedo <= 1.0))
    return core::MakeError("--ground-albedo: expected a value in [0, 1]");
  std::optional<glm::vec3> background;
  bool background_none = false;
  if (options.background == "none") {
    background_none = true;
  } else if (!options.background.empty() && options.background != "environment") {
    core::Expected<glm::vec3> rgb = ParseRgb(options.background);
    if (!rgb) return rgb.error();
    background = *rgb;
  }

  if (!options.envmap.empty()) {
    core::Expected<scenes::EnvironmentMapImage> map = scenes::ReadEnvironmentMap(options.envmap);
    if (!map) return map.error();
    env = scenes::MapEnvironment(env, std::make_shared<const scenes::EnvironmentMapImage>(std::move(*map)),
                                 options.envmap_rotation_deg, options.envmap_scale_stops);
  } else if (options.envmap_rotation_deg != 0.0 || options.envmap_scale_stops != 0.0) {
    return core::MakeError("--envmap-rotation and --envmap-scale need --envmap");
  }
  if (options.sky == "preetham" || options.sky == "cie") {
    if (env.kind == scenes::EnvironmentKind::kMap || env.kind == scenes::EnvironmentKind::kUniform) {
      env = scenes::SceneEnvironment{};  // the sky and sun a glTF file got before the studio default
    }
    env.kind = options.sky == "cie" ? scenes::EnvironmentKind::kCieClear : scenes::EnvironmentKind::kPreetham;
  } else if (options.sky == "none") {
    // Black all round, no sun: only the file's own lights.
    env.kind = scenes::EnvironmentKind::kUniform;
    env.uniform_radiance = glm::vec3(0.0f);
    env.map.reset();
    env.sun_disk = env.sun_light = false;
  }
  const bool has_sky =
      env.kind == scenes::EnvironmentKind::kPreetham || env.kind == scenes::EnvironmentKind::kCieClear;
  const bool sky_options = options.turbidity || options.sun_elevation_deg || options.sun_azimuth_deg ||
                           !options.sun.empty() || options.ground_albedo;
  if (sky_options && !has_sky)
    return core::MakeError(
        "--turbidity, --sun*, --ground-albedo need a built-in sky (this scene's environment is " +
        std::string(env.kind == scenes::EnvironmentKind::kMap ? "an environment map" : "uniform") +
        "; add --sky preetham or --sky cie)");
  if (options.turbidity) env.turbidity = *options.turbidity;
  if (options.sun_elevation_deg || options.sun_azimuth_deg) {
    const glm::dvec3 d = glm::normalize(env.sun_direction);
    const double el =
        options.sun_elevation_deg ? *options.sun_elevation_deg * kDegToRad : shaders::AsinD(d.y);
    const double az =
        options.sun_azimuth_deg ? *options.sun_azimuth_deg * kDegToRad : shaders::Atan2D(d.x, d.z);
    env.sun_direction = glm::dvec3(shaders::CosD(el) * shaders::SinD(az), shaders::SinD(el),
                                   shaders::CosD(el) * shaders::CosD(az));
  }
  if (options.sun == "off") env.sun_disk = env.sun_light = false;
  if (options.sun == "on") env.sun_disk = env.sun_light = true;
  if (options.ground_albedo) {
    const double radiance = *options.ground_albedo * HorizontalIlluminanceLux(env) / std::numbers::pi;
    env.ground_radiance = glm::vec3(static_cast<float>(radiance / env.radiance_scale));
  }
  if (background_none) env.background_visible = false;
  if (background) env.background_radiance = background;
  return core::OkStatus();
}

core::Status ApplySceneCameraOptions(const SceneLightingOptions& options, double aspect,
                                     scenes::Scene& scene) {
  if (!options.camera.empty() && !options.camera_orbit.empty())
    return core::MakeError("--camera and --camera-orbit exclude each other");
  if (!options.camera.empty()) {
    core::Expected<scenes::SceneCamera> camera = scenes::SelectSceneCamera(scene, options.camera);
    if (!camera) return camera.error();
    scene.camera = *camera;
    return core::OkStatus();
  }
  if (!options.camera_orbit.empty()) {
    const size_t comma = options.camera_orbit.find(',');
    const core::Expected<float> yaw = core::ParseFloatInput(options.camera_orbit.substr(0, comma));
    const core::Expected<float> pitch = comma == std::string::npos
                                            ? core::Expected<float>(core::MakeError(""))
                                            : core::ParseFloatInput(options.camera_orbit.substr(comma + 1));
    if (!yaw || !pitch || !std::isfinite(*yaw) || !(std::fabs(*pitch) <= 89.0f))
      return core::MakeError("--camera-orbit '" + options.camera_orbit +
                             "': expected YAW,PITCH in degrees, pitch in [-89, 89], e.g. 30,20");
    scene.camera = scenes::OrbitCamera(scene.bounds, *yaw, *pitch, aspect);
    return core::OkStatus();
  }
  if (scene.cameras.empty() && !scene.camera.from_file && scene.camera.name == "default" && aspect < 1.0)
    scene.camera = scenes::OrbitCamera(scene.bounds, 0.0, 0.0, aspect);
  return core::OkStatus();
}

core::Status ApplySceneOptions(const SceneLightingOptions& options, uint32_t width_px, uint32_t height_px,
                               scenes::Scene& scene) {
  if (core::Status lit = ApplySceneLightingOptions(options, scene); !lit) return lit;
  return ApplySceneCameraOptions(options, static_cast<double>(width_px) / static_cast<double>(height_px),
                                 scene);
}

}  // namespace xs::cli
