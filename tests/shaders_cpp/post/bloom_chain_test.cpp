// The bloom image chain (bloom_chain.h): the 4x4 curve downsample (curve of the block mean, edge blocks
// clamped), the 2x2 box, the 11-tap binomial blur (exact C(10,i) C(10,j) / 2^20 impulse response, unit gain,
// edge clamping in closed form) and BloomChain (constant in -> constant out, strength linear, levels clamped,
// odd sizes) against an independent double-precision implementation of the documented algorithm, and its
// upsample bit for bit against the per-pixel binary32 form.
#include "shaders_cpp/post/bloom_chain.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace xs::shaders {
namespace {

RgbImage Constant(int width, int height, const glm::vec3& value) {
  RgbImage image;
  image.width = width;
  image.height = height;
  image.rgb.assign(static_cast<size_t>(width) * static_cast<size_t>(height), value);
  return image;
}

glm::vec3& Texel(RgbImage& image, int x, int y) {
  return image.rgb[static_cast<size_t>(y) * static_cast<size_t>(image.width) + static_cast<size_t>(x)];
}

constexpr std::array<double, 11> kBinomial = {1, 10, 45, 120, 210, 252, 210, 120, 45, 10, 1};  // C(10, i)

// --- The blur ----------------------------------------------------------------------------------------------

TEST(BloomBlur, ImpulseResponseIsTheExactBinomialKernelWithUnitTotal) {
  constexpr int kSize = 31, kC = 15;
  RgbImage image = Constant(kSize, kSize, glm::vec3(0.0f));
  Texel(image, kC, kC) = glm::vec3(1.0f, 2.0f, 0.5f);
  const RgbImage out = BinomialBlur11(image);
  ASSERT_EQ(out.width, kSize);
  ASSERT_EQ(out.height, kSize);
  double total = 0.0;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const int dx = x - kC, dy = y - kC;
      const double w =
          std::abs(dx) <= 5 && std::abs(dy) <= 5
              ? kBinomial[static_cast<size_t>(dx + 5)] * kBinomial[static_cast<size_t>(dy + 5)] / 1048576.0
              : 0.0;
      // Products of dyadic weights: exact in binary32.
      EXPECT_EQ(out.At(x, y).x, static_cast<float>(w)) << x << "," << y;
      EXPECT_EQ(out.At(x, y).y, static_cast<float>(2.0 * w)) << x << "," << y;
      EXPECT_EQ(out.At(x, y).z, static_cast<float>(0.5 * w)) << x << "," << y;
      total += out.At(x, y).x;
    }
  EXPECT_EQ(total, 1.0);
}

TEST(BloomBlur, ConstantImagesAreUnchanged) {
  // The taps sum to 1024/1024 exactly in binary32 (every partial sum is a multiple of 2^-10 below 2).
  float sum = 0.0f;
  for (double w : kBinomial) sum += static_cast<float>(w) / 1024.0f;
  EXPECT_EQ(sum, 1.0f);
  // Dyadic values: every product and partial sum is exact, so the blur returns the constant bit for bit,
  // edges included (clamped taps read the same constant).
  for (const glm::vec3 value :
       {glm::vec3(1.0f), glm::vec3(0.75f, 3.0f, 1536.0f), glm::vec3(0.0f, 2e-3f, 1e6f)}) {
    for (const auto& [w, h] : {std::pair{13, 7}, std::pair{1, 1}, std::pair{5, 3}, std::pair{2, 17}}) {
      const RgbImage out = BinomialBlur11(Constant(w, h, value));
      ASSERT_EQ(out.rgb.size(), static_cast<size_t>(w) * static_cast<size_t>(h));
      if (value.y == 2e-3f) {
        // 2e-3 and 1e6 are not dyadic: products round, but the result stays within an ulp or two.
        for (const glm::vec3& v : out.rgb) {
          EXPECT_NEAR(v.y, value.y, 4e-7f * value.y);
          EXPECT_NEAR(v.z, value.z, 4e-7f * value.z);
        }
        continue;
      }
      for (const glm::vec3& v : out.rgb) EXPECT_EQ(v, value) << w << "x" << h;
    }
  }
}

// At an edge the taps beyond the image read the edge texel: the weight at the edge is the sum of the taps
// that land there, e.g. (1 + 10 + 45 + 120 + 210 + 252) / 1024 at x = 0 for an impulse at x = 0.
TEST(BloomBlur, EdgeTapsClampToTheEdgeTexel) {
  constexpr int kW = 20, kH = 16;
  RgbImage image = Constant(kW, kH, glm::vec3(0.0f));
  Texel(image, 0, kH - 1) = glm::vec3(1.0f);  // bottom-left corner
  const RgbImage out = BinomialBlur11(image);
  const auto weight_into = [](int x, int target, int size) {  // taps of output x that read texel `target`
    double w = 0.0;
    for (int i = 0; i < 11; ++i)
      if (std::clamp(x + i - 5, 0, size - 1) == target) w += kBinomial[static_cast<size_t>(i)] / 1024.0;
    return w;
  };
  EXPECT_EQ(weight_into(0, 0, kW), 638.0 / 1024.0);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const double expected = weight_into(x, 0, kW) * weight_into(y, kH - 1, kH);
      EXPECT_EQ(out.At(x, y).x, static_cast<float>(expected)) << x << "," << y;
    }
}

// --- The downsamples ---------------------------------------------------------------------------------------

TEST(BloomDownsample, CurveOfTheBlockMean) {
  const BloomCurve curve{};  // T = 1, k = 0.1
  // Above the threshold: the curve of the constant, exactly (the 16-term mean of a dyadic value is exact).
  for (const glm::vec3 c : {glm::vec3(4.0f), glm::vec3(2.0f, 8.0f, 0.5f), glm::vec3(0.5f)}) {
    const RgbImage out = DownsampleBloom4x4(Constant(16, 8, c), curve);
    ASSERT_EQ(out.width, 4);
    ASSERT_EQ(out.height, 2);
    for (const glm::vec3& v : out.rgb) EXPECT_EQ(v, ApplyBloomCurve(c, curve));
  }
  // Below the threshold with no inherent bloom: nothing.
  const BloomCurve no_inherent{1.0f, 0.0f, {}};
  for (const glm::vec3& v :
       DownsampleBloom4x4(Constant(12, 12, glm::vec3(0.9f, 0.5f, 0.99f)), no_inherent).rgb)
    EXPECT_EQ(v, glm::vec3(0.0f));
  // With inherent bloom k below the knee: k C.
  for (const glm::vec3& v : DownsampleBloom4x4(Constant(12, 12, glm::vec3(0.5f)), curve).rgb) {
    EXPECT_EQ(v, ApplyBloomCurve(glm::vec3(0.5f), curve));
    EXPECT_NEAR(v.x, 0.05f, 1e-8f);
  }
  // The curve is applied to the mean, not averaged: one texel of 16 in a black block gives curve(1) = 0.1,
  // where the mean of the curves would be curve(16) / 16 = 15/16.
  RgbImage block = Constant(4, 4, glm::vec3(0.0f));
  Texel(block, 2, 1) = glm::vec3(16.0f);
  const RgbImage one = DownsampleBloom4x4(block, curve);
  ASSERT_EQ(one.rgb.size(), 1u);
  EXPECT_EQ(one.rgb[0], ApplyBloomCurve(glm::vec3(1.0f), curve));
  EXPECT_NEAR(one.rgb[0].x, 0.1f, 1e-7f);
}

TEST(BloomDownsample, OddSizesClampTheirEdgeBlocks) {
  // 5 x 3: the 4x4 downsample is 2 x 1; the right block repeats column 4, both repeat row 2.
  RgbImage image = Constant(5, 3, glm::vec3(0.0f));
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 5; ++x) Texel(image, x, y) = glm::vec3(static_cast<float>(x + 8 * y));
  const BloomCurve identity{0.0f, 0.0f, {}};  // T = 0, k = 0: max(0, I - 0) / I = 1, bloom = C
  const RgbImage down = DownsampleBloom4x4(image, identity);
  ASSERT_EQ(down.width, 2);
  ASSERT_EQ(down.height, 1);
  const auto clamped_mean = [&](int bx, int by, int block) {
    double sum = 0.0;
    for (int j = 0; j < block; ++j)
      for (int i = 0; i < block; ++i)
        sum +=
            image.At(std::min(bx * block + i, image.width - 1), std::min(by * block + j, image.height - 1)).x;
    return sum / (block * block);
  };
  EXPECT_FLOAT_EQ(down.At(0, 0).x, static_cast<float>(clamped_mean(0, 0, 4)));
  EXPECT_FLOAT_EQ(down.At(1, 0).x, static_cast<float>(clamped_mean(1, 0, 4)));
  EXPECT_EQ(down.At(1, 0).x, 14.0f);  // column 4 (= 4) plus rows 0, 1, 2, 2 (mean 8 x 1.25)
  // The 2x2 box: 5 x 3 -> 3 x 2, edge pixels averaged with themselves.
  const RgbImage half = Downsample2x2(image);
  ASSERT_EQ(half.width, 3);
  ASSERT_EQ(half.height, 2);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 3; ++x)
      EXPECT_EQ(half.At(x, y).x, static_cast<float>(clamped_mean(x, y, 2))) << x << "," << y;
  EXPECT_EQ(half.At(2, 1).x, 20.0f);  // texel (4, 2) alone
  // 1 x 1 stays 1 x 1 through both.
  const RgbImage single = Constant(1, 1, glm::vec3(3.0f));
  EXPECT_EQ(Downsample2x2(single).rgb, single.rgb);
  EXPECT_EQ(DownsampleBloom4x4(single, identity).rgb, single.rgb);
}

// --- The chain ---------------------------------------------------------------------------------------------

// The documented algorithm in double precision, written independently: 4x4 clamped mean + curve, 2x2 clamped
// means, separable clamped binomial blur, bilinear upsample at the full-size pixel centre, mean over levels.
struct RefImage {
  int w = 0, h = 0;
  std::vector<glm::dvec3> p;
  glm::dvec3 At(int x, int y) const {
    return p[static_cast<size_t>(std::clamp(y, 0, h - 1) * w + std::clamp(x, 0, w - 1))];
  }
};

RefImage RefDown(const RefImage& in, int block, const BloomCurve* curve) {
  RefImage out{std::max(1, (in.w + block - 1) / block), std::max(1, (in.h + block - 1) / block), {}};
  for (int y = 0; y < out.h; ++y)
    for (int x = 0; x < out.w; ++x) {
      glm::dvec3 sum(0.0);
      for (int j = 0; j < block; ++j)
        for (int i = 0; i < block; ++i)
          sum += in.At(std::min(x * block + i, in.w - 1), std::min(y * block + j, in.h - 1));
      glm::dvec3 mean = sum / static_cast<double>(block * block);
      if (curve) {
        const glm::dvec3 wts(curve->intensity.weights);
        const double i = glm::dot(mean, wts);
        const double scale = i > 0.0 ? std::max(curve->inherent_bloom * i, i - curve->threshold) / i : 0.0;
        mean *= scale;
      }
      out.p.push_back(mean);
    }
  return out;
}

RefImage RefBlur(const RefImage& in) {
  RefImage tmp{in.w, in.h, {}}, out{in.w, in.h, {}};
  for (int y = 0; y < in.h; ++y)
    for (int x = 0; x < in.w; ++x) {
      glm::dvec3 s(0.0);
      for (int k = -5; k <= 5; ++k) s += in.At(x + k, y) * (kBinomial[static_cast<size_t>(k + 5)] / 1024.0);
      tmp.p.push_back(s);
    }
  for (int y = 0; y < in.h; ++y)
    for (int x = 0; x < in.w; ++x) {
      glm::dvec3 s(0.0);
      for (int k = -5; k <= 5; ++k) s += tmp.At(x, y + k) * (kBinomial[static_cast<size_t>(k + 5)] / 1024.0);
      out.p.push_back(s);
    }
  return out;
}

glm::dvec3 RefBilinear(const RefImage& in, double u, double v) {
  const double x = u * in.w - 0.5, y = v * in.h - 0.5;
  const double fx0 = std::floor(x), fy0 = std::floor(y);
  const int x0 = static_cast<int>(fx0), y0 = static_cast<int>(fy0);
  const double fx = x - fx0, fy = y - fy0;
  return (in.At(x0, y0) * (1 - fx) + in.At(x0 + 1, y0) * fx) * (1 - fy) +
         (in.At(x0, y0 + 1) * (1 - fx) + in.At(x0 + 1, y0 + 1) * fx) * fy;
}

std::vector<glm::dvec3> RefChain(const RgbImage& hdr, const BloomChainParams& params) {
  RefImage level{hdr.width, hdr.height, {}};
  for (const glm::vec3& v : hdr.rgb) level.p.emplace_back(v);
  level = RefDown(level, 4, &params.curve);
  std::vector<RefImage> blurred;
  for (int k = 0; k < params.levels; ++k) {
    if (k > 0) level = RefDown(level, 2, nullptr);
    blurred.push_back(RefBlur(level));
  }
  std::vector<glm::dvec3> out;
  for (int y = 0; y < hdr.height; ++y)
    for (int x = 0; x < hdr.width; ++x) {
      glm::dvec3 sum(0.0);
      for (const RefImage& b : blurred) sum += RefBilinear(b, (x + 0.5) / hdr.width, (y + 0.5) / hdr.height);
      out.push_back(sum * (static_cast<double>(params.strength) / params.levels));
    }
  return out;
}

RgbImage RandomHdr(int width, int height, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u01(0.0f, 1.0f);
  RgbImage image = Constant(width, height, glm::vec3(0.0f));
  for (glm::vec3& v : image.rgb) {
    v = glm::vec3(u01(rng), u01(rng), u01(rng)) * 0.8f;
    if (u01(rng) < 0.08f) v *= 40.0f;  // hot texels above the threshold
  }
  return image;
}

TEST(BloomChainTest, MatchesADoublePrecisionReference) {
  for (const auto& [w, h] :
       {std::pair{64, 32}, std::pair{37, 23}, std::pair{5, 3}, std::pair{1, 1}, std::pair{200, 9}}) {
    const RgbImage hdr = RandomHdr(w, h, static_cast<uint32_t>(w * 131 + h));
    for (int levels = 1; levels <= 6; ++levels) {
      BloomChainParams params;
      params.levels = levels;
      params.strength = 1.5f;
      params.curve.threshold = 0.9f;
      params.curve.inherent_bloom = 0.05f;
      const RgbImage got = BloomChain(hdr, params);
      ASSERT_EQ(got.width, w);
      ASSERT_EQ(got.height, h);
      const std::vector<glm::dvec3> expected = RefChain(hdr, params);
      double peak = 0.0, worst = 0.0;
      for (const glm::dvec3& e : expected) peak = std::max({peak, e.x, e.y, e.z});
      for (size_t i = 0; i < expected.size(); ++i)
        for (int c = 0; c < 3; ++c) worst = std::max(worst, std::fabs(got.rgb[i][c] - expected[i][c]));
      EXPECT_GT(peak, 0.0);
      EXPECT_LE(worst, 2e-6 * peak) << w << "x" << h << " levels " << levels << " peak " << peak;
    }
  }
}

// The upsample written per pixel as the header specifies it, in binary32 (bilinear tap per level at the pixel
// centre, summed in level order, times strength / levels): BloomChain must give these bits exactly.
glm::vec3 LiteralTap(const RgbImage& image, double u, double v) {
  const double x = u * image.width - 0.5, y = v * image.height - 0.5;
  const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
  const float fx = static_cast<float>(x - x0), fy = static_cast<float>(y - y0);
  auto texel = [&](int xi, int yi) {
    return image.At(std::clamp(xi, 0, image.width - 1), std::clamp(yi, 0, image.height - 1));
  };
  const glm::vec3 top = texel(x0, y0) * (1.0f - fx) + texel(x0 + 1, y0) * fx;
  const glm::vec3 bottom = texel(x0, y0 + 1) * (1.0f - fx) + texel(x0 + 1, y0 + 1) * fx;
  return top * (1.0f - fy) + bottom * fy;
}

TEST(BloomChainTest, UpsampleHasTheBitsOfThePerPixelBilinearForm) {
  for (const auto& [w, h] : {std::pair{64, 32}, std::pair{37, 23}, std::pair{5, 3}, std::pair{1, 1}}) {
    RgbImage hdr = RandomHdr(w, h, static_cast<uint32_t>(w * 7 + h));
    hdr.rgb[0] = glm::vec3(3e38f, 1e-40f, -0.0f);  // huge, denormal, −0
    for (int levels = 1; levels <= 6; ++levels) {
      BloomChainParams params;
      params.levels = levels;
      params.strength = 1.3f;
      std::vector<RgbImage> blurred;
      RgbImage level = DownsampleBloom4x4(hdr, params.curve);
      for (int k = 0; k < levels; ++k) {
        if (k > 0) level = Downsample2x2(level);
        blurred.push_back(BinomialBlur11(level));
      }
      const RgbImage got = BloomChain(hdr, params);
      const float scale = params.strength / static_cast<float>(levels);
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
          glm::vec3 sum(0.0f);
          for (const RgbImage& b : blurred) sum += LiteralTap(b, (x + 0.5) / w, (y + 0.5) / h);
          const glm::vec3 want = sum * scale;
          const glm::vec3& have = got.At(x, y);
          for (int c = 0; c < 3; ++c) {
            uint32_t a = 0, b = 0;
            std::memcpy(&a, &want[c], 4);
            std::memcpy(&b, &have[c], 4);
            ASSERT_EQ(a, b) << w << "x" << h << " levels " << levels << " at " << x << "," << y;
          }
        }
    }
  }
}

TEST(BloomChainTest, ConstantImageGivesTheConstantCurveAtEveryPixel) {
  BloomChainParams params;
  for (const auto& [w, h] : {std::pair{64, 48}, std::pair{37, 23}, std::pair{5, 3}, std::pair{1, 1}}) {
    for (int levels = 1; levels <= 6; ++levels) {
      params.levels = levels;
      for (const glm::vec3 c : {glm::vec3(3.0f, 2.0f, 1.0f), glm::vec3(0.3f, 0.6f, 0.7f)}) {
        const glm::vec3 level = ApplyBloomCurve(c, params.curve);  // every level is this constant
        const RgbImage out = BloomChain(Constant(w, h, c), params);
        ASSERT_EQ(out.rgb.size(), static_cast<size_t>(w) * static_cast<size_t>(h));
        for (const glm::vec3& v : out.rgb)
          for (int k = 0; k < 3; ++k)
            ASSERT_NEAR(v[k], level[k], 4e-7f * level[k]) << w << "x" << h << " levels " << levels;
      }
    }
  }
  // Below the threshold with k = 0 there is no bloom at all.
  params.curve.inherent_bloom = 0.0f;
  for (const glm::vec3& v : BloomChain(Constant(40, 24, glm::vec3(0.99f, 0.5f, 0.9f)), params).rgb)
    EXPECT_EQ(v, glm::vec3(0.0f));
}

TEST(BloomChainTest, StrengthScalesLinearlyAndLevelsAreClamped) {
  const RgbImage hdr = RandomHdr(48, 40, 3);
  BloomChainParams one;
  one.levels = 4;
  BloomChainParams two = one;
  two.strength = 2.0f;
  const RgbImage a = BloomChain(hdr, one), b = BloomChain(hdr, two);
  for (size_t i = 0; i < a.rgb.size(); ++i) EXPECT_EQ(b.rgb[i], 2.0f * a.rgb[i]);
  BloomChainParams zero = one, low = one, many = one, high = one;
  zero.levels = 0;
  low.levels = 1;
  many.levels = 9;
  high.levels = 6;
  EXPECT_EQ(BloomChain(hdr, zero).rgb, BloomChain(hdr, low).rgb);
  EXPECT_EQ(BloomChain(hdr, many).rgb, BloomChain(hdr, high).rgb);
  EXPECT_NE(BloomChain(hdr, low).rgb, BloomChain(hdr, high).rgb);
}

}  // namespace
}  // namespace xs::shaders
