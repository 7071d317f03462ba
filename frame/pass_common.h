// Internal to frame/: what the pass files share. Owns: the per-frame pass context, the pipeline-state
// helpers (material state, depth state), the mesh vertex stage and the one mesh-draw helper, the lit
// material shader every lighting pass builds, the shader store a pass's draws refer to, and --stats lines.
// Does not own any pass (the *_pass.cpp files, declared in passes.h) or their order (frame.cpp).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/image_io.h"
#include "core/status.h"
#include "frame/frame.h"
#include "frame/prepared_scene.h"
#include "raster/renderer.h"
#include "raster/shader.h"
#include "raster/state.h"
#include "scenes/scene.h"
#include "shaders_cpp/math/material.h"
#include "shaders_cpp/pixel/gbuffer_view.h"
#include "shaders_cpp/pixel/lightmap_sampling.h"
#include "xenos_formats/color_format.h"
#include "xenos_formats/depth_stencil.h"
#include "xenos_formats/hdr_scheme.h"

namespace xs::frame {

// What every pass of one lit frame (the frame itself, or the meter's 1/8-size one) reads.
struct LitContext {
  const PreparedScene& prepared;
  const FrameOptions& options;  // scheme, size, MSAA, threads, float blending, unknowns, culling
  float exposure = 1.0f;        // 2^stops, multiplied in by every lit shader
  glm::mat4 clip{1.0f};         // clip from world
  glm::vec3 eye{0.0f};
  std::vector<formats::ColorFormat> formats;  // the scheme's colour targets (SchemeTargetFormats)
  bool skip_blended = false;                  // FloatBlend::kSkipBlendedDraws on a target that cannot blend
  const scenes::Scene& scene() const { return prepared.scene; }
  bool fp32() const { return options.scheme.kind == formats::HdrSchemeKind::kFp32; }
};

// The scheme's colour targets: fp32 is two k_32_32_FLOAT (RG, BA); the others as hdr_scheme.h lists them.
std::vector<formats::ColorFormat> SchemeTargetFormats(const formats::HdrScheme& scheme);

// Everything a pass's draws refer to; it must outlive EndPass.
struct DrawStore {
  std::vector<std::unique_ptr<raster::PixelShader>> shaders;
  template <typename T>
  T* Add(std::unique_ptr<T> shader) {
    T* raw = shader.get();
    shaders.push_back(std::move(shader));
    return raw;
  }
};

// D24S8 cleared to depth 1.0 (far), stencil 0.
inline constexpr uint32_t kDepthClearBits = formats::PackDepthStencil(0xFFFFFFu, 0u);

// Culling and winding of a glTF material (counter-clockwise front faces; double-sided: no culling).
raster::PipelineState MaterialState(const scenes::SceneMaterial& material);
// Depth test on with `func`; depth writes as `write`; stencil off.
raster::DepthStencilState DepthState(raster::CompareFunc func, bool write);

bool IsBlended(const scenes::Scene& scene, const scenes::MeshInstance& mesh);
// Meshes that have triangles and are (not) blended, in scene order.
std::vector<size_t> OpaqueMeshes(const scenes::Scene& scene);

// The sun-visibility varying: per vertex (static lighting, transparents) or 1 (dynamic lights, which carry
// no shadows).
enum class VisibilityVarying { kSun, kOne };

// Vertex i of `mesh` as every pass draws it: its clip position and the layered material's varyings
// (layered_material_shader.h) with the given light-map uv (varying 2 zw) and PRT terms (varying 3 xyz). The
// one vertex rule of DrawMesh and of the light-mapped draws (lightmapped_draw.h), so that a pass drawing over
// the restored depth (EQUAL) finds the albedo+normal pass's positions bit for bit.
void WriteMeshVertex(const scenes::MeshInstance& mesh, const glm::mat4& clip, uint32_t i,
                     const glm::vec2& uv1, const glm::vec3& prt_terms, raster::VertexOutput& out);

// Draws scene mesh `m` (LayeredMaterial varyings) with `shader` and `state`; errors name the mesh.
core::Status DrawMesh(raster::Renderer& renderer, const LitContext& context, size_t m,
                      VisibilityVarying visibility, const raster::PixelShader* shader,
                      const raster::PipelineState& state);

// The albedo and normal images the lighting passes read (from the albedo+normal pass).
struct GBufferImages {
  core::ImageRgba32f albedo, normal;
  shaders::GBufferBlocks blocks;  // both images per 4×4 block (what the lighting shaders read)
};

// The static lights of the scene: the SH probe, the area-specular tables, the environment and the sun.
shaders::MaterialLighting StaticLighting(const PreparedScene& prepared);

// The layered material of mesh `m` under `lighting`, times the exposure, through the scheme's split.
// `gbuffer` null: the material's own textures (transparents); `self_illum` false: no self-illumination
// (it is added once, by static lighting); `lightmap` set: the shader samples that light-map page at uv1.
const raster::PixelShader* AddLitShader(DrawStore& store, const LitContext& context, size_t m,
                                        const shaders::MaterialLighting& lighting,
                                        const GBufferImages* gbuffer, bool self_illum,
                                        const shaders::LightmapPageSource* lightmap = nullptr);

// One line of --stats. `targets`, when given, supplies the target set's EDRAM tiles and predicated-tiling
// bands, and (with `count_triangles`) its triangle count.
PassStats MakePass(const std::string& name, double seconds, uint64_t draws,
                   const raster::PassOutput* targets = nullptr, bool count_triangles = true);

}  // namespace xs::frame
