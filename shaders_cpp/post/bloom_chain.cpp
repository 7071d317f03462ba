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

// One axis of the upsample's bilinear tap at coordinate t in [0, 1] (texel centres at (i + 0.5)/size,
// clamp to edge): x = t·size − 0.5 in binary64, x0 = floor(x), f = float(x − x0), g = 1 − f; the texels x0
// and x0 + 1, clamped. A tap is (texel(x0, y0)·gx + texel(x1, y0)·fx)·gy + (texel(x0, y1)·gx +
// texel(x1, y1)·fx)·fy in binary32.
struct Axis {
  int i0 = 0, i1 = 0;
  float f = 0.0f, g = 1.0f;
};
Axis AxisAt(double t, int size) {
  const double x = t * size - 0.5;
  const int x0 = static_cast<int>(std::floor(x));
  Axis a;
  a.f = static_cast<float>(x - x0);
  a.g = 1.0f - a.f;
  a.i0 = std::clamp(x0, 0, size - 1);
  a.i1 = std::clamp(x0 + 1, 0, size - 1);
  return a;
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
  // The bilinear tap of every level at every pixel centre, its per-column and per-row parts (Axis) computed
  // once per level.
  std::vector<std::vector<Axis>> columns, rows;
  for (const RgbImage& b : blurred) {
    std::vector<Axis> c(static_cast<size_t>(hdr.width)), r(static_cast<size_t>(hdr.height));
    for (int x = 0; x < hdr.width; ++x) c[static_cast<size_t>(x)] = AxisAt((x + 0.5) / hdr.width, b.width);
    for (int y = 0; y < hdr.height; ++y) r[static_cast<size_t>(y)] = AxisAt((y + 0.5) / hdr.height, b.height);
    columns.push_back(std::move(c));
    rows.push_back(std::move(r));
  }
  for (int y = 0; y < hdr.height; ++y)
    for (int x = 0; x < hdr.width; ++x) {
      glm::vec3 sum(0.0f);
      for (size_t k = 0; k < blurred.size(); ++k) {
        const RgbImage& b = blurred[k];
        const Axis& ax = columns[k][static_cast<size_t>(x)];
        const Axis& ay = rows[k][static_cast<size_t>(y)];
        const glm::vec3 top = b.At(ax.i0, ay.i0) * ax.g + b.At(ax.i1, ay.i0) * ax.f;
        const glm::vec3 bottom = b.At(ax.i0, ay.i1) * ax.g + b.At(ax.i1, ay.i1) * ax.f;
        sum += top * ay.g + bottom * ay.f;
      }
      At(out, x, y) = sum * scale;
    }
  return out;
}

}  // namespace xs::shaders
