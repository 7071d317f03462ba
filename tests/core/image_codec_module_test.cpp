// The image codec module loader (core/image_codec_module.h): the module built beside this test loads and has
// this build's ABI; a missing file, a file that is not a shared library and a library without the entry point
// each give one line naming the file, and never crash.
#include "core/image_codec_module.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace xs::core {
namespace {

namespace fs = std::filesystem;

void ExpectOneLineNaming(const Expected<const ImageCodecModule*>& loaded, const std::string& path,
                         const std::string& reason) {
  ASSERT_FALSE(loaded);
  const std::string& message = loaded.error().message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  EXPECT_EQ(message.rfind("image support is unavailable: cannot load '" + path + "'", 0), 0u) << message;
  EXPECT_NE(message.find(reason), std::string::npos) << message;
}

TEST(ImageCodecModule, TheBuiltModuleLoadsWithThisAbi) {
  const Expected<const ImageCodecModule*> loaded = LoadImageCodecModule(ImageCodecModulePath());
  ASSERT_TRUE(loaded) << loaded.error().message;
  EXPECT_EQ((*loaded)->abi, kImageCodecModuleAbi);
  EXPECT_NE((*loaded)->read_file, nullptr);
  EXPECT_NE((*loaded)->encode_exr, nullptr);
  const Expected<const ImageCodecModule*> cached = ImageCodec();
  ASSERT_TRUE(cached) << cached.error().message;
  EXPECT_EQ(*cached, *loaded);  // dlopen of the same file: the same module
}

TEST(ImageCodecModule, LooksBesideTheExecutable) {
  ASSERT_EQ(std::getenv("XENOSCOPE_IMAGE_MODULE"), nullptr);
  const fs::path exe = fs::read_symlink("/proc/self/exe");
  EXPECT_EQ(ImageCodecModulePath(), (exe.parent_path() / kImageCodecModuleFile).string());
}

TEST(ImageCodecModule, MissingFileIsOneLineNamingIt) {
  const std::string path = "/nonexistent/xs/libxs_image_oiio.so";
  ExpectOneLineNaming(LoadImageCodecModule(path), path, "No such file");
}

TEST(ImageCodecModule, NotASharedLibraryIsOneLineNamingIt) {
  const std::string path =
      (fs::temp_directory_path() / ("xs_not_a_module_" + std::to_string(::getpid()) + ".so"));
  std::ofstream(path) << "not an ELF file\n";
  ExpectOneLineNaming(LoadImageCodecModule(path), path, "");
  fs::remove(path);
}

TEST(ImageCodecModule, LibraryWithoutTheEntryPointIsRefused) {
  // zlib is loaded by this process already: a real shared library, without xs_image_codec_module.
  ExpectOneLineNaming(LoadImageCodecModule("libz.so.1"), "libz.so.1", "no symbol xs_image_codec_module");
}

}  // namespace
}  // namespace xs::core
