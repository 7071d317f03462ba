// The Xenos EDRAM model: 10 MiB of render-target storage cut into 2048 tiles of 80x16 32-bit samples.
// Owns: the EDRAM constants, MSAA sample layout, surface pitch/rows/tiles, the sample -> byte address rule
// (including the depth half-tile swap and the 2048-tile wrap), the footprint of a render-target set, a
// suggested non-overlapping placement and a predicated-tiling plan when the set does not fit.
// Does not own: what the bytes mean (rt_pixel_codec.h, depth_stencil.h), the storage itself (raster's
// output merger), or resolve (copy) to textures.
// Sources: docs/evidence/xenos.md §4.1–4.2 and §7 (Xenia src/xenia/gpu/xenos.h kEdramTileWidthSamples,
// kEdramTileHeightSamples, kEdramTileCount, kEdramSizeBytes, GetSurfacePitchTiles; shaders/edram.xesli
// XeEdramOffsetBytes), docs/evidence/halo3.md §1.5 (1152x640 arithmetic), XNA PresentationParameters docs
// (predicated tiling). The band split of the tiling plan is this model's choice, not a documented D3D rule.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

#include "xenos_formats/color_format.h"
#include "xenos_formats/format_traits.h"

namespace xs::formats {

// --- Constants -----------------------------------------------------------------------------------------

// Xenia xenos.h kEdramTileWidthSamples / kEdramTileHeightSamples: one tile is 80x16 32-bit samples.
inline constexpr uint32_t kEdramTileWidthSamples = 80;
inline constexpr uint32_t kEdramTileHeightSamples = 16;
// 64bpp surfaces: Xenia treats a tile as 40x16 64-bit samples ("actual storage ... not known", edram.xesli
// StartPixelShader_LoadROVParameters); docs/evidence/xenos.md §4.1. Same 5120 bytes.
inline constexpr uint32_t kEdramTileWidthSamples64bpp = 40;
// Depth tiles swap their two 40-sample halves relative to colour (docs/evidence/xenos.md §4.1,
// XeEdramOffsetBytes).
inline constexpr uint32_t kEdramDepthHalfTileSamples = 40;
// Xenia xenos.h kEdramTileCount; the 11-bit color_base/depth_base registers address exactly this many.
inline constexpr uint32_t kEdramTileCount = 2048;
inline constexpr uint32_t kEdramTileDwords = kEdramTileWidthSamples * kEdramTileHeightSamples;  // 1280
inline constexpr uint32_t kEdramTileSizeBytes = kEdramTileDwords * 4;                           // 5120
// Xenia xenos.h kEdramSizeBytes: 10 MiB.
inline constexpr uint32_t kEdramSizeBytes = kEdramTileCount * kEdramTileSizeBytes;
static_assert(kEdramTileSizeBytes == 5120 && kEdramSizeBytes == 10'485'760);

// Sanity limits for a render-target set. 8192 = Xenia xenos.h kTexture2DCubeMaxWidthHeight (1 << 13), the
// largest texture a resolve could target. Overflow: at 8192 px a surface has <= ceil(16384/80)*2 = 410 pitch
// tiles and <= 16384/16 = 1024 tile rows, so <= 419,840 tiles and 5 surfaces <= 2.1e6 tiles; all uint32.
inline constexpr uint32_t kEdramMaxSurfaceWidthPx = 8192;
inline constexpr uint32_t kEdramMaxSurfaceHeightPx = 8192;
// Up to 4 colour render targets plus one depth/stencil (docs/evidence/xenos.md §4.2, XDK gpu_overview).
inline constexpr uint32_t kEdramMaxColorTargets = 4;
inline constexpr uint32_t kEdramMaxSurfaces = kEdramMaxColorTargets + 1;

// --- MSAA ----------------------------------------------------------------------------------------------

// RB_SURFACE_INFO.msaa_samples (bits 16-17) numbering; Xenia xenos.h MsaaSamples.
enum class MsaaSamples : uint8_t { k1x = 0, k2x = 1, k4x = 2 };

inline constexpr std::array<MsaaSamples, 3> kAllMsaaSamples = {MsaaSamples::k1x, MsaaSamples::k2x,
                                                               MsaaSamples::k4x};

constexpr uint32_t SampleCount(MsaaSamples msaa) { return 1u << static_cast<uint32_t>(msaa); }

// Storage footprint of one pixel in samples: 2x = 1 wide x 2 high, 4x = 2 x 2 (docs/evidence/xenos.md §4.1).
constexpr uint32_t MsaaScaleX(MsaaSamples msaa) { return msaa == MsaaSamples::k4x ? 2u : 1u; }
constexpr uint32_t MsaaScaleY(MsaaSamples msaa) { return msaa == MsaaSamples::k1x ? 1u : 2u; }

constexpr std::optional<MsaaSamples> MsaaFromSampleCount(uint32_t sample_count) {
  switch (sample_count) {
    case 1:
      return MsaaSamples::k1x;
    case 2:
      return MsaaSamples::k2x;
    case 4:
      return MsaaSamples::k4x;
    default:
      return std::nullopt;
  }
}

constexpr std::string_view MsaaName(MsaaSamples msaa) {
  switch (msaa) {
    case MsaaSamples::k1x:
      return "1x";
    case MsaaSamples::k2x:
      return "2x";
    case MsaaSamples::k4x:
      return "4x";
  }
  return "?";
}

// A position in samples (inside a pixel, or inside a surface).
struct SamplePosition {
  uint32_t x_samples = 0;
  uint32_t y_samples = 0;
  friend constexpr bool operator==(const SamplePosition&, const SamplePosition&) = default;
};

namespace edram_detail {
// Prints the failed condition and its operands to stderr and aborts (programmer error, docs/architecture.md).
[[noreturn]] void CheckFailed(const char* condition, uint32_t value, uint32_t limit);
constexpr void Check(bool ok, const char* condition, uint32_t value, uint32_t limit) {
  if (!ok) CheckFailed(condition, value, limit);
}
}  // namespace edram_detail

// Where sample `sample` of a pixel is stored, relative to the pixel's first sample. Sample index bits:
// x = bit 1, y = bit 0, so 0 = (0,0), 1 = (0,1) below it, 2 = (1,0), 3 = (1,1) (XeEdramOffsetBytes).
// Requires sample < SampleCount(msaa).
constexpr SamplePosition MsaaSampleOffset(MsaaSamples msaa, uint32_t sample) {
  edram_detail::Check(sample < SampleCount(msaa), "sample < SampleCount(msaa)", sample, SampleCount(msaa));
  return {(sample >> 1) & 1u, sample & 1u};
}

// Position of a sample in the surface's sample grid.
constexpr SamplePosition SurfaceSamplePosition(MsaaSamples msaa, uint32_t x_px, uint32_t y_px,
                                               uint32_t sample) {
  const SamplePosition offset = MsaaSampleOffset(msaa, sample);
  return {x_px * MsaaScaleX(msaa) + offset.x_samples, y_px * MsaaScaleY(msaa) + offset.y_samples};
}

// --- One surface ---------------------------------------------------------------------------------------

// GetSurfacePitchTiles (Xenia xenos.h): ceil(pitch_px * (4x ? 2 : 1) / 80) * (64bpp ? 2 : 1).
// A 256-px 1x 32bpp surface is 4 tiles (320 sample columns) wide.
constexpr uint32_t SurfacePitchTiles(uint32_t pitch_px, MsaaSamples msaa, bool is_64bpp) {
  const uint32_t width_samples = pitch_px * MsaaScaleX(msaa);
  const uint32_t columns_tiles = (width_samples + kEdramTileWidthSamples - 1) / kEdramTileWidthSamples;
  return columns_tiles * (is_64bpp ? 2u : 1u);
}

// Tile rows: ceil(height_px * (>= 2x ? 2 : 1) / 16) (docs/evidence/xenos.md §4.2, XGSurfaceSize order).
constexpr uint32_t SurfaceTileRows(uint32_t height_px, MsaaSamples msaa) {
  const uint32_t height_samples = height_px * MsaaScaleY(msaa);
  return (height_samples + kEdramTileHeightSamples - 1) / kEdramTileHeightSamples;
}

constexpr uint32_t SurfaceTiles(uint32_t width_px, uint32_t height_px, MsaaSamples msaa, bool is_64bpp) {
  return SurfacePitchTiles(width_px, msaa, is_64bpp) * SurfaceTileRows(height_px, msaa);
}

// Pixels covered by one tile row (16 sample rows).
constexpr uint32_t TileRowHeightPx(MsaaSamples msaa) { return kEdramTileHeightSamples / MsaaScaleY(msaa); }

// One surface as RB_SURFACE_INFO + RB_COLOR_INFO / RB_DEPTH_INFO describe it.
struct EdramSurface {
  uint32_t base_tiles = 0;  // color_base / depth_base (11 bits; larger values wrap)
  uint32_t pitch_px = 0;    // surface_pitch
  MsaaSamples msaa = MsaaSamples::k1x;
  bool is_64bpp = false;  // colour only; depth is always 32bpp
  bool is_depth = false;
};

constexpr uint32_t BytesPerSample(const EdramSurface& surface) { return surface.is_64bpp ? 8u : 4u; }

// Dword address of a sample (XeEdramOffsetBytes, docs/evidence/xenos.md §4.1):
//   tile = base + (sy / 16) * pitch_tiles + sx / tw,   tw = 80 (32bpp) or 40 (64bpp)
//   (ix, iy) = (sx mod tw, sy mod 16); depth: ix = (ix + 40) mod 80 (the two halves swapped)
//   dword = (tile mod 2048) * 1280 + (iy * tw + ix) * (32bpp ? 1 : 2)
// Requires x_px < pitch_px <= 8192, y_px < 8192, sample < SampleCount(msaa), and not (64bpp and depth).
constexpr uint32_t EdramSampleDwordAddress(const EdramSurface& surface, uint32_t x_px, uint32_t y_px,
                                           uint32_t sample) {
  using edram_detail::Check;
  Check(surface.pitch_px <= kEdramMaxSurfaceWidthPx, "pitch_px <= kEdramMaxSurfaceWidthPx", surface.pitch_px,
        kEdramMaxSurfaceWidthPx);
  Check(x_px < surface.pitch_px, "x_px < pitch_px", x_px, surface.pitch_px);
  Check(y_px < kEdramMaxSurfaceHeightPx, "y_px < kEdramMaxSurfaceHeightPx", y_px, kEdramMaxSurfaceHeightPx);
  Check(!(surface.is_depth && surface.is_64bpp), "depth surfaces are 32bpp (is_64bpp must be 0)", 1, 0);
  const SamplePosition position = SurfaceSamplePosition(surface.msaa, x_px, y_px, sample);
  const uint32_t tile_width_samples = surface.is_64bpp ? kEdramTileWidthSamples64bpp : kEdramTileWidthSamples;
  const uint32_t pitch_tiles = SurfacePitchTiles(surface.pitch_px, surface.msaa, surface.is_64bpp);
  const uint32_t tile = surface.base_tiles + (position.y_samples / kEdramTileHeightSamples) * pitch_tiles +
                        position.x_samples / tile_width_samples;
  uint32_t ix = position.x_samples % tile_width_samples;
  const uint32_t iy = position.y_samples % kEdramTileHeightSamples;
  if (surface.is_depth) ix = (ix + kEdramDepthHalfTileSamples) % kEdramTileWidthSamples;
  const uint32_t dwords_per_sample = surface.is_64bpp ? 2u : 1u;
  return (tile % kEdramTileCount) * kEdramTileDwords + (iy * tile_width_samples + ix) * dwords_per_sample;
}

// Byte address in [0, kEdramSizeBytes); a 64bpp sample occupies 8 bytes from here.
constexpr uint32_t EdramSampleByteAddress(const EdramSurface& surface, uint32_t x_px, uint32_t y_px,
                                          uint32_t sample) {
  return EdramSampleDwordAddress(surface, x_px, y_px, sample) * 4u;
}

// --- A render-target set -------------------------------------------------------------------------------

// Up to 4 colour targets and an optional depth/stencil, sharing width (= pitch), height and MSAA.
struct RenderTargetSet {
  uint32_t width_px = 0;
  uint32_t height_px = 0;
  MsaaSamples msaa = MsaaSamples::k1x;
  std::array<ColorFormat, kEdramMaxColorTargets> color_formats{};
  uint32_t color_count = 0;
  std::optional<DepthFormat> depth_format;
};

// Why a set cannot be described (input errors; the CLI turns them into messages).
enum class RenderTargetSetError : uint8_t {
  kNone,
  kWidthOutOfRange,   // not in 1..kEdramMaxSurfaceWidthPx
  kHeightOutOfRange,  // not in 1..kEdramMaxSurfaceHeightPx
  kTooManyColorTargets,
  kNoSurfaces,
};

constexpr RenderTargetSetError ValidateRenderTargetSet(const RenderTargetSet& set) {
  if (set.width_px == 0 || set.width_px > kEdramMaxSurfaceWidthPx)
    return RenderTargetSetError::kWidthOutOfRange;
  if (set.height_px == 0 || set.height_px > kEdramMaxSurfaceHeightPx) {
    return RenderTargetSetError::kHeightOutOfRange;
  }
  if (set.color_count > kEdramMaxColorTargets) return RenderTargetSetError::kTooManyColorTargets;
  if (set.color_count == 0 && !set.depth_format) return RenderTargetSetError::kNoSurfaces;
  return RenderTargetSetError::kNone;
}

// One surface of a set. Surfaces are listed colour 0..color_count-1, then depth.
struct EdramSurfaceFootprint {
  bool is_depth = false;
  uint32_t slot = 0;  // colour RT index 0..3; 0 for depth
  bool is_64bpp = false;
  uint32_t pitch_tiles = 0;
  uint32_t tile_rows = 0;
  uint32_t tiles = 0;
  uint32_t base_tiles = 0;  // suggested base: consecutive in list order (see EdramFootprint::fits)

  constexpr uint32_t BytesPerPixel() const { return is_64bpp ? 8u : 4u; }
};

struct EdramFootprint {
  std::array<EdramSurfaceFootprint, kEdramMaxSurfaces> surfaces{};
  uint32_t surface_count = 0;
  uint32_t tile_rows = 0;        // shared by every surface
  uint32_t row_pitch_tiles = 0;  // sum of the surfaces' pitch tiles: the tiles one tile row of the set needs
  uint32_t total_tiles = 0;      // sum of the surfaces' tiles
  bool fits = false;             // total_tiles <= 2048; then the suggested bases do not overlap
};

// The tiles of every surface and a suggested placement: consecutive bases in list order, colour 0..3 then
// depth, starting at tile 0. This order is a choice; [REXNOTE] in docs/evidence/halo3.md §1.5 suggests Halo 3
// put depth at 0 and its two 600-tile colour targets at 608 and 1216. Requires ValidateRenderTargetSet ==
// kNone.
constexpr EdramFootprint ComputeEdramFootprint(const RenderTargetSet& set) {
  edram_detail::Check(ValidateRenderTargetSet(set) == RenderTargetSetError::kNone,
                      "ValidateRenderTargetSet(set) == kNone",
                      static_cast<uint32_t>(ValidateRenderTargetSet(set)), 0);
  EdramFootprint footprint;
  footprint.tile_rows = SurfaceTileRows(set.height_px, set.msaa);
  const auto add_surface = [&](bool is_depth, uint32_t slot, bool is_64bpp) {
    EdramSurfaceFootprint& surface = footprint.surfaces[footprint.surface_count++];
    surface.is_depth = is_depth;
    surface.slot = slot;
    surface.is_64bpp = is_64bpp;
    surface.pitch_tiles = SurfacePitchTiles(set.width_px, set.msaa, is_64bpp);
    surface.tile_rows = footprint.tile_rows;
    surface.tiles = surface.pitch_tiles * surface.tile_rows;
    surface.base_tiles = footprint.total_tiles;
    footprint.row_pitch_tiles += surface.pitch_tiles;
    footprint.total_tiles += surface.tiles;
  };
  for (uint32_t i = 0; i < set.color_count; ++i)
    add_surface(false, i, Traits(set.color_formats[i]).Is64bpp());
  if (set.depth_format) add_surface(true, 0, false);  // both depth formats are 32bpp (format_traits.h)
  footprint.fits = footprint.total_tiles <= kEdramTileCount;
  return footprint;
}

// --- Predicated tiling ---------------------------------------------------------------------------------

// The screen split into horizontal bands of whole tile rows, each band small enough that every surface of
// the set fits in EDRAM at once. rows_per_band = floor(2048 / row_pitch_tiles); bands = ceil(tile_rows /
// rows_per_band). A set that fits is one band. When one tile row of the set alone needs more than 2048
// tiles the split is impossible: possible = false, bands = 0. The last band may be shorter.
// Band heights are whole tile rows (16 px at 1x, 8 px at 2x/4x), so always multiples of the 8-px resolve
// granularity (Xenia kResolveAlignmentPixels, docs/evidence/xenos.md §4.3).
struct PredicatedTilingPlan {
  bool possible = false;
  uint32_t bands = 0;           // horizontal bands, each one pass over the draws
  uint32_t rows_per_band = 0;   // tile rows in every band but possibly the last
  uint32_t band_height_px = 0;  // pixels in every band but possibly the last (<= the set's height)
  uint32_t height_px = 0;       // the set's height, to cut the last band
  // Suggested base of each surface's band storage (footprint surface order): consecutive, from tile 0.
  std::array<uint32_t, kEdramMaxSurfaces> band_base_tiles{};
  uint32_t band_tiles = 0;  // tiles one full band of the whole set uses (<= 2048 when possible)
};

constexpr PredicatedTilingPlan PlanPredicatedTiling(const EdramFootprint& footprint, uint32_t height_px,
                                                    MsaaSamples msaa) {
  PredicatedTilingPlan plan;
  plan.height_px = height_px;
  if (footprint.row_pitch_tiles == 0 || footprint.row_pitch_tiles > kEdramTileCount) return plan;
  const uint32_t max_rows = kEdramTileCount / footprint.row_pitch_tiles;  // >= 1 here
  plan.possible = true;
  plan.rows_per_band = max_rows < footprint.tile_rows ? max_rows : footprint.tile_rows;
  plan.bands = (footprint.tile_rows + plan.rows_per_band - 1) / plan.rows_per_band;
  const uint32_t band_px = plan.rows_per_band * TileRowHeightPx(msaa);
  plan.band_height_px = band_px < height_px ? band_px : height_px;
  uint32_t base = 0;
  for (uint32_t i = 0; i < footprint.surface_count; ++i) {
    plan.band_base_tiles[i] = base;
    base += footprint.surfaces[i].pitch_tiles * plan.rows_per_band;
  }
  plan.band_tiles = base;
  return plan;
}

constexpr PredicatedTilingPlan PlanPredicatedTiling(const RenderTargetSet& set) {
  return PlanPredicatedTiling(ComputeEdramFootprint(set), set.height_px, set.msaa);
}

// Rows [y_begin_px, y_end_px) of band `band` (< bands).
struct PixelRowRange {
  uint32_t y_begin_px = 0;
  uint32_t y_end_px = 0;
};
constexpr PixelRowRange BandRows(const PredicatedTilingPlan& plan, uint32_t band) {
  edram_detail::Check(band < plan.bands, "band < plan.bands", band, plan.bands);
  const uint32_t begin = band * plan.band_height_px;
  const uint32_t end = begin + plan.band_height_px;
  return {begin, end < plan.height_px ? end : plan.height_px};
}

}  // namespace xs::formats
