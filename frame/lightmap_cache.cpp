#include "frame/lightmap_cache.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>

#include "bake/lightmap/lightmap_bake.h"
#include "bake/lightmap/lightmap_files.h"
#include "core/atomic_folder.h"
#include "core/lock_file.h"
#include "core/terminal_progress.h"

namespace xs::frame {
namespace {

std::string Hex64(uint64_t v) {
  char text[17];
  std::snprintf(text, sizeof(text), "%016llx", static_cast<unsigned long long>(v));
  return text;
}

uint64_t Fnv1a64(const std::string& text) {
  uint64_t h = 0xcbf29ce484222325ull;
  for (const char c : text) {
    h ^= static_cast<uint8_t>(c);
    h *= 0x100000001b3ull;
  }
  return h;
}

const char* Env(const char* name) {
  const char* v = std::getenv(name);
  return v != nullptr && *v != '\0' ? v : nullptr;
}

// Bakes `scene` into the entry `entry` (absent), atomically.
core::Status BakeEntry(const scenes::Scene& scene, const bake::LightmapOptions& options,
                       const std::filesystem::path& entry, bool show_progress, double& seconds) {
  core::AtomicFolderOptions folder_options;
  folder_options.marker_file_name = kLightmapCacheMarker;
  folder_options.writer = "the light-map cache";
  core::Expected<core::AtomicFolder> folder = core::AtomicFolder::Create(entry, folder_options);
  if (!folder) return core::MakeError(folder.error().message);
  core::TerminalProgress progress("xenoscope light map");
  if (!show_progress) progress.Done();
  const auto stage = [&](const std::string& text) {
    if (show_progress) progress.Stage(text);
  };
  stage("charts, texels and rays for " + scene.source);
  const auto start = std::chrono::steady_clock::now();
  core::Expected<std::unique_ptr<bake::LightmapSession>> session =
      bake::LightmapSession::Prepare(scene, options);
  if (!session) return core::MakeError("light map of '" + scene.source + "': " + session.error().message);
  const bake::LightmapSession& s = *session.value();
  const std::vector<bake::LightmapTexelSum> sums = s.BakeShard(0, 1, [&](double f) {
    stage("baking the light map of " + scene.source + ": " + std::to_string(static_cast<int>(f * 100.0)) +
          " % of " + std::to_string(s.Plan().texels.size()) + " texels");
  });
  stage("dilating and writing");
  const bake::LightmapResult result = bake::FinishLightmap(s.Plan(), sums);
  seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const uint32_t threads =
      options.threads > 0 ? options.threads : std::max(1u, std::thread::hardware_concurrency());
  if (core::Status st =
          bake::WriteLightmapFolder(folder->temporary().string(), s.Plan(), result, seconds, threads);
      !st)
    return st;
  {
    std::ofstream marker(folder->temporary() / kLightmapCacheMarker);
    marker << "a light-map cache entry of xenoscope\n";
    if (!marker) return core::MakeError("cannot write '" + entry.string() + "': marker file");
  }
  progress.Done();
  return folder.value().Commit(false);
}

}  // namespace

std::string LightmapCacheDir() {
  if (const char* v = Env(kLightmapCacheEnv)) return v;
  if (const char* v = Env("XDG_CACHE_HOME"))
    return (std::filesystem::path(v) / "xenoscope" / "lightmaps").string();
  if (const char* v = Env("HOME"))
    return (std::filesystem::path(v) / ".cache" / "xenoscope" / "lightmaps").string();
  return "";
}

std::string LightmapCacheKey(const scenes::Scene& scene, const bake::LightmapOptions& options) {
  // "c2": the cache entry's own layout (2 = with the DXT5 pages), so entries of an older layout are not
  // reused; "b<N>": the bake's revision (kLightmapBakeRevision), so bakes of an older program are not either.
  std::string identity = "v";
  identity += std::to_string(bake::kLightmapFormatVersion);
  identity += " c2 b";
  identity += std::to_string(bake::kLightmapBakeRevision);
  identity += ' ';
  identity += bake::LightmapOptionsJson(options);
  std::string key = Hex64(bake::SceneContentHash(scene));
  key += '-';
  key += Hex64(Fnv1a64(identity));
  return key;
}

core::Expected<std::shared_ptr<FrameLightmap>> CachedFrameLightmap(
    const scenes::Scene& scene, const LightmapCacheRequest& request,
    const FrameLightmapOptions& frame_options) {
  const std::string dir = request.cache_dir.empty() ? LightmapCacheDir() : request.cache_dir;
  if (dir.empty())
    return core::MakeError(std::string("no light-map cache folder: set ") + kLightmapCacheEnv +
                           ", XDG_CACHE_HOME or HOME, or give --lightmap-cache DIR");
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) return core::MakeError("cannot make the light-map cache '" + dir + "': " + error.message());
  const std::filesystem::path entry = std::filesystem::path(dir) / LightmapCacheKey(scene, request.options);
  const std::string lock_path = entry.string() + ".lock";
  std::optional<core::LockFile> lock;
  for (;;) {
    bool held = false;
    core::Expected<core::LockFile> acquired = core::LockFile::Acquire(lock_path, &held);
    if (acquired) {
      lock.emplace(std::move(acquired.value()));
      break;
    }
    if (!held)
      return core::MakeError("light-map cache lock '" + lock_path + "': " + acquired.error().message);
    std::this_thread::sleep_for(std::chrono::milliseconds(100));  // another run is baking this entry
  }
  double seconds = 0.0;
  bool baked = false;
  if (!std::filesystem::exists(entry / "lightmap.json", error)) {
    if (core::Status st = BakeEntry(scene, request.options, entry, request.progress, seconds); !st)
      return core::MakeError(st.error().message);
    baked = true;
  }
  core::Expected<std::shared_ptr<FrameLightmap>> lm = LoadFrameLightmap(scene, entry.string(), frame_options);
  if (!lm) return lm;
  char text[64];
  std::snprintf(text, sizeof(text), "%.1f", seconds);
  (*lm)->origin = baked ? "baked now in " + std::string(text) + " s (cache " + entry.string() + ")"
                        : "from cache " + entry.string();
  return lm;
}

}  // namespace xs::frame
