// "dynamic lights": per punctual light, the opaque meshes once more over the restored depth (EQUAL), added
// with ONE/ONE to the colour only. A light with a range (KHR_lights_punctual) lights only the meshes whose
// bounding sphere meets its range sphere, inside the screen rectangle of that sphere (scissor); the range
// window makes its contribution reach 0 there, so nothing is cut off. Lights without a range light every mesh
// on the whole screen. The shader is the light-only one (shaders_cpp/pixel/light_only_shader.h): the punctual
// term of the layered material on the G-buffer, the same bytes as the whole material under this one light.
#include <algorithm>
#include <cmath>
#include <memory>

#include "frame/passes.h"
#include "shaders_cpp/pixel/hdr_split_shader.h"
#include "shaders_cpp/pixel/light_only_shader.h"

namespace xs::frame {

namespace {

// The screen rectangle a sphere can touch: the 8 corners of its bounding cube projected; the whole target
// when a corner lies at or behind the camera plane (w <= 0). Conservative, so a scissor by it drops no pixel
// the light lights.
raster::Scissor SphereScissor(const glm::mat4& clip, const glm::vec3& centre, float radius, uint32_t width_px,
                              uint32_t height_px) {
  raster::Scissor scissor;
  double x0 = 1e30, y0 = 1e30, x1 = -1e30, y1 = -1e30;
  for (int corner = 0; corner < 8; ++corner) {
    const glm::vec3 p = centre + radius * glm::vec3(corner & 1 ? 1.0f : -1.0f, corner & 2 ? 1.0f : -1.0f,
                                                    corner & 4 ? 1.0f : -1.0f);
    const glm::vec4 c = clip * glm::vec4(p, 1.0f);
    if (!(c.w > 1e-6f)) return scissor;  // disabled: the whole target
    const double x = (static_cast<double>(c.x) / c.w * 0.5 + 0.5) * width_px;
    const double y = (0.5 - static_cast<double>(c.y) / c.w * 0.5) * height_px;
    x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
  }
  scissor.enable = true;
  scissor.x0 = static_cast<int32_t>(std::clamp(std::floor(x0) - 1.0, 0.0, static_cast<double>(width_px)));
  scissor.y0 = static_cast<int32_t>(std::clamp(std::floor(y0) - 1.0, 0.0, static_cast<double>(height_px)));
  scissor.x1 = static_cast<int32_t>(std::clamp(std::ceil(x1) + 1.0, 0.0, static_cast<double>(width_px)));
  scissor.y1 = static_cast<int32_t>(std::clamp(std::ceil(y1) + 1.0, 0.0, static_cast<double>(height_px)));
  return scissor;
}

// The light-only shader of mesh `m` for `light` (light_only_shader.h: the same bytes as the layered material
// under this light alone, without self-illumination), times the exposure, through the scheme's split.
const raster::PixelShader* AddLightOnlyShader(DrawStore& store, const LitContext& context, size_t m,
                                              const shaders::PunctualLight& light,
                                              const GBufferImages& gbuffer) {
  const PreparedScene& prepared = context.prepared;
  auto shader = std::make_unique<shaders::LightOnlyShader>();
  shader->params = prepared.meshes[m].material.params;
  shader->params.exposure = context.exposure;
  shader->params.self_illum_intensity = 0.0f;  // added once, by static lighting
  shader->light = light;
  shader->attenuation = shaders::DistanceAttenuation::kInverseSquareRangeWindow;
  shader->eye = context.eye;
  shader->alpha = prepared.meshes[m].material.alpha;
  shader->two_sided = prepared.meshes[m].material.double_sided;
  shader->gbuffer = {&gbuffer.albedo, &gbuffer.normal};
  const raster::PixelShader* inner = store.Add(std::move(shader));
  return store.Add(std::make_unique<shaders::HdrSplitShader>(inner, context.options.scheme));
}

}  // namespace

Expected<uint64_t> DrawDynamicLights(raster::Renderer& renderer, DrawStore& store, const LitContext& context,
                                     const GBufferImages& gbuffer) {
  const Scene& scene = context.scene();
  const PreparedScene& prepared = context.prepared;
  const FrameOptions& options = context.options;
  // Colour only: the lights add no coverage (alpha keeps the opaque pass's value; for fp32, target 1's second
  // channel is alpha).
  raster::PipelineState additive;
  for (size_t t = 0; t < context.formats.size(); ++t) {
    additive.blend[t] = raster::AdditiveBlend();
    additive.blend[t].write_mask = context.fp32() && t == 1 ? 0x1 : 0x7;
  }
  uint64_t draws = 0;
  for (const shaders::PunctualLight& light : prepared.dynamic_lights) {
    const bool bounded = options.light_culling && light.range_m > 0.0f &&
                         light.kind != shaders::PunctualLightKind::kDirectional;
    const raster::Scissor scissor = bounded ? SphereScissor(context.clip, light.position, light.range_m,
                                                            options.width_px, options.height_px)
                                            : raster::Scissor{};
    if (scissor.enable && (scissor.x0 >= scissor.x1 || scissor.y0 >= scissor.y1)) continue;
    for (size_t m : OpaqueMeshes(scene)) {
      if (bounded && glm::length(prepared.meshes[m].bounds_center - light.position) >=
                         light.range_m + prepared.meshes[m].bounds_radius)
        continue;
      ++draws;
      if (context.skip_blended) continue;
      raster::PipelineState state =
          MaterialState(scene.materials[static_cast<size_t>(scene.meshes[m].material)]);
      state.blend = additive.blend;
      state.scissor = scissor;
      state.depth_stencil = DepthState(raster::CompareFunc::kEqual, false);
      const raster::PixelShader* shader = AddLightOnlyShader(store, context, m, light, gbuffer);
      if (Expected<bool> ok = DrawMesh(renderer, context, m, VisibilityVarying::kOne, shader, state); !ok)
        return MakeError(ok.error().message);
    }
  }
  return draws;
}

}  // namespace xs::frame
