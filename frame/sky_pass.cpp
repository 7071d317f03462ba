// "sky": the background, one triangle covering the screen at the far plane (clip z = w) drawn LESS_EQUAL, so
// it lands only where depth is still clear: the Preetham sky with the sun's disk, or the uniform
// environment's constant radiance, the environment map (environment.h), or --background's colour; times the
// exposure, through the scheme's split.
#include "frame/environment.h"
#include "frame/passes.h"
#include "shaders_cpp/pixel/hdr_split_shader.h"
#include "shaders_cpp/pixel/sky_background_shader.h"

namespace xs::frame {

core::Expected<uint64_t> DrawSky(raster::Renderer& renderer, DrawStore& store, const LitContext& context) {
  const scenes::Scene& scene = context.scene();
  const PreparedScene& prepared = context.prepared;
  const scenes::SceneEnvironment& env = scene.environment;
  if (!env.background_visible) return uint64_t{0};
  const raster::PixelShader* background = nullptr;
  if (env.background_radiance) {
    const glm::vec3 c = *env.background_radiance * context.exposure;
    background = store.Add(std::make_unique<raster::ConstantColorShader>(raster::Vec4{c.r, c.g, c.b, 1.0f}));
  } else if (env.kind == scenes::EnvironmentKind::kMap) {
    auto map = std::make_unique<EnvironmentMapBackgroundShader>(
        env, glm::inverse(glm::dmat4(context.clip)), context.options.width_px, context.options.height_px);
    map->exposure = context.exposure;
    map->orthographic = scene.camera.projection == scenes::CameraProjection::kOrthographic;
    map->forward = glm::dvec3(scene.camera.forward);
    background = store.Add(std::move(map));
  } else if (env.kind == scenes::EnvironmentKind::kPreetham ||
             env.kind == scenes::EnvironmentKind::kCieClear) {
    const glm::dmat4 world_from_clip = glm::inverse(glm::dmat4(context.clip));
    auto sky = std::make_unique<shaders::SkyBackgroundShader>(
        prepared.sky, world_from_clip, context.options.width_px, context.options.height_px);
    sky->sun_disk = prepared.sun_disk;
    sky->sun_direction = prepared.sun_direction;
    sky->exposure = context.exposure;
    sky->orthographic = scene.camera.projection == scenes::CameraProjection::kOrthographic;
    sky->pixel_center_offset_px = 0.5;  // the frame's renderers use the default D3D9 pixel centres
    sky->forward = glm::dvec3(scene.camera.forward);
    background = store.Add(std::move(sky));
  } else {
    const glm::vec3 c = env.uniform_radiance * env.radiance_scale * context.exposure;
    background = store.Add(std::make_unique<raster::ConstantColorShader>(raster::Vec4{c.r, c.g, c.b, 1.0f}));
  }
  raster::DrawCall draw;
  draw.vertex_count = 3;
  draw.vertex_stage = [](uint32_t i, raster::VertexOutput& out) {
    const float x = i == 1 ? 3.0f : -1.0f, y = i == 2 ? 3.0f : -1.0f;
    out.position = {x, y, 1.0f, 1.0f};
  };
  draw.pixel_shader =
      store.Add(std::make_unique<shaders::HdrSplitShader>(background, context.options.scheme));
  draw.state.depth_stencil = DepthState(raster::CompareFunc::kLessEqual, false);
  if (core::Status ok = renderer.Draw(draw); !ok) return core::MakeError("background: " + ok.error().message);
  return uint64_t{1};
}

}  // namespace xs::frame
