// What `xenoscope compare` writes and prints from a finished CompareReport (compare_run.h): the report text
// (summary.json, summary.csv, the table the CLI prints) and the files of the output folder (per scheme S:
// S.png, S.exr, S_error.png; once: the marker, summary.json, summary.csv), each written atomically
// (core/atomic_file.h). Owns: the layouts of these texts and the file names. Does not own: rendering and
// measuring (compare_run.h), the metric definitions (metrics.h), the folder's temporary and swap
// (core/atomic_folder.h).
#pragma once

#include <filesystem>
#include <string>

#include "compare/compare_run.h"
#include "core/image_io.h"
#include "core/status.h"

namespace xs::compare {

// The report as written: summary.json (pretty-printed, ends with a newline) and summary.csv (a header row and
// one row per scheme; comma-separated, no quoting needed: no field holds a comma).
std::string ReportJson(const CompareReport& report);
std::string ReportCsv(const CompareReport& report);

// The table printed by the CLI: a heading line, then scheme | mean rel err | max rel err | dark levels |
// bright levels | clipped % | blending | bytes/px | EDRAM tiles | passes | ms. Levels print as
// "scheme/reference"; ms is the scheme's RenderFrame time.
std::string ReportTable(const CompareReport& report);

// The marker file kMarkerFileName (one line of text) that makes `folder` ours.
core::Status WriteMarkerFile(const std::filesystem::path& folder);

// <file_stem>.png (display), <file_stem>.exr (radiance, binary32) and <file_stem>_error.png (error_map) in
// `folder`, in that order; the first error stops.
core::Status WriteSchemeImages(const std::filesystem::path& folder, const std::string& file_stem,
                               const core::ImageRgba8& display, const core::ImageRgba32f& radiance,
                               const core::ImageRgba8& error_map);

// summary.json then summary.csv (ReportJson, ReportCsv) in `folder`.
core::Status WriteSummaries(const std::filesystem::path& folder, const CompareReport& report);

}  // namespace xs::compare
