// `xenoscope compare`: one scene rendered under several HDR schemes at fp32's exposure, measured against
// fp32, written into an output folder (compare/compare_run.h has the files, the metrics and the folder
// rules). Parsing and printing only.
//   xenoscope compare [SCENE] [--out DIR] [--schemes a,b,...] [--width W] [--height H] [--msaa 1|2|4]
//                     [--exposure STOPS|auto] [--threads N] [--float-blend emulate|skip] [--prt-strata N]
//                     [--json] [--force]
// SCENE: a built-in scene name (`xenoscope scenes`) or a .gltf/.glb file (cli/scene_source.h); default:
// hangar; for `stops` (the exposure wedge) the exposure defaults to 0 stops so that white is 1 cd/m^2 and the
// measured exposure range is printed too (compare/stops_wedge_measure.h). The folder also gets report.html
// (report/report.h). stdout: the table (compare_output.h ReportTable), or with --json the summary.json text.
// stderr: one-line errors "xenoscope compare: ...", scene warnings, and a note when an earlier result folder
// was replaced; progress only when stderr is a terminal. Exit status: 0 on success, 2 for bad input (an
// option, the scene, a scheme name, a destination that is not ours without --force, a frame the renderer
// refuses), 1 when writing fails. On any error no output folder is created and an existing one is left as it
// was.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli/cli_common.h"
#include "cli/commands.h"
#include "cli/scene_lightmap.h"
#include "cli/scene_options.h"
#include "cli/scene_source.h"
#include "compare/compare_output.h"
#include "compare/compare_run.h"
#include "core/parse_number.h"
#include "report/report.h"
#include "xenos_formats/edram.h"
#include "xenos_formats/hdr_scheme.h"

namespace xs::cli {
namespace {

constexpr const char* kCommand = "compare";  // as in "xenoscope compare: ..."

constexpr float kMaxExposureMagnitudeStops = 64.0f;

struct CompareCommandOptions {
  std::string scene = "hangar";
  std::string out = compare::kDefaultOutputFolder;
  std::string schemes;  // empty = all
  uint32_t width = frame::kDefaultFrameWidthPx;
  uint32_t height = frame::kDefaultFrameHeightPx;
  uint32_t msaa = 1;
  std::string exposure;  // empty: auto, except 0 for the stops wedge (white = 1 cd/m^2, scenes/stops_wedge.h)
  int threads = kDefaultThreads;  // the hardware concurrency
  std::string float_blend = "emulate";
  uint32_t prt_strata = frame::PrepareOptions{}.prt_strata;
  bool json = false;
  bool force = false;
  SceneLightingOptions lighting;  // --envmap, --sky, --background, ... (cli/scene_options.h)
  SceneLightmapOptions lightmap;  // --lightmap, --no-lightmap, ... (cli/scene_lightmap.h)
};

std::string AllSchemeNames() {
  std::string list;
  for (const formats::HdrScheme& scheme : formats::AllHdrSchemes()) {
    if (!list.empty()) list.append(", ");
    list.append(scheme.Name());
  }
  return list;
}

std::string SchemeNameList() { return AllSchemeNames() + ", dual"; }

core::Expected<std::vector<formats::HdrScheme>> ParseSchemes(const std::string& text) {
  std::vector<formats::HdrScheme> schemes;
  if (text.empty()) return schemes;
  std::size_t begin = 0;
  while (true) {
    const std::size_t comma = text.find(',', begin);
    const std::string item(
        core::TrimBlanks(text.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin)));
    const std::optional<formats::HdrScheme> scheme = formats::ParseHdrScheme(item);
    if (!scheme)
      return core::MakeError("unknown scheme '" + item + "' in --schemes (accepted: " + SchemeNameList() +
                             ")");
    for (const formats::HdrScheme& seen : schemes) {
      if (seen.Name() == scheme->Name())
        return core::MakeError("--schemes lists '" + scheme->Name() + "' twice");
    }
    schemes.push_back(*scheme);
    if (comma == std::string::npos) break;
    begin = comma + 1;
  }
  return schemes;
}

core::Expected<std::optional<float>> ParseExposure(const std::string& text) {
  if (core::TrimBlanks(text) == "auto") return std::optional<float>{};
  const core::Expected<float> stops = core::ParseFloatInput(text);
  if (!stops || !std::isfinite(*stops) || std::fabs(*stops) > kMaxExposureMagnitudeStops)
    return core::MakeError("--exposure '" + text +
                           "': expected 'auto' or a finite number of stops in [-64, 64]");
  return std::optional<float>{*stops};
}

int RunCompareCommand(const CompareCommandOptions& options) {
  const core::Expected<std::vector<formats::HdrScheme>> schemes = ParseSchemes(options.schemes);
  if (!schemes) {
    PrintError(kCommand, schemes.error().message);
    return kExitBadInput;
  }
  const std::optional<formats::MsaaSamples> msaa = formats::MsaaFromSampleCount(options.msaa);
  if (!msaa) {
    PrintError(kCommand, "--msaa must be 1, 2 or 4");
    return kExitBadInput;
  }
  const core::Expected<std::optional<float>> exposure =
      ParseExposure(!options.exposure.empty()  ? options.exposure
                    : options.scene == "stops" ? "0"
                                               : "auto");
  if (!exposure) {
    PrintError(kCommand, exposure.error().message);
    return kExitBadInput;
  }
  core::Expected<scenes::Scene> scene = LoadSceneArgument(options.scene);
  if (!scene) {
    PrintError(kCommand, scene.error().message);
    return kExitBadInput;
  }
  if (core::Status applied =
          ApplySceneOptions(options.lighting, options.width, options.height, scene.value());
      !applied) {
    PrintError(kCommand, applied.error().message);
    return kExitBadInput;
  }
  for (const std::string& warning : scene->warnings) PrintWarning(kCommand, warning);

  compare::CompareOptions run;
  run.schemes = *schemes;
  run.width_px = options.width;
  run.height_px = options.height;
  run.msaa = *msaa;
  run.threads = ResolveThreads(options.threads);
  run.exposure_stops = *exposure;
  run.float_blend =
      options.float_blend == "skip" ? frame::FloatBlend::kSkipBlendedDraws : frame::FloatBlend::kEmulate;
  run.output_folder = options.out;
  run.force = options.force;
  run.prepare.prt_strata = options.prt_strata;
  // What RunCompare would refuse, refused before a first-use light-map bake (which can take a minute).
  if (core::Status size = frame::CheckFrameSize(run.width_px, run.height_px, run.msaa); !size) {
    PrintError(kCommand, "--width, --height, --msaa: " + size.error().message);
    return kExitBadInput;
  }
  if (core::Status folder = compare::CheckCompareOutputFolder(run); !folder) {
    PrintError(kCommand, folder.error().message);
    return kExitBadInput;
  }
  core::Expected<std::shared_ptr<const frame::FrameLightmap>> lightmap =
      ResolveSceneLightmap(options.lightmap, options.scene, *scene, isatty(STDERR_FILENO) == 1);
  if (!lightmap) {
    PrintError(kCommand, lightmap.error().message);
    return kExitBadInput;
  }
  run.prepare.lightmap = *lightmap;
  run.finish_folder = [](const std::filesystem::path& folder) { return report::WriteReport(folder); };
  compare::CompareFailure failure = compare::CompareFailure::kInput;
  const core::Expected<compare::CompareReport> report = compare::RunCompare(*scene, run, &failure);
  if (!report) {
    PrintError(kCommand, report.error().message);
    return failure == compare::CompareFailure::kOutput ? kExitRuntimeFailure : kExitBadInput;
  }
  // report->warnings starts with the loader's, printed above already (they printed twice before).
  for (size_t i = scene->warnings.size(); i < report->warnings.size(); ++i)
    PrintWarning(kCommand, report->warnings[i]);
  if (report->replaced_foreign) {
    PrintError(kCommand, "replaced '" + options.out + "' (not made by xenoscope compare; --force)");
  } else if (report->replaced_previous) {
    PrintError(kCommand, "replaced the earlier results in '" + options.out + "'");
  }
  const std::string text = options.json ? compare::ReportJson(*report) : compare::ReportTable(*report);
  std::fwrite(text.data(), 1, text.size(), stdout);
  return 0;
}

}  // namespace

void AddCompareCommand(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<CompareCommandOptions>();
  CLI::App* cmd = app.add_subcommand("compare",
                                     "Render a scene under every HDR scheme at one exposure, measure each "
                                     "against fp32 and write images and a "
                                     "report");
  cmd->add_option("scene", options->scene,
                  "built-in scene name (see `xenoscope scenes`) or a .gltf/.glb file")
      ->capture_default_str();
  cmd->add_option("--out", options->out,
                  "output folder, replaced whole (only if made by xenoscope compare, unless --force)")
      ->capture_default_str();
  cmd->add_option("--schemes", options->schemes,
                  "comma-separated schemes (default: all of " + AllSchemeNames() +
                      "; 'dual' = dual8+8); fp32, the reference, is always rendered");
  cmd->add_option("--width", options->width, "frame width in pixels")
      ->check(CLI::Range(1u, formats::kEdramMaxSurfaceWidthPx))
      ->capture_default_str();
  cmd->add_option("--height", options->height, "frame height in pixels")
      ->check(CLI::Range(1u, formats::kEdramMaxSurfaceHeightPx))
      ->capture_default_str();
  cmd->add_option("--msaa", options->msaa, "samples per pixel: 1, 2 or 4")->capture_default_str();
  cmd->add_option("--exposure", options->exposure,
                  "exposure in stops for every scheme, or auto (metered on the fp32 frame); default auto, "
                  "but 0 for the stops wedge (its white is 1 cd/m^2)");
  cmd->add_option("--threads", options->threads,
                  "worker threads (0 = synchronous; default: the hardware concurrency)")
      ->check(CLI::Range(0, 256));
  cmd->add_option("--float-blend", options->float_blend,
                  "blended draws into targets that cannot blend (16f): emulate (resolve + read back) or skip "
                  "(drop them)")
      ->check(CLI::IsMember({"emulate", "skip"}))
      ->capture_default_str();
  AddSceneLightingOptions(*cmd, options->lighting);
  AddSceneLightmapOptions(*cmd, options->lightmap);
  cmd->add_option("--prt-strata", options->prt_strata,
                  "PRT bake quality, strata x strata visibility rays per vertex (0 = no shadowing)")
      ->check(CLI::Range(0u, 64u))
      ->capture_default_str();
  cmd->add_flag("--json", options->json, "print summary.json instead of the table");
  cmd->add_flag("--force", options->force, "replace an output folder that was not made by xenoscope compare");
  cmd->callback([options, &exit_code] { exit_code = RunCompareCommand(*options); });
}

}  // namespace xs::cli
