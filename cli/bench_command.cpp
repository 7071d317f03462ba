// `xenoscope bench`: the benchmark workloads of bench_workloads.h (docs/benchmarks.md), one `case=...
// value=... unit=...` line per case. Each case: 3 warm-up frames, then `--reps` repetitions of at least
// `--seconds` each; the median is printed. Then the whole-frame cases of bench_frame.h
// (frame_hangar_<scheme>, ms/frame), which share one untimed PrepareScene. Timings belong in
// docs/benchmarks.md, never in tests.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "cli/bench_bake.h"
#include "cli/bench_bc3.h"
#include "cli/bench_frame.h"
#include "cli/bench_workloads.h"
#include "cli/cli_common.h"
#include "cli/commands.h"

namespace xs::cli {
namespace {

struct BenchOptions {
  double seconds = 1.0;
  int reps = 3;
  int threads = 2;
  std::string only;
  bool list = false;
  bool copy_out = false;
  unsigned frames = 0;                  // fixed frame count (no calibration), for instruction counting
  std::vector<std::string> bc3_images;  // inputs of bc3_encode (none: its built-in image)
};

constexpr const char* kBc3CaseName = "bc3_encode";
constexpr const char* kBakeCaseName = "bake_lightmap_hangar";

double Now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

int RunBench(const BenchOptions& options) {
  const std::vector<BenchCase> cases = AllBenchCases();
  const std::vector<std::string> frame_cases = FrameBenchCaseNames();
  if (options.list) {
    for (const BenchCase& c : cases) std::printf("%s\n", c.name.c_str());
    for (const std::string& name : frame_cases) std::printf("%s\n", name.c_str());
    std::printf("%s\n", kBc3CaseName);
    std::printf("%s\n", kBakeCaseName);
    return 0;
  }
  std::vector<std::string> wanted;
  std::stringstream only(options.only);
  for (std::string item; std::getline(only, item, ',');)
    if (!item.empty()) wanted.push_back(item);
  for (const std::string& w : wanted) {
    if (std::none_of(cases.begin(), cases.end(), [&](const BenchCase& c) { return c.name == w; }) &&
        std::find(frame_cases.begin(), frame_cases.end(), w) == frame_cases.end() && w != kBc3CaseName &&
        w != kBakeCaseName) {
      PrintError("bench", "unknown case '" + w + "' (see --list)");
      return kExitBadInput;
    }
  }
  raster::RendererOptions renderer_options;
  renderer_options.threads = options.threads;
  renderer_options.snap.pixel_center = raster::PixelCenter::kOpenGL;  // the workloads are defined in GL terms
  for (const BenchCase& c : cases) {
    if (!wanted.empty() && std::find(wanted.begin(), wanted.end(), c.name) == wanted.end()) continue;
    raster::Renderer renderer(renderer_options);
    BenchScene scene(c);
    unsigned frame = 0;
    const auto run = [&](unsigned n) {
      const double t0 = Now();
      for (unsigned i = 0; i < n; ++i) {
        (void)renderer.BeginPass(scene.Targets());
        scene.DrawFrame(renderer, frame++);
        (void)renderer.EndPass(options.copy_out);
      }
      return Now() - t0;
    };
    if (options.frames > 0) {
      const double elapsed = run(options.frames);
      std::printf("case=%s frames=%u seconds=%.4f\n", c.name.c_str(), options.frames, elapsed);
      continue;
    }
    run(3);  // warm-up
    unsigned n = 1;
    while (run(n) < options.seconds * 0.25 && n < (1u << 24)) n *= 2;  // calibrate
    const double per_frame_estimate = run(n) / n;
    const unsigned frames = std::max(1u, static_cast<unsigned>(options.seconds / per_frame_estimate));
    std::vector<double> values;
    for (int r = 0; r < options.reps; ++r) {
      const double elapsed = run(frames);
      const double per_frame = elapsed / frames;
      values.push_back(c.unit == "us/frame" ? per_frame * 1e6 : c.work_per_frame / per_frame / 1e6);
    }
    std::sort(values.begin(), values.end());
    std::printf("case=%s value=%.2f unit=%s threads=%d frames=%u reps=%d copy_out=%d\n", c.name.c_str(),
                values[values.size() / 2], c.unit.c_str(), options.threads, frames, options.reps,
                options.copy_out ? 1 : 0);
    std::fflush(stdout);
  }
  std::vector<std::string> frame_wanted;
  for (const std::string& name : frame_cases)
    if (wanted.empty() || std::find(wanted.begin(), wanted.end(), name) != wanted.end())
      frame_wanted.push_back(name);
  const int frames_status = RunFrameBenchCases(frame_wanted, {.seconds = options.seconds,
                                                              .reps = options.reps,
                                                              .threads = options.threads,
                                                              .frames = options.frames});
  if (frames_status != 0) return frames_status;
  if (wanted.empty() || std::find(wanted.begin(), wanted.end(), kBakeCaseName) != wanted.end()) {
    const int bake_status = RunBakeBenchCase({.reps = options.reps, .threads = options.threads});
    if (bake_status != 0) return bake_status;
  }
  if (!wanted.empty() && std::find(wanted.begin(), wanted.end(), kBc3CaseName) == wanted.end()) return 0;
  return RunBc3BenchCase({.seconds = options.seconds,
                          .reps = options.reps,
                          .threads = options.threads,
                          .image_paths = options.bc3_images});
}

}  // namespace

void AddBenchCommand(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<BenchOptions>();
  CLI::App* cmd = app.add_subcommand("bench", "Run the benchmark workloads (docs/benchmarks.md)");
  cmd->add_option("--seconds", options->seconds, "Minimum seconds per repetition")
      ->check(CLI::Range(0.01, 60.0))
      ->capture_default_str();
  cmd->add_option("--reps", options->reps, "Repetitions (the median is printed)")
      ->check(CLI::Range(1, 99))
      ->capture_default_str();
  cmd->add_option("--threads", options->threads, "Worker threads (0 = synchronous on the main thread)")
      ->check(CLI::Range(0, 256))
      ->capture_default_str();
  cmd->add_option("--only", options->only, "Comma-separated case names");
  cmd->add_flag("--list", options->list, "List the cases");
  cmd->add_option("--frames", options->frames,
                  "Run exactly this many frames and print the time (no warm-up)");
  cmd->add_flag("--copy-out", options->copy_out, "Also copy every frame out of EDRAM (a raw resolve)");
  cmd->add_option("--bc3-image", options->bc3_images,
                  "Input image of bc3_encode (repeatable; default: built-in)");
  cmd->callback([options, &exit_code] { exit_code = RunBench(*options); });
}

}  // namespace xs::cli
