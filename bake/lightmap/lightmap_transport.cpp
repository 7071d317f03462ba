#include "bake/lightmap/lightmap_transport.h"

#include <cmath>
#include <limits>
#include <numbers>

#include "bake/bake_random.h"
#include "bake/embree_occlusion.h"
#include "scenes/environment_sampling.h"
#include "scenes/light_mapping.h"
#include "shaders_cpp/math/sh_basis.h"
#include "shaders_cpp/math/sun_disk.h"
#include "shaders_cpp/math/transcendentals_f64.h"

namespace xs::bake {
namespace {

constexpr double kPi = std::numbers::pi;

double Uniform(uint64_t h, uint32_t sample, uint32_t depth, uint32_t dim) {
  return ToUnit(SplitMix64(h ^ SplitMix64((uint64_t{sample} << 16) | (uint64_t{depth} << 8) | dim)));
}

double RadicalInverse2(uint32_t i) {
  uint32_t bits = i;
  bits = (bits << 16) | (bits >> 16);
  bits = ((bits & 0x55555555u) << 1) | ((bits & 0xAAAAAAAAu) >> 1);
  bits = ((bits & 0x33333333u) << 2) | ((bits & 0xCCCCCCCCu) >> 2);
  bits = ((bits & 0x0F0F0F0Fu) << 4) | ((bits & 0xF0F0F0F0u) >> 4);
  bits = ((bits & 0x00FF00FFu) << 8) | ((bits & 0xFF00FF00u) >> 8);
  return static_cast<double>(bits) * 0x1.0p-32;
}

glm::dvec3 InFrame(const glm::dvec3& n, double x, double y, double z) {
  const OrthonormalFrame f = FrameAbout(n);
  return x * f.t1 + y * f.t2 + z * n;
}

void AddSh(std::array<double, 27>& sum, const glm::dvec3& radiance, const glm::dvec3& d, double weight) {
  const shaders::ShCoefficients9 y = shaders::ShBasis9(d);
  for (size_t i = 0; i < 9; ++i) {
    for (int c = 0; c < 3; ++c) sum[3 * i + static_cast<size_t>(c)] += radiance[c] * (y[i] * weight);
  }
}

}  // namespace

core::Expected<LightmapTransport> LightmapTransport::Make(const scenes::Scene& scene,
                                                          const LightmapLayout& layout,
                                                          const LightmapSurfaces& surfaces,
                                                          const LightmapTracer& tracer,
                                                          const LightmapOptions& options) {
  LightmapTransport t;
  t.scene_ = &scene;
  t.layout_ = &layout;
  t.surfaces_ = &surfaces;
  t.tracer_ = &tracer;
  t.options_ = options;
  const scenes::SceneEnvironment& env = scene.environment;
  const double sun_length = glm::length(env.sun_direction);
  if (!(sun_length > 0.0) || !std::isfinite(sun_length))
    return core::MakeError("scene '" + scene.source + "': the sun direction is zero or not finite");
  t.sun_direction_ = env.sun_direction / sun_length;
  if (env.kind == scenes::EnvironmentKind::kUniform) {
    t.uniform_ = true;
    t.uniform_radiance_ = glm::dvec3(env.uniform_radiance) * double{env.radiance_scale};
  } else if (env.kind == scenes::EnvironmentKind::kMap) {
    if (!env.map) return core::MakeError("scene '" + scene.source + "': environment map missing");
    t.map_ = true;  // no sun: an environment map brings its own (frame/prepare.cpp does the same)
  } else {
    if (env.turbidity < 1.0 || env.turbidity > 30.0)
      return core::MakeError("scene '" + scene.source + "': turbidity outside [1, 30]");
    shaders::SkyMapParams sky;  // as frame/ sets it up
    if (env.kind == scenes::EnvironmentKind::kCieClear) sky.model = shaders::SkyModel::kCieClear;
    sky.sun_direction = t.sun_direction_;
    sky.turbidity = env.turbidity;
    sky.scene_radiance_per_kcd_m2 = shaders::kSceneRadiancePerKcdM2 * env.radiance_scale;
    sky.ground_rgb_kcd_m2 = glm::dvec3(env.ground_radiance) / shaders::kSceneRadiancePerKcdM2;
    t.sky_ = std::make_shared<const shaders::SkyEvaluator>(sky);
    if ((env.sun_light || env.sun_disk) && t.sun_direction_.y > 0.0) {
      const shaders::SunDisk disk;
      t.sun_ = true;
      const double half = shaders::SinD(0.5 * disk.angular_radius_rad);
      t.sun_one_minus_cos_ = 2.0 * half * half;
      t.sun_irradiance_ = disk.luminance_kcd_m2 * sky.scene_radiance_per_kcd_m2 * disk.rgb_tint *
                          shaders::SunDiskSolidAngleSr(disk.angular_radius_rad);
    }
  }
  if (options.punctual == LightmapPunctual::kStatic) {
    for (const scenes::SceneLight& light : scene.lights) {
      t.lights_.push_back(scenes::ToPunctualLight(light));
    }
  }
  return t;
}

glm::dvec3 LightmapTransport::Environment(const glm::dvec3& direction) const {
  if (uniform_) return uniform_radiance_;
  if (map_) return scenes::EnvironmentMapRadiance(scene_->environment, direction);
  return sky_->RadianceRgb(direction);
}

glm::dvec3 LightmapTransport::SunSample(uint64_t h, uint32_t sample, uint32_t depth) const {
  const double u1 = Uniform(h, sample, depth, 2), u2 = Uniform(h, sample, depth, 3);
  const double one_minus_cos = u1 * sun_one_minus_cos_;
  const double cos_t = 1.0 - one_minus_cos;
  const double sin_t = std::sqrt(std::max(0.0, one_minus_cos * (2.0 - one_minus_cos)));
  const double phi = 2.0 * kPi * u2;
  return InFrame(sun_direction_, sin_t * shaders::CosD(phi), sin_t * shaders::SinD(phi), cos_t);
}

glm::dvec3 LightmapTransport::DirectIrradiance(const glm::dvec3& point, const glm::dvec3& normal, uint64_t h,
                                               uint32_t sample, uint32_t depth, uint64_t& rays) const {
  glm::dvec3 e(0.0);
  const glm::dvec3 origin = point + normal * tracer_->Epsilon();
  if (sun_) {
    const glm::dvec3 d = SunSample(h, sample, depth);
    const double c = glm::dot(d, normal);
    if (c > 0.0) {
      ++rays;
      if (!tracer_->Occluded(origin, d, std::numeric_limits<double>::infinity())) e += sun_irradiance_ * c;
    }
  }
  for (const shaders::PunctualLight& light : lights_) {
    const shaders::LightSample ls = shaders::EvaluatePunctualLight(
        light, glm::vec3(point), shaders::DistanceAttenuation::kInverseSquareRangeWindow);
    const glm::dvec3 l(ls.to_light);
    const double c = glm::dot(l, normal);
    if (c <= 0.0 || ls.irradiance == glm::vec3(0.0f)) continue;
    ++rays;
    const double tfar = std::isfinite(ls.distance_m) ? double{ls.distance_m} - 2.0 * tracer_->Epsilon()
                                                     : std::numeric_limits<double>::infinity();
    if (!tracer_->Occluded(origin, l, tfar)) e += glm::dvec3(ls.irradiance) * c;
  }
  return e;
}

glm::dvec3 LightmapTransport::Radiance(const glm::dvec3& origin, const glm::dvec3& direction, uint64_t h,
                                       uint32_t sample, uint32_t depth, uint64_t& rays) const {
  ++rays;
  const LightmapHit hit = tracer_->Intersect(origin, direction, std::numeric_limits<double>::infinity());
  if (!hit.hit) return Environment(direction);
  if (!hit.front && !surfaces_->mesh_double_sided[hit.mesh]) return glm::dvec3(0.0);
  glm::dvec3 albedo, emission;
  LightmapSurfaceAt(*layout_, *surfaces_, hit.mesh, hit.triangle, hit.b1, hit.b2, albedo, emission);
  if (depth >= options_.bounces) return emission;
  const scenes::MeshInstance& mesh = scene_->meshes[hit.mesh];
  const uint32_t* idx = &mesh.indices[3 * hit.triangle];
  const glm::dvec3 a(mesh.positions[idx[0]]), b(mesh.positions[idx[1]]), c(mesh.positions[idx[2]]);
  glm::dvec3 n = glm::normalize(glm::cross(b - a, c - a));
  if (!hit.front) n = -n;
  const glm::dvec3 point = (1.0 - hit.b1 - hit.b2) * a + hit.b1 * b + hit.b2 * c;
  const uint32_t next = depth + 1;
  const glm::dvec3 direct = DirectIrradiance(point, n, h, sample, next, rays);
  const double u1 = Uniform(h, sample, next, 0), u2 = Uniform(h, sample, next, 1);
  const double r = std::sqrt(u1), phi = 2.0 * kPi * u2;
  const glm::dvec3 w =
      InFrame(n, r * shaders::CosD(phi), r * shaders::SinD(phi), std::sqrt(std::max(0.0, 1.0 - u1)));
  const glm::dvec3 incoming = Radiance(point + n * tracer_->Epsilon(), w, h, sample, next, rays);
  return emission + albedo * (direct / kPi + incoming);
}

LightmapTexelSum LightmapTransport::BakeTexel(const LightmapTexel& texel) const {
  LightmapTexelSum sum;
  const uint64_t h =
      SplitMix64(SplitMix64(options_.seed) ^ SplitMix64(LightmapTexelKey(texel.page, texel.x, texel.y)));
  const uint32_t samples = options_.samples;
  const double r2 = Uniform(h, 0xFFFFFFFFu, 0, 5);
  const glm::dvec3 origin = texel.position + texel.geometric_normal * tracer_->Epsilon();
  for (uint32_t s = 0; s < samples; ++s) {
    const double u1 = (s + Uniform(h, s, 0, 6)) / samples;
    double u2 = RadicalInverse2(s) + r2;
    u2 -= std::floor(u2);
    const double z = u1, rr = std::sqrt(std::max(0.0, 1.0 - z * z)), phi = 2.0 * kPi * u2;
    const glm::dvec3 d = InFrame(texel.normal, rr * shaders::CosD(phi), rr * shaders::SinD(phi), z);
    AddSh(sum.sh, Radiance(origin, d, h, s, 0, sum.rays), d, 2.0 * kPi);
    if (sun_) {
      const glm::dvec3 l = SunSample(h, s, 0);
      if (glm::dot(l, texel.normal) > 0.0) {
        ++sum.rays;
        if (!tracer_->Occluded(origin, l, std::numeric_limits<double>::infinity()))
          AddSh(sum.sh, sun_irradiance_, l, 1.0);
      }
    }
    for (const shaders::PunctualLight& light : lights_) {
      const shaders::LightSample ls = shaders::EvaluatePunctualLight(
          light, glm::vec3(texel.position), shaders::DistanceAttenuation::kInverseSquareRangeWindow);
      const glm::dvec3 l(ls.to_light);
      if (glm::dot(l, texel.normal) <= 0.0 || ls.irradiance == glm::vec3(0.0f)) continue;
      ++sum.rays;
      const double tfar = std::isfinite(ls.distance_m) ? double{ls.distance_m} - 2.0 * tracer_->Epsilon()
                                                       : std::numeric_limits<double>::infinity();
      if (!tracer_->Occluded(origin, l, tfar)) AddSh(sum.sh, glm::dvec3(ls.irradiance), l, 1.0);
    }
  }
  return sum;
}

}  // namespace xs::bake
