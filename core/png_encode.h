// 8-bit RGBA PNG encoding over libpng, in-process (no image codec module needed for the frame's display PNG,
// core/image_codec_module.h). Owns: the encoder settings, which are the ones OpenImageIO 2.4's PNG writer
// uses for core::WriteImagePng8's spec, so the bytes are the same as before this encoder existed (tested
// against OpenImageIO in tests/core/png_encode_test.cpp): IHDR (8-bit RGBA, no interlace), an oFFs chunk
// (0, 0 pixels), no gamma, sRGB, pHYs or text chunk, libpng's default filter choice and IDAT size, zlib level
// 6 with the default strategy (not libpng's Z_FILTERED). Does not own: atomic writing (core/image_io.cpp) or
// reading (the module).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/expected.h"
#include "core/image_io.h"

namespace xs::core {

// The PNG file's bytes. The image must be non-empty with width·height·4 codes (checked by the caller);
// libpng's own errors come back as one line, "cannot write '<path>': <libpng message>".
Expected<std::vector<uint8_t>> EncodePng8(const std::string& path, const ImageRgba8& image);

}  // namespace xs::core
