#include "bake/sun_visibility.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "bake/bake_random.h"
#include "bake/embree_occlusion.h"
#include "shaders_cpp/math/transcendentals_f64.h"

namespace xs::bake {
namespace {

constexpr const char* kWhat = "sun visibility";

std::string ValidateOptions(const SunVisibilityOptions& options) {
  if (options.strata == 0 || options.strata > 1024) {
    return std::string(kWhat) + ": strata " + std::to_string(options.strata) + " is outside 1..1024";
  }
  if (!std::isfinite(options.angular_radius_rad) || options.angular_radius_rad < 0.0 ||
      options.angular_radius_rad > 0.5 * std::numbers::pi) {
    return std::string(kWhat) + ": angular radius " + std::to_string(options.angular_radius_rad) +
           " rad is outside [0, pi/2]";
  }
  if (!std::isfinite(options.ray_epsilon_relative) || options.ray_epsilon_relative < 0.0) {
    return std::string(kWhat) + ": ray epsilon is not a finite non-negative number";
  }
  return {};
}

// The unit light direction, or an error.
core::Expected<glm::dvec3> NormalizedLight(const glm::dvec3& to_light) {
  const double len = glm::length(to_light);
  if (!std::isfinite(len) || !(len > 0.0)) {
    return core::MakeError(std::string(kWhat) + ": light direction (" + std::to_string(to_light.x) + ", " +
                           std::to_string(to_light.y) + ", " + std::to_string(to_light.z) +
                           ") is zero or not finite");
  }
  return to_light / len;
}

struct Counts {
  std::size_t facing_away = 0;
  std::size_t zero_normal = 0;
};

// Fills `visibility` (receiver.positions.size() entries) against an already built scene.
Counts BakeVertices(const PrtMeshView& receiver, const OcclusionScene& occlusion, double eps,
                    const glm::dvec3& l, const SunVisibilityOptions& options,
                    std::vector<float>& visibility) {
  visibility.assign(receiver.positions.size(), 0.0f);
  // 0 lit, 1 facing away, 2 zero normal.
  std::vector<uint8_t> status(receiver.positions.size(), 0);
  const uint32_t strata = options.strata;
  const double inv_m = 1.0 / (static_cast<double>(strata) * static_cast<double>(strata));
  const double inv_strata = 1.0 / static_cast<double>(strata);
  const double half_sin = shaders::SinD(0.5 * options.angular_radius_rad);
  const double cap = 2.0 * half_sin * half_sin;  // 1 − cos r without cancellation
  const OrthonormalFrame frame = FrameAbout(l);

  auto bake_vertex = [&](std::size_t v) {
    const glm::dvec3 n_raw(receiver.normals[v]);
    const double len = glm::length(n_raw);
    if (!(len > 1e-12)) {
      status[v] = 2;
      return;
    }
    const glm::dvec3 n = n_raw / len;
    if (!(glm::dot(n, l) > 0.0)) {
      status[v] = 1;
      return;
    }
    const glm::dvec3 origin = glm::dvec3(receiver.positions[v]) + eps * n;
    const uint64_t vertex_hash = VertexHash(options.seed, v);
    uint64_t unblocked = 0;
    for (uint32_t i = 0; i < strata; ++i) {
      for (uint32_t j = 0; j < strata; ++j) {
        const uint64_t cell = static_cast<uint64_t>(i) * strata + j;
        const double u1 = (static_cast<double>(i) + ToUnit(SplitMix64(vertex_hash + 2 * cell))) * inv_strata;
        const double u2 =
            (static_cast<double>(j) + ToUnit(SplitMix64(vertex_hash + 2 * cell + 1))) * inv_strata;
        const double one_minus_cos = u1 * cap;
        const double cos_theta = 1.0 - one_minus_cos;
        const double sin_theta = std::sqrt(std::max(0.0, one_minus_cos * (2.0 - one_minus_cos)));
        const double phi = 2.0 * std::numbers::pi * u2;
        const glm::dvec3 s = glm::normalize(frame.t1 * (sin_theta * shaders::CosD(phi)) +
                                            frame.t2 * (sin_theta * shaders::SinD(phi)) + l * cos_theta);
        if (!(glm::dot(n, s) > 0.0)) continue;  // below the tangent plane: hidden by the surface
        if (!occlusion.Occluded(origin, s, eps)) ++unblocked;
      }
    }
    visibility[v] = static_cast<float>(static_cast<double>(unblocked) * inv_m);
  };

  if (options.parallel) {
    tbb::parallel_for(std::size_t{0}, receiver.positions.size(), bake_vertex);
  } else {
    for (std::size_t v = 0; v < receiver.positions.size(); ++v) bake_vertex(v);
  }
  Counts counts;
  counts.facing_away = static_cast<std::size_t>(std::count(status.begin(), status.end(), 1));
  counts.zero_normal = static_cast<std::size_t>(std::count(status.begin(), status.end(), 2));
  return counts;
}

}  // namespace

core::Expected<SunVisibilityResult> BakeDirectionalVisibility(const PrtMeshView& receiver,
                                                              std::span<const PrtMeshView> occluders,
                                                              const glm::dvec3& to_light,
                                                              const SunVisibilityOptions& options) {
  if (std::string e = ValidateOptions(options); !e.empty()) return core::MakeError(e);
  auto l = NormalizedLight(to_light);
  if (!l) return l.error();
  if (std::string e = ValidateBakeMesh(receiver, true, kWhat); !e.empty()) return core::MakeError(e);
  for (const PrtMeshView& o : occluders) {
    if (std::string e = ValidateBakeMesh(o, false, kWhat); !e.empty()) return core::MakeError(e);
  }

  std::vector<PrtMeshView> meshes;
  meshes.reserve(1 + occluders.size());
  meshes.push_back(receiver);
  meshes.insert(meshes.end(), occluders.begin(), occluders.end());

  SunVisibilityResult result;
  result.ray_epsilon = RayEpsilon(options.ray_epsilon_relative, BoundsDiagonal(meshes));
  if (receiver.positions.empty()) return result;

  auto scene = OcclusionScene::Build(meshes, kWhat);
  if (!scene) return scene.error();
  const Counts counts = BakeVertices(receiver, *scene, result.ray_epsilon, *l, options, result.visibility);
  result.facing_away_vertices = counts.facing_away;
  result.zero_normal_vertices = counts.zero_normal;
  return result;
}

core::Expected<std::vector<std::vector<float>>> BakeSceneSunVisibility(
    const scenes::Scene& scene, const glm::dvec3& to_sun, const SunVisibilityOptions& options,
    std::span<const uint8_t> casts_shadow) {
  if (std::string e = ValidateOptions(options); !e.empty()) return core::MakeError(e);
  if (!casts_shadow.empty() && casts_shadow.size() != scene.meshes.size()) {
    return core::MakeError(std::string(kWhat) + ": " + std::to_string(casts_shadow.size()) +
                           " casts_shadow flags for " + std::to_string(scene.meshes.size()) + " meshes");
  }
  auto l = NormalizedLight(to_sun);
  if (!l) return l.error();
  std::vector<PrtMeshView> meshes;
  meshes.reserve(scene.meshes.size());
  for (const scenes::MeshInstance& mesh : scene.meshes) {
    meshes.push_back(MakePrtMeshView(mesh));
    if (std::string e = ValidateBakeMesh(meshes.back(), true, kWhat); !e.empty()) return core::MakeError(e);
  }

  std::vector<std::vector<float>> visibility(scene.meshes.size());
  const double eps = RayEpsilon(options.ray_epsilon_relative, BoundsDiagonal(meshes));
  std::vector<PrtMeshView> occluders;
  for (std::size_t m = 0; m < meshes.size(); ++m) {
    if (casts_shadow.empty() || casts_shadow[m] != 0) occluders.push_back(meshes[m]);
  }
  auto occlusion = OcclusionScene::Build(occluders, kWhat);
  if (!occlusion) return occlusion.error();
  for (std::size_t m = 0; m < meshes.size(); ++m) {
    BakeVertices(meshes[m], *occlusion, eps, *l, options, visibility[m]);
  }
  return visibility;
}

}  // namespace xs::bake
