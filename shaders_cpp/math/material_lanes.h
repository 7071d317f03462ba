// The layered material (material.h) for the 16 lanes of one raster block at once, on Highway lanes
// (shaders_cpp/lanes/) with run-time dispatch. Owns: the structure-of-arrays surface block and the lanes
// evaluation of EvaluateLayeredMaterial. Does not own the material maths or its order (material.cpp,
// cook_torrance.cpp, punctual_light.cpp, sh_irradiance.h: each is written here again with the same
// operations in the same order), texture sampling or any shader.
//
// Bit for bit: every lane's result equals EvaluateLayeredMaterial(params, lighting, surface) of that lane's
// MaterialSurface (checked on random and edge inputs on every compiled target by
// tests/shaders_cpp/math/material_lanes_test.cpp). Only correctly rounded binary32 operations in the scalar
// code's order, exact selections instead of branches, and the project's own Exp (lanes and scalar give the
// same bits); no fused multiply-add. A NaN result is a NaN in both (which NaN propagates is not specified).
// On lanes: the normalisations, the material texture rule, F0, the SH irradiance, every punctual light with
// the Cook–Torrance lobe, and the sum. Per lane in scalar code, on the lanes of `lanes` only (the others'
// results are unspecified): the area specular (AreaSpecularRadiance) and the environment map.
// Light-mapped blocks (MaterialSurfaceBlock::lightmap, the shipped layout only: every lane's texel in
// lightmap_linear / lightmap_intensity) on lanes too: the dominant direction, Halo's diffuse with the
// dominant light, the remainder SH of the area specular with the lanes' own r·l direction, and the
// dominant light's Cook–Torrance term (material.h MaterialLightmapTexel).
// Not covered (MaterialLanesSupported is false, use the scalar function): the simple-light lobe
// (PunctualSpecularModel::kSimpleLightPhong); the early 9-coefficient light-map layout
// (MaterialLightmapTexel::full) is not representable in the block.
//
// G-buffer normals: with decode_gbuffer_normal set, `normal` holds the G-buffer texel's rgb and the lanes
// apply DecodeGBufferNormal(rgb, vertex_normal) (gbuffer_view.h) first.
#pragma once
#include <cstdint>
#include <span>

#include <glm/glm.hpp>

#include "raster/shader.h"
#include "shaders_cpp/math/material.h"

namespace xs::shaders {

inline constexpr int kMaterialLanes = raster::kBlockLanes;

// One MaterialSurface per lane, as arrays [component][lane]; `albedo` is the complete albedo
// (MaterialSurface::complete_albedo, or params.albedo · albedo_texel: the caller multiplies).
struct MaterialSurfaceBlock {
  alignas(64) float position[3][kMaterialLanes];
  alignas(64) float normal[3][kMaterialLanes];
  alignas(64) float vertex_normal[3][kMaterialLanes];
  alignas(64) float albedo[3][kMaterialLanes];
  alignas(64) float material_texel[4][kMaterialLanes];
  alignas(64) float self_illum_texel[3][kMaterialLanes];
  alignas(64) float occlusion[kMaterialLanes];
  alignas(64) float prt_ratio[kMaterialLanes];
  alignas(64) float specular_occlusion[kMaterialLanes];
  alignas(64) float light_visibility[kMaterialLanes];
  // With `lightmap`: each lane's shipped light-map texel (MaterialLightmapTexel::shipped), [coefficient]
  // [channel][lane]; prt_ratio and specular_occlusion are then not read (the texel replaces them).
  alignas(64) float lightmap_linear[4][3][kMaterialLanes];
  alignas(64) float lightmap_intensity[3][kMaterialLanes];
  glm::vec3 eye{0.0f, 0.0f, 1.0f};  // the same for every lane
  bool has_material_texel = false;  // the same for every lane
  bool decode_gbuffer_normal = false;
  bool lightmap = false;  // every lane light-mapped (shipped layout) or none

  // Lane `lane` from `s` (albedo as above). Its lightmap must be empty when `lightmap` is false, and a
  // shipped texel when it is true.
  void Set(int lane, const MaterialParams& params, const MaterialSurface& s);
  // Lane `lane`'s light-map texel.
  void SetLightmap(int lane, const LightmapTexelLinearDominantf& texel);
};

// What the lanes read of MaterialLighting, with the lights as a span (so that a one-light pass needs no
// MaterialLighting of its own).
struct MaterialLightingRef {
  const ShRgb9f* sh = nullptr;  // required
  const AreaSpecularTables* area_tables = nullptr;
  const raster::Texture* environment = nullptr;
  const raster::SamplerState* environment_sampler = nullptr;  // required with environment
  std::span<const PunctualLight> lights;
  DistanceAttenuation attenuation = DistanceAttenuation::kInverseSquare;

  static MaterialLightingRef Of(const MaterialLighting& lighting) {
    return {&lighting.sh,    lighting.area_tables, lighting.environment, &lighting.environment_sampler,
            lighting.lights, lighting.attenuation};
  }
};

// Whether EvaluateLayeredMaterialBlock covers these params (header comment).
inline bool MaterialLanesSupported(const MaterialParams& params) {
  return params.punctual_specular == PunctualSpecularModel::kCookTorrance;
}

// rgb[c][lane] = EvaluateLayeredMaterial(params, lighting, lane's surface)[c] for every lane in `lanes`.
void EvaluateLayeredMaterialBlock(const MaterialParams& params, const MaterialLightingRef& lighting,
                                  const MaterialSurfaceBlock& block, uint32_t lanes,
                                  float rgb[3][kMaterialLanes]);

}  // namespace xs::shaders
