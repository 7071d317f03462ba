#include "bake/prt_bake.h"

#include <embree3/rtcore.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "shaders_cpp/sh_basis.h"

namespace xs::bake {
namespace {

uint64_t SplitMix64(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// Uniform in [0, 1) from the top 53 bits.
double ToUnit(uint64_t x) { return static_cast<double>(x >> 11) * 0x1.0p-53; }

bool Finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

std::string MeshLabel(const PrtMeshView& mesh) {
  return mesh.name.empty() ? std::string("<unnamed>") : mesh.name;
}

// Validates the shared triangle-list rules; `need_normals` for the receiver.
std::string ValidateMesh(const PrtMeshView& mesh, bool need_normals) {
  const std::string label = "prt bake: mesh '" + MeshLabel(mesh) + "': ";
  if (mesh.indices.size() % 3 != 0) {
    return label + "index count " + std::to_string(mesh.indices.size()) + " is not a multiple of 3";
  }
  for (std::size_t i = 0; i < mesh.indices.size(); ++i) {
    if (mesh.indices[i] >= mesh.positions.size()) {
      return label + "index " + std::to_string(i) + " (triangle " + std::to_string(i / 3) + ") is " +
             std::to_string(mesh.indices[i]) + ", out of range for " + std::to_string(mesh.positions.size()) +
             " vertices";
    }
  }
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    if (!Finite(mesh.positions[v])) return label + "position " + std::to_string(v) + " is not finite";
  }
  if (need_normals) {
    if (mesh.normals.size() != mesh.positions.size()) {
      return label + std::to_string(mesh.normals.size()) + " normals for " +
             std::to_string(mesh.positions.size()) + " positions";
    }
    for (std::size_t v = 0; v < mesh.normals.size(); ++v) {
      if (!Finite(mesh.normals[v])) return label + "normal " + std::to_string(v) + " is not finite";
    }
  }
  return {};
}

// RAII for the Embree handles.
struct EmbreeScene {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  EmbreeScene() = default;
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;
  ~EmbreeScene() {
    if (scene != nullptr) rtcReleaseScene(scene);
    if (device != nullptr) rtcReleaseDevice(device);
  }
};

std::string AttachMesh(EmbreeScene& es, const PrtMeshView& mesh) {
  if (mesh.indices.empty()) return {};
  RTCGeometry geom = rtcNewGeometry(es.device, RTC_GEOMETRY_TYPE_TRIANGLE);
  if (geom == nullptr) return "prt bake: Embree could not create a geometry";
  auto* vb = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                         3 * sizeof(float), mesh.positions.size()));
  auto* ib = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                            3 * sizeof(unsigned), mesh.indices.size() / 3));
  if (vb == nullptr || ib == nullptr) {
    rtcReleaseGeometry(geom);
    return "prt bake: Embree could not allocate buffers for mesh '" + MeshLabel(mesh) + "'";
  }
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    vb[3 * v + 0] = mesh.positions[v].x;
    vb[3 * v + 1] = mesh.positions[v].y;
    vb[3 * v + 2] = mesh.positions[v].z;
  }
  for (std::size_t i = 0; i < mesh.indices.size(); ++i) ib[i] = mesh.indices[i];
  rtcCommitGeometry(geom);
  rtcAttachGeometry(es.scene, geom);
  rtcReleaseGeometry(geom);
  return {};
}

void ExtendBounds(const PrtMeshView& mesh, glm::dvec3& lo, glm::dvec3& hi) {
  for (const glm::vec3& p : mesh.positions) {
    lo = glm::min(lo, glm::dvec3(p));
    hi = glm::max(hi, glm::dvec3(p));
  }
}

}  // namespace

PrtMeshView MakePrtMeshView(const MeshInstance& mesh) {
  return PrtMeshView{mesh.name, mesh.positions, mesh.normals, mesh.indices};
}

Expected<PrtBakeResult> BakePrtTransfer(const PrtMeshView& receiver, std::span<const PrtMeshView> occluders,
                                        const PrtBakeOptions& options) {
  if (options.strata == 0 || options.strata > 1024) {
    return MakeError("prt bake: strata " + std::to_string(options.strata) + " is outside 1..1024");
  }
  if (!std::isfinite(options.albedo)) return MakeError("prt bake: albedo is not finite");
  if (!std::isfinite(options.ray_epsilon_relative) || options.ray_epsilon_relative < 0.0) {
    return MakeError("prt bake: ray epsilon is not a finite non-negative number");
  }
  if (std::string e = ValidateMesh(receiver, true); !e.empty()) return MakeError(e);
  for (const PrtMeshView& o : occluders) {
    if (std::string e = ValidateMesh(o, false); !e.empty()) return MakeError(e);
  }

  PrtBakeResult result;
  result.transfer.resize(receiver.positions.size());
  glm::dvec3 lo(std::numeric_limits<double>::infinity());
  glm::dvec3 hi(-std::numeric_limits<double>::infinity());
  ExtendBounds(receiver, lo, hi);
  for (const PrtMeshView& o : occluders) ExtendBounds(o, lo, hi);
  const double diagonal = lo.x <= hi.x ? glm::length(hi - lo) : 0.0;
  const double eps = std::max(options.ray_epsilon_relative * diagonal, 1e-7);
  result.ray_epsilon = eps;
  if (receiver.positions.empty()) return result;

  EmbreeScene es;
  es.device = rtcNewDevice("threads=1");
  if (es.device == nullptr) return MakeError("prt bake: Embree device creation failed");
  es.scene = rtcNewScene(es.device);
  if (es.scene == nullptr) return MakeError("prt bake: Embree scene creation failed");
  rtcSetSceneFlags(es.scene, RTC_SCENE_FLAG_ROBUST);
  if (std::string e = AttachMesh(es, receiver); !e.empty()) return MakeError(e);
  for (const PrtMeshView& o : occluders) {
    if (std::string e = AttachMesh(es, o); !e.empty()) return MakeError(e);
  }
  rtcCommitScene(es.scene);
  if (const RTCError err = rtcGetDeviceError(es.device); err != RTC_ERROR_NONE) {
    return MakeError("prt bake: Embree error " + std::to_string(static_cast<int>(err)) +
                     " building the scene");
  }

  const uint32_t strata = options.strata;
  const double inv_m = 1.0 / (static_cast<double>(strata) * static_cast<double>(strata));
  const double inv_strata = 1.0 / static_cast<double>(strata);
  const uint64_t seed_hash = SplitMix64(options.seed);
  std::vector<uint8_t> zero_normal(receiver.positions.size(), 0);

  auto bake_vertex = [&](std::size_t v) {
    const glm::dvec3 n_raw(receiver.normals[v]);
    const double len = glm::length(n_raw);
    if (!(len > 1e-12)) {
      zero_normal[v] = 1;
      return;
    }
    const glm::dvec3 n = n_raw / len;
    // Duff et al. 2017 orthonormal basis.
    const double sign = std::copysign(1.0, n.z);
    const double a = -1.0 / (sign + n.z);
    const double b = n.x * n.y * a;
    const glm::dvec3 t1(1.0 + sign * n.x * n.x * a, sign * b, -sign * n.x);
    const glm::dvec3 t2(b, sign + n.y * n.y * a, -n.y);
    const glm::dvec3 origin = glm::dvec3(receiver.positions[v]) + eps * n;

    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    shaders::ShCoefficients9 sum{};
    const uint64_t vertex_hash = SplitMix64(seed_hash ^ SplitMix64(static_cast<uint64_t>(v)));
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
        const glm::dvec3 s = glm::normalize(t1 * (r * std::cos(phi)) + t2 * (r * std::sin(phi)) + n * z);

        RTCRay ray{};
        ray.org_x = static_cast<float>(origin.x);
        ray.org_y = static_cast<float>(origin.y);
        ray.org_z = static_cast<float>(origin.z);
        ray.tnear = static_cast<float>(eps);
        ray.dir_x = static_cast<float>(s.x);
        ray.dir_y = static_cast<float>(s.y);
        ray.dir_z = static_cast<float>(s.z);
        ray.time = 0.0f;
        ray.tfar = std::numeric_limits<float>::infinity();
        ray.mask = 0xFFFFFFFFu;
        ray.id = 0;
        ray.flags = 0;
        rtcOccluded1(es.scene, &context, &ray);
        if (ray.tfar < 0.0f) continue;  // occluded: Embree sets tfar = -inf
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
