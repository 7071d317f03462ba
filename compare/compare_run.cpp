#include "compare/compare_run.h"

#include "frame/lightmap_frame.h"

#include <chrono>
#include <filesystem>
#include <utility>

#include "compare/compare_output.h"
#include "compare/raw_dump.h"
#include "core/atomic_folder.h"
#include "core/image_io.h"
#include "core/lock_file.h"
#include "core/stopwatch.h"
#include "core/terminal_progress.h"
#include "shaders_cpp/post/exposure.h"

namespace xs::compare {
namespace {

namespace fs = std::filesystem;

std::string FileStem(const std::string& name) {
  std::string stem = name;
  for (char& c : stem) {
    if (c == '/') c = '_';
  }
  return stem;
}

core::AtomicFolderOptions FolderOptions(const CompareOptions& options) {
  core::AtomicFolderOptions folder_options;
  folder_options.marker_file_name = kMarkerFileName;
  folder_options.owner = "xenoscope compare";
  folder_options.writer = "compare";
  folder_options.force = options.force;
  return folder_options;
}

}  // namespace

core::Status CheckCompareOutputFolder(const CompareOptions& options) {
  core::Expected<core::FolderDestination> destination = core::CheckFolderDestination(
      core::FolderDestinationPath(options.output_folder), FolderOptions(options));
  if (!destination) return destination.error();
  return core::OkStatus();
}

core::Expected<CompareReport> RunCompare(const scenes::Scene& scene, const CompareOptions& options,
                                         CompareFailure* failure) {
  const auto start = std::chrono::steady_clock::now();
  const auto fail = [&](CompareFailure kind, std::string message) -> core::Expected<CompareReport> {
    if (failure) *failure = kind;
    return core::MakeError(std::move(message));
  };

  // The scheme list: fp32 first, then the request in order, no duplicates.
  std::vector<formats::HdrScheme> requested(options.schemes.begin(), options.schemes.end());
  if (requested.empty()) {
    const auto all = formats::AllHdrSchemes();
    requested.assign(all.begin(), all.end());
  }
  std::vector<formats::HdrScheme> schemes = {formats::HdrScheme{formats::HdrSchemeKind::kFp32, {}}};
  for (const formats::HdrScheme& scheme : requested) {
    for (const formats::HdrScheme& seen : schemes) {
      if (seen.Name() == scheme.Name() && scheme.kind != formats::HdrSchemeKind::kFp32)
        return fail(CompareFailure::kInput, "scheme '" + scheme.Name() + "' is listed twice");
    }
    if (scheme.kind != formats::HdrSchemeKind::kFp32) schemes.push_back(scheme);
  }

  const fs::path folder = core::FolderDestinationPath(options.output_folder);
  const core::AtomicFolderOptions folder_options = FolderOptions(options);
  core::Expected<core::FolderDestination> destination = core::CheckFolderDestination(folder, folder_options);
  if (!destination) return fail(CompareFailure::kInput, destination.error().message);
  // One compare per output folder at a time: the lock ".<name>.lock" beside it (core/lock_file.h).
  fs::path lock_parent = folder.parent_path();
  if (lock_parent.empty()) lock_parent = ".";
  bool held_elsewhere = false;
  core::Expected<core::LockFile> lock = core::LockFile::Acquire(
      (lock_parent / (std::string(".").append(folder.filename().string()).append(".lock"))).string(),
      &held_elsewhere);
  if (!lock) {
    return fail(CompareFailure::kOutput,
                held_elsewhere ? "output folder '" + folder.string() + "' is in use: " + lock.error().message
                               : "cannot write '" + folder.string() + "': " + lock.error().message);
  }

  core::TerminalProgress progress("xenoscope compare");
  const auto stage = [&](const std::string& text) {
    if (options.progress) progress.Stage(text);
  };

  // The temporary folder first: a destination we cannot write fails before the expensive work.
  core::Expected<core::AtomicFolder> created = core::AtomicFolder::Create(folder, folder_options);
  if (!created) {
    progress.Done();
    return fail(CompareFailure::kOutput, created.error().message);
  }
  core::AtomicFolder output = std::move(created).value();
  const fs::path& temp = output.temporary();
  const auto fail_and_clean = [&](CompareFailure kind, std::string message) {
    progress.Done();
    return fail(kind, std::move(message));  // `output` removes the temporary folder
  };
  std::shared_ptr<const frame::PreparedScene> prepared = options.prepared;
  if (!prepared) {
    stage("preparing " + scene.source);
    frame::PrepareOptions prepare_options = options.prepare;
    prepare_options.threads = options.threads;
    prepare_options.progress = false;
    core::Expected<std::shared_ptr<const frame::PreparedScene>> made =
        frame::PrepareScene(scene, prepare_options);
    if (!made) return fail_and_clean(CompareFailure::kInput, scene.source + ": " + made.error().message);
    prepared = *made;
  }

  if (const core::Status written = WriteMarkerFile(temp); !written)
    return fail_and_clean(CompareFailure::kOutput, written.error().message);

  CompareReport report;
  report.scene = scene.source;
  report.width_px = options.width_px;
  report.height_px = options.height_px;
  report.msaa = options.msaa;
  report.exposure_automatic = !options.exposure_stops.has_value();
  report.float_blend = options.float_blend;
  report.prepare_seconds = frame::PrepareSeconds(*prepared);
  if (const frame::FrameLightmap* lm = frame::PreparedLightmap(*prepared))
    report.lightmap =
        std::string(frame::LightmapSourceName(lm->frame_options.source)) + " pages, " + lm->origin;
  report.warnings = scene.warnings;  // the loader's, then the material mapping's
  for (const std::string& w : frame::PrepareWarnings(*prepared)) report.warnings.push_back(w);
  report.output_folder = options.output_folder;

  core::ImageRgba32f reference;
  std::optional<float> exposure = options.exposure_stops;
  RawDump raw{options.width_px, options.height_px, 0.0f, 1.0f, {}};
  for (std::size_t index = 0; index < schemes.size(); ++index) {
    const formats::HdrScheme& scheme = schemes[index];
    const std::string name = scheme.Name();
    stage(name + " (" + std::to_string(index + 1) + "/" + std::to_string(schemes.size()) + ")");
    frame::FrameOptions frame_options;
    frame_options.scheme = scheme;
    frame_options.width_px = options.width_px;
    frame_options.height_px = options.height_px;
    frame_options.msaa = options.msaa;
    frame_options.threads = options.threads;
    frame_options.exposure_stops = exposure;
    frame_options.float_blend = options.float_blend;
    frame_options.progress = false;
    core::Expected<frame::FrameResult> result = frame::RenderFrame(*prepared, frame_options);
    if (!result)
      return fail_and_clean(CompareFailure::kInput,
                            scene.source + ": " + name + ": " + result.error().message);
    if (index == 0) {
      exposure = result->stats.exposure_stops;  // every later scheme renders at fp32's exposure
      report.exposure_stops = result->stats.exposure_stops;
      report.meter_stops = result->stats.meter_stops;
      reference = result->radiance;
      raw.exposure_stops = report.exposure_stops;
      raw.inverse_exposure = 1.0f / shaders::ExposureScale(report.exposure_stops);  // as RenderFrame's
    }

    SchemeReport entry;
    entry.name = name;
    entry.file_stem = FileStem(name);
    const formats::Float3 max =
        formats::RoundTripRadiance(scheme, {1.0e30f, 1.0e30f, 1.0e30f}, frame_options.unknowns);
    entry.max_exposed = {max[0], max[1], max[2]};
    MetricParams params;
    params.exposure_stops = report.exposure_stops;
    params.scheme_max_exposed = entry.max_exposed;
    entry.metrics = ComputeMetrics(reference, result->radiance, params);
    if (scene.source == "stops") {
      core::Expected<WedgeRange> wedge = MeasureStopsWedge(result->radiance, report.exposure_stops, scheme);
      if (!wedge) return fail_and_clean(CompareFailure::kInput, scene.source + ": " + wedge.error().message);
      entry.wedge = *wedge;
    }
    entry.stats = result->stats;
    entry.target_names = result->target_names;

    const core::Status written = WriteSchemeImages(temp, entry.file_stem, result->display, result->radiance,
                                                   ErrorHeatMap(reference, result->radiance, params));
    if (!written) return fail_and_clean(CompareFailure::kOutput, written.error().message);
    core::Expected<std::vector<RawTarget>> dumped = WriteRawTargets(temp, entry.file_stem, result->targets);
    if (!dumped) return fail_and_clean(CompareFailure::kOutput, dumped.error().message);
    raw.schemes.push_back({name, scheme, std::move(*dumped)});
    report.schemes.push_back(std::move(entry));
  }

  stage("writing " + options.output_folder);
  report.total_seconds = core::SecondsSince(start);
  core::Status written = WriteSummaries(temp, report);
  if (written) written = WriteRawIndex(temp, raw);
  if (written && options.finish_folder) written = options.finish_folder(temp);
  if (!written) return fail_and_clean(CompareFailure::kOutput, written.error().message);

  // The destination may have changed while we rendered: check it again before swapping.
  core::Expected<core::FolderDestination> now = core::CheckFolderDestination(folder, folder_options);
  if (!now) return fail_and_clean(CompareFailure::kInput, now.error().message);
  report.replaced_previous = *now != core::FolderDestination::kAbsent;
  report.replaced_foreign = *now == core::FolderDestination::kForeign;
  const core::Status swapped = output.Commit(report.replaced_previous);
  if (!swapped) return fail_and_clean(CompareFailure::kOutput, swapped.error().message);
  progress.Done();
  return report;
}

}  // namespace xs::compare
