// A scissor made of square screen tiles: a draw with a TileMask writes only the pixels of its "on" tiles
// (after every other test), as if each on tile were its own scissor rectangle. Host-side, not a Xenos
// register: the frame uses it for per-tile light lists (a light's pass touches only the tiles its range
// reaches). Owns: the mask and the rectangles it cuts a bin into. Does not own binning or execution
// (pass_recording.cpp, predicated_tiling.cpp), which apply it pixel-exactly, so the bytes do not depend on
// the bin size or on the fast or reference path.
#pragma once

#include <cstdint>
#include <vector>

namespace xs::raster {

struct TileMask {
  int32_t tile_px = 16;              // tile edge in pixels, >= 1
  int32_t tiles_x = 0, tiles_y = 0;  // ceil(width / tile_px), ceil(height / tile_px) of the target
  std::vector<uint8_t> on;           // tiles_x * tiles_y, row-major, top row first; non-zero = drawn

  bool On(int32_t tx, int32_t ty) const { return on[static_cast<size_t>(ty) * tiles_x + tx] != 0; }
  // Whether any on tile overlaps the pixel rectangle [x0, x1) x [y0, y1) (inside the target).
  bool AnyOn(int32_t x0, int32_t y0, int32_t x1, int32_t y1) const {
    for (int32_t ty = y0 / tile_px; ty <= (y1 - 1) / tile_px; ++ty)
      for (int32_t tx = x0 / tile_px; tx <= (x1 - 1) / tile_px; ++tx)
        if (On(tx, ty)) return true;
    return false;
  }
};

struct MaskRect {
  int32_t x0, y0, x1, y1;
};

// The on part of [x0, x1) x [y0, y1) as disjoint rectangles: per tile row, runs of on tiles, clipped.
inline void MaskedRects(const TileMask& mask, int32_t x0, int32_t y0, int32_t x1, int32_t y1,
                        std::vector<MaskRect>& rects) {
  rects.clear();
  if (x0 >= x1 || y0 >= y1) return;
  const int32_t t = mask.tile_px;
  for (int32_t ty = y0 / t; ty <= (y1 - 1) / t; ++ty) {
    const int32_t ry0 = ty * t > y0 ? ty * t : y0, ry1 = (ty + 1) * t < y1 ? (ty + 1) * t : y1;
    for (int32_t tx = x0 / t; tx <= (x1 - 1) / t;) {
      if (!mask.On(tx, ty)) {
        ++tx;
        continue;
      }
      const int32_t run0 = tx;
      while (tx <= (x1 - 1) / t && mask.On(tx, ty)) ++tx;
      const int32_t rx0 = run0 * t > x0 ? run0 * t : x0, rx1 = tx * t < x1 ? tx * t : x1;
      rects.push_back({rx0, ry0, rx1, ry1});
    }
  }
}

}  // namespace xs::raster
