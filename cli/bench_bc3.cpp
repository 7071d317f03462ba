#include "cli/bench_bc3.h"

#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>

#include "bake/dxt/bc3_encoder.h"
#include "bake/dxt/references/reference_encoders.h"
#include "cli/cli_common.h"
#include "core/image_io.h"

namespace xs::cli {
namespace {

struct BenchImage {
  std::string name;
  int width = 0, height = 0;
  std::vector<formats::Rgba8> texels;
};

// Smooth, low-contrast, slowly varying colour with a soft shadow edge: what a light-map page looks like.
BenchImage LightmapLikeImage() {
  BenchImage image{"builtin_lightmap_512", 512, 512, {}};
  image.texels.resize(512 * 512);
  for (int y = 0; y < 512; ++y) {
    for (int x = 0; x < 512; ++x) {
      const double u = x / 511.0, v = y / 511.0;
      const double shadow = 1.0 / (1.0 + std::exp(-(u - 0.3 - 0.2 * v) * 40.0));
      const auto code = [](double c) {
        return static_cast<uint8_t>(std::lround(std::clamp(c, 0.0, 1.0) * 255));
      };
      image.texels[static_cast<std::size_t>(y) * 512 + x] = {
          code(0.2 + 0.6 * shadow * (0.8 + 0.2 * std::sin(3 * v))), code(0.25 + 0.5 * shadow * (1 - 0.3 * u)),
          code(0.3 + 0.3 * shadow + 0.1 * v), code(0.5 + 0.4 * std::sin(2 * u + v))};
    }
  }
  return image;
}

double Psnr(const std::vector<formats::Rgba8>& a, const std::vector<formats::Rgba8>& b, bool alpha) {
  double sum = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (alpha) {
      sum += (a[i].a - b[i].a) * (a[i].a - b[i].a);
    } else {
      sum += (a[i].r - b[i].r) * (a[i].r - b[i].r) + (a[i].g - b[i].g) * (a[i].g - b[i].g) +
             (a[i].b - b[i].b) * (a[i].b - b[i].b);
    }
  }
  const double mse = sum / (static_cast<double>(a.size()) * (alpha ? 1 : 3));
  return mse == 0 ? 99.0 : 10.0 * std::log10(255.0 * 255.0 / mse);
}

double Now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

int RunBc3BenchCase(const Bc3BenchOptions& options) {
  std::vector<BenchImage> images;
  if (options.image_paths.empty()) images.push_back(LightmapLikeImage());
  for (const std::string& path : options.image_paths) {
    const auto read = core::ReadImageRgba8(path);
    if (!read) {
      PrintError("bench", read.error().message);
      return kExitBadInput;
    }
    BenchImage image{std::filesystem::path(path).filename().string(), read->width, read->height, {}};
    image.texels.resize(static_cast<std::size_t>(read->width) * read->height);
    for (std::size_t i = 0; i < image.texels.size(); ++i) {
      image.texels[i] = {read->pixels[4 * i], read->pixels[4 * i + 1], read->pixels[4 * i + 2],
                         read->pixels[4 * i + 3]};
    }
    images.push_back(std::move(image));
  }
  using Encoder = std::function<std::vector<uint8_t>(const BenchImage&)>;
  struct Entry {
    std::string name;
    int threads;
    Encoder encode;
  };
  const std::vector<Entry> encoders = {
      {"xenoscope", options.threads,
       [&](const BenchImage& im) {
         std::vector<uint8_t> out;
         tbb::task_arena(std::max(1, options.threads)).execute([&] {
           out = bake::EncodeBc3Image(im.texels, im.width, im.height);
         });
         return out;
       }},
      {"xenoscope", 1,
       [](const BenchImage& im) {
         std::vector<uint8_t> out;
         tbb::task_arena(1).execute([&] { out = bake::EncodeBc3Image(im.texels, im.width, im.height); });
         return out;
       }},
      {"libsquish_cluster_fit", 1,
       [](const BenchImage& im) {
         return bake::EncodeBc3ImageSquishClusterFit(im.texels, im.width, im.height);
       }},
      {"stb_dxt_highqual", 1,
       [](const BenchImage& im) {
         return bake::EncodeBc3ImageStbHighQuality(im.texels, im.width, im.height);
       }},
  };
  for (const BenchImage& image : images) {
    for (const Entry& encoder : encoders) {
      std::vector<uint8_t> blocks = encoder.encode(image);  // warm-up, and the blocks judged
      std::vector<double> values;
      for (int r = 0; r < options.reps; ++r) {
        const double t0 = Now();
        unsigned n = 0;
        do {
          blocks = encoder.encode(image);
          ++n;
        } while (Now() - t0 < options.seconds);
        values.push_back(static_cast<double>(image.texels.size()) * n / (Now() - t0) / 1e6);
      }
      std::sort(values.begin(), values.end());
      const auto decoded = bake::DecodeBc3Image(blocks, image.width, image.height);
      std::printf(
          "case=bc3_encode encoder=%s image=%s value=%.3f unit=Mpix/s threads=%d psnr_rgb=%.3f "
          "psnr_alpha=%.3f\n",
          encoder.name.c_str(), image.name.c_str(), values[values.size() / 2], encoder.threads,
          Psnr(image.texels, decoded, false), Psnr(image.texels, decoded, true));
      std::fflush(stdout);
    }
  }
  return 0;
}

}  // namespace xs::cli
