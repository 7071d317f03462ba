// The resolve's one-sample conversion as a per-channel table (resolve.cpp's fast path). Owns:
// ResolveChannelLut and which source formats it covers. Does not own: the conversion (resolve.cpp builds the
// table by running its own per-texel conversion on one channel code at a time).
//
// Why it is exact: for 8_8_8_8(_GAMMA, gamma-space averaging), 2_10_10_10(_AS_10_10_10_10) and the 7e3
// formats, each source channel decodes from its own bits alone (DecodeResolveSample), the bias multiplies
// each channel alone, the R/B swap moves whole channels, PackResolveTexel packs each destination channel
// into its own bit field and the endian swap permutes bits. So the converted words are
// f(word) = g_0(code_0) | g_1(code_1) | g_2(code_2) | g_3(code_3) with disjoint fields, and
// f(word) = f(0) ^ (f(code_0 << s_0) ^ f(0)) ^ ... ^ (f(code_3 << s_3) ^ f(0)): the table holds those
// terms. tests/raster/resolve_lut_test.cpp compares it with the step-by-step conversion.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "raster/resolve.h"

namespace xs::raster {

// Below this many texels the per-texel conversion is cheaper than building the table.
constexpr uint32_t kResolveChannelLutMinTexels = 4096;

struct ResolveChannelLut {
  DestTexelWords base{};  // f(0)
  std::array<uint32_t, 4> shift{}, mask{};
  std::array<std::vector<DestTexelWords>, 4> terms;  // terms[c][code] = f(code << shift[c]) ^ f(0)

  DestTexelWords Convert(uint32_t word) const {
    DestTexelWords out = base;
    for (int c = 0; c < 4; ++c) {
      const DestTexelWords& t = terms[c][(word >> shift[c]) & mask[c]];
      for (int w = 0; w < 4; ++w) out[w] ^= t[w];
    }
    return out;
  }
};

// The table of `convert(bits)` (one 32-bit source sample -> destination words) for `format`, or nullopt when
// the format's channels are not independent 32bpp fields of the list above.
template <typename Convert>
std::optional<ResolveChannelLut> MakeResolveChannelLut(formats::ColorFormat format, const Convert& convert) {
  std::array<uint32_t, 4> widths{};
  switch (format) {
    case formats::ColorFormat::k_8_8_8_8:
    case formats::ColorFormat::k_8_8_8_8_GAMMA:
      widths = {8, 8, 8, 8};
      break;
    case formats::ColorFormat::k_2_10_10_10:
    case formats::ColorFormat::k_2_10_10_10_AS_10_10_10_10:
    case formats::ColorFormat::k_2_10_10_10_FLOAT:
    case formats::ColorFormat::k_2_10_10_10_FLOAT_AS_16_16_16_16:
      widths = {10, 10, 10, 2};
      break;
    default:
      return std::nullopt;
  }
  ResolveChannelLut lut;
  lut.base = convert(0u);
  uint32_t shift = 0;
  for (int c = 0; c < 4; ++c) {
    lut.shift[c] = shift;
    lut.mask[c] = (1u << widths[c]) - 1u;
    lut.terms[c].resize(std::size_t{1} << widths[c]);
    for (uint32_t code = 0; code <= lut.mask[c]; ++code) {
      DestTexelWords t = convert(code << shift);
      for (int w = 0; w < 4; ++w) t[w] ^= lut.base[w];
      lut.terms[c][code] = t;
    }
    shift += widths[c];
  }
  return lut;
}

}  // namespace xs::raster
