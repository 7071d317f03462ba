// libxs_image_oiio.so: core's image reading and writing over OpenImageIO, loaded on first use
// (core/image_codec_module.h). The behaviour is core/image_io.h's and core/image_header.h's; this file is
// the only one that includes OpenImageIO, and it exports one symbol, xs_image_codec_module.
#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <memory>

#include "core/image_codec_module.h"

namespace xs::core {

namespace {

// OIIO messages may span lines; ours are one line.
std::string OneLine(std::string text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    if (c == '\n' || c == '\r') {
      if (!out.empty() && out.back() != ' ') out += "; ";
    } else {
      out += c;
    }
  }
  while (!out.empty() && (out.back() == ' ' || out.back() == ';')) out.pop_back();
  return out.empty() ? std::string("unknown error") : out;
}

Error ReadError(const std::string& name, const std::string& reason) {
  return MakeError("cannot read '" + name + "': " + OneLine(reason));
}

Error WriteError(const std::string& name, const std::string& reason) {
  return MakeError("cannot write '" + name + "': " + OneLine(reason));
}

// What ReadPixels hands back before conversion: the first min(channels, 4) channels, interleaved.
struct StoredPixels {
  int width = 0;
  int height = 0;
  int channels = 0;  // 1..4 read from the file
  OIIO::TypeDesc type;
  std::vector<uint8_t> bytes;
};

// Checks the header and reads the pixels of subimage 0, mip 0 in `type` (UNKNOWN = as stored when that is
// uint8 or uint16, float otherwise).
Expected<StoredPixels> ReadPixels(OIIO::ImageInput& input, const std::string& name, OIIO::TypeDesc type,
                                  ImageSizeProblem size_problem) {
  const OIIO::ImageSpec& spec = input.spec();
  if (spec.deep) return ReadError(name, "deep images are not supported");
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0) {
    return ReadError(name, "empty image (" + std::to_string(spec.width) + "x" + std::to_string(spec.height) +
                               ", " + std::to_string(spec.nchannels) + " channels)");
  }
  if (spec.depth > 1) return ReadError(name, "volume images are not supported");
  const int64_t pixel_count = int64_t{spec.width} * int64_t{spec.height};
  if (const std::string problem = size_problem(spec.width, spec.height); !problem.empty()) {
    return ReadError(name, problem);
  }
  StoredPixels stored;
  stored.width = spec.width;
  stored.height = spec.height;
  stored.channels = std::min(spec.nchannels, 4);
  if (type == OIIO::TypeDesc::UNKNOWN) {
    const bool uniform = spec.channelformats.empty();
    if (uniform && (spec.format == OIIO::TypeDesc::UINT8 || spec.format == OIIO::TypeDesc::UINT16)) {
      type = spec.format;
    } else {
      type = OIIO::TypeDesc::FLOAT;
    }
  }
  stored.type = type;
  stored.bytes.resize(static_cast<std::size_t>(pixel_count) * static_cast<std::size_t>(stored.channels) *
                      type.size());
  if (!input.read_image(0, 0, 0, stored.channels, type, stored.bytes.data())) {
    return ReadError(name, input.geterror());
  }
  return stored;
}

// Expands 1..4 stored channels to RGBA; `one` is the alpha when the file has none.
template <typename T, typename Convert>
void ExpandToRgba(const StoredPixels& stored, T one, Convert convert, std::vector<T>& out) {
  const std::size_t pixel_count =
      static_cast<std::size_t>(stored.width) * static_cast<std::size_t>(stored.height);
  const std::size_t channels = static_cast<std::size_t>(stored.channels);
  out.assign(pixel_count * 4, one);
  for (std::size_t i = 0; i < pixel_count; ++i) {
    const std::size_t src = i * channels;
    T* dst = &out[i * 4];
    if (channels <= 2) {
      dst[0] = dst[1] = dst[2] = convert(src);
      if (channels == 2) dst[3] = convert(src + 1);
    } else {
      for (std::size_t c = 0; c < channels; ++c) dst[c] = convert(src + c);
    }
  }
}

ImageRgba32f ToRgba32f(const StoredPixels& stored) {
  ImageRgba32f image;
  image.width = stored.width;
  image.height = stored.height;
  if (stored.type == OIIO::TypeDesc::UINT8) {
    const uint8_t* codes = stored.bytes.data();
    ExpandToRgba<float>(
        stored, 1.0f, [&](std::size_t i) { return static_cast<float>(codes[i]) / 255.0f; }, image.pixels);
  } else if (stored.type == OIIO::TypeDesc::UINT16) {
    const auto* codes = reinterpret_cast<const uint16_t*>(stored.bytes.data());
    ExpandToRgba<float>(
        stored, 1.0f, [&](std::size_t i) { return static_cast<float>(codes[i]) / 65535.0f; }, image.pixels);
  } else {
    const auto* values = reinterpret_cast<const float*>(stored.bytes.data());
    ExpandToRgba<float>(
        stored, 1.0f, [&](std::size_t i) { return values[i]; }, image.pixels);
  }
  return image;
}

// Open hints: "oiio:UnassociatedAlpha" keeps formats that store unassociated alpha (PNG, TGA, ...) as stored
// instead of premultiplying on read.
OIIO::ImageSpec ReadConfig() {
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  return config;
}

Expected<ImageRgba32f> ReadOpened(std::unique_ptr<OIIO::ImageInput> input, const std::string& name,
                                  ImageSizeProblem size_problem) {
  if (!input) return ReadError(name, OIIO::geterror());
  Expected<StoredPixels> stored = ReadPixels(*input, name, OIIO::TypeDesc::UNKNOWN, size_problem);
  input->close();
  if (!stored) return stored.error();
  return ToRgba32f(*stored);
}

// Header errors turn line breaks into spaces (image_header.h's wording since before the module).
std::string HeaderLine(std::string text) {
  for (char& c : text) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text.empty() ? std::string("unknown error") : text;
}

Expected<ImageHeader> HeaderOf(std::unique_ptr<OIIO::ImageInput> input, const std::string& path) {
  if (!input) return MakeError("cannot read '" + path + "': " + HeaderLine(OIIO::geterror()));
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

// Encodes into memory with the writer for `format` (whatever the extension of `path`).
Expected<std::vector<uint8_t>> Encode(const std::string& path, const char* format,
                                      const OIIO::ImageSpec& spec, OIIO::TypeDesc data_type,
                                      const void* data) {
  OIIO::Filesystem::IOVecOutput memory;
  std::unique_ptr<OIIO::ImageOutput> output = OIIO::ImageOutput::create(format, &memory);
  if (!output) return WriteError(path, OIIO::geterror());
  if (!output->supports("ioproxy")) {
    return WriteError(path, std::string("the ") + format + " writer cannot encode to memory");
  }
  if (!output->open(path, spec) || !output->write_image(data_type, data) || !output->close()) {
    return WriteError(path, output->geterror());
  }
  const std::vector<unsigned char>& bytes = memory.buffer();
  return std::vector<uint8_t>(bytes.begin(), bytes.end());
}

Expected<ImageRgba32f> ReadFile(const std::string& path, ImageSizeProblem size_problem) {
  const OIIO::ImageSpec config = ReadConfig();
  return ReadOpened(OIIO::ImageInput::open(path, &config), path, size_problem);
}

Expected<ImageRgba32f> ReadMemory(std::span<const uint8_t> bytes, const std::string& name,
                                  ImageSizeProblem size_problem) {
  OIIO::Filesystem::IOMemReader reader(bytes.data(), bytes.size());
  // OIIO 2.4 takes the proxy from the config when one is given, so it goes in both places.
  OIIO::ImageSpec config = ReadConfig();
  void* proxy = &reader;
  config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);
  return ReadOpened(OIIO::ImageInput::open(name, &config, &reader), name, size_problem);
}

Expected<ImageRgba8> ReadFileRgba8(const std::string& path, ImageSizeProblem size_problem) {
  const OIIO::ImageSpec config = ReadConfig();
  std::unique_ptr<OIIO::ImageInput> input = OIIO::ImageInput::open(path, &config);
  if (!input) return ReadError(path, OIIO::geterror());
  const OIIO::ImageSpec& spec = input->spec();
  if (spec.format != OIIO::TypeDesc::UINT8 || !spec.channelformats.empty()) {
    return ReadError(path, std::string("stored as ") + spec.format.c_str() + ", not 8-bit");
  }
  Expected<StoredPixels> stored = ReadPixels(*input, path, OIIO::TypeDesc::UINT8, size_problem);
  input->close();
  if (!stored) return stored.error();
  ImageRgba8 image;
  image.width = stored->width;
  image.height = stored->height;
  const uint8_t* codes = stored->bytes.data();
  ExpandToRgba<uint8_t>(
      *stored, uint8_t{255}, [&](std::size_t i) { return codes[i]; }, image.pixels);
  return image;
}

Expected<ImageHeader> ReadHeaderFile(const std::string& path) {
  return HeaderOf(OIIO::ImageInput::open(path), path);
}

Expected<ImageHeader> ReadHeaderMemory(std::span<const uint8_t> bytes, const std::string& name) {
  OIIO::Filesystem::IOMemReader reader(bytes.data(), bytes.size());
  // OIIO 2.4 takes the proxy from the config when one is given, so it goes in both places.
  OIIO::ImageSpec config;
  void* proxy = &reader;
  config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);
  return HeaderOf(OIIO::ImageInput::open(name, &config, &reader), name);
}

Expected<std::vector<uint8_t>> EncodeExr(const std::string& path, const ImageRgba32f& image,
                                         ExrPixelType pixel_type) {
  OIIO::ImageSpec spec(image.width, image.height, 4,
                       pixel_type == ExrPixelType::kHalf ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::FLOAT);
  spec.attribute("compression", "zip");
  return Encode(path, "openexr", spec, OIIO::TypeDesc::FLOAT, image.pixels.data());
}

const ImageCodecModule kModule{kImageCodecModuleAbi, ReadFile,         ReadMemory, ReadFileRgba8,
                               ReadHeaderFile,       ReadHeaderMemory, EncodeExr};

}  // namespace

}  // namespace xs::core

extern "C" __attribute__((visibility("default"))) const xs::core::ImageCodecModule* xs_image_codec_module() {
  return &xs::core::kModule;
}
