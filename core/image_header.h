// What an image file's header says, read without touching its pixels. Owns: the header facts callers
// check before reading (size, channels, format) and OpenEXR's `envmap` attribute (ImfEnvmap.h), which
// OpenImageIO reports as the "textureformat" attribute of an EXR ("LatLong Environment" / "CubeFace
// Environment"). Does not own: pixels (core/image_io.h) or what the environment-map layouts mean
// (shaders_cpp/math/sh_projection_openexr.h).
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "core/expected.h"

namespace xs::core {

enum class EnvmapAttribute : uint8_t {
  kNone,     // no `envmap` attribute (or not an OpenEXR file)
  kLatLong,  // envmap = latlong (Imf::ENVMAP_LATLONG)
  kCube,     // envmap = cube (Imf::ENVMAP_CUBE)
};

struct ImageHeader {
  int width = 0;  // data window, subimage 0
  int height = 0;
  int channels = 0;
  std::string format;  // OIIO's format name: "openexr", "png", "hdr", ...
  EnvmapAttribute envmap = EnvmapAttribute::kNone;
};

// Opens the file, reads the header of subimage 0, closes it. Errors: "cannot read '<path>': <reason>".
Expected<ImageHeader> ReadImageHeader(const std::string& path);

// The same for bytes in memory (glTF images): `name_for_errors` names the source, its extension picks the
// reader first (OIIO then tries the others).
Expected<ImageHeader> ReadImageHeaderFromMemory(std::span<const uint8_t> bytes,
                                                const std::string& name_for_errors);

// The largest image (width x height) any file, texture or environment map may have: kMaxImagePixels
// (core/image_io.h, 2^26 = 8192 x 8192) unless the environment variable XENOSCOPE_MAX_IMAGE_PIXELS holds a
// larger or smaller decimal integer in 1 .. 2^31 (a 16k x 8k HDRI needs 134217728); other values are
// ignored. Read once.
int64_t MaxImagePixels();

// "WxH exceeds the limit of N pixels (raise it with XENOSCOPE_MAX_IMAGE_PIXELS)" when width x height is over
// MaxImagePixels(), else empty.
std::string ImageSizeLimitProblem(int64_t width, int64_t height);

}  // namespace xs::core
