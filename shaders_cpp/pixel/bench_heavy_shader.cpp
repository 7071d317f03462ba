#include "shaders_cpp/pixel/bench_heavy_shader.h"

#include <algorithm>
#include <cmath>

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "shaders_cpp/pixel/bench_heavy_shader.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
#include "hwy/highway.h"
#include "shaders_cpp/lanes/float_lanes-inl.h"

// The constants of the workload, shared by both forms (SH9 of RH01's Grace Cathedral in the order L00, L1-1,
// L10, L11, L2-2, L2-1, L20, L21, L22; rgb).
#ifndef XS_BENCH_HEAVY_CONSTANTS_
#define XS_BENCH_HEAVY_CONSTANTS_
namespace xs::shaders::bench_heavy {
inline constexpr float kSh[9][3] = {
    {0.79f, 0.44f, 0.54f},    {0.39f, 0.35f, 0.60f},    {-0.34f, -0.18f, -0.27f},
    {-0.29f, -0.06f, 0.01f},  {-0.11f, -0.05f, -0.12f}, {-0.26f, -0.22f, -0.47f},
    {-0.16f, -0.09f, -0.15f}, {0.56f, 0.21f, 0.14f},    {0.21f, -0.05f, -0.30f}};
inline constexpr float kPi = 3.14159265f;
inline constexpr float kAlbedo[3] = {0.8f, 0.55f, 0.35f};
inline constexpr float kRough = 0.45f, kMetal = 0.2f;
}  // namespace xs::shaders::bench_heavy
#endif

HWY_BEFORE_NAMESPACE();
namespace xs::shaders::lanes::HWY_NAMESPACE {

// ShadeBenchHeavyScalar's expressions, operation for operation in the same order (constant subexpressions
// are folded in binary32 as the compiler folds them in the scalar form).
void ShadeBenchHeavy(float light_y, float alpha, const raster::PixelInputs& in, raster::PixelOutputs& out) {
  using namespace xs::shaders::bench_heavy;
  const LaneF zero = SplatF(0.0f), one = SplatF(1.0f);
  const LaneF px = LoadF(in.varyings[0][0]), py = LoadF(in.varyings[0][1]), pz = LoadF(in.varyings[0][2]);
  LaneF nx = LoadF(in.varyings[1][0]), ny = LoadF(in.varyings[1][1]), nz = LoadF(in.varyings[1][2]);
  const LaneF n_len = one / Sqrt(nx * nx + ny * ny + nz * nz);
  nx = nx * n_len, ny = ny * n_len, nz = nz * n_len;
  LaneF vx = zero - px, vy = zero - py, vz = SplatF(3.0f) - pz;
  const LaneF v_len = one / Sqrt(vx * vx + vy * vy + vz * vz);
  vx = vx * v_len, vy = vy * v_len, vz = vz * v_len;
  const LaneF lx0 = SplatF(0.8f) - px, ly0 = SplatF(light_y) - py, lz0 = SplatF(1.5f) - pz;
  const LaneF d2 = lx0 * lx0 + ly0 * ly0 + lz0 * lz0;
  const LaneF l_len = one / Sqrt(d2);
  const LaneF lx = lx0 * l_len, ly = ly0 * l_len, lz = lz0 * l_len;
  LaneF hx = lx + vx, hy = ly + vy, hz = lz + vz;
  const LaneF h_len = one / Sqrt(hx * hx + hy * hy + hz * hz);
  hx = hx * h_len, hy = hy * h_len, hz = hz * h_len;
  const LaneF n_dot_l = Max(nx * lx + ny * ly + nz * lz, zero);
  const LaneF n_dot_v = Max(nx * vx + ny * vy + nz * vz, SplatF(1e-4f));
  const LaneF n_dot_h = Max(nx * hx + ny * hy + nz * hz, zero);
  const LaneF v_dot_h = Max(vx * hx + vy * hy + vz * hz, zero);
  const float a = kRough * kRough, a2 = a * a;
  const LaneF dd = n_dot_h * n_dot_h * SplatF(a2 - 1.0f) + one;
  const LaneF d = SplatF(a2) / (SplatF(kPi) * dd * dd);
  const float k = (kRough + 1.0f) * (kRough + 1.0f) * 0.125f;
  const LaneF one_minus_k = SplatF(1.0f - k), k_lanes = SplatF(k);
  const LaneF g =
      (n_dot_l / (n_dot_l * one_minus_k + k_lanes)) * (n_dot_v / (n_dot_v * one_minus_k + k_lanes));
  const LaneF x = one - v_dot_h, x2 = x * x, fc = x2 * x2 * x;
  const LaneF sh_basis[9] = {SplatF(0.282095f),
                             SplatF(0.488603f) * ny,
                             SplatF(0.488603f) * nz,
                             SplatF(0.488603f) * nx,
                             SplatF(1.092548f) * nx * ny,
                             SplatF(1.092548f) * ny * nz,
                             SplatF(0.315392f) * (SplatF(3.0f) * nz * nz - one),
                             SplatF(1.092548f) * nx * nz,
                             SplatF(0.546274f) * (nx * nx - ny * ny)};
  const LaneF dg = d * g;
  const LaneF spec_denominator = SplatF(4.0f) * n_dot_l * n_dot_v + SplatF(1e-4f);
  const LaneF radiance = SplatF(6.0f) / d2;
  for (int c = 0; c < 3; ++c) {
    const float f0 = 0.04f + (kAlbedo[c] - 0.04f) * kMetal;
    const LaneF f = SplatF(f0) + SplatF(1.0f - f0) * fc;
    const LaneF spec = dg * f / spec_denominator;
    const LaneF kd = (one - f) * SplatF(1.0f - kMetal);
    const LaneF kd_albedo = kd * SplatF(kAlbedo[c]);
    const LaneF direct = (kd_albedo * SplatF(1.0f / kPi) + spec) * radiance * n_dot_l;
    LaneF sh = zero;
    for (int i = 0; i < 9; ++i) sh = sh + SplatF(kSh[i][c]) * sh_basis[i];
    const LaneF ambient = kd_albedo * Max(sh, zero);
    LaneF color = ambient + direct;
    color = color / (one + color);
    StoreF(Sqrt(color), out.color[0][c]);
  }
  StoreF(SplatF(alpha), out.color[0][3]);
}

}  // namespace xs::shaders::lanes::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace xs::shaders::lanes {
HWY_EXPORT(ShadeBenchHeavy);
}  // namespace xs::shaders::lanes

namespace xs::shaders {

void ShadeBenchHeavyScalar(const BenchHeavyParams& params, const raster::PixelInputs& in,
                           raster::PixelOutputs& out) {
  using namespace bench_heavy;
  const float light_y = params.light_y;
  for (int lane = 0; lane < raster::kBlockLanes; ++lane) {
    const float px = in.varyings[0][0][lane], py = in.varyings[0][1][lane], pz = in.varyings[0][2][lane];
    float nx = in.varyings[1][0][lane], ny = in.varyings[1][1][lane], nz = in.varyings[1][2][lane];
    const float n_len = 1.0f / std::sqrt(nx * nx + ny * ny + nz * nz);
    nx *= n_len, ny *= n_len, nz *= n_len;
    float vx = 0.0f - px, vy = 0.0f - py, vz = 3.0f - pz;
    const float v_len = 1.0f / std::sqrt(vx * vx + vy * vy + vz * vz);
    vx *= v_len, vy *= v_len, vz *= v_len;
    const float lx0 = 0.8f - px, ly0 = light_y - py, lz0 = 1.5f - pz;
    const float d2 = lx0 * lx0 + ly0 * ly0 + lz0 * lz0;
    const float l_len = 1.0f / std::sqrt(d2);
    const float lx = lx0 * l_len, ly = ly0 * l_len, lz = lz0 * l_len;
    float hx = lx + vx, hy = ly + vy, hz = lz + vz;
    const float h_len = 1.0f / std::sqrt(hx * hx + hy * hy + hz * hz);
    hx *= h_len, hy *= h_len, hz *= h_len;
    const float n_dot_l = std::max(nx * lx + ny * ly + nz * lz, 0.0f);
    const float n_dot_v = std::max(nx * vx + ny * vy + nz * vz, 1e-4f);
    const float n_dot_h = std::max(nx * hx + ny * hy + nz * hz, 0.0f);
    const float v_dot_h = std::max(vx * hx + vy * hy + vz * hz, 0.0f);
    const float a = kRough * kRough, a2 = a * a;
    const float dd = n_dot_h * n_dot_h * (a2 - 1.0f) + 1.0f;
    const float d = a2 / (kPi * dd * dd);
    const float k = (kRough + 1.0f) * (kRough + 1.0f) * 0.125f;
    const float g = (n_dot_l / (n_dot_l * (1.0f - k) + k)) * (n_dot_v / (n_dot_v * (1.0f - k) + k));
    const float x = 1.0f - v_dot_h, x2 = x * x, fc = x2 * x2 * x;
    const float sh_basis[9] = {0.282095f,
                               0.488603f * ny,
                               0.488603f * nz,
                               0.488603f * nx,
                               1.092548f * nx * ny,
                               1.092548f * ny * nz,
                               0.315392f * (3.0f * nz * nz - 1.0f),
                               1.092548f * nx * nz,
                               0.546274f * (nx * nx - ny * ny)};
    for (int c = 0; c < 3; ++c) {
      const float f0 = 0.04f + (kAlbedo[c] - 0.04f) * kMetal;
      const float f = f0 + (1.0f - f0) * fc;
      const float spec = (d * g) * f / (4.0f * n_dot_l * n_dot_v + 1e-4f);
      const float kd = (1.0f - f) * (1.0f - kMetal);
      const float radiance = 6.0f / d2;
      const float direct = (kd * kAlbedo[c] * (1.0f / kPi) + spec) * radiance * n_dot_l;
      float sh = 0.0f;
      for (int i = 0; i < 9; ++i) sh += kSh[i][c] * sh_basis[i];
      const float ambient = kd * kAlbedo[c] * std::max(sh, 0.0f);
      float color = ambient + direct;
      color = color / (1.0f + color);
      out.color[0][c][lane] = std::sqrt(color);
    }
    out.color[0][3][lane] = params.alpha;
  }
}

void ShadeBenchHeavyLanes(const BenchHeavyParams& params, const raster::PixelInputs& in,
                          raster::PixelOutputs& out) {
  HWY_DYNAMIC_DISPATCH(lanes::ShadeBenchHeavy)(params.light_y, params.alpha, in, out);
}

}  // namespace xs::shaders
#endif  // HWY_ONCE
