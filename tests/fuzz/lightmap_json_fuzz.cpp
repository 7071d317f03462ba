// Fuzzes the light-map folder reader (frame/lightmap_frame.h LoadFrameLightmap), as `--lightmap DIR` reads
// a bake folder of `xenoscope bake lightmap`: part 0 of the input is DIR/lightmap.json; part 1 (if any) is
// written as page 0's float shipped page (lightmap_page0_shipped.exr) and as each of page 0's DXT5 DDS files
// (bake/lightmap/lightmap_compress.h), and the folder is read both ways (--lightmap-source float and dxt5).
// The scene is kRoomGltf below (a 2 m floor and back wall, one point light), the scene the seeds were baked
// from (`xenoscope bake lightmap room.gltf --quality draft`), so a seed passes the scene-hash check and
// reaches the options, the rebuilt layout and the page files. Any result is fine; a
// crash, a sanitizer report, a hang or an exception escaping is the finding.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "bake/lightmap/lightmap_compress.h"
#include "bake/lightmap/lightmap_files.h"
#include "frame/lightmap_frame.h"
#include "scenes/gltf_loader.h"
#include "tests/fuzz/fuzz_input.h"

namespace {

const std::string& Folder() {
  static const std::string folder = [] {
    char name[] = "/tmp/xs_fuzz_lightmap_XXXXXX";
    const char* made = mkdtemp(name);
    if (made == nullptr) std::abort();
    return std::string(made);
  }();
  return folder;
}

// One 2 m floor quad and a 2 m back wall (one mesh, grey, rough) and a point light (KHR_lights_punctual, so
// that `xenoscope bake lightmap` keeps the loader's sky, as LoadGltf here does).
// (Adjacent raw literals, one string: the glTF text as written to room.gltf.)
constexpr const char* kRoomGltf =
    R"({"asset":{"version":"2.0"},"extensionsUsed":["KHR_lights_punctual"],"extensions":{"KHR_lig)"
    R"(hts_punctual":{"lights":[{"type":"point","color":[1,1,1],"intensity":10}]}},"scene":0,"sce)"
    R"(nes":[{"nodes":[0,1]}],"nodes":[{"mesh":0},{"translation":[0,1.5,0],"extensions":{"KHR_lig)"
    R"(hts_punctual":{"light":0}}}],"materials":[{"pbrMetallicRoughness":{"baseColorFactor":[0.5,)"
    R"(0.5,0.5,1],"metallicFactor":0,"roughnessFactor":1}}],"meshes":[{"primitives":[{"attributes)"
    R"(":{"POSITION":0,"NORMAL":1},"indices":2,"material":0}]}],"buffers":[{"byteLength":216,"uri)"
    R"(":"data:application/octet-stream;base64,AACAvwAAAAAAAIC/AACAPwAAAAAAAIC/AACAPwAAAAAAAIA/AA)"
    R"(CAvwAAAAAAAIA/AACAvwAAAAAAAIC/AACAPwAAAAAAAIC/AACAPwAAAEAAAIC/AACAvwAAAEAAAIC/AAAAAAAAgD8A)"
    R"(AAAAAAAAAAAAgD8AAAAAAAAAAAAAgD8AAAAAAAAAAAAAgD8AAAAAAAAAAAAAAAAAAIA/AAAAAAAAAAAAAIA/AAAAAA)"
    R"(AAAAAAAIA/AAAAAAAAAAAAAIA/AAACAAEAAAADAAIABAAFAAYABAAGAAcA"}],"bufferViews":[{"buffer":0,")"
    R"(byteOffset":0,"byteLength":96},{"buffer":0,"byteOffset":96,"byteLength":96},{"buffer":0,"b)"
    R"(yteOffset":192,"byteLength":24}],"accessors":[{"bufferView":0,"componentType":5126,"count")"
    R"(:8,"type":"VEC3","min":[-1,0,-1],"max":[1,2,1]},{"bufferView":1,"componentType":5126,"coun)"
    R"(t":8,"type":"VEC3"},{"bufferView":2,"componentType":5123,"count":12,"type":"SCALAR"}]})";

const xs::scenes::Scene& BakedScene() {
  static const xs::scenes::Scene scene = [] {
    const std::string path = Folder() + "/room.gltf";
    {
      std::ofstream out(path, std::ios::binary | std::ios::trunc);
      out << kRoomGltf;
    }
    xs::core::Expected<xs::scenes::Scene> made = xs::scenes::LoadGltf(path);
    if (!made) std::abort();
    return std::move(*made);
  }();
  return scene;
}

void WriteFile(const std::string& path, std::span<const uint8_t> bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto parts = xs::fuzz::SplitParts(data, size);
  WriteFile(Folder() + "/lightmap.json", parts[0]);
  std::vector<std::string> pages = {Folder() + "/" + xs::bake::LightmapShippedFileName(0)};
  for (int k = 0; k < xs::bake::kLightmapCompressedVectors; ++k) {
    for (const bool b : {false, true})
      pages.push_back(Folder() + "/" + xs::bake::LightmapDdsFileName(0, k, b));
  }
  std::error_code ec;
  for (const std::string& page : pages) {
    if (parts.size() > 1) {
      WriteFile(page, parts[1]);
    } else {
      std::filesystem::remove(page, ec);
    }
  }
  for (const auto source : {xs::frame::LightmapSource::kFloat, xs::frame::LightmapSource::kDxt5}) {
    xs::frame::FrameLightmapOptions options;
    options.source = source;
    const auto result = xs::frame::LoadFrameLightmap(BakedScene(), Folder(), options);
    // XS_FUZZ_VERBOSE=1: say how far each input got (a seed must reach its page files, not stop at the hash).
    static const bool verbose = std::getenv("XS_FUZZ_VERBOSE") != nullptr;
    if (verbose)
      std::fprintf(stderr, "%s: %s\n", xs::frame::LightmapSourceName(source),
                   result ? "read" : result.error().message.c_str());
  }
  return 0;
}
