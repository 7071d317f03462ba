#include "bake/prt_bake.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "bake/bake_random.h"
#include "bake/embree_occlusion.h"
#include "shaders_cpp/math/sh_basis.h"
#include "shaders_cpp/math/transcendentals_f64.h"

namespace xs::bake {

PrtMeshView MakePrtMeshView(const scenes::MeshInstance& mesh) {
  return PrtMeshView{mesh.name, mesh.positions, mesh.normals, mesh.indices};
}

core::Expected<PrtBakeResult> BakePrtTransfer(const PrtMeshView& receiver,
                                              std::span<const PrtMeshView> occluders,
                                              const PrtBakeOptions& options) {
  if (options.strata == 0 || options.strata > 1024) {
    return core::MakeError("prt bake: strata " + std::to_string(options.strata) + " is outside 1..1024");
  }
  if (!std::isfinite(options.albedo)) return core::MakeError("prt bake: albedo is not finite");
  if (!std::isfinite(options.ray_epsilon_relative) || options.ray_epsilon_relative < 0.0) {
    return core::MakeError("prt bake: ray epsilon is not a finite non-negative number");
  }
  if (std::string e = ValidateBakeMesh(receiver, true, "prt bake"); !e.empty()) return core::MakeError(e);
  for (const PrtMeshView& o : occluders) {
    if (std::string e = ValidateBakeMesh(o, false, "prt bake"); !e.empty()) return core::MakeError(e);
  }

  std::vector<PrtMeshView> meshes;
  meshes.reserve(1 + occluders.size());
  meshes.push_back(receiver);
  meshes.insert(meshes.end(), occluders.begin(), occluders.end());

  PrtBakeResult result;
  result.transfer.resize(receiver.positions.size());
  const double eps = RayEpsilon(options.ray_epsilon_relative, BoundsDiagonal(meshes));
  result.ray_epsilon = eps;
  if (receiver.positions.empty()) return result;

  auto scene = OcclusionScene::Build(meshes, "prt bake");
  if (!scene) return scene.error();
  const OcclusionScene& occlusion = *scene;

  const uint32_t strata = options.strata;
  const double inv_m = 1.0 / (static_cast<double>(strata) * static_cast<double>(strata));
  const double inv_strata = 1.0 / static_cast<double>(strata);
  std::vector<uint8_t> zero_normal(receiver.positions.size(), 0);

  auto bake_vertex = [&](std::size_t v) {
    const glm::dvec3 n_raw(receiver.normals[v]);
    const double len = glm::length(n_raw);
    if (!(len > 1e-12)) {
      zero_normal[v] = 1;
      return;
    }
    const glm::dvec3 n = n_raw / len;
    const OrthonormalFrame frame = FrameAbout(n);
    const glm::dvec3& t1 = frame.t1;
    const glm::dvec3& t2 = frame.t2;
    const glm::dvec3 origin = glm::dvec3(receiver.positions[v]) + eps * n;

    shaders::ShCoefficients9 sum{};
    const uint64_t vertex_hash = VertexHash(options.seed, v);
    for (uint32_t i = 0; i < strata; ++i) {
      for (uint32_t j = 0; j < strata; ++j) {
        const uint64_t cell = static_cast<uint64_t>(i) * strata + j;
        const uint64_t h1 = SplitMix64(vertex_hash + 2 * cell);
        const uint64_t h2 = SplitMix64(vertex_hash + 2 * cell + 1);
        const double u1 = (static_cast<double>(i) + ToUnit(h1)) * inv_strata;
        const double u2 = (static_cast<double>(j) + ToUnit(h2)) * inv_strata;
        const double r = std::sqrt(u1);
        const double phi = 2.0 * std::numbers::pi * u2;
        const double z = std::sqrt(std::max(0.0, 1.0 - u1));
        const glm::dvec3 s =
            glm::normalize(t1 * (r * shaders::CosD(phi)) + t2 * (r * shaders::SinD(phi)) + n * z);

        if (occlusion.Occluded(origin, s, eps)) continue;
        const shaders::ShCoefficients9 y = shaders::ShBasis9(s);
        for (std::size_t k = 0; k < 9; ++k) sum[k] += y[k];
      }
    }
    for (std::size_t k = 0; k < 9; ++k) result.transfer[v].t[k] = options.albedo * sum[k] * inv_m;
  };

  if (options.parallel) {
    tbb::parallel_for(std::size_t{0}, receiver.positions.size(), bake_vertex);
  } else {
    for (std::size_t v = 0; v < receiver.positions.size(); ++v) bake_vertex(v);
  }
  result.zero_normal_vertices =
      static_cast<std::size_t>(std::count(zero_normal.begin(), zero_normal.end(), 1));
  return result;
}

}  // namespace xs::bake
