// A Scene drawn unlit: glTF meshes -> raster DrawCalls whose pixel colour is baseColorFactor x COLOR_0 x
// baseColorTexture, with the material's culling and alpha mode. Owns: the camera matrices (D3D clip space),
// the mapping of glTF images and samplers to the texture unit and the draw order (the pixel shader is
// shaders_cpp/pixel/unlit_shader.h).
// Does not own: lighting or PBR (MaterialParams), the renderer, decoding the frame for display.
//
// Mapping (glTF 2.0 -> Xenos terms):
//  - clip = ClipFromWorld(camera, aspect) * (position, 1); D3D conventions (0 <= z <= w), right-handed view;
//  - varying 0 = COLOR_0 (white when absent), varying 1 = (u, v, 0, 1) of the base colour texture's
//    texCoord set after KHR_texture_transform (applied per vertex: it is affine, so interpolating the result
//    is exact); (0, 0) when the mesh lacks that set;
//  - colour = (baseColorFactor * COLOR_0) * texel per component in binary32; OPAQUE writes alpha 1;
//  - base colour images become k_8_8_8_8 textures with a full box-filtered mip chain (texture.h, on the 8-bit
//    codes) and TextureSign::kGamma on R, G, B, kUnsigned on A: the file's sRGB codes are linearised by the
//    Xenos PWL gamma curve, as a console title would sample them (Xenos has no exact sRGB decode; the PWL
//    curve differs from sRGB by up to a few codes, docs/evidence/xenos.md §2.1);
//  - samplers: UnlitSampler below; textures are sampled by SampleQuad per 2x2 quad (LOD from the quad);
//  - single-sided materials: CullMode::kCw (culls glTF back faces), front_counter_clockwise = true;
//    double-sided: no culling;
//  - depth: test LESS against a D24S8 target (cleared to 1.0); OPAQUE and MASK write depth, BLEND does not;
//  - MASK: the alpha test passes alpha >= alphaCutoff (glTF: "rendered ... fully transparent ... if alpha
//    is less than the cutoff"); the stored alpha is the shaded one;
//  - BLEND: AlphaBlend() (src * a + dst * (1 - a) on colour and alpha), drawn after every OPAQUE and MASK
//    mesh, back to front by the view depth of each mesh's bounding-box centre (stable for ties); triangles
//    within one mesh are not sorted.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/expected.h"
#include "raster/renderer.h"
#include "raster/shader.h"
#include "raster/texture.h"
#include "scenes/scene.h"
#include "shaders_cpp/pixel/unlit_shader.h"

namespace xs::scenes {

// The view matrix of a camera: rigid, from its position, forward and up (orthonormalised; any scale of the
// camera node is ignored). The camera looks down its -Z with +Y up (glTF).
glm::mat4 ViewFromWorld(const SceneCamera& camera);

// D3D-style right-handed projection (view -Z in front; clip z = 0 at the near plane, z = w at the far
// plane, x and y in [-w, w]).
//   perspective: the camera's yfov, scale 1 / tan(yfov / 2) in double through the project's TanD
//     (shaders_cpp/math/transcendentals_f64.h, not libm) rounded to binary32; the aspect is `viewport_aspect`
//     (width / height), not the camera's aspect_ratio, so the image is never stretched; zfar = 0 is the
//     infinite far plane (z -> w at infinity).
//   orthographic: half height ymag, half width ymag * viewport_aspect (xmag is ignored for the same reason);
//     zfar must exceed znear.
// Errors: a non-positive or non-finite aspect, znear <= 0, zfar in (0, znear], an orthographic zfar of 0,
// a yfov outside (0, pi) or ymag <= 0.
core::Expected<glm::mat4> ClipFromView(const SceneCamera& camera, float viewport_aspect);
core::Expected<glm::mat4> ClipFromWorld(const SceneCamera& camera, float viewport_aspect);

// glTF sampler -> texture-unit sampler. magFilter NEAREST -> point, LINEAR or unset -> linear. minFilter
// NEAREST / LINEAR -> point / linear with MipFilter::kBaseMap (level 0 only); X_MIPMAP_Y -> min filter X,
// mip filter Y; unset -> linear, mip linear (trilinear). wrapS / wrapT -> address_u / address_v (REPEAT,
// MIRRORED_REPEAT, CLAMP_TO_EDGE map one to one). `sampler` null = the glTF default sampler.
raster::SamplerState UnlitSampler(const SceneSampler* sampler);

// The base colour image as a texture (see the header comment). The image must be non-empty.
raster::Texture UnlitBaseColorTexture(const SceneImage& image);

// Every draw of one frame, with the objects they point at. The renderer executes at EndPass, so keep this
// alive (and the Scene it was built from: the vertex stages read its meshes) until EndPass returns.
// Moving it keeps every pointer valid.
struct UnlitDraws {
  std::vector<std::unique_ptr<raster::Texture>> textures;      // one per image a drawn material uses
  std::vector<std::unique_ptr<shaders::UnlitShader>> shaders;  // one per material a drawn mesh uses
  std::vector<raster::DrawCall> draws;                         // in submission order
  std::vector<int> draw_meshes;                                // Scene::meshes index of each draw
  uint64_t triangles = 0;                                      // submitted (before clipping and culling)
};

// Builds the draws. Meshes without triangles are skipped. Errors: ClipFromWorld's, and a mesh whose
// material index is out of range.
core::Expected<UnlitDraws> BuildUnlitDraws(const Scene& scene, const SceneCamera& camera,
                                           float viewport_aspect);

// The target set the unlit draws expect: one colour target and a D24S8 depth target.
raster::TargetSetup UnlitTargets(uint32_t width_px, uint32_t height_px, formats::ColorFormat format,
                                 formats::MsaaSamples msaa);

// Depth/stencil clear value: depth 1.0, stencil 0.
inline constexpr uint32_t kUnlitDepthClearBits = 0xFFFFFF00u;

// One whole frame: BeginPass, clear colour to EncodePixel(format, clear_rgba) and depth to
// kUnlitDepthClearBits, every draw, EndPass. Errors: BeginPass's and Draw's (e.g. a BLEND material on an
// fp16/fp32 target under FloatBlendPolicy::kRefuse), prefixed by the mesh name for draws.
core::Expected<raster::PassOutput> RenderUnlit(raster::Renderer& renderer, const raster::TargetSetup& targets,
                                               const Scene& scene, const UnlitDraws& draws,
                                               const formats::Float4& clear_rgba);

}  // namespace xs::scenes
