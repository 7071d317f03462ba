// Image I/O over OpenImageIO: exact PNG 8-bit and EXR float round trips, memory reads, channel expansion,
// one-line errors that name the file, and atomic writes that leave nothing behind on failure.
#include "core/image_io.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <vector>

#include "core/atomic_file.h"

namespace xs::core {
namespace {

namespace fs = std::filesystem;

class ImageIoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("xs_image_io_" + std::to_string(::getpid()) + "_" + std::string(info->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string PathOf(const std::string& name) const { return (dir_ / name).string(); }

  // Nothing but `expected` names in the folder: no temporaries, no partial files.
  void ExpectFolderHolds(const std::vector<std::string>& expected) const {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir_)) names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    std::vector<std::string> sorted = expected;
    std::sort(sorted.begin(), sorted.end());
    EXPECT_EQ(names, sorted);
  }

  fs::path dir_;
};

std::vector<uint8_t> ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<uint8_t>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void WriteBytes(const std::string& path, const std::vector<uint8_t>& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

ImageRgba8 Gradient8(int width, int height) {
  ImageRgba8 image{width, height, {}};
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      image.pixels.push_back(static_cast<uint8_t>(x * 255 / (width - 1)));
      image.pixels.push_back(static_cast<uint8_t>(y * 255 / (height - 1)));
      image.pixels.push_back(static_cast<uint8_t>((x * 7 + y * 13) & 0xFF));
      image.pixels.push_back(static_cast<uint8_t>(255 - x * 10));
    }
  }
  return image;
}

ImageRgba32f GradientF(int width, int height) {
  ImageRgba32f image{width, height, {}};
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      image.pixels.push_back(static_cast<float>(x) / 3.0f);      // not representable in half
      image.pixels.push_back(-static_cast<float>(y) * 1.0e-7f);  // tiny, negative
      image.pixels.push_back(std::ldexp(1.0f + static_cast<float>(x) / 1024.0f, 40));  // beyond half range
      image.pixels.push_back(static_cast<float>(x + y) * 0.125f);
    }
  }
  return image;
}

TEST_F(ImageIoTest, Png8RoundTripIsExact) {
  const ImageRgba8 image = Gradient8(7, 5);
  const std::string path = PathOf("gradient.png");
  ASSERT_TRUE(WriteImagePng8(path, image).has_value());

  const Expected<ImageRgba8> codes = ReadImageRgba8(path);
  ASSERT_TRUE(codes.has_value()) << codes.error().message;
  EXPECT_EQ(codes->width, 7);
  EXPECT_EQ(codes->height, 5);
  EXPECT_EQ(codes->pixels, image.pixels);

  const Expected<ImageRgba32f> values = ReadImage(path);
  ASSERT_TRUE(values.has_value()) << values.error().message;
  ASSERT_EQ(values->pixels.size(), image.pixels.size());
  for (std::size_t i = 0; i < image.pixels.size(); ++i) {
    EXPECT_EQ(values->pixels[i], static_cast<float>(image.pixels[i]) / 255.0f) << "value " << i;
  }
  ExpectFolderHolds({"gradient.png"});
}

TEST_F(ImageIoTest, ExrFloatRoundTripIsExact) {
  const ImageRgba32f image = GradientF(6, 4);
  const std::string path = PathOf("gradient.exr");
  const Status written = WriteImageExr(path, image, ExrPixelType::kFloat);
  ASSERT_TRUE(written.has_value()) << written.error().message;
  const Expected<ImageRgba32f> read = ReadImage(path);
  ASSERT_TRUE(read.has_value()) << read.error().message;
  EXPECT_EQ(read->width, 6);
  EXPECT_EQ(read->height, 4);
  EXPECT_EQ(read->pixels, image.pixels);
}

TEST_F(ImageIoTest, ExrHalfRoundTripKeepsRepresentableValues) {
  ImageRgba32f image{4, 2, {}};
  for (int i = 0; i < 4 * 2 * 4; ++i) image.pixels.push_back(static_cast<float>(i - 9) / 64.0f);
  image.pixels[5] = 65504.0f;  // largest finite half
  const std::string path = PathOf("half.exr");
  ASSERT_TRUE(WriteImageExr(path, image, ExrPixelType::kHalf).has_value());
  const Expected<ImageRgba32f> read = ReadImage(path);
  ASSERT_TRUE(read.has_value()) << read.error().message;
  EXPECT_EQ(read->pixels, image.pixels);
}

TEST_F(ImageIoTest, ExrHalfRoundsToNearest) {
  ImageRgba32f image{1, 1, {1.0f + 1.0f / 4096.0f, 1.0f / 3.0f, 1.0e6f, 1.0f}};
  const std::string path = PathOf("rounded.exr");
  ASSERT_TRUE(WriteImageExr(path, image, ExrPixelType::kHalf).has_value());
  const Expected<ImageRgba32f> read = ReadImage(path);
  ASSERT_TRUE(read.has_value()) << read.error().message;
  EXPECT_EQ(read->pixels[0], 1.0f);             // halfway between 1 and 1 + 2^-10: ties to even
  EXPECT_EQ(read->pixels[1], 0.333251953125f);  // nearest half to 1/3
  EXPECT_TRUE(std::isinf(read->pixels[2]));     // overflow
}

TEST_F(ImageIoTest, ReadsDwabCompressedExr) {
  // Written with OIIO directly: our writer only produces lossless ZIP.
  constexpr int kWidth = 32;
  constexpr int kHeight = 16;
  std::vector<float> values;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      values.push_back(static_cast<float>(x) / kWidth);
      values.push_back(static_cast<float>(y) / kHeight * 4.0f);
      values.push_back(0.5f);
    }
  }
  const std::string path = PathOf("dwab.exr");
  {
    OIIO::ImageSpec spec(kWidth, kHeight, 3, OIIO::TypeDesc::HALF);
    spec.attribute("compression", "dwab");
    std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create(path);
    ASSERT_TRUE(out && out->open(path, spec) && out->write_image(OIIO::TypeDesc::FLOAT, values.data()) &&
                out->close());
  }
  const Expected<ImageRgba32f> read = ReadImage(path);
  ASSERT_TRUE(read.has_value()) << read.error().message;
  ASSERT_EQ(read->pixels.size(), std::size_t{kWidth * kHeight * 4});
  for (std::size_t i = 0; i < std::size_t{kWidth * kHeight}; ++i) {
    for (std::size_t c = 0; c < 3; ++c) {
      EXPECT_NEAR(read->pixels[i * 4 + c], values[i * 3 + c], 0.02f + 0.01f * values[i * 3 + c]) << i;
    }
    EXPECT_EQ(read->pixels[i * 4 + 3], 1.0f);  // no alpha channel: opaque
  }
}

TEST_F(ImageIoTest, ReadsFromMemory) {
  const ImageRgba8 image = Gradient8(3, 3);
  const std::string path = PathOf("memory.png");
  ASSERT_TRUE(WriteImagePng8(path, image).has_value());
  const std::vector<uint8_t> bytes = ReadBytes(path);
  const Expected<ImageRgba32f> read = ReadImageFromMemory(bytes, "memory.png");
  ASSERT_TRUE(read.has_value()) << read.error().message;
  ASSERT_EQ(read->pixels.size(), image.pixels.size());
  for (std::size_t i = 0; i < image.pixels.size(); ++i) {
    EXPECT_EQ(read->pixels[i], static_cast<float>(image.pixels[i]) / 255.0f);
  }
  const Expected<ImageRgba32f> garbage = ReadImageFromMemory(std::vector<uint8_t>{1, 2, 3, 4}, "junk.png");
  ASSERT_FALSE(garbage.has_value());
  EXPECT_NE(garbage.error().message.find("'junk.png'"), std::string::npos) << garbage.error().message;
}

TEST_F(ImageIoTest, GreyPngExpandsToRgbWithOpaqueAlpha) {
  // 3x1 8-bit greyscale PNG with codes 0, 51, 255 (written by hand: IHDR colour type 0).
  const std::vector<uint8_t> grey_png = {
      0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48,
      0x44, 0x52, 0x00, 0x00, 0x00, 0x03, 0x00, 0x00, 0x00, 0x01, 0x08, 0x00, 0x00, 0x00,
      0x00, 0x3e, 0x8b, 0x4b, 0x68, 0x00, 0x00, 0x00, 0x0c, 0x49, 0x44, 0x41, 0x54, 0x78,
      0x9c, 0x63, 0x60, 0x30, 0xfe, 0x0f, 0x00, 0x01, 0x69, 0x01, 0x33, 0xc4, 0xef, 0x2b,
      0xf0, 0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82};
  const std::string path = PathOf("grey.png");
  WriteBytes(path, grey_png);
  const Expected<ImageRgba8> read = ReadImageRgba8(path);
  ASSERT_TRUE(read.has_value()) << read.error().message;
  EXPECT_EQ(read->pixels, (std::vector<uint8_t>{0, 0, 0, 255, 51, 51, 51, 255, 255, 255, 255, 255}));
}

TEST_F(ImageIoTest, MissingFileIsAnErrorNamingIt) {
  const std::string path = PathOf("absent.png");
  const Expected<ImageRgba32f> read = ReadImage(path);
  ASSERT_FALSE(read.has_value());
  EXPECT_EQ(read.error().message, "cannot read '" + path + "': no such file");
  const Expected<ImageRgba8> read8 = ReadImageRgba8(path);
  ASSERT_FALSE(read8.has_value());
  EXPECT_NE(read8.error().message.find(path), std::string::npos);
}

TEST_F(ImageIoTest, CorruptFilesAreErrorsNamingThem) {
  for (const std::string name : {"corrupt.png", "corrupt.exr", "corrupt.hdr", "corrupt.jpg"}) {
    const std::string path = PathOf(name);
    WriteBytes(path, {'n', 'o', 't', ' ', 'a', 'n', ' ', 'i', 'm', 'a', 'g', 'e', '\n'});
    const Expected<ImageRgba32f> read = ReadImage(path);
    ASSERT_FALSE(read.has_value()) << name;
    EXPECT_EQ(read.error().message.rfind("cannot read '" + path + "': ", 0), 0u) << read.error().message;
    EXPECT_EQ(read.error().message.find('\n'), std::string::npos) << read.error().message;
  }
}

// A truncated EXR (OpenEXR reports by exception). A truncated PNG is refused too, but libpng's longjmp
// out of OIIO's reader leaks a 31-byte string inside OIIO 2.4, which LeakSanitizer would flag in asan runs.
TEST_F(ImageIoTest, TruncatedExrIsAnError) {
  const std::string whole = PathOf("whole.exr");
  ASSERT_TRUE(WriteImageExr(whole, GradientF(16, 16), ExrPixelType::kFloat).has_value());
  std::vector<uint8_t> bytes = ReadBytes(whole);
  bytes.resize(bytes.size() / 2);
  const std::string path = PathOf("truncated.exr");
  WriteBytes(path, bytes);
  const Expected<ImageRgba32f> read = ReadImage(path);
  ASSERT_FALSE(read.has_value());
  EXPECT_EQ(read.error().message.rfind("cannot read '" + path + "': ", 0), 0u) << read.error().message;
  EXPECT_EQ(read.error().message.find('\n'), std::string::npos) << read.error().message;
}

TEST_F(ImageIoTest, Rgba8RefusesOtherBitDepths) {
  const std::string path = PathOf("float.exr");
  ASSERT_TRUE(WriteImageExr(path, GradientF(2, 2), ExrPixelType::kFloat).has_value());
  const Expected<ImageRgba8> read = ReadImageRgba8(path);
  ASSERT_FALSE(read.has_value());
  EXPECT_NE(read.error().message.find("not 8-bit"), std::string::npos) << read.error().message;
}

TEST_F(ImageIoTest, FailedWriteIntoMissingFolderLeavesNothing) {
  const std::string path = PathOf("no/such/folder/out.png");
  const Status png = WriteImagePng8(path, Gradient8(2, 2));
  ASSERT_FALSE(png.has_value());
  EXPECT_EQ(png.error().message.rfind("cannot write '" + path + "': ", 0), 0u) << png.error().message;
  const Status exr = WriteImageExr(PathOf("no/out.exr"), GradientF(2, 2), ExrPixelType::kHalf);
  ASSERT_FALSE(exr.has_value());
  EXPECT_NE(exr.error().message.find("no/out.exr"), std::string::npos);
  ExpectFolderHolds({});
}

TEST_F(ImageIoTest, InvalidImagesAreNotWritten) {
  ImageRgba8 short_buffer = Gradient8(4, 4);
  short_buffer.pixels.pop_back();
  const Status wrong_size = WriteImagePng8(PathOf("short.png"), short_buffer);
  ASSERT_FALSE(wrong_size.has_value());
  EXPECT_NE(wrong_size.error().message.find("short.png"), std::string::npos);
  const Status empty = WriteImageExr(PathOf("empty.exr"), ImageRgba32f{}, ExrPixelType::kFloat);
  ASSERT_FALSE(empty.has_value());
  ExpectFolderHolds({});
}

TEST_F(ImageIoTest, OverwriteReplacesTheWholeFile) {
  const std::string path = PathOf("out.png");
  ASSERT_TRUE(WriteImagePng8(path, Gradient8(32, 32)).has_value());
  ASSERT_TRUE(WriteImagePng8(path, Gradient8(2, 2)).has_value());
  const Expected<ImageRgba8> read = ReadImageRgba8(path);
  ASSERT_TRUE(read.has_value()) << read.error().message;
  EXPECT_EQ(read->width, 2);
  ExpectFolderHolds({"out.png"});
}

TEST_F(ImageIoTest, AtomicWriteOntoADirectoryFailsAndCleansUp) {
  fs::create_directories(dir_ / "taken");
  const std::vector<uint8_t> bytes = {1, 2, 3};
  const Status status = WriteFileAtomically(PathOf("taken"), bytes);
  ASSERT_FALSE(status.has_value());
  EXPECT_NE(status.error().message.find("taken"), std::string::npos);
  ExpectFolderHolds({"taken"});
  EXPECT_EQ(AtomicTemporaryPrefix(PathOf("x.raw")), ".x.raw.tmp-");
}

TEST_F(ImageIoTest, AtomicWriteWritesExactBytes) {
  std::vector<uint8_t> bytes(100000);
  for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<uint8_t>(i * 31u);
  const std::string path = PathOf("data.raw");
  ASSERT_TRUE(WriteFileAtomically(path, bytes).has_value());
  EXPECT_EQ(ReadBytes(path), bytes);
  ASSERT_TRUE(WriteFileAtomically(path, std::vector<uint8_t>{}).has_value());
  EXPECT_TRUE(ReadBytes(path).empty());
  ExpectFolderHolds({"data.raw"});
}

}  // namespace
}  // namespace xs::core
