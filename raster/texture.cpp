// Texture checks and builders (texture.h); sampling is texture_sample.cpp.
#include "raster/texture.h"

#include <cstdio>
#include <cstdlib>
#include <utility>

#include "raster/texture_check.h"
#include "xenos_formats/hardware_unknowns.h"

namespace xs::raster {

namespace {

using texture_detail::Check;

uint32_t MipSize(uint32_t size, uint32_t level) {
  const uint32_t s = level < 32u ? size >> level : 0u;
  return s == 0u ? 1u : s;
}

void StoreLe16(std::vector<uint8_t>& out, std::size_t at, uint32_t v) {
  out[at] = static_cast<uint8_t>(v);
  out[at + 1] = static_cast<uint8_t>(v >> 8);
}
void StoreLe32(std::vector<uint8_t>& out, std::size_t at, uint32_t v) {
  StoreLe16(out, at, v & 0xFFFFu);
  StoreLe16(out, at + 2, v >> 16);
}

}  // namespace

uint32_t FullMipLevelCount(uint32_t width_px, uint32_t height_px) {
  uint32_t size = width_px > height_px ? width_px : height_px;
  uint32_t count = 1;
  while (size > 1u) {
    size >>= 1;
    ++count;
  }
  return count;
}

uint64_t LevelSizeBytes(TextureFormat format, uint32_t width_px, uint32_t height_px) {
  const TextureFormatLayout layout = TextureLayout(format);
  const uint64_t b = layout.block_size_px;
  return ((width_px + b - 1) / b) * ((height_px + b - 1) / b) * layout.bytes_per_block;
}

void CheckTexture(const Texture& texture) {
  const uint64_t face_count = texture.dimension == TextureDimension::kCube ? 6u : 1u;
  Check(texture.faces.size() == face_count, "face count matches the dimension", texture.faces.size(),
        face_count);
  Check(texture.exp_adjust >= -32 && texture.exp_adjust <= 31, "exp_adjust in [-32, 31]",
        static_cast<uint64_t>(static_cast<int64_t>(texture.exp_adjust)), 31);
  Check(!texture.faces[0].empty(), "at least one level");
  const uint32_t w = texture.faces[0][0].width_px, h = texture.faces[0][0].height_px;
  Check(w >= 1 && h >= 1, "base level is at least 1 x 1", w, h);
  if (texture.dimension == TextureDimension::kCube) Check(w == h, "cube faces are square", w, h);
  const uint32_t levels = static_cast<uint32_t>(texture.faces[0].size());
  Check(levels <= FullMipLevelCount(w, h), "level count <= full chain", levels, FullMipLevelCount(w, h));
  for (const auto& face : texture.faces) {
    Check(face.size() == levels, "every face has the same level count", face.size(), levels);
    for (uint32_t l = 0; l < levels; ++l) {
      const TextureLevel& level = face[l];
      Check(level.width_px == MipSize(w, l), "level width = max(1, w >> l)", level.width_px, MipSize(w, l));
      Check(level.height_px == MipSize(h, l), "level height = max(1, h >> l)", level.height_px,
            MipSize(h, l));
      const uint64_t bytes = LevelSizeBytes(texture.format, level.width_px, level.height_px);
      Check(level.bytes.size() == bytes, "level byte count", level.bytes.size(), bytes);
    }
  }
}

// --- Builders
// --------------------------------------------------------------------------------------------------

namespace {

// The 2x2 box downsample shared by both builders: output texel (x, y) combines source texels (2x, 2y),
// (2x+1, 2y), (2x, 2y+1), (2x+1, 2y+1) of each channel, with the last row or column reused at odd sizes.
template <typename T, typename Combine>
std::vector<T> BoxDownsample(std::span<const T> rgba, uint32_t width_px, uint32_t height_px, const char* what,
                             Combine combine) {
  Check(rgba.size() == uint64_t{width_px} * height_px * 4u, what, rgba.size(),
        uint64_t{width_px} * height_px * 4u);
  const uint32_t w = MipSize(width_px, 1), h = MipSize(height_px, 1);
  std::vector<T> out(std::size_t{w} * h * 4u);
  for (uint32_t y = 0; y < h; ++y) {
    for (uint32_t x = 0; x < w; ++x) {
      const uint32_t x0 = 2 * x < width_px ? 2 * x : width_px - 1,
                     x1 = 2 * x + 1 < width_px ? 2 * x + 1 : width_px - 1;
      const uint32_t y0 = 2 * y < height_px ? 2 * y : height_px - 1,
                     y1 = 2 * y + 1 < height_px ? 2 * y + 1 : height_px - 1;
      for (uint32_t c = 0; c < 4; ++c) {
        const auto at = [&](uint32_t sx, uint32_t sy) {
          return rgba[(std::size_t{sy} * width_px + sx) * 4 + c];
        };
        out[(std::size_t{y} * w + x) * 4 + c] = combine(at(x0, y0), at(x1, y0), at(x0, y1), at(x1, y1));
      }
    }
  }
  return out;
}

}  // namespace

std::vector<uint8_t> BoxDownsampleRgba8(std::span<const uint8_t> rgba8, uint32_t width_px,
                                        uint32_t height_px) {
  return BoxDownsample(
      rgba8, width_px, height_px, "RGBA8 size", [](uint8_t a, uint8_t b, uint8_t c, uint8_t d) {
        return static_cast<uint8_t>((uint32_t{a} + uint32_t{b} + uint32_t{c} + uint32_t{d} + 2u) >>
                                    2);  // round half up
      });
}

std::vector<float> BoxDownsampleF32(std::span<const float> rgba, uint32_t width_px, uint32_t height_px) {
  return BoxDownsample(rgba, width_px, height_px, "RGBA f32 size", [](float a, float b, float c, float d) {
    return ((a + b) + (c + d)) * 0.25f;  // this order of binary32 operations, always
  });
}

std::vector<uint8_t> EncodeLevelF32(TextureFormat format, std::span<const float> rgba, uint32_t width_px,
                                    uint32_t height_px) {
  const TextureFormatLayout layout = TextureLayout(format);
  Check(!layout.Compressed(), "EncodeLevelF32 needs an uncompressed format", static_cast<uint64_t>(format));
  const uint64_t texels = uint64_t{width_px} * height_px;
  Check(rgba.size() == texels * 4u, "RGBA f32 size", rgba.size(), texels * 4u);
  std::vector<uint8_t> out(LevelSizeBytes(format, width_px, height_px));
  const formats::XenosUnknowns unknowns;
  for (std::size_t i = 0; i < texels; ++i) {
    const float* p = &rgba[i * 4];
    const std::size_t at = i * layout.bytes_per_block;
    const auto unorm = [](float v, int bits) { return formats::EncodeUnormF32MulAddTrunc(v, bits); };
    const auto half = [&](float v) {
      return formats::XenosHalf::Encode(v, unknowns.fp16_range, unknowns.fp16_rounding).Bits();
    };
    switch (format) {
      case TextureFormat::k_8:
        out[at] = static_cast<uint8_t>(unorm(p[0], 8));
        break;
      case TextureFormat::k_8_8:
        for (int c = 0; c < 2; ++c) out[at + c] = static_cast<uint8_t>(unorm(p[c], 8));
        break;
      case TextureFormat::k_8_8_8_8:
        for (int c = 0; c < 4; ++c) out[at + c] = static_cast<uint8_t>(unorm(p[c], 8));
        break;
      case TextureFormat::k_2_10_10_10:
        StoreLe32(
            out, at,
            unorm(p[0], 10) | (unorm(p[1], 10) << 10) | (unorm(p[2], 10) << 20) | (unorm(p[3], 2) << 30));
        break;
      case TextureFormat::k_2_10_10_10_FLOAT: {
        const auto f7e3 = [](float v) { return formats::Float7e3::EncodeXeniaShiftThenRne(v).Bits(); };
        StoreLe32(out, at, f7e3(p[0]) | (f7e3(p[1]) << 10) | (f7e3(p[2]) << 20) | (unorm(p[3], 2) << 30));
        break;
      }
      case TextureFormat::k_16_16_FLOAT:
        for (int c = 0; c < 2; ++c) StoreLe16(out, at + 2 * c, half(p[c]));
        break;
      case TextureFormat::k_16_16_16_16_FLOAT:
        for (int c = 0; c < 4; ++c) StoreLe16(out, at + 2 * c, half(p[c]));
        break;
      case TextureFormat::k_32_FLOAT:
        StoreLe32(out, at, formats::F32Bits(p[0]));
        break;
      case TextureFormat::k_32_32_32_32_FLOAT:
        for (int c = 0; c < 4; ++c) StoreLe32(out, at + 4 * c, formats::F32Bits(p[c]));
        break;
      default:
        break;  // compressed: rejected above
    }
  }
  return out;
}

Texture MakeTexture2DFromRgba8(std::span<const uint8_t> rgba8, uint32_t width_px, uint32_t height_px,
                               bool mips) {
  Texture texture;
  texture.format = TextureFormat::k_8_8_8_8;
  std::vector<TextureLevel> levels;
  std::vector<uint8_t> current(rgba8.begin(), rgba8.end());
  const uint32_t count = mips ? FullMipLevelCount(width_px, height_px) : 1u;
  for (uint32_t l = 0; l < count; ++l) {
    const uint32_t w = MipSize(width_px, l), h = MipSize(height_px, l);
    std::vector<uint8_t> next = l + 1 < count ? BoxDownsampleRgba8(current, w, h) : std::vector<uint8_t>{};
    levels.push_back({w, h, std::move(current)});
    current = std::move(next);
  }
  texture.faces.push_back(std::move(levels));
  CheckTexture(texture);
  return texture;
}

namespace {
std::vector<TextureLevel> ChainFromF32(TextureFormat format, std::span<const float> rgba, uint32_t width_px,
                                       uint32_t height_px, bool mips) {
  std::vector<TextureLevel> levels;
  std::vector<float> current(rgba.begin(), rgba.end());
  const uint32_t count = mips ? FullMipLevelCount(width_px, height_px) : 1u;
  for (uint32_t l = 0; l < count; ++l) {
    const uint32_t w = MipSize(width_px, l), h = MipSize(height_px, l);
    levels.push_back({w, h, EncodeLevelF32(format, current, w, h)});
    if (l + 1 < count) current = BoxDownsampleF32(current, w, h);
  }
  return levels;
}
}  // namespace

Texture MakeTexture2DFromF32(TextureFormat format, std::span<const float> rgba, uint32_t width_px,
                             uint32_t height_px, bool mips) {
  Texture texture;
  texture.format = format;
  texture.faces.push_back(ChainFromF32(format, rgba, width_px, height_px, mips));
  CheckTexture(texture);
  return texture;
}

Texture MakeCubeFromF32(TextureFormat format, const std::array<std::span<const float>, 6>& faces_rgba,
                        uint32_t size_px, bool mips) {
  Texture texture;
  texture.format = format;
  texture.dimension = TextureDimension::kCube;
  for (const auto& face : faces_rgba)
    texture.faces.push_back(ChainFromF32(format, face, size_px, size_px, mips));
  CheckTexture(texture);
  return texture;
}

Texture MakeTexture2DFromLevels(TextureFormat format, std::vector<TextureLevel> levels) {
  Texture texture;
  texture.format = format;
  texture.faces.push_back(std::move(levels));
  CheckTexture(texture);
  return texture;
}

Texture MakeCubeFromLevels(TextureFormat format, std::vector<std::vector<TextureLevel>> faces) {
  Texture texture;
  texture.format = format;
  texture.dimension = TextureDimension::kCube;
  texture.faces = std::move(faces);
  CheckTexture(texture);
  return texture;
}

}  // namespace xs::raster
