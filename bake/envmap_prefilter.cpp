// Environment-map prefiltering: see envmap_prefilter.h (docs/evidence/halo3.md §4.4).
#include "bake/envmap_prefilter.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>

#include "core/parallel_for.h"
#include "shaders_cpp/math/cook_torrance.h"
#include "shaders_cpp/math/transcendentals_f64.h"

namespace xs::bake {
namespace {

using shaders::SkyCubeRgb32f;

void Require(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "envmap_prefilter: %s\n", what);
    std::abort();
  }
}

void CheckCube(const SkyCubeRgb32f& cube) {
  Require(cube.face_size_px >= 1, "face size must be >= 1");
  Require(cube.rgb.size() == 6u * cube.face_size_px * cube.face_size_px * 3u, "cube rgb size mismatch");
}

SkyCubeRgb32f EmptyCube(uint32_t size) {
  SkyCubeRgb32f cube;
  cube.face_size_px = size;
  cube.rgb.assign(6u * size * size * 3u, 0.0f);
  return cube;
}

glm::dvec3 Texel(const SkyCubeRgb32f& cube, uint32_t face, uint32_t x, uint32_t y) {
  const size_t at = cube.FaceOffset(face) + (static_cast<size_t>(y) * cube.face_size_px + x) * 3;
  return {cube.rgb[at], cube.rgb[at + 1], cube.rgb[at + 2]};
}

void StoreTexel(SkyCubeRgb32f& cube, uint32_t face, uint32_t x, uint32_t y, const glm::dvec3& v) {
  const size_t at = cube.FaceOffset(face) + (static_cast<size_t>(y) * cube.face_size_px + x) * 3;
  cube.rgb[at] = static_cast<float>(v.x);
  cube.rgb[at + 1] = static_cast<float>(v.y);
  cube.rgb[at + 2] = static_cast<float>(v.z);
}

// d(φ, θ) about +Y.
glm::dvec3 SphericalDirection(double phi, double theta) {
  return {shaders::SinD(phi) * shaders::CosD(theta), shaders::CosD(phi),
          shaders::SinD(phi) * shaders::SinD(theta)};
}

// Runs f(face, x, y) for every texel of an out_size cube, rows in parallel.
template <typename F>
SkyCubeRgb32f ForEachTexel(uint32_t out_size, F&& f) {
  SkyCubeRgb32f out = EmptyCube(out_size);
  const int rows = static_cast<int>(6 * out_size);
  core::ParallelFor(0, rows, [&](int row) {
    const auto face = static_cast<uint32_t>(row) / out_size;
    const auto y = static_cast<uint32_t>(row) % out_size;
    for (uint32_t x = 0; x < out_size; ++x) StoreTexel(out, face, x, y, f(face, x, y));
  });
  return out;
}

}  // namespace

glm::dvec3 SampleCubeBilinear(const SkyCubeRgb32f& cube, const glm::dvec3& direction) {
  const raster::CubeFaceCoord c = raster::SelectCubeFace(
      static_cast<float>(direction.x), static_cast<float>(direction.y), static_cast<float>(direction.z));
  const double ma = std::abs(direction[c.major_axis]);
  if (!(ma > 0.0)) return Texel(cube, 0, cube.face_size_px / 2, cube.face_size_px / 2);
  const double sc = static_cast<double>(c.s_sign) * direction[c.s_axis];
  const double tc = static_cast<double>(c.t_sign) * direction[c.t_axis];
  const double n = cube.face_size_px;
  const double max_t = n - 1.0;
  const double tx = std::clamp((sc / ma + 1.0) * 0.5 * n - 0.5, 0.0, max_t);
  const double ty = std::clamp((tc / ma + 1.0) * 0.5 * n - 0.5, 0.0, max_t);
  const auto x0 = static_cast<uint32_t>(std::floor(tx));
  const auto y0 = static_cast<uint32_t>(std::floor(ty));
  const uint32_t x1 = std::min(x0 + 1, cube.face_size_px - 1);
  const uint32_t y1 = std::min(y0 + 1, cube.face_size_px - 1);
  const double wx = tx - x0, wy = ty - y0;
  const auto face = static_cast<uint32_t>(c.face);
  const glm::dvec3 top = glm::mix(Texel(cube, face, x0, y0), Texel(cube, face, x1, y0), wx);
  const glm::dvec3 bottom = glm::mix(Texel(cube, face, x0, y1), Texel(cube, face, x1, y1), wx);
  return glm::mix(top, bottom, wy);
}

SkyCubeRgb32f BinomialBlurPass(const SkyCubeRgb32f& in, uint32_t out_size, double delta_rad,
                               BinomialPass pass) {
  CheckCube(in);
  Require(out_size >= 1, "output size must be >= 1");
  constexpr double kMaxAzimuthStep = 2.0 * std::numbers::pi / 10.0;
  return ForEachTexel(out_size, [&](uint32_t face, uint32_t x, uint32_t y) {
    const glm::dvec3 d = shaders::CubePixelDirection(static_cast<raster::CubeFace>(face), x, y, out_size);
    const double phi = shaders::AcosD(std::clamp(d.y, -1.0, 1.0));
    const double theta = shaders::Atan2D(d.z, d.x);
    double step = delta_rad;
    if (pass == BinomialPass::kAzimuth) {
      const double s = shaders::SinD(phi);
      step = (s * kMaxAzimuthStep > delta_rad) ? delta_rad / s : kMaxAzimuthStep;
    }
    glm::dvec3 sum(0.0);
    for (int k = 0; k < 11; ++k) {
      const double offset = (k - 5) * step;
      const glm::dvec3 tap = pass == BinomialPass::kPolar ? SphericalDirection(phi + offset, theta)
                                                          : SphericalDirection(phi, theta + offset);
      sum += kBinomialWeights11[static_cast<size_t>(k)] * SampleCubeBilinear(in, tap);
    }
    return sum;
  });
}

SkyCubeRgb32f BinomialBlur(const SkyCubeRgb32f& in, uint32_t out_size, double delta_rad) {
  // The polar pass runs at the input size (no information lost before the second pass), the azimuth pass
  // gathers at the output size.
  const SkyCubeRgb32f polar = BinomialBlurPass(in, in.face_size_px, delta_rad, BinomialPass::kPolar);
  return BinomialBlurPass(polar, out_size, delta_rad, BinomialPass::kAzimuth);
}

double BinomialDeltaForLevel(uint32_t base_size, uint32_t level) {
  const uint32_t size = std::max<uint32_t>(1, level >= 32 ? 0 : base_size >> level);
  return std::numbers::pi / (4.0 * size);
}

namespace {

// Directions and solid angles of every texel of an n-face cube, in storage order.
struct TexelTable {
  std::vector<glm::dvec3> directions;
  std::vector<double> solid_angles;
};

TexelTable MakeTexelTable(uint32_t n) {
  TexelTable table;
  table.directions.reserve(6u * n * n);
  table.solid_angles.reserve(6u * n * n);
  for (uint32_t face = 0; face < 6; ++face) {
    for (uint32_t y = 0; y < n; ++y) {
      for (uint32_t x = 0; x < n; ++x) {
        table.directions.push_back(shaders::CubePixelDirection(static_cast<raster::CubeFace>(face), x, y, n));
        table.solid_angles.push_back(shaders::CubePixelSolidAngleSr(x, y, n));
      }
    }
  }
  return table;
}

glm::dvec3 BeckmannAt(const SkyCubeRgb32f& source, const TexelTable& table, const glm::dvec3& reflect_dir,
                      double m) {
  const glm::dvec3 r = glm::normalize(reflect_dir);
  const auto mf = static_cast<float>(m);
  glm::dvec3 sum(0.0);
  double weight_sum = 0.0;
  for (size_t i = 0; i < table.directions.size(); ++i) {
    const glm::dvec3 h_unnorm = r + table.directions[i];
    const double len = glm::length(h_unnorm);
    if (!(len > 1e-12)) continue;
    const double r_dot_h = glm::dot(r, h_unnorm) / len;
    const double weight =
        static_cast<double>(shaders::BeckmannDistributionHalo(static_cast<float>(r_dot_h), mf)) *
        table.solid_angles[i];
    if (!(weight > 0.0)) continue;
    sum += weight * glm::dvec3(source.rgb[i * 3], source.rgb[i * 3 + 1], source.rgb[i * 3 + 2]);
    weight_sum += weight;
  }
  return weight_sum > 0.0 ? sum / weight_sum : SampleCubeBilinear(source, r);
}

}  // namespace

glm::dvec3 BeckmannPrefilterAt(const SkyCubeRgb32f& source, const glm::dvec3& reflect_dir, double m) {
  CheckCube(source);
  return BeckmannAt(source, MakeTexelTable(source.face_size_px), reflect_dir, m);
}

std::vector<glm::dvec3> BeckmannPrefilterDirections(const SkyCubeRgb32f& source,
                                                    const std::vector<glm::dvec3>& reflect_dirs, double m) {
  CheckCube(source);
  const TexelTable table = MakeTexelTable(source.face_size_px);
  std::vector<glm::dvec3> out(reflect_dirs.size());
  core::ParallelFor(size_t{0}, reflect_dirs.size(),
                    [&](size_t i) { out[i] = BeckmannAt(source, table, reflect_dirs[i], m); });
  return out;
}

SkyCubeRgb32f BeckmannPrefilter(const SkyCubeRgb32f& source, uint32_t out_size, double m) {
  CheckCube(source);
  Require(out_size >= 1, "output size must be >= 1");
  const TexelTable table = MakeTexelTable(source.face_size_px);
  return ForEachTexel(out_size, [&](uint32_t face, uint32_t x, uint32_t y) {
    return BeckmannAt(source, table,
                      shaders::CubePixelDirection(static_cast<raster::CubeFace>(face), x, y, out_size), m);
  });
}

double RoughnessForLevel(uint32_t level, double env_roughness_scale) {
  Require(env_roughness_scale > 0.0, "env_roughness_scale must be > 0");
  return static_cast<double>(level) / (4.0 * env_roughness_scale);
}

EnvmapMipChain PrefilterEnvmap(const SkyCubeRgb32f& source, EnvmapPrefilterMethod method,
                               uint32_t level_count, double env_roughness_scale) {
  CheckCube(source);
  const uint32_t full = raster::FullMipLevelCount(source.face_size_px, source.face_size_px);
  const uint32_t count = level_count == 0 ? full : std::min(level_count, full);
  EnvmapMipChain chain;
  chain.levels.push_back(source);
  for (uint32_t l = 1; l < count; ++l) {
    const uint32_t size = std::max<uint32_t>(1, source.face_size_px >> l);
    if (method == EnvmapPrefilterMethod::kHaloBinomial) {
      chain.levels.push_back(
          BinomialBlur(chain.levels.back(), size, BinomialDeltaForLevel(source.face_size_px, l)));
    } else {
      chain.levels.push_back(BeckmannPrefilter(source, size, RoughnessForLevel(l, env_roughness_scale)));
    }
  }
  return chain;
}

glm::dvec3 CubeEnergy(const SkyCubeRgb32f& cube) {
  CheckCube(cube);
  glm::dvec3 sum(0.0);
  const uint32_t n = cube.face_size_px;
  for (uint32_t face = 0; face < 6; ++face) {
    for (uint32_t y = 0; y < n; ++y) {
      for (uint32_t x = 0; x < n; ++x)
        sum += Texel(cube, face, x, y) * shaders::CubePixelSolidAngleSr(x, y, n);
    }
  }
  return sum;
}

std::array<uint8_t, 4> EncodeRgbm256(const glm::dvec3& rgb) {
  const auto clamp_range = [](double v) { return std::isnan(v) ? 0.0 : std::clamp(v, 0.0, kRgbmRange); };
  const glm::dvec3 c(clamp_range(rgb.x), clamp_range(rgb.y), clamp_range(rgb.z));
  const double peak = std::max({c.x, c.y, c.z});
  const double m_code = std::clamp(std::ceil(peak * 255.0 / kRgbmRange), 1.0, 255.0);
  const double scale = m_code / 255.0 * kRgbmRange;
  const auto code = [&](double v) {
    return static_cast<uint8_t>(std::min(255.0, std::floor(v / scale * 255.0 + 0.5)));
  };
  return {code(c.x), code(c.y), code(c.z), static_cast<uint8_t>(m_code)};
}

glm::dvec3 DecodeRgbm256(const std::array<uint8_t, 4>& rgbm) {
  const double scale = rgbm[3] / 255.0 * kRgbmRange;
  return glm::dvec3(rgbm[0], rgbm[1], rgbm[2]) / 255.0 * scale;
}

namespace {

raster::Texture ChainToTexture(const EnvmapMipChain& chain, bool rgbm) {
  Require(!chain.levels.empty(), "empty chain");
  const raster::TextureFormat format =
      rgbm ? raster::TextureFormat::k_8_8_8_8 : raster::TextureFormat::k_32_32_32_32_FLOAT;
  std::vector<std::vector<raster::TextureLevel>> faces(6);
  for (const SkyCubeRgb32f& level : chain.levels) {
    CheckCube(level);
    const uint32_t n = level.face_size_px;
    for (uint32_t face = 0; face < 6; ++face) {
      raster::TextureLevel out;
      out.width_px = n;
      out.height_px = n;
      if (rgbm) {
        out.bytes.resize(static_cast<size_t>(n) * n * 4);
        for (uint32_t y = 0; y < n; ++y) {
          for (uint32_t x = 0; x < n; ++x) {
            const std::array<uint8_t, 4> code = EncodeRgbm256(Texel(level, face, x, y));
            std::copy(code.begin(), code.end(), out.bytes.begin() + (static_cast<size_t>(y) * n + x) * 4);
          }
        }
      } else {
        std::vector<float> rgba(static_cast<size_t>(n) * n * 4, 1.0f);
        const std::span<const float> src = level.Face(face);
        for (size_t i = 0; i < static_cast<size_t>(n) * n; ++i) {
          for (size_t c = 0; c < 3; ++c) rgba[i * 4 + c] = src[i * 3 + c];
        }
        out.bytes = raster::EncodeLevelF32(format, rgba, n, n);
      }
      faces[face].push_back(std::move(out));
    }
  }
  return raster::MakeCubeFromLevels(format, std::move(faces));
}

}  // namespace

raster::Texture EnvmapChainToTextureF32(const EnvmapMipChain& chain) { return ChainToTexture(chain, false); }
raster::Texture EnvmapChainToTextureRgbm(const EnvmapMipChain& chain) { return ChainToTexture(chain, true); }

EnvmapMipChain DivideEnvmapBySh(const EnvmapMipChain& chain, const shaders::ShRgb9& radiance_sh,
                                double floor_fraction) {
  EnvmapMipChain out = chain;
  const glm::dvec3 dc = radiance_sh[0] * shaders::kShK0;
  const glm::dvec3 floor = glm::max(dc * floor_fraction, glm::dvec3(1e-30));
  for (shaders::SkyCubeRgb32f& level : out.levels) {
    const uint32_t n = level.face_size_px;
    for (uint32_t face = 0; face < 6; ++face)
      for (uint32_t y = 0; y < n; ++y)
        for (uint32_t x = 0; x < n; ++x) {
          const glm::dvec3 d = shaders::CubePixelDirection(static_cast<raster::CubeFace>(face), x, y, n);
          const glm::dvec3 low = glm::max(shaders::ShEvaluate<double>(radiance_sh, d), floor);
          const size_t i = level.FaceOffset(face) + (static_cast<size_t>(y) * n + x) * 3;
          for (int c = 0; c < 3; ++c)
            level.rgb[i + static_cast<size_t>(c)] =
                static_cast<float>(static_cast<double>(level.rgb[i + static_cast<size_t>(c)]) / low[c]);
        }
  }
  return out;
}

}  // namespace xs::bake
