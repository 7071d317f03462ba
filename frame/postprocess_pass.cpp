// "postprocess": bloom (4x4 downsample with the curve, blur chain, composite), Xenon combine, colour matrix,
// contrast, the tone curve and the display transfer (PWL gamma or sRGB) to RGBA8; and the scene-referred
// radiance (exposed / exposure) beside it. The per-pixel part runs on FrameOptions::threads (pixel_loop.h).
#include <algorithm>

#include "frame/passes.h"
#include "frame/pixel_loop.h"
#include "shaders_cpp/post/bloom_chain.h"
#include "shaders_cpp/post/composite_lanes.h"

namespace xs::frame {

shaders::RgbImage ToRgb(const core::ImageRgba32f& image) {
  shaders::RgbImage out;
  out.width = image.width;
  out.height = image.height;
  out.rgb.resize(static_cast<size_t>(image.width) * static_cast<size_t>(image.height));
  for (size_t i = 0; i < out.rgb.size(); ++i)
    out.rgb[i] = glm::vec3(image.pixels[i * 4], image.pixels[i * 4 + 1], image.pixels[i * 4 + 2]);
  return out;
}

void Postprocess(const FrameOptions& options, float exposure, const core::ImageRgba32f& exposed,
                 FrameResult& result) {
  const shaders::RgbImage hdr = ToRgb(exposed);
  shaders::RgbImage bloom;
  if (options.bloom) {
    shaders::BloomChainParams bloom_params;
    bloom_params.curve = options.bloom_curve;
    bloom_params.strength = options.bloom_strength;
    bloom = shaders::BloomChain(hdr, bloom_params);
  }
  const int w = hdr.width, h = hdr.height;
  result.display.width = w;
  result.display.height = h;
  result.display.pixels.assign(static_cast<size_t>(w) * static_cast<size_t>(h) * 4, 255);
  result.radiance = exposed;
  const float inverse_exposure = 1.0f / exposure;  // a power of two when the stops are integers
  ForEachPixelRange(options.threads, hdr.rgb.size(), [&](size_t begin, size_t end) {
    // The composite 256 pixels at a time on lanes (composite_lanes.h: ApplyCompositeColor's bits).
    constexpr size_t kRun = 256;
    glm::vec3 display[kRun];
    for (size_t run = begin; run < end; run += kRun) {
      const size_t n = std::min(kRun, end - run);
      for (size_t j = 0; j < n; ++j) {
        const size_t i = run + j;
        display[j] =
            options.bloom ? shaders::CombineBloom(hdr.rgb[i], glm::vec4(bloom.rgb[i], 1.0f)) : hdr.rgb[i];
      }
      shaders::ApplyCompositeColorSpan(display, display, n, options.composite);
      for (size_t j = 0; j < n; ++j) {
        const size_t i = run + j;
        for (int k = 0; k < 3; ++k) {
          result.display.pixels[i * 4 + static_cast<size_t>(k)] =
              static_cast<uint8_t>(shaders::EncodeDisplayCode(display[j][k], options.display));
          result.radiance.pixels[i * 4 + static_cast<size_t>(k)] *= inverse_exposure;
        }
      }
    }
  });
}

}  // namespace xs::frame
