// Reading a SurfaceImage (the raw packed samples a pass copies out of EDRAM, surface_image.h) for tools and
// tests: one sample's bits, the bytes `--raw` writes, and a display decode. Owns: those views. Does not own:
// resolve (resolve.h, the hardware's copy with its own averaging rules) or tone mapping.
#pragma once

#include <cstdint>
#include <vector>

#include "core/image_io.h"
#include "raster/surface_image.h"
#include "xenos_formats/rt_pixel_codec.h"

namespace xs::raster {

// The packed bits of sample s of pixel (x, y); the high dword is 0 for 32bpp formats.
formats::PackedPixel SampleBits(const SurfaceImage& image, uint32_t x, uint32_t y, uint32_t s);

// SurfaceImage::words as little-endian bytes: row-major, top row first, the samples of a pixel consecutive,
// one dword per sample for 32bpp formats and two (low first) for 64bpp — the layout of `render --raw`.
std::vector<uint8_t> SurfaceBytesLittleEndian(const SurfaceImage& image);

// Every sample decoded (DecodePixel), the samples of a pixel summed in sample order and multiplied by
// 1/samples in binary32. For display only: not the hardware's resolve average and not tone-mapped.
core::ImageRgba32f DecodeSamplesAveraged(const SurfaceImage& image);

// x255 of each channel after clamping to [0, 1] (NaN -> 0), rounded half up: the PNG rule of `render --out`.
core::ImageRgba8 ToUnorm8Display(const core::ImageRgba32f& image);

}  // namespace xs::raster
