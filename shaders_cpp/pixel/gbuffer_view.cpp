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

}  // namespace

glm::vec4 GBufferTexel(const core::ImageRgba32f& image, float x_px, float y_px) {
  if (image.width <= 0 || image.height <= 0 ||
      image.pixels.size() != static_cast<size_t>(image.width) * static_cast<size_t>(image.height) * 4u) {
    std::fprintf(stderr, "GBufferTexel: bad image %dx%d with %zu floats\n", image.width, image.height,
                 image.pixels.size());
    std::abort();
  }
  const int x = ClampedPixel(x_px, image.width), y = ClampedPixel(y_px, image.height);
  const size_t i = (static_cast<size_t>(y) * static_cast<size_t>(image.width) + static_cast<size_t>(x)) * 4u;
  return glm::vec4(image.pixels[i], image.pixels[i + 1], image.pixels[i + 2], image.pixels[i + 3]);
}

glm::vec3 EncodeGBufferNormal(const glm::vec3& n) { return n * 0.5f + 0.5f; }

glm::vec3 DecodeGBufferNormal(const glm::vec3& v, const glm::vec3& fallback) {
  const glm::vec3 n = v * 2.0f - 1.0f;
  return glm::dot(n, n) > 0.0f ? glm::normalize(n) : fallback;
}

}  // namespace xs::shaders
