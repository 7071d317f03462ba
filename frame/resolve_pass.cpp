// "resolve": each of the scheme's colour targets copied out of EDRAM by the hardware's resolve
// (raster/resolve.h Resolve: sample selection and MSAA average, exponent bias, destination format), read as
// the postprocess's texture fetch would (DecodeResolvedImage, the resolve's exponent bias undone as the
// fetch constant's would), and reconstructed to exposed radiance (hdr_scheme.h ReconstructRadiance; fp32:
// RG of target 0 and R of target 1). docs/frame.md ("Resolve destinations") lists each target's texture
// format and why.
#include <cmath>

#include "frame/passes.h"
#include "frame/pixel_loop.h"
#include "raster/resolve.h"

namespace xs::frame {

namespace {

struct ResolveDestination {
  raster::CopyDestFormat format;
  int32_t exp_bias = 0;  // RB_COPY_DEST_INFO.copy_dest_exp_bias
};

// The texture a target resolves to (docs/frame.md): its own format where Xenos has that texture format (a
// bitwise copy at 1x); 7e3 into k_16_16_16_16_FLOAT, where every 7e3 value is exact (docs/evidence/xenos.md
// §1.5); the fixed-point -32..32 target into UNORM16 with exponent bias -5, so 0..32 spans the unorm range.
core::Expected<ResolveDestination> DestinationOf(formats::ColorFormat format) {
  using D = raster::CopyDestFormat;
  switch (format) {
    case formats::ColorFormat::k_8_8_8_8:
      return ResolveDestination{D::k_8_8_8_8};
    case formats::ColorFormat::k_2_10_10_10:
      return ResolveDestination{D::k_2_10_10_10};
    case formats::ColorFormat::k_2_10_10_10_FLOAT:
    case formats::ColorFormat::k_2_10_10_10_FLOAT_AS_16_16_16_16:
      return ResolveDestination{D::k_16_16_16_16_FLOAT};
    case formats::ColorFormat::k_16_16_16_16_FLOAT:
      return ResolveDestination{D::k_16_16_16_16_FLOAT};
    case formats::ColorFormat::k_16_16_16_16:
      return ResolveDestination{D::k_16_16_16_16, -5};
    case formats::ColorFormat::k_32_32_FLOAT:
      return ResolveDestination{D::k_32_32_FLOAT};
    default:
      return core::MakeError("the frame has no resolve destination for " +
                             std::string(formats::ColorFormatName(format)));
  }
}

raster::CopySampleSelect AllSamples(formats::MsaaSamples msaa) {
  if (msaa == formats::MsaaSamples::k4x) return raster::CopySampleSelect::k0123;
  if (msaa == formats::MsaaSamples::k2x) return raster::CopySampleSelect::k01;
  return raster::CopySampleSelect::k0;
}

}  // namespace

core::Expected<ResolvedFrame> ResolveTargets(const LitContext& context, const raster::PassOutput& output) {
  ResolvedFrame out;
  const uint32_t width_px = context.options.width_px, height_px = context.options.height_px;
  raster::ResolveOptions resolve_options;
  resolve_options.unknowns = context.options.unknowns;
  std::vector<core::ImageRgba32f> decoded;
  for (size_t t = 0; t < output.colors.size(); ++t) {
    core::Expected<ResolveDestination> dest = DestinationOf(context.formats[t]);
    if (!dest) return core::MakeError(dest.error().message);
    raster::ResolveParams params;
    params.source = static_cast<uint32_t>(t);
    params.rect = {0, 0, width_px, height_px};
    params.sample_select = AllSamples(context.options.msaa);
    params.exp_bias = dest->exp_bias;
    params.dest_format = dest->format;
    core::Expected<raster::ResolvedImage> resolved =
        raster::Resolve(output.colors[t], params, resolve_options);
    if (!resolved)
      return core::MakeError("resolve of target " + std::to_string(t) + ": " + resolved.error().message);
    core::ImageRgba32f image = raster::DecodeResolvedImage(*resolved);
    const float unbias = std::ldexp(1.0f, -dest->exp_bias);  // exact: a power of two
    if (dest->exp_bias != 0)
      for (float& v : image.pixels) v *= unbias;
    decoded.push_back(std::move(image));
    out.target_names.push_back("rt" + std::to_string(t) + " " +
                               std::string(formats::ColorFormatName(context.formats[t])));
  }
  const size_t pixels = size_t{width_px} * height_px;
  out.exposed.width = static_cast<int>(width_px);
  out.exposed.height = static_cast<int>(height_px);
  out.exposed.pixels.assign(pixels * 4, 1.0f);
  ForEachPixelRange(context.options.threads, pixels, [&](size_t begin, size_t end) {
    for (size_t i = begin; i < end; ++i) {
      formats::Float3 rgb;
      if (context.fp32()) {
        rgb = {decoded[0].pixels[i * 4], decoded[0].pixels[i * 4 + 1], decoded[1].pixels[i * 4]};
      } else {
        formats::TargetValues values{};
        for (size_t t = 0; t < decoded.size(); ++t)
          for (size_t c = 0; c < 4; ++c) values[t][c] = decoded[t].pixels[i * 4 + c];
        rgb = formats::ReconstructRadiance(context.options.scheme, values);
      }
      for (size_t c = 0; c < 3; ++c) out.exposed.pixels[i * 4 + c] = rgb[c];
    }
  });
  return out;
}

}  // namespace xs::frame
