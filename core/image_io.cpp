#include "core/image_io.h"

#include <filesystem>

#include "core/atomic_file.h"
#include "core/image_codec_module.h"
#include "core/image_header.h"
#include "core/png_encode.h"

// The codecs are OpenImageIO's, in the image codec module loaded on first use (core/image_codec_module.h),
// except the PNG writer (libpng, core/png_encode.h); this file checks what needs no codec, forwards, and
// writes the encoded bytes atomically.
namespace xs::core {

namespace {

Error ReadError(const std::string& name, const std::string& reason) {
  return MakeError("cannot read '" + name + "': " + reason);
}

Error WriteError(const std::string& name, const std::string& reason) {
  return MakeError("cannot write '" + name + "': " + reason);
}

Status CheckWritable(const std::string& path, int width, int height, std::size_t values,
                     std::size_t per_pixel) {
  if (width <= 0 || height <= 0) {
    return WriteError(path, "empty image (" + std::to_string(width) + "x" + std::to_string(height) + ")");
  }
  const std::size_t expected = static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * per_pixel;
  if (values != expected) {
    return WriteError(path, "pixel buffer holds " + std::to_string(values) + " values, " +
                                std::to_string(width) + "x" + std::to_string(height) + " RGBA needs " +
                                std::to_string(expected));
  }
  return OkStatus();
}

// "no such file" / "is a directory" before any codec is loaded.
std::string FileProblem(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return "no such file";
  if (std::filesystem::is_directory(path, ec)) return "is a directory";
  return {};
}

Status WriteEncoded(const std::string& path, const Expected<std::vector<uint8_t>>& bytes) {
  if (!bytes) return bytes.error();
  return WriteFileAtomically(path, std::span<const uint8_t>(bytes->data(), bytes->size()));
}

}  // namespace

Expected<ImageRgba32f> ReadImage(const std::string& path) {
  if (const std::string problem = FileProblem(path); !problem.empty()) return ReadError(path, problem);
  const Expected<const ImageCodecModule*> codec = ImageCodec();
  if (!codec) return ReadError(path, codec.error().message);
  return (*codec)->read_file(path, ImageSizeLimitProblem);
}

Expected<ImageRgba32f> ReadImageFromMemory(std::span<const uint8_t> bytes,
                                           const std::string& name_for_errors) {
  if (bytes.empty()) return ReadError(name_for_errors, "no bytes");
  const Expected<const ImageCodecModule*> codec = ImageCodec();
  if (!codec) return ReadError(name_for_errors, codec.error().message);
  return (*codec)->read_memory(bytes, name_for_errors, ImageSizeLimitProblem);
}

Expected<ImageRgba8> ReadImageRgba8(const std::string& path) {
  if (const std::string problem = FileProblem(path); !problem.empty()) return ReadError(path, problem);
  const Expected<const ImageCodecModule*> codec = ImageCodec();
  if (!codec) return ReadError(path, codec.error().message);
  return (*codec)->read_file_rgba8(path, ImageSizeLimitProblem);
}

Status WriteImagePng8(const std::string& path, const ImageRgba8& image) {
  if (Status ok = CheckWritable(path, image.width, image.height, image.pixels.size(), 4); !ok) return ok;
  return WriteEncoded(path, EncodePng8(path, image));  // libpng in-process: no codec module
}

Status WriteImageExr(const std::string& path, const ImageRgba32f& image, ExrPixelType pixel_type) {
  if (Status ok = CheckWritable(path, image.width, image.height, image.pixels.size(), 4); !ok) return ok;
  const Expected<const ImageCodecModule*> codec = ImageCodec();
  if (!codec) return WriteError(path, codec.error().message);
  return WriteEncoded(path, (*codec)->encode_exr(path, image, pixel_type));
}

}  // namespace xs::core
