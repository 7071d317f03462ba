// DDS files: our reader returns exactly the blocks we wrote, bad files are refused with one line naming
// them, and OpenImageIO (an independent reader) opens the files as 4-channel images of the right size whose
// pixels are our decode within one code (its DDS decoder rounds the palette differently from the Xenos rule;
// a measured fact, not a spec).
#include "bake/dxt/dds_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <OpenImageIO/imagebuf.h>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "bake/dxt/bc3_encoder.h"
#include "tests/bake/dxt/bc3_test_images.h"

namespace xs::bake {
namespace {

std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("xs_dds_" + std::to_string(getpid()) + "_" + name))
      .string();
}

TEST(DdsFile, RoundTripsTheBlocks) {
  const auto image = test::MakeBc3TestImage(test::Bc3TestPattern::kRandom, 13, 9, 4);
  const DdsBc3Image dds{13, 9, EncodeBc3Image(image, 13, 9)};
  const auto bytes = EncodeDdsBc3(dds);
  ASSERT_EQ(bytes.size(), kDdsHeaderBytes + 4u * 3u * 16u);
  EXPECT_EQ(std::string(bytes.begin(), bytes.begin() + 4), "DDS ");
  EXPECT_EQ(std::string(bytes.begin() + 84, bytes.begin() + 88), "DXT5");
  const auto back = DecodeDdsBc3(bytes, "mem");
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(back->width_px, 13u);
  EXPECT_EQ(back->height_px, 9u);
  EXPECT_EQ(back->blocks, dds.blocks);
}

TEST(DdsFile, RefusesBadFilesWithOneLine) {
  const DdsBc3Image dds{8, 8, std::vector<uint8_t>(4 * 16, 0)};
  auto bytes = EncodeDdsBc3(dds);
  auto truncated = bytes;
  truncated.resize(bytes.size() - 1);
  const auto t = DecodeDdsBc3(truncated, "t.dds");
  ASSERT_FALSE(t);
  EXPECT_NE(t.error().message.find("'t.dds': truncated"), std::string::npos) << t.error().message;
  auto dxt1 = bytes;
  dxt1[87] = '1';
  EXPECT_FALSE(DecodeDdsBc3(dxt1, "x"));
  auto huge = bytes;
  huge[14] = 0x10;  // height 0x100008
  EXPECT_FALSE(DecodeDdsBc3(huge, "x"));
  EXPECT_FALSE(DecodeDdsBc3(std::vector<uint8_t>(10, 0), "x"));
  const auto missing = ReadDdsBc3(TempPath("missing.dds"));
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().message.find('\n'), std::string::npos);
}

TEST(DdsFile, OpenImageIoReadsItWithinOneCodeOfOurDecode) {
  const int w = 24, h = 16;
  const auto image = test::MakeBc3TestImage(test::Bc3TestPattern::kRandom, w, h, 5);
  const DdsBc3Image dds{w, h, EncodeBc3Image(image, w, h)};
  const std::string path = TempPath("oiio.dds");
  ASSERT_TRUE(WriteDdsBc3(path, dds));
  OIIO::ImageBuf buf(path);
  ASSERT_TRUE(buf.read(0, 0, true, OIIO::TypeDesc::UINT8)) << buf.geterror();
  ASSERT_EQ(buf.spec().width, w);
  ASSERT_EQ(buf.spec().height, h);
  ASSERT_EQ(buf.nchannels(), 4);
  std::vector<uint8_t> pixels(static_cast<std::size_t>(w * h * 4));
  ASSERT_TRUE(buf.get_pixels(buf.roi(), OIIO::TypeDesc::UINT8, pixels.data()));
  const auto ours = DecodeBc3Image(dds.blocks, w, h);
  int differing = 0;
  for (int i = 0; i < w * h; ++i) {
    const int c[4] = {ours[i].r, ours[i].g, ours[i].b, ours[i].a};
    for (int k = 0; k < 4; ++k) {
      EXPECT_LE(std::abs(c[k] - pixels[static_cast<std::size_t>(4 * i + k)]), 1)
          << "pixel " << i << " channel " << k;
      differing += c[k] != pixels[static_cast<std::size_t>(4 * i + k)] ? 1 : 0;
    }
  }
  std::printf("OpenImageIO vs the Xenos decode: %d of %d channel values differ by 1\n", differing, w * h * 4);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace xs::bake
