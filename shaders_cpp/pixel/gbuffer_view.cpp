#include "shaders_cpp/pixel/gbuffer_view.h"

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstdlib>

namespace xs::shaders {
namespace {

int ClampedPixel(float p, int size) {
  const float f = std::floor(p);
  if (!(f >= 0.0f)) return 0;  // also NaN
  if (f >= static_cast<float>(size - 1)) return size - 1;
  return static_cast<int>(f);
}

void CheckImage(const core::ImageRgba32f& image) {
  if (image.width <= 0 || image.height <= 0 ||
      image.pixels.size() != static_cast<size_t>(image.width) * static_cast<size_t>(image.height) * 4u) {
    std::fprintf(stderr, "GBufferTexel: bad image %dx%d with %zu floats\n", image.width, image.height,
                 image.pixels.size());
    std::abort();
  }
}

}  // namespace

glm::vec4 GBufferTexel(const core::ImageRgba32f& image, float x_px, float y_px) {
  CheckImage(image);
  const int x = ClampedPixel(x_px, image.width), y = ClampedPixel(y_px, image.height);
  const size_t i = (static_cast<size_t>(y) * static_cast<size_t>(image.width) + static_cast<size_t>(x)) * 4u;
  return glm::vec4(image.pixels[i], image.pixels[i + 1], image.pixels[i + 2], image.pixels[i + 3]);
}

void GBufferBlockRgb(const core::ImageRgba32f& image, const float* x_px, const float* y_px, uint32_t lanes,
                     float (*rgb)[16]) {
  CheckImage(image);
  const float* pixels = image.pixels.data();
  for (int lane = 0; lane < 16; ++lane) {
    if ((lanes & (1u << lane)) == 0) continue;
    const int x = ClampedPixel(x_px[lane], image.width), y = ClampedPixel(y_px[lane], image.height);
    const float* p =
        pixels + (static_cast<size_t>(y) * static_cast<size_t>(image.width) + static_cast<size_t>(x)) * 4u;
    rgb[0][lane] = p[0];
    rgb[1][lane] = p[1];
    rgb[2][lane] = p[2];
  }
}

glm::vec3 EncodeGBufferNormal(const glm::vec3& n) { return n * 0.5f + 0.5f; }

glm::vec3 DecodeGBufferNormal(const glm::vec3& v, const glm::vec3& fallback) {
  const glm::vec3 n = v * 2.0f - 1.0f;
  return glm::dot(n, n) > 0.0f ? glm::normalize(n) : fallback;
}

}  // namespace xs::shaders
