// The albedo + normal G-buffer as the lighting pass reads it back (the talk's "albedo+normal" pass): a view
// of the two images, the texel fetch at a pixel and the normal's encoding. Owns: GBufferView, the point fetch
// (floor of the pixel position, clamped to the image) and the normal encoding n·0.5 + 0.5 with its inverse
// normalize(2v − 1), and the images' per-block layout (GBufferBlocks) that the lighting shaders read a block
// from in one run of memory. Does not own: the shader that writes the G-buffer (albedo_normal_shader.h), the
// shader that reads it (layered_material_shader.h), the render targets or their formats (frame/).
#pragma once
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "core/image_io.h"

namespace xs::shaders {

// Images the size of the render target, row-major, top row first (core/image_io.h). nullptr = not used.
// They must outlive every draw that reads them.
// The rgb of both images re-laid per 4×4 pixel block (raster's block, lanes in raster/shader.h's order):
// block (bx, by) holds floats [albedo r, g, b, normal r, g, b][lane], 384 bytes in one run, blocks row-major.
// Only the blocks wholly inside the images (floor(width / 4) × floor(height / 4)); a block elsewhere reads
// the images. The values are the images' floats, copied.
struct GBufferBlocks {
  static constexpr int kFloatsPerBlock = 6 * 16;
  int width_px = 0, height_px = 0;  // of the images
  int blocks_x = 0, blocks_y = 0;
  std::vector<float> rgb;  // blocks_x · blocks_y · kFloatsPerBlock
};

// GBufferBlocks of two images of the same size (aborts otherwise), block rows [row_begin, row_end) only
// (so that callers can split the rows over threads): call InitGBufferBlocks first, then fill every row.
void InitGBufferBlocks(const core::ImageRgba32f& albedo, const core::ImageRgba32f& normal,
                       GBufferBlocks& out);
void FillGBufferBlockRows(const core::ImageRgba32f& albedo, const core::ImageRgba32f& normal, int row_begin,
                          int row_end, GBufferBlocks& out);

struct GBufferView {
  const core::ImageRgba32f* albedo = nullptr;
  const core::ImageRgba32f* normal = nullptr;
  // Optional: albedo and normal per block (made from these two images); nullptr = read the images.
  const GBufferBlocks* blocks = nullptr;
};

// Pixel (floor(x_px), floor(y_px)) of `image`, clamped to it; the image must not be empty.
glm::vec4 GBufferTexel(const core::ImageRgba32f& image, float x_px, float y_px);

// GBufferTexel's rgb at every lane of `lanes` of a raster block (pixel (floor(x_px), floor(y_px)) of each
// lane, clamped): rgb[c][lane]; the other lanes are left alone. The image is checked once per block.
void GBufferBlockRgb(const core::ImageRgba32f& image, const float* x_px, const float* y_px, uint32_t lanes,
                     float (*rgb)[16]);
// GBufferBlockRgb of view.albedo into `albedo` and of view.normal into `normal` (both required), on the lanes
// of `lanes`; the other lanes are left alone, or, when the block is read from view.blocks, hold their pixels'
// values. view.blocks is used when all 16 lanes hold the pixel centres of one block of it (x_px =
// 4·bx + LaneX + 0.5, y_px likewise: raster's fast path), where floor and clamp give those very pixels.
void GBufferBlockAlbedoNormal(const GBufferView& view, const float* x_px, const float* y_px, uint32_t lanes,
                              float (*albedo)[16], float (*normal)[16]);
// n · 0.5 + 0.5 and its inverse normalize(2 v − 1) (`fallback` if that is zero).
glm::vec3 EncodeGBufferNormal(const glm::vec3& n);
glm::vec3 DecodeGBufferNormal(const glm::vec3& v, const glm::vec3& fallback);

}  // namespace xs::shaders
