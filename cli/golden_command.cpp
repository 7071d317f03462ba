// `xenoscope golden update|verify MANIFEST [--out DIR] [--junit FILE] [--threads N]`: golden-image tests for
// anyone's CI (golden/golden_run.h has the rules, golden/manifest.h the manifest). Parsing and printing only.
// stdout: one line per case ("PASS  name  ..."), then a summary line. stderr: a one-line error
// "xenoscope golden: ..." for a manifest or file error; progress only when stderr is a terminal.
// Exit status, like OpenImageIO's idiff: 0 all pass, 1 only warnings, 2 a failure, 3 a size mismatch, 4 a
// file error (manifest, scene, image, writing). Command-line errors never reach this command: the CLI11
// parser rejects them first and exits 2, as for every command (README's exit-code table) — which in idiff's
// codes would read as "a failure"; an open question, not yet decided.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>

#include "cli/commands.h"
#include "core/atomic_file.h"
#include "golden/golden_run.h"

namespace xs::cli {
namespace {

struct GoldenCommandOptions {
  std::string action;
  std::string manifest;
  std::string out = "golden-out";
  std::string junit;
  int threads = -1;
};

int RunGoldenCommand(const GoldenCommandOptions& options) {
  // The JUnit file is written after every case has rendered: a folder that is not there is a file error
  // now, not after minutes of rendering.
  if (!options.junit.empty()) {
    const std::filesystem::path folder = std::filesystem::path(options.junit).parent_path();
    std::error_code error;
    if (!folder.empty() && !std::filesystem::is_directory(folder, error)) {
      std::fprintf(stderr, "xenoscope golden: --junit '%s': no folder '%s'\n", options.junit.c_str(),
                   folder.string().c_str());
      return golden::kExitFileError;
    }
  }
  golden::RunOptions run;
  run.out_folder = options.out;
  run.threads = options.threads >= 0 ? options.threads
                                     : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  run.on_case = [](const golden::CaseResult& r) {
    const std::string line = golden::CaseLine(r) + "\n";
    std::fwrite(line.data(), 1, line.size(), stdout);
    std::fflush(stdout);
  };
  std::string error;
  const bool update = options.action == "update";
  golden::RunReport report =
      update ? golden::Update(options.manifest, run, &error) : golden::Verify(options.manifest, run, &error);
  if (!error.empty()) std::fprintf(stderr, "xenoscope golden: %s\n", error.c_str());
  if (!options.junit.empty() && !update) {
    const std::string xml = golden::JunitXml(report);
    const core::Status written = core::WriteFileAtomically(
        options.junit, std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(xml.data()), xml.size()));
    if (!written) {
      std::fprintf(stderr, "xenoscope golden: %s\n", written.error().message.c_str());
      report.exit_code = golden::kExitFileError;
    }
  }
  const std::string summary = golden::SummaryLine(report, update ? "update" : "verify") + "\n";
  std::fwrite(summary.data(), 1, summary.size(), stdout);
  return report.exit_code;
}

}  // namespace

void AddGoldenCommand(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<GoldenCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "golden",
      "Golden-image tests from a JSON manifest: verify renders every case and compares its raw checksum "
      "(else the display image under the case's tolerance); update records the current results. Exit "
      "like idiff: 0 pass, 1 warnings, 2 failure, 3 size mismatch, 4 file error");
  cmd->add_option("action", options->action, "verify or update")
      ->required()
      ->check(CLI::IsMember({"verify", "update"}));
  cmd->add_option("manifest", options->manifest, "the manifest (JSON; paths in it are relative to it)")
      ->required();
  cmd->add_option("--out", options->out, "verify: folder for the actual/expected/diff PNGs of failing cases")
      ->capture_default_str();
  cmd->add_option("--junit", options->junit, "verify: also write JUnit XML to this file");
  cmd->add_option("--threads", options->threads,
                  "worker threads (0 = synchronous; default: the hardware concurrency; results do not depend "
                  "on it)")
      ->check(CLI::Range(0, 256));
  cmd->callback([options, &exit_code] { exit_code = RunGoldenCommand(*options); });
}

}  // namespace xs::cli
