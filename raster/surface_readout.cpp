#include "raster/surface_readout.h"

namespace xs::raster {

formats::PackedPixel SampleBits(const SurfaceImage& image, uint32_t x, uint32_t y, uint32_t s) {
  const uint32_t i = image.WordIndex(x, y, s);
  return {image.words[i], image.words_per_sample == 2 ? image.words[i + 1] : 0u};
}

std::vector<uint8_t> SurfaceBytesLittleEndian(const SurfaceImage& image) {
  std::vector<uint8_t> bytes;
  bytes.reserve(image.words.size() * 4);
  for (uint32_t word : image.words)
    for (int i = 0; i < 4; ++i) bytes.push_back(static_cast<uint8_t>(word >> (8 * i)));
  return bytes;
}

core::ImageRgba32f DecodeSamplesAveraged(const SurfaceImage& image) {
  core::ImageRgba32f out;
  out.width = static_cast<int>(image.width_px);
  out.height = static_cast<int>(image.height_px);
  out.pixels.resize(static_cast<std::size_t>(image.width_px) * image.height_px * 4);
  const float weight = 1.0f / static_cast<float>(image.samples);
  for (uint32_t y = 0; y < image.height_px; ++y) {
    for (uint32_t x = 0; x < image.width_px; ++x) {
      formats::Float4 sum = {0.0f, 0.0f, 0.0f, 0.0f};
      for (uint32_t s = 0; s < image.samples; ++s) {
        const formats::Float4 v = formats::DecodePixel(image.color_format, SampleBits(image, x, y, s));
        for (std::size_t c = 0; c < 4; ++c) sum[c] += v[c];
      }
      float* p = &out.pixels[(static_cast<std::size_t>(y) * image.width_px + x) * 4];
      for (std::size_t c = 0; c < 4; ++c) p[c] = sum[c] * weight;
    }
  }
  return out;
}

core::ImageRgba8 ToUnorm8Display(const core::ImageRgba32f& image) {
  core::ImageRgba8 out;
  out.width = image.width;
  out.height = image.height;
  out.pixels.resize(image.pixels.size());
  for (std::size_t i = 0; i < image.pixels.size(); ++i) {
    const float v = image.pixels[i];
    const float clamped = v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f;  // NaN -> 0
    out.pixels[i] = static_cast<uint8_t>(clamped * 255.0f + 0.5f);
  }
  return out;
}

}  // namespace xs::raster
