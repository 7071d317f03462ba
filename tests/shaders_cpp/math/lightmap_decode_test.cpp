// Light-map texel layouts, evaluation and the bpp16_luvw decode (shaders_cpp/math/lightmap_decode.h):
// docs/evidence/halo3.md §9 row 22, the shipped layout against the 9-coefficient one for a directional light,
// and the compressed path through raster's texture unit (filter the DXT5 texels, then decode).
#include "shaders_cpp/math/lightmap_decode.h"

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "sh_test_util.h"
#include "shaders_cpp/math/sh_dominant_light.h"

namespace xs::shaders {
namespace {

using sh_test::kPi;
using sh_test::RandomDirection;

// --- Row 22
// ------------------------------------------------------------------------------------------------

TEST(LightmapDecode, ResearchRow22) {
  const glm::dvec4 a(0.5, 0.75, 0.25, 0.5);
  const glm::dvec4 b(0.5, 0.5, 0.5, 0.8);
  EXPECT_NEAR(LuvwLuminance(a.a, b.a, 4.0), 1.6, 1e-12);
  const glm::dvec3 chroma = LuvwSignedChroma(glm::dvec3(a), glm::dvec3(b));
  EXPECT_EQ(chroma, glm::dvec3(0.0, 0.5, -0.5));  // sums and doublings of dyadic values: exact
  const glm::dvec3 c = DecodeLuvw(a, b, 4.0);
  EXPECT_NEAR(c.r, 0.0, 1e-12);
  EXPECT_NEAR(c.g, 0.8, 1e-12);
  EXPECT_NEAR(c.b, -0.8, 1e-12);

  const glm::vec3 cf = DecodeLuvw(glm::vec4(a), glm::vec4(b), 4.0f);
  EXPECT_EQ(cf.r, 0.0f);
  EXPECT_NEAR(cf.g, 0.8f, 1e-6f);
  EXPECT_NEAR(cf.b, -0.8f, 1e-6f);
}

TEST(LightmapDecode, RangeOfTheDecode) {
  // Chroma in [−2, 2] per channel, so the coefficient is in [−2L, 2L]; L in [0, r].
  const glm::dvec4 zero(0, 0, 0, 1), one(1, 1, 1, 1);
  EXPECT_EQ(DecodeLuvw(zero, zero, 3.0), glm::dvec3(-6.0));
  EXPECT_EQ(DecodeLuvw(one, one, 3.0), glm::dvec3(6.0));
  EXPECT_EQ(DecodeLuvw(glm::dvec4(0.5, 0.5, 0.5, 1), glm::dvec4(0.5, 0.5, 0.5, 1), 3.0), glm::dvec3(0.0));
}

// --- Layouts and evaluation
// ------------------------------------------------------------------------------------------------

TEST(LightmapTexel, Sh9ExitRadianceIsIrradianceOverPi) {
  std::mt19937_64 rng(22);
  LightmapTexelSh9 texel;
  texel.coefficients = sh_test::RandomRgb(rng);
  for (int k = 0; k < 20; ++k) {
    const glm::dvec3 n = RandomDirection(rng);
    const glm::dvec3 expected = IrradianceZonal(texel.coefficients, n) / kPi;
    const glm::dvec3 actual = LightmapExitRadiance(texel, n);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(actual[c], expected[c], 1e-12);
  }
}

TEST(LightmapTexel, ShippedLayoutOfOneDirectionalLight) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const glm::dvec3 d = RandomDirection(rng);
    const glm::dvec3 colour(1.7, 0.9, 0.35);
    LightmapTexelSh9 full;
    full.coefficients = ShProjectDirectionalLight(d, colour);
    const LightmapTexelLinearDominant shipped = LightmapTexelLinearDominantFromSh9(full);
    const glm::dvec3 derived = LightmapDominantDirection(shipped);
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(derived[c], d[c], 1e-12);
      EXPECT_NEAR(shipped.dominant_intensity[c], colour[c], 1e-12);
    }
    for (int k = 0; k < 50; ++k) {
      const glm::dvec3 n = RandomDirection(rng);
      const double cosine = std::fmax(glm::dot(n, d), 0.0);
      const glm::dvec3 sh9 = LightmapExitRadiance(full, n);
      const glm::dvec3 quadratic = LightmapExitRadiance(shipped, n, DominantLightAddBack::kShQuadratic);
      const glm::dvec3 exact = LightmapExitRadiance(shipped, n, DominantLightAddBack::kClampedCosine);
      const glm::dvec3 halo = LightmapExitRadiance(shipped, n, DominantLightAddBack::kHalo);
      for (int c = 0; c < 3; ++c) {
        // The shipped layout reproduces the 9-coefficient irradiance when its add-back is the SH one ...
        EXPECT_NEAR(quadratic[c], sh9[c], 1e-5);
        // ... and the exact clamped cosine (which the 9 coefficients only approximate) with the talk's
        // add-back
        EXPECT_NEAR(exact[c], colour[c] * cosine / kPi, 1e-12);
        // Halo's 0.281 scale; the residual of its 7-digit constants is below 1e-7.
        EXPECT_NEAR(halo[c], 0.281 * cosine * colour[c], 1e-6);
      }
    }
  }
}

TEST(LightmapTexel, ShippedLayoutOfAmbientPlusDirectionalLight) {
  // Constant ambient has no band 1, so the derived direction is still the light's and the stored intensity is
  // the light's colour: the split is exact and the SH add-back gives the 9-coefficient irradiance.
  std::mt19937_64 rng(8);
  const glm::dvec3 ambient(0.3, 0.45, 0.6);  // constant radiance
  for (int trial = 0; trial < 10; ++trial) {
    const glm::dvec3 d = RandomDirection(rng);
    const glm::dvec3 colour(2.0, 1.5, 0.5);
    LightmapTexelSh9 full;
    full.coefficients = ShProjectDirectionalLight(d, colour);
    full.coefficients[0] += ambient * (2.0 * std::sqrt(kPi));
    LightmapTexelLinearDominant shipped;
    shipped.linear = ShLinearPart(full.coefficients);
    shipped.dominant_intensity = colour;
    for (int k = 0; k < 50; ++k) {
      const glm::dvec3 n = RandomDirection(rng);
      const glm::dvec3 sh9 = LightmapExitRadiance(full, n);
      const glm::dvec3 quadratic = LightmapExitRadiance(shipped, n, DominantLightAddBack::kShQuadratic);
      const glm::dvec3 exact = LightmapExitRadiance(shipped, n, DominantLightAddBack::kClampedCosine);
      const double cosine = std::fmax(glm::dot(n, d), 0.0);
      for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(quadratic[c], sh9[c], 1e-5);
        EXPECT_NEAR(exact[c], ambient[c] + colour[c] * cosine / kPi, 1e-12);
      }
    }
  }
}

TEST(LightmapTexel, ShippedLayoutInFloat) {
  std::mt19937_64 rng(9);
  for (int trial = 0; trial < 10; ++trial) {
    const glm::vec3 d(RandomDirection(rng));
    const glm::vec3 colour(1.25f, 0.5f, 0.75f);
    LightmapTexelSh9f full;
    full.coefficients = ShProjectDirectionalLight(glm::normalize(d), colour);
    const LightmapTexelLinearDominantf shipped = LightmapTexelLinearDominantFromSh9(full);
    for (int k = 0; k < 20; ++k) {
      const glm::vec3 n(RandomDirection(rng));
      const glm::vec3 sh9 = LightmapExitRadiance(full, n);
      const glm::vec3 quadratic = LightmapExitRadiance(shipped, n, DominantLightAddBack::kShQuadratic);
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(quadratic[c], sh9[c], 1e-5f);
    }
  }
}

TEST(LightmapTexel, HaloAddBackIsHalosFunction) {
  std::mt19937_64 rng(10);
  LightmapTexelLinearDominant texel;
  texel.linear = ShLinearPart(sh_test::RandomRgb(rng));
  texel.dominant_intensity = {0.4, 0.7, 0.2};
  const glm::dvec3 d = DominantLightDirection(texel.linear);
  for (int k = 0; k < 20; ++k) {
    const glm::dvec3 n = RandomDirection(rng);
    EXPECT_EQ(LightmapExitRadiance(texel, n),
              HaloLinearShWithDominantLightExitRadiance(texel.linear, d, texel.dominant_intensity, n));
  }
}

// --- Compressed path through the texture unit
// ------------------------------------------------------------------------------------------------

raster::Texture RandomDxt5Texture(uint32_t size_px, uint32_t seed) {
  std::mt19937 rng(seed);
  raster::TextureLevel level;
  level.width_px = size_px;
  level.height_px = size_px;
  level.bytes.resize(std::size_t{size_px / 4} * (size_px / 4) * 16);
  for (uint8_t& byte : level.bytes) byte = static_cast<uint8_t>(rng() & 0xFFu);
  std::vector<raster::TextureLevel> levels;
  levels.push_back(std::move(level));
  return raster::MakeTexture2DFromLevels(raster::TextureFormat::k_DXT4_5, std::move(levels));
}

raster::SamplerState Bilinear() {
  raster::SamplerState s;
  s.mag_filter = raster::TextureFilter::kLinear;
  s.min_filter = raster::TextureFilter::kLinear;
  s.address_u = raster::AddressMode::kClampToEdge;
  s.address_v = raster::AddressMode::kClampToEdge;
  return s;
}

glm::vec4 Texel(const raster::Texture& t, uint32_t x, uint32_t y) {
  const std::array<float, 4> v = raster::FetchTexel(t, 0, 0, x, y, false);
  return {v[0], v[1], v[2], v[3]};
}

TEST(LightmapCompressed, TexelCentresDecodeTheDxt5Texels) {
  const raster::Texture a = RandomDxt5Texture(8, 1), b = RandomDxt5Texture(8, 2);
  for (uint32_t y = 0; y < 8; ++y) {
    for (uint32_t x = 0; x < 8; ++x) {
      const float u = (static_cast<float>(x) + 0.5f) / 8.0f, v = (static_cast<float>(y) + 0.5f) / 8.0f;
      const glm::vec3 sampled = SampleLuvwCoefficient(a, b, Bilinear(), u, v, 0.0f, 2.5f);
      EXPECT_EQ(sampled, DecodeLuvw(Texel(a, x, y), Texel(b, x, y), 2.5f)) << x << "," << y;
    }
  }
}

TEST(LightmapCompressed, FiltersTheTexelsThenDecodes) {
  const raster::Texture a = RandomDxt5Texture(8, 3), b = RandomDxt5Texture(8, 4);
  // Halfway between texels (2, 5) and (3, 5): the filter averages A and B, and the decode multiplies the
  // averaged alphas, which is not the average of the decoded coefficients.
  const float u = 3.0f / 8.0f, v = 5.5f / 8.0f;
  const glm::vec4 a0 = Texel(a, 2, 5), a1 = Texel(a, 3, 5), b0 = Texel(b, 2, 5), b1 = Texel(b, 3, 5);
  const glm::vec4 a_mid = a0 + (a1 - a0) * 0.5f, b_mid = b0 + (b1 - b0) * 0.5f;  // raster's filter form
  const glm::vec3 sampled = SampleLuvwCoefficient(a, b, Bilinear(), u, v, 0.0f, 3.0f);
  EXPECT_EQ(sampled, DecodeLuvw(a_mid, b_mid, 3.0f));

  // The other order, for the record: identical only when the alphas are constant across the footprint.
  const glm::vec3 decoded_then_filtered = (DecodeLuvw(a0, b0, 3.0f) + DecodeLuvw(a1, b1, 3.0f)) * 0.5f;
  const double expected_gap_luminance = 3.0 * (a1.a - a0.a) * (b1.a - b0.a) / 4.0;
  if (std::fabs(expected_gap_luminance) > 1e-3) {
    EXPECT_GT(glm::length(sampled - decoded_then_filtered), 1e-5f);
  }
}

TEST(LightmapCompressed, ShippedMapSamplesAllTenSlices) {
  std::vector<raster::Texture> slices;
  for (uint32_t i = 0; i < 10; ++i) slices.push_back(RandomDxt5Texture(8, 100 + i));
  CompressedLightmapLinearDominant map;
  for (std::size_t k = 0; k < 4; ++k) {
    map.linear_a[k] = &slices[2 * k];
    map.linear_b[k] = &slices[2 * k + 1];
  }
  map.intensity_a = &slices[8];
  map.intensity_b = &slices[9];
  map.range = {4.0f, 2.0f, 2.0f, 2.0f, 8.0f};
  const float u = 0.37f, v = 0.61f;
  const LightmapTexelLinearDominantf texel = SampleLightmapLinearDominant(map, Bilinear(), u, v, 0.0f);
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(texel.linear[k],
              SampleLuvwCoefficient(slices[2 * k], slices[2 * k + 1], Bilinear(), u, v, 0.0f, map.range[k]));
  }
  EXPECT_EQ(texel.dominant_intensity,
            SampleLuvwCoefficient(slices[8], slices[9], Bilinear(), u, v, 0.0f, 8.0f));
  // The decoded texel evaluates like any other shipped texel.
  const glm::vec3 radiance = LightmapExitRadiance(texel, glm::vec3(0, 0, 1));
  for (int c = 0; c < 3; ++c) EXPECT_TRUE(std::isfinite(radiance[c]));
}

}  // namespace
}  // namespace xs::shaders

namespace xs::shaders {
namespace {

TEST(LightmapEncode, UnquantisedRoundTripIsExactUpToRounding) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> value(-3.0, 3.0);
  for (int trial = 0; trial < 1000; ++trial) {
    const glm::dvec3 c(value(rng), value(rng), value(rng));
    const LuvwTexelPairT<double> pair = EncodeLuvw(c, 2.0, false);
    const glm::dvec3 decoded = DecodeLuvw(pair.a, pair.b, 2.0);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(decoded[k], c[k], 1e-12);
  }
  // Row 22's coefficient and the zero vector.
  const glm::dvec3 row22(0.0, 0.8, -0.8);
  const LuvwTexelPairT<double> pair = EncodeLuvw(row22, 4.0, false);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(DecodeLuvw(pair.a, pair.b, 4.0)[k], row22[k], 1e-12);
  const LuvwTexelPairT<double> zero = EncodeLuvw(glm::dvec3(0.0), 4.0, false);
  EXPECT_EQ(DecodeLuvw(zero.a, zero.b, 4.0), glm::dvec3(0.0));
}

// Half the widest gap between neighbouring decoded endpoint values of `bits` bits.
double HalfEndpointGap(int bits) {
  double widest = 0.0;
  const uint32_t max_code = (1u << bits) - 1u;
  for (uint32_t v = 0; v < max_code; ++v) {
    const uint32_t lo = bits == 5 ? formats::Expand5To8(v) : formats::Expand6To8(v);
    const uint32_t hi = bits == 5 ? formats::Expand5To8(v + 1) : formats::Expand6To8(v + 1);
    widest = std::fmax(widest, (hi - lo) / 255.0);
  }
  return widest / 2.0;
}

bool OnEndpointGrid(double value, int bits) {
  for (uint32_t v = 0; v < (1u << bits); ++v) {
    const uint32_t c8 = bits == 5 ? formats::Expand5To8(v) : (bits == 6 ? formats::Expand6To8(v) : v);
    if (value == c8 / 255.0) return true;
  }
  return false;
}

TEST(LightmapEncode, QuantisedRoundTripErrorBound) {
  // Error of one channel: 2L·|Δu| + |2u − 2|·|ΔL| <= max|c|·(|Δu| + |ΔL|/L), with |Δu| <= half the widest
  // gap of the 5- or 6-bit endpoint values (B cancels A's error) and |ΔL| <= r·A.a/(2·255) (B.a's).
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> value(-3.0, 3.0);
  const double range = 2.0;
  const int bits[3] = {5, 6, 5};
  double worst_relative = 0.0;
  for (int trial = 0; trial < 5000; ++trial) {
    const glm::dvec3 c(value(rng), value(rng), value(rng));
    const double max_c = std::fmax(std::fmax(std::fabs(c.r), std::fabs(c.g)), std::fabs(c.b));
    if (max_c < 0.04) continue;  // L/r >= 0.01: sqrt(L/r) >= 0.1
    const LuvwTexelPairT<double> pair = EncodeLuvw(c, range, true);
    for (int k = 0; k < 4; ++k) {
      const int b = k == 3 ? 8 : bits[k];
      EXPECT_TRUE(OnEndpointGrid(pair.a[k], b)) << pair.a[k];
      EXPECT_TRUE(OnEndpointGrid(pair.b[k], b)) << pair.b[k];
    }
    const double l = max_c / 2.0;
    const double bound_luminance = range * pair.a.a / (2.0 * 255.0) / l;
    const glm::dvec3 decoded = DecodeLuvw(pair.a, pair.b, range);
    for (int k = 0; k < 3; ++k) {
      const double error = std::fabs(decoded[k] - c[k]);
      EXPECT_LE(error, max_c * (HalfEndpointGap(bits[k]) + bound_luminance) * (1.0 + 1e-9) + 1e-12)
          << trial << " " << k;
      worst_relative = std::fmax(worst_relative, error / max_c);
    }
  }
  EXPECT_LT(worst_relative, 0.05);
}

}  // namespace
}  // namespace xs::shaders
