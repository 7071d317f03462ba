#include "scenes/default_camera.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include "shaders_cpp/math/transcendentals_f64.h"

namespace xs::scenes {

SceneCamera OrbitCamera(const SceneBounds& bounds, double yaw_deg, double pitch_deg, double aspect) {
  SceneCamera camera = DefaultCamera(bounds);  // centre, radius and the fixed fields
  glm::dvec3 centre(0.0);
  double radius = 1.0;
  if (!bounds.empty) {
    const glm::dvec3 lo(bounds.min), hi(bounds.max);
    centre = (lo + hi) * 0.5;
    const double half_diagonal = glm::length(hi - lo) * 0.5;
    if (half_diagonal > 0.0 && std::isfinite(half_diagonal)) radius = half_diagonal;
  }
  const double half_v = 0.5 * (std::numbers::pi / 4.0);  // DefaultCamera's 45 degrees, in double as there
  const double half_h =
      shaders::AtanD((aspect > 0.0 && std::isfinite(aspect) ? aspect : 1.0) * shaders::TanD(half_v));
  const double distance = radius / shaders::SinD(std::min(half_v, half_h));
  const double deg = std::numbers::pi / 180.0;
  const double yaw = yaw_deg * deg, pitch = std::clamp(pitch_deg, -89.0, 89.0) * deg;
  const glm::dvec3 out(shaders::CosD(pitch) * shaders::SinD(yaw), shaders::SinD(pitch),
                       shaders::CosD(pitch) * shaders::CosD(yaw));
  const glm::dvec3 back = glm::normalize(out);  // the camera's +Z
  const glm::dvec3 right = glm::normalize(glm::cross(glm::dvec3(0.0, 1.0, 0.0), back));
  const glm::dvec3 up = glm::cross(back, right);
  const glm::dvec3 position = centre + back * distance;
  camera.name = "default";
  camera.znear_m = static_cast<float>((distance - radius) * 0.5);
  camera.zfar_m = static_cast<float>((distance + radius) * 2.0);
  camera.position = glm::vec3(position);
  camera.forward = glm::vec3(-back);
  camera.up = glm::vec3(up);
  camera.world_from_camera = glm::mat4(glm::vec4(glm::vec3(right), 0.0f), glm::vec4(glm::vec3(up), 0.0f),
                                       glm::vec4(glm::vec3(back), 0.0f), glm::vec4(camera.position, 1.0f));
  return camera;
}

core::Expected<SceneCamera> SelectSceneCamera(const Scene& scene, const std::string& which) {
  std::string names;
  for (size_t i = 0; i < scene.cameras.size(); ++i) {
    names += (i ? ", " : "") + std::to_string(i) + " '" + scene.cameras[i].name + "'";
    if (scene.cameras[i].name == which) return scene.cameras[i];
  }
  const bool digits = !which.empty() && which.size() < 10 &&
                      std::all_of(which.begin(), which.end(), [](char c) { return c >= '0' && c <= '9'; });
  if (digits && std::stoul(which) < scene.cameras.size()) return scene.cameras[std::stoul(which)];
  return core::MakeError(
      "--camera '" + which +
      "': " + (scene.cameras.empty() ? "the scene has no cameras" : "no such camera (" + names + ")"));
}

}  // namespace xs::scenes
