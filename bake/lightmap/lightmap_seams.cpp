#include "bake/lightmap/lightmap_seams.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <map>

#include "bake/lightmap/lightmap_bake.h"

namespace xs::bake {
namespace {

using PositionBits = std::array<uint32_t, 3>;

PositionBits Bits(const glm::vec3& p) {
  return {std::bit_cast<uint32_t>(p.x), std::bit_cast<uint32_t>(p.y), std::bit_cast<uint32_t>(p.z)};
}

struct EdgeSide {
  uint32_t mesh = 0, triangle = 0;
  glm::dvec2 uv0{0.0}, uv1{0.0};  // page texel coordinates at the lesser and the greater end position
};

}  // namespace

std::vector<std::pair<uint32_t, uint32_t>> FindLightmapSeams(const scenes::Scene& scene,
                                                             const LightmapLayout& layout,
                                                             const LightmapSurfaces& surfaces) {
  std::map<std::pair<PositionBits, PositionBits>, std::vector<EdgeSide>> edges;
  for (size_t m = 0; m < scene.meshes.size(); ++m) {
    const LightmapMeshLayout& ml = layout.meshes[m];
    if (!ml.lightmapped) continue;
    const scenes::MeshInstance& mesh = scene.meshes[m];
    for (size_t t = 0; t < ml.triangle_chart.size(); ++t) {
      if (ml.triangle_chart[t] < 0) continue;
      for (int e = 0; e < 3; ++e) {
        const size_t i = 3 * t + static_cast<size_t>(e), j = 3 * t + static_cast<size_t>((e + 1) % 3);
        PositionBits a = Bits(mesh.positions[mesh.indices[i]]), b = Bits(mesh.positions[mesh.indices[j]]);
        glm::dvec2 ua = ml.corner_px[i], ub = ml.corner_px[j];
        if (b < a) {
          std::swap(a, b);
          std::swap(ua, ub);
        }
        if (a == b) continue;
        edges[{a, b}].push_back({static_cast<uint32_t>(m), static_cast<uint32_t>(t), ua, ub});
      }
    }
  }
  const auto texel_at = [&](const EdgeSide& side, const glm::dvec2& uv) -> int32_t {
    const LightmapMeshLayout& ml = layout.meshes[side.mesh];
    const uint32_t page = ml.charts[static_cast<size_t>(ml.triangle_chart[side.triangle])].page;
    const LightmapPageTexels& pt = surfaces.pages[page];
    const double fx = std::floor(uv.x), fy = std::floor(uv.y);
    if (fx < 0.0 || fy < 0.0 || fx >= pt.width || fy >= pt.height) return -1;
    const int32_t k = pt.texel[static_cast<size_t>(fy) * pt.width + static_cast<size_t>(fx)];
    if (k < 0 || surfaces.texels[static_cast<size_t>(k)].state != LightmapTexelState::kValid) return -1;
    return k;
  };
  std::vector<std::pair<uint32_t, uint32_t>> pairs;
  for (const auto& [key, sides] : edges) {
    for (size_t p = 0; p < sides.size(); ++p) {
      for (size_t q = p + 1; q < sides.size(); ++q) {
        const EdgeSide& a = sides[p];
        const EdgeSide& b = sides[q];
        const int32_t chart_a = layout.meshes[a.mesh].triangle_chart[a.triangle];
        const int32_t chart_b = layout.meshes[b.mesh].triangle_chart[b.triangle];
        if (a.mesh == b.mesh && chart_a == chart_b && a.uv0 == b.uv0 && a.uv1 == b.uv1) continue;
        const double length = std::max(glm::length(a.uv1 - a.uv0), glm::length(b.uv1 - b.uv0));
        const int n = std::max(2, static_cast<int>(std::ceil(2.0 * length)));
        for (int k = 0; k < n; ++k) {
          const double t = (k + 0.5) / n;
          const int32_t ta = texel_at(a, a.uv0 + (a.uv1 - a.uv0) * t);
          const int32_t tb = texel_at(b, b.uv0 + (b.uv1 - b.uv0) * t);
          if (ta < 0 || tb < 0 || ta == tb) continue;
          const LightmapTexel& xa = surfaces.texels[static_cast<size_t>(ta)];
          const LightmapTexel& xb = surfaces.texels[static_cast<size_t>(tb)];
          if (glm::dot(xa.normal, xb.normal) < 0.9) continue;
          pairs.emplace_back(static_cast<uint32_t>(std::min(ta, tb)),
                             static_cast<uint32_t>(std::max(ta, tb)));
        }
      }
    }
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  return pairs;
}

void BlendLightmapSeams(std::vector<LightmapPageImage>& pages,
                        const std::vector<std::pair<uint32_t, uint32_t>>& pairs,
                        const std::vector<uint32_t>& page_of, const std::vector<size_t>& at_of) {
  if (pairs.empty()) return;
  // Partners per texel in pair order; the texels of some pair, ascending.
  std::map<uint32_t, std::vector<uint32_t>> partners;
  for (const auto& [a, b] : pairs) {
    partners[a].push_back(b);
    partners[b].push_back(a);
  }
  const auto value = [&](uint32_t k, size_t c) { return pages[page_of[k]].sh[c][at_of[k]]; };
  std::vector<std::array<float, 27>> next(partners.size());
  for (uint32_t round = 0; round < kLightmapSeamRounds; ++round) {
    size_t i = 0;
    for (const auto& [k, with] : partners) {
      for (size_t c = 0; c < 27; ++c) {
        double sum = value(k, c);
        for (uint32_t q : with) sum += value(q, c);
        next[i][c] = static_cast<float>(sum / static_cast<double>(with.size() + 1));
      }
      ++i;
    }
    i = 0;
    for (const auto& [k, with] : partners) {
      for (size_t c = 0; c < 27; ++c) pages[page_of[k]].sh[c][at_of[k]] = next[i][c];
      ++i;
    }
  }
}

}  // namespace xs::bake
