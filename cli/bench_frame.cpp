#include "cli/bench_frame.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>

#include "cli/cli_common.h"
#include "frame/frame.h"
#include "scenes/builtin_scenes.h"
#include "xenos_formats/hdr_scheme.h"

namespace xs::cli {
namespace {

constexpr const char* kScene = "hangar";

double Now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string CaseName(const formats::HdrScheme& scheme) {
  return std::string("frame_") + kScene + "_" + scheme.Name();
}

}  // namespace

std::vector<std::string> FrameBenchCaseNames() {
  std::vector<std::string> names;
  for (const formats::HdrScheme& scheme : formats::AllHdrSchemes()) names.push_back(CaseName(scheme));
  return names;
}

int RunFrameBenchCases(const std::vector<std::string>& names, const FrameBenchOptions& options) {
  if (names.empty()) return 0;
  const std::optional<scenes::Scene> scene = scenes::MakeBuiltinScene(kScene);
  if (!scene) {
    PrintError("bench", std::string("no built-in scene '") + kScene + "'");
    return kExitRuntimeFailure;
  }
  // Shared by every case and not timed; prepare uses TBB's default threads (PrepareOptions::threads = -1).
  core::Expected<std::shared_ptr<const frame::PreparedScene>> prepared = frame::PrepareScene(*scene);
  if (!prepared) {
    PrintError("bench", std::string(kScene) + ": " + prepared.error().message);
    return kExitRuntimeFailure;
  }
  for (const std::string& warning : frame::PrepareWarnings(**prepared)) PrintWarning("bench", warning);
  std::printf("prepare=%s seconds=%.3f\n", kScene, frame::PrepareSeconds(**prepared));
  std::fflush(stdout);

  for (const formats::HdrScheme& scheme : formats::AllHdrSchemes()) {
    const std::string name = CaseName(scheme);
    if (std::find(names.begin(), names.end(), name) == names.end()) continue;
    frame::FrameOptions frame_options;
    frame_options.scheme = scheme;
    frame_options.threads = options.threads;  // 1152x640, auto exposure: the defaults
    std::string error;
    // Seconds for n frames, or a negative value after an error (stored in `error`).
    const auto run = [&](unsigned n) {
      const double t0 = Now();
      for (unsigned i = 0; i < n; ++i) {
        const core::Expected<frame::FrameResult> result = frame::RenderFrame(**prepared, frame_options);
        if (!result) {
          error = result.error().message;
          return -1.0;
        }
      }
      return Now() - t0;
    };
    const auto fail = [&] {
      PrintError("bench", name + ": " + error);
      return kExitRuntimeFailure;
    };
    if (options.frames > 0) {
      const double elapsed = run(options.frames);
      if (elapsed < 0.0) return fail();
      std::printf("case=%s frames=%u seconds=%.4f\n", name.c_str(), options.frames, elapsed);
      std::fflush(stdout);
      continue;
    }
    // A frame takes about a second: one warm-up frame is also the calibration.
    const double warm_up = run(1);
    if (warm_up < 0.0) return fail();
    const unsigned frames = std::max(1u, static_cast<unsigned>(options.seconds / warm_up));
    std::vector<double> values;
    for (int r = 0; r < options.reps; ++r) {
      const double elapsed = run(frames);
      if (elapsed < 0.0) return fail();
      values.push_back(elapsed / frames * 1e3);
    }
    std::sort(values.begin(), values.end());
    std::printf("case=%s value=%.1f unit=ms/frame threads=%d frames=%u reps=%d\n", name.c_str(),
                values[values.size() / 2], options.threads, frames, options.reps);
    std::fflush(stdout);
  }
  return 0;
}

}  // namespace xs::cli
