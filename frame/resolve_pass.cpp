// "resolve": the scheme's targets decoded (samples averaged) and reconstructed to exposed radiance
// (hdr_scheme.h ReconstructRadiance; fp32: RG of target 0 and R of target 1).
#include "frame/passes.h"
#include "raster/surface_image.h"

namespace xs::frame {

Expected<ResolvedFrame> ResolveTargets(const LitContext& context, const raster::FrameOutput& output) {
  ResolvedFrame out;
  std::vector<ImageRgba32f> decoded;
  for (size_t t = 0; t < output.colors.size(); ++t) {
    decoded.push_back(raster::DecodeSamplesAveraged(output.colors[t]));
    out.target_names.push_back("rt" + std::to_string(t) + " " +
                               std::string(ColorFormatName(context.formats[t])));
  }
  const int w = static_cast<int>(context.options.width_px), h = static_cast<int>(context.options.height_px);
  out.exposed.width = w;
  out.exposed.height = h;
  out.exposed.pixels.assign(static_cast<size_t>(w) * static_cast<size_t>(h) * 4, 1.0f);
  for (size_t i = 0; i < static_cast<size_t>(w) * static_cast<size_t>(h); ++i) {
    Float3 rgb;
    if (context.fp32()) {
      rgb = {decoded[0].pixels[i * 4], decoded[0].pixels[i * 4 + 1], decoded[1].pixels[i * 4]};
    } else {
      TargetValues values{};
      for (size_t t = 0; t < decoded.size(); ++t)
        for (size_t c = 0; c < 4; ++c) values[t][c] = decoded[t].pixels[i * 4 + c];
      rgb = ReconstructRadiance(context.options.scheme, values);
    }
    for (size_t c = 0; c < 3; ++c) out.exposed.pixels[i * 4 + c] = rgb[c];
  }
  return out;
}

}  // namespace xs::frame
