#include "core/image_header.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <cstdlib>
#include <memory>

#include "core/image_io.h"

namespace xs::core {

namespace {

std::string OneLine(std::string text) {
  for (char& c : text) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text.empty() ? std::string("unknown error") : text;
}

Expected<ImageHeader> HeaderOf(std::unique_ptr<OIIO::ImageInput> input, const std::string& path) {
  if (!input) return MakeError("cannot read '" + path + "': " + OneLine(OIIO::geterror()));
  const OIIO::ImageSpec& spec = input->spec();
  ImageHeader header;
  header.width = spec.width;
  header.height = spec.height;
  header.channels = spec.nchannels;
  header.format = input->format_name();
  if (header.format == "openexr") {
    // OIIO's EXR reader turns Imf::EnvmapAttribute into "textureformat" (and writes it back the same way).
    const std::string texture_format = spec.get_string_attribute("textureformat");
    if (texture_format == "LatLong Environment") header.envmap = EnvmapAttribute::kLatLong;
    if (texture_format == "CubeFace Environment") header.envmap = EnvmapAttribute::kCube;
  }
  input->close();
  return header;
}

}  // namespace

Expected<ImageHeader> ReadImageHeader(const std::string& path) {
  return HeaderOf(OIIO::ImageInput::open(path), path);
}

Expected<ImageHeader> ReadImageHeaderFromMemory(std::span<const uint8_t> bytes,
                                                const std::string& name_for_errors) {
  if (bytes.empty()) return MakeError("cannot read '" + name_for_errors + "': no bytes");
  OIIO::Filesystem::IOMemReader reader(bytes.data(), bytes.size());
  // OIIO 2.4 takes the proxy from the config when one is given, so it goes in both places (as image_io.cpp).
  OIIO::ImageSpec config;
  void* proxy = &reader;
  config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);
  return HeaderOf(OIIO::ImageInput::open(name_for_errors, &config, &reader), name_for_errors);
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
