// Finding and loading the image codec module (core/image_codec_module.h).
#include "core/image_codec_module.h"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>

namespace xs::core {

std::string ImageCodecModulePath() {
  if (const char* path = std::getenv("XENOSCOPE_IMAGE_MODULE"); path != nullptr && *path != '\0') return path;
  std::error_code error;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) return kImageCodecModuleFile;  // the dynamic linker's search path
  return (exe.parent_path() / kImageCodecModuleFile).string();
}

Expected<const ImageCodecModule*> LoadImageCodecModule(const std::string& path) {
  const std::string prefix = "image support is unavailable: cannot load '" + path + "'";
  // Never closed: the module lives as long as the process.
  void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* why = ::dlerror();
    std::string reason = why != nullptr ? why : "unknown error";
    for (char& c : reason)
      if (c == '\n' || c == '\r') c = ' ';
    return MakeError(prefix + ": " + reason);
  }
  void* entry = ::dlsym(handle, kImageCodecModuleEntry);
  if (entry == nullptr) return MakeError(prefix + ": no symbol " + kImageCodecModuleEntry);
  const ImageCodecModule* module = reinterpret_cast<ImageCodecModuleEntry>(entry)();
  if (module == nullptr || module->abi != kImageCodecModuleAbi)
    return MakeError(prefix + ": module version " + std::to_string(module ? module->abi : 0) + ", expected " +
                     std::to_string(kImageCodecModuleAbi));
  return module;
}

Expected<const ImageCodecModule*> ImageCodec() {
  static const Expected<const ImageCodecModule*> loaded = LoadImageCodecModule(ImageCodecModulePath());
  return loaded;
}

}  // namespace xs::core
