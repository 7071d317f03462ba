// The additive light pass's shader: one punctual light's term of the layered material (material.h) on the
// G-buffer, without the terms that pass does not have. Owns: LightOnlyRadiance (the punctual term as a pure
// function) and LightOnlyShader (its raster::PixelShader). Does not own the material maths (material.h,
// cook_torrance.h, punctual_light.h), the G-buffer layout (gbuffer_view.h), the varying layout
// (layered_material_shader.h) or the pass (frame/dynamic_lights_pass.cpp).
//
// LightOnlyRadiance(params, light, law, s) is, bit for bit, EvaluateLayeredMaterial(params, lighting, s) for
// lighting = {SH all zero, no area tables, no environment, lights = {light}, attenuation = law}, i.e. what
// the dynamic-light pass evaluated before it had this shader (checked on random and edge inputs by
// tests/shaders_cpp/pixel/light_only_shader_test.cpp). The zero terms are not evaluated but kept in the sum
// in the same order and with the same operands, so the signs of zeros and every rounding are those of the
// full sum:
//   diffuse  = (kd · albedo) · (0 · (prt_ratio · occlusion) + direct · light_visibility)
//   specular = ks · (analytic · (light_visibility · analytical_contribution)
//                    + 0 · (occlusion · area_contribution)) · specular_occlusion   (only when ks != 0)
//   result   = exposure · (((diffuse + specular) + 0) + self_illum_color · self_illum_texel · intensity)
// where the full material has max(E(n), 0)/π with E(n) = Σ a·y(n)·0 = +0 for a finite n; for a non-finite
// normal the full material is evaluated instead (it never is in the frame: G-buffer normals are decoded
// unorm values). A NaN result is a NaN in both, but not necessarily the same NaN: which operand's NaN an
// operation propagates (sign, payload) is left open by IEEE 754 and by the compiler's operand order.
//
// LightOnlyShader reads the complete albedo and the shading normal from the G-buffer (both required), the
// material texture (if the params have one, per 2×2 quad as LayeredMaterialQuadSurfaces samples it: it
// carries ks, the albedo blend and the roughness), and the position, vertex normal and PRT varyings; it does
// not sample the albedo, normal, occlusion or emissive textures (their terms are absent or replaced by the
// G-buffer). Quads without a live lane are skipped and only live lanes are evaluated (the other lanes'
// outputs are 0 and never written); every live lane equals LayeredMaterialShader's on the same inputs.
// With the Cook–Torrance lobe Shade runs on SIMD lanes (material_lanes.h: the full material with zero SH,
// which is LightOnlyRadiance bit for bit, as above) and reads the G-buffer once per block.
// Out of reach: when self-illumination is off (the light pass's case) and the light's range window is 0 at
// every live lane (LightMissesLanes), Shade writes rgb +0 (and alpha) without shading. There every term of
// the sum has the factor irradiance = radiant · 0 (±0, or NaN with a non-finite operand), so the full result
// is ±0 or NaN per channel; the HDR split that wraps the shader in the frame (hdr_split_shader.h: v > 0 ? v :
// 0) makes +0 of all three, so the frame's bytes are those of shading the lanes (light_only_shader_test).
// The lanes of a block the light reaches are shaded as above, bit for bit.
#pragma once

#include <glm/glm.hpp>

#include "raster/shader.h"
#include "shaders_cpp/math/material.h"
#include "shaders_cpp/math/punctual_light.h"
#include "shaders_cpp/pixel/gbuffer_view.h"

namespace xs::shaders {

// True if `law` has the range window and it is exactly 0 at the position pos[c][lane] of every lane of
// `lanes` (non-empty): distance ≥ range there, with distance computed as the lanes compute it
// (material_lanes.cpp PunctualSample) and a margin of 1e-5 · range; a point or spot light with a range only.
bool LightMissesLanes(const PunctualLight& light, DistanceAttenuation law, const float (*pos)[16],
                      uint32_t lanes);

// Exposed radiance of one punctual light's term (header comment).
glm::vec3 LightOnlyRadiance(const MaterialParams& params, const PunctualLight& light, DistanceAttenuation law,
                            const MaterialSurface& surface);

class LightOnlyShader final : public raster::PixelShader {
 public:
  MaterialParams params;
  PunctualLight light;
  DistanceAttenuation attenuation = DistanceAttenuation::kInverseSquareRangeWindow;
  glm::vec3 eye{0.0f, 0.0f, 1.0f};
  float alpha = 1.0f;      // output alpha (the G-buffer albedo carries no texture alpha)
  bool two_sided = false;  // negate the vertex normal on back faces (glTF doubleSided)
  GBufferView gbuffer;     // albedo and normal, both required

  void Shade(const raster::PixelInputs& in, raster::PixelOutputs& out) const override;
};

}  // namespace xs::shaders
