// DirectDraw Surface files holding one DXT5 (BC3) image, the form standard tools (OpenImageIO, texconv,
// GIMP, RenderDoc) read. Owns: the 128-byte header of a single-surface, single-mip DXT5 file and its
// validation on read. Does not own: the block encoding (bake/dxt/bc3_encoder.h) or what the channels hold.
// Layout: the magic "DDS " then DDS_HEADER (124 bytes, 31 little-endian dwords) with an embedded
// DDS_PIXELFORMAT (32 bytes) whose FourCC is "DXT5", then the blocks row-major (Microsoft, "Programming Guide
// for DDS", DDS_HEADER / DDS_PIXELFORMAT structure pages). The DXT blocks are stored little-endian as on a
// PC, not in the Xbox 360's k8in16 guest layout (xenos_formats/texture_blocks.h ApplyTextureEndianSwap).
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/expected.h"
#include "core/status.h"

namespace xs::bake {

inline constexpr uint32_t kDdsHeaderBytes = 128;  // magic + DDS_HEADER
// Largest side accepted on read: D3D10's 2D texture limit (16384), far above a light-map page.
inline constexpr uint32_t kDdsMaxSidePx = 16384;

struct DdsBc3Image {
  uint32_t width_px = 0, height_px = 0;
  std::vector<uint8_t> blocks;  // ceil(w/4)·ceil(h/4) blocks of 16 bytes, row-major
};

// The bytes of a DDS file for `image` (blocks.size() must match the size; checked, a programmer error).
std::vector<uint8_t> EncodeDdsBc3(const DdsBc3Image& image);

// Parses a DDS file; errors name `source` and what is wrong (not DDS, not DXT5, sizes, truncation).
core::Expected<DdsBc3Image> DecodeDdsBc3(std::span<const uint8_t> bytes, const std::string& source);

// File forms: written atomically (core/atomic_file.h); read whole.
core::Status WriteDdsBc3(const std::string& path, const DdsBc3Image& image);
core::Expected<DdsBc3Image> ReadDdsBc3(const std::string& path);

}  // namespace xs::bake
