#include "cli/scene_lightmap.h"

#include <cstdlib>

#include "frame/lightmap_cache.h"
#include "scenes/builtin_scenes.h"

namespace xs::cli {

void AddSceneLightmapOptions(CLI::App& command, SceneLightmapOptions& options) {
  command.add_option("--lightmap", options.dir, "light map: a bake folder of `xenoscope bake lightmap`")
      ->type_name("DIR");
  command.add_option("--lightmap-source", options.source, "light map: float (default) or dxt5 pages")
      ->type_name("float|dxt5");
  command.add_flag("--no-lightmap", options.none, "light map: none, every mesh lit by the sky probe x PRT");
  command
      .add_option("--lightmap-quality", options.quality,
                  "light map: quality of a first-use bake of a built-in scene (default low)")
      ->type_name("draft|low|medium|high");
  command.add_option("--lightmap-cache", options.cache, "light map: the first-use bake cache folder")
      ->type_name("DIR");
}

core::Expected<std::shared_ptr<const frame::FrameLightmap>> ResolveSceneLightmap(
    const SceneLightmapOptions& options, const std::string& scene_argument, const scenes::Scene& scene,
    bool progress) {
  frame::FrameLightmapOptions frame_options;
  if (options.source == "dxt5") {
    frame_options.source = frame::LightmapSource::kDxt5;
  } else if (options.source != "float") {
    return core::MakeError("--lightmap-source '" + options.source + "' is not float or dxt5");
  }
  bake::LightmapOptions bake_options;
  std::string quality = options.quality, quality_from = "--lightmap-quality";
  if (const char* env = std::getenv(kLightmapQualityEnv); quality.empty() && env != nullptr && *env != '\0') {
    quality = env;
    quality_from = kLightmapQualityEnv;
  }
  if (!quality.empty()) {
    const std::optional<uint32_t> samples = bake::LightmapQualitySamples(quality);
    if (!samples)
      return core::MakeError(quality_from + " '" + quality + "' is not draft, low, medium or high");
    bake_options.samples = *samples;
    bake_options.quality = quality;
  }
  if (options.none) {
    if (!options.dir.empty())
      return core::MakeError("--no-lightmap and --lightmap DIR contradict each other");
    return std::shared_ptr<const frame::FrameLightmap>();
  }
  if (!options.dir.empty()) {
    core::Expected<std::shared_ptr<frame::FrameLightmap>> lm =
        frame::LoadFrameLightmap(scene, options.dir, frame_options);
    if (!lm) return core::MakeError(lm.error().message);
    return std::shared_ptr<const frame::FrameLightmap>(std::move(*lm));
  }
  if (!scenes::IsBuiltinScene(scene_argument) || scene_argument == "stops" ||
      scene_argument.find('/') != std::string::npos)
    return std::shared_ptr<const frame::FrameLightmap>();
  frame::LightmapCacheRequest request;
  request.cache_dir = options.cache;
  request.options = bake_options;
  request.progress = progress;
  core::Expected<std::shared_ptr<frame::FrameLightmap>> lm =
      frame::CachedFrameLightmap(scene, request, frame_options);
  if (!lm) return core::MakeError(lm.error().message);
  return std::shared_ptr<const frame::FrameLightmap>(std::move(*lm));
}

}  // namespace xs::cli
