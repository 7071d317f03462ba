// A surface copied out of EDRAM by the end of a pass (renderer.h PassOutput) or written back by a depth
// restore: the raw packed samples in target order. Owns: SurfaceImage and its layout. Does not own: reading
// or decoding it (surface_readout.h), the hardware's resolve (resolve.h) or the EDRAM layout
// (edram_storage.h).
#pragma once

#include <cstdint>
#include <vector>

#include "xenos_formats/color_format.h"

namespace xs::raster {

// A surface copied out of EDRAM: row-major, top row first, the samples of a pixel consecutive; one word per
// sample for 32bpp formats and two (low dword first) for 64bpp.
struct SurfaceImage {
  bool is_depth = false;
  formats::ColorFormat color_format = formats::ColorFormat::k_8_8_8_8;
  formats::DepthFormat depth_format = formats::DepthFormat::kD24S8;
  uint32_t width_px = 0, height_px = 0, samples = 1, words_per_sample = 1;
  std::vector<uint32_t> words;
  uint32_t WordIndex(uint32_t x, uint32_t y, uint32_t s) const {
    return ((y * width_px + x) * samples + s) * words_per_sample;
  }
};

}  // namespace xs::raster
