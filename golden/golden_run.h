// `xenoscope golden`'s work: render every case of a manifest (golden/manifest.h), verify it against its
// expected raw checksum and display tolerance, or update the expectations; the verdict per case, the exit
// status, the failure images and the JUnit XML. Owns: those rules. Does not own: the manifest's syntax
// (manifest.h), the tolerance semantics (tolerance.h), argument parsing (cli/golden_command.cpp).
//
// verify, per case: render; a size mismatch (raw byte count or display size differs from the expectation)
//   is SIZE; a raw checksum equal to any listed one is PASS; otherwise without a tolerance rule FAIL, with
//   one the display image is judged against the expected PNG (PASS, WARN or FAIL). A case on the
//   expected-failure list that does not pass is XFAIL (counts as a pass), one that passes is XPASS (a
//   warning: take it off the list). A case that cannot be rendered or whose PNG cannot be read is ERROR.
//   For every WARN, FAIL, SIZE and XFAIL with images, `out_folder` receives <name>-actual.png,
//   <name>-expected.png and (same size only) <name>-diff.png (|actual - expected| x 8).
// Exit status, like OpenImageIO's idiff (docs/evidence/bake_report.md §6), the worst case's: 0 all pass, 1
//   only warnings, 2 a failure, 3 a size mismatch, 4 a file error (manifest, scene, PNG, writing).
// update: renders every case not on the expected-failure list, writes each expected PNG beside the manifest
//   and rewrites the manifest (core/atomic_file.h: both atomically, PNGs first; nothing when any case cannot
//   be rendered), keeping case order and every other key. Cases on the list keep their expectations.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/expected.h"
#include "core/image_io.h"
#include "golden/manifest.h"

namespace xs::golden {

inline constexpr int kExitPass = 0, kExitWarn = 1, kExitFail = 2, kExitSize = 3, kExitFileError = 4;

enum class Outcome { kPass, kWarn, kFail, kSize, kError, kExpectedFailure, kUnexpectedPass, kUpdated, kKept };

const char* OutcomeName(Outcome outcome);  // "PASS", "WARN", "FAIL", "SIZE", "ERROR", "XFAIL", "XPASS", ...
int OutcomeExit(Outcome outcome);

struct RenderedCase {
  std::vector<uint8_t> raw;  // every target, target 0 first
  core::ImageRgba8 display;
};

struct CaseResult {
  std::string name;
  Outcome outcome = Outcome::kPass;
  std::string message;  // one line
  double seconds = 0.0;
  std::vector<std::string> images;  // written failure images (actual, expected, diff)
};

struct RunOptions {
  std::filesystem::path out_folder = "golden-out";
  int threads = 0;       // raster and preparation workers (results do not depend on it)
  bool progress = true;  // one TerminalProgress line per case (shown only when stderr is a terminal)
  // Called after each case (the CLI prints the line); may be empty.
  std::function<void(const CaseResult&)> on_case;
};

struct RunReport {
  std::string manifest;
  std::vector<CaseResult> cases;
  int exit_code = kExitPass;
  double seconds = 0.0;
};

// Renders one case (errors name the case's scene or the renderer's refusal).
core::Expected<RenderedCase> RenderCase(const Manifest& manifest, const CaseSpec& spec, int threads);

// `xenoscope golden verify` / `update` on a manifest file. A manifest that cannot be read or is invalid
// gives a report with no cases, exit 4 and the error in `error` (one line naming file and JSON location).
RunReport Verify(const std::filesystem::path& manifest, const RunOptions& options, std::string* error);
RunReport Update(const std::filesystem::path& manifest, const RunOptions& options, std::string* error);

// One line per case: "PASS  name  message".
std::string CaseLine(const CaseResult& result);
// "golden verify M: 16 cases: 15 pass, 1 fail; exit 2".
std::string SummaryLine(const RunReport& report, const char* action);

// JUnit XML: a <testsuites> root holding one <testsuite> (the manifest), one <testcase> per case, a
// <failure message> for FAIL and SIZE, an <error message> for ERROR, <skipped message> for XFAIL, and the
// failure images as [[ATTACHMENT|absolute path]] lines in <system-out>.
std::string JunitXml(const RunReport& report);

}  // namespace xs::golden
