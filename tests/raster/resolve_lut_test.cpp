// The resolve's per-channel table (raster/resolve_channel_lut.h, taken for one-sample conversions of at least
// kResolveChannelLutMinTexels texels) against the resolve's steps applied one by one to every texel here:
// DecodeResolveSample, ExpBiasFactor, the R/B swap, PackResolveTexel, EndianSwap32. Every source format the
// table covers, every colour destination, biases, swaps, endian modes and a 4x surface's sample selects;
// every channel code appears in every channel.
#include <cstdint>
#include <random>
#include <utility>

#include <gtest/gtest.h>

#include "raster/resolve.h"
#include "raster/resolve_channel_lut.h"
#include "tests/raster/resolve_test_util.h"

namespace xs::raster {
namespace {

constexpr uint32_t kW = 96, kH = 64;  // 6144 texels: above the table's threshold
static_assert(kW * kH >= kResolveChannelLutMinTexels);

DestTexelWords Reference(formats::ColorFormat rt, uint32_t word, const ResolveParams& params,
                         const ResolveOptions& options) {
  formats::Float4 value = DecodeResolveSample(rt, {word, 0u}, options);
  const float factor = ExpBiasFactor(params.exp_bias, 1);
  for (float& v : value) v *= factor;
  if (params.swap_red_blue) std::swap(value[0], value[2]);
  DestTexelWords words = PackResolveTexel(params.dest_format, value, options.unknowns);
  for (uint32_t& w : words) w = EndianSwap32(w, params.dest_endian);
  return words;
}

TEST(ResolveChannelLut, OneSampleConversionsEqualTheStepByStepResolve) {
  const formats::ColorFormat sources[] = {
      formats::ColorFormat::k_8_8_8_8,          formats::ColorFormat::k_8_8_8_8_GAMMA,
      formats::ColorFormat::k_2_10_10_10,       formats::ColorFormat::k_2_10_10_10_AS_10_10_10_10,
      formats::ColorFormat::k_2_10_10_10_FLOAT, formats::ColorFormat::k_2_10_10_10_FLOAT_AS_16_16_16_16};
  const CopyDestFormat dests[] = {
      CopyDestFormat::k_8_8_8_8,     CopyDestFormat::k_2_10_10_10,  CopyDestFormat::k_16_16,
      CopyDestFormat::k_16_16_16_16, CopyDestFormat::k_16_16_FLOAT, CopyDestFormat::k_16_16_16_16_FLOAT,
      CopyDestFormat::k_32_FLOAT,    CopyDestFormat::k_32_32_FLOAT, CopyDestFormat::k_32_32_32_32_FLOAT};
  std::mt19937 rng(77);
  int cases = 0;
  for (formats::ColorFormat rt : sources) {
    for (CopyDestFormat dest : dests) {
      for (int variant = 0; variant < 4; ++variant) {
        const uint32_t samples = variant == 3 ? 4u : 1u;
        // Every 10-bit code in every channel (texel i holds code i % 1024 in each, rotated per channel),
        // the rest random.
        const SurfaceImage surface =
            resolve_test::MakeSurface(rt, kW, kH, samples, [&](uint32_t x, uint32_t y, uint32_t s, uint32_t) {
              const uint32_t i = y * kW + x;
              if (s != 0 || (i & 1u)) return static_cast<uint32_t>(rng());
              const uint32_t code = (i >> 1) & 1023u;
              return code | (((code + 257u) & 1023u) << 10) | (((code + 514u) & 1023u) << 20) | (code << 30) |
                     (code << 24 & 0xFF000000u);
            });
        ResolveParams params;
        params.rect = {0, 0, kW, kH};
        params.dest_format = dest;
        params.exp_bias = variant == 0 ? 0 : variant == 1 ? -5 : variant == 2 ? 31 : -32;
        params.swap_red_blue = variant == 1 || variant == 3;
        params.dest_endian = static_cast<Endian128>(variant);
        params.sample_select = variant == 3 ? CopySampleSelect::k2 : CopySampleSelect::k0;
        ResolveOptions options;
        options.bitwise_copy_when_equivalent = variant != 0;
        const core::Expected<ResolvedImage> image = Resolve(surface, params, options);
        ASSERT_TRUE(image) << image.error().message;
        const uint32_t sample = FirstSelectedSample(params.sample_select);
        const bool bitwise = options.bitwise_copy_when_equivalent && params.exp_bias == 0 &&
                             IsColorResolveFormatBitwiseEquivalent(rt, dest, false);
        if (bitwise) continue;  // not a conversion
        ++cases;
        for (uint32_t y = 0; y < kH; ++y) {
          for (uint32_t x = 0; x < kW; ++x) {
            const DestTexelWords want =
                Reference(rt, surface.words[surface.WordIndex(x, y, sample)], params, options);
            for (uint32_t w = 0; w < image->words_per_texel; ++w)
              ASSERT_EQ(image->words[image->WordIndex(x, y) + w], want[w])
                  << formats::ColorFormatName(rt) << " -> " << CopyDestFormatName(dest) << " variant "
                  << variant << " at " << x << "," << y << " word " << w;
          }
        }
      }
    }
  }
  EXPECT_GT(cases, 150);
}

TEST(ResolveChannelLut, FormatsWithoutIndependentChannelFieldsGetNoTable) {
  const auto convert = [](uint32_t bits) { return DestTexelWords{bits, 0, 0, 0}; };
  EXPECT_FALSE(MakeResolveChannelLut(formats::ColorFormat::k_16_16_FLOAT, convert));
  EXPECT_FALSE(MakeResolveChannelLut(formats::ColorFormat::k_32_FLOAT, convert));
  EXPECT_FALSE(MakeResolveChannelLut(formats::ColorFormat::k_16_16_16_16, convert));
  const std::optional<ResolveChannelLut> identity =
      MakeResolveChannelLut(formats::ColorFormat::k_2_10_10_10_FLOAT, convert);
  ASSERT_TRUE(identity);
  EXPECT_EQ(identity->Convert(0xDEADBEEFu)[0], 0xDEADBEEFu);
}

}  // namespace
}  // namespace xs::raster
