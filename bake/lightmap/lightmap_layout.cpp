#include "bake/lightmap/lightmap_layout.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <numbers>
#include <string>
#include <utility>

#include "bake/embree_occlusion.h"
#include "shaders_cpp/math/transcendentals_f64.h"

namespace xs::bake {
namespace {

// A chart before packing: its triangles' corners in chart texels, content starting at (gutter, gutter).
struct PendingChart {
  uint32_t mesh = 0;
  uint32_t width = 0, height = 0;
  std::vector<uint32_t> triangles;
  std::vector<glm::dvec2> corners;  // 3 per entry of `triangles`
};

glm::dvec3 Corner(const scenes::MeshInstance& mesh, size_t t, int k) {
  return glm::dvec3(mesh.positions[mesh.indices[3 * t + static_cast<size_t>(k)]]);
}

// Offsets the corners so that their minimum lands on (gutter, gutter) and sizes the rectangle.
void FinishChart(PendingChart& chart, uint32_t gutter) {
  glm::dvec2 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
  for (const glm::dvec2& c : chart.corners) {
    lo = glm::min(lo, c);
    hi = glm::max(hi, c);
  }
  for (glm::dvec2& c : chart.corners) c = c - lo + glm::dvec2(gutter);
  const auto extent = [](double e) { return std::max<uint32_t>(1, static_cast<uint32_t>(std::ceil(e))); };
  chart.width = extent(hi.x - lo.x) + 2 * gutter;
  chart.height = extent(hi.y - lo.y) + 2 * gutter;
}

struct PositionKey {
  uint32_t x, y, z;
  auto operator<=>(const PositionKey&) const = default;
};
PositionKey KeyOf(const glm::vec3& p) {
  PositionKey k{};
  std::memcpy(&k.x, &p.x, 4);
  std::memcpy(&k.y, &p.y, 4);
  std::memcpy(&k.z, &p.z, 4);
  return k;
}

void PlanarCharts(const scenes::MeshInstance& mesh, uint32_t m, double tpm, uint32_t gutter,
                  std::vector<PendingChart>& out, std::vector<int32_t>& local_chart) {
  const size_t triangles = mesh.indices.size() / 3;
  std::map<PositionKey, uint32_t> weld;
  std::vector<uint32_t> welded(mesh.positions.size());
  for (size_t v = 0; v < mesh.positions.size(); ++v) {
    welded[v] = weld.emplace(KeyOf(mesh.positions[v]), static_cast<uint32_t>(weld.size())).first->second;
  }
  std::vector<glm::dvec3> normal(triangles);
  std::vector<bool> usable(triangles);
  std::map<std::pair<uint32_t, uint32_t>, std::vector<uint32_t>> edges;
  for (size_t t = 0; t < triangles; ++t) {
    const glm::dvec3 c =
        glm::cross(Corner(mesh, t, 1) - Corner(mesh, t, 0), Corner(mesh, t, 2) - Corner(mesh, t, 0));
    const double length = glm::length(c);
    usable[t] = length > 1e-12 && std::isfinite(length);
    normal[t] = usable[t] ? c / length : glm::dvec3(0.0);
    if (!usable[t]) continue;
    for (int k = 0; k < 3; ++k) {
      uint32_t a = welded[mesh.indices[3 * t + static_cast<size_t>(k)]];
      uint32_t b = welded[mesh.indices[3 * t + static_cast<size_t>((k + 1) % 3)]];
      if (a > b) std::swap(a, b);
      edges[{a, b}].push_back(static_cast<uint32_t>(t));
    }
  }
  const double min_cos = shaders::CosD(kChartMaxNormalAngleDeg * std::numbers::pi / 180.0);
  local_chart.assign(triangles, -1);
  for (size_t seed = 0; seed < triangles; ++seed) {
    if (!usable[seed] || local_chart[seed] >= 0) continue;
    const auto id = static_cast<int32_t>(out.size());
    PendingChart chart;
    chart.mesh = m;
    const glm::dvec3 axis = normal[seed];
    const OrthonormalFrame frame = FrameAbout(axis);
    std::vector<uint32_t> queue = {static_cast<uint32_t>(seed)};
    local_chart[seed] = id;
    for (size_t q = 0; q < queue.size(); ++q) {
      const uint32_t t = queue[q];
      chart.triangles.push_back(t);
      for (int k = 0; k < 3; ++k) {
        const glm::dvec3 p = Corner(mesh, t, k);
        chart.corners.emplace_back(glm::dot(p, frame.t1) * tpm, glm::dot(p, frame.t2) * tpm);
        uint32_t a = welded[mesh.indices[3 * t + static_cast<size_t>(k)]];
        uint32_t b = welded[mesh.indices[3 * t + static_cast<size_t>((k + 1) % 3)]];
        if (a > b) std::swap(a, b);
        for (uint32_t n : edges[{a, b}]) {
          if (local_chart[n] >= 0 || glm::dot(normal[n], axis) < min_cos) continue;
          local_chart[n] = id;
          queue.push_back(n);
        }
      }
    }
    FinishChart(chart, gutter);
    out.push_back(std::move(chart));
  }
}

core::Expected<PendingChart> Texcoord1Chart(const scenes::MeshInstance& mesh, uint32_t m, double tpm,
                                            uint32_t gutter) {
  PendingChart chart;
  chart.mesh = m;
  double world_area = 0.0, uv_area = 0.0;
  const size_t triangles = mesh.indices.size() / 3;
  for (size_t t = 0; t < triangles; ++t) {
    world_area += 0.5 * glm::length(glm::cross(Corner(mesh, t, 1) - Corner(mesh, t, 0),
                                               Corner(mesh, t, 2) - Corner(mesh, t, 0)));
    const glm::dvec2 a(mesh.texcoords1[mesh.indices[3 * t]]), b(mesh.texcoords1[mesh.indices[3 * t + 1]]),
        c(mesh.texcoords1[mesh.indices[3 * t + 2]]);
    const glm::dvec2 e1 = b - a, e2 = c - a;
    uv_area += 0.5 * std::abs(e1.x * e2.y - e1.y * e2.x);
  }
  if (!(uv_area > 0.0) || !std::isfinite(uv_area))
    return core::MakeError("mesh '" + mesh.name + "': TEXCOORD_1 covers no area");
  const double scale = tpm * std::sqrt(world_area / uv_area);
  for (size_t t = 0; t < triangles; ++t) {
    chart.triangles.push_back(static_cast<uint32_t>(t));
    for (int k = 0; k < 3; ++k)
      chart.corners.push_back(glm::dvec2(mesh.texcoords1[mesh.indices[3 * t + static_cast<size_t>(k)]]) *
                              scale);
  }
  FinishChart(chart, gutter);
  return chart;
}

uint32_t RoundUp4(uint32_t v) { return (v + 3u) & ~3u; }

}  // namespace

bool IsLightmapped(const scenes::Scene& scene, const scenes::MeshInstance& mesh) {
  if (!mesh.is_static || mesh.indices.empty()) return false;
  if (mesh.material < 0 || static_cast<size_t>(mesh.material) >= scene.materials.size()) return false;
  return scene.materials[static_cast<size_t>(mesh.material)].alpha_mode != scenes::AlphaMode::kBlend;
}

core::Expected<LightmapLayout> BuildLightmapLayout(const scenes::Scene& scene,
                                                   const LightmapOptions& options) {
  if (!(options.texels_per_meter > 0.0) || !std::isfinite(options.texels_per_meter))
    return core::MakeError("light-map bake: --texels-per-meter must be positive");
  LightmapLayout layout;
  layout.meshes.resize(scene.meshes.size());
  std::vector<PendingChart> charts;
  std::vector<std::pair<uint32_t, int32_t>> chart_base(scene.meshes.size(), {0, 0});
  for (size_t m = 0; m < scene.meshes.size(); ++m) {
    const scenes::MeshInstance& mesh = scene.meshes[m];
    LightmapMeshLayout& ml = layout.meshes[m];
    ml.lightmapped = IsLightmapped(scene, mesh);
    if (!ml.lightmapped) continue;
    const auto first = static_cast<int32_t>(charts.size());
    ml.from_texcoord1 = mesh.texcoords1.size() == mesh.positions.size() && !mesh.texcoords1.empty();
    if (ml.from_texcoord1) {
      core::Expected<PendingChart> chart =
          Texcoord1Chart(mesh, static_cast<uint32_t>(m), options.texels_per_meter, options.gutter_px);
      if (!chart) return core::MakeError(chart.error().message);
      charts.push_back(std::move(chart.value()));
      ml.triangle_chart.assign(mesh.indices.size() / 3, first);
    } else {
      PlanarCharts(mesh, static_cast<uint32_t>(m), options.texels_per_meter, options.gutter_px, charts,
                   ml.triangle_chart);
    }
    chart_base[m] = {static_cast<uint32_t>(first), 0};
  }
  // Pack.
  const uint32_t cap = options.page_size_cap_px;
  uint64_t total_area = 0;
  uint32_t widest = 0;
  for (const PendingChart& c : charts) {
    if (c.width > cap || c.height > cap) {
      return core::MakeError("mesh '" + scene.meshes[c.mesh].name + "': a chart of " +
                             std::to_string(c.width) + "x" + std::to_string(c.height) +
                             " texels exceeds the page cap " + std::to_string(cap) +
                             "; lower --texels-per-meter");
    }
    total_area += static_cast<uint64_t>(c.width) * c.height;
    widest = std::max(widest, c.width);
  }
  const auto guess = static_cast<uint32_t>(std::ceil(std::sqrt(static_cast<double>(total_area)) * 1.25));
  const uint32_t page_width = std::min(cap, RoundUp4(std::max(widest, guess)));
  std::vector<uint32_t> order(charts.size());
  for (uint32_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) {
    if (charts[a].height != charts[b].height) return charts[a].height > charts[b].height;
    return charts[a].width > charts[b].width;
  });
  std::vector<LightmapChartRect> rects(charts.size());
  uint32_t page = 0, x = 0, y = 0, shelf = 0;
  layout.pages.push_back({page_width, 0});
  for (uint32_t i : order) {
    const PendingChart& c = charts[i];
    if (x + c.width > page_width) {
      y += shelf;
      x = 0;
      shelf = 0;
    }
    if (y + c.height > cap) {
      layout.pages.push_back({page_width, 0});
      ++page;
      x = y = shelf = 0;
    }
    rects[i] = {page, x, y, x + c.width, y + c.height};
    x += c.width;
    shelf = std::max(shelf, c.height);
    layout.pages[page].height = std::max(layout.pages[page].height, RoundUp4(y + c.height));
  }
  if (charts.empty()) layout.pages.clear();
  for (size_t m = 0; m < scene.meshes.size(); ++m) {
    LightmapMeshLayout& ml = layout.meshes[m];
    if (!ml.lightmapped) continue;
    const uint32_t first = chart_base[m].first;
    int32_t count = 0;
    for (int32_t tc : ml.triangle_chart) count = std::max(count, tc + 1 - static_cast<int32_t>(first));
    for (int32_t k = 0; k < count; ++k) ml.charts.push_back(rects[first + static_cast<uint32_t>(k)]);
    ml.corner_px.assign(scene.meshes[m].indices.size(), glm::dvec2(0.0));
    for (int32_t k = 0; k < count; ++k) {
      const PendingChart& c = charts[first + static_cast<uint32_t>(k)];
      const glm::dvec2 origin(ml.charts[static_cast<size_t>(k)].x0, ml.charts[static_cast<size_t>(k)].y0);
      for (size_t j = 0; j < c.triangles.size(); ++j) {
        for (size_t corner = 0; corner < 3; ++corner)
          ml.corner_px[3 * c.triangles[j] + corner] = c.corners[3 * j + corner] + origin;
      }
    }
    for (int32_t& tc : ml.triangle_chart) {
      if (tc >= 0) tc -= static_cast<int32_t>(first);
    }
  }
  return layout;
}

}  // namespace xs::bake
