// Where a command's SCENE argument comes from: a built-in scene name (scenes/builtin_scenes.h) or a glTF
// file (scenes/gltf_loader.h). Owns: that choice and its error message. Built-in names win over files of the
// same name in the current folder; a path with a '/' or a .gltf/.glb extension is always a file. A
// glTF file without KHR_lights_punctual lights gets StudioEnvironment() (scenes/studio_environment.h) instead
// of the loader's default sky.
#pragma once

#include <string>

#include "core/expected.h"
#include "scenes/scene.h"

namespace xs::cli {

core::Expected<scenes::Scene> LoadSceneArgument(const std::string& scene);

}  // namespace xs::cli
