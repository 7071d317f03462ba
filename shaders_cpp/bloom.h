// Halo 3's bloom curve: which part of the HDR colour feeds the bloom blur, and how the blurred bloom is added
// back in the final composite (docs/evidence/halo3.md §1.4, §1.7; [H3SRC] downsample_4x4_block_bloom.hlsl,
// apply_bloom_curve.hlsl, final_composite_base.hlsl). Owns: the intensity measure (the bloom downsample
// stores it in alpha, where the exposure meter of exposure.h reads it), the curve and the composite's bloom
// combine. Does not own: the 4x4 box downsample, the 11-tap blurs, images.
//
// Curve: bloom = C * max(k I, I - T) / I with I = intensity(C), T the "bloom point" (threshold) and k the
// "inherent bloom". Every colour blooms at least at fraction k; above T the excess I - T blooms. The two
// branches meet at I = T / (1 - k) (for 0 <= k < 1), so the curve is continuous with a kink there.
// I <= 0 or NaN gives no bloom (our choice: the shader would divide by zero).
// Defaults: T = 1 and k = 0.1 are the values of docs/evidence/halo3.md §9 row 9, not shipped constants (Halo
// sets both per scene from camera-FX tags on the CPU; not recovered).
#pragma once

#include <glm/glm.hpp>

namespace xs::shaders {

// The default intensity_vector: NTSC / Rec.601 luma weights (docs/evidence/halo3.md §1.6, an older public
// copy of the shader says so; ITU-R BT.601).
inline constexpr glm::vec3 kNtscIntensityWeights{0.299f, 0.587f, 0.114f};

enum class IntensityMeasure {
  kWeighted,    // dot(rgb, weights): the shipped default
  kMaxChannel,  // max(r, g, b): some bloom-downsample variants (docs/evidence/halo3.md §1.7)
};

struct IntensityOptions {
  IntensityMeasure measure = IntensityMeasure::kWeighted;
  glm::vec3 weights = kNtscIntensityWeights;
};

// I = dot(rgb, weights) evaluated as (r wr + g wg) + b wb, or max(r, g, b).
constexpr float ColorIntensity(const glm::vec3& rgb, const IntensityOptions& options = {}) {
  if (options.measure == IntensityMeasure::kMaxChannel) {
    const float rg = rgb.x > rgb.y ? rgb.x : rgb.y;
    return rg > rgb.z ? rg : rgb.z;
  }
  return rgb.x * options.weights.x + rgb.y * options.weights.y + rgb.z * options.weights.z;
}

struct BloomCurve {
  float threshold = 1.0f;       // T, "bloom point" (ps_postprocess_scale.x)
  float inherent_bloom = 0.1f;  // k (ps_postprocess_scale.y)
  IntensityOptions intensity{};
};

// The bloomed intensity max(k I, I - T); 0 for I <= 0 or NaN.
constexpr float BloomIntensity(float intensity, float threshold, float inherent_bloom) {
  if (!(intensity > 0.0f)) return 0.0f;
  const float floor = inherent_bloom * intensity;
  const float excess = intensity - threshold;
  return floor > excess ? floor : excess;
}

// The colour scale max(k I, I - T) / I applied to C; 0 for I <= 0 or NaN.
constexpr float BloomScale(float intensity, float threshold, float inherent_bloom) {
  if (!(intensity > 0.0f)) return 0.0f;
  return BloomIntensity(intensity, threshold, inherent_bloom) / intensity;
}

// The intensity where the two branches meet, T / (1 - k).
constexpr float BloomKneeIntensity(float threshold, float inherent_bloom) {
  return threshold / (1.0f - inherent_bloom);
}

// bloom = C * max(k I, I - T) / I.
constexpr glm::vec3 ApplyBloomCurve(const glm::vec3& hdr_rgb, const BloomCurve& curve = {}) {
  const float scale =
      BloomScale(ColorIntensity(hdr_rgb, curve.intensity), curve.threshold, curve.inherent_bloom);
  return hdr_rgb * scale;
}

// How the composite adds the blurred bloom to the reconstructed HDR colour (docs/evidence/halo3.md §1.4).
enum class BloomCombine {
  kXenon,  // combined * bloom.a + bloom.rgb (the Xbox 360 path; default)
  kPc,     // combined + bloom.rgb
};

constexpr glm::vec3 CombineBloom(const glm::vec3& combined, const glm::vec4& bloom,
                                 BloomCombine mode = BloomCombine::kXenon) {
  const glm::vec3 bloom_rgb(bloom.x, bloom.y, bloom.z);
  if (mode == BloomCombine::kPc) return combined + bloom_rgb;
  return combined * bloom.w + bloom_rgb;
}

}  // namespace xs::shaders
