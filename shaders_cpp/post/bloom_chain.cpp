#include "shaders_cpp/post/bloom_chain.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace xs::shaders {
namespace {

RgbImage Blank(int width, int height) {
  RgbImage out;
  out.width = width;
  out.height = height;
  out.rgb.assign(static_cast<size_t>(width) * static_cast<size_t>(height), glm::vec3(0.0f));
  return out;
}

glm::vec3& At(RgbImage& image, int x, int y) {
  return image.rgb[static_cast<size_t>(y) * static_cast<size_t>(image.width) + static_cast<size_t>(x)];
}

// C(10, i) / 1024.
constexpr std::array<float, 11> kBinomial11 = {1.0f / 1024,   10.0f / 1024,  45.0f / 1024,  120.0f / 1024,
                                               210.0f / 1024, 252.0f / 1024, 210.0f / 1024, 120.0f / 1024,
                                               45.0f / 1024,  10.0f / 1024,  1.0f / 1024};

glm::vec3 Bilinear(const RgbImage& image, double u, double v) {
  const double x = u * image.width - 0.5, y = v * image.height - 0.5;
  const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
  const float fx = static_cast<float>(x - x0), fy = static_cast<float>(y - y0);
  auto texel = [&](int xi, int yi) {
    return image.At(std::clamp(xi, 0, image.width - 1), std::clamp(yi, 0, image.height - 1));
  };
  const glm::vec3 top = texel(x0, y0) * (1.0f - fx) + texel(x0 + 1, y0) * fx;
  const glm::vec3 bottom = texel(x0, y0 + 1) * (1.0f - fx) + texel(x0 + 1, y0 + 1) * fx;
  return top * (1.0f - fy) + bottom * fy;
}

}  // namespace

RgbImage DownsampleBloom4x4(const RgbImage& hdr, const BloomCurve& curve) {
  RgbImage out = Blank(std::max(1, (hdr.width + 3) / 4), std::max(1, (hdr.height + 3) / 4));
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x) {
      glm::vec3 sum(0.0f);
      for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i)
          sum += hdr.At(std::min(x * 4 + i, hdr.width - 1), std::min(y * 4 + j, hdr.height - 1));
      At(out, x, y) = ApplyBloomCurve(sum * (1.0f / 16.0f), curve);
    }
  return out;
}

RgbImage Downsample2x2(const RgbImage& image) {
  RgbImage out = Blank(std::max(1, (image.width + 1) / 2), std::max(1, (image.height + 1) / 2));
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x) {
      glm::vec3 sum(0.0f);
      for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i)
          sum += image.At(std::min(x * 2 + i, image.width - 1), std::min(y * 2 + j, image.height - 1));
      At(out, x, y) = sum * 0.25f;
    }
  return out;
}

RgbImage BinomialBlur11(const RgbImage& image) {
  RgbImage horizontal = Blank(image.width, image.height);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      glm::vec3 sum(0.0f);
      for (int i = 0; i < 11; ++i)
        sum += image.At(std::clamp(x + i - 5, 0, image.width - 1), y) * kBinomial11[static_cast<size_t>(i)];
      At(horizontal, x, y) = sum;
    }
  RgbImage out = Blank(image.width, image.height);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      glm::vec3 sum(0.0f);
      for (int i = 0; i < 11; ++i)
        sum += horizontal.At(x, std::clamp(y + i - 5, 0, image.height - 1)) *
               kBinomial11[static_cast<size_t>(i)];
      At(out, x, y) = sum;
    }
  return out;
}

RgbImage BloomChain(const RgbImage& hdr, const BloomChainParams& params) {
  const int levels = std::clamp(params.levels, 1, 6);
  std::vector<RgbImage> blurred;
  RgbImage level = DownsampleBloom4x4(hdr, params.curve);
  for (int k = 0; k < levels; ++k) {
    if (k > 0) level = Downsample2x2(level);
    blurred.push_back(BinomialBlur11(level));
  }
  RgbImage out = Blank(hdr.width, hdr.height);
  const float scale = params.strength / static_cast<float>(levels);
  for (int y = 0; y < hdr.height; ++y)
    for (int x = 0; x < hdr.width; ++x) {
      const double u = (x + 0.5) / hdr.width, v = (y + 0.5) / hdr.height;
      glm::vec3 sum(0.0f);
      for (const RgbImage& b : blurred) sum += Bilinear(b, u, v);
      At(out, x, y) = sum * scale;
    }
  return out;
}

}  // namespace xs::shaders
