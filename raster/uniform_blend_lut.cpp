#include "raster/uniform_blend_lut.h"

namespace xs::raster {
namespace {

bool ReadsDestAlpha(BlendFactor f) {
  return f == BlendFactor::kDestAlpha || f == BlendFactor::kInvDestAlpha ||
         f == BlendFactor::kSrcAlphaSaturate;
}

}  // namespace

std::shared_ptr<const UniformBlendLut> MakeUniformBlendLut(formats::ColorFormat format,
                                                           const BlendState& blend, int color_exp_bias,
                                                           const formats::Float4& src,
                                                           const formats::Float4& constant,
                                                           const formats::XenosUnknowns& unknowns) {
  const formats::ColorFormatTraits& traits = formats::Traits(format);
  if (traits.Is64bpp() || (blend.write_mask & 0xF) == 0) return nullptr;
  if (blend.enable && (ReadsDestAlpha(blend.src_color) || ReadsDestAlpha(blend.dst_color))) return nullptr;
  auto lut = std::make_shared<UniformBlendLut>();
  int max_bits = 0;
  uint32_t covered = 0;
  for (int c = 0; c < 4; ++c) {
    const formats::ChannelLayout& ch = traits.channels[c];
    if (ch.kind == formats::ChannelKind::kNone || ch.bits == 0 || ch.bits > 10 || ch.word != 0)
      return nullptr;
    lut->channels[c] = ch;
    max_bits = ch.bits > max_bits ? ch.bits : max_bits;
    const uint32_t mask = ((1u << ch.bits) - 1u) << ch.shift;
    if ((covered & mask) != 0) return nullptr;
    covered |= mask;
    lut->table[c].resize(size_t{1} << ch.bits);
  }
  if (covered != 0xFFFFFFFFu) return nullptr;  // every bit belongs to a channel
  for (uint32_t v = 0; v < (1u << max_bits); ++v) {
    uint32_t dst = 0;
    for (int c = 0; c < 4; ++c) dst |= (v & ((1u << lut->channels[c].bits) - 1u)) << lut->channels[c].shift;
    const formats::PackedPixel out =
        OutputMergeSample(format, blend, color_exp_bias, src, {dst, 0u}, constant, unknowns);
    for (int c = 0; c < 4; ++c) {
      const uint32_t mask = (1u << lut->channels[c].bits) - 1u;
      lut->table[c][v & mask] = static_cast<uint16_t>((out.lo >> lut->channels[c].shift) & mask);
    }
  }
  for (int c = 0; c < 4; ++c) {
    lut->shift[c] = lut->channels[c].shift;
    lut->mask[c] = (1u << lut->channels[c].bits) - 1u;
    lut->placed[c].resize(lut->table[c].size());
    for (size_t v = 0; v < lut->table[c].size(); ++v)
      lut->placed[c][v] = static_cast<uint32_t>(lut->table[c][v]) << lut->shift[c];
  }
  return lut;
}

}  // namespace xs::raster
