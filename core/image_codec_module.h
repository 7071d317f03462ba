// The image codec module: OpenImageIO's readers and writers live in a separate shared library
// (libxs_image_oiio.so, built from core/oiio/), loaded by core on the first image read, header read or EXR
// write, so that a process that touches no image file never loads OpenImageIO and its ~250 dependencies
// (start-up time, docs/benchmarks.md). Owns: the table of functions the module exports, its ABI version, and
// finding and loading it (ImageCodec). Does not own: the public image API (core/image_io.h,
// core/image_header.h), which forwards here.
//
// The module is built by the same build as the program (same compiler, same C++ library), so the table uses
// C++ types. It is looked up as XENOSCOPE_IMAGE_MODULE when that variable is set (tests), else beside the
// running executable.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/expected.h"
#include "core/image_header.h"
#include "core/image_io.h"

namespace xs::core {

// Bumped whenever ImageCodecModule changes; the loader refuses a module of another version.
inline constexpr int kImageCodecModuleAbi = 1;

// The module's file name, beside the executable.
inline constexpr const char* kImageCodecModuleFile = "libxs_image_oiio.so";

// Every function names its input in errors exactly as core/image_io.h and core/image_header.h say
// ("cannot read '<name>': <reason>", "cannot write '<path>': <reason>"). `size_problem` is
// ImageSizeLimitProblem (passed in: the module holds no state of core's).
using ImageSizeProblem = std::string (*)(int64_t width, int64_t height);
struct ImageCodecModule {
  int abi = 0;  // kImageCodecModuleAbi
  Expected<ImageRgba32f> (*read_file)(const std::string& path, ImageSizeProblem size_problem) = nullptr;
  Expected<ImageRgba32f> (*read_memory)(std::span<const uint8_t> bytes, const std::string& name,
                                        ImageSizeProblem size_problem) = nullptr;
  Expected<ImageRgba8> (*read_file_rgba8)(const std::string& path, ImageSizeProblem size_problem) = nullptr;
  Expected<ImageHeader> (*read_header_file)(const std::string& path) = nullptr;
  Expected<ImageHeader> (*read_header_memory)(std::span<const uint8_t> bytes,
                                              const std::string& name) = nullptr;
  // The encoded file's bytes (the caller writes them atomically). Sizes are checked by the caller. (PNG is
  // written in-process, core/png_encode.h.)
  Expected<std::vector<uint8_t>> (*encode_exr)(const std::string& path, const ImageRgba32f& image,
                                               ExrPixelType pixel_type) = nullptr;
};

// The module's one exported symbol (C linkage, so dlsym finds it by this name).
inline constexpr const char* kImageCodecModuleEntry = "xs_image_codec_module";
extern "C" using ImageCodecModuleEntry = const ImageCodecModule * (*)();

// The loaded module, loaded once (thread-safe), or the reason it could not be: one line, naming the file,
// e.g. "image support is unavailable: cannot load '/opt/x/libxs_image_oiio.so': <dlerror>".
Expected<const ImageCodecModule*> ImageCodec();

// Loads the module at `path` now (not cached; ImageCodec() calls it once with ImageCodecModulePath()).
Expected<const ImageCodecModule*> LoadImageCodecModule(const std::string& path);

// Where ImageCodec() looks: XENOSCOPE_IMAGE_MODULE, or kImageCodecModuleFile beside the executable.
std::string ImageCodecModulePath();

}  // namespace xs::core
