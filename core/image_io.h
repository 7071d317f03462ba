// Image files in and out, over OpenImageIO. Owns: the RGBA image values every module exchanges
// (ImageRgba32f, ImageRgba8), reading any OIIO-readable file (PNG, JPEG, EXR incl. DWAA/DWAB, HDR, ...) into
// them, and writing PNG (8-bit) and OpenEXR (half or float) without ever leaving a partial file.
// Does not own: colour management (no transfer function is applied in either direction: values are what the
// file stores), tone mapping, or what the pixels mean.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/expected.h"
#include "core/status.h"

namespace xs::core {

// Largest image accepted on read by default, checked from the header before any pixel is allocated:
// 2^26 pixels (8192 x 8192) = 1 GiB as float RGBA. The limit in force is MaxImagePixels()
// (core/image_header.h), which XENOSCOPE_MAX_IMAGE_PIXELS can raise.
inline constexpr int64_t kMaxImagePixels = int64_t{1} << 26;

// RGBA, 4 floats per pixel, row-major, top row first: pixel (x, y) channel c is
// pixels[(y * width + x) * 4 + c].
struct ImageRgba32f {
  int width = 0;
  int height = 0;
  std::vector<float> pixels;
};

// The 8-bit twin: 4 bytes per pixel, same layout.
struct ImageRgba8 {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> pixels;
};

// Reads the first subimage, mip level 0, of any file OIIO reads. Channels: 1 = grey (copied to R, G, B),
// 2 = grey + alpha, 3 = RGB, 4 or more = the first four as RGBA (OIIO orders R, G, B, A first); alpha is 1
// when absent. 8- and 16-bit unsigned files are converted exactly, code / 255.0f or code / 65535.0f (one
// correctly rounded division), WITHOUT colour conversion: an sRGB-encoded PNG or JPEG gives its stored,
// still-encoded values, and unassociated alpha (PNG) is not premultiplied. Half and float files give their
// values unchanged (NaN and Inf included); other integer types go through OIIO's own conversion.
// Errors: "cannot read '<path>': <reason>".
Expected<ImageRgba32f> ReadImage(const std::string& path);

// The same from bytes in memory, through OIIO 2.4's Filesystem::IOMemReader. `name_for_errors` names the
// source in messages and its extension chooses the reader first (e.g. "texture.png"); readers without
// IOProxy support (OIIO: supports("ioproxy"); PNG, JPEG, EXR and HDR have it) fail with an error.
Expected<ImageRgba32f> ReadImageFromMemory(std::span<const uint8_t> bytes,
                                           const std::string& name_for_errors);

// Reads a file whose channels are stored as 8-bit integers, giving the stored codes unchanged (same channel
// rules as ReadImage). A file of any other bit depth is an error, never silently quantised.
Expected<ImageRgba8> ReadImageRgba8(const std::string& path);

// Writes an 8-bit RGBA PNG (codes stored unchanged, no gamma chunk).
// Errors: "cannot write '<path>': <reason>".
Status WriteImagePng8(const std::string& path, const ImageRgba8& image);

enum class ExrPixelType {
  kHalf,   // IEEE binary16, round to nearest even (OpenEXR's float->half); values beyond 65504 become Inf
  kFloat,  // IEEE binary32, exact
};

// Writes an RGBA OpenEXR with lossless ZIP compression.
Status WriteImageExr(const std::string& path, const ImageRgba32f& image, ExrPixelType pixel_type);

}  // namespace xs::core
