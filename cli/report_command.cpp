// `xenoscope report DIR`: rebuilds DIR/report.html from a compare folder (report/report.h) — e.g. after an
// upgrade of the page — without rendering anything. Parsing and printing only.
// stdout: the path written and its size. stderr: one-line errors "xenoscope report: ...". Exit status: 0 on
// success, 2 for bad input (no such folder, not a compare folder, a missing or corrupt raw file), 1 when
// writing fails. On any error report.html is left as it was.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <span>
#include <string>

#include "cli/commands.h"
#include "core/atomic_file.h"
#include "report/report.h"

namespace xs::cli {
namespace {

constexpr int kExitBadInput = 2;
constexpr int kExitWriteFailed = 1;

int RunReportCommand(const std::string& folder) {
  const core::Expected<std::string> html = report::BuildReportHtml(folder);
  if (!html) {
    std::fprintf(stderr, "xenoscope report: %s\n", html.error().message.c_str());
    return kExitBadInput;
  }
  const std::filesystem::path path = std::filesystem::path(folder) / report::kReportFileName;
  const core::Status written = core::WriteFileAtomically(
      path.string(), std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(html->data()), html->size()));
  if (!written) {
    std::fprintf(stderr, "xenoscope report: %s\n", written.error().message.c_str());
    return kExitWriteFailed;
  }
  std::printf("%s (%.1f MB)\n", path.string().c_str(), static_cast<double>(html->size()) / 1.0e6);
  return 0;
}

}  // namespace

void AddReportCommand(CLI::App& app, int& exit_code) {
  auto folder = std::make_shared<std::string>();
  CLI::App* cmd =
      app.add_subcommand("report", "Rebuild report.html (the interactive page) in a compare folder");
  cmd->add_option("folder", *folder, "a folder written by `xenoscope compare`")->required();
  cmd->callback([folder, &exit_code] { exit_code = RunReportCommand(*folder); });
}

}  // namespace xs::cli
