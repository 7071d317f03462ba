#include "compare/compare_output.h"

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <span>
#include <vector>

#include "core/atomic_file.h"
#include "core/image_io.h"

namespace xs::compare {
namespace {

namespace fs = std::filesystem;

const char* FloatBlendName(frame::FloatBlend policy) {
  return policy == frame::FloatBlend::kSkipBlendedDraws ? "skip" : "emulate";
}

core::Status WriteText(const fs::path& path, const std::string& text) {
  return core::WriteFileAtomically(
      path.string(), std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(text.data()), text.size()));
}

nlohmann::ordered_json BandJson(const BandLevels& band) {
  return {{"pixels", band.pixels},
          {"levels", band.levels},
          {"reference_levels", band.reference_levels},
          {"low_exposed_luminance", band.low_luminance},
          {"high_exposed_luminance", band.high_luminance}};
}

nlohmann::ordered_json BandingJson(const std::vector<BandingBin>& bins) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const BandingBin& b : bins)
    out.push_back({{"stop", b.stop},
                   {"smooth_px", b.smooth_px},
                   {"levels", b.levels},
                   {"reference_levels", b.reference_levels}});
  return out;
}

std::string Fixed(double value, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

std::string Scientific(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.3e", value);
  return buffer;
}

std::string RoundTrip(double value) {  // %.17g: reads back as the same double
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return buffer;
}

}  // namespace

std::string ReportJson(const CompareReport& report) {
  nlohmann::ordered_json schemes = nlohmann::ordered_json::array();
  for (const SchemeReport& s : report.schemes) {
    const SchemeMetrics& m = s.metrics;
    nlohmann::ordered_json stops = nlohmann::ordered_json::array();
    for (const StopBin& bin : m.stops) {
      stops.push_back({{"stop", bin.stop},
                       {"pixels", bin.pixels},
                       {"mean_relative_error", bin.mean_relative_error},
                       {"max_relative_error", bin.max_relative_error}});
    }
    nlohmann::ordered_json passes = nlohmann::ordered_json::array();
    for (const frame::PassStats& p : s.stats.passes) {
      passes.push_back({{"name", p.name},
                        {"seconds", p.seconds},
                        {"draws", p.draws},
                        {"triangles", p.triangles},
                        {"edram_tiles", p.edram_tiles},
                        {"predicated_passes", p.predicated_passes}});
    }
    schemes.push_back({
        {"name", s.name},
        {"files",
         {{"display", s.file_stem + ".png"},
          {"radiance", s.file_stem + ".exr"},
          {"error", s.file_stem + "_error.png"}}},
        {"targets", s.target_names},
        {"max_exposed", s.max_exposed},
        {"pixels", m.pixels},
        {"nonfinite_px", m.nonfinite_px},
        {"mean_relative_error", m.mean_relative_error},
        {"max_relative_error", m.max_relative_error},
        {"mean_relative_error_unclipped", m.mean_relative_error_unclipped},
        {"clipped_px", m.clipped_px},
        {"clipped_fraction", m.clipped_fraction},
        {"lit_px", m.lit_px},
        {"distinct_rgb_dark", BandJson(m.dark)},
        {"distinct_rgb_bright", BandJson(m.bright)},
        {"banding", BandingJson(m.banding)},
        {"stops", stops},
        {"below_range_px", m.below_range_px},
        {"above_range_px", m.above_range_px},
        {"blending", frame::BlendOutcomeName(s.stats.blending)},
        {"blended_draws", s.stats.blended_draws},
        {"bytes_per_pixel", s.stats.bytes_per_pixel},
        {"edram_tiles", s.stats.edram_tiles},
        {"predicated_passes", s.stats.predicated_passes},
        {"render_seconds", s.stats.total_seconds},
        {"passes", passes},
    });
    if (s.wedge) {
      nlohmann::ordered_json& j = schemes.back();
      j["usable_stops_measured"] = s.wedge->usable_stops_measured;
      j["usable_stops_model"] = s.wedge->usable_stops_model;
      j["usable_stops_model_in_wedge"] = s.wedge->usable_stops_model_in_wedge;
      j["usable_stops_talk"] = s.wedge->usable_stops_talk
                                   ? nlohmann::ordered_json(*s.wedge->usable_stops_talk)
                                   : nlohmann::ordered_json();
      j["usable_stops_note"] = s.wedge->note;
    }
  }
  const MetricParams defaults;
  nlohmann::ordered_json root = {
      {"tool", "xenoscope compare"},
      {"scene", report.scene},
      {"width", report.width_px},
      {"height", report.height_px},
      {"msaa", formats::SampleCount(report.msaa)},
      {"exposure_stops", report.exposure_stops},
      {"exposure", report.exposure_automatic ? "auto" : "fixed"},
      {"meter_stops",
       report.meter_stops ? nlohmann::ordered_json(*report.meter_stops) : nlohmann::ordered_json()},
      {"float_blend", FloatBlendName(report.float_blend)},
      {"lightmap", report.lightmap},
      {"reference", "fp32"},
      {"metrics",
       {{"relative_error", "max_c |t_c - r_c| / max(max_c r_c, floor / 2^exposure_stops)"},
        {"floor_exposed", kExposedFloor},
        {"luminance", "Rec.709 0.2126 R + 0.7152 G + 0.0722 B"},
        {"stop_bins", {defaults.min_stop, defaults.max_stop}},
        {"dark_band_percentiles", {1, 10}},
        {"bright_band_percentiles", {90, 99}},
        {"distinct_rgb", "distinct RGB triples (binary32) in the band; texture and noise dominate it"},
        {"banding",
         "per stop: distinct RGB triples on smooth pixels (the 4 neighbours' reference luminance within 2 % "
         "of the pixel's; compare/banding.h)"}}},
      {"warnings", report.warnings},
      {"prepare_seconds", report.prepare_seconds},
      {"total_seconds", report.total_seconds},
      {"schemes", schemes},
  };
  return root.dump(2) + "\n";
}

std::string ReportCsv(const CompareReport& report) {
  // Cells are appended one by one: GCC 12 warns falsely (-Wrestrict) on long chains of "," + std::string.
  std::vector<std::string> heading = {"scheme",
                                      "mean_relative_error",
                                      "max_relative_error",
                                      "mean_relative_error_unclipped",
                                      "distinct_rgb_dark",
                                      "distinct_rgb_dark_reference",
                                      "distinct_rgb_dark_px",
                                      "distinct_rgb_bright",
                                      "distinct_rgb_bright_reference",
                                      "distinct_rgb_bright_px",
                                      "clipped_px",
                                      "clipped_fraction",
                                      "nonfinite_px",
                                      "lit_px",
                                      "pixels",
                                      "blending",
                                      "blended_draws",
                                      "bytes_per_pixel",
                                      "edram_tiles",
                                      "predicated_passes",
                                      "render_seconds",
                                      "exposure_stops"};
  if (!report.schemes.empty()) {
    for (const StopBin& bin : report.schemes.front().metrics.stops) {
      const std::string stop = "stop" + std::to_string(bin.stop);
      heading.push_back(stop + "_px");
      heading.push_back(stop + "_mean_relative_error");
    }
    for (const BandingBin& bin : report.schemes.front().metrics.banding) {
      const std::string stop = "stop" + std::to_string(bin.stop);
      heading.push_back(stop + "_smooth_px");
      heading.push_back(stop + "_levels");
      heading.push_back(stop + "_reference_levels");
    }
  }
  std::string out;
  const auto line = [&out](const std::vector<std::string>& cells) {
    for (std::size_t c = 0; c < cells.size(); ++c) {
      if (c > 0) out.push_back(',');
      out.append(cells[c]);
    }
    out.push_back('\n');
  };
  line(heading);
  for (const SchemeReport& s : report.schemes) {
    const SchemeMetrics& m = s.metrics;
    std::vector<std::string> cells = {s.name,
                                      RoundTrip(m.mean_relative_error),
                                      RoundTrip(m.max_relative_error),
                                      RoundTrip(m.mean_relative_error_unclipped),
                                      std::to_string(m.dark.levels),
                                      std::to_string(m.dark.reference_levels),
                                      std::to_string(m.dark.pixels),
                                      std::to_string(m.bright.levels),
                                      std::to_string(m.bright.reference_levels),
                                      std::to_string(m.bright.pixels),
                                      std::to_string(m.clipped_px),
                                      RoundTrip(m.clipped_fraction),
                                      std::to_string(m.nonfinite_px),
                                      std::to_string(m.lit_px),
                                      std::to_string(m.pixels),
                                      frame::BlendOutcomeName(s.stats.blending),
                                      std::to_string(s.stats.blended_draws),
                                      std::to_string(s.stats.bytes_per_pixel),
                                      std::to_string(s.stats.edram_tiles),
                                      std::to_string(s.stats.predicated_passes),
                                      RoundTrip(s.stats.total_seconds),
                                      RoundTrip(report.exposure_stops)};
    for (const StopBin& bin : m.stops) {
      cells.push_back(std::to_string(bin.pixels));
      cells.push_back(RoundTrip(bin.mean_relative_error));
    }
    for (const BandingBin& bin : m.banding) {
      cells.push_back(std::to_string(bin.smooth_px));
      cells.push_back(std::to_string(bin.levels));
      cells.push_back(std::to_string(bin.reference_levels));
    }
    line(cells);
  }
  return out;
}

// Distinct levels per exposure stop on smooth pixels (banding.h), "scheme/reference", for the stops where
// any smooth pixel lies.
static std::string BandingTable(const CompareReport& report) {
  if (report.schemes.empty()) return "";
  std::vector<std::size_t> used;
  const std::vector<BandingBin>& first = report.schemes.front().metrics.banding;
  for (std::size_t b = 0; b < first.size(); ++b)
    if (first[b].smooth_px > 0) used.push_back(b);
  if (used.empty()) return "";
  std::string out =
      "distinct levels per exposure stop k on smooth pixels (4 neighbours within 2 % in fp32), "
      "scheme/reference:\n";
  std::size_t name_width = 6;
  for (const SchemeReport& sr : report.schemes) name_width = std::max(name_width, sr.name.size());
  std::string head = "scheme";
  head.resize(name_width, ' ');
  for (std::size_t b : used) {
    char cell[24];
    std::snprintf(cell, sizeof cell, " %11d", first[b].stop);
    head += cell;
  }
  out += head + "\n";
  for (const SchemeReport& sr : report.schemes) {
    std::string line = sr.name;
    line.resize(name_width, ' ');
    for (std::size_t b : used) {
      char cell[48];
      const BandingBin& bin = sr.metrics.banding[b];
      std::snprintf(cell, sizeof cell, " %11s",
                    (std::to_string(bin.levels) + "/" + std::to_string(bin.reference_levels)).c_str());
      line += cell;
    }
    out += line + "\n";
  }
  return out;
}

std::string ReportTable(const CompareReport& report) {
  const std::vector<std::string> heading = {"scheme",      "mean rel err", "max rel err", "RGB dark",
                                            "RGB bright",  "clipped %",    "blending",    "bytes/px",
                                            "EDRAM tiles", "passes",       "ms"};
  std::vector<std::vector<std::string>> rows = {heading};
  for (const SchemeReport& s : report.schemes) {
    const SchemeMetrics& m = s.metrics;
    rows.push_back({s.name, Scientific(m.mean_relative_error), Scientific(m.max_relative_error),
                    std::to_string(m.dark.levels) + "/" + std::to_string(m.dark.reference_levels),
                    std::to_string(m.bright.levels) + "/" + std::to_string(m.bright.reference_levels),
                    Fixed(100.0 * m.clipped_fraction, 2), frame::BlendOutcomeName(s.stats.blending),
                    std::to_string(s.stats.bytes_per_pixel), std::to_string(s.stats.edram_tiles),
                    std::to_string(s.stats.predicated_passes), Fixed(1000.0 * s.stats.total_seconds, 1)});
  }
  std::vector<std::size_t> widths(heading.size(), 0);
  for (const auto& row : rows) {
    for (std::size_t c = 0; c < row.size(); ++c) widths[c] = std::max(widths[c], row[c].size());
  }
  char exposure[96];
  std::snprintf(exposure, sizeof exposure, "%+.3f stops (%s)", static_cast<double>(report.exposure_stops),
                report.exposure_automatic ? "metered on fp32" : "fixed");
  std::string out = report.scene + ": " + std::to_string(report.width_px) + "x" +
                    std::to_string(report.height_px) + " " + std::string(formats::MsaaName(report.msaa)) +
                    " MSAA, exposure " + exposure + ", float blend " + FloatBlendName(report.float_blend) +
                    ", light map " + report.lightmap + ", prepare " + Fixed(report.prepare_seconds, 2) +
                    " s, total " + Fixed(report.total_seconds, 2) +
                    " s; errors vs fp32, levels scheme/reference; files in " + report.output_folder + "\n";
  for (std::size_t r = 0; r < rows.size(); ++r) {
    std::string line;
    for (std::size_t c = 0; c < rows[r].size(); ++c) {
      if (c > 0) line += " | ";
      const std::string& cell = rows[r][c];
      const std::string pad(widths[c] - cell.size(), ' ');
      line += c == 0 || c == 6 ? cell + pad : pad + cell;  // names left, numbers right
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out += line + "\n";
    if (r == 0) {
      std::string rule;
      for (std::size_t c = 0; c < widths.size(); ++c)
        rule += (c > 0 ? "-+-" : "") + std::string(widths[c], '-');
      out += rule + "\n";
    }
  }
  // Error per exposure stop: the mean relative error of the pixels whose reference exposed luminance lies in
  // [2^k, 2^(k+1)), for every k with pixels (empty stops are left out of the table, '-' where a scheme has
  // none).
  if (!report.schemes.empty()) {
    std::vector<int> stops;
    for (const StopBin& bin : report.schemes.front().metrics.stops)
      if (bin.pixels > 0) stops.push_back(bin.stop);
    if (!stops.empty()) {
      out +=
          "mean relative error per exposure stop k (reference exposed luminance in [2^k, 2^(k+1)), white = "
          "0):\n";
      std::size_t name_width = 6;
      for (const SchemeReport& sr : report.schemes) name_width = std::max(name_width, sr.name.size());
      std::string head = "scheme";
      head.resize(name_width, ' ');
      for (int k : stops) {
        char cell[16];
        std::snprintf(cell, sizeof cell, " %8d", k);
        head += cell;
      }
      out += head + "\n";
      for (const SchemeReport& sr : report.schemes) {
        std::string line = sr.name;
        line.resize(name_width, ' ');
        for (int k : stops) {
          char cell[24];
          std::snprintf(cell, sizeof cell, " %8s", "-");
          for (const StopBin& bin : sr.metrics.stops)
            if (bin.stop == k && bin.pixels > 0)
              std::snprintf(cell, sizeof cell, " %8.1e", bin.mean_relative_error);
          line += cell;
        }
        out += line + "\n";
      }
    }
  }
  out += BandingTable(report);
  std::vector<std::pair<std::string, WedgeRange>> wedge;
  for (const SchemeReport& sr : report.schemes)
    if (sr.wedge) wedge.emplace_back(sr.name, *sr.wedge);
  if (!wedge.empty()) out += WedgeRangeTable(wedge);
  return out;
}

core::Status WriteMarkerFile(const fs::path& folder) {
  return WriteText(folder / kMarkerFileName,
                   "xenoscope compare output folder: replaced whole by the next run\n");
}

core::Status WriteSchemeImages(const fs::path& folder, const std::string& file_stem,
                               const core::ImageRgba8& display, const core::ImageRgba32f& radiance,
                               const core::ImageRgba8& error_map) {
  const fs::path base = folder / file_stem;
  core::Status written = core::WriteImagePng8(base.string() + ".png", display);
  if (written) written = core::WriteImageExr(base.string() + ".exr", radiance, core::ExrPixelType::kFloat);
  if (written) written = core::WriteImagePng8(base.string() + "_error.png", error_map);
  return written;
}

core::Status WriteSummaries(const fs::path& folder, const CompareReport& report) {
  core::Status written = WriteText(folder / "summary.json", ReportJson(report));
  if (written) written = WriteText(folder / "summary.csv", ReportCsv(report));
  return written;
}

}  // namespace xs::compare
