// Area-specular table bake (docs/evidence/halo3.md §4.2). See area_specular_tables.h for the quadrature.
#include "bake/area_specular_tables.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <vector>

#include "core/parallel_for.h"
#include "shaders_cpp/math/cook_torrance.h"
#include "shaders_cpp/math/transcendentals_f64.h"

namespace xs::bake {

namespace sh = xs::shaders;

AreaSpecularEntry IntegrateAreaSpecularEntry(double m, double sin_theta_v,
                                             const AreaSpecularQuadrature& quadrature) {
  AreaSpecularEntry out;
  const double pi = std::numbers::pi;
  const double sv = sin_theta_v;
  const double cv = std::sqrt(std::max(0.0, 1.0 - sv * sv));
  if (!(cv > 0.0) || !(m > 0.0) || quadrature.u_count <= 0 || quadrature.phi_count <= 0) return out;
  const glm::dvec3 v(sv, 0.0, cv);
  const double m2 = m * m;
  const double du = 1.0 / quadrature.u_count;
  const double dphi = 2.0 * pi / quadrature.phi_count;
  // Integrand prefactor 2/(π N·V) times the cell area du·dφ.
  const double scale = 2.0 / (pi * cv) * du * dphi;
  // cos φ and sin φ of the azimuth midpoints, the same for every s-row: computed once (the same calls on the
  // same arguments, so the same bits as computing them inside the row loop).
  std::vector<double> cos_phi(static_cast<std::size_t>(quadrature.phi_count));
  std::vector<double> sin_phi(static_cast<std::size_t>(quadrature.phi_count));
  for (int b = 0; b < quadrature.phi_count; ++b) {
    const double phi = (b + 0.5) * dphi;
    cos_phi[static_cast<std::size_t>(b)] = shaders::CosD(phi);
    sin_phi[static_cast<std::size_t>(b)] = shaders::SinD(phi);
  }
  for (int a = 0; a < quadrature.u_count; ++a) {
    // u = 1 − (1 − s)³: s is the grid variable; du = 3 (1 − s)² ds.
    const double one_minus_s = 1.0 - (a + 0.5) * du;
    const double jacobian = 3.0 * one_minus_s * one_minus_s;
    const double tan2 = -3.0 * m2 * shaders::LogD(one_minus_s);
    const double cos_h = 1.0 / std::sqrt(1.0 + tan2);
    const double sin_h = std::sqrt(tan2) * cos_h;
    sh::ShCoefficients9 row_c{}, row_d{};
    for (int b = 0; b < quadrature.phi_count; ++b) {
      const glm::dvec3 h(sin_h * cos_phi[static_cast<std::size_t>(b)],
                         sin_h * sin_phi[static_cast<std::size_t>(b)], cos_h);
      const double v_dot_h = glm::dot(v, h);
      if (!(v_dot_h > 0.0)) continue;
      const glm::dvec3 l = (2.0 * v_dot_h) * h - v;
      if (!(l.z > 0.0)) continue;
      const double g =
          static_cast<double>(sh::CookTorranceGeometry(static_cast<float>(cos_h), static_cast<float>(cv),
                                                       static_cast<float>(l.z), static_cast<float>(v_dot_h)));
      const double w = g * v_dot_h / cos_h;
      const double one_minus = 1.0 - v_dot_h;
      const double schlick = (one_minus * one_minus) * (one_minus * one_minus) * one_minus;
      const sh::ShCoefficients9 y = sh::ShBasis9(l);
      for (std::size_t i = 0; i < 9; ++i) {
        row_c[i] += w * y[i];
        row_d[i] += (w * schlick) * y[i];
      }
    }
    for (std::size_t i = 0; i < 9; ++i) {
      out.c[i] += jacobian * row_c[i];
      out.d[i] += jacobian * row_d[i];
    }
  }
  for (std::size_t i = 0; i < 9; ++i) {
    out.c[i] *= scale;
    out.d[i] *= scale;
  }
  return out;
}

sh::AreaSpecularTables BakeAreaSpecularTables(const AreaSpecularTableResolution& resolution,
                                              const AreaSpecularQuadrature& quadrature) {
  if (resolution.view_count <= 0 || resolution.roughness_count <= 0) {
    std::fprintf(stderr, "xenoscope: internal error: area-specular table resolution %d x %d\n",
                 resolution.view_count, resolution.roughness_count);
    std::abort();
  }
  sh::AreaSpecularTables tables;
  tables.view_count = resolution.view_count;
  tables.roughness_count = resolution.roughness_count;
  tables.texels.assign(static_cast<std::size_t>(tables.view_count) *
                           static_cast<std::size_t>(tables.roughness_count) *
                           static_cast<std::size_t>(sh::kAreaSpecularFloatsPerTexel),
                       0.0f);
  const int count = tables.view_count * tables.roughness_count;
  // Each texel is one serial integral written to its own slot: the result is independent of scheduling.
  core::ParallelFor(0, count, [&](int k) {
    const int i = k % tables.view_count;
    const int j = k / tables.view_count;
    const double m = std::max(tables.Roughness(j), static_cast<double>(sh::kBeckmannMinRoughness));
    const AreaSpecularEntry entry = IntegrateAreaSpecularEntry(m, tables.ViewSinTheta(i), quadrature);
    float* texel = tables.Texel(i, j);
    for (std::size_t s = 0; s < sh::kAreaSpecularStoredIndices.size(); ++s) {
      const auto index = static_cast<std::size_t>(sh::kAreaSpecularStoredIndices[s]);
      texel[s] = static_cast<float>(entry.c[index]);
      texel[s + sh::kAreaSpecularStoredIndices.size()] =
          static_cast<float>(entry.d[index] * static_cast<double>(sh::kAreaSpecularDStoredScale));
    }
  });
  return tables;
}

std::array<core::ImageRgba32f, 3> AreaSpecularTableImages(const sh::AreaSpecularTables& tables) {
  std::array<core::ImageRgba32f, 3> images;
  if (!tables.Valid()) return images;
  // Floats of a texel: C0 C2 C3 C6 C7 C8 D0 D2 D3 D6 D7 D8 (D ×100).
  constexpr std::array<std::array<int, 4>, 3> kChannels = {{{0, 1, 2, 3}, {6, 7, 8, 9}, {4, 5, 10, 11}}};
  for (std::size_t p = 0; p < 3; ++p) {
    core::ImageRgba32f& image = images[p];
    image.width = tables.view_count;
    image.height = tables.roughness_count;
    image.pixels.resize(static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 4u);
    for (int j = 0; j < tables.roughness_count; ++j)
      for (int i = 0; i < tables.view_count; ++i) {
        const float* texel = tables.Texel(i, j);
        const std::size_t base = (static_cast<std::size_t>(j) * static_cast<std::size_t>(image.width) +
                                  static_cast<std::size_t>(i)) *
                                 4u;
        for (std::size_t c = 0; c < 4; ++c) image.pixels[base + c] = texel[kChannels[p][c]];
      }
  }
  return images;
}

core::Status WriteAreaSpecularTablesExr(const std::string& path_prefix,
                                        const sh::AreaSpecularTables& tables) {
  const std::array<core::ImageRgba32f, 3> images = AreaSpecularTableImages(tables);
  constexpr std::array<const char*, 3> kSuffixes = {"_cc0236.exr", "_dd0236.exr", "_c78d78.exr"};
  for (std::size_t p = 0; p < 3; ++p) {
    core::Status status =
        core::WriteImageExr(path_prefix + kSuffixes[p], images[p], core::ExrPixelType::kFloat);
    if (!status) return status;
  }
  return core::OkStatus();
}

}  // namespace xs::bake
