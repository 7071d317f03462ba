#include "cli/scene_source.h"

#include <filesystem>
#include <optional>

#include "scenes/builtin_scenes.h"
#include "scenes/gltf_loader.h"

namespace xs::cli {

Expected<Scene> LoadSceneArgument(const std::string& scene) {
  const bool looks_like_file = scene.find('/') != std::string::npos ||
                               (scene.size() > 5 && (scene.ends_with(".gltf") || scene.ends_with(".glb")));
  if (!looks_like_file) {
    if (std::optional<Scene> builtin = MakeBuiltinScene(scene)) return std::move(*builtin);
    std::error_code ec;
    if (!std::filesystem::exists(scene, ec)) {
      std::string names;
      for (const BuiltinSceneInfo& info : BuiltinScenes()) names += (names.empty() ? "" : ", ") + info.name;
      return MakeError("unknown scene '" + scene + "' (built-in: " + names + "; or a .gltf/.glb file)");
    }
  }
  return LoadGltf(scene);
}

}  // namespace xs::cli
