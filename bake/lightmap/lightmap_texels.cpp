#include "bake/lightmap/lightmap_texels.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <tbb/parallel_for.h>

#include "bake/embree_occlusion.h"
#include "shaders_cpp/math/transcendentals_f64.h"

namespace xs::bake {
namespace {

double Cross2(const glm::dvec2& a, const glm::dvec2& b) { return a.x * b.y - a.y * b.x; }

// Barycentrics of p in (a, b, c) (signed area normalised: any winding).
glm::dvec3 Barycentric(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c, const glm::dvec2& p) {
  const double area = Cross2(b - a, c - a);
  const double w1 = Cross2(p - a, c - a) / area;
  const double w2 = Cross2(b - a, p - a) / area;
  return {1.0 - w1 - w2, w1, w2};
}

// The point of the triangle nearest p, as barycentrics, and its distance.
glm::dvec3 NearestBarycentric(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c,
                              const glm::dvec2& p, double& distance) {
  const glm::dvec3 inside = Barycentric(a, b, c, p);
  if (inside.x >= 0.0 && inside.y >= 0.0 && inside.z >= 0.0) {
    distance = 0.0;
    return inside;
  }
  const glm::dvec2 v[3] = {a, b, c};
  distance = std::numeric_limits<double>::infinity();
  glm::dvec3 best(1.0, 0.0, 0.0);
  for (int e = 0; e < 3; ++e) {
    const glm::dvec2 p0 = v[e], p1 = v[(e + 1) % 3];
    const glm::dvec2 d = p1 - p0;
    const double len2 = glm::dot(d, d);
    const double s = len2 > 0.0 ? std::clamp(glm::dot(p - p0, d) / len2, 0.0, 1.0) : 0.0;
    const double dist = glm::length(p0 + s * d - p);
    if (dist < distance) {
      distance = dist;
      best = glm::dvec3(0.0);
      best[e] = 1.0 - s;
      best[(e + 1) % 3] = s;
    }
  }
  return best;
}

// Does the unit square at (x, y) overlap the triangle with positive area? (Separating axes.)
bool SquareOverlaps(const glm::dvec2 v[3], double x, double y) {
  const glm::dvec2 box[4] = {{x, y}, {x + 1, y}, {x, y + 1}, {x + 1, y + 1}};
  for (int e = 0; e < 3; ++e) {
    const glm::dvec2 d = v[(e + 1) % 3] - v[e];
    const glm::dvec2 axis(-d.y, d.x);
    double tmin = std::numeric_limits<double>::infinity(), tmax = -tmin;
    for (int k = 0; k < 3; ++k) {
      tmin = std::min(tmin, glm::dot(axis, v[k]));
      tmax = std::max(tmax, glm::dot(axis, v[k]));
    }
    double bmin = std::numeric_limits<double>::infinity(), bmax = -bmin;
    for (const glm::dvec2& q : box) {
      bmin = std::min(bmin, glm::dot(axis, q));
      bmax = std::max(bmax, glm::dot(axis, q));
    }
    if (bmax <= tmin || bmin >= tmax) return false;
  }
  return true;
}

double SrgbDecode(double code) {
  const double c = code / 255.0;
  return c <= 0.04045 ? c / 12.92 : shaders::PowD((c + 0.055) / 1.055, 2.4);
}

int Wrap(int i, int n, scenes::GltfWrap mode) {
  if (mode == scenes::GltfWrap::kClampToEdge) return std::clamp(i, 0, n - 1);
  if (mode == scenes::GltfWrap::kMirroredRepeat) {
    const int period = 2 * n;
    int k = ((i % period) + period) % period;
    return k < n ? k : period - 1 - k;
  }
  return ((i % n) + n) % n;
}

// Nearest texel of an sRGB texture at uv, decoded; white when absent.
glm::dvec3 SampleSrgb(const scenes::Scene& scene, const scenes::SceneTextureRef& ref,
                      const glm::dvec2& uv_in) {
  if (!ref.present() || static_cast<size_t>(ref.image) >= scene.images.size()) return glm::dvec3(1.0);
  const core::ImageRgba8& image = scene.images[static_cast<size_t>(ref.image)].pixels;
  if (image.width <= 0 || image.height <= 0) return glm::dvec3(1.0);
  const glm::vec3 t = scenes::UvTransformMatrix(ref.transform) * glm::vec3(glm::vec2(uv_in), 1.0f);
  scenes::GltfWrap ws = scenes::GltfWrap::kRepeat, wt = scenes::GltfWrap::kRepeat;
  if (ref.sampler >= 0 && static_cast<size_t>(ref.sampler) < scene.samplers.size()) {
    ws = scene.samplers[static_cast<size_t>(ref.sampler)].wrap_s;
    wt = scene.samplers[static_cast<size_t>(ref.sampler)].wrap_t;
  }
  const int x = Wrap(static_cast<int>(std::floor(double{t.x} * image.width)), image.width, ws);
  const int y = Wrap(static_cast<int>(std::floor(double{t.y} * image.height)), image.height, wt);
  const size_t i = (static_cast<size_t>(y) * static_cast<size_t>(image.width) + static_cast<size_t>(x)) * 4;
  return {SrgbDecode(image.pixels[i]), SrgbDecode(image.pixels[i + 1]), SrgbDecode(image.pixels[i + 2])};
}

struct Claim {
  int kind = 0;  // 0 none, 1 conservative, 2 centre inside
  double distance = 0.0;
  uint32_t mesh = 0, triangle = 0;
  glm::dvec3 bary{0.0};
};

glm::dvec2 Texcoord(const scenes::MeshInstance& mesh, int set, uint32_t t, const glm::dvec3& b) {
  const std::vector<glm::vec2>& uv = set == 1 ? mesh.texcoords1 : mesh.texcoords0;
  if (uv.size() != mesh.positions.size()) return glm::dvec2(0.0);
  return b.x * glm::dvec2(uv[mesh.indices[3 * t]]) + b.y * glm::dvec2(uv[mesh.indices[3 * t + 1]]) +
         b.z * glm::dvec2(uv[mesh.indices[3 * t + 2]]);
}

// Nearest hit of the 8 tangent rays: 0 none, 1 front (or double-sided), 2 back face; its direction and t.
int NearestTangentHit(const LightmapTracer& tracer, const LightmapSurfaces& s, const glm::dvec3& p,
                      const glm::dvec3& ng, double length, glm::dvec3& direction, double& t) {
  const OrthonormalFrame frame = FrameAbout(ng);
  const glm::dvec3 origin = p + ng * tracer.Epsilon();
  int result = 0;
  t = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 8; ++k) {
    const double angle = k * std::numbers::pi / 4.0;
    const glm::dvec3 d = shaders::CosD(angle) * frame.t1 + shaders::SinD(angle) * frame.t2;
    const LightmapHit hit = tracer.Intersect(origin, d, length);
    if (!hit.hit || hit.t >= t) continue;
    t = hit.t;
    direction = d;
    result = (!hit.front && !s.mesh_double_sided[hit.mesh]) ? 2 : 1;
  }
  return result;
}

}  // namespace

LightmapSurfaces RasterizeLightmapTexels(const scenes::Scene& scene, const LightmapLayout& layout,
                                         const LightmapTracer& tracer, const LightmapOptions& options) {
  LightmapSurfaces s;
  for (const scenes::MeshInstance& mesh : scene.meshes) {
    const scenes::SceneMaterial& mat = scene.materials[static_cast<size_t>(mesh.material)];
    s.mesh_albedo.push_back(glm::vec3(mat.base_color_factor) * (1.0f - mat.metallic_factor));
    s.mesh_emission.push_back(mat.emissive_factor * mat.emissive_strength);
    s.mesh_double_sided.push_back(mat.double_sided);
  }
  std::vector<std::vector<Claim>> claims(layout.pages.size());
  for (size_t p = 0; p < layout.pages.size(); ++p)
    claims[p].resize(static_cast<size_t>(layout.pages[p].width) * layout.pages[p].height);
  for (size_t m = 0; m < scene.meshes.size(); ++m) {
    const LightmapMeshLayout& ml = layout.meshes[m];
    if (!ml.lightmapped) continue;
    for (size_t t = 0; t < ml.triangle_chart.size(); ++t) {
      if (ml.triangle_chart[t] < 0) continue;
      const LightmapChartRect& rect = ml.charts[static_cast<size_t>(ml.triangle_chart[t])];
      const glm::dvec2 v[3] = {ml.corner_px[3 * t], ml.corner_px[3 * t + 1], ml.corner_px[3 * t + 2]};
      if (!(std::abs(Cross2(v[1] - v[0], v[2] - v[0])) > 1e-12)) continue;
      const glm::dvec2 lo = glm::min(v[0], glm::min(v[1], v[2])), hi = glm::max(v[0], glm::max(v[1], v[2]));
      const uint32_t width = layout.pages[rect.page].width;
      const auto x0 = static_cast<uint32_t>(std::max(0.0, std::floor(lo.x)));
      const auto y0 = static_cast<uint32_t>(std::max(0.0, std::floor(lo.y)));
      const auto x1 = std::min(rect.x1, static_cast<uint32_t>(std::ceil(hi.x)));
      const auto y1 = std::min(rect.y1, static_cast<uint32_t>(std::ceil(hi.y)));
      for (uint32_t y = y0; y < y1; ++y) {
        for (uint32_t x = x0; x < x1; ++x) {
          const glm::dvec2 centre(x + 0.5, y + 0.5);
          double distance = 0.0;
          const glm::dvec3 bary = NearestBarycentric(v[0], v[1], v[2], centre, distance);
          const int kind = distance == 0.0 ? 2 : (SquareOverlaps(v, x, y) ? 1 : 0);
          if (kind == 0) continue;
          Claim& c = claims[rect.page][static_cast<size_t>(y) * width + x];
          if (kind < c.kind || (kind == c.kind && distance >= c.distance)) continue;
          c = Claim{kind, distance, static_cast<uint32_t>(m), static_cast<uint32_t>(t), bary};
        }
      }
    }
  }
  // Texels in page, row, column order.
  s.pages.resize(layout.pages.size());
  for (size_t p = 0; p < layout.pages.size(); ++p) {
    LightmapPageTexels& page = s.pages[p];
    page.width = layout.pages[p].width;
    page.height = layout.pages[p].height;
    page.texel.assign(claims[p].size(), -1);
    page.surface.assign(claims[p].size(), LightmapPageTexels::Surface{});
    for (uint32_t y = 0; y < page.height; ++y) {
      for (uint32_t x = 0; x < page.width; ++x) {
        const Claim& c = claims[p][static_cast<size_t>(y) * page.width + x];
        if (c.kind == 0) continue;
        page.texel[static_cast<size_t>(y) * page.width + x] = static_cast<int32_t>(s.texels.size());
        LightmapTexel texel;
        texel.page = static_cast<uint32_t>(p);
        texel.x = x;
        texel.y = y;
        texel.mesh = c.mesh;
        texel.triangle = c.triangle;
        const scenes::MeshInstance& mesh = scene.meshes[c.mesh];
        const uint32_t* idx = &mesh.indices[3 * c.triangle];
        const glm::dvec3 a(mesh.positions[idx[0]]), b(mesh.positions[idx[1]]), cc(mesh.positions[idx[2]]);
        texel.position = c.bary.x * a + c.bary.y * b + c.bary.z * cc;
        texel.geometric_normal = glm::normalize(glm::cross(b - a, cc - a));
        glm::dvec3 n = texel.geometric_normal;
        if (mesh.normals.size() == mesh.positions.size()) {
          const glm::dvec3 sum = c.bary.x * glm::dvec3(mesh.normals[idx[0]]) +
                                 c.bary.y * glm::dvec3(mesh.normals[idx[1]]) +
                                 c.bary.z * glm::dvec3(mesh.normals[idx[2]]);
          const double length = glm::length(sum);
          if (length > 1e-12 && glm::dot(sum, texel.geometric_normal) > 0.0) n = sum / length;
        }
        texel.normal = n;
        texel.state = LightmapTexelState::kValid;
        s.texels.push_back(texel);
      }
    }
  }
  // Footprint material and unocclude, per texel (independent: any thread order).
  const double half_texel_m = 0.45 / options.texels_per_meter;
  std::vector<uint8_t> moved(s.texels.size(), 0);
  tbb::parallel_for(size_t{0}, s.texels.size(), [&](size_t i) {
    LightmapTexel& texel = s.texels[i];
    const scenes::MeshInstance& mesh = scene.meshes[texel.mesh];
    const scenes::SceneMaterial& mat = scene.materials[static_cast<size_t>(mesh.material)];
    const LightmapMeshLayout& ml = layout.meshes[texel.mesh];
    const glm::dvec2 v[3] = {ml.corner_px[3 * texel.triangle], ml.corner_px[3 * texel.triangle + 1],
                             ml.corner_px[3 * texel.triangle + 2]};
    glm::dvec3 albedo(0.0), emission(0.0);
    for (int j = 0; j < 4; ++j) {
      for (int k = 0; k < 4; ++k) {
        double distance = 0.0;
        const glm::dvec3 b = NearestBarycentric(
            v[0], v[1], v[2], glm::dvec2(texel.x + (k + 0.5) / 4.0, texel.y + (j + 0.5) / 4.0), distance);
        glm::dvec3 colour(1.0);
        if (mesh.colors.size() == mesh.positions.size()) {
          const uint32_t* idx = &mesh.indices[3 * texel.triangle];
          colour = b.x * glm::dvec3(mesh.colors[idx[0]]) + b.y * glm::dvec3(mesh.colors[idx[1]]) +
                   b.z * glm::dvec3(mesh.colors[idx[2]]);
        }
        albedo += colour * SampleSrgb(scene, mat.base_color_texture,
                                      Texcoord(mesh, mat.base_color_texture.texcoord, texel.triangle, b));
        emission += SampleSrgb(scene, mat.emissive_texture,
                               Texcoord(mesh, mat.emissive_texture.texcoord, texel.triangle, b));
      }
    }
    const size_t at = static_cast<size_t>(texel.y) * s.pages[texel.page].width + texel.x;
    s.pages[texel.page].surface[at].albedo = glm::vec3(albedo / 16.0) * s.mesh_albedo[texel.mesh];
    s.pages[texel.page].surface[at].emission = glm::vec3(emission / 16.0) * s.mesh_emission[texel.mesh];

    glm::dvec3 direction(0.0);
    double t = 0.0;
    if (NearestTangentHit(tracer, s, texel.position, texel.geometric_normal, half_texel_m, direction, t) ==
        2) {
      moved[i] = 1;
      texel.position += direction * (t + 4.0 * tracer.Epsilon());
      if (NearestTangentHit(tracer, s, texel.position, texel.geometric_normal, half_texel_m, direction, t) ==
          2)
        texel.state = LightmapTexelState::kInvalid;
    }
  });
  for (uint8_t m : moved) s.unocclude_rays += m ? 16 : 8;
  return s;
}

void LightmapSurfaceAt(const LightmapLayout& layout, const LightmapSurfaces& surfaces, uint32_t mesh,
                       uint32_t triangle, double b1, double b2, glm::dvec3& albedo, glm::dvec3& emission) {
  const LightmapMeshLayout& ml = layout.meshes[mesh];
  albedo = glm::dvec3(surfaces.mesh_albedo[mesh]);
  emission = glm::dvec3(surfaces.mesh_emission[mesh]);
  if (!ml.lightmapped || ml.triangle_chart[triangle] < 0) return;
  const LightmapChartRect& rect = ml.charts[static_cast<size_t>(ml.triangle_chart[triangle])];
  const glm::dvec2 p = (1.0 - b1 - b2) * ml.corner_px[3 * triangle] + b1 * ml.corner_px[3 * triangle + 1] +
                       b2 * ml.corner_px[3 * triangle + 2];
  const auto x = static_cast<uint32_t>(std::clamp(std::floor(p.x), double(rect.x0), double(rect.x1 - 1)));
  const auto y = static_cast<uint32_t>(std::clamp(std::floor(p.y), double(rect.y0), double(rect.y1 - 1)));
  const LightmapPageTexels& page = surfaces.pages[rect.page];
  const size_t at = static_cast<size_t>(y) * page.width + x;
  if (page.texel[at] < 0) return;
  albedo = glm::dvec3(page.surface[at].albedo);
  emission = glm::dvec3(page.surface[at].emission);
}

}  // namespace xs::bake
