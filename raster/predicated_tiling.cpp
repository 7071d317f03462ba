// Executing a pass (llvmpipe's lp_rast): the target set is placed in EDRAM, in horizontal bands when it
// exceeds the budget (predicated tiling: every command runs once per band, each band copied out before the
// next reuses the tiles); in each band the bins run in parallel, each bin's commands in submission order.
#include <algorithm>
#include <memory>
#include <variant>
#include <vector>

#include "raster/band_context.h"
#include "raster/block_execute.h"
#include "raster/block_reference.h"
#include "raster/renderer.h"
#include "raster/renderer_impl.h"
#include "xenos_formats/edram.h"
#include "xenos_formats/format_traits.h"

namespace xs::raster {
namespace {

void ClearRect(const BandContext& band, const ClearCommand& clear, const BinRect& rect) {
  const bool depth = clear.target < 0;
  if (depth && !band.targets->depth) return;
  if (!depth && clear.target >= static_cast<int>(band.targets->colors.size())) return;
  const SurfaceAddressing& addressing = depth ? band.depth_addressing : band.color_addressing[clear.target];
  uint32_t* data = band.edram;
  for (int32_t y = rect.y0; y < rect.y1; ++y) {
    for (int32_t x = rect.x0; x < rect.x1; ++x) {
      for (uint32_t s = 0; s < band.samples; ++s) {
        const uint32_t a =
            addressing.DwordAddress(static_cast<uint32_t>(x), static_cast<uint32_t>(y - band.band_y0), s);
        data[a] = clear.bits.lo;
        if (addressing.Is64bpp()) data[a + 1] = clear.bits.hi;
      }
    }
  }
}

void RestoreDepthRect(const BandContext& band, const SurfaceImage& image, const BinRect& rect) {
  if (!band.targets->depth) return;
  uint32_t* data = band.edram;
  for (int32_t y = rect.y0; y < rect.y1; ++y)
    for (int32_t x = rect.x0; x < rect.x1; ++x)
      for (uint32_t s = 0; s < band.samples; ++s)
        data[band.depth_addressing.DwordAddress(static_cast<uint32_t>(x),
                                                static_cast<uint32_t>(y - band.band_y0), s)] =
            image.words[image.WordIndex(static_cast<uint32_t>(x), static_cast<uint32_t>(y), s)];
}

// Every command of the pass over bin `bin`'s pixels within the band's rows [band_begin, band_end).
void ExecuteBin(const std::vector<Command>& commands, const BandContext& band, int bins_x, int bin,
                int32_t band_begin, int32_t band_end) {
  const int bin_px = band.options->bin_tile_px;
  const int bxi = bin % bins_x, byi = bin / bins_x;
  BinRect rect{bxi * bin_px, byi * bin_px,
               std::min<int32_t>((bxi + 1) * bin_px, static_cast<int32_t>(band.targets->width_px)),
               std::min<int32_t>((byi + 1) * bin_px, static_cast<int32_t>(band.targets->height_px))};
  rect.y0 = std::max(rect.y0, band_begin);
  rect.y1 = std::min(rect.y1, band_end);
  if (rect.y0 >= rect.y1) return;
  // Per-thread shader I/O blocks, reused across bins and passes (their contents are rewritten per block).
  thread_local std::unique_ptr<PixelInputs> in = std::make_unique<PixelInputs>();
  thread_local std::unique_ptr<PixelOutputs> out = std::make_unique<PixelOutputs>();
  const auto draw_triangle = band.options->reference ? DrawTriangleReference : DrawTriangleFast;
  for (const Command& command : commands) {
    if (const auto* clear = std::get_if<ClearCommand>(&command)) {
      ClearRect(band, *clear, rect);
      continue;
    }
    if (const auto* restore = std::get_if<RestoreDepthCommand>(&command)) {
      RestoreDepthRect(band, *restore->image, rect);
      continue;
    }
    const DrawRecord& draw = std::get<DrawRecord>(command);
    if (const TileMask* mask = draw.state.tile_mask.get()) {  // each on run of the bin, pixel-exactly
      thread_local std::vector<MaskRect> runs;
      MaskedRects(*mask, rect.x0, rect.y0, rect.x1, rect.y1, runs);
      for (const DrawRecord::Chunk& chunk : draw.chunks)
        for (uint32_t k = chunk.bin_start[bin]; k < chunk.bin_start[bin + 1]; ++k)
          for (const MaskRect& r : runs)
            draw_triangle(band, draw, chunk.triangles[chunk.bin_triangles[k]], chunk.attributes.data(),
                          BinRect{r.x0, r.y0, r.x1, r.y1}, *in, *out);
      continue;
    }
    for (const DrawRecord::Chunk& chunk : draw.chunks) {
      for (uint32_t k = chunk.bin_start[bin]; k < chunk.bin_start[bin + 1]; ++k)
        draw_triangle(band, draw, chunk.triangles[chunk.bin_triangles[k]], chunk.attributes.data(), rect, *in,
                      *out);
    }
  }
}

}  // namespace

PassOutput Renderer::EndPass(bool copy_out) {
  Impl& impl = *impl_;
  const TargetSetup& targets = impl.targets;
  PassOutput output;
  // EDRAM placement: the set's footprint; predicated tiling in horizontal bands when it exceeds the budget.
  RenderTargetSet set;
  set.width_px = targets.width_px;
  set.height_px = targets.height_px;
  set.msaa = targets.msaa;
  set.color_count = static_cast<uint32_t>(targets.colors.size());
  for (std::size_t i = 0; i < targets.colors.size(); ++i) set.color_formats[i] = targets.colors[i].format;
  set.depth_format = targets.depth;
  const EdramFootprint footprint = ComputeEdramFootprint(set);
  const uint32_t budget = std::min<uint32_t>(options_.edram_tiles, kEdramTileCount);
  uint32_t rows_per_band = footprint.tile_rows;
  if (footprint.total_tiles > budget)
    rows_per_band = std::max<uint32_t>(1, budget / footprint.row_pitch_tiles);
  const uint32_t band_height_px = rows_per_band * TileRowHeightPx(targets.msaa);
  const uint32_t passes = (targets.height_px + band_height_px - 1) / band_height_px;
  impl.stats.passes = passes;
  impl.stats.edram_tiles = footprint.total_tiles;

  // Output images.
  const uint32_t samples = impl.samples;
  const bool allocate = copy_out || passes > 1;
  for (const ColorTargetSetup& c : targets.colors) {
    if (!allocate) break;
    SurfaceImage image;
    image.color_format = c.format;
    image.width_px = targets.width_px;
    image.height_px = targets.height_px;
    image.samples = samples;
    image.words_per_sample = Traits(c.format).Is64bpp() ? 2 : 1;
    image.words.assign(
        static_cast<std::size_t>(image.width_px) * image.height_px * samples * image.words_per_sample, 0);
    output.colors.push_back(std::move(image));
  }
  if (targets.depth && allocate) {
    SurfaceImage image;
    image.is_depth = true;
    image.depth_format = *targets.depth;
    image.width_px = targets.width_px;
    image.height_px = targets.height_px;
    image.samples = samples;
    image.words.assign(static_cast<std::size_t>(image.width_px) * image.height_px * samples, 0);
    output.depth = std::move(image);
  }

  const int bin_count = impl.bins_x * impl.bins_y;
  std::vector<SurfaceAddressing> color_addressing;
  BandContext context;
  context.options = &impl.options;
  context.targets = &targets;
  context.edram = impl.edram.Data();
  context.samples = samples;
  context.sample_offsets = impl.sample_offsets.data();
  for (uint32_t band = 0; band < passes; ++band) {
    const int32_t band_begin = static_cast<int32_t>(band * band_height_px);
    const int32_t band_end = static_cast<int32_t>(std::min(targets.height_px, (band + 1) * band_height_px));
    const uint32_t band_rows = static_cast<uint32_t>(band_end - band_begin);
    // Surfaces placed consecutively from tile 0, in footprint order (colour 0..3, then depth).
    color_addressing.clear();
    uint32_t base = 0;
    for (std::size_t i = 0; i < footprint.surface_count; ++i) {
      const EdramSurfaceFootprint& f = footprint.surfaces[i];
      EdramSurface surface{base, targets.width_px, targets.msaa, f.is_64bpp, f.is_depth};
      if (f.is_depth) {
        context.depth_addressing = SurfaceAddressing(surface, band_rows);
      } else {
        color_addressing.emplace_back(surface, band_rows);
      }
      base += f.pitch_tiles * rows_per_band;
    }
    context.color_addressing = color_addressing.data();
    context.band_y0 = band_begin;
    impl.RunParallel(static_cast<uint64_t>(bin_count), [&](uint64_t bin) {
      ExecuteBin(impl.commands, context, impl.bins_x, static_cast<int>(bin), band_begin, band_end);
    });
    if (!copy_out && passes == 1) break;
    // Raw copy-out of the band (a 1-sample, no-conversion resolve of every sample).
    const uint32_t* data = impl.edram.Data();
    for (std::size_t t = 0; t < output.colors.size(); ++t) {
      SurfaceImage& image = output.colors[t];
      for (uint32_t y = static_cast<uint32_t>(band_begin); y < static_cast<uint32_t>(band_end); ++y)
        for (uint32_t x = 0; x < image.width_px; ++x)
          for (uint32_t s = 0; s < samples; ++s) {
            const uint32_t a = color_addressing[t].DwordAddress(x, y - static_cast<uint32_t>(band_begin), s);
            const uint32_t w = image.WordIndex(x, y, s);
            image.words[w] = data[a];
            if (image.words_per_sample == 2) image.words[w + 1] = data[a + 1];
          }
    }
    if (output.depth) {
      SurfaceImage& image = *output.depth;
      for (uint32_t y = static_cast<uint32_t>(band_begin); y < static_cast<uint32_t>(band_end); ++y)
        for (uint32_t x = 0; x < image.width_px; ++x)
          for (uint32_t s = 0; s < samples; ++s)
            image.words[image.WordIndex(x, y, s)] =
                data[context.depth_addressing.DwordAddress(x, y - static_cast<uint32_t>(band_begin), s)];
    }
  }
  output.stats = impl.stats;
  impl.commands.clear();
  impl.in_pass = false;
  return output;
}

}  // namespace xs::raster
