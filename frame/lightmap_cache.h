// Light maps baked on first use: the built-in scenes' bakes kept in a cache folder keyed by the scene's
// content hash and the bake options, so that later runs reuse them (issue 10 item 8). Owns: the cache
// location, the key, the concurrency rule and the provenance text. Does not own: the bake (bake/lightmap/),
// loading and checking a bake folder (lightmap_frame.h), which scenes bake on first use (the CLI: built-in
// scenes do; a glTF file uses a light map only with --lightmap DIR).
//
// Location: LightmapCacheDir(): $XENOSCOPE_LIGHTMAP_CACHE if set and nonempty, else
// $XDG_CACHE_HOME/xenoscope/lightmaps, else $HOME/.cache/xenoscope/lightmaps (CLI --lightmap-cache DIR
// overrides all three). Entry: <cache>/<key>/, key = the 16 hex digits of SceneContentHash, '-', the 16 hex
// digits of FNV-1a 64 of "v<format version> c2 " + LightmapOptionsJson(options) (c2: the entry layout, with
// DXT5 pages): equal keys, the same bake.
// Concurrency: <cache>/<key>.lock (core/lock_file.h) is held while an entry is checked and made; a second run
// waits for it (polling every 100 ms) and then finds the entry made. The entry is written into a temporary
// sibling and swapped in whole (core/atomic_folder.h, marker file .xenoscope-lightmap), so an interrupted
// bake leaves no entry behind. An entry that fails to load (damaged by hand) is an error naming it.
#pragma once

#include <memory>
#include <string>

#include "bake/lightmap/lightmap_options.h"
#include "core/expected.h"
#include "frame/lightmap_frame.h"
#include "scenes/scene.h"

namespace xs::frame {

inline constexpr const char* kLightmapCacheMarker = ".xenoscope-lightmap";
inline constexpr const char* kLightmapCacheEnv = "XENOSCOPE_LIGHTMAP_CACHE";

// The cache folder from the environment (header comment); empty when neither variable nor HOME is set.
std::string LightmapCacheDir();

// The entry name of a bake of `scene` with `options`.
std::string LightmapCacheKey(const scenes::Scene& scene, const bake::LightmapOptions& options);

struct LightmapCacheRequest {
  std::string cache_dir;  // empty: LightmapCacheDir()
  bake::LightmapOptions options;
  bool progress = false;  // a progress line on stderr while baking (the caller checks for a terminal)
};

// The light map of `scene` from the cache, baked into it first when missing. origin: "baked now in S s
// (cache ENTRY)" or "from cache ENTRY".
core::Expected<std::shared_ptr<FrameLightmap>> CachedFrameLightmap(
    const scenes::Scene& scene, const LightmapCacheRequest& request,
    const FrameLightmapOptions& frame_options = {});

}  // namespace xs::frame
