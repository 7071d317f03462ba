// The table paths of the surface read-outs against their per-texel definitions: DecodeSamplesAveraged of a
// one-sample surface of 4096+ pixels (raster/surface_readout.cpp: per-channel tables) against DecodePixel
// with the general loop's (0 + v) * 1, and DecodeResolvedImage of a k_16_16_16_16_FLOAT image of 4096+
// texels (raster/resolve.cpp: one table of every fp16 code) against XenosHalf::ToFloat, bit for bit; every
// code of every channel appears.
#include <cstdint>
#include <cstring>
#include <random>

#include <gtest/gtest.h>

#include "raster/resolve.h"
#include "raster/surface_readout.h"
#include "xenos_formats/f32_bits.h"
#include "xenos_formats/xenos_half.h"

namespace xs::raster {
namespace {

TEST(ReadoutTables, OneSampleDecodeEqualsDecodePixelForEveryFormat) {
  std::mt19937 rng(5);
  for (formats::ColorFormat format : formats::kAllColorFormats) {
    for (uint32_t w : {128u, 13u}) {  // 8192 pixels take the tables; 13 x 64 = 832 the general loop
      SurfaceImage s;
      s.color_format = format;
      s.width_px = w;
      s.height_px = 64;
      s.words_per_sample = formats::Traits(format).Is64bpp() ? 2u : 1u;
      s.words.resize(std::size_t{w} * 64 * s.words_per_sample);
      for (std::size_t i = 0; i < s.words.size(); ++i) {
        const uint32_t code = static_cast<uint32_t>(i) & 1023u;  // every 10-bit code in each field
        s.words[i] = (i & 1u)
                         ? static_cast<uint32_t>(rng())
                         : code | (code << 10) | (code << 20) | (code << 30) | (code << 24 & 0xFF000000u);
      }
      const core::ImageRgba32f image = DecodeSamplesAveraged(s);
      for (uint32_t y = 0; y < 64; ++y) {
        for (uint32_t x = 0; x < w; ++x) {
          const formats::Float4 v = formats::DecodePixel(format, SampleBits(s, x, y, 0));
          for (std::size_t c = 0; c < 4; ++c) {
            float want = 0.0f;
            want += v[c];
            want *= 1.0f;
            const float got = image.pixels[(std::size_t{y} * w + x) * 4 + c];
            ASSERT_EQ(formats::F32Bits(got), formats::F32Bits(want))
                << formats::ColorFormatName(format) << " at " << x << "," << y << " channel " << c;
          }
        }
      }
    }
  }
}

TEST(ReadoutTables, HalfResolvedImageDecodesEveryCode) {
  for (Endian128 endian : {Endian128::kNone, Endian128::k8in16, Endian128::k8in32, Endian128::k16in32}) {
    ResolvedImage image;
    image.format = CopyDestFormat::k_16_16_16_16_FLOAT;
    image.endian = endian;
    image.width_px = 256;
    image.height_px = 64;  // 16384 texels: each of the 65536 codes once in some channel
    image.words_per_texel = 2;
    for (uint32_t i = 0; i < 16384; ++i) {
      const uint32_t c0 = 4 * i, c1 = 4 * i + 1, c2 = 4 * i + 2, c3 = 4 * i + 3;
      image.words.push_back(EndianSwap32(c0 | (c1 << 16), endian));
      image.words.push_back(EndianSwap32(c2 | (c3 << 16), endian));
    }
    const core::ImageRgba32f decoded = DecodeResolvedImage(image);
    ASSERT_EQ(decoded.pixels.size(), std::size_t{16384} * 4);
    for (uint32_t code = 0; code < 65536; ++code) {
      const float want = formats::XenosHalf::FromBits(code).ToFloat();
      ASSERT_EQ(formats::F32Bits(decoded.pixels[code]), formats::F32Bits(want)) << "code " << code;
    }
  }
}

}  // namespace
}  // namespace xs::raster
