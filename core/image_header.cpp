#include "core/image_header.h"

#include <OpenImageIO/imageio.h>

#include <memory>

namespace xs {

namespace {

std::string OneLine(std::string text) {
  for (char& c : text) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text.empty() ? std::string("unknown error") : text;
}

}  // namespace

Expected<ImageHeader> ReadImageHeader(const std::string& path) {
  std::unique_ptr<OIIO::ImageInput> input = OIIO::ImageInput::open(path);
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

}  // namespace xs
