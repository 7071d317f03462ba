#include "cli/scene_source.h"

#include <filesystem>
#include <optional>

#include "scenes/builtin_scenes.h"
#include "scenes/gltf_loader.h"
#include "scenes/studio_environment.h"

namespace xs::cli {

core::Expected<scenes::Scene> LoadSceneArgument(const std::string& scene) {
  const bool looks_like_file = scene.find('/') != std::string::npos ||
                               (scene.size() > 5 && (scene.ends_with(".gltf") || scene.ends_with(".glb")));
  if (!looks_like_file) {
    if (std::optional<scenes::Scene> builtin = scenes::MakeBuiltinScene(scene)) return std::move(*builtin);
    std::error_code ec;
    if (!std::filesystem::exists(scene, ec)) {
      std::string names;
      for (const scenes::BuiltinSceneInfo& info : scenes::BuiltinScenes())
        names += (names.empty() ? "" : ", ") + info.name;
      return core::MakeError("unknown scene '" + scene + "' (built-in: " + names + "; or a .gltf/.glb file)");
    }
  }
  core::Expected<scenes::Scene> loaded = scenes::LoadGltf(scene);
  // A file with no lights of its own gets the neutral studio (scenes/studio_environment.h); the lighting
  // options (cli/scene_options.h) may replace it.
  if (loaded && loaded->lights.empty()) loaded.value().environment = scenes::StudioEnvironment();
  return loaded;
}

}  // namespace xs::cli
