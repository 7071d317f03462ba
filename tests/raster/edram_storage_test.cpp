// raster/edram_storage.h's table-driven SurfaceAddressing against the rule it is built from,
// xenos_formats/edram.h EdramSampleDwordAddress (docs/evidence/xenos.md §4.1), for every sample of surfaces
// with 1x/2x/4x MSAA, 32/64bpp colour and depth (the swapped half tiles), pitches that are and are not
// multiples of the 80-sample tile, and bases near and past the 2048-tile wrap: DwordAddress one sample at a
// time, BlockAddresses for 4x4 blocks (aligned and not) in the shader's lane order, and RowRun.
#include "raster/edram_storage.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "raster/shader.h"
#include "xenos_formats/edram.h"

namespace xs::raster {
namespace {

struct SurfaceCase {
  uint32_t base_tiles, pitch_px, height_px;
  formats::MsaaSamples msaa;
  bool is_64bpp, is_depth;
};

std::string Describe(const SurfaceCase& c) {
  return "base " + std::to_string(c.base_tiles) + " pitch " + std::to_string(c.pitch_px) + " height " +
         std::to_string(c.height_px) + " " + std::string(formats::MsaaName(c.msaa)) +
         (c.is_64bpp ? " 64bpp" : " 32bpp") + (c.is_depth ? " depth" : " colour");
}

std::vector<SurfaceCase> Cases() {
  std::vector<SurfaceCase> cases;
  const uint32_t bases[] = {0, 1, 700, 2000, 2040, 2047, 2048, 2050};  // 11-bit field: >= 2048 wraps
  const uint32_t pitches[] = {1, 37, 80, 100, 160, 333};
  for (formats::MsaaSamples msaa : formats::kAllMsaaSamples) {
    for (int kind = 0; kind < 3; ++kind) {  // 32bpp colour, 64bpp colour, depth
      for (uint32_t base : bases) {
        for (uint32_t pitch : pitches) {
          cases.push_back({base, pitch, pitch == 333 ? 21u : 48u, msaa, kind == 1, kind == 2});
        }
      }
    }
  }
  return cases;
}

TEST(EdramStorage, DwordAddressEqualsTheEdramRuleForEverySample) {
  uint64_t checked = 0, wrapped = 0;
  for (const SurfaceCase& c : Cases()) {
    const formats::EdramSurface surface{c.base_tiles, c.pitch_px, c.msaa, c.is_64bpp, c.is_depth};
    const SurfaceAddressing addressing(surface, c.height_px);
    EXPECT_EQ(addressing.Is64bpp(), c.is_64bpp);
    uint32_t wrong = 0;
    for (uint32_t y = 0; y < c.height_px; ++y)
      for (uint32_t x = 0; x < c.pitch_px; ++x)
        for (uint32_t s = 0; s < formats::SampleCount(c.msaa); ++s) {
          const uint32_t expected = formats::EdramSampleDwordAddress(surface, x, y, s);
          const uint32_t got = addressing.DwordAddress(x, y, s);
          ++checked;
          wrapped += expected < (c.base_tiles % formats::kEdramTileCount) * formats::kEdramTileDwords;
          if (got != expected && wrong++ < 3) {
            ADD_FAILURE() << Describe(c) << ": pixel (" << x << "," << y << ") sample " << s << ": " << got
                          << " != edram.h " << expected;
          }
        }
    EXPECT_EQ(wrong, 0u) << Describe(c);
  }
  EXPECT_GT(checked, 1000000u);
  EXPECT_GT(wrapped, 10000u);  // the wrap past tile 2047 was exercised
}

TEST(EdramStorage, BlockAddressesEqualTheEdramRuleInLaneOrder) {
  for (const SurfaceCase& c : Cases()) {
    const formats::EdramSurface surface{c.base_tiles, c.pitch_px, c.msaa, c.is_64bpp, c.is_depth};
    const SurfaceAddressing addressing(surface, c.height_px);
    uint32_t wrong = 0;
    for (uint32_t by = 0; by < c.height_px; by += (by % 8 == 0 ? 3 : 1)) {  // aligned and unaligned origins
      for (uint32_t bx = 0; bx < c.pitch_px; bx += (bx % 8 == 0 ? 3 : 1)) {
        for (uint32_t s = 0; s < formats::SampleCount(c.msaa); ++s) {
          uint32_t lanes[16];
          addressing.BlockAddresses(bx, by, s, lanes);
          for (int lane = 0; lane < 16; ++lane) {
            const uint32_t x = bx + static_cast<uint32_t>(LaneX(lane)),
                           y = by + static_cast<uint32_t>(LaneY(lane));
            if (x >= c.pitch_px || y >= c.height_px) continue;  // outside: unspecified
            const uint32_t expected = formats::EdramSampleDwordAddress(surface, x, y, s);
            if (lanes[lane] != expected && wrong++ < 3) {
              ADD_FAILURE() << Describe(c) << ": block (" << bx << "," << by << ") lane " << lane
                            << " pixel (" << x << "," << y << ") sample " << s << ": " << lanes[lane]
                            << " != edram.h " << expected;
            }
          }
        }
      }
    }
    EXPECT_EQ(wrong, 0u) << Describe(c);
  }
}

// RowRun (the flat draws' row spans) on 1x 32bpp surfaces: the pixel's own address, and a run of pixels in
// consecutive dwords that ends where the next pixel's dword does not follow (an EDRAM tile edge, the depth
// half-tile swap, the 2048-tile wrap) or at the surface's last column. Other surfaces refuse row runs.
TEST(EdramStorage, RowRunsAreMaximalRunsOfConsecutiveDwords) {
  uint64_t runs = 0, wrapped_runs = 0;
  for (const SurfaceCase& c : Cases()) {
    const formats::EdramSurface surface{c.base_tiles, c.pitch_px, c.msaa, c.is_64bpp, c.is_depth};
    const SurfaceAddressing addressing(surface, c.height_px);
    const bool applies = c.msaa == formats::MsaaSamples::k1x && !c.is_64bpp;
    EXPECT_EQ(addressing.RowRuns(), applies) << Describe(c);
    if (!applies) continue;
    uint32_t wrong = 0;
    for (uint32_t y = 0; y < c.height_px; ++y) {
      for (uint32_t x = 0; x < c.pitch_px; ++x) {
        uint32_t address = 0;
        const uint32_t n = addressing.RowRun(x, y, &address);
        bool ok =
            n >= 1 && x + n <= c.pitch_px && address == formats::EdramSampleDwordAddress(surface, x, y, 0);
        for (uint32_t i = 1; ok && i < n; ++i)
          ok = formats::EdramSampleDwordAddress(surface, x + i, y, 0) == address + i;
        if (ok && x + n < c.pitch_px)  // maximal: the next pixel does not follow
          ok = formats::EdramSampleDwordAddress(surface, x + n, y, 0) != address + n;
        ++runs;
        wrapped_runs += address + n == EdramStorage::kDwords;
        if (!ok && wrong++ < 3)
          ADD_FAILURE() << Describe(c) << ": pixel (" << x << "," << y << ") run " << n << " at " << address;
      }
    }
    EXPECT_EQ(wrong, 0u) << Describe(c);
  }
  EXPECT_GT(runs, 100000u);
  EXPECT_GT(wrapped_runs, 0u);  // a run was cut by the wrap past tile 2047
}

// A full-size surface: 1280x720 4x 64bpp (pitch 64 tiles, 90 tile rows = 5760 tiles: wraps the 2048 tiles
// twice) and 4x depth from base 2047.
TEST(EdramStorage, LargeSurfacesWrapSeveralTimes) {
  for (const SurfaceCase& c : {SurfaceCase{300, 1280, 720, formats::MsaaSamples::k4x, true, false},
                               SurfaceCase{2047, 1280, 720, formats::MsaaSamples::k4x, false, true}}) {
    const formats::EdramSurface surface{c.base_tiles, c.pitch_px, c.msaa, c.is_64bpp, c.is_depth};
    const SurfaceAddressing addressing(surface, c.height_px);
    uint32_t wrong = 0;
    for (uint32_t y = 0; y < c.height_px; ++y)
      for (uint32_t x = 0; x < c.pitch_px; ++x)
        for (uint32_t s = 0; s < 4; ++s) {
          const uint32_t expected = formats::EdramSampleDwordAddress(surface, x, y, s);
          ASSERT_LT(expected, EdramStorage::kDwords);
          if (addressing.DwordAddress(x, y, s) != expected && wrong++ < 3) {
            ADD_FAILURE() << Describe(c) << ": pixel (" << x << "," << y << ") sample " << s;
          }
        }
    EXPECT_EQ(wrong, 0u) << Describe(c);
  }
}

}  // namespace
}  // namespace xs::raster
