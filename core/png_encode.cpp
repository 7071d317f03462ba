// 8-bit RGBA PNG encoding over libpng (core/png_encode.h).
#include "core/png_encode.h"

#include <png.h>
#include <zlib.h>

#include <csetjmp>

namespace xs::core {

namespace {

struct Sink {
  std::vector<uint8_t> bytes;
  std::string error;
};

void Append(png_structp png, png_bytep data, png_size_t size) {
  auto* sink = static_cast<Sink*>(png_get_io_ptr(png));
  sink->bytes.insert(sink->bytes.end(), data, data + size);
}

void Flush(png_structp) {}

void OnError(png_structp png, png_const_charp message) {
  auto* sink = static_cast<Sink*>(png_get_error_ptr(png));
  sink->error = message != nullptr ? message : "libpng error";
  png_longjmp(png, 1);
}

void OnWarning(png_structp, png_const_charp) {}

// Everything libpng may longjmp out of lives in this function, which owns no object with a destructor.
bool Encode(Sink& sink, const ImageRgba8& image, png_bytep* rows) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &sink, OnError, OnWarning);
  if (png == nullptr) {
    sink.error = "out of memory";
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    sink.error = "out of memory";
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_set_write_fn(png, &sink, Append, Flush);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width), static_cast<png_uint_32>(image.height), 8,
               PNG_COLOR_TYPE_RGB_ALPHA, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_set_oFFs(png, info, 0, 0, PNG_OFFSET_PIXEL);
  // OpenImageIO's zlib settings (libpng alone would pick Z_FILTERED for filtered rows: other bytes).
  png_set_compression_level(png, 6);
  png_set_compression_strategy(png, Z_DEFAULT_STRATEGY);
  png_write_info(png, info);
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

Expected<std::vector<uint8_t>> EncodePng8(const std::string& path, const ImageRgba8& image) {
  std::vector<png_bytep> rows(static_cast<std::size_t>(image.height));
  const std::size_t stride = static_cast<std::size_t>(image.width) * 4u;
  for (std::size_t y = 0; y < rows.size(); ++y)
    rows[y] = const_cast<png_bytep>(image.pixels.data() + y * stride);  // libpng only reads them
  Sink sink;
  if (!Encode(sink, image, rows.data())) {
    for (char& c : sink.error)
      if (c == '\n' || c == '\r') c = ' ';
    return MakeError("cannot write '" + path + "': " + sink.error);
  }
  return std::move(sink.bytes);
}

}  // namespace xs::core
