#include "bake/dxt/dds_file.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>

#include "core/atomic_file.h"

namespace xs::bake {
namespace {

// DDS_HEADER.dwFlags: DDSD_CAPS | DDSD_HEIGHT | DDSD_WIDTH | DDSD_PIXELFORMAT | DDSD_LINEARSIZE.
constexpr uint32_t kDdsdRequired = 0x1u | 0x2u | 0x4u | 0x1000u;
constexpr uint32_t kDdsdLinearSize = 0x80000u;
constexpr uint32_t kDdpfFourCc = 0x4u;         // DDS_PIXELFORMAT.dwFlags
constexpr uint32_t kDdsCapsTexture = 0x1000u;  // DDS_HEADER.dwCaps
constexpr uint32_t kFourCcDxt5 = 0x35545844u;  // 'D' 'X' 'T' '5' little-endian
constexpr uint32_t kMagic = 0x20534444u;       // "DDS "

std::size_t BlockBytes(uint32_t width, uint32_t height) {
  return std::size_t{(width + 3) / 4} * ((height + 3) / 4) * 16;
}

void Put32(std::vector<uint8_t>& out, std::size_t at, uint32_t v) {
  for (int i = 0; i < 4; ++i) out[at + i] = static_cast<uint8_t>(v >> (8 * i));
}
uint32_t Get32(std::span<const uint8_t> in, std::size_t at) {
  return uint32_t{in[at]} | uint32_t{in[at + 1]} << 8 | uint32_t{in[at + 2]} << 16 |
         uint32_t{in[at + 3]} << 24;
}

}  // namespace

std::vector<uint8_t> EncodeDdsBc3(const DdsBc3Image& image) {
  const std::size_t payload = BlockBytes(image.width_px, image.height_px);
  if (image.width_px == 0 || image.height_px == 0 || image.blocks.size() != payload) {
    std::fprintf(stderr, "xenoscope: internal error: DDS image %ux%u with %zu block bytes\n", image.width_px,
                 image.height_px, image.blocks.size());
    std::abort();
  }
  std::vector<uint8_t> out(kDdsHeaderBytes + payload, 0);
  Put32(out, 0, kMagic);
  Put32(out, 4, 124);  // dwSize
  Put32(out, 8, kDdsdRequired | kDdsdLinearSize);
  Put32(out, 12, image.height_px);
  Put32(out, 16, image.width_px);
  Put32(out, 20, static_cast<uint32_t>(payload));  // dwPitchOrLinearSize: bytes of the top level
  // dwDepth, dwMipMapCount, dwReserved1[11] stay 0. DDS_PIXELFORMAT at byte 76 (= 4 + 72).
  Put32(out, 76, 32);  // ddspf.dwSize
  Put32(out, 80, kDdpfFourCc);
  Put32(out, 84, kFourCcDxt5);
  Put32(out, 108, kDdsCapsTexture);  // dwCaps (4 + 104)
  std::copy(image.blocks.begin(), image.blocks.end(), out.begin() + kDdsHeaderBytes);
  return out;
}

core::Expected<DdsBc3Image> DecodeDdsBc3(std::span<const uint8_t> bytes, const std::string& source) {
  const auto fail = [&](const std::string& what) { return core::MakeError("'" + source + "': " + what); };
  if (bytes.size() < kDdsHeaderBytes || Get32(bytes, 0) != kMagic) return fail("not a DDS file");
  if (Get32(bytes, 4) != 124 || Get32(bytes, 76) != 32) return fail("DDS header sizes are not 124 and 32");
  if ((Get32(bytes, 80) & kDdpfFourCc) == 0 || Get32(bytes, 84) != kFourCcDxt5) {
    return fail("not a DXT5 (BC3) DDS file");
  }
  DdsBc3Image image;
  image.height_px = Get32(bytes, 12);
  image.width_px = Get32(bytes, 16);
  if (image.width_px == 0 || image.height_px == 0 || image.width_px > kDdsMaxSidePx ||
      image.height_px > kDdsMaxSidePx) {
    return fail("size " + std::to_string(image.width_px) + "x" + std::to_string(image.height_px) +
                " outside 1.." + std::to_string(kDdsMaxSidePx));
  }
  const std::size_t payload = BlockBytes(image.width_px, image.height_px);
  if (bytes.size() < kDdsHeaderBytes + payload) {
    return fail("truncated: " + std::to_string(bytes.size() - kDdsHeaderBytes) + " bytes of blocks, " +
                std::to_string(payload) + " needed");
  }
  image.blocks.assign(bytes.begin() + kDdsHeaderBytes, bytes.begin() + kDdsHeaderBytes + payload);
  return image;
}

core::Status WriteDdsBc3(const std::string& path, const DdsBc3Image& image) {
  return core::WriteFileAtomically(path, EncodeDdsBc3(image));
}

core::Expected<DdsBc3Image> ReadDdsBc3(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return core::MakeError("cannot read '" + path + "'");
  const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return DecodeDdsBc3(bytes, path);
}

}  // namespace xs::bake
