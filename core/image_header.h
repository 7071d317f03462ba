// What an image file's header says, read without touching its pixels. Owns: the header facts callers
// check before reading (size, channels, format) and OpenEXR's `envmap` attribute (ImfEnvmap.h), which
// OpenImageIO reports as the "textureformat" attribute of an EXR ("LatLong Environment" / "CubeFace
// Environment"). Does not own: pixels (core/image_io.h) or what the environment-map layouts mean
// (shaders_cpp/sh_projection_openexr.h).
#pragma once

#include <cstdint>
#include <string>

#include "core/expected.h"

namespace xs {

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

}  // namespace xs
