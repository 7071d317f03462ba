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
#include "raster/depth_stencil_test.h"
#include "raster/renderer.h"
#include "raster/renderer_impl.h"
#include "xenos_formats/edram.h"
#include "xenos_formats/format_traits.h"

namespace xs::raster {

formats::RenderTargetSet RenderTargetSetOf(const TargetSetup& targets) {
  formats::RenderTargetSet set;
  set.width_px = targets.width_px;
  set.height_px = targets.height_px;
  set.msaa = targets.msaa;
  set.color_count = static_cast<uint32_t>(targets.colors.size());
  for (std::size_t i = 0; i < targets.colors.size(); ++i) set.color_formats[i] = targets.colors[i].format;
  set.depth_format = targets.depth;
  return set;
}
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

// Hidden-layer discard (llvmpipe's, fast path only): a draw that overwrites every sample of the rectangle
// on every bound colour target without reading them (no blend, full write mask, no discard, no alpha test)
// and without depth/stencil work, with one triangle covering the whole rectangle, makes the colour writes
// of everything before it there dead. So the commands before it that only write colour (clears of colour
// targets, draws without depth/stencil work) and that draw's earlier triangles are skipped. Nothing reads
// EDRAM inside a pass except blending, which then reads the covering draw's result; the bytes are the same
// (tests/raster/hidden_layer_test.cpp compares with the reference path, which never skips).
bool OverwritesColour(const BandContext& band, const DrawRecord& draw) {
  if (HasDepthWork(band, draw) || draw.shader->MayDiscard() || draw.shader->WritesDepth() ||
      draw.state.alpha_test.enable || draw.state.tile_mask)
    return false;
  const int targets = static_cast<int>(band.targets->colors.size());
  if (draw.color_outputs < targets) return false;
  for (int t = 0; t < targets; ++t)
    if (draw.state.blend[t].enable || (draw.state.blend[t].write_mask & 0xF) != 0xF) return false;
  return true;
}

// Whether `tri` covers every sample position of every pixel of `rect` (its clipped bounds contain the
// rectangle and every edge is non-negative at the rectangle's subpixel corners, fill-rule bias included).
bool CoversRect(const TriangleSetup& tri, const BinRect& rect) {
  if (tri.x0_px > rect.x0 || tri.y0_px > rect.y0 || tri.x1_px < rect.x1 || tri.y1_px < rect.y1) return false;
  const int64_t x_lo = int64_t{rect.x0} * kSubpixelScale, y_lo = int64_t{rect.y0} * kSubpixelScale;
  const int64_t x_hi = int64_t{rect.x1} * kSubpixelScale - 1, y_hi = int64_t{rect.y1} * kSubpixelScale - 1;
  for (int e = 0; e < 3; ++e) {
    const int64_t base = tri.a[e] * x_lo + tri.b[e] * y_lo + tri.c[e] + tri.bias[e];
    const int64_t da = tri.a[e] * (x_hi - x_lo), db = tri.b[e] * (y_hi - y_lo);
    if (base + std::min<int64_t>(da, 0) + std::min<int64_t>(db, 0) < 0) return false;
  }
  return true;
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
  // The last covering triangle (hidden-layer discard above): command index and, in its draw, chunk and
  // position in the bin's list; execution starts there for colour-only commands.
  size_t cover_command = 0, cover_chunk = 0;
  uint32_t cover_k = 0;
  bool cover = false;
  for (size_t i = commands.size(); i-- > 0 && !band.options->reference && !cover;) {
    const auto* draw = std::get_if<DrawRecord>(&commands[i]);
    if (draw == nullptr || !OverwritesColour(band, *draw)) continue;
    for (size_t c = draw->chunks.size(); c-- > 0 && !cover;) {
      const DrawRecord::Chunk& chunk = draw->chunks[c];
      for (uint32_t k = chunk.bin_start[bin + 1]; k-- > chunk.bin_start[bin];)
        if (CoversRect(chunk.triangles[chunk.bin_triangles[k]], rect)) {
          cover = true, cover_command = i, cover_chunk = c, cover_k = k;
          break;
        }
    }
  }
  for (size_t i = 0; i < commands.size(); ++i) {
    const Command& command = commands[i];
    if (cover && i < cover_command) {
      if (const auto* clear = std::get_if<ClearCommand>(&command); clear != nullptr && clear->target >= 0)
        continue;
      if (const auto* draw = std::get_if<DrawRecord>(&command); draw != nullptr && !HasDepthWork(band, *draw))
        continue;
    }
    if (cover && i == cover_command) {
      const DrawRecord& draw = std::get<DrawRecord>(command);
      for (size_t c = cover_chunk; c < draw.chunks.size(); ++c) {
        const DrawRecord::Chunk& chunk = draw.chunks[c];
        for (uint32_t k = c == cover_chunk ? cover_k : chunk.bin_start[bin]; k < chunk.bin_start[bin + 1];
             ++k)
          draw_triangle(band, draw, chunk.triangles[chunk.bin_triangles[k]], chunk.attributes.data(), rect,
                        *in, *out);
      }
      continue;
    }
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
  const formats::RenderTargetSet set = RenderTargetSetOf(targets);
  const formats::EdramFootprint footprint = formats::ComputeEdramFootprint(set);
  const uint32_t budget = std::min<uint32_t>(options_.edram_tiles, formats::kEdramTileCount);
  uint32_t rows_per_band = footprint.tile_rows;
  if (footprint.total_tiles > budget)
    rows_per_band = std::max<uint32_t>(1, budget / footprint.row_pitch_tiles);
  const uint32_t band_height_px = rows_per_band * formats::TileRowHeightPx(targets.msaa);
  const uint32_t bands = (targets.height_px + band_height_px - 1) / band_height_px;
  impl.stats.bands = bands;
  impl.stats.edram_tiles = footprint.total_tiles;

  // Output images.
  const uint32_t samples = impl.samples;
  const bool allocate = copy_out || bands > 1;
  for (const ColorTargetSetup& c : targets.colors) {
    if (!allocate) break;
    SurfaceImage image;
    image.color_format = c.format;
    image.width_px = targets.width_px;
    image.height_px = targets.height_px;
    image.samples = samples;
    image.words_per_sample = formats::Traits(c.format).Is64bpp() ? 2 : 1;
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
  for (uint32_t band = 0; band < bands; ++band) {
    const int32_t band_begin = static_cast<int32_t>(band * band_height_px);
    const int32_t band_end = static_cast<int32_t>(std::min(targets.height_px, (band + 1) * band_height_px));
    const uint32_t band_rows = static_cast<uint32_t>(band_end - band_begin);
    // Surfaces placed consecutively from tile 0, in footprint order (colour 0..3, then depth).
    color_addressing.clear();
    uint32_t base = 0;
    for (std::size_t i = 0; i < footprint.surface_count; ++i) {
      const formats::EdramSurfaceFootprint& f = footprint.surfaces[i];
      formats::EdramSurface surface{base, targets.width_px, targets.msaa, f.is_64bpp, f.is_depth};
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
    if (!copy_out && bands == 1) break;
    // Raw copy-out of the band (a 1-sample, no-conversion resolve of every sample). 1x 32bpp surfaces row
    // by row in runs of consecutive dwords (SurfaceAddressing::RowRun: the same words as DwordAddress).
    const uint32_t* data = impl.edram.Data();
    const auto copy_rows = [&](const SurfaceAddressing& addressing, SurfaceImage& image) {
      if (!addressing.RowRuns()) return false;
      for (uint32_t y = static_cast<uint32_t>(band_begin); y < static_cast<uint32_t>(band_end); ++y) {
        for (uint32_t x = 0; x < image.width_px;) {
          uint32_t a = 0;
          const uint32_t run =
              std::min(addressing.RowRun(x, y - static_cast<uint32_t>(band_begin), &a), image.width_px - x);
          std::copy_n(data + a, run, image.words.begin() + image.WordIndex(x, y, 0));
          x += run;
        }
      }
      return true;
    };
    for (std::size_t t = 0; t < output.colors.size(); ++t) {
      SurfaceImage& image = output.colors[t];
      if (copy_rows(color_addressing[t], image)) continue;
      for (uint32_t y = static_cast<uint32_t>(band_begin); y < static_cast<uint32_t>(band_end); ++y)
        for (uint32_t x = 0; x < image.width_px; ++x)
          for (uint32_t s = 0; s < samples; ++s) {
            const uint32_t a = color_addressing[t].DwordAddress(x, y - static_cast<uint32_t>(band_begin), s);
            const uint32_t w = image.WordIndex(x, y, s);
            image.words[w] = data[a];
            if (image.words_per_sample == 2) image.words[w + 1] = data[a + 1];
          }
    }
    if (output.depth && !copy_rows(context.depth_addressing, *output.depth)) {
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
