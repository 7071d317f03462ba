// Depth restore: the lighting target set begins with the depth of the albedo+normal pass restored into EDRAM
// (as Halo's restore shaders do, renderer.h RestoreDepthStencil) and the scheme's colour targets cleared to
// 0.
#include "frame/passes.h"

namespace xs::frame {

core::Status BeginLightingTargets(raster::Renderer& renderer, const LitContext& context,
                                  const raster::SurfaceImage& depth) {
  raster::TargetSetup setup;
  setup.width_px = context.options.width_px;
  setup.height_px = context.options.height_px;
  setup.msaa = context.options.msaa;
  for (formats::ColorFormat f : context.formats) setup.colors.push_back({f, 0});
  setup.depth = formats::DepthFormat::kD24S8;
  if (core::Status ok = renderer.BeginPass(setup); !ok) return core::MakeError(ok.error().message);
  if (core::Status ok = renderer.RestoreDepthStencil(depth); !ok) return core::MakeError(ok.error().message);
  for (size_t t = 0; t < context.formats.size(); ++t)
    if (core::Status ok = renderer.ClearColor(static_cast<int>(t), {0u, 0u}); !ok)
      return core::MakeError(ok.error().message);
  return core::OkStatus();
}

}  // namespace xs::frame
