// "static lighting": the opaque meshes again over the restored depth (EQUAL, no write), lit by the sky's SH
// probe x PRT ratio, area specular, the prefiltered environment, the sun (with per-vertex visibility) and
// self-illumination, reading albedo and normal from the albedo+normal pass.
#include "frame/passes.h"

namespace xs::frame {

Expected<uint64_t> DrawStaticLighting(raster::Renderer& renderer, DrawStore& store, const LitContext& context,
                                      const GBufferImages& gbuffer) {
  const Scene& scene = context.scene();
  const shaders::MaterialLighting lighting = StaticLighting(context.prepared);
  uint64_t draws = 0;
  for (size_t m : OpaqueMeshes(scene)) {
    raster::PipelineState state =
        MaterialState(scene.materials[static_cast<size_t>(scene.meshes[m].material)]);
    state.depth_stencil = DepthState(raster::CompareFunc::kEqual, false);
    const raster::PixelShader* shader = AddLitShader(store, context, m, lighting, &gbuffer, true);
    if (Expected<bool> ok = DrawMesh(renderer, context, m, VisibilityVarying::kSun, shader, state); !ok)
      return MakeError(ok.error().message);
    ++draws;
  }
  return draws;
}

}  // namespace xs::frame
