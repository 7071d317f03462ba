#include "cli/bench_bake.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <vector>

#include "bake/lightmap/lightmap_bake.h"
#include "cli/cli_common.h"
#include "cli/scene_source.h"

namespace xs::cli {

namespace {

double CpuSeconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

struct Run {
  double seconds = 0.0, cpu_seconds = 0.0;
  uint64_t rays = 0;
  size_t texels = 0;
};

}  // namespace

int RunBakeBenchCase(const BakeBenchOptions& options) {
  core::Expected<scenes::Scene> scene = LoadSceneArgument("hangar");
  if (!scene) {
    PrintError("bench", scene.error().message);
    return 1;
  }
  bake::LightmapOptions lm;
  lm.threads = static_cast<uint32_t>(std::max(0, options.threads));
  std::vector<Run> runs;
  for (int r = 0; r < std::max(1, options.reps); ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = CpuSeconds();
    core::Expected<std::unique_ptr<bake::LightmapSession>> session =
        bake::LightmapSession::Prepare(*scene, lm);
    if (!session) {
      PrintError("bench", session.error().message);
      return 1;
    }
    const bake::LightmapResult result =
        bake::FinishLightmap(session.value()->Plan(), session.value()->BakeShard(0, 1, {}));
    Run run;
    run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    run.cpu_seconds = CpuSeconds() - c0;
    run.rays = result.rays;
    run.texels = session.value()->Plan().texels.size();
    runs.push_back(run);
  }
  std::sort(runs.begin(), runs.end(), [](const Run& a, const Run& b) { return a.seconds < b.seconds; });
  const Run& m = runs[runs.size() / 2];
  std::printf(
      "case=bake_lightmap_hangar value=%.3f unit=Mrays/s seconds=%.2f cpu_seconds=%.2f rays=%llu texels=%zu "
      "threads=%d reps=%zu\n",
      static_cast<double>(m.rays) / m.seconds / 1e6, m.seconds, m.cpu_seconds,
      static_cast<unsigned long long>(m.rays), m.texels, options.threads, runs.size());
  std::fflush(stdout);
  return 0;
}

}  // namespace xs::cli
