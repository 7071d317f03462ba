// Resource limits: crafted inputs that declare absurd sizes (built here, tiny on disk) are refused with one
// line naming the input and the limit, BEFORE anything of that size is allocated. The binary runs under
// `ulimit -v` (an address-space cap far below what any of these inputs claims), so an allocation attempt
// would end the process with std::bad_alloc (status 134) instead of the expected status 2.
#include <gtest/gtest.h>

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfOutputFile.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "tests/base64.h"
#include "tests/cli/cli_fixtures.h"
#include "tests/cli/run_cli.h"

namespace xs::cli {
namespace {

// 4 GiB of address space: enough for the binary's threads and libraries, far below 10^10 pixels.
test::CliResult RunCapped(const std::string& args, const std::string& env = "") {
  return test::RunCli(args, "", "ulimit -v 4194304; " + (env.empty() ? env : env + " "));
}

void ExpectOneLineNaming(const test::CliResult& r, const std::vector<std::string>& parts) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  ASSERT_FALSE(r.err.empty());
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
  for (const std::string& part : parts)
    EXPECT_NE(r.err.find(part), std::string::npos) << part << " in " << r.err;
}

// An EXR header whose data window is `width` x `height`; the pixels are never written (OpenEXR writes the
// header and an empty line-offset table, ~50 KB for 10^5 rows with ZIP's 16-line chunks).
void WriteExrHeaderOnly(const std::string& path, int width, int height) {
  Imf::Header header(width, height);
  header.compression() = Imf::ZIP_COMPRESSION;
  for (const char* c : {"R", "G", "B"}) header.channels().insert(c, Imf::Channel(Imf::HALF));
  Imf::OutputFile file(path.c_str(), header);
}

uint32_t Crc32(const uint8_t* data, size_t size) {
  uint32_t crc = 0xFFFFFFFFu;
  for (size_t i = 0; i < size; ++i) {
    crc ^= data[i];
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

void AppendChunk(std::vector<uint8_t>& png, const char* type, const std::vector<uint8_t>& data) {
  auto be32 = [&](uint32_t v) {
    for (int s = 24; s >= 0; s -= 8) png.push_back(static_cast<uint8_t>(v >> s));
  };
  be32(static_cast<uint32_t>(data.size()));
  const size_t start = png.size();
  png.insert(png.end(), type, type + 4);
  png.insert(png.end(), data.begin(), data.end());
  be32(Crc32(&png[start], png.size() - start));
}

// A PNG whose IHDR claims width x height RGBA8, with a token IDAT and IEND (valid CRCs).
std::vector<uint8_t> PngClaiming(uint32_t width, uint32_t height) {
  std::vector<uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  std::vector<uint8_t> ihdr;
  for (uint32_t v : {width, height}) {
    for (int s = 24; s >= 0; s -= 8) ihdr.push_back(static_cast<uint8_t>(v >> s));
  }
  ihdr.insert(ihdr.end(), {8, 6, 0, 0, 0});  // 8 bits, RGBA, deflate, adaptive filter, no interlace
  AppendChunk(png, "IHDR", ihdr);
  AppendChunk(png, "IDAT", {0x78, 0x9C, 0x03, 0x00, 0x00, 0x00, 0x00, 0x01});  // an empty zlib stream
  AppendChunk(png, "IEND", {});
  return png;
}

// The quad glTF with a JSON fragment added at the top level.
std::string QuadWith(const std::string& fragment) {
  std::string gltf = test::QuadGltf();
  gltf.insert(gltf.rfind('}'), "," + fragment);
  return gltf;
}

class Limits : public test::TempFolderTest {};

TEST_F(Limits, AnExrClaimingTenToTheTenPixelsIsRefusedFromItsHeader) {
  const std::string path = Path("huge.exr");
  WriteExrHeaderOnly(path, 100000, 100000);
  ExpectOneLineNaming(
      RunCapped("sh '" + path + "'"),
      {"huge.exr", "100000x100000 exceeds the limit of 67108864 pixels", "XENOSCOPE_MAX_IMAGE_PIXELS"});
}

TEST_F(Limits, XenoscopeMaxImagePixelsMovesTheLimitBothWays) {
  const std::string path = Path("small.exr");
  WriteExrHeaderOnly(path, 16, 8);  // no pixels: reading fails after the size check, or the check fires
  ExpectOneLineNaming(RunCapped("sh '" + path + "'", "XENOSCOPE_MAX_IMAGE_PIXELS=100"),
                      {"small.exr", "16x8 exceeds the limit of 100 pixels"});
  const test::CliResult raised = RunCapped("sh '" + path + "'", "XENOSCOPE_MAX_IMAGE_PIXELS=128");
  EXPECT_EQ(raised.err.find("exceeds the limit"), std::string::npos) << raised.err;
}

TEST_F(Limits, AGltfImageClaimingTenToTheTenPixelsIsRefusedBeforeDecoding) {
  Write("huge_image.gltf", QuadWith(R"("images":[{"uri":"data:image/png;base64,)" +
                                    test::Base64(PngClaiming(100000, 100000)) + R"("}])"));
  ExpectOneLineNaming(RunCapped("render '" + Path("huge_image.gltf") + "' --width 16 --height 16 --out '" +
                                Path("o.png") + "'"),
                      {"huge_image.gltf", "image 0", "100000x100000 exceeds the limit of 67108864 pixels"});
  EXPECT_EQ(Files(), std::vector<std::string>{"huge_image.gltf"});
}

TEST_F(Limits, AnAccessorCountBeyondTheLimitIsRefused) {
  // 2^40 elements without a bufferView (all zeros by the spec) would be 12 TiB of positions.
  std::string gltf = test::QuadGltf();
  const std::string from = R"("count":4,"type":"VEC3")";
  gltf.replace(gltf.find(from), from.size(), R"("count":1099511627776,"type":"VEC3")");
  gltf.replace(gltf.find(R"("bufferView":0,"componentType":5126)"), 15, "");  // drop the bufferView
  Write("huge_accessor.gltf", gltf);
  ExpectOneLineNaming(RunCapped("render '" + Path("huge_accessor.gltf") + "' --width 16 --height 16 --out '" +
                                Path("o.png") + "'"),
                      {"huge_accessor.gltf", "1099511627776 vertices exceed the scene limit of 67108864"});
}

TEST_F(Limits, ABufferLongerThanItsDataIsRefused) {
  std::string gltf = test::QuadGltf();
  const size_t at = gltf.find(R"("byteLength":)");
  const size_t end = gltf.find(',', at);
  gltf.replace(at, end - at, R"("byteLength":1099511627776)");
  Write("huge_buffer.gltf", gltf);
  ExpectOneLineNaming(RunCapped("render '" + Path("huge_buffer.gltf") + "' --width 16 --height 16 --out '" +
                                Path("o.png") + "'"),
                      {"huge_buffer.gltf"});
}

TEST_F(Limits, ADeepNodeChainLoadsWithoutRecursion) {
  // 100000 nested nodes (each the only child of the previous), the quad on the last: the hierarchy is
  // walked with an explicit stack, so depth is bounded only by the file size limit.
  constexpr int kDepth = 100000;
  std::string nodes = R"("nodes":[)";
  for (int i = 0; i < kDepth - 1; ++i) nodes += R"({"children":[)" + std::to_string(i + 1) + "]},";
  nodes += R"({"mesh":0}])";
  std::string gltf = test::QuadGltf();
  gltf.replace(gltf.find(R"("nodes":[{"mesh":0}])"), std::string(R"("nodes":[{"mesh":0}])").size(), nodes);
  Write("deep.gltf", gltf);
  const test::CliResult r =
      RunCapped("render '" + Path("deep.gltf") + "' --width 16 --height 16 --out '" + Path("o.png") + "'");
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

TEST_F(Limits, RenderTargetSizesBeyondTheEdramLimitAreRefused) {
  const test::CliResult r = RunCapped("render hangar --width 100000 --out '" + Path("o.png") + "'");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("--width"), std::string::npos) << r.err;
  EXPECT_TRUE(Files().empty());
}

// Options that the frame or compare would refuse are refused before the first-use light-map bake of a
// built-in scene (about a minute): the empty --lightmap-cache stays empty, and the error comes at once.
TEST_F(Limits, FrameSizeAndCompareFolderAreCheckedBeforeAFirstUseBake) {
  std::filesystem::create_directory(Path("cache"));
  std::filesystem::create_directory(Path("foreign"));
  Write("foreign/mine.txt", "not compare's");
  const std::string cache = " --lightmap-cache '" + Path("cache") + "'";
  for (const std::string& command : {std::string("render"), std::string("compare")}) {
    ExpectOneLineNaming(RunCapped(command + " hangar --width 8192 --height 8192 --msaa 4" + cache),
                        {"xenoscope " + command + ": ", "--width, --height, --msaa", "8192x8192",
                         "more than the frame's limit of 33554432"});
  }
  ExpectOneLineNaming(RunCapped("compare hangar --out '" + Path("none/out") + "'" + cache),
                      {"xenoscope compare: ", Path("none/out"), "no folder"});
  ExpectOneLineNaming(RunCapped("compare hangar --out '" + Path("foreign") + "'" + cache),
                      {"xenoscope compare: ", Path("foreign"), "--force"});
  EXPECT_TRUE(Files("cache").empty());
  EXPECT_EQ(Files(), (std::vector<std::string>{"cache", "foreign"}));
}

}  // namespace
}  // namespace xs::cli
