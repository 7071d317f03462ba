// EDRAM model tests. Expected values come from docs/evidence/xenos.md §7 and docs/evidence/halo3.md §1.5,
// from hand calculation (shown in comments), or from independent formulations (byte-size arithmetic in the
// XGSurfaceSize order, brute-force enumeration of every sample), not from re-running edram.h's formulas.
#include "xenos_formats/edram.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <initializer_list>
#include <optional>
#include <vector>

namespace xs::formats {
namespace {

RenderTargetSet MakeSet(uint32_t width_px, uint32_t height_px, MsaaSamples msaa,
                        std::initializer_list<ColorFormat> colors, std::optional<DepthFormat> depth) {
  RenderTargetSet set;
  set.width_px = width_px;
  set.height_px = height_px;
  set.msaa = msaa;
  for (ColorFormat format : colors) set.color_formats[set.color_count++] = format;
  set.depth_format = depth;
  return set;
}

// Surface size the way docs/evidence/xenos.md §4.2 states the XGSurfaceSize order: scale to samples, align
// each dimension to the 80x16 tile, multiply by bytes per sample, divide by the tile size.
uint32_t TilesFromBytes(uint32_t width_px, uint32_t height_px, uint32_t samples, uint32_t bytes_per_sample) {
  const uint32_t width_samples = width_px * (samples == 4 ? 2 : 1);
  const uint32_t height_samples = height_px * (samples >= 2 ? 2 : 1);
  const uint32_t aligned_width = (width_samples + 79) / 80 * 80;
  const uint32_t aligned_height = (height_samples + 15) / 16 * 16;
  const uint64_t bytes = uint64_t{aligned_width} * aligned_height * bytes_per_sample;
  EXPECT_EQ(bytes % 5120, 0u);
  return static_cast<uint32_t>(bytes / 5120);
}

TEST(Edram, ConstantsMatchTheHardware) {
  EXPECT_EQ(kEdramTileCount * kEdramTileSizeBytes, 10'485'760u);
  EXPECT_EQ(kEdramSizeBytes, 10u * 1024u * 1024u);
  EXPECT_EQ(kEdramTileWidthSamples * kEdramTileHeightSamples * 4u, kEdramTileSizeBytes);
  EXPECT_EQ(kEdramTileWidthSamples64bpp * kEdramTileHeightSamples * 8u, kEdramTileSizeBytes);
}

TEST(Edram, SampleCountsAndNumbering) {
  EXPECT_EQ(static_cast<int>(MsaaSamples::k1x), 0);
  EXPECT_EQ(static_cast<int>(MsaaSamples::k2x), 1);
  EXPECT_EQ(static_cast<int>(MsaaSamples::k4x), 2);
  EXPECT_EQ(SampleCount(MsaaSamples::k1x), 1u);
  EXPECT_EQ(SampleCount(MsaaSamples::k2x), 2u);
  EXPECT_EQ(SampleCount(MsaaSamples::k4x), 4u);
  EXPECT_EQ(MsaaFromSampleCount(1), MsaaSamples::k1x);
  EXPECT_EQ(MsaaFromSampleCount(2), MsaaSamples::k2x);
  EXPECT_EQ(MsaaFromSampleCount(4), MsaaSamples::k4x);
  for (uint32_t bad : {0u, 3u, 5u, 8u, 16u}) EXPECT_FALSE(MsaaFromSampleCount(bad).has_value()) << bad;
}

// docs/evidence/xenos.md §7 "EDRAM tiles".
TEST(Edram, EvidenceTileVectors) {
  EXPECT_EQ(SurfaceTiles(1280, 720, MsaaSamples::k1x, false), 720u);
  EXPECT_EQ(SurfaceTiles(1280, 720, MsaaSamples::k2x, false), 1440u);
  EXPECT_EQ(SurfaceTiles(1280, 720, MsaaSamples::k4x, false), 2880u);
  EXPECT_EQ(SurfaceTiles(1280, 720, MsaaSamples::k1x, true), 1440u);
  EXPECT_EQ(SurfaceTiles(1120, 720, MsaaSamples::k2x, false), 1260u);  // the 4D5307F1 example in xenos.h
  EXPECT_EQ(SurfaceTiles(1152, 640, MsaaSamples::k1x, false), 600u);
  EXPECT_EQ(SurfacePitchTiles(1152, MsaaSamples::k1x, false), 15u);
  EXPECT_EQ(SurfaceTiles(1152, 640, MsaaSamples::k2x, false), 1200u);
  EXPECT_EQ(SurfaceTiles(640, 360, MsaaSamples::k1x, false), 184u);         // 8 x ceil(360/16) = 8 x 23
  static_assert(SurfaceTiles(1280, 720, MsaaSamples::k4x, false) == 2880);  // usable at compile time
}

TEST(Edram, PitchRoundsUpToWholeTiles) {
  EXPECT_EQ(SurfacePitchTiles(256, MsaaSamples::k1x, false), 4u);  // 256 px -> 320 sample columns
  EXPECT_EQ(SurfacePitchTiles(80, MsaaSamples::k1x, false), 1u);
  EXPECT_EQ(SurfacePitchTiles(81, MsaaSamples::k1x, false), 2u);
  EXPECT_EQ(SurfacePitchTiles(40, MsaaSamples::k4x, false), 1u);  // 80 sample columns
  EXPECT_EQ(SurfacePitchTiles(41, MsaaSamples::k4x, false), 2u);
  EXPECT_EQ(SurfacePitchTiles(80, MsaaSamples::k2x, false), 1u);  // 2x does not widen
  EXPECT_EQ(SurfacePitchTiles(81, MsaaSamples::k1x, true), 4u);   // ceil first, then x2 for 64bpp
  EXPECT_EQ(SurfaceTileRows(16, MsaaSamples::k1x), 1u);
  EXPECT_EQ(SurfaceTileRows(17, MsaaSamples::k1x), 2u);
  EXPECT_EQ(SurfaceTileRows(8, MsaaSamples::k2x), 1u);
  EXPECT_EQ(SurfaceTileRows(9, MsaaSamples::k4x), 2u);
}

TEST(Edram, SurfaceTilesAgreeWithByteSizeArithmetic) {
  for (MsaaSamples msaa : kAllMsaaSamples) {
    for (uint32_t width = 1; width <= 1400; width += 13) {
      for (uint32_t height = 1; height <= 800; height += 37) {
        for (bool is_64bpp : {false, true}) {
          ASSERT_EQ(SurfaceTiles(width, height, msaa, is_64bpp),
                    TilesFromBytes(width, height, SampleCount(msaa), is_64bpp ? 8 : 4))
              << width << "x" << height << " " << MsaaName(msaa) << " 64bpp=" << is_64bpp;
        }
      }
    }
  }
  EXPECT_EQ(SurfaceTiles(8192, 8192, MsaaSamples::k4x, true), TilesFromBytes(8192, 8192, 4, 8));
}

// docs/evidence/halo3.md §1.5: LDR colour + HDR colour + 32-bit depth at 1152x640 = 3 x 600 tiles.
TEST(EdramFootprint, Halo3SetFitsIn1800Tiles) {
  const RenderTargetSet set =
      MakeSet(1152, 640, MsaaSamples::k1x, {ColorFormat::k_8_8_8_8, ColorFormat::k_2_10_10_10_FLOAT},
              DepthFormat::kD24S8);
  ASSERT_EQ(ValidateRenderTargetSet(set), RenderTargetSetError::kNone);
  const EdramFootprint footprint = ComputeEdramFootprint(set);
  ASSERT_EQ(footprint.surface_count, 3u);
  EXPECT_EQ(footprint.total_tiles, 1800u);
  EXPECT_TRUE(footprint.fits);
  for (uint32_t i = 0; i < 3; ++i) {
    EXPECT_EQ(footprint.surfaces[i].tiles, 600u);
    EXPECT_EQ(footprint.surfaces[i].pitch_tiles, 15u);
    EXPECT_EQ(footprint.surfaces[i].tile_rows, 40u);
    EXPECT_EQ(footprint.surfaces[i].BytesPerPixel(), 4u);
  }
  EXPECT_FALSE(footprint.surfaces[0].is_depth);
  EXPECT_EQ(footprint.surfaces[1].slot, 1u);
  EXPECT_TRUE(footprint.surfaces[2].is_depth);
  EXPECT_EQ(footprint.surfaces[0].base_tiles, 0u);
  EXPECT_EQ(footprint.surfaces[1].base_tiles, 600u);
  EXPECT_EQ(footprint.surfaces[2].base_tiles, 1200u);
  const PredicatedTilingPlan plan = PlanPredicatedTiling(set);
  EXPECT_TRUE(plan.possible);
  EXPECT_EQ(plan.bands, 1u);
  EXPECT_EQ(plan.band_height_px, 640u);
}

// docs/evidence/halo3.md §1.5: the same three surfaces at 1280x720 = 16 x 45 x 3 = 2160 tiles: two passes.
TEST(EdramFootprint, SameSetAt720pNeedsTwoPasses) {
  const RenderTargetSet set =
      MakeSet(1280, 720, MsaaSamples::k1x, {ColorFormat::k_8_8_8_8, ColorFormat::k_2_10_10_10_FLOAT},
              DepthFormat::kD24S8);
  const EdramFootprint footprint = ComputeEdramFootprint(set);
  EXPECT_EQ(footprint.total_tiles, 2160u);
  EXPECT_FALSE(footprint.fits);
  const PredicatedTilingPlan plan = PlanPredicatedTiling(set);
  EXPECT_TRUE(plan.possible);
  EXPECT_EQ(plan.bands, 2u);
  // One tile row of the set = 3 x 16 = 48 tiles; floor(2048 / 48) = 42 rows = 672 px; ceil(45 / 42) = 2.
  EXPECT_EQ(plan.rows_per_band, 42u);
  EXPECT_EQ(plan.band_height_px, 672u);
  EXPECT_EQ(plan.band_tiles, 2016u);
  EXPECT_EQ(BandRows(plan, 0).y_begin_px, 0u);
  EXPECT_EQ(BandRows(plan, 0).y_end_px, 672u);
  EXPECT_EQ(BandRows(plan, 1).y_begin_px, 672u);
  EXPECT_EQ(BandRows(plan, 1).y_end_px, 720u);
  EXPECT_EQ(plan.band_base_tiles[1], 16u * 42u);
  EXPECT_EQ(plan.band_base_tiles[2], 2u * 16u * 42u);
}

TEST(EdramFootprint, Msaa4xColourAloneAt720pNeedsTwoPasses) {
  const RenderTargetSet set = MakeSet(1280, 720, MsaaSamples::k4x, {ColorFormat::k_8_8_8_8}, std::nullopt);
  const EdramFootprint footprint = ComputeEdramFootprint(set);
  EXPECT_EQ(footprint.total_tiles, 2880u);
  EXPECT_FALSE(footprint.fits);
  const PredicatedTilingPlan plan = PlanPredicatedTiling(set);
  // 32 pitch tiles; floor(2048 / 32) = 64 rows of 8 px = 512 px; 90 rows -> 2 passes.
  EXPECT_EQ(plan.bands, 2u);
  EXPECT_EQ(plan.band_height_px, 512u);
}

TEST(EdramFootprint, SixtyFourBitTargetsTakeTwiceTheTilesAndDepthIs32bpp) {
  const RenderTargetSet set = MakeSet(640, 360, MsaaSamples::k1x,
                                      {ColorFormat::k_16_16_16_16_FLOAT, ColorFormat::k_32_FLOAT,
                                       ColorFormat::k_32_32_FLOAT, ColorFormat::k_8_8_8_8_GAMMA},
                                      DepthFormat::kD24FS8);
  const EdramFootprint footprint = ComputeEdramFootprint(set);
  ASSERT_EQ(footprint.surface_count, 5u);
  const uint32_t expected_tiles[] = {368, 184, 368, 184, 184};
  const uint32_t expected_bytes[] = {8, 4, 8, 4, 4};
  uint32_t base = 0;
  for (uint32_t i = 0; i < 5; ++i) {
    EXPECT_EQ(footprint.surfaces[i].tiles, expected_tiles[i]) << i;
    EXPECT_EQ(footprint.surfaces[i].BytesPerPixel(), expected_bytes[i]) << i;
    EXPECT_EQ(footprint.surfaces[i].base_tiles, base) << i;
    base += expected_tiles[i];
  }
  EXPECT_EQ(footprint.total_tiles, 1288u);
  EXPECT_TRUE(footprint.fits);
}

TEST(EdramFootprint, DepthOnlySetIsValid) {
  const RenderTargetSet set = MakeSet(1280, 720, MsaaSamples::k2x, {}, DepthFormat::kD24S8);
  ASSERT_EQ(ValidateRenderTargetSet(set), RenderTargetSetError::kNone);
  EXPECT_EQ(ComputeEdramFootprint(set).total_tiles, 1440u);
}

TEST(EdramFootprint, ValidationRejectsBadSets) {
  EXPECT_EQ(
      ValidateRenderTargetSet(MakeSet(0, 720, MsaaSamples::k1x, {ColorFormat::k_8_8_8_8}, std::nullopt)),
      RenderTargetSetError::kWidthOutOfRange);
  EXPECT_EQ(
      ValidateRenderTargetSet(MakeSet(8193, 720, MsaaSamples::k1x, {ColorFormat::k_8_8_8_8}, std::nullopt)),
      RenderTargetSetError::kWidthOutOfRange);
  EXPECT_EQ(
      ValidateRenderTargetSet(MakeSet(1280, 0, MsaaSamples::k1x, {ColorFormat::k_8_8_8_8}, std::nullopt)),
      RenderTargetSetError::kHeightOutOfRange);
  EXPECT_EQ(
      ValidateRenderTargetSet(MakeSet(1280, 8193, MsaaSamples::k1x, {ColorFormat::k_8_8_8_8}, std::nullopt)),
      RenderTargetSetError::kHeightOutOfRange);
  EXPECT_EQ(ValidateRenderTargetSet(MakeSet(1280, 720, MsaaSamples::k1x, {}, std::nullopt)),
            RenderTargetSetError::kNoSurfaces);
  RenderTargetSet five = MakeSet(1280, 720, MsaaSamples::k1x, {}, std::nullopt);
  five.color_count = 5;
  EXPECT_EQ(ValidateRenderTargetSet(five), RenderTargetSetError::kTooManyColorTargets);
  EXPECT_EQ(
      ValidateRenderTargetSet(MakeSet(8192, 8192, MsaaSamples::k4x, {ColorFormat::k_8_8_8_8}, std::nullopt)),
      RenderTargetSetError::kNone);
}

TEST(PredicatedTiling, ImpossibleWhenOneTileRowExceedsEdram) {
  EdramFootprint footprint;
  footprint.surface_count = 1;
  footprint.tile_rows = 10;
  footprint.row_pitch_tiles = 2049;
  footprint.total_tiles = 20490;
  const PredicatedTilingPlan plan = PlanPredicatedTiling(footprint, 160, MsaaSamples::k1x);
  EXPECT_FALSE(plan.possible);
  EXPECT_EQ(plan.bands, 0u);
  footprint.row_pitch_tiles = 0;  // empty footprint: no division by zero
  EXPECT_FALSE(PlanPredicatedTiling(footprint, 160, MsaaSamples::k1x).possible);
  footprint.row_pitch_tiles = 2048;  // exactly one row per band is still possible
  const PredicatedTilingPlan one_row = PlanPredicatedTiling(footprint, 160, MsaaSamples::k1x);
  EXPECT_TRUE(one_row.possible);
  EXPECT_EQ(one_row.bands, 10u);
  EXPECT_EQ(one_row.band_height_px, 16u);
}

// The widest legal set: 4 x 64bpp colour + depth at 8192 px 4x = 4 x 410 + 205 = 1845 tiles per row.
TEST(PredicatedTiling, AlwaysPossibleWithinTheSanityLimits) {
  const RenderTargetSet set = MakeSet(8192, 8192, MsaaSamples::k4x,
                                      {ColorFormat::k_32_32_FLOAT, ColorFormat::k_32_32_FLOAT,
                                       ColorFormat::k_32_32_FLOAT, ColorFormat::k_32_32_FLOAT},
                                      DepthFormat::kD24S8);
  const EdramFootprint footprint = ComputeEdramFootprint(set);
  EXPECT_EQ(footprint.row_pitch_tiles, 1845u);
  const PredicatedTilingPlan plan = PlanPredicatedTiling(set);
  EXPECT_TRUE(plan.possible);
  EXPECT_EQ(plan.rows_per_band, 1u);
  EXPECT_EQ(plan.bands, 1024u);
}

// Each band, measured as a surface set of its own height, fits; bands are contiguous and cover the height;
// bands are as tall as possible (one more tile row would not fit) and all but the last are equal.
TEST(PredicatedTiling, BandsFitAndCoverTheHeight) {
  const std::initializer_list<ColorFormat> colors = {ColorFormat::k_16_16_16_16_FLOAT,
                                                     ColorFormat::k_8_8_8_8};
  for (MsaaSamples msaa : kAllMsaaSamples) {
    for (uint32_t width : {320u, 1152u, 1280u, 1920u, 4000u}) {
      for (uint32_t height : {1u, 17u, 360u, 640u, 720u, 1080u, 3001u}) {
        const RenderTargetSet set = MakeSet(width, height, msaa, colors, DepthFormat::kD24S8);
        const PredicatedTilingPlan plan = PlanPredicatedTiling(set);
        ASSERT_TRUE(plan.possible);
        ASSERT_GE(plan.bands, 1u);
        EXPECT_EQ(plan.bands == 1, ComputeEdramFootprint(set).fits) << width << "x" << height;
        uint32_t next_y = 0;
        for (uint32_t band = 0; band < plan.bands; ++band) {
          const PixelRowRange rows = BandRows(plan, band);
          ASSERT_EQ(rows.y_begin_px, next_y);
          ASSERT_GT(rows.y_end_px, rows.y_begin_px);
          if (band + 1 < plan.bands) {
            EXPECT_EQ(rows.y_end_px - rows.y_begin_px, plan.band_height_px);
          }
          const RenderTargetSet band_set =
              MakeSet(width, rows.y_end_px - rows.y_begin_px, msaa, colors, DepthFormat::kD24S8);
          EXPECT_TRUE(ComputeEdramFootprint(band_set).fits) << width << "x" << height << " band " << band;
          next_y = rows.y_end_px;
        }
        EXPECT_EQ(next_y, height);
        if (plan.bands > 1) {
          const uint32_t taller_px = plan.band_height_px + 16 / (msaa == MsaaSamples::k1x ? 1 : 2);
          EXPECT_FALSE(
              ComputeEdramFootprint(MakeSet(width, taller_px, msaa, colors, DepthFormat::kD24S8)).fits);
        }
      }
    }
  }
}

TEST(EdramAddress, SampleLayoutWithinAPixel) {
  const SamplePosition expected_4x[] = {{0, 0}, {0, 1}, {1, 0}, {1, 1}};
  for (uint32_t s = 0; s < 4; ++s) EXPECT_EQ(MsaaSampleOffset(MsaaSamples::k4x, s), expected_4x[s]) << s;
  EXPECT_EQ(MsaaSampleOffset(MsaaSamples::k2x, 0), (SamplePosition{0, 0}));
  EXPECT_EQ(MsaaSampleOffset(MsaaSamples::k2x, 1), (SamplePosition{0, 1}));
  EXPECT_EQ(MsaaSampleOffset(MsaaSamples::k1x, 0), (SamplePosition{0, 0}));
  EXPECT_EQ(SurfaceSamplePosition(MsaaSamples::k4x, 3, 5, 2), (SamplePosition{7, 10}));
  EXPECT_EQ(SurfaceSamplePosition(MsaaSamples::k2x, 3, 5, 1), (SamplePosition{3, 11}));
}

// 4x, 32bpp colour, base 0: sample 1 is one sample row (80 dwords = 320 bytes) below sample 0, sample 2 the
// next dword to the right, sample 3 both.
TEST(EdramAddress, FourSampleStorageLayout) {
  const EdramSurface surface{0, 160, MsaaSamples::k4x, false, false};
  EXPECT_EQ(EdramSampleByteAddress(surface, 0, 0, 0), 0u);
  EXPECT_EQ(EdramSampleByteAddress(surface, 0, 0, 1), 320u);
  EXPECT_EQ(EdramSampleByteAddress(surface, 0, 0, 2), 4u);
  EXPECT_EQ(EdramSampleByteAddress(surface, 0, 0, 3), 324u);
  EXPECT_EQ(EdramSampleByteAddress(surface, 1, 0, 0), 8u);
  // Pixel (40, 0) starts the second tile (sample column 80).
  EXPECT_EQ(EdramSampleByteAddress(surface, 40, 0, 0), 5120u);
  // Pixel (0, 8) is sample row 16: the next tile row, 4 tiles further (pitch = ceil(320 / 80) = 4 tiles).
  EXPECT_EQ(SurfacePitchTiles(160, MsaaSamples::k4x, false), 4u);
  EXPECT_EQ(EdramSampleByteAddress(surface, 0, 8, 0), 4u * 5120u);
}

TEST(EdramAddress, HandComputedColourAddresses) {
  // 1280 px 1x 32bpp, base 100, pixel (85, 17): pitch 16 tiles; tile = 100 + 1*16 + 1 = 117; (ix, iy) = (5,
  // 1).
  const EdramSurface surface{100, 1280, MsaaSamples::k1x, false, false};
  EXPECT_EQ(EdramSampleDwordAddress(surface, 85, 17, 0), 117u * 1280u + 1u * 80u + 5u);
  EXPECT_EQ(EdramSampleByteAddress(surface, 85, 17, 0), (117u * 1280u + 85u) * 4u);
  // 64bpp, same pixel: pitch 32 tiles, tile width 40 samples: tile = 100 + 32 + 2 = 134; (ix, iy) = (5, 1).
  const EdramSurface wide{100, 1280, MsaaSamples::k1x, true, false};
  EXPECT_EQ(EdramSampleDwordAddress(wide, 85, 17, 0), 134u * 1280u + (1u * 40u + 5u) * 2u);
  // 2x 32bpp, pixel (3, 9) sample 1: sample (3, 19); tile = 0 + 1 * 16 + 0; (ix, iy) = (3, 3).
  const EdramSurface two_x{0, 1280, MsaaSamples::k2x, false, false};
  EXPECT_EQ(EdramSampleDwordAddress(two_x, 3, 9, 1), 16u * 1280u + 3u * 80u + 3u);
}

// The two 40-sample halves of a depth tile are swapped: depth x lands where colour x +/- 40 would.
TEST(EdramAddress, DepthSwapsTileHalves) {
  const EdramSurface colour{7, 1280, MsaaSamples::k1x, false, false};
  const EdramSurface depth{7, 1280, MsaaSamples::k1x, false, true};
  EXPECT_EQ(EdramSampleByteAddress(depth, 0, 0, 0), EdramSampleByteAddress(colour, 40, 0, 0));
  EXPECT_EQ(EdramSampleByteAddress(depth, 40, 0, 0), EdramSampleByteAddress(colour, 0, 0, 0));
  EXPECT_EQ(EdramSampleByteAddress(depth, 0, 0, 0), 7u * 5120u + 40u * 4u);
  for (uint32_t y = 0; y < 16; ++y) {
    for (uint32_t x = 0; x < 80; ++x) {
      const uint32_t partner_x = x < 40 ? x + 40 : x - 40;
      ASSERT_EQ(EdramSampleByteAddress(depth, x, y, 0), EdramSampleByteAddress(colour, partner_x, y, 0));
    }
  }
  // The swap acts on sample columns, so at 4x depth pixel 20 (sample column 40) lands at the tile start.
  const EdramSurface depth_4x{0, 1280, MsaaSamples::k4x, false, true};
  EXPECT_EQ(EdramSampleByteAddress(depth_4x, 20, 0, 0), 0u);
  EXPECT_EQ(EdramSampleByteAddress(depth_4x, 0, 0, 0), 160u);
}

TEST(EdramAddress, BaseWrapsModulo2048Tiles) {
  // Pitch 160 px = 2 tiles. Base 2047: pixel (80, 0) is tile 2048 -> 0; pixel (0, 16) tile 2049 -> 1.
  const EdramSurface surface{2047, 160, MsaaSamples::k1x, false, false};
  EXPECT_EQ(EdramSampleByteAddress(surface, 0, 0, 0), 2047u * 5120u);
  EXPECT_EQ(EdramSampleByteAddress(surface, 80, 0, 0), 0u);
  EXPECT_EQ(EdramSampleByteAddress(surface, 0, 16, 0), 5120u);
  EXPECT_EQ(EdramSampleByteAddress(surface, 81, 1, 0), (80u + 1u) * 4u);
  // A base >= 2048 (beyond the 11-bit field) wraps too.
  const EdramSurface big_base{2048 + 5, 160, MsaaSamples::k1x, false, false};
  EXPECT_EQ(EdramSampleByteAddress(big_base, 0, 0, 0), 5u * 5120u);
  // Every address stays inside EDRAM, even from the last tile at the largest size.
  const EdramSurface last{2047, 8192, MsaaSamples::k4x, true, false};
  EXPECT_LT(EdramSampleByteAddress(last, 8191, 8191, 3) + 8u, kEdramSizeBytes + 1u);
}

// Enumerates every sample of a width x height surface; checks each sample's bytes are distinct from every
// other's, aligned, inside the surface's own tile range [base, base + tiles) mod 2048, and (for tile-aligned
// sizes) that the surface fills its tiles exactly.
void ExpectInjectiveInOwnTiles(const EdramSurface& surface, uint32_t height_px) {
  const uint32_t tiles = SurfaceTiles(surface.pitch_px, height_px, surface.msaa, surface.is_64bpp);
  ASSERT_LE(tiles, kEdramTileCount);
  const uint32_t bytes_per_sample = BytesPerSample(surface);
  std::vector<uint8_t> owner(kEdramSizeBytes, 0);
  uint64_t samples = 0;
  for (uint32_t y = 0; y < height_px; ++y) {
    for (uint32_t x = 0; x < surface.pitch_px; ++x) {
      for (uint32_t s = 0; s < SampleCount(surface.msaa); ++s) {
        const uint32_t address = EdramSampleByteAddress(surface, x, y, s);
        ASSERT_EQ(address % bytes_per_sample, 0u);
        ASSERT_LE(address + bytes_per_sample, kEdramSizeBytes);
        const uint32_t tile_offset =
            (address / kEdramTileSizeBytes + kEdramTileCount - surface.base_tiles % 2048) % kEdramTileCount;
        ASSERT_LT(tile_offset, tiles) << "(" << x << "," << y << ") sample " << s;
        for (uint32_t b = 0; b < bytes_per_sample; ++b) {
          ASSERT_EQ(owner[address + b], 0) << "(" << x << "," << y << ") sample " << s << " overlaps";
          owner[address + b] = 1;
        }
        ++samples;
      }
    }
  }
  const bool aligned = (surface.pitch_px * MsaaScaleX(surface.msaa)) % 80 == 0 &&
                       (height_px * MsaaScaleY(surface.msaa)) % 16 == 0;
  if (aligned) {
    EXPECT_EQ(samples * bytes_per_sample, uint64_t{tiles} * kEdramTileSizeBytes);
  }
}

TEST(EdramAddress, EverySampleHasADistinctAddressInItsOwnTiles) {
  // The brief's case: 160x32 at 4x and 64bpp = 8 x 4 = 32 tiles, filled exactly.
  EXPECT_EQ(SurfaceTiles(160, 32, MsaaSamples::k4x, true), 32u);
  ExpectInjectiveInOwnTiles({0, 160, MsaaSamples::k4x, true, false}, 32);
  ExpectInjectiveInOwnTiles({2040, 160, MsaaSamples::k4x, true, false}, 32);  // straddles the wrap
  for (MsaaSamples msaa : kAllMsaaSamples) {
    for (uint32_t width : {160u, 100u}) {
      for (uint32_t height : {32u, 20u}) {
        SCOPED_TRACE(testing::Message() << width << "x" << height << " " << MsaaName(msaa));
        ExpectInjectiveInOwnTiles({3, width, msaa, false, false}, height);
        ExpectInjectiveInOwnTiles({3, width, msaa, true, false}, height);
        ExpectInjectiveInOwnTiles({2045, width, msaa, false, true}, height);
      }
    }
  }
}

// The suggested placement of a fitting set keeps every sample of every surface apart (1152x640, 3 surfaces).
TEST(EdramAddress, SuggestedPlacementDoesNotOverlap) {
  const RenderTargetSet set =
      MakeSet(1152, 640, MsaaSamples::k1x, {ColorFormat::k_8_8_8_8, ColorFormat::k_2_10_10_10_FLOAT},
              DepthFormat::kD24S8);
  const EdramFootprint footprint = ComputeEdramFootprint(set);
  ASSERT_TRUE(footprint.fits);
  std::vector<uint8_t> owner(kEdramSizeBytes / 4, 0);
  for (uint32_t i = 0; i < footprint.surface_count; ++i) {
    const EdramSurface surface{footprint.surfaces[i].base_tiles, set.width_px, set.msaa,
                               footprint.surfaces[i].is_64bpp, footprint.surfaces[i].is_depth};
    for (uint32_t y = 0; y < set.height_px; ++y) {
      for (uint32_t x = 0; x < set.width_px; ++x) {
        const uint32_t dword = EdramSampleDwordAddress(surface, x, y, 0);
        ASSERT_EQ(owner[dword], 0) << "surface " << i << " (" << x << "," << y << ")";
        owner[dword] = static_cast<uint8_t>(i + 1);
      }
    }
  }
}

TEST(EdramAddressDeathTest, ProgrammerErrorsAbortWithOperands) {
  const EdramSurface surface{0, 160, MsaaSamples::k2x, false, false};
  EXPECT_DEATH((void)EdramSampleByteAddress(surface, 0, 0, 2), "sample < SampleCount");
  EXPECT_DEATH((void)EdramSampleByteAddress(surface, 160, 0, 0), "x_px < pitch_px");
  EXPECT_DEATH((void)EdramSampleByteAddress({0, 160, MsaaSamples::k1x, true, true}, 0, 0, 0), "depth");
}

}  // namespace
}  // namespace xs::formats
