// "albedo+normal": the talk's first pass. Opaque and masked meshes into RT0 = albedo (k_8_8_8_8) and
// RT1 = shading normal (k_2_10_10_10, n/2 + 1/2) with D24S8 depth (LESS, write; MASK: alpha test).
#include "core/stopwatch.h"
#include "frame/passes.h"
#include "frame/pixel_loop.h"
#include "raster/surface_readout.h"
#include "shaders_cpp/pixel/albedo_normal_shader.h"

namespace xs::frame {

core::Expected<AlbedoNormal> RenderAlbedoNormal(const LitContext& context,
                                                const raster::RendererOptions& options,
                                                std::vector<PassStats>& passes) {
  const core::SteadyClock::time_point start = core::SteadyClock::now();
  const scenes::Scene& scene = context.scene();
  raster::Renderer renderer(options);
  raster::TargetSetup setup;
  setup.width_px = context.options.width_px;
  setup.height_px = context.options.height_px;
  setup.msaa = context.options.msaa;
  setup.colors = {{formats::ColorFormat::k_8_8_8_8, 0}, {formats::ColorFormat::k_2_10_10_10, 0}};
  setup.depth = formats::DepthFormat::kD24S8;
  if (core::Status ok = renderer.BeginPass(setup); !ok) return core::MakeError(ok.error().message);
  if (core::Status ok = renderer.ClearColor(0, {0u, 0u}); !ok) return core::MakeError(ok.error().message);
  if (core::Status ok = renderer.ClearColor(1, {0u, 0u}); !ok) return core::MakeError(ok.error().message);
  if (core::Status ok = renderer.ClearDepthStencil(kDepthClearBits); !ok)
    return core::MakeError(ok.error().message);
  DrawStore store;
  uint64_t draws = 0;
  for (size_t m : OpaqueMeshes(scene)) {
    const scenes::SceneMaterial& material = scene.materials[static_cast<size_t>(scene.meshes[m].material)];
    const MeshPrepared& prepared = context.prepared.meshes[m];
    auto shader = std::make_unique<shaders::AlbedoNormalShader>();
    shader->params = prepared.material.params;
    shader->alpha = prepared.material.alpha;
    shader->two_sided = prepared.material.double_sided;
    raster::PipelineState state = MaterialState(material);
    state.depth_stencil = DepthState(raster::CompareFunc::kLess, true);
    if (material.alpha_mode == scenes::AlphaMode::kMask)
      state.alpha_test = {true, raster::CompareFunc::kGreaterEqual, material.alpha_cutoff};
    if (core::Status ok =
            DrawMesh(renderer, context, m, VisibilityVarying::kSun, store.Add(std::move(shader)), state);
        !ok)
      return core::MakeError(ok.error().message);
    ++draws;
  }
  AlbedoNormal out;
  out.output = renderer.EndPass();
  passes.push_back(MakePass("albedo+normal", core::SecondsSince(start), draws, &out.output));
  out.images.albedo = raster::DecodeSamplesAveraged(out.output.colors[0]);
  out.images.normal = raster::DecodeSamplesAveraged(out.output.colors[1]);
  // The lighting shaders read both per block (gbuffer_view.h); rows on the frame's threads (copies only).
  GBufferImages& images = out.images;
  shaders::InitGBufferBlocks(images.albedo, images.normal, images.blocks);
  ForEachRange(options.threads, static_cast<size_t>(images.blocks.blocks_y), 1,
               [&](size_t begin, size_t end) {
                 shaders::FillGBufferBlockRows(images.albedo, images.normal, static_cast<int>(begin),
                                               static_cast<int>(end), images.blocks);
               });
  return out;
}

}  // namespace xs::frame
