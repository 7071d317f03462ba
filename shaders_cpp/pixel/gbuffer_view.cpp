#include "shaders_cpp/pixel/gbuffer_view.h"

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "raster/shader.h"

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

// Pixel-centre offsets of the 16 lanes within their block (raster/shader.h's lane order).
struct LaneCentres {
  float x[16], y[16];
};
constexpr LaneCentres MakeLaneCentres() {
  LaneCentres c{};
  for (int lane = 0; lane < 16; ++lane) {
    c.x[lane] = static_cast<float>(raster::LaneX(lane)) + 0.5f;
    c.y[lane] = static_cast<float>(raster::LaneY(lane)) + 0.5f;
  }
  return c;
}
constexpr LaneCentres kLaneCentres = MakeLaneCentres();

// The block of view.blocks whose pixel centres all 16 lanes hold (raster/shader.h's lane order: the fast
// path's blocks), or nullptr. Exact: x_px == float(4·bx) + (LaneX + 0.5f) for every lane (a sum of small
// integers and a half, exact in binary32), so floor(x_px) is that pixel, inside the images (no clamp); y
// likewise. `lanes` must be non-empty (the other lanes' positions are checked too: a stricter test).
const float* BlockOf(const GBufferBlocks& blocks, const float* x_px, const float* y_px, uint32_t lanes) {
  if (lanes == 0) return nullptr;
  const float fx = x_px[0] - 0.5f, fy = y_px[0] - 0.5f;  // exact for the centres of pixels below 2^23
  if (!(fx >= 0.0f && fy >= 0.0f && fx < static_cast<float>(blocks.blocks_x * 4) &&
        fy < static_cast<float>(blocks.blocks_y * 4)))
    return nullptr;  // also NaN
  const int x0 = static_cast<int>(fx), y0 = static_cast<int>(fy);
  if ((x0 & 3) != 0 || (y0 & 3) != 0) return nullptr;
  const float bx = static_cast<float>(x0), by = static_cast<float>(y0);
  int mismatches = 0;
  for (int lane = 0; lane < 16; ++lane)
    mismatches += static_cast<int>(x_px[lane] != bx + kLaneCentres.x[lane]) +
                  static_cast<int>(y_px[lane] != by + kLaneCentres.y[lane]);
  if (mismatches != 0) return nullptr;
  const size_t block =
      static_cast<size_t>(y0 / 4) * static_cast<size_t>(blocks.blocks_x) + static_cast<size_t>(x0 / 4);
  return blocks.rgb.data() + block * GBufferBlocks::kFloatsPerBlock;
}

}  // namespace

void InitGBufferBlocks(const core::ImageRgba32f& albedo, const core::ImageRgba32f& normal,
                       GBufferBlocks& out) {
  CheckImage(albedo);
  CheckImage(normal);
  if (albedo.width != normal.width || albedo.height != normal.height) {
    std::fprintf(stderr, "InitGBufferBlocks: albedo %dx%d and normal %dx%d differ\n", albedo.width,
                 albedo.height, normal.width, normal.height);
    std::abort();
  }
  out.width_px = albedo.width;
  out.height_px = albedo.height;
  out.blocks_x = albedo.width / 4;
  out.blocks_y = albedo.height / 4;
  out.rgb.assign(
      static_cast<size_t>(out.blocks_x) * static_cast<size_t>(out.blocks_y) * GBufferBlocks::kFloatsPerBlock,
      0.0f);
}

void FillGBufferBlockRows(const core::ImageRgba32f& albedo, const core::ImageRgba32f& normal, int row_begin,
                          int row_end, GBufferBlocks& out) {
  const size_t w = static_cast<size_t>(albedo.width);
  for (int by = row_begin; by < row_end; ++by) {
    for (int bx = 0; bx < out.blocks_x; ++bx) {
      float* block = out.rgb.data() +
                     (static_cast<size_t>(by) * static_cast<size_t>(out.blocks_x) + static_cast<size_t>(bx)) *
                         GBufferBlocks::kFloatsPerBlock;
      for (int lane = 0; lane < 16; ++lane) {
        const size_t i = (static_cast<size_t>(by * 4 + raster::LaneY(lane)) * w +
                          static_cast<size_t>(bx * 4 + raster::LaneX(lane))) *
                         4u;
        for (int c = 0; c < 3; ++c) {
          block[c * 16 + lane] = albedo.pixels[i + static_cast<size_t>(c)];
          block[(3 + c) * 16 + lane] = normal.pixels[i + static_cast<size_t>(c)];
        }
      }
    }
  }
}

void GBufferBlockAlbedoNormal(const GBufferView& view, const float* x_px, const float* y_px, uint32_t lanes,
                              float (*albedo)[16], float (*normal)[16]) {
  if (view.blocks != nullptr &&
      (view.blocks->width_px != view.albedo->width || view.blocks->height_px != view.albedo->height)) {
    std::fprintf(stderr, "GBufferBlockAlbedoNormal: blocks of %dx%d for images of %dx%d\n",
                 view.blocks->width_px, view.blocks->height_px, view.albedo->width, view.albedo->height);
    std::abort();
  }
  const float* block = view.blocks != nullptr ? BlockOf(*view.blocks, x_px, y_px, lanes) : nullptr;
  if (block == nullptr) {
    GBufferBlockRgb(*view.albedo, x_px, y_px, lanes, albedo);
    GBufferBlockRgb(*view.normal, x_px, y_px, lanes, normal);
    return;
  }
  std::memcpy(albedo, block, 3 * 16 * sizeof(float));
  std::memcpy(normal, block + 3 * 16, 3 * 16 * sizeof(float));
}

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
