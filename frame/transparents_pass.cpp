// "transparents": alpha-blended meshes back to front by the view depth of each mesh's bounding-box centre
// (stable for ties), fully shaded with their own textures under every light, SrcAlpha/InvSrcAlpha, depth
// LESS without writes.
#include <algorithm>

#include "frame/passes.h"

namespace xs::frame {

core::Expected<uint64_t> DrawTransparents(raster::Renderer& renderer, DrawStore& store,
                                          const LitContext& context) {
  const scenes::Scene& scene = context.scene();
  const PreparedScene& prepared = context.prepared;
  std::vector<size_t> order;
  for (size_t m = 0; m < scene.meshes.size(); ++m)
    if (IsBlended(scene, scene.meshes[m]) && !scene.meshes[m].indices.empty()) order.push_back(m);
  const glm::vec3 forward = scene.camera.forward;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return glm::dot(prepared.meshes[a].bounds_center - context.eye, forward) >
           glm::dot(prepared.meshes[b].bounds_center - context.eye, forward);
  });
  shaders::MaterialLighting lighting = StaticLighting(prepared);
  lighting.attenuation = shaders::DistanceAttenuation::kInverseSquareRangeWindow;
  lighting.lights.insert(lighting.lights.end(), prepared.dynamic_lights.begin(),
                         prepared.dynamic_lights.end());
  uint64_t draws = 0;
  for (size_t m : order) {
    ++draws;
    if (context.skip_blended) continue;
    raster::PipelineState state =
        MaterialState(scene.materials[static_cast<size_t>(scene.meshes[m].material)]);
    for (size_t t = 0; t < context.formats.size(); ++t) state.blend[t] = raster::AlphaBlend();
    state.depth_stencil = DepthState(raster::CompareFunc::kLess, false);
    const raster::PixelShader* shader = AddLitShader(store, context, m, lighting, nullptr, true);
    if (core::Status ok = DrawMesh(renderer, context, m, VisibilityVarying::kSun, shader, state); !ok)
      return core::MakeError(ok.error().message);
  }
  return draws;
}

}  // namespace xs::frame
