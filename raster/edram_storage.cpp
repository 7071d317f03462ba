#include "raster/edram_storage.h"

namespace xs::raster {

SurfaceAddressing::SurfaceAddressing(const formats::EdramSurface& surface, uint32_t height_px)
    : base_dwords_((surface.base_tiles % formats::kEdramTileCount) * formats::kEdramTileDwords),
      scale_x_(formats::MsaaScaleX(surface.msaa)),
      scale_y_(formats::MsaaScaleY(surface.msaa)),
      is_64bpp_(surface.is_64bpp) {
  const uint32_t tile_width =
      surface.is_64bpp ? formats::kEdramTileWidthSamples64bpp : formats::kEdramTileWidthSamples;
  const uint32_t dwords_per_sample = surface.is_64bpp ? 2u : 1u;
  const uint32_t pitch_tiles = formats::SurfacePitchTiles(surface.pitch_px, surface.msaa, surface.is_64bpp);
  const uint32_t sample_rows = height_px * scale_y_;
  const uint32_t sample_columns = surface.pitch_px * scale_x_;
  row_.resize(sample_rows);
  for (uint32_t sy = 0; sy < sample_rows; ++sy) {
    const uint64_t tile_part =
        uint64_t{sy / formats::kEdramTileHeightSamples} * pitch_tiles * formats::kEdramTileDwords;
    const uint64_t inner = uint64_t{sy % formats::kEdramTileHeightSamples} * tile_width * dwords_per_sample;
    row_[sy] = static_cast<uint32_t>((tile_part + inner) % EdramStorage::kDwords);
  }
  column_.resize(sample_columns);
  for (uint32_t sx = 0; sx < sample_columns; ++sx) {
    uint32_t ix = sx % tile_width;
    if (surface.is_depth) ix = (ix + formats::kEdramDepthHalfTileSamples) % formats::kEdramTileWidthSamples;
    const uint64_t tile_part = uint64_t{sx / tile_width} * formats::kEdramTileDwords;
    column_[sx] =
        static_cast<uint32_t>((tile_part + uint64_t{ix} * dwords_per_sample) % EdramStorage::kDwords);
  }
  run_.assign(sample_columns, 1u);
  for (uint32_t sx = sample_columns; sx-- > 1;)
    if (column_[sx] == column_[sx - 1] + 1u) run_[sx - 1] = run_[sx] + 1u;
}

}  // namespace xs::raster
