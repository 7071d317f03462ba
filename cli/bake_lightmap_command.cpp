// `xenoscope bake lightmap` and `xenoscope bake merge`: the SH light-map bake (bake/lightmap/) from the
// command line. Parsing and printing only.
//   xenoscope bake lightmap SCENE [--out DIR] [--quality draft|low|medium|high] [--samples N] [--bounces B]
//       [--texels-per-meter T] [--page-size N] [--seed S] [--punctual dynamic|static] [--threads N]
//       [--shard i/N | --shard auto [--shard-count N]] [--no-compress]
//       [--no-denoise] [--no-seam-blend]
//       [--envmap FILE [--envmap-rotation DEG] [--envmap-scale STOPS]] [--sky preetham|cie|none]
//       [--turbidity T] [--sun-elevation DEG] [--sun-azimuth DEG] [--sun on|off] [--ground-albedo A]
//     SCENE is a built-in name or a glTF file; the environment options are render's and compare's
//     (cli/scene_options.h), so the bake is lit by the sky the frame shows (the map's identity is in the
//     scene hash). DIR (default lightmap_<scene>) is created if missing; the bake
//     writes DIR/lightmap.json, DIR/lightmap_page<P>.exr, DIR/lightmap_page<P>_shipped.exr and
//     DIR/lightmap_run.json (bake/lightmap/lightmap_files.h), and unless --no-compress the DXT5 pages
//     (bake/lightmap/lightmap_compress.h). With --shard it writes only
//     DIR/lightmap_shard_<i>_of_<N>.xslm, the raw sums of its share of the texels. --shard auto takes i from
//     JOB_COMPLETION_INDEX (Kubernetes Indexed Job; N from --shard-count, required) or from
//     SLURM_ARRAY_TASK_ID − SLURM_ARRAY_TASK_MIN with N = SLURM_ARRAY_TASK_COUNT (Slurm job array).
//   xenoscope bake merge SHARD... --out DIR [--no-compress]
//     Combines every shard of one bake and writes exactly the files the unsharded bake writes (but for the
//     timing in lightmap_run.json).
// Exit status: 0; 2 with one line for bad input (options, scene, a layout beyond the limits); 1 when a file
// cannot be written. A failed or interrupted run leaves --out as it was (OutFolder below).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <thread>

#include <unistd.h>
#include <vector>

#include "bake/lightmap/lightmap_bake.h"
#include "bake/lightmap/lightmap_files.h"
#include "cli/cli_common.h"
#include "cli/commands.h"
#include "cli/scene_options.h"
#include "cli/scene_source.h"
#include "core/atomic_folder.h"
#include "core/signal_cleanup.h"
#include "core/terminal_progress.h"

namespace xs::cli {
namespace {

constexpr int kExitFailed = kExitRuntimeFailure;

struct BakeLightmapArgs {
  std::string scene;
  std::string out;
  std::string quality;
  std::string samples;
  std::string bounces = "3";
  std::string texels_per_meter = "4";
  std::string page_size = "1024";
  std::string seed = "1";
  std::string punctual = "dynamic";
  std::string threads = "0";
  std::string shard;
  std::string shard_count;
  bool no_denoise = false;
  bool no_seam_blend = false;
  SceneLightingOptions lighting;  // --envmap, --sky, --sun... as render and compare take them
  bool no_compress = false;       // no DXT5 pages (bake/lightmap/lightmap_compress.h)
};

struct MergeArgs {
  std::vector<std::string> shards;
  std::string out;
  bool no_compress = false;  // as bake lightmap --no-compress, so that the merge writes what that bake writes
};

std::optional<uint64_t> ParseUnsigned(const std::string& text, uint64_t lo, uint64_t hi) {
  if (text.empty() || text.size() > 20) return std::nullopt;
  uint64_t v = 0;
  for (char c : text) {
    if (c < '0' || c > '9') return std::nullopt;
    if (v > (UINT64_MAX - 9) / 10) return std::nullopt;
    v = v * 10 + static_cast<uint64_t>(c - '0');
  }
  if (v < lo || v > hi) return std::nullopt;
  return v;
}

std::optional<double> ParsePositive(const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !(v > 0.0) || v > bake::kLightmapMaxTexelsPerMeter)
    return std::nullopt;
  return v;
}

// A limit as the user would type it ("10000", "0.5").
std::string ShortNumber(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

std::string PageSizeRange() {
  return std::to_string(bake::kLightmapMinPageSizePx) + ".." + std::to_string(bake::kLightmapMaxPageSizePx);
}

const char* Env(const char* name) {
  const char* v = std::getenv(name);
  return v != nullptr && *v != '\0' ? v : nullptr;
}

// "i/N", or "auto" through the environment; error text in `why`.
bool ParseShard(const BakeLightmapArgs& args, uint32_t& index, uint32_t& count, std::string& why) {
  if (args.shard == "auto") {
    if (const char* k8s = Env("JOB_COMPLETION_INDEX")) {
      const auto n = ParseUnsigned(args.shard_count, 1, 1u << 20);
      if (!n) {
        why = "--shard auto with JOB_COMPLETION_INDEX needs --shard-count N (the Job's completions)";
        return false;
      }
      const auto i = ParseUnsigned(k8s, 0, *n - 1);
      if (!i) {
        why = std::string("JOB_COMPLETION_INDEX '") + k8s + "' is not an index below --shard-count";
        return false;
      }
      index = static_cast<uint32_t>(*i);
      count = static_cast<uint32_t>(*n);
      return true;
    }
    const char* id = Env("SLURM_ARRAY_TASK_ID");
    const char* n_text = Env("SLURM_ARRAY_TASK_COUNT");
    if (id != nullptr && n_text != nullptr) {
      const char* min_text = Env("SLURM_ARRAY_TASK_MIN");
      const auto n = ParseUnsigned(n_text, 1, 1u << 20);
      const auto lo = ParseUnsigned(min_text != nullptr ? min_text : "0", 0, UINT32_MAX);
      const auto i = ParseUnsigned(id, 0, UINT32_MAX);
      if (!n || !lo || !i || *i < *lo || *i - *lo >= *n) {
        why = std::string("SLURM_ARRAY_TASK_ID '") + id + "' (min " + (min_text ? min_text : "0") +
              ") is not an index below SLURM_ARRAY_TASK_COUNT '" + n_text + "'";
        return false;
      }
      index = static_cast<uint32_t>(*i - *lo);
      count = static_cast<uint32_t>(*n);
      return true;
    }
    why =
        "--shard auto needs JOB_COMPLETION_INDEX (with --shard-count) or SLURM_ARRAY_TASK_ID and "
        "SLURM_ARRAY_TASK_COUNT in the environment";
    return false;
  }
  const size_t slash = args.shard.find('/');
  const auto n =
      slash == std::string::npos ? std::nullopt : ParseUnsigned(args.shard.substr(slash + 1), 1, 1u << 20);
  const auto i = n ? ParseUnsigned(args.shard.substr(0, slash), 0, *n - 1) : std::nullopt;
  if (!n || !i) {
    why = "--shard '" + args.shard + "' is not i/N with 0 <= i < N, or auto";
    return false;
  }
  index = static_cast<uint32_t>(*i);
  count = static_cast<uint32_t>(*n);
  return true;
}

// The --out folder. Every file is first written into a fresh sibling temporary ".<dir>.tmp-<pid>-<n>"
// (core/atomic_folder.h: registered for removal on SIGINT / SIGTERM / SIGHUP, and one a SIGKILLed bake left
// is removed by the next bake into the same folder). Commit: when `dir` does not exist, the temporary is
// renamed to it (so a failed or interrupted run leaves no folder); when it exists (a previous bake, shards of
// other processes, the user's own files), the new files are moved into it one by one, lightmap.json last,
// with the signal path deferred for those renames (core::SignalDeferral), so an interrupt leaves either
// the previous bake or the new one, never a mix; other files in the folder are kept. A shard's one file goes
// straight into an existing folder (Open).
class OutFolder {
 public:
  // Checks that `dir` can be made (its parent exists); creates nothing. Error text in `why`.
  bool Check(const std::string& dir, std::string& why) {
    final_ = core::FolderDestinationPath(dir);
    std::error_code error;
    if (std::filesystem::is_directory(final_, error)) return true;
    if (std::filesystem::exists(final_, error)) {
      why = "--out '" + dir + "' exists and is not a folder";
      return false;
    }
    const std::filesystem::path parent = final_.parent_path();
    if (!parent.empty() && !std::filesystem::is_directory(parent, error)) {
      why = "the folder of --out '" + dir + "' does not exist";
      return false;
    }
    return true;
  }
  // The folder to write into (the temporary, created now); empty after an error in `why`. A shard (one
  // file, written atomically by itself) goes straight into an existing folder: shards of one bake on
  // several machines share it, and a temporary folder there could be taken for a SIGKILLed run's by a
  // machine where its pid does not run.
  std::string Open(bool single_file, std::string& why) {
    std::error_code exists_error;
    if (single_file && std::filesystem::is_directory(final_, exists_error)) return final_.string();
    core::AtomicFolderOptions options;
    options.writer = "xenoscope bake";
    core::Expected<core::AtomicFolder> folder = core::AtomicFolder::Create(final_, options);
    if (!folder) {
      why = folder.error().message;
      return "";
    }
    temporary_.emplace(std::move(folder.value()));
    return temporary_->temporary().string();
  }
  bool Commit(std::string& why) {
    if (!temporary_) return true;  // written in place (Open)
    std::error_code error;
    if (!std::filesystem::exists(final_, error)) {
      const core::Status renamed = temporary_->Commit(false);
      if (renamed) return true;
      if (!std::filesystem::exists(final_, error)) {
        why = renamed.error().message;
        return false;
      }
    }
    // The folder exists (or appeared meanwhile, e.g. made by another shard): move the files in.
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(temporary_->temporary(), error))
      files.push_back(entry.path());
    if (error) {
      why = "cannot list '" + temporary_->temporary().string() + "': " + error.message();
      return false;
    }
    std::sort(files.begin(), files.end(), [](const auto& x, const auto& y) {
      return std::pair(x.filename() == "lightmap.json", x) < std::pair(y.filename() == "lightmap.json", y);
    });
    const core::SignalDeferral deferral;  // a signal now takes effect after the last rename
    for (const std::filesystem::path& file : files) {
      std::filesystem::rename(file, final_ / file.filename(), error);
      if (error) {
        why = "cannot move '" + file.string() + "' into --out '" + final_.string() + "': " + error.message();
        return false;
      }
    }
    return true;
  }

 private:
  std::filesystem::path final_;
  std::optional<core::AtomicFolder> temporary_;  // its destructor removes what is left of it
};

uint32_t ThreadsUsed(uint32_t threads) {
  return threads > 0 ? threads : std::max(1u, std::thread::hardware_concurrency());
}

void PrintSummary(const bake::LightmapPlan& plan, const bake::LightmapResult& result, double seconds,
                  const std::string& dir) {
  uint32_t valid = 0, invalid = 0;
  for (const bake::LightmapPageImage& p : result.pages) {
    valid += p.count_valid;
    invalid += p.count_invalid;
  }
  std::printf("light map of %s: %zu page(s), %u texels baked, %u invalid; %u samples, %u bounces; %llu rays",
              plan.scene_source.c_str(), result.pages.size(), valid, invalid, plan.options.samples,
              plan.options.bounces, static_cast<unsigned long long>(result.rays));
  if (seconds > 0.0)
    std::printf(" in %.2f s (%.2f Mrays/s)", seconds, static_cast<double>(result.rays) / seconds / 1e6);
  std::printf("\nwrote %s/lightmap.json\n", dir.c_str());
}

int RunBakeLightmap(const BakeLightmapArgs& args) {
  constexpr const char* kCommand = "bake lightmap";
  const auto bad = [&](const std::string& message) {
    PrintError(kCommand, message);
    return kExitBadInput;
  };
  bake::LightmapOptions options;
  if (!args.quality.empty()) {
    const std::optional<uint32_t> samples = bake::LightmapQualitySamples(args.quality);
    if (!samples) return bad("--quality '" + args.quality + "' is not draft, low, medium or high");
    options.samples = *samples;
    options.quality = args.quality;
  }
  if (!args.samples.empty()) {
    const auto samples = ParseUnsigned(args.samples, 1, 1u << 20);
    if (!samples) return bad("--samples '" + args.samples + "' is not an integer in 1..1048576");
    options.samples = static_cast<uint32_t>(*samples);
    options.quality = "custom";
  }
  const auto bounces = ParseUnsigned(args.bounces, 0, 16);
  if (!bounces) return bad("--bounces '" + args.bounces + "' is not an integer in 0..16");
  options.bounces = static_cast<uint32_t>(*bounces);
  const auto tpm = ParsePositive(args.texels_per_meter);
  if (!tpm)
    return bad("--texels-per-meter '" + args.texels_per_meter + "' is not a number in (0, " +
               ShortNumber(bake::kLightmapMaxTexelsPerMeter) + "]");
  options.texels_per_meter = *tpm;
  const auto page = ParseUnsigned(args.page_size, bake::kLightmapMinPageSizePx, bake::kLightmapMaxPageSizePx);
  if (!page) return bad("--page-size '" + args.page_size + "' is not an integer in " + PageSizeRange());
  options.page_size_cap_px = static_cast<uint32_t>(*page);
  const auto seed = ParseUnsigned(args.seed, 0, UINT64_MAX);
  if (!seed) return bad("--seed '" + args.seed + "' is not an unsigned integer");
  options.seed = *seed;
  if (args.punctual != "dynamic" && args.punctual != "static")
    return bad("--punctual '" + args.punctual + "' is not dynamic or static");
  options.punctual =
      args.punctual == "static" ? bake::LightmapPunctual::kStatic : bake::LightmapPunctual::kDynamic;
  const auto threads = ParseUnsigned(args.threads, 0, 1024);
  if (!threads) return bad("--threads '" + args.threads + "' is not an integer in 0..1024");
  options.threads = static_cast<uint32_t>(*threads);
  options.denoise = !args.no_denoise;
  options.seams = !args.no_seam_blend;
  uint32_t shard = 0, shard_count = 1;
  std::string why;
  const bool sharded = !args.shard.empty();
  if (sharded && !ParseShard(args, shard, shard_count, why)) return bad(why);
  if (!sharded && !args.shard_count.empty()) return bad("--shard-count needs --shard auto");

  core::Expected<scenes::Scene> scene = LoadSceneArgument(args.scene);
  if (!scene) return bad(scene.error().message);
  if (core::Status lit = ApplySceneLightingOptions(args.lighting, scene.value()); !lit)
    return bad(lit.error().message);
  std::string name = std::filesystem::path(args.scene).stem().string();
  const std::string dir = args.out.empty() ? "lightmap_" + name : args.out;
  OutFolder out;
  if (!out.Check(dir, why)) return bad(why);

  core::TerminalProgress progress("xenoscope bake lightmap");
  progress.Stage("charts, texels and rays for " + scene->source);
  const auto start = std::chrono::steady_clock::now();
  core::Expected<std::unique_ptr<bake::LightmapSession>> session =
      bake::LightmapSession::Prepare(*scene, options);
  if (!session) {
    progress.Done();
    // The scene or the options: a chart beyond the page cap, a layout beyond kLightmapMaxTexels, a bad
    // sun or environment — bad input (README "Exit codes": a size beyond a limit is 2). Nothing was
    // written. (An Embree device that cannot be made, the one internal cause, is reported the same way.)
    PrintError(kCommand, session.error().message);
    return kExitBadInput;
  }
  const bake::LightmapSession& s = *session.value();
  const std::vector<bake::LightmapTexelSum> sums = s.BakeShard(shard, shard_count, [&](double f) {
    progress.Stage("baking " + std::to_string(static_cast<int>(f * 100.0)) + " % of " +
                   std::to_string(s.Plan().texels.size()) + " texels");
  });
  const auto failed = [&](const std::string& message) {
    progress.Done();
    PrintError(kCommand, message);
    return kExitFailed;
  };
  if (sharded) {
    progress.Stage("writing the shard");
    const std::string file =
        "lightmap_shard_" + std::to_string(shard) + "_of_" + std::to_string(shard_count) + ".xslm";
    const std::string write_dir = out.Open(/*single_file=*/true, why);
    if (write_dir.empty()) return failed(why);
    const core::Status status = bake::WriteLightmapShard((std::filesystem::path(write_dir) / file).string(),
                                                         s.Plan(), shard, shard_count, sums);
    if (!status) return failed(status.error().message);
    if (!out.Commit(why)) return failed(why);
    progress.Done();
    const std::string path = (std::filesystem::path(dir) / file).string();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("shard %u/%u of %s: %zu of %zu texels in %.2f s; wrote %s\n", shard, shard_count,
                s.Plan().scene_source.c_str(), sums.size(), s.Plan().texels.size(), seconds, path.c_str());
    return 0;
  }
  progress.Stage("dilating and writing");
  const bake::LightmapResult result = bake::FinishLightmap(s.Plan(), sums);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::string write_dir = out.Open(/*single_file=*/false, why);
  if (write_dir.empty()) return failed(why);
  const core::Status status = bake::WriteLightmapFolder(write_dir, s.Plan(), result, seconds,
                                                        ThreadsUsed(options.threads), !args.no_compress);
  if (!status) return failed(status.error().message);
  if (!out.Commit(why)) return failed(why);
  progress.Done();
  PrintSummary(s.Plan(), result, seconds, dir);
  return 0;
}

int RunBakeMerge(const MergeArgs& args) {
  constexpr const char* kCommand = "bake merge";
  if (args.out.empty()) {
    PrintError(kCommand, "--out DIR is required");
    return kExitBadInput;
  }
  const auto start = std::chrono::steady_clock::now();
  core::Expected<bake::LightmapMerged> merged = bake::MergeLightmapShards(args.shards);
  if (!merged) {
    PrintError(kCommand, merged.error().message);
    return kExitBadInput;
  }
  std::string why;
  OutFolder out;
  if (!out.Check(args.out, why)) {
    PrintError(kCommand, why);
    return kExitBadInput;
  }
  const bake::LightmapResult result = bake::FinishLightmap(merged->plan, merged->sums);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::string write_dir = out.Open(/*single_file=*/false, why);
  const core::Status status = write_dir.empty() ? core::Status(core::MakeError(why))
                                                : bake::WriteLightmapFolder(write_dir, merged->plan, result,
                                                                            seconds, 1, !args.no_compress);
  if (!status || !out.Commit(why)) {
    PrintError(kCommand, status ? why : status.error().message);
    return kExitFailed;
  }
  std::printf("merged %zu shard(s)\n", args.shards.size());
  PrintSummary(merged->plan, result, 0.0, args.out);
  return 0;
}

}  // namespace

void AddBakeLightmapCommands(CLI::App& bake, int& exit_code) {
  auto a = std::make_shared<BakeLightmapArgs>();
  auto* lm = bake.add_subcommand("lightmap", "bake a scene's SH light map with Embree (global illumination)");
  lm->add_option("scene", a->scene, "built-in scene name or glTF file")->required()->type_name("SCENE");
  lm->add_option("--out", a->out, "output folder, created if missing (default lightmap_<scene>)")
      ->type_name("DIR");
  lm->add_option("--quality", a->quality,
                 "draft 16, low 64 (default), medium 256, high 1024 samples per texel")
      ->type_name("draft|low|medium|high");
  lm->add_option("--samples", a->samples, "hemisphere samples per texel (overrides --quality)")
      ->type_name("N");
  lm->add_option("--bounces", a->bounces, "diffuse reflections between emitter and texel, 0..16 (default 3)")
      ->type_name("B");
  lm->add_option("--texels-per-meter", a->texels_per_meter, "light-map texel density (default 4)")
      ->type_name("T");
  lm->add_option("--page-size", a->page_size,
                 "page size cap in texels, " + PageSizeRange() + " (default 1024)")
      ->type_name("N");
  lm->add_option("--seed", a->seed, "random seed (default 1)")->type_name("S");
  lm->add_option("--punctual", a->punctual, "dynamic (default: frame-time lights) or static (baked)")
      ->type_name("dynamic|static");
  lm->add_option("--threads", a->threads, "worker threads, 0 = all (never changes the result)")
      ->type_name("N");
  lm->add_option("--shard", a->shard, "bake shard i of N only (raw sums), or auto from Kubernetes/Slurm")
      ->type_name("i/N|auto");
  lm->add_option("--shard-count", a->shard_count, "N for --shard auto under Kubernetes")->type_name("N");
  lm->add_flag("--no-denoise", a->no_denoise,
               "skip the edge-aware denoiser (on by default: 3 a-trous rounds, range sigma 0.5)");
  lm->add_flag("--no-seam-blend", a->no_seam_blend, "skip blending the texels along UV seams");
  // The sky the frame would light the scene with (cli/scene_options.h); what only a frame has (background,
  // camera) is not a bake option.
  AddSceneLightingOptions(*lm, a->lighting);
  for (const char* frame_only : {"--background", "--camera", "--camera-orbit"})
    lm->remove_option(lm->get_option(frame_only));
  lm->add_flag("--no-compress", a->no_compress, "write no DXT5 pages (Halo's compressed form)");
  lm->callback([a, &exit_code] { exit_code = RunBakeLightmap(*a); });

  auto m = std::make_shared<MergeArgs>();
  auto* merge = bake.add_subcommand("merge", "merge light-map shards into the unsharded bake's files");
  merge->add_option("shards", m->shards, "every shard file of one bake")->required()->type_name("SHARD...");
  merge->add_option("--out", m->out, "output folder, created if missing")->type_name("DIR");
  merge->add_flag("--no-compress", m->no_compress, "write no DXT5 pages (as bake lightmap --no-compress)");
  merge->callback([m, &exit_code] { exit_code = RunBakeMerge(*m); });
}

}  // namespace xs::cli
