#include "frame/pass_common.h"

#include "shaders_cpp/pixel/hdr_split_shader.h"
#include "shaders_cpp/pixel/layered_material_shader.h"

namespace xs::frame {

std::vector<formats::ColorFormat> SchemeTargetFormats(const formats::HdrScheme& scheme) {
  if (scheme.kind == formats::HdrSchemeKind::kFp32)
    return {formats::ColorFormat::k_32_32_FLOAT, formats::ColorFormat::k_32_32_FLOAT};
  std::vector<formats::ColorFormat> formats;
  for (int t = 0; t < scheme.TargetCount(); ++t) formats.push_back(*scheme.Target(t).format);
  return formats;
}

raster::PipelineState MaterialState(const scenes::SceneMaterial& material) {
  raster::PipelineState state;
  state.front_counter_clockwise = true;  // glTF
  state.cull = material.double_sided ? raster::CullMode::kNone : raster::CullMode::kCw;
  return state;
}

raster::DepthStencilState DepthState(raster::CompareFunc func, bool write) {
  raster::DepthStencilState depth;
  depth.depth_test = true;
  depth.depth_write = write;
  depth.depth_func = func;
  return depth;
}

bool IsBlended(const scenes::Scene& scene, const scenes::MeshInstance& mesh) {
  return scene.materials[static_cast<size_t>(mesh.material)].alpha_mode == scenes::AlphaMode::kBlend;
}

std::vector<size_t> OpaqueMeshes(const scenes::Scene& scene) {
  std::vector<size_t> meshes;
  for (size_t m = 0; m < scene.meshes.size(); ++m)
    if (!IsBlended(scene, scene.meshes[m]) && !scene.meshes[m].indices.empty()) meshes.push_back(m);
  return meshes;
}

void WriteMeshVertex(const scenes::MeshInstance& mesh, const glm::mat4& clip, uint32_t i,
                     const glm::vec2& uv1, const glm::vec3& prt_terms, raster::VertexOutput& out) {
  const glm::vec3 p = mesh.positions[i];
  const glm::vec4 c = clip * glm::vec4(p, 1.0f);
  out.position = {c.x, c.y, c.z, c.w};
  const glm::vec3 n = mesh.normals.empty() ? glm::vec3(0.0f, 1.0f, 0.0f) : mesh.normals[i];
  const glm::vec2 uv0 = mesh.texcoords0.empty() ? glm::vec2(0.0f) : mesh.texcoords0[i];
  const glm::vec4 t = mesh.tangents.empty() ? glm::vec4(0.0f) : mesh.tangents[i];
  out.varyings[shaders::kLayeredMaterialPositionVarying] = {p.x, p.y, p.z, 1.0f};
  out.varyings[shaders::kLayeredMaterialNormalVarying] = {n.x, n.y, n.z, 0.0f};
  out.varyings[shaders::kLayeredMaterialUvVarying] = {uv0.x, uv0.y, uv1.x, uv1.y};
  out.varyings[shaders::kLayeredMaterialPrtVarying] = {prt_terms.x, prt_terms.y, prt_terms.z, 0.0f};
  out.varyings[shaders::kLayeredMaterialTangentVarying] = {t.x, t.y, t.z, t.w};
}

namespace {

raster::VertexStage MeshVertexStage(const scenes::MeshInstance& mesh, const MeshPrepared& prepared,
                                    const glm::mat4& clip, VisibilityVarying visibility) {
  return [&mesh, &prepared, clip, visibility](uint32_t i, raster::VertexOutput& out) {
    const glm::vec2 uv1 = mesh.texcoords1.empty() ? glm::vec2(0.0f) : mesh.texcoords1[i];
    WriteMeshVertex(mesh, clip, i, uv1,
                    {prepared.prt_ratio[i], prepared.specular_occlusion[i],
                     visibility == VisibilityVarying::kSun ? prepared.sun_visibility[i] : 1.0f},
                    out);
  };
}

}  // namespace

core::Status DrawMesh(raster::Renderer& renderer, const LitContext& context, size_t m,
                      VisibilityVarying visibility, const raster::PixelShader* shader,
                      const raster::PipelineState& state) {
  const scenes::MeshInstance& mesh = context.scene().meshes[m];
  raster::DrawCall draw;
  draw.topology = raster::Topology::kTriangleList;
  draw.vertex_count = static_cast<uint32_t>(mesh.positions.size());
  draw.indices32 = mesh.indices;
  draw.vertex_stage = MeshVertexStage(mesh, context.prepared.meshes[m], context.clip, visibility);
  draw.varying_count = shaders::kLayeredMaterialVaryingCount;
  draw.pixel_shader = shader;
  draw.state = state;
  if (core::Status ok = renderer.Draw(draw); !ok)
    return core::MakeError("mesh '" + mesh.name + "': " + ok.error().message);
  return core::OkStatus();
}

shaders::MaterialLighting StaticLighting(const PreparedScene& prepared) {
  shaders::MaterialLighting lighting;
  lighting.sh = prepared.sh;
  lighting.area_tables = &prepared.tables;
  lighting.environment = &prepared.environment;
  lighting.lights = prepared.static_lights;
  return lighting;
}

const raster::PixelShader* AddLitShader(DrawStore& store, const LitContext& context, size_t m,
                                        const shaders::MaterialLighting& lighting,
                                        const GBufferImages* gbuffer, bool self_illum,
                                        const shaders::LightmapPageSource* lightmap) {
  const PreparedScene& prepared = context.prepared;
  auto shader = std::make_unique<shaders::LayeredMaterialShader>();
  shader->params = prepared.meshes[m].material.params;
  shader->params.exposure = context.exposure;
  shader->params.area_specular.dominant_light = prepared.dominant_light;
  if (!self_illum) shader->params.self_illum_intensity = 0.0f;
  shader->lighting = lighting;
  shader->eye = context.eye;
  shader->alpha = prepared.meshes[m].material.alpha;
  shader->two_sided = prepared.meshes[m].material.double_sided;
  if (gbuffer != nullptr) shader->gbuffer = {&gbuffer->albedo, &gbuffer->normal, &gbuffer->blocks};
  shader->lightmap = lightmap;
  const raster::PixelShader* inner = store.Add(std::move(shader));
  return store.Add(std::make_unique<shaders::HdrSplitShader>(inner, context.options.scheme));
}

PassStats MakePass(const std::string& name, double seconds, uint64_t draws, const raster::PassOutput* targets,
                   bool count_triangles) {
  PassStats p;
  p.name = name;
  p.seconds = seconds;
  p.draws = draws;
  if (targets != nullptr) {
    if (count_triangles) p.triangles = targets->stats.triangles_in;
    p.edram_tiles = targets->stats.edram_tiles;
    p.predicated_passes = targets->stats.bands;
  }
  return p;
}

}  // namespace xs::frame
