// Fuzzes the glTF loader (scenes/gltf_loader.h) through files on disk, as a user's scene arrives: part 0 of
// the input is the scene (.glb when it starts with the GLB magic, .gltf otherwise), parts 1 and 2 the
// external files it may name, "buffer.bin" and "image.png". Any result is fine; a crash, a sanitizer report
// or a hang is the finding.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "scenes/gltf_loader.h"
#include "tests/fuzz/fuzz_input.h"

namespace {

const std::string& Folder() {
  static const std::string folder = [] {
    char name[] = "/tmp/xs_fuzz_gltf_XXXXXX";
    const char* made = mkdtemp(name);
    if (made == nullptr) std::abort();
    return std::string(made);
  }();
  return folder;
}

void WriteFile(const std::string& path, std::span<const uint8_t> bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto parts = xs::fuzz::SplitParts(data, size);
  const bool glb = parts[0].size() >= 4 && parts[0][0] == 'g' && parts[0][1] == 'l' && parts[0][2] == 'T' &&
                   parts[0][3] == 'F';
  const std::string scene = Folder() + (glb ? "/scene.glb" : "/scene.gltf");
  std::error_code ec;
  std::filesystem::remove(Folder() + "/scene.glb", ec);
  std::filesystem::remove(Folder() + "/scene.gltf", ec);
  WriteFile(scene, parts[0]);
  const char* externals[] = {"/buffer.bin", "/image.png"};
  for (size_t i = 0; i < 2; ++i) {
    if (parts.size() > i + 1) {
      WriteFile(Folder() + externals[i], parts[i + 1]);
    } else {
      std::filesystem::remove(Folder() + externals[i], ec);
    }
  }
  (void)xs::scenes::LoadGltf(scene);
  return 0;
}
