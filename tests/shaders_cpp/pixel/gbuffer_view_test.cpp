// The G-buffer's per-block copy (shaders_cpp/pixel/gbuffer_view.h GBufferBlocks) against the per-lane point
// fetch it replaces: GBufferBlockAlbedoNormal with blocks gives, on every lane asked for, the bits of
// GBufferTexel on the two images, for raster blocks (aligned or not, inside, on and beyond the edges, images
// whose sides are not multiples of 4), the reference path's quad layout, random lane masks and non-finite or
// huge pixel positions; and the copy is what an aligned block reads (a poisoned copy shows through).
#include "shaders_cpp/pixel/gbuffer_view.h"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>

#include "raster/shader.h"

namespace xs::shaders {
namespace {

uint32_t Bits(float f) {
  uint32_t u;
  std::memcpy(&u, &f, sizeof u);
  return u;
}

core::ImageRgba32f RandomImage(std::mt19937& rng, int w, int h) {
  std::uniform_real_distribution<float> u(-1.0f, 2.0f);
  core::ImageRgba32f image;
  image.width = w;
  image.height = h;
  image.pixels.resize(static_cast<size_t>(w) * static_cast<size_t>(h) * 4u);
  for (float& x : image.pixels) x = u(rng);
  return image;
}

GBufferBlocks BlocksOf(const core::ImageRgba32f& albedo, const core::ImageRgba32f& normal) {
  GBufferBlocks blocks;
  InitGBufferBlocks(albedo, normal, blocks);
  FillGBufferBlockRows(albedo, normal, 0, blocks.blocks_y / 2, blocks);  // two calls, as threads split rows
  FillGBufferBlockRows(albedo, normal, blocks.blocks_y / 2, blocks.blocks_y, blocks);
  return blocks;
}

TEST(GBufferBlocks, EveryRequestedLaneHasTheBitsOfThePointFetch) {
  std::mt19937 rng(91);
  const float kNaN = std::numeric_limits<float>::quiet_NaN(), kInf = std::numeric_limits<float>::infinity();
  int blocks_read = 0, lanes_compared = 0;
  for (const auto& [w, h] :
       {std::pair{8, 8}, std::pair{13, 9}, std::pair{3, 5}, std::pair{4, 4}, std::pair{17, 12}}) {
    const core::ImageRgba32f albedo = RandomImage(rng, w, h), normal = RandomImage(rng, w, h);
    const GBufferBlocks blocks = BlocksOf(albedo, normal);
    EXPECT_EQ(blocks.blocks_x, w / 4);
    EXPECT_EQ(blocks.blocks_y, h / 4);
    const GBufferView with{&albedo, &normal, &blocks}, without{&albedo, &normal, nullptr};
    for (int i = 0; i < 4000; ++i) {
      const int layout =
          i % 4;  // 0, 1: raster blocks (aligned, then any origin); 2: a reference quad; 3: random
      const int bx = std::uniform_int_distribution<int>(-6, w + 2)(rng);
      const int by = std::uniform_int_distribution<int>(-6, h + 2)(rng);
      const int x0 = layout == 0 ? (bx & ~3) : bx, y0 = layout == 0 ? (by & ~3) : by;
      float x_px[16], y_px[16];
      for (int lane = 0; lane < 16; ++lane) {
        const int src = layout == 2 ? (lane & 3) : lane;
        x_px[lane] = static_cast<float>(x0 + raster::LaneX(src)) + 0.5f;
        y_px[lane] = static_cast<float>(y0 + raster::LaneY(src)) + 0.5f;
        if (layout == 3) {
          const float kOdd[] = {kNaN, kInf, -kInf, 1e30f, -1e30f, -0.0f, 3.99f, 4.0f, 0.5f, 1e-40f};
          if (std::uniform_int_distribution<int>(0, 3)(rng) == 0) x_px[lane] = kOdd[rng() % 10];
          if (std::uniform_int_distribution<int>(0, 3)(rng) == 0) y_px[lane] = kOdd[rng() % 10];
        }
      }
      const uint32_t lanes = i % 3 == 0 ? 0xffffu : static_cast<uint32_t>(rng()) & 0xffffu;
      float a[3][16], n[3][16], a_ref[3][16], n_ref[3][16];
      std::memset(a, 0x7f, sizeof a), std::memset(n, 0x7f, sizeof n);
      GBufferBlockAlbedoNormal(with, x_px, y_px, lanes, a, n);
      GBufferBlockAlbedoNormal(without, x_px, y_px, lanes, a_ref, n_ref);
      for (int lane = 0; lane < 16; ++lane) {
        if ((lanes & (1u << lane)) == 0) continue;
        const glm::vec4 ta = GBufferTexel(albedo, x_px[lane], y_px[lane]);
        const glm::vec4 tn = GBufferTexel(normal, x_px[lane], y_px[lane]);
        for (int c = 0; c < 3; ++c) {
          ASSERT_EQ(Bits(a[c][lane]), Bits(ta[c])) << w << "x" << h << " case " << i << " lane " << lane;
          ASSERT_EQ(Bits(n[c][lane]), Bits(tn[c])) << w << "x" << h << " case " << i << " lane " << lane;
          ASSERT_EQ(Bits(a_ref[c][lane]), Bits(ta[c]));
          ASSERT_EQ(Bits(n_ref[c][lane]), Bits(tn[c]));
        }
        ++lanes_compared;
      }
      if (layout == 0 && lanes != 0 && x0 >= 0 && y0 >= 0 && x0 + 4 <= blocks.blocks_x * 4 &&
          y0 + 4 <= blocks.blocks_y * 4)
        ++blocks_read;
    }
  }
  EXPECT_GT(blocks_read, 500);
  EXPECT_GT(lanes_compared, 100000);
}

// An aligned block inside the copy is read from it (poisoned copy), one outside it or misaligned is not.
TEST(GBufferBlocks, AlignedBlocksReadTheCopy) {
  std::mt19937 rng(92);
  const core::ImageRgba32f albedo = RandomImage(rng, 10, 9), normal = RandomImage(rng, 10, 9);
  GBufferBlocks blocks = BlocksOf(albedo, normal);
  ASSERT_EQ(blocks.blocks_x, 2);
  ASSERT_EQ(blocks.blocks_y, 2);
  for (float& x : blocks.rgb) x = -7.0f;
  const GBufferView view{&albedo, &normal, &blocks};
  const auto read = [&](int x0, int y0, uint32_t lanes) {
    float x_px[16], y_px[16], a[3][16] = {}, n[3][16] = {};
    for (int lane = 0; lane < 16; ++lane) {
      x_px[lane] = static_cast<float>(x0 + raster::LaneX(lane)) + 0.5f;
      y_px[lane] = static_cast<float>(y0 + raster::LaneY(lane)) + 0.5f;
    }
    GBufferBlockAlbedoNormal(view, x_px, y_px, lanes, a, n);
    const int lane = std::countr_zero(lanes);
    return a[0][lane] == -7.0f && n[2][lane] == -7.0f;
  };
  EXPECT_TRUE(read(0, 0, 0xffffu));
  EXPECT_TRUE(read(4, 4, 0x8000u));
  EXPECT_TRUE(read(4, 0, 0x0100u));
  EXPECT_FALSE(read(8, 0, 0xffffu));  // the partial column of blocks: the images
  EXPECT_FALSE(read(0, 8, 0x0001u));
  EXPECT_FALSE(read(2, 0, 0xffffu));  // misaligned
  EXPECT_FALSE(read(0, 1, 0x0001u));
}

}  // namespace
}  // namespace xs::shaders
