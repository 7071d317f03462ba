#include "shaders_cpp/pixel/hdr_split_lanes.h"

#include <cmath>

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "shaders_cpp/pixel/hdr_split_lanes.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
#include "hwy/highway.h"
#include "shaders_cpp/lanes/float_lanes-inl.h"
#include "shaders_cpp/lanes/mask_lanes-inl.h"

HWY_BEFORE_NAMESPACE();
namespace xs::shaders::lanes::HWY_NAMESPACE {

// SplitRadiance (xenos_formats/hdr_scheme.cpp) on 16 lanes; `kind` 0 single target, 1 dual, 2 fp32 layout.
void SplitRadianceBlock(int kind, float inverse_m, bool rt0_gamma2, bool rt1_gamma2,
                        raster::PixelOutputs& out) {
  const LaneF zero = SplatF(0.0f), one = SplatF(1.0f);
  LaneF c[3];
  for (int i = 0; i < 3; ++i) {
    const LaneF v = LoadF(out.color[0][i]);
    c[i] = Select(v > zero, v, zero);  // clamp_positive; NaN -> 0
  }
  const LaneF alpha = LoadF(out.color[0][3]);
  if (kind == 2) {  // fp32: (r, g, 0, a) and (b, a, 0, a)
    StoreF(c[0], out.color[0][0]), StoreF(c[1], out.color[0][1]), StoreF(zero, out.color[0][2]);
    StoreF(alpha, out.color[0][3]);
    StoreF(c[2], out.color[1][0]), StoreF(alpha, out.color[1][1]), StoreF(zero, out.color[1][2]);
    StoreF(alpha, out.color[1][3]);
    return;
  }
  if (kind == 0) {
    for (int i = 0; i < 3; ++i) StoreF(c[i], out.color[0][i]);
    return;
  }
  const LaneF m = SplatF(inverse_m);
  for (int i = 0; i < 3; ++i) {
    const LaneF ldr = Select(c[i] < one, c[i], one);
    const LaneF dark = c[i] * m;
    StoreF(rt0_gamma2 ? Sqrt(ldr) : ldr, out.color[0][i]);
    StoreF(rt1_gamma2 ? Sqrt(dark) : dark, out.color[1][i]);
  }
  StoreF(alpha, out.color[1][3]);  // target 0's alpha stays in place
}

}  // namespace xs::shaders::lanes::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace xs::shaders::lanes {
HWY_EXPORT(SplitRadianceBlock);
}  // namespace xs::shaders::lanes

namespace xs::shaders {

void SplitRadianceBlockScalar(const formats::HdrScheme& scheme, raster::PixelOutputs& out) {
  const bool fp32 = scheme.kind == formats::HdrSchemeKind::kFp32;
  for (int lane = 0; lane < raster::kBlockLanes; ++lane) {
    const formats::Float3 rgb = {out.color[0][0][lane], out.color[0][1][lane], out.color[0][2][lane]};
    const float alpha = out.color[0][3][lane];
    const formats::TargetValues split = formats::SplitRadiance(scheme, rgb, alpha);
    if (fp32) {
      const float values[2][4] = {{split[0][0], split[0][1], 0.0f, alpha}, {split[0][2], alpha, 0.0f, alpha}};
      for (int t = 0; t < 2; ++t)
        for (int c = 0; c < 4; ++c) out.color[t][c][lane] = values[t][c];
      continue;
    }
    for (int t = 0; t < scheme.TargetCount(); ++t)
      for (int c = 0; c < 4; ++c) out.color[t][c][lane] = split[t][c];
  }
}

void SplitRadianceBlockLanes(const formats::HdrScheme& scheme, raster::PixelOutputs& out) {
  const int kind = scheme.kind == formats::HdrSchemeKind::kFp32   ? 2
                   : scheme.kind == formats::HdrSchemeKind::kDual ? 1
                                                                  : 0;
  const float inverse_m = kind == 1 ? std::ldexp(1.0f, -scheme.dual.multiplier_log2) : 1.0f;  // exact
  HWY_DYNAMIC_DISPATCH(lanes::SplitRadianceBlock)
  (kind, inverse_m, scheme.dual.rt0_gamma2, scheme.dual.rt1_gamma2, out);
}

}  // namespace xs::shaders
#endif  // HWY_ONCE
