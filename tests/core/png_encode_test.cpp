// The in-process PNG encoder (core/png_encode.h) writes the same bytes as OpenImageIO 2.4's PNG writer with
// the spec core::WriteImagePng8 gave it before the encoder existed (an independent encoder of the same
// library versions), for sizes from 1x1 to several IDAT chunks and for smooth, random and transparent pixels;
// and what it writes reads back as the same codes.
#include "core/png_encode.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "core/image_io.h"

namespace xs::core {
namespace {

// What core/image_io.cpp did before core/png_encode.h: OIIO's "png" writer into memory.
std::vector<uint8_t> OiioPng(const ImageRgba8& image) {
  OIIO::Filesystem::IOVecOutput memory;
  std::unique_ptr<OIIO::ImageOutput> output = OIIO::ImageOutput::create("png", &memory);
  EXPECT_TRUE(output);
  if (!output) return {};
  OIIO::ImageSpec spec(image.width, image.height, 4, OIIO::TypeDesc::UINT8);
  spec.attribute("oiio:UnassociatedAlpha", 1);
  EXPECT_TRUE(output->open("x.png", spec) &&
              output->write_image(OIIO::TypeDesc::UINT8, image.pixels.data()) && output->close())
      << output->geterror();
  const std::vector<unsigned char>& bytes = memory.buffer();
  return {bytes.begin(), bytes.end()};
}

ImageRgba8 MakeImage(int width, int height, int kind, uint32_t seed) {
  ImageRgba8 image{width, height, std::vector<uint8_t>(static_cast<std::size_t>(width) * height * 4)};
  std::mt19937 random(seed);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      for (int c = 0; c < 4; ++c) {
        uint8_t& v = image.pixels[(static_cast<std::size_t>(y) * width + x) * 4 + c];
        if (kind == 0) v = static_cast<uint8_t>((x * 3 + y * 5 + c * 40) & 255);  // smooth ramps
        if (kind == 1) v = static_cast<uint8_t>(random() & 255);                  // noise
        if (kind == 2)
          v = c == 3 ? static_cast<uint8_t>(x % 2 ? 0 : 255) : static_cast<uint8_t>(random() % 7);
      }
  return image;
}

TEST(PngEncode, SameBytesAsOpenImageIo) {
  struct Case {
    int width, height, kind;
  };
  for (const Case& c : {Case{1, 1, 0}, Case{3, 5, 1}, Case{64, 48, 0}, Case{257, 300, 1}, Case{1152, 640, 0},
                        Case{333, 77, 2}, Case{2, 900, 1}}) {
    const ImageRgba8 image =
        MakeImage(c.width, c.height, c.kind, static_cast<uint32_t>(c.width * 31 + c.height));
    const Expected<std::vector<uint8_t>> ours = EncodePng8("x.png", image);
    ASSERT_TRUE(ours) << ours.error().message;
    const std::vector<uint8_t> theirs = OiioPng(image);
    EXPECT_GT(theirs.size(), 8u);
    EXPECT_EQ(*ours, theirs) << c.width << "x" << c.height << " kind " << c.kind;
  }
}

TEST(PngEncode, ReadsBackAsTheSameCodes) {
  const ImageRgba8 image = MakeImage(70, 33, 1, 7);
  const Expected<std::vector<uint8_t>> bytes = EncodePng8("x.png", image);
  ASSERT_TRUE(bytes) << bytes.error().message;
  const Expected<ImageRgba32f> back = ReadImageFromMemory(*bytes, "x.png");
  ASSERT_TRUE(back) << back.error().message;
  ASSERT_EQ(back->width, 70);
  ASSERT_EQ(back->height, 33);
  for (std::size_t i = 0; i < image.pixels.size(); ++i)
    ASSERT_EQ(back->pixels[i], static_cast<float>(image.pixels[i]) / 255.0f) << i;
}

TEST(PngEncode, LibpngErrorsAreOneLineNamingThePath) {
  // Wider than PNG allows (2^31 − 1): libpng refuses the header; no pixel is touched.
  ImageRgba8 huge{1, 1, {0, 0, 0, 0}};
  huge.width = -5;
  const Expected<std::vector<uint8_t>> result = EncodePng8("out/y.png", huge);
  ASSERT_FALSE(result);
  EXPECT_EQ(result.error().message.rfind("cannot write 'out/y.png': ", 0), 0u) << result.error().message;
  EXPECT_EQ(result.error().message.find('\n'), std::string::npos);
}

}  // namespace
}  // namespace xs::core
