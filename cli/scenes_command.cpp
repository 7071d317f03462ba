// `xenoscope scenes [--json]`: the built-in scenes (scenes/builtin_scenes.h) with their size: triangles,
// vertices, meshes, punctual lights, materials and images. Text: one table row per scene, its description
// below it (indented, wrapped at 100 columns); --json: an array of objects with the same fields. The first
// scene is the default of `compare`.
#include <cstdint>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "cli/cli_common.h"
#include "cli/commands.h"
#include "scenes/builtin_scenes.h"

namespace xs::cli {
namespace {

struct ScenesOptions {
  bool json = false;
};

struct SceneCounts {
  uint64_t triangles = 0, vertices = 0;
  size_t meshes = 0, lights = 0, materials = 0, images = 0;
};

SceneCounts Count(const scenes::Scene& scene) {
  SceneCounts counts;
  for (const scenes::MeshInstance& mesh : scene.meshes) {
    counts.triangles += mesh.indices.size() / 3;
    counts.vertices += mesh.positions.size();
  }
  counts.meshes = scene.meshes.size();
  counts.lights = scene.lights.size();
  counts.materials = scene.materials.size();
  counts.images = scene.images.size();
  return counts;
}

// `text` broken at spaces into lines of at most `width` characters (longer words stay whole).
std::vector<std::string> WrapWords(const std::string& text, size_t width) {
  std::vector<std::string> lines;
  std::string line;
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find(' ', start);
    if (end == std::string::npos) end = text.size();
    const std::string word = text.substr(start, end - start);
    if (!line.empty() && line.size() + 1 + word.size() > width) {
      lines.push_back(line);
      line.clear();
    }
    if (!word.empty()) line += (line.empty() ? "" : " ") + word;
    start = end + 1;
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

int RunScenes(const ScenesOptions& options) {
  nlohmann::json json = nlohmann::json::array();
  if (!options.json) {
    std::printf("%-10s %9s %9s %6s %6s %9s %6s\n", "scene", "triangles", "vertices", "meshes", "lights",
                "materials", "images");
  }
  for (const scenes::BuiltinSceneInfo& info : scenes::BuiltinScenes()) {
    const std::optional<scenes::Scene> scene = scenes::MakeBuiltinScene(info.name);
    if (!scene) {  // the list and the factory disagree: a programmer error, reported rather than hidden
      PrintError("scenes", "built-in scene '" + info.name + "' cannot be made");
      return kExitRuntimeFailure;
    }
    const SceneCounts c = Count(*scene);
    if (options.json) {
      json.push_back({{"name", info.name},
                      {"description", info.description},
                      {"triangles", c.triangles},
                      {"vertices", c.vertices},
                      {"meshes", c.meshes},
                      {"lights", c.lights},
                      {"materials", c.materials},
                      {"images", c.images}});
    } else {
      std::printf("%-10s %9llu %9llu %6zu %6zu %9zu %6zu\n", info.name.c_str(),
                  static_cast<unsigned long long>(c.triangles), static_cast<unsigned long long>(c.vertices),
                  c.meshes, c.lights, c.materials, c.images);
      for (const std::string& line : WrapWords(info.description, 96)) std::printf("    %s\n", line.c_str());
    }
  }
  if (options.json) std::printf("%s\n", json.dump(2).c_str());
  return 0;
}

}  // namespace

void AddScenesCommand(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<ScenesOptions>();
  CLI::App* cmd = app.add_subcommand("scenes", "List the built-in scenes and their size");
  cmd->add_flag("--json", options->json, "Print a JSON array instead of a table");
  cmd->callback([options, &exit_code] { exit_code = RunScenes(*options); });
}

}  // namespace xs::cli
