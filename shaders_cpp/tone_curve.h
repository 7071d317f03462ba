// The colour chain of Halo 3's final composite after the bloom add (docs/evidence/halo3.md §1.7; [H3SRC]
// final_composite_base.hlsl): hue/saturation matrix, contrast, the clamped cubic tone curve, the FXAA luma
// alpha, and the output transfer to 8-bit display codes. Owns: these per-pixel functions and their
// parameters. Does not own: the bloom add (bloom.h), exposure (exposure.h), the two 16^3 grading LUTs (left
// out), images.
//
// Tone curve (per channel): x' = min(x, W), f(x) = a x' + q x'^2 + b x'^3, evaluated as
// x' (a + x' (q + x' b)) (Horner; the shader's operation order is not recorded here). Shipped defaults:
// W = 1.4938015821857216, a = 1.0041494251232543, q = 0, b = -0.15.
// Derivation of a and q (docs/evidence/halo3.md §1.7): require f(W) = 1 and f'(W) = 0, i.e.
//   a W + q W^2 + b W^3 = 1   and   a + 2 q W + 3 b W^2 = 0.
// Eliminating a gives -q W^2 - 2 b W^3 = 1, so
//   q = -(1 + 2 b W^3) / W^2,   a = -2 q W - 3 b W^2 = (2 + b W^3) / W.
// q = 0 exactly when W^3 = 1 / (2|b|) (b < 0); then a = 1.5 / W. With b = -0.15 that is W = 1.4938016,
// a = 1.0041494: the shipped values. For b <= 0, f' = a + 2 q x + 3 b x^2 is a downward parabola with
// f'(W) = 0, so f is non-decreasing on [0, W] iff f'(0) = a >= 0, i.e. b W^3 >= -2.
// Inputs above W map to 1; negative inputs go through the polynomial (the shader only applies min); NaN -> 1.
#pragma once

#include <cstdint>

#include <glm/glm.hpp>

namespace xs::shaders {

struct ToneCurve {
  float white_point = 0.0f;  // W
  float linear = 0.0f;       // a
  float quadratic = 0.0f;    // q
  float cubic = 0.0f;        // b
};

// The shipped defaults ([H3SRC] final_composite_base.hlsl; docs/evidence/halo3.md §9 row 8).
inline constexpr ToneCurve kHaloToneCurve{1.4938015821857216f, 1.0041494251232543f, 0.0f, -0.15f};

// The curve through f(W) = 1 with f'(W) = 0 for a chosen white point W > 0 and cubic b (derivation above).
constexpr ToneCurve ToneCurveFromWhitePoint(double white_point, double cubic) {
  const double w = white_point;
  const double w3 = w * w * w;
  const double q = -(1.0 + 2.0 * cubic * w3) / (w * w);
  const double a = (2.0 + cubic * w3) / w;
  return {static_cast<float>(w), static_cast<float>(a), static_cast<float>(q), static_cast<float>(cubic)};
}

// The q = 0 member for a cubic b < 0: W = (1 / (2|b|))^(1/3), a = 1.5 / W (how the shipped values arise).
ToneCurve ToneCurveWithoutQuadratic(double cubic);

constexpr float ApplyToneCurve(float x, const ToneCurve& curve = kHaloToneCurve) {
  const float xc = x < curve.white_point ? x : curve.white_point;
  return xc * (curve.linear + xc * (curve.quadratic + xc * curve.cubic));
}

constexpr glm::vec3 ApplyToneCurve(const glm::vec3& rgb, const ToneCurve& curve = kHaloToneCurve) {
  return {ApplyToneCurve(rgb.x, curve), ApplyToneCurve(rgb.y, curve), ApplyToneCurve(rgb.z, curve)};
}

// The composite's hue/saturation 4x3 matrix: out = M * (r, g, b, 1), i.e. three affine rows (glm: four
// columns of vec3, the last a constant offset). Identity by default. Halo fills it on the CPU from camera-FX
// settings; that mapping was not recovered.
inline glm::vec3 ApplyColorMatrix(const glm::vec3& rgb, const glm::mat4x3& matrix) {
  return matrix * glm::vec4(rgb, 1.0f);
}

// A hue/saturation matrix of our own construction (not Halo's): a rotation by `hue_rad` about the grey axis
// (1,1,1)/sqrt(3) (Rodrigues), then saturation about luma Y = dot(rgb, luma_weights):
// out = s c + (1 - s) Y. Grey stays grey when the weights sum to 1; s = 1, hue 0 is the identity.
glm::mat4x3 HueSaturationMatrix(float hue_rad, float saturation, const glm::vec3& luma_weights);

// Contrast: rgb * Y^p / Y with Y = mean(r, g, b) and p = ps_postprocess_contrast.x (docs/evidence/halo3.md
// §1.7). Y <= 0 or NaN leaves the colour unchanged (our choice); p = 1 is the identity.
glm::vec3 ApplyContrast(const glm::vec3& rgb, float power);

struct CompositeColorParams {
  glm::mat4x3 hue_saturation{1.0f};
  float contrast_power = 1.0f;
  ToneCurve tone_curve = kHaloToneCurve;
};

// Steps 2-4 of the composite (docs/evidence/halo3.md §1.7): matrix, contrast, tone curve. Input: the
// bloom-combined colour.
glm::vec3 ApplyCompositeColor(const glm::vec3& blended, const CompositeColorParams& params = {});

// The composite's output alpha sqrt(dot(rgb, NTSC weights)) that FXAA reads (docs/evidence/halo3.md §1.7 step
// 6); negative dot products give 0.
float CompositeLumaAlpha(const glm::vec3& rgb);

// Output transfer of a display-referred linear value in [0, 1] to an 8-bit code.
enum class DisplayTransfer {
  kPwlGamma,  // the console's piecewise-linear gamma (xenos_formats/pwl_gamma.h, EncodeLinearToPwlGammaF32)
  kSrgb,      // IEC 61966-2-1 sRGB, rounded to nearest
};

// sRGB encode of saturate(linear): 12.92 x for x <= 0.0031308, else 1.055 x^(1/2.4) - 0.055. NaN -> 0.
float EncodeSrgb(float linear);

uint32_t EncodeDisplayCode(float linear, DisplayTransfer transfer = DisplayTransfer::kPwlGamma);

}  // namespace xs::shaders
