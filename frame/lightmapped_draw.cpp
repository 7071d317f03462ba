#include "frame/lightmapped_draw.h"

#include "shaders_cpp/pixel/layered_material_shader.h"

namespace xs::frame {

Expected<bool> DrawLightmappedBatch(raster::Renderer& renderer, const LitContext& context, size_t m,
                                    const LightmapDrawBatch& batch, const raster::PixelShader* shader,
                                    const raster::PipelineState& state) {
  const MeshInstance& mesh = context.scene().meshes[m];
  const MeshPrepared& prepared = context.prepared.meshes[m];
  const glm::mat4 clip = context.clip;
  raster::DrawCall draw;
  draw.topology = raster::Topology::kTriangleList;
  draw.vertex_count = static_cast<uint32_t>(batch.corners.size());
  draw.vertex_stage = [&mesh, &prepared, &batch, clip](uint32_t k, raster::VertexOutput& out) {
    const uint32_t i = mesh.indices[batch.corners[k]];
    const glm::vec3 p = mesh.positions[i];
    const glm::vec4 c = clip * glm::vec4(p, 1.0f);
    out.position = {c.x, c.y, c.z, c.w};
    const glm::vec3 n = mesh.normals.empty() ? glm::vec3(0.0f, 1.0f, 0.0f) : mesh.normals[i];
    const glm::vec2 uv0 = mesh.texcoords0.empty() ? glm::vec2(0.0f) : mesh.texcoords0[i];
    const glm::vec4 t = mesh.tangents.empty() ? glm::vec4(0.0f) : mesh.tangents[i];
    out.varyings[shaders::kLayeredMaterialPositionVarying] = {p.x, p.y, p.z, 1.0f};
    out.varyings[shaders::kLayeredMaterialNormalVarying] = {n.x, n.y, n.z, 0.0f};
    out.varyings[shaders::kLayeredMaterialUvVarying] = {uv0.x, uv0.y, batch.uv[2 * k], batch.uv[2 * k + 1]};
    out.varyings[shaders::kLayeredMaterialPrtVarying] = {1.0f, 1.0f, prepared.sun_visibility[i], 0.0f};
    out.varyings[shaders::kLayeredMaterialTangentVarying] = {t.x, t.y, t.z, t.w};
  };
  draw.varying_count = shaders::kLayeredMaterialVaryingCount;
  draw.pixel_shader = shader;
  draw.state = state;
  if (Expected<bool> ok = renderer.Draw(draw); !ok)
    return MakeError("mesh '" + mesh.name + "': " + ok.error().message);
  return true;
}

}  // namespace xs::frame
