#include "raster/surface_readout.h"

#include "xenos_formats/format_traits.h"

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

namespace {

// One-sample surfaces of a 32bpp format whose channels are fields of at most 10 bits (8_8_8_8, 2_10_10_10,
// 7e3, ...): DecodePixel reads each channel from its own field, so each output value is a function of one
// field's code; tabulated per channel by the same expression as the general loop below ((0 + v) * 1).
bool DecodeOneSampleByTable(const SurfaceImage& image, core::ImageRgba32f& out) {
  constexpr std::size_t kMinPixels = 4096;  // below this the tables cost more than they save
  const std::size_t pixels = static_cast<std::size_t>(image.width_px) * image.height_px;
  if (image.samples != 1 || image.words_per_sample != 1 || pixels < kMinPixels) return false;
  const formats::ColorFormatTraits& traits = formats::Traits(image.color_format);
  for (const formats::ChannelLayout& c : traits.channels)
    if (c.kind != formats::ChannelKind::kNone && (c.word != 0 || c.bits > 10)) return false;
  std::vector<float> table[4];
  uint32_t shift[4], mask[4];
  for (std::size_t c = 0; c < 4; ++c) {
    const formats::ChannelLayout& ch = traits.channels[c];
    shift[c] = ch.kind == formats::ChannelKind::kNone ? 0u : ch.shift;
    mask[c] = ch.kind == formats::ChannelKind::kNone ? 0u : formats::ChannelMask(ch.bits);
    table[c].resize(std::size_t{mask[c]} + 1);
    for (uint32_t code = 0; code <= mask[c]; ++code) {
      float sum = 0.0f;
      sum += formats::DecodePixel(image.color_format, {code << shift[c], 0u})[c];
      table[c][code] = sum * 1.0f;
    }
  }
  float* p = out.pixels.data();
  for (std::size_t i = 0; i < pixels; ++i, p += 4) {
    const uint32_t word = image.words[i];
    for (std::size_t c = 0; c < 4; ++c) p[c] = table[c][(word >> shift[c]) & mask[c]];
  }
  return true;
}

}  // namespace

core::ImageRgba32f DecodeSamplesAveraged(const SurfaceImage& image) {
  core::ImageRgba32f out;
  out.width = static_cast<int>(image.width_px);
  out.height = static_cast<int>(image.height_px);
  out.pixels.resize(static_cast<std::size_t>(image.width_px) * image.height_px * 4);
  if (DecodeOneSampleByTable(image, out)) return out;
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
