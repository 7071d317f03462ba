// The layered material (material.h) as a raster::PixelShader, and the per-quad surface building it shares
// with the G-buffer shader (albedo_normal_shader.h). Owns: the varying layout, the per-lane unpacking into
// MaterialSurface, the quad sampling of the material's textures, the tangent frames of normal mapping and the
// output layout. Does not own the material math (material.h), the G-buffer layout (gbuffer_view.h) or
// any rasterisation (raster/).
//
// Varyings (PixelInputs::varyings[v][c][lane]; kLayeredMaterialVaryingCount = 5, all must be written):
//   0: world position xyz
//   1: vertex normal xyz (any length, normalised per pixel): the Cook–Torrance clamp's vertex normal and,
//      before the normal map, the shading normal
//   2: uv0 (TEXCOORD_0) in xy, uv1 (TEXCOORD_1, the light-map set) in zw, untransformed: each texture
//      picks its set and applies its own KHR_texture_transform per pixel (MaterialParams::*_uv)
//   3: (prt_ratio, specular_occlusion, light_visibility, unused): §6's per-vertex PRT ratio and specular
//      occlusion, and the per-vertex sun visibility; (1, 1, 1, 0) = unshadowed
//   4: tangent xyz + handedness w (glTF TANGENT, world space). w == 0 means "no tangent": the frame is
//      derived from the 2×2 quad (QuadDerivedTangent); if that is degenerate too, the normal map is
//      skipped (the unperturbed normal is used).
//
// Normal mapping (glTF 2.0 normalTexture): n_t = DecodeNormalTexel(texel, normal_scale);
// N = normalize(vertex normal), T = normalize(t − N(N·t)), B = sign(w)·cross(N, T),
// n = normalize(T n_t.x + B n_t.y + N n_t.z). sign(w), not w: an interpolated w between mirrored halves
// keeps its side.
// Two-sided lighting (member `two_sided`): on a back face (PixelInputs::front_facing false) the vertex
// normal and the final shading normal are negated (the glTF rule for double-sided materials).
//
// G-buffer (member `gbuffer`, gbuffer_view.h), each image used on its own:
//  - gbuffer.albedo set: each lane's complete albedo is that image's rgb at pixel (floor(x_px),
//    floor(y_px)) clamped to the image (raster puts x_px at the D3D9 pixel centre px + 0.5, so this is
//    pixel px exactly); the albedo texture is not sampled;
//  - gbuffer.normal set: the shading normal is normalize(2 rgb − 1) there (the vertex normal if that is
//    zero); the normal map is not sampled.
// Uniforms live in the shader object (params, lighting, eye, alpha, gbuffer); they must not change while a
// draw that uses the shader is pending.
//
// Outputs: target 0 = (exposed linear radiance rgb, alpha × albedo texture alpha; just alpha when the
// albedo comes from the G-buffer or MaterialParams::albedo_texture_alpha is false). Every lane is computed
// from its own varyings and its own 2×2 quad (SampleQuad's derivatives, the derived tangent frame), so the
// output does not depend on which other quads share the block (raster/shader.h's reference-mode contract).
// Lanes: Shade evaluates the material for the whole block at once on SIMD lanes (material_lanes.h), live
// lanes only, with the same bits as EvaluateLayeredMaterial per lane, light-mapped blocks included (the
// page's SampleBlock); the simple-light lobe and the early 9-coefficient light-map layout take the scalar
// per-lane path.
// Dual HDR hook: ColorOutputs() returns `color_outputs` (1 by default). Set it to 2 for Halo's dual-target
// HDR scheme (docs/evidence/halo3.md §1) and target 1 receives the same value as target 0; any rescaling of
// the second target belongs to whoever sets it up.
#pragma once
#include <cstdint>
#include <optional>

#include <glm/glm.hpp>

#include "raster/shader.h"
#include "shaders_cpp/math/material.h"
#include "shaders_cpp/math/material_lanes.h"
#include "shaders_cpp/pixel/gbuffer_view.h"

namespace xs::shaders {

inline constexpr int kLayeredMaterialPositionVarying = 0;
inline constexpr int kLayeredMaterialNormalVarying = 1;
inline constexpr int kLayeredMaterialUvVarying = 2;
inline constexpr int kLayeredMaterialPrtVarying = 3;
inline constexpr int kLayeredMaterialTangentVarying = 4;
inline constexpr int kLayeredMaterialVaryingCount = 5;

// glTF's tangent-space decode: normalize((2t − 1)·(scale, scale, 1)); (0, 0, 1) if that is zero.
glm::vec3 DecodeNormalTexel(const glm::vec3& texel, float scale);

// The normal-mapped shading normal in the frame of the header comment; `vertex_normal` unnormalised,
// `tangent` xyz + w (w != 0). A degenerate T (zero, or parallel to N) returns normalize(vertex_normal).
glm::vec3 PerturbNormal(const glm::vec3& vertex_normal, const glm::vec4& tangent, const glm::vec3& n_t);

// A tangent (xyz = dP/du, w = ±1) from one lane's screen derivatives of position and uv, for meshes without
// TANGENT: solves dP/dx = T du/dx + Bv dv/dx, dP/dy = T du/dy + Bv dv/dy (Bv = dP/dv), and sets
// w = sign(cross(normal, T)·(−Bv)) (+1 on ties), −dP/dv being glTF's bitangent (image "up" = decreasing v, uv
// origin top-left; glTF-Sample-Viewer's derived frame uses b = cross(n, t), i.e. assumes w = +1). nullopt if
// the uv Jacobian is singular or not finite, or T is zero or not finite.
std::optional<glm::vec4> QuadDerivedTangent(const glm::vec3& dp_dx, const glm::vec3& dp_dy,
                                            const glm::vec2& duv_dx, const glm::vec2& duv_dy,
                                            const glm::vec3& normal);

// Samples `texture` over quad `quad` at the channel's uv (MaterialUv: set and transform per lane), with
// SampleQuad (LOD from the quad); uv[i] and texels[i] are lane 4·quad + i's.
void SampleMaterialQuad(const raster::Texture& texture, const raster::SamplerState& sampler,
                        const raster::PixelInputs& in, const MaterialUv& channel, int quad, glm::vec2 uv[4],
                        xs::formats::Float4 texels[4]);

// Which textures LayeredMaterialQuadSurfaces samples (each only if its pointer is set).
struct QuadTextureSet {
  bool albedo = true;
  bool normal = true;
  bool lighting = true;   // material, occlusion and emissive textures
  bool occlusion = true;  // with `lighting`: the occlusion texture (it scales only the indirect terms)
  bool emissive = true;   // with `lighting`: the emissive texture (it scales only self-illumination)
};

// The MaterialSurface of the four lanes of quad `quad` (lanes 4q .. 4q + 3): varyings unpacked (header
// comment), the normal map applied, the requested textures sampled into the *_texel fields, and each lane's
// albedo texture alpha in albedo_alpha (1 without it).
void LayeredMaterialQuadSurfaces(const MaterialParams& params, const raster::PixelInputs& in, int quad,
                                 const glm::vec3& eye, bool two_sided, QuadTextureSet textures,
                                 MaterialSurface surfaces[4], float albedo_alpha[4]);

// LayeredMaterialQuadSurfaces of every quad with a live lane (`live`, raster's live_mask) straight into
// `block` (material_lanes.h), lane for lane the values of LayeredMaterialQuadSurfaces followed by
// MaterialSurfaceBlock::Set, and albedo_alpha[lane]; lanes of quads without a live lane hold the untextured
// surface of their varyings. Sets block.eye and block.has_material_texel, not decode_gbuffer_normal.
void LayeredMaterialBlockSurfaces(const MaterialParams& params, const raster::PixelInputs& in, uint32_t live,
                                  const glm::vec3& eye, bool two_sided, QuadTextureSet textures,
                                  MaterialSurfaceBlock& block, float albedo_alpha[raster::kBlockLanes]);

class LightmapPageSource;  // lightmap_sampling.h

class LayeredMaterialShader final : public raster::PixelShader {
 public:
  MaterialParams params;
  MaterialLighting lighting;
  glm::vec3 eye{0.0f, 0.0f, 1.0f};
  float alpha = 1.0f;
  int color_outputs = 1;   // 1 or 2 (see the header comment)
  bool two_sided = false;  // negate normals on back faces (glTF doubleSided)
  GBufferView gbuffer;     // optional albedo and normal images (header comment)
  // Optional light-map page: each lane's MaterialSurface::lightmap = lightmap->Sample(uv1) (varying 2 zw,
  // per lane, no derivatives). Must outlive every draw that uses the shader.
  const LightmapPageSource* lightmap = nullptr;

  void Shade(const raster::PixelInputs& in, raster::PixelOutputs& out) const override;
  int ColorOutputs() const override { return color_outputs; }

  // The MaterialSurface of one lane from its varyings alone (no textures, no G-buffer: normal = vertex
  // normal, texels 1).
  MaterialSurface LaneSurface(const raster::PixelInputs& in, int lane) const;
};

}  // namespace xs::shaders
