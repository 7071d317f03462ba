// Fuzzes the golden manifest reader (golden/manifest.h LoadManifest) through a file on disk, as `xenoscope
// golden update|verify` reads one: any result is fine; a crash, a sanitizer report, a hang or an exception
// escaping is the finding. Nothing is rendered (the manifest is only parsed and checked).
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "golden/manifest.h"
#include "tests/fuzz/fuzz_input.h"

namespace {

const std::string& ManifestPath() {
  static const std::string path = [] {
    char name[] = "/tmp/xs_fuzz_manifest_XXXXXX";
    const char* made = mkdtemp(name);
    if (made == nullptr) std::abort();
    return std::string(made) + "/manifest.json";
  }();
  return path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  {
    std::ofstream out(ManifestPath(), std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  (void)xs::golden::LoadManifest(ManifestPath());
  return 0;
}
