#include "bake/lightmap/lightmap_compress.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "bake/dxt/bc3_encoder.h"
#include "shaders_cpp/math/lightmap_decode.h"

namespace xs::bake {
namespace {

const std::vector<float>& Channel(const LightmapPageImage& page, int vector, int c) {
  return vector < 4 ? page.linear[static_cast<size_t>(3 * vector + c)]
                    : page.dominant[static_cast<size_t>(c)];
}

uint8_t Code(double v) { return static_cast<uint8_t>(std::clamp(std::lround(v * 255.0), 0l, 255l)); }

bool Stored(const LightmapPageImage& page, size_t i) {
  return page.state[i] == LightmapTexelState::kValid || page.state[i] == LightmapTexelState::kFilled;
}

}  // namespace

const char* LightmapCompressedVectorName(int vector) {
  static constexpr const char* kNames[kLightmapCompressedVectors] = {"lsh0", "lsh1", "lsh2", "lsh3",
                                                                     "dominant"};
  return kNames[vector];
}

std::string LightmapDdsFileName(size_t page, int vector, bool b) {
  return "lightmap_page" + std::to_string(page) + "_" + LightmapCompressedVectorName(vector) +
         (b ? "_b.dds" : "_a.dds");
}

std::array<float, kLightmapCompressedVectors> LightmapCompressionRanges(const LightmapPageImage& page) {
  std::array<float, kLightmapCompressedVectors> range{};
  const size_t n = static_cast<size_t>(page.width) * page.height;
  for (int k = 0; k < kLightmapCompressedVectors; ++k) {
    float half_max = 0.0f;
    for (size_t i = 0; i < n; ++i) {
      if (!Stored(page, i)) continue;
      for (int c = 0; c < 3; ++c) half_max = std::max(half_max, std::fabs(Channel(page, k, c)[i]) / 2.0f);
    }
    range[static_cast<size_t>(k)] = half_max > 0.0f && std::isfinite(half_max) ? half_max : 1.0f;
  }
  return range;
}

LightmapCompressedPage CompressLightmapPage(const LightmapPageImage& page) {
  LightmapCompressedPage out;
  out.range = LightmapCompressionRanges(page);
  const size_t n = static_cast<size_t>(page.width) * page.height;
  const int w = static_cast<int>(page.width), h = static_cast<int>(page.height);
  for (int k = 0; k < kLightmapCompressedVectors; ++k) {
    std::vector<formats::Rgba8> a(n), b(n);
    const double r = out.range[static_cast<size_t>(k)];
    for (size_t i = 0; i < n; ++i) {
      glm::dvec3 c(0.0);
      if (Stored(page, i))
        c = glm::dvec3(Channel(page, k, 0)[i], Channel(page, k, 1)[i], Channel(page, k, 2)[i]);
      const shaders::LuvwTexelPairT<double> pair = shaders::EncodeLuvw(c, r, true);
      a[i] = {Code(pair.a.r), Code(pair.a.g), Code(pair.a.b), Code(pair.a.a)};
      b[i] = {Code(pair.b.r), Code(pair.b.g), Code(pair.b.b), Code(pair.b.a)};
    }
    for (auto [image, texels] :
         {std::pair{&out.a[static_cast<size_t>(k)], &a}, std::pair{&out.b[static_cast<size_t>(k)], &b}}) {
      image->width_px = page.width;
      image->height_px = page.height;
      image->blocks = EncodeBc3Image(*texels, w, h);
    }
  }
  return out;
}

core::Status WriteCompressedLightmapPages(const std::string& dir, const LightmapResult& result) {
  for (size_t p = 0; p < result.pages.size(); ++p) {
    const LightmapCompressedPage page = CompressLightmapPage(result.pages[p]);
    for (int k = 0; k < kLightmapCompressedVectors; ++k) {
      for (const bool b : {false, true}) {
        const std::string path = (std::filesystem::path(dir) / LightmapDdsFileName(p, k, b)).string();
        const DdsBc3Image& image = b ? page.b[static_cast<size_t>(k)] : page.a[static_cast<size_t>(k)];
        if (core::Status s = WriteDdsBc3(path, image); !s) return s;
      }
    }
  }
  return core::OkStatus();
}

}  // namespace xs::bake
