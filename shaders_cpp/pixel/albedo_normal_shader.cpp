#include "shaders_cpp/pixel/albedo_normal_shader.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "shaders_cpp/pixel/layered_material_shader.h"

namespace xs::shaders {
namespace {

int ClampedPixel(float p, int size) {
  const float f = std::floor(p);
  if (!(f >= 0.0f)) return 0;  // also NaN
  if (f >= static_cast<float>(size - 1)) return size - 1;
  return static_cast<int>(f);
}

}  // namespace

glm::vec4 GBufferTexel(const ImageRgba32f& image, float x_px, float y_px) {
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

void AlbedoNormalShader::Shade(const raster::PixelInputs& in, raster::PixelOutputs& out) const {
  QuadTextureSet set;
  set.lighting = false;
  for (int quad = 0; quad < raster::kBlockLanes / 4; ++quad) {
    MaterialSurface surfaces[4];
    float albedo_alpha[4];
    LayeredMaterialQuadSurfaces(params, in, quad, glm::vec3(0.0f), two_sided, set, surfaces, albedo_alpha);
    for (int i = 0; i < 4; ++i) {
      const int lane = quad * 4 + i;
      const glm::vec3 albedo = params.albedo * surfaces[i].albedo_texel;
      const glm::vec3 n = surfaces[i].normal;
      const glm::vec3 encoded =
          EncodeGBufferNormal(glm::dot(n, n) > 0.0f ? glm::normalize(n) : glm::vec3(0.0f, 0.0f, 1.0f));
      out.color[0][0][lane] = albedo.r;
      out.color[0][1][lane] = albedo.g;
      out.color[0][2][lane] = albedo.b;
      out.color[0][3][lane] = alpha * albedo_alpha[i];
      out.color[1][0][lane] = encoded.r;
      out.color[1][1][lane] = encoded.g;
      out.color[1][2][lane] = encoded.b;
      out.color[1][3][lane] = 1.0f;
    }
  }
}

}  // namespace xs::shaders
