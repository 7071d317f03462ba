#include "core/image_header.h"

#include <cstdlib>

#include "core/image_codec_module.h"
#include "core/image_io.h"

namespace xs::core {

Expected<ImageHeader> ReadImageHeader(const std::string& path) {
  const Expected<const ImageCodecModule*> codec = ImageCodec();
  if (!codec) return MakeError("cannot read '" + path + "': " + codec.error().message);
  return (*codec)->read_header_file(path);
}

Expected<ImageHeader> ReadImageHeaderFromMemory(std::span<const uint8_t> bytes,
                                                const std::string& name_for_errors) {
  if (bytes.empty()) return MakeError("cannot read '" + name_for_errors + "': no bytes");
  const Expected<const ImageCodecModule*> codec = ImageCodec();
  if (!codec) return MakeError("cannot read '" + name_for_errors + "': " + codec.error().message);
  return (*codec)->read_header_memory(bytes, name_for_errors);
}

int64_t MaxImagePixels() {
  static const int64_t limit = [] {
    const char* text = std::getenv("XENOSCOPE_MAX_IMAGE_PIXELS");
    if (text == nullptr) return kMaxImagePixels;
    char* end = nullptr;
    const long long value = std::strtoll(text, &end, 10);
    if (end == text || *end != '\0' || value < 1 || value > (int64_t{1} << 31)) return kMaxImagePixels;
    return static_cast<int64_t>(value);
  }();
  return limit;
}

std::string ImageSizeLimitProblem(int64_t width, int64_t height) {
  if (width * height <= MaxImagePixels()) return {};
  return std::to_string(width) + "x" + std::to_string(height) + " exceeds the limit of " +
         std::to_string(MaxImagePixels()) + " pixels (raise it with XENOSCOPE_MAX_IMAGE_PIXELS)";
}

}  // namespace xs::core
