#include "frame/lightmapped_draw.h"

#include "shaders_cpp/pixel/layered_material_shader.h"

namespace xs::frame {

core::Status DrawLightmappedBatch(raster::Renderer& renderer, const LitContext& context, size_t m,
                                  const LightmapDrawBatch& batch, const raster::PixelShader* shader,
                                  const raster::PipelineState& state) {
  const scenes::MeshInstance& mesh = context.scene().meshes[m];
  const MeshPrepared& prepared = context.prepared.meshes[m];
  const glm::mat4 clip = context.clip;
  raster::DrawCall draw;
  draw.topology = raster::Topology::kTriangleList;
  draw.vertex_count = static_cast<uint32_t>(batch.corners.size());
  draw.vertex_stage = [&mesh, &prepared, &batch, clip](uint32_t k, raster::VertexOutput& out) {
    const uint32_t i = mesh.indices[batch.corners[k]];
    WriteMeshVertex(mesh, clip, i, {batch.uv[2 * k], batch.uv[2 * k + 1]},
                    {1.0f, 1.0f, prepared.sun_visibility[i]}, out);
  };
  draw.varying_count = shaders::kLayeredMaterialVaryingCount;
  draw.pixel_shader = shader;
  draw.state = state;
  if (core::Status ok = renderer.Draw(draw); !ok)
    return core::MakeError("mesh '" + mesh.name + "': " + ok.error().message);
  return core::OkStatus();
}

}  // namespace xs::frame
