#include "compare/compare_run.h"

#include <fcntl.h>
#include <stdio.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <span>
#include <utility>

#include "core/atomic_file.h"
#include "core/image_io.h"
#include "core/terminal_progress.h"

namespace xs::compare {
namespace {

namespace fs = std::filesystem;

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::string FileStem(const std::string& name) {
  std::string stem = name;
  for (char& c : stem) {
    if (c == '/') c = '_';
  }
  return stem;
}

const char* FloatBlendName(frame::FloatBlend policy) {
  return policy == frame::FloatBlend::kRefuse ? "refuse" : "emulate";
}

// --- the destination folder -------------------------------------------------------------------------------

enum class Destination { kAbsent, kOurs, kForeign };

Destination Inspect(const fs::path& folder) {
  std::error_code ec;
  const fs::file_status status = fs::symlink_status(folder, ec);
  if (ec || status.type() == fs::file_type::not_found) return Destination::kAbsent;
  if (status.type() != fs::file_type::directory) return Destination::kForeign;
  const fs::file_status marker = fs::symlink_status(folder / kMarkerFileName, ec);
  return !ec && marker.type() == fs::file_type::regular ? Destination::kOurs : Destination::kForeign;
}

// Checks the destination and its parent; the error names the folder.
Expected<Destination> CheckDestination(const fs::path& folder, bool force) {
  const std::string shown = folder.string();
  if (!folder.has_filename() || folder.filename() == "." || folder.filename() == "..")
    return MakeError("output folder '" + shown + "': not a folder name (give e.g. 'out' or 'path/out')");
  fs::path parent = folder.parent_path();
  if (parent.empty()) parent = ".";
  std::error_code ec;
  if (!fs::is_directory(parent, ec))
    return MakeError("output folder '" + shown + "': no folder '" + parent.string() + "'");
  const Destination destination = Inspect(folder);
  if (destination == Destination::kForeign && !force)
    return MakeError("output folder '" + shown + "' exists and was not made by xenoscope compare (no " +
                     kMarkerFileName + "); use --force to replace it");
  return destination;
}

// A new, empty sibling folder ".<name>.tmp-<pid>-<n>".
Expected<fs::path> MakeTemporaryFolder(const fs::path& folder) {
  static std::atomic<unsigned> counter{0};
  fs::path parent = folder.parent_path();
  if (parent.empty()) parent = ".";
  for (int attempt = 0; attempt < 100; ++attempt) {
    // Built by append: GCC 12 warns falsely (-Wrestrict) on "." + std::string + "..." (as
    // core/atomic_file.cpp).
    std::string name = ".";
    name.append(folder.filename().string());
    name.append(".tmp-");
    name.append(std::to_string(::getpid()));
    name.append("-");
    name.append(std::to_string(counter.fetch_add(1, std::memory_order_relaxed)));
    const fs::path temp = parent / name;
    if (::mkdir(temp.c_str(), 0777) == 0) return temp;
    if (errno != EEXIST)
      return MakeError("cannot write '" + folder.string() + "': creating '" + temp.string() +
                       "': " + std::strerror(errno));
  }
  return MakeError("cannot write a temporary folder beside '" + folder.string() + "'");
}

void RemoveQuietly(const fs::path& path) {
  std::error_code ec;
  fs::remove_all(path, ec);
}

// Puts `temp` in place of `folder` (which exists when `replace`), then removes what was there.
Status SwapIn(const fs::path& temp, const fs::path& folder, bool replace) {
  const std::string shown = folder.string();
  if (!replace) {
    // NOREPLACE: a folder that appeared since the last check (even an empty one) is not overwritten.
    if (::renameat2(AT_FDCWD, temp.c_str(), AT_FDCWD, folder.c_str(), RENAME_NOREPLACE) == 0)
      return OkStatus();
    if (errno == EEXIST)
      return MakeError("output folder '" + shown + "' appeared while compare ran; nothing was replaced");
    if ((errno == EINVAL || errno == ENOSYS || errno == ENOTSUP) &&
        ::rename(temp.c_str(), folder.c_str()) == 0)
      return OkStatus();
    return MakeError("cannot write '" + shown + "': " + std::strerror(errno));
  }
  if (::renameat2(AT_FDCWD, temp.c_str(), AT_FDCWD, folder.c_str(), RENAME_EXCHANGE) == 0) {
    RemoveQuietly(temp);  // now the old results
    return OkStatus();
  }
  if (errno != EINVAL && errno != ENOSYS && errno != ENOTSUP)
    return MakeError("cannot write '" + shown + "': " + std::strerror(errno));
  // No atomic exchange on this file system: old aside, new in, old removed (or put back on failure).
  fs::path old = temp;
  old += ".old";
  if (::rename(folder.c_str(), old.c_str()) != 0)
    return MakeError("cannot write '" + shown + "': " + std::strerror(errno));
  if (::rename(temp.c_str(), folder.c_str()) != 0) {
    const int error_number = errno;
    (void)::rename(old.c_str(), folder.c_str());
    return MakeError("cannot write '" + shown + "': " + std::strerror(error_number));
  }
  RemoveQuietly(old);
  return OkStatus();
}

// Removes the temporary folder on every way out (errors, exceptions) unless released after the swap.
class TemporaryFolderGuard {
 public:
  explicit TemporaryFolderGuard(fs::path path) : path_(std::move(path)) {}
  ~TemporaryFolderGuard() {
    if (!released_) RemoveQuietly(path_);
  }
  TemporaryFolderGuard(const TemporaryFolderGuard&) = delete;
  TemporaryFolderGuard& operator=(const TemporaryFolderGuard&) = delete;
  void Release() { released_ = true; }

 private:
  fs::path path_;
  bool released_ = false;
};

Status WriteText(const fs::path& path, const std::string& text) {
  return WriteFileAtomically(
      path.string(), std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(text.data()), text.size()));
}

// --- report text -------------------------------------------------------------------------------------------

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
      {"msaa", SampleCount(report.msaa)},
      {"exposure_stops", report.exposure_stops},
      {"exposure", report.exposure_automatic ? "auto" : "fixed"},
      {"meter_stops",
       report.meter_stops ? nlohmann::ordered_json(*report.meter_stops) : nlohmann::ordered_json()},
      {"float_blend", FloatBlendName(report.float_blend)},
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
                    std::to_string(report.height_px) + " " + std::string(MsaaName(report.msaa)) +
                    " MSAA, exposure " + exposure + ", float blend " + FloatBlendName(report.float_blend) +
                    ", prepare " + Fixed(report.prepare_seconds, 2) + " s, total " +
                    Fixed(report.total_seconds, 2) +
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

Expected<CompareReport> RunCompare(const Scene& scene, const CompareOptions& options,
                                   CompareFailure* failure) {
  const auto start = std::chrono::steady_clock::now();
  const auto fail = [&](CompareFailure kind, std::string message) -> Expected<CompareReport> {
    if (failure) *failure = kind;
    return MakeError(std::move(message));
  };

  // The scheme list: fp32 first, then the request in order, no duplicates.
  std::vector<HdrScheme> requested(options.schemes.begin(), options.schemes.end());
  if (requested.empty()) {
    const auto all = AllHdrSchemes();
    requested.assign(all.begin(), all.end());
  }
  std::vector<HdrScheme> schemes = {HdrScheme{HdrSchemeKind::kFp32, {}}};
  for (const HdrScheme& scheme : requested) {
    for (const HdrScheme& seen : schemes) {
      if (seen.Name() == scheme.Name() && scheme.kind != HdrSchemeKind::kFp32)
        return fail(CompareFailure::kInput, "scheme '" + scheme.Name() + "' is listed twice");
    }
    if (scheme.kind != HdrSchemeKind::kFp32) schemes.push_back(scheme);
  }

  fs::path folder(options.output_folder);
  while (!folder.has_filename() && folder.has_relative_path())
    folder = folder.parent_path();  // "out/" = "out"
  Expected<Destination> destination = CheckDestination(folder, options.force);
  if (!destination) return fail(CompareFailure::kInput, destination.error().message);

  TerminalProgress progress("xenoscope compare");
  const auto stage = [&](const std::string& text) {
    if (options.progress) progress.Stage(text);
  };

  // The temporary folder first: a destination we cannot write fails before the expensive work.
  Expected<fs::path> temp = MakeTemporaryFolder(folder);
  if (!temp) {
    progress.Done();
    return fail(CompareFailure::kOutput, temp.error().message);
  }
  TemporaryFolderGuard temp_guard(*temp);
  const auto fail_and_clean = [&](CompareFailure kind, std::string message) {
    progress.Done();
    return fail(kind, std::move(message));  // temp_guard removes the folder
  };
  std::shared_ptr<const frame::PreparedScene> prepared = options.prepared;
  if (!prepared) {
    stage("preparing " + scene.source);
    frame::PrepareOptions prepare_options = options.prepare;
    prepare_options.threads = options.threads;
    prepare_options.progress = false;
    Expected<std::shared_ptr<const frame::PreparedScene>> made = frame::PrepareScene(scene, prepare_options);
    if (!made) return fail_and_clean(CompareFailure::kInput, scene.source + ": " + made.error().message);
    prepared = *made;
  }

  {
    const std::string marker = "xenoscope compare output folder: replaced whole by the next run\n";
    const Status written = WriteText(*temp / kMarkerFileName, marker);
    if (!written) return fail_and_clean(CompareFailure::kOutput, written.error().message);
  }

  CompareReport report;
  report.scene = scene.source;
  report.width_px = options.width_px;
  report.height_px = options.height_px;
  report.msaa = options.msaa;
  report.exposure_automatic = !options.exposure_stops.has_value();
  report.float_blend = options.float_blend;
  report.prepare_seconds = frame::PrepareSeconds(*prepared);
  report.warnings = scene.warnings;  // the loader's, then the material mapping's
  for (const std::string& w : frame::PrepareWarnings(*prepared)) report.warnings.push_back(w);
  report.output_folder = options.output_folder;

  ImageRgba32f reference;
  std::optional<float> exposure = options.exposure_stops;
  for (std::size_t index = 0; index < schemes.size(); ++index) {
    const HdrScheme& scheme = schemes[index];
    const std::string name = scheme.Name();
    stage(name + " (" + std::to_string(index + 1) + "/" + std::to_string(schemes.size()) + ")");
    frame::FrameOptions frame_options;
    frame_options.scheme = scheme;
    frame_options.width_px = options.width_px;
    frame_options.height_px = options.height_px;
    frame_options.msaa = options.msaa;
    frame_options.threads = options.threads;
    frame_options.exposure_stops = exposure;
    frame_options.float_blend = options.float_blend;
    frame_options.progress = false;
    Expected<frame::FrameResult> result = frame::RenderFrame(*prepared, frame_options);
    if (!result)
      return fail_and_clean(CompareFailure::kInput,
                            scene.source + ": " + name + ": " + result.error().message);
    if (index == 0) {
      exposure = result->stats.exposure_stops;  // every later scheme renders at fp32's exposure
      report.exposure_stops = result->stats.exposure_stops;
      report.meter_stops = result->stats.meter_stops;
      reference = result->radiance;
    }

    SchemeReport entry;
    entry.name = name;
    entry.file_stem = FileStem(name);
    const Float3 max = RoundTripRadiance(scheme, {1.0e30f, 1.0e30f, 1.0e30f}, frame_options.unknowns);
    entry.max_exposed = {max[0], max[1], max[2]};
    MetricParams params;
    params.exposure_stops = report.exposure_stops;
    params.scheme_max_exposed = entry.max_exposed;
    entry.metrics = ComputeMetrics(reference, result->radiance, params);
    if (scene.source == "stops") {
      Expected<WedgeRange> wedge = MeasureStopsWedge(result->radiance, report.exposure_stops, scheme);
      if (!wedge) return fail_and_clean(CompareFailure::kInput, scene.source + ": " + wedge.error().message);
      entry.wedge = *wedge;
    }
    entry.stats = result->stats;
    entry.target_names = result->target_names;

    const fs::path base = *temp / entry.file_stem;
    Status written = WriteImagePng8(base.string() + ".png", result->display);
    if (written) written = WriteImageExr(base.string() + ".exr", result->radiance, ExrPixelType::kFloat);
    if (written)
      written =
          WriteImagePng8(base.string() + "_error.png", ErrorHeatMap(reference, result->radiance, params));
    if (!written) return fail_and_clean(CompareFailure::kOutput, written.error().message);
    report.schemes.push_back(std::move(entry));
  }

  stage("writing " + options.output_folder);
  report.total_seconds = SecondsSince(start);
  Status written = WriteText(*temp / "summary.json", ReportJson(report));
  if (written) written = WriteText(*temp / "summary.csv", ReportCsv(report));
  if (!written) return fail_and_clean(CompareFailure::kOutput, written.error().message);

  // The destination may have changed while we rendered: check it again before swapping.
  Expected<Destination> now = CheckDestination(folder, options.force);
  if (!now) return fail_and_clean(CompareFailure::kInput, now.error().message);
  report.replaced_previous = *now != Destination::kAbsent;
  report.replaced_foreign = *now == Destination::kForeign;
  const Status swapped = SwapIn(*temp, folder, report.replaced_previous);
  if (!swapped) return fail_and_clean(CompareFailure::kOutput, swapped.error().message);
  temp_guard.Release();  // SwapIn moved it into place (and removed what it replaced)
  progress.Done();
  return report;
}

}  // namespace xs::compare
