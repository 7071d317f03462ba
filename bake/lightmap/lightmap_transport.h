// Light transport of the light-map bake: per texel, the order-2 SH (9 × RGB, CS phase, sh_basis.h) of the
// radiance arriving over the hemisphere of its normal, the lower hemisphere zero, in the frame's units
// (scene radiance, cd/m²). Owns: the estimator, its random numbers and its sources. Does not own: texels
// (lightmap_texels.h), normalisation and files (lightmap_bake.h).
//
// Estimator, per texel and per sample s < S:
//  - one direction ω uniform over the hemisphere of the texel normal (pdf 1/2π), stratified: z = u1 = (s +
//  ξ_s)/S
//    (jittered strata of the cosine), u2 = frac(φ2(s) + r2), φ2 the base-2 radical inverse, r2 a per-texel
//    rotation (Cranley–Patterson); adds L(ω)·y(ω)·2π;
//  - one direction d uniform in the sun's disk (pdf 1/Ω) when the scene has a sun: adds L_sun·Ω·y(d) if d is
//    above the texel's horizon and unoccluded (the sky model has no disk, so it is not counted twice);
//  - with --punctual static, every punctual light's E_L·y(l) (shaders_cpp/math/punctual_light.h, the frame's
//    range-windowed inverse square) if above the horizon and unoccluded.
// L(ω) along a ray: the environment when it escapes: the scene's Preetham or CIE clear sky through
// shaders_cpp/math/sky_map.h SkyEvaluator with the frame's scale and ground, its uniform radiance, or its
// environment map (--envmap, the glTF studio default) through scenes/environment_sampling.h
// EnvironmentMapRadiance, the frame's own bilinear rule, rotation and scale. The map is sampled by the
// hemisphere directions above, not importance-sampled: unbiased, of variance Var[L·y·2π] per sample, low
// for smooth maps (studio, skies) and high for a map with a small bright source (a sun painted into an HDR
// photo: use more --samples, or --sky with its analytic sun disk instead); zero on a back face of a
// one-sided surface (what keeps light from leaking through walls); else the surface's emission (front side)
// plus, while fewer than B reflections have happened, albedo × (E_direct/π + L(ω')) with E_direct the sun
// (one disk sample) and static punctual lights at the hit, and ω' cosine-distributed about the hit's facing
// geometric normal. So B counts diffuse reflections between an emitter and the texel (0 = direct only).
// Random numbers: u = ToUnit(SplitMix64(h_texel ^ SplitMix64(s·2^16 + bounce·2^8 + dim))), h_texel =
// SplitMix64(SplitMix64(seed) ^ SplitMix64(texel key)), key = page·2^40 + y·2^20 + x: a pure function of
// (seed, texel, sample, bounce, dim), so a texel's sums do not depend on threads or shards. Sums are
// accumulated in double in sample order.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "bake/lightmap/lightmap_texels.h"
#include "bake/lightmap/lightmap_tracer.h"
#include "shaders_cpp/math/punctual_light.h"
#include "shaders_cpp/math/sky_map.h"

namespace xs::bake {

// Raw sums of one texel: Σ_s of the 27 SH contributions (coefficient i, channel c at 3i + c) and the rays.
struct LightmapTexelSum {
  std::array<double, 27> sh{};
  uint64_t rays = 0;
};

inline uint64_t LightmapTexelKey(uint32_t page, uint32_t x, uint32_t y) {
  return (uint64_t{page} << 40) | (uint64_t{y} << 20) | x;
}

class LightmapTransport {
 public:
  // Errors for an environment the frame would also reject (turbidity, zero sun direction).
  static core::Expected<LightmapTransport> Make(const scenes::Scene& scene, const LightmapLayout& layout,
                                                const LightmapSurfaces& surfaces,
                                                const LightmapTracer& tracer, const LightmapOptions& options);

  LightmapTexelSum BakeTexel(const LightmapTexel& texel) const;

  // The environment's radiance along a unit direction (no sun disk).
  glm::dvec3 Environment(const glm::dvec3& direction) const;

 private:
  LightmapTransport() = default;
  glm::dvec3 Radiance(const glm::dvec3& origin, const glm::dvec3& direction, uint64_t h, uint32_t sample,
                      uint32_t depth, uint64_t& rays) const;
  glm::dvec3 DirectIrradiance(const glm::dvec3& point, const glm::dvec3& normal, uint64_t h, uint32_t sample,
                              uint32_t depth, uint64_t& rays) const;
  glm::dvec3 SunSample(uint64_t h, uint32_t sample, uint32_t depth) const;

  const scenes::Scene* scene_ = nullptr;
  const LightmapLayout* layout_ = nullptr;
  const LightmapSurfaces* surfaces_ = nullptr;
  const LightmapTracer* tracer_ = nullptr;
  LightmapOptions options_;
  bool uniform_ = false;
  bool map_ = false;
  glm::dvec3 uniform_radiance_{0.0};
  std::shared_ptr<const shaders::SkyEvaluator> sky_;
  bool sun_ = false;
  glm::dvec3 sun_direction_{0.0, 1.0, 0.0};
  double sun_one_minus_cos_ = 0.0;
  glm::dvec3 sun_irradiance_{0.0};  // L_sun · Ω, RGB (normal illuminance)
  std::vector<shaders::PunctualLight> lights_;
};

}  // namespace xs::bake
