// "static lighting": the opaque meshes again over the restored depth (EQUAL, no write), lit by the sky's SH
// probe x PRT ratio, area specular, the prefiltered environment, the sun (with per-vertex visibility) and
// self-illumination, reading albedo and normal from the albedo+normal pass. With a light map, light-mapped
// meshes take their SH and dominant light from it instead of the probe, PRT and the sun (lightmap_frame.h),
// one draw per page.
#include "frame/lightmapped_draw.h"
#include "frame/passes.h"

namespace xs::frame {

core::Expected<uint64_t> DrawStaticLighting(raster::Renderer& renderer, DrawStore& store,
                                            const LitContext& context, const GBufferImages& gbuffer) {
  const scenes::Scene& scene = context.scene();
  const shaders::MaterialLighting lighting = StaticLighting(context.prepared);
  uint64_t draws = 0;
  const FrameLightmap* lightmap = context.prepared.lightmap.get();
  shaders::MaterialLighting lightmapped = lighting;
  lightmapped.lights.clear();  // the bake traced the sun (lightmap_frame.h)
  for (size_t m : OpaqueMeshes(scene)) {
    raster::PipelineState state =
        MaterialState(scene.materials[static_cast<size_t>(scene.meshes[m].material)]);
    state.depth_stencil = DepthState(raster::CompareFunc::kEqual, false);
    if (lightmap != nullptr && lightmap->lightmapped[m]) {  // one draw per light-map page
      for (const LightmapDrawBatch& batch : lightmap->batches[m]) {
        const raster::PixelShader* shader =
            AddLitShader(store, context, m, lightmapped, &gbuffer, true, lightmap->sources[batch.page].get());
        if (core::Status ok = DrawLightmappedBatch(renderer, context, m, batch, shader, state); !ok)
          return core::MakeError(ok.error().message);
        ++draws;
      }
      continue;
    }
    const raster::PixelShader* shader = AddLitShader(store, context, m, lighting, &gbuffer, true);
    if (core::Status ok = DrawMesh(renderer, context, m, VisibilityVarying::kSun, shader, state); !ok)
      return core::MakeError(ok.error().message);
    ++draws;
  }
  return draws;
}

}  // namespace xs::frame
