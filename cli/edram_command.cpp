// `xenoscope edram`: the EDRAM footprint of a render-target set, as a table or JSON. Parsing and printing
// only; the arithmetic is xenos_formats/edram.h.
//   xenoscope edram --width W --height H [--msaa 1|2|4] --color FMT[,FMT...] [--depth d24s8|d24fs8] [--json]
#include <charconv>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cli/cli_common.h"
#include "cli/commands.h"
#include "xenos_formats/color_format.h"
#include "xenos_formats/edram.h"

namespace xs::cli {
namespace {

constexpr const char* kCommand = "edram";  // as in "xenoscope edram: ..."

struct EdramOptions {
  std::string width;
  std::string height;
  std::string msaa = "1";
  std::vector<std::string> colors;
  std::string depth;
  bool json = false;
};

// A decimal integer in [1, max]; anything else (sign, blanks, hex, overflow) is rejected.
std::optional<uint32_t> ParseSize(std::string_view text, uint32_t max) {
  uint32_t value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (text.empty() || ec != std::errc() || ptr != end || value == 0 || value > max) return std::nullopt;
  return value;
}

std::string AcceptedDepthFormatNames() {
  std::string names;
  for (formats::DepthFormat format : formats::kAllDepthFormats) {
    if (!names.empty()) names += ", ";
    names += formats::DepthFormatName(format);
  }
  return names;
}

// Parses and validates every option; on failure prints the one-line error and returns nullopt.
std::optional<formats::RenderTargetSet> ParseSet(const EdramOptions& options) {
  formats::RenderTargetSet set;
  const std::optional<uint32_t> width = ParseSize(options.width, formats::kEdramMaxSurfaceWidthPx);
  if (!width) {
    PrintError(kCommand, "--width must be an integer in 1.." +
                             std::to_string(formats::kEdramMaxSurfaceWidthPx) + ", got '" + options.width +
                             "'");
    return std::nullopt;
  }
  const std::optional<uint32_t> height = ParseSize(options.height, formats::kEdramMaxSurfaceHeightPx);
  if (!height) {
    PrintError(kCommand, "--height must be an integer in 1.." +
                             std::to_string(formats::kEdramMaxSurfaceHeightPx) + ", got '" + options.height +
                             "'");
    return std::nullopt;
  }
  const std::optional<uint32_t> sample_count = ParseSize(options.msaa, 4);
  const std::optional<formats::MsaaSamples> msaa =
      sample_count ? formats::MsaaFromSampleCount(*sample_count) : std::nullopt;
  if (!msaa) {
    PrintError(kCommand, "--msaa must be 1, 2 or 4, got '" + options.msaa + "'");
    return std::nullopt;
  }
  if (options.colors.size() > formats::kEdramMaxColorTargets) {
    PrintError(kCommand, "--color lists " + std::to_string(options.colors.size()) + " formats; at most " +
                             std::to_string(formats::kEdramMaxColorTargets) + " colour render targets");
    return std::nullopt;
  }
  for (const std::string& name : options.colors) {
    const std::optional<formats::ColorFormat> format = formats::ParseColorFormat(name);
    if (!format) {
      PrintError(kCommand,
                 "unknown colour format '" + name + "' (accepted: " + formats::ColorFormatNameList() + ")");
      return std::nullopt;
    }
    set.color_formats[set.color_count++] = *format;
  }
  if (!options.depth.empty()) {
    set.depth_format = formats::ParseDepthFormat(options.depth);
    if (!set.depth_format) {
      PrintError(kCommand, "unknown depth format '" + options.depth +
                               "' (accepted: " + AcceptedDepthFormatNames() + ")");
      return std::nullopt;
    }
  }
  set.width_px = *width;
  set.height_px = *height;
  set.msaa = *msaa;
  if (formats::ValidateRenderTargetSet(set) != formats::RenderTargetSetError::kNone) {
    PrintError(kCommand, "invalid render-target set");  // unreachable after the checks above
    return std::nullopt;
  }
  return set;
}

std::string SurfaceName(const formats::EdramSurfaceFootprint& surface) {
  return surface.is_depth ? std::string("depth") : "color" + std::to_string(surface.slot);
}

std::string SurfaceFormatName(const formats::RenderTargetSet& set,
                              const formats::EdramSurfaceFootprint& surface) {
  return std::string(surface.is_depth ? formats::DepthFormatName(*set.depth_format)
                                      : formats::ColorFormatName(set.color_formats[surface.slot]));
}

// The base printed for a surface: its own base when the set fits, its band base under predicated tiling.
uint32_t ShownBase(const formats::EdramFootprint& footprint, const formats::PredicatedTilingPlan& plan,
                   uint32_t i) {
  return footprint.fits ? footprint.surfaces[i].base_tiles : plan.band_base_tiles[i];
}

void PrintJson(const formats::RenderTargetSet& set, const formats::EdramFootprint& footprint,
               const formats::PredicatedTilingPlan& plan) {
  nlohmann::ordered_json out;
  out["width_px"] = set.width_px;
  out["height_px"] = set.height_px;
  out["msaa_samples"] = formats::SampleCount(set.msaa);
  out["edram_tiles"] = formats::kEdramTileCount;
  out["tile_bytes"] = formats::kEdramTileSizeBytes;
  out["surfaces"] = nlohmann::ordered_json::array();
  for (uint32_t i = 0; i < footprint.surface_count; ++i) {
    const formats::EdramSurfaceFootprint& surface = footprint.surfaces[i];
    out["surfaces"].push_back({{"name", SurfaceName(surface)},
                               {"kind", surface.is_depth ? "depth" : "color"},
                               {"format", SurfaceFormatName(set, surface)},
                               {"bytes_per_pixel", surface.BytesPerPixel()},
                               {"pitch_tiles", surface.pitch_tiles},
                               {"tile_rows", surface.tile_rows},
                               {"tiles", surface.tiles},
                               {"base_tiles", ShownBase(footprint, plan, i)}});
  }
  out["total_tiles"] = footprint.total_tiles;
  out["total_bytes"] = static_cast<uint64_t>(footprint.total_tiles) * formats::kEdramTileSizeBytes;
  out["fits"] = footprint.fits;
  out["base_tiles_per_band"] = !footprint.fits;
  nlohmann::ordered_json tiling;
  tiling["possible"] = plan.possible;
  tiling["band_count"] = plan.bands;
  tiling["rows_per_band"] = plan.rows_per_band;
  tiling["band_height_px"] = plan.band_height_px;
  tiling["band_tiles"] = plan.band_tiles;
  tiling["bands"] = nlohmann::ordered_json::array();
  for (uint32_t band = 0; band < plan.bands; ++band) {
    const formats::PixelRowRange rows = formats::BandRows(plan, band);
    tiling["bands"].push_back({{"y_begin_px", rows.y_begin_px}, {"y_end_px", rows.y_end_px}});
  }
  out["predicated_tiling"] = tiling;
  std::printf("%s\n", out.dump(2).c_str());
}

void PrintText(const formats::RenderTargetSet& set, const formats::EdramFootprint& footprint,
               const formats::PredicatedTilingPlan& plan) {
  std::printf("EDRAM footprint: %ux%u px, %s MSAA; EDRAM = %u tiles of %u bytes\n", set.width_px,
              set.height_px, std::string(formats::MsaaName(set.msaa)).c_str(), formats::kEdramTileCount,
              formats::kEdramTileSizeBytes);
  std::printf("%-8s %-32s %8s %11s %9s %6s %6s\n", "surface", "format", "bytes/px", "pitch_tiles",
              "tile_rows", "tiles", footprint.fits ? "base" : "base*");
  for (uint32_t i = 0; i < footprint.surface_count; ++i) {
    const formats::EdramSurfaceFootprint& surface = footprint.surfaces[i];
    std::printf("%-8s %-32s %8u %11u %9u %6u %6u\n", SurfaceName(surface).c_str(),
                SurfaceFormatName(set, surface).c_str(), surface.BytesPerPixel(), surface.pitch_tiles,
                surface.tile_rows, surface.tiles, ShownBase(footprint, plan, i));
  }
  std::printf("total: %u of %u tiles (%llu bytes)\n", footprint.total_tiles, formats::kEdramTileCount,
              static_cast<unsigned long long>(footprint.total_tiles) * formats::kEdramTileSizeBytes);
  std::printf("fits: %s\n", footprint.fits ? "yes" : "no");
  if (!plan.possible) {
    std::printf("predicated tiling: impossible (one tile row of the set needs %u tiles, more than %u)\n",
                footprint.row_pitch_tiles, formats::kEdramTileCount);
    return;
  }
  std::printf("predicated tiling: %u band%s, band height %u px (%u tile rows, %u tiles per band)\n",
              plan.bands, plan.bands == 1 ? "" : "s", plan.band_height_px, plan.rows_per_band,
              plan.band_tiles);
  if (!footprint.fits) std::printf("* base of each surface's band storage under predicated tiling\n");
}

int RunEdram(const EdramOptions& options) {
  const std::optional<formats::RenderTargetSet> set = ParseSet(options);
  if (!set) return kExitBadInput;
  const formats::EdramFootprint footprint = formats::ComputeEdramFootprint(*set);
  const formats::PredicatedTilingPlan plan =
      formats::PlanPredicatedTiling(footprint, set->height_px, set->msaa);
  if (options.json) {
    PrintJson(*set, footprint, plan);
  } else {
    PrintText(*set, footprint, plan);
  }
  return 0;
}

}  // namespace

void AddEdramCommand(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<EdramOptions>();
  auto* cmd = app.add_subcommand("edram", "EDRAM footprint of a render-target set, and predicated tiling");
  cmd->add_option("--width", options->width, "width (= pitch) in pixels, 1..8192")->required();
  cmd->add_option("--height", options->height, "height in pixels, 1..8192")->required();
  cmd->add_option("--msaa", options->msaa, "samples per pixel: 1, 2 or 4 (default 1)");
  cmd->add_option("--color", options->colors, "colour formats, comma-separated, at most 4 (e.g. 8888,7e3)")
      ->required()
      ->delimiter(',');
  cmd->add_option("--depth", options->depth, "depth/stencil format: d24s8 or d24fs8");
  cmd->add_flag("--json", options->json, "print JSON instead of a table");
  cmd->callback([options, &exit_code] { exit_code = RunEdram(*options); });
}

}  // namespace xs::cli
