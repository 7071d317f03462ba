#include "shaders_cpp/post/composite_lanes.h"

#include <algorithm>

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "shaders_cpp/post/composite_lanes.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
#include "hwy/highway.h"
#include "shaders_cpp/lanes/float_lanes-inl.h"
#include "shaders_cpp/lanes/mask_lanes-inl.h"
#include "shaders_cpp/lanes/transcendentals-inl.h"

HWY_BEFORE_NAMESPACE();
namespace xs::shaders::lanes::HWY_NAMESPACE {

// tone_curve.h's ApplyCompositeColor on 16 pixels, rgb[c][lane] in place.
HWY_INLINE void CompositeBlock(const shaders::CompositeColorParams& params, float rgb[3][kLanes]) {
  const LaneF in[3] = {LoadF(rgb[0]), LoadF(rgb[1]), LoadF(rgb[2])};
  // ApplyColorMatrix: glm's mat4x3 · vec4(rgb, 1), ((m0·r + m1·g) + m2·b) + m3·1 per row.
  const glm::mat4x3& m = params.hue_saturation;
  LaneF matrixed[3];
  for (int c = 0; c < 3; ++c)
    matrixed[c] = ((SplatF(m[0][c]) * in[0] + SplatF(m[1][c]) * in[1]) + SplatF(m[2][c]) * in[2]) +
                  SplatF(m[3][c]) * SplatF(1.0f);
  // ApplyContrast: rgb · (Pow(mean, p) / mean) where mean > 0, else rgb.
  const LaneF mean = ((matrixed[0] + matrixed[1]) + matrixed[2]) / SplatF(3.0f);
  const LaneM positive = mean > SplatF(0.0f);
  const LaneF scale = Pow(mean, SplatF(params.contrast_power)) / mean;
  // ApplyToneCurve: xc = x < W ? x : W; xc · (a + xc · (q + xc · b)).
  const shaders::ToneCurve& t = params.tone_curve;
  const LaneF w = SplatF(t.white_point), a = SplatF(t.linear), q = SplatF(t.quadratic), b = SplatF(t.cubic);
  for (int c = 0; c < 3; ++c) {
    const LaneF x = Select(positive, matrixed[c] * scale, matrixed[c]);
    const LaneF xc = Select(x < w, x, w);
    StoreF(xc * (a + xc * (q + xc * b)), rgb[c]);
  }
}

void ApplyCompositeColorSpan(const glm::vec3* in, glm::vec3* out, size_t count,
                             const shaders::CompositeColorParams& params) {
  alignas(64) float rgb[3][kLanes];
  for (size_t begin = 0; begin < count; begin += kLanes) {
    const size_t n = std::min<size_t>(kLanes, count - begin);
    for (size_t i = 0; i < kLanes; ++i)
      for (int c = 0; c < 3; ++c) rgb[c][i] = i < n ? in[begin + i][c] : 0.0f;
    CompositeBlock(params, rgb);
    for (size_t i = 0; i < n; ++i) out[begin + i] = glm::vec3(rgb[0][i], rgb[1][i], rgb[2][i]);
  }
}

}  // namespace xs::shaders::lanes::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace xs::shaders::lanes {
HWY_EXPORT(ApplyCompositeColorSpan);
}  // namespace xs::shaders::lanes

namespace xs::shaders {

void ApplyCompositeColorSpan(const glm::vec3* in, glm::vec3* out, size_t count,
                             const CompositeColorParams& params) {
  HWY_DYNAMIC_DISPATCH(lanes::ApplyCompositeColorSpan)(in, out, count, params);
}

}  // namespace xs::shaders
#endif  // HWY_ONCE
