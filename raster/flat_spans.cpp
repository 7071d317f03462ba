#include "raster/flat_spans.h"

#include <algorithm>
#include <array>

#include "raster/depth_stencil_test.h"

namespace xs::raster {
namespace {

// The blend table applied to `n` consecutive destination words (UniformBlendLut::Apply). The layouts of
// 8_8_8_8 and the 2_10_10_10 formats as compile-time shifts and masks (GCC 12 otherwise spills the variable
// shifts), any other through the table's own.
template <uint32_t S0, uint32_t S1, uint32_t S2, uint32_t S3, uint32_t M0, uint32_t M1, uint32_t M2,
          uint32_t M3>
void BlendRunFixed(const UniformBlendLut& lut, uint32_t* dst, uint32_t n) {
  const uint32_t* p0 = lut.placed[0].data();
  const uint32_t* p1 = lut.placed[1].data();
  const uint32_t* p2 = lut.placed[2].data();
  const uint32_t* p3 = lut.placed[3].data();
  for (uint32_t i = 0; i < n; ++i) {
    const uint32_t d = dst[i];
    dst[i] = p0[(d >> S0) & M0] | p1[(d >> S1) & M1] | p2[(d >> S2) & M2] | p3[(d >> S3) & M3];
  }
}

bool HasLayout(const UniformBlendLut& lut, const std::array<uint32_t, 4>& shift,
               const std::array<uint32_t, 4>& mask) {
  return lut.shift == shift && lut.mask == mask;
}

void BlendRun(const UniformBlendLut& lut, uint32_t* dst, uint32_t n) {
  if (HasLayout(lut, {0, 8, 16, 24}, {0xFF, 0xFF, 0xFF, 0xFF})) {
    BlendRunFixed<0, 8, 16, 24, 0xFF, 0xFF, 0xFF, 0xFF>(lut, dst, n);
  } else if (HasLayout(lut, {0, 10, 20, 30}, {0x3FF, 0x3FF, 0x3FF, 0x3})) {
    BlendRunFixed<0, 10, 20, 30, 0x3FF, 0x3FF, 0x3FF, 0x3>(lut, dst, n);
  } else {
    for (uint32_t i = 0; i < n; ++i) dst[i] = lut.Apply(dst[i]);
  }
}

}  // namespace

bool FlatSpansApply(const BandContext& band, const DrawRecord& draw) {
  if (!draw.uniform || band.samples != 1 || HasDepthWork(band, draw)) return false;
  const int target_count = std::min<int>(draw.color_outputs, static_cast<int>(band.targets->colors.size()));
  for (int t = 0; t < target_count; ++t) {
    const BlendState& blend = draw.state.blend[t];
    if ((blend.write_mask & 0xF) == 0) continue;
    if (!band.color_addressing[t].RowRuns()) return false;
    const bool plain = !blend.enable && (blend.write_mask & 0xF) == 0xF;
    if (!plain && !draw.uniform_lut[t]) return false;
  }
  return true;
}

void FlatSpans(const BandContext& band, const DrawRecord& draw, int32_t x0, int32_t y0, int32_t x1,
               int32_t y1) {
  uint32_t* data = band.edram;
  const int target_count = std::min<int>(draw.color_outputs, static_cast<int>(band.targets->colors.size()));
  for (int t = 0; t < target_count; ++t) {
    if ((draw.state.blend[t].write_mask & 0xF) == 0) continue;
    const SurfaceAddressing& addressing = band.color_addressing[t];
    const UniformBlendLut* lut = draw.uniform_lut[t].get();
    const uint32_t bits = draw.uniform_bits[t].lo;
    for (int32_t y = y0; y < y1; ++y) {
      const uint32_t row = static_cast<uint32_t>(y - band.band_y0);
      for (uint32_t x = static_cast<uint32_t>(x0); x < static_cast<uint32_t>(x1);) {
        uint32_t address;
        const uint32_t n =
            std::min<uint32_t>(addressing.RowRun(x, row, &address), static_cast<uint32_t>(x1) - x);
        if (lut != nullptr) {
          BlendRun(*lut, data + address, n);
        } else {
          std::fill_n(data + address, n, bits);
        }
        x += n;
      }
    }
  }
}

}  // namespace xs::raster
