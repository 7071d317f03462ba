// `xenoscope compare`'s work: one scene prepared once and rendered under several HDR schemes at one exposure,
// measured against the fp32 reference (compare/metrics.h), written as images and a report into an output
// folder that is replaced whole or not at all. Owns: the order of the renders, what the folder holds and the
// rules for its destination. Does not own: the frame (frame/frame.h), the metric definitions (metrics.h), the
// report's texts and file writes (compare_output.h), the temporary folder and its swap
// (core/atomic_folder.h), argument parsing and exit codes (cli/compare_command.cpp).
//
// Order: fp32 first (always rendered, written and reported, listed or not: it is the reference), with the
// automatic exposure unless one is given; every other scheme then gets the exposure fp32 used, so all frames
// differ only in their targets. Per scheme S the folder holds S.png (the display image, RGBA8), S.exr
// (scene-referred radiance, binary32 RGBA, alpha 1), S_error.png (metrics.h's heat map against fp32), and
// once: summary.json, summary.csv, the marker file `.xenoscope-compare`, the raw target words under raw/
// (raw_dump.h) and whatever `finish_folder` adds (the CLI: report.html, report/report.h).
//
// Output folder (core/atomic_folder.h): built in a sibling temporary folder ".<name>.tmp-<pid>-<n>" (every
// file in it written atomically), and swapped in at the end (renameat2 RENAME_EXCHANGE, else two renames), so
// a reader never sees old and new results mixed and an error leaves the destination as it was, with no
// temporary behind. A destination that exists must be a folder holding the marker (one we made: it is
// replaced, and the report says so) unless `force` is set; anything else (a file, a symlink, a foreign
// folder) is refused before any rendering. The destination's parent folder must exist. (A run killed by a
// signal can leave its temporary folder behind; the destination is untouched.)
#pragma once

#include <array>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "compare/metrics.h"
#include "compare/stops_wedge_measure.h"
#include "core/expected.h"
#include "core/status.h"
#include "frame/frame.h"
#include "scenes/scene.h"
#include "xenos_formats/hdr_scheme.h"

namespace xs::compare {

inline constexpr const char* kMarkerFileName = ".xenoscope-compare";
inline constexpr const char* kDefaultOutputFolder = "xenoscope-out";

struct CompareOptions {
  std::vector<formats::HdrScheme>
      schemes;  // empty = AllHdrSchemes(); fp32 is added first when missing; no duplicates
  uint32_t width_px = frame::kDefaultFrameWidthPx;
  uint32_t height_px = frame::kDefaultFrameHeightPx;
  formats::MsaaSamples msaa = formats::MsaaSamples::k1x;
  int threads = 0;  // raster workers (0 = synchronous); also PrepareScene's (0 = TBB default)
  std::optional<float> exposure_stops;  // nullopt = fp32's automatic exposure
  frame::FloatBlend float_blend = frame::FloatBlend::kEmulate;
  std::string output_folder = kDefaultOutputFolder;
  bool force = false;    // replace an existing destination that is not ours
  bool progress = true;  // one TerminalProgress line per stage (shown only when stderr is a terminal)
  frame::PrepareOptions prepare{};  // its threads and progress are set from the fields above
  // PrepareScene(scene) done by the caller, reused (tests and callers comparing one scene repeatedly);
  // null = prepare here with `prepare`.
  std::shared_ptr<const frame::PreparedScene> prepared;
  // Called on the finished temporary folder before it is swapped in (compare cannot depend on report/,
  // which reads the folder); an error fails the run like any write error. Empty = nothing more.
  std::function<core::Status(const std::filesystem::path& folder)> finish_folder;
};

struct SchemeReport {
  std::string name;                    // HdrScheme::Name()
  std::string file_stem;               // the name with '/' replaced by '_'
  std::array<float, 3> max_exposed{};  // S, RoundTripRadiance of 1e30
  SchemeMetrics metrics;
  frame::FrameStats stats;
  std::vector<std::string> target_names;
  std::optional<WedgeRange> wedge;  // the `stops` scene only: the range measured from the wedge
};

struct CompareReport {
  std::string scene;  // Scene::source
  uint32_t width_px = 0, height_px = 0;
  formats::MsaaSamples msaa = formats::MsaaSamples::k1x;
  float exposure_stops = 0.0f;
  bool exposure_automatic = true;
  std::optional<float> meter_stops;  // the fp32 frame's meter reading when the exposure was automatic
  frame::FloatBlend float_blend = frame::FloatBlend::kEmulate;
  // The light map: "none" or "<source> pages, <origin>" (frame/lightmap_frame.h FrameLightmap::origin: baked
  // now in N s, from cache ENTRY, from DIR).
  std::string lightmap = "none";
  double prepare_seconds = 0.0;
  double total_seconds = 0.0;
  std::string output_folder;
  bool replaced_previous = false;     // the destination held an earlier result (ours, or foreign with force)
  bool replaced_foreign = false;      // ... and it was not ours (force)
  std::vector<SchemeReport> schemes;  // fp32 first, then the requested order
  std::vector<std::string> warnings;  // PrepareScene's (material mapping), one line each
};

// Why RunCompare failed: bad input (options, scene, a destination that is not ours) or writing the output.
enum class CompareFailure { kInput, kOutput };

// Renders, measures, writes and swaps in the folder (see the header comment). On error nothing has changed on
// disk; `failure` (if given) says which kind of error it was.
core::Expected<CompareReport> RunCompare(const scenes::Scene& scene, const CompareOptions& options,
                                         CompareFailure* failure = nullptr);

// RunCompare's first check of options.output_folder (a folder name whose parent exists; absent, made by
// compare, or refused unless options.force), with the same one-line errors, for a caller that checks the
// options before long work of its own (the CLI, before a first-use light-map bake). An input error.
core::Status CheckCompareOutputFolder(const CompareOptions& options);

}  // namespace xs::compare
