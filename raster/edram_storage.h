// The 10 MiB of EDRAM as raster writes it: one array of 2048 x 1280 dwords, and per-surface address tables
// that turn (x, y, sample) into the dword address of xenos_formats/edram.h's rule in two table lookups.
// Owns: the storage and the fast addressing. Does not own: the addressing rule itself (edram.h, which the
// tables are built from and tested against) or what the bits mean (rt_pixel_codec.h).
#pragma once

#include <cstdint>
#include <vector>

#include "xenos_formats/edram.h"

namespace xs::raster {

class EdramStorage {
 public:
  static constexpr uint32_t kDwords = formats::kEdramTileCount * formats::kEdramTileDwords;
  EdramStorage() : dwords_(kDwords, 0u) {}
  uint32_t* Data() { return dwords_.data(); }
  const uint32_t* Data() const { return dwords_.data(); }

 private:
  std::vector<uint32_t> dwords_;
};

// dword(x, y, s) = (base + row[sy] + column[sx]) mod kDwords, where (sx, sy) is the sample position of
// edram.h. The rule of edram.h is separable because the tile index only wraps modulo 2048 and (tile mod 2048)
// * 1280 + inner == (tile * 1280 + inner) mod (2048 * 1280) for inner < 1280.
class SurfaceAddressing {
 public:
  SurfaceAddressing() = default;
  SurfaceAddressing(const formats::EdramSurface& surface, uint32_t height_px);

  uint32_t DwordAddress(uint32_t x_px, uint32_t y_px, uint32_t sample) const {
    const uint32_t sx = x_px * scale_x_ + ((sample >> 1) & 1u);
    const uint32_t sy = y_px * scale_y_ + (sample & 1u);
    uint32_t address = base_dwords_ + row_[sy] + column_[sx];
    while (address >= EdramStorage::kDwords) address -= EdramStorage::kDwords;
    return address;
  }
  bool Is64bpp() const { return is_64bpp_; }

  // For 1x 32bpp surfaces a 4-aligned row of 4 pixels is 4 consecutive dwords (EDRAM tiles are 80 samples
  // wide, the depth half-swap is at 40, and every base, row and column offset is a multiple of 4, so the four
  // never straddle a tile or the wrap). Returns the 4 row starts of the block at (x_px, y_px), or false when
  // the surface is not 1x 32bpp or the block is not entirely inside it.
  bool BlockRowStarts(uint32_t x_px, uint32_t y_px, uint32_t out[4]) const {
    if (scale_x_ != 1 || scale_y_ != 1 || is_64bpp_ || (x_px & 3u) != 0) return false;
    if (x_px + 4 > column_.size() || y_px + 4 > row_.size()) return false;
    for (uint32_t i = 0; i < 4; ++i) {
      uint32_t address = base_dwords_ + row_[y_px + i] + column_[x_px];
      address -= address >= EdramStorage::kDwords ? EdramStorage::kDwords : 0u;
      address -= address >= EdramStorage::kDwords ? EdramStorage::kDwords : 0u;
      out[i] = address;
    }
    return true;
  }

  // For 1x 32bpp surfaces: whether the surface is one, so that RowRun applies.
  bool RowRuns() const { return scale_x_ == 1 && scale_y_ == 1 && !is_64bpp_; }
  // For 1x 32bpp surfaces (RowRuns) and a pixel inside the surface: its dword address, and how many pixels
  // from x on along the row (x included, >= 1) lie in consecutive dwords from there (to the end of its EDRAM
  // tile row, or to the 2048-tile wrap).
  uint32_t RowRun(uint32_t x_px, uint32_t y_px, uint32_t* address) const {
    uint32_t a = base_dwords_ + row_[y_px] + column_[x_px];
    a -= a >= EdramStorage::kDwords ? EdramStorage::kDwords : 0u;
    a -= a >= EdramStorage::kDwords ? EdramStorage::kDwords : 0u;
    *address = a;
    const uint32_t to_wrap = EdramStorage::kDwords - a;
    return run_[x_px] < to_wrap ? run_[x_px] : to_wrap;
  }

  // The addresses of sample `sample` of the 4x4 block at (x_px, y_px), in the shader's lane order
  // (shader.h LaneX/LaneY). Pixels outside the surface get unspecified addresses and must not be used.
  void BlockAddresses(uint32_t x_px, uint32_t y_px, uint32_t sample, uint32_t out[16]) const {
    uint32_t rows[4], columns[4];
    const uint32_t sample_rows = static_cast<uint32_t>(row_.size()),
                   sample_columns = static_cast<uint32_t>(column_.size());
    for (uint32_t i = 0; i < 4; ++i) {
      const uint32_t sy = (y_px + i) * scale_y_ + (sample & 1u),
                     sx = (x_px + i) * scale_x_ + ((sample >> 1) & 1u);
      rows[i] = sy < sample_rows ? row_[sy] : 0u;
      columns[i] = sx < sample_columns ? column_[sx] : 0u;
    }
    for (int lane = 0; lane < 16; ++lane) {
      const int lx = ((lane >> 2) & 1) * 2 + (lane & 1), ly = ((lane >> 3) & 1) * 2 + ((lane >> 1) & 1);
      uint32_t address = base_dwords_ + rows[ly] + columns[lx];
      address -= address >= EdramStorage::kDwords ? EdramStorage::kDwords : 0u;
      address -= address >= EdramStorage::kDwords ? EdramStorage::kDwords : 0u;
      out[lane] = address;
    }
  }

 private:
  uint32_t base_dwords_ = 0;
  uint32_t scale_x_ = 1, scale_y_ = 1;
  bool is_64bpp_ = false;
  std::vector<uint32_t> row_;     // per sample row
  std::vector<uint32_t> column_;  // per sample column
  std::vector<uint32_t> run_;  // per sample column: columns from it on whose column_ values are consecutive
};

}  // namespace xs::raster
