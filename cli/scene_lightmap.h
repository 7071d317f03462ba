// The light-map options of `render` and `compare` (issue 10 item 8), and which light map a scene gets.
// Owns: the option names, their parsing and the rule below. Does not own: loading a bake (frame/
// lightmap_frame.h), the cache (frame/lightmap_cache.h), the bake (bake/lightmap/).
//   --lightmap DIR                  a bake folder of `xenoscope bake lightmap` for this scene (refused, one
//                                   line, if it was baked from another scene or its layout differs)
//   --lightmap-source float|dxt5    which stored form the frame samples (default float)
//   --no-lightmap                   every mesh lit by the sky probe x PRT, as before light maps
//   --lightmap-quality Q            draft|low|medium|high for a first-use bake (default: the environment
//                                   variable XENOSCOPE_LIGHTMAP_QUALITY if set, else low, the bake's)
//   --lightmap-cache DIR            where first-use bakes are kept (default frame/lightmap_cache.h)
// Rule: --no-lightmap wins; else --lightmap DIR; else a built-in scene bakes on first use into the cache
// (`stops`, pure emission, has nothing to light and is not baked); a glTF file without --lightmap is lit
// by the probe (a first-use bake of an arbitrary model may take minutes: bake it with `xenoscope bake
// lightmap FILE --out DIR` and pass --lightmap DIR).
#pragma once

#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "core/expected.h"
#include "frame/lightmap_frame.h"
#include "scenes/scene.h"

namespace xs::cli {

inline constexpr const char* kLightmapQualityEnv = "XENOSCOPE_LIGHTMAP_QUALITY";

struct SceneLightmapOptions {
  std::string dir;
  std::string source = "float";
  bool none = false;
  std::string quality;
  std::string cache;
};

void AddSceneLightmapOptions(CLI::App& command, SceneLightmapOptions& options);

// The scene's light map under the rule above; null for none. `scene_argument` is the SCENE the user gave
// (built-in name or file). Errors are one line naming the option or folder.
core::Expected<std::shared_ptr<const frame::FrameLightmap>> ResolveSceneLightmap(
    const SceneLightmapOptions& options, const std::string& scene_argument, const scenes::Scene& scene,
    bool progress);

}  // namespace xs::cli
