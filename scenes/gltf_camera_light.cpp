// glTF cameras and KHR_lights_punctual lights -> Scene (gltf_converter.h; the rules are gltf_loader.h's).
#include "scenes/gltf_converter.h"

#include <cstddef>
#include <string>

namespace xs::scenes::gltf {

void Converter::AddCamera(int node_index, const glm::dmat4& world) {
  const int camera_index = model_.nodes[static_cast<std::size_t>(node_index)].camera;
  const tinygltf::Camera& camera = model_.cameras[static_cast<std::size_t>(camera_index)];
  const std::string what = "camera " + Str(camera_index) + " (node " + Str(node_index) + ")";
  SceneCamera out;
  out.name = camera.name.empty() ? "camera " + Str(camera_index) : camera.name;
  out.from_file = true;
  if (camera.type == "perspective") {
    const tinygltf::PerspectiveCamera& p = camera.perspective;
    const bool ok = std::isfinite(p.yfov) && p.yfov > 0.0 && p.yfov < 3.14159265358979 &&
                    FitsFloat(p.znear) && p.znear > 0.0 && FitsFloat(p.zfar) &&
                    (p.zfar == 0.0 || p.zfar > p.znear) && FitsFloat(p.aspectRatio) && p.aspectRatio >= 0.0;
    if (!ok) {
      Warn(what + ": invalid perspective parameters, ignored");
      return;
    }
    out.projection = CameraProjection::kPerspective;
    out.yfov_rad = static_cast<float>(p.yfov);
    out.aspect_ratio = static_cast<float>(p.aspectRatio);
    out.znear_m = static_cast<float>(p.znear);
    out.zfar_m = static_cast<float>(p.zfar);
  } else if (camera.type == "orthographic") {
    const tinygltf::OrthographicCamera& o = camera.orthographic;
    const bool ok = FitsFloat(o.xmag) && o.xmag != 0.0 && FitsFloat(o.ymag) && o.ymag != 0.0 &&
                    FitsFloat(o.znear) && o.znear >= 0.0 && FitsFloat(o.zfar) && o.zfar > o.znear;
    if (!ok) {
      Warn(what + ": invalid orthographic parameters, ignored");
      return;
    }
    out.projection = CameraProjection::kOrthographic;
    out.xmag = static_cast<float>(o.xmag);
    out.ymag = static_cast<float>(o.ymag);
    out.znear_m = static_cast<float>(o.znear);
    out.zfar_m = static_cast<float>(o.zfar);
  } else {
    Warn(what + ": unknown type '" + camera.type + "', ignored");
    return;
  }
  const glm::dmat3 linear = Upper3x3(world);
  out.world_from_camera = glm::mat4(world);
  out.position = glm::vec3(world[3]);
  out.forward = NormalizeOrZero(linear * glm::dvec3(0.0, 0.0, -1.0));
  out.up = NormalizeOrZero(linear * glm::dvec3(0.0, 1.0, 0.0));
  if (out.forward == glm::vec3(0.0f) || out.up == glm::vec3(0.0f) || !std::isfinite(out.position.x) ||
      !std::isfinite(out.position.y) || !std::isfinite(out.position.z)) {
    Warn(what + ": degenerate transform, ignored");
    return;
  }
  scene_.cameras.push_back(std::move(out));
}

core::Status Converter::AddLight(int node_index, const glm::dmat4& world) {
  const tinygltf::Node& node = model_.nodes[static_cast<std::size_t>(node_index)];
  const auto ext = node.extensions.find("KHR_lights_punctual");
  if (ext == node.extensions.end()) return core::OkStatus();
  const std::string what = "node " + Str(node_index) + " KHR_lights_punctual";
  const std::optional<double> light_number =
      ext->second.IsObject() && ext->second.Has("light") ? Number(ext->second.Get("light")) : std::nullopt;
  if (!light_number) return core::MakeError(what + ": no light index");
  if (*light_number < 0.0 || *light_number >= static_cast<double>(model_.lights.size()) ||
      *light_number != std::floor(*light_number)) {
    return core::MakeError(what + ": light " + FormatNumber(*light_number) + " out of range (" +
                           Str(uint64_t{model_.lights.size()}) + " lights)");
  }
  const auto light_index = static_cast<std::size_t>(*light_number);
  const tinygltf::Light& light = model_.lights[light_index];
  const std::string light_what = "light " + Str(uint64_t{light_index});
  SceneLight out;
  out.name = light.name.empty() ? light_what : light.name;
  out.node = node_index;
  if (light.type == "directional") {
    out.type = LightType::kDirectional;
  } else if (light.type == "point") {
    out.type = LightType::kPoint;
  } else if (light.type == "spot") {
    out.type = LightType::kSpot;
  } else {
    Warn(light_what + ": unknown type '" + light.type + "', ignored");
    return core::OkStatus();
  }
  if (light.color.size() == 3 && AllFitFloat(light.color)) {
    out.color = glm::vec3(glm::dvec3(light.color[0], light.color[1], light.color[2]));
  } else if (!light.color.empty()) {
    Warn(light_what + ": color is not 3 finite numbers, using white");
  }
  if (FitsFloat(light.intensity) && light.intensity >= 0.0) {
    out.intensity = static_cast<float>(light.intensity);
  } else {
    Warn(light_what + ": intensity is not a finite number >= 0, using 1");
  }
  if (FitsFloat(light.range) && light.range >= 0.0) {
    out.range_m = static_cast<float>(light.range);
  } else {
    Warn(light_what + ": range is not a finite number > 0, using infinite");
  }
  if (out.type == LightType::kSpot) {
    const double inner = light.spot.innerConeAngle;
    const double outer = light.spot.outerConeAngle;
    // The README asks for 0 <= inner < outer <= pi/2. Blender writes inner == outer for a spot blend of 0,
    // and outer = float(pi/2) = pi/2 + 4.4e-8 for its widest spot: both are kept (a hard-edged cone; the
    // cone ramp's max(1e-3, cos inner - cos outer) keeps it finite), outer clamped to pi/2.
    constexpr double kHalfPi = 1.5707963267948966;
    if (std::isfinite(inner) && std::isfinite(outer) && inner >= 0.0 && inner <= outer && outer > 0.0 &&
        outer <= kHalfPi + 1e-6) {
      out.outer_cone_rad = static_cast<float>(std::min(outer, kHalfPi));
      out.inner_cone_rad = std::min(static_cast<float>(inner), out.outer_cone_rad);
    } else {
      Warn(light_what + ": spot cone angles not 0 <= inner <= outer <= pi/2, outer > 0; using 0 and pi/4");
    }
  }
  out.position = glm::vec3(world[3]);
  out.direction = NormalizeOrZero(Upper3x3(world) * glm::dvec3(0.0, 0.0, -1.0));
  if (out.direction == glm::vec3(0.0f) || !std::isfinite(out.position.x) || !std::isfinite(out.position.y) ||
      !std::isfinite(out.position.z)) {
    Warn(light_what + " (node " + Str(node_index) + "): degenerate transform, ignored");
    return core::OkStatus();
  }
  scene_.lights.push_back(std::move(out));
  return core::OkStatus();
}

}  // namespace xs::scenes::gltf
