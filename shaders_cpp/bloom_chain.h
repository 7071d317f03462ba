// The image side of Halo 3's bloom (docs/evidence/halo3.md §1.7): the 4x4 block downsample with the bloom
// curve, the separable blur chain and the upsampled bloom the composite adds. Owns: image sizes, the kernels,
// the order of the sums. Does not own: the curve and the combine (bloom.h), the composite colour steps
// (tone_curve.h).
//
// Choices where the sources are silent (documented, ours):
//   - downsample: each 1/4-size pixel is the mean of its 4x4 source block (edge blocks clamp to the image),
//     summed row by row in binary32, then the curve ApplyBloomCurve is applied to the mean;
//   - blur chain: `levels` levels; level 0 is the downsample, level k+1 a 2x2 box downsample of level k;
//     each level is blurred by the 11-tap binomial kernel C(10, i)/1024 horizontally then vertically (edge
//     texels clamp); the bloom at a full-size pixel is the mean over levels of each level bilinearly
//     upsampled at the pixel centre (clamped);
//   - the composite's bloom alpha is 1 (the Xenon combine combined * a + rgb then adds bloom unchanged).
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "shaders_cpp/bloom.h"

namespace xs::shaders {

struct RgbImage {
  int width = 0, height = 0;
  std::vector<glm::vec3> rgb;  // row-major, top row first
  const glm::vec3& At(int x, int y) const {
    return rgb[static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)];
  }
};

struct BloomChainParams {
  BloomCurve curve{};
  int levels = 3;         // 1..6
  float strength = 1.0f;  // multiplies the bloom (our knob; Halo's "bloom intensity" tag is not recovered)
};

RgbImage DownsampleBloom4x4(const RgbImage& hdr, const BloomCurve& curve);
RgbImage Downsample2x2(const RgbImage& image);
RgbImage BinomialBlur11(const RgbImage& image);
// The bloom to add at every pixel of a width x height image, from the exposed HDR image (same size).
RgbImage BloomChain(const RgbImage& hdr, const BloomChainParams& params = {});

}  // namespace xs::shaders
