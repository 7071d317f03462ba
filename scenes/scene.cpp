#include "scenes/scene.h"

#include <cmath>
#include <numbers>
#include <utility>

#include "shaders_cpp/math/transcendentals_f64.h"

namespace xs::scenes {

SceneEnvironment MapEnvironment(const SceneEnvironment& base, std::shared_ptr<const EnvironmentMapImage> map,
                                double rotation_deg, double scale_stops) {
  SceneEnvironment env = base;
  env.kind = EnvironmentKind::kMap;
  env.map = std::move(map);
  env.map_rotation_rad = rotation_deg * (std::numbers::pi / 180.0);
  env.radiance_scale = static_cast<float>(shaders::Exp2D(scale_stops));
  env.sun_disk = false;
  env.sun_light = false;
  return env;
}

SceneBounds ComputeBounds(const std::vector<MeshInstance>& meshes) {
  SceneBounds bounds;
  for (const MeshInstance& mesh : meshes) {
    for (const glm::vec3& p : mesh.positions) {
      if (bounds.empty) {
        bounds.min = bounds.max = p;
        bounds.empty = false;
      } else {
        bounds.min = glm::min(bounds.min, p);
        bounds.max = glm::max(bounds.max, p);
      }
    }
  }
  return bounds;
}

SceneCamera DefaultCamera(const SceneBounds& bounds) {
  glm::dvec3 centre(0.0);
  double radius = 1.0;
  if (!bounds.empty) {
    const glm::dvec3 lo(bounds.min);
    const glm::dvec3 hi(bounds.max);
    centre = (lo + hi) * 0.5;
    const double half_diagonal = glm::length(hi - lo) * 0.5;
    if (half_diagonal > 0.0 && std::isfinite(half_diagonal)) radius = half_diagonal;
  }
  constexpr double kYfovRad = 0.78539816339744831;  // 45 degrees
  const double distance = radius / shaders::SinD(kYfovRad * 0.5);
  const glm::dvec3 position = centre + glm::dvec3(0.0, 0.0, distance);

  SceneCamera camera;
  camera.name = "default";
  camera.from_file = false;
  camera.projection = CameraProjection::kPerspective;
  camera.yfov_rad = static_cast<float>(kYfovRad);
  camera.aspect_ratio = 0.0f;
  camera.znear_m = static_cast<float>((distance - radius) * 0.5);
  camera.zfar_m = static_cast<float>((distance + radius) * 2.0);
  camera.position = glm::vec3(position);
  camera.forward = glm::vec3(0.0f, 0.0f, -1.0f);
  camera.up = glm::vec3(0.0f, 1.0f, 0.0f);
  camera.world_from_camera = glm::mat4(1.0f);
  camera.world_from_camera[3] = glm::vec4(camera.position, 1.0f);
  return camera;
}

glm::mat3 UvTransformMatrix(const TextureTransform& transform) {
  const float c = shaders::Cos(transform.rotation_rad);
  const float s = shaders::Sin(transform.rotation_rad);
  const glm::mat3 translation(1.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f, transform.offset.x, transform.offset.y,
                              1.0f);
  const glm::mat3 rotation(c, s, 0.0f, -s, c, 0.0f, 0.0f, 0.0f, 1.0f);
  const glm::mat3 scale(transform.scale.x, 0.0f, 0.0f, 0.0f, transform.scale.y, 0.0f, 0.0f, 0.0f, 1.0f);
  return translation * rotation * scale;
}

}  // namespace xs::scenes
