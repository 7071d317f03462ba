#include "bake/lightmap/lightmap_denoise.h"
#include "core/parallel_for.h"
#include "shaders_cpp/math/transcendentals_f64.h"

#include <array>
#include <cmath>
#include <vector>

#include <tbb/task_arena.h>

namespace xs::bake {
namespace {

constexpr double kTaps[5] = {1.0 / 16.0, 1.0 / 4.0, 3.0 / 8.0, 1.0 / 4.0, 1.0 / 16.0};

bool Covered(LightmapTexelState s) {
  return s == LightmapTexelState::kValid || s == LightmapTexelState::kInvalid;
}

// 4-connected islands of covered texels, numbered in scan order of their first texel; -1 elsewhere.
std::vector<int32_t> Islands(const LightmapPageImage& page) {
  const size_t w = page.width, h = page.height;
  std::vector<int32_t> island(w * h, -1);
  std::vector<size_t> stack;
  int32_t next = 0;
  for (size_t start = 0; start < w * h; ++start) {
    if (island[start] >= 0 || !Covered(page.state[start])) continue;
    island[start] = next;
    stack.push_back(start);
    while (!stack.empty()) {
      const size_t at = stack.back();
      stack.pop_back();
      const size_t x = at % w, y = at / w;
      const size_t nb[4] = {x > 0 ? at - 1 : at, x + 1 < w ? at + 1 : at, y > 0 ? at - w : at,
                            y + 1 < h ? at + w : at};
      for (size_t q : nb) {
        if (island[q] >= 0 || !Covered(page.state[q])) continue;
        island[q] = next;
        stack.push_back(q);
      }
    }
    ++next;
  }
  return island;
}

double Luminance(const std::array<std::vector<float>, 27>& sh, size_t at) {
  return 0.2126 * sh[0][at] + 0.7152 * sh[1][at] + 0.0722 * sh[2][at];
}

}  // namespace

void DenoiseLightmapPage(LightmapPageImage& page, double texel_size_m,
                         const LightmapDenoiseSettings& settings, uint32_t threads) {
  const auto w = static_cast<int64_t>(page.width), h = static_cast<int64_t>(page.height);
  if (w == 0 || h == 0 || settings.passes == 0) return;
  const std::vector<int32_t> island = Islands(page);
  const auto valid = [&](size_t at) { return page.state[at] == LightmapTexelState::kValid; };
  const auto position = [&](size_t at) {
    return glm::dvec3(page.position[0][at], page.position[1][at], page.position[2][at]);
  };
  const auto normal = [&](size_t at) {
    return glm::dvec3(page.normal[0][at], page.normal[1][at], page.normal[2][at]);
  };
  const double inv_plane = 1.0 / (settings.plane_sigma_texels * texel_size_m);
  std::array<std::vector<float>, 27> next = page.sh;
  const auto run = [&] {
    for (uint32_t pass = 0; pass < settings.passes; ++pass) {
      const int64_t step = int64_t{1} << pass;
      core::ParallelFor(int64_t{0}, h, [&](int64_t y) {
        for (int64_t x = 0; x < w; ++x) {
          const size_t p = static_cast<size_t>(y * w + x);
          if (!valid(p)) continue;
          const glm::dvec3 xp = position(p), np = normal(p);
          const double yp = Luminance(page.sh, p);
          std::array<double, 27> sum{};
          double total = 0.0;
          for (int j = 0; j < 5; ++j) {
            const int64_t qy = y + (j - 2) * step;
            if (qy < 0 || qy >= h) continue;
            for (int i = 0; i < 5; ++i) {
              const int64_t qx = x + (i - 2) * step;
              if (qx < 0 || qx >= w) continue;
              const size_t q = static_cast<size_t>(qy * w + qx);
              if (!valid(q) || island[q] != island[p]) continue;
              const double c = glm::dot(np, normal(q));
              if (c < settings.normal_min_cos) continue;
              const double d = glm::dot(np, position(q) - xp) * inv_plane;
              const double yq = Luminance(page.sh, q);
              const double mean = 0.5 * (std::fabs(yp) + std::fabs(yq));
              const double r = yp == yq ? 0.0 : (yp - yq) / (settings.range_sigma * mean);
              const double c2 = c * c, c4 = c2 * c2, c8 = c4 * c4, c16 = c8 * c8, c32 = c16 * c16;
              const double weight = kTaps[i] * kTaps[j] * (c32 * c32) * shaders::ExpD(-(d * d) - r * r);
              if (!(weight > 0.0)) continue;
              total += weight;
              for (size_t k = 0; k < 27; ++k) sum[k] += weight * page.sh[k][q];
            }
          }
          for (size_t k = 0; k < 27; ++k) next[k][p] = static_cast<float>(sum[k] / total);
        }
      });
      // `next` now holds the previous round; its non-valid texels equal page.sh's (never written).
      for (size_t k = 0; k < 27; ++k) page.sh[k].swap(next[k]);
    }
  };
  if (threads > 0) {
    tbb::task_arena arena(static_cast<int>(threads));
    arena.execute(run);
  } else {
    run();
  }
}

}  // namespace xs::bake
