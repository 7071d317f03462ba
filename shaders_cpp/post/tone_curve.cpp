#include "shaders_cpp/post/tone_curve.h"

#include <cmath>

#include "shaders_cpp/math/transcendentals_f64.h"
#include "shaders_cpp/post/bloom.h"
#include "xenos_formats/pwl_gamma.h"

namespace xs::shaders {

ToneCurve ToneCurveWithoutQuadratic(double cubic) {
  const double white_point = CbrtD(1.0 / (2.0 * std::fabs(cubic)));
  return {static_cast<float>(white_point), static_cast<float>(1.5 / white_point), 0.0f,
          static_cast<float>(cubic)};
}

glm::mat4x3 HueSaturationMatrix(float hue_rad, float saturation, const glm::vec3& luma_weights) {
  // Rodrigues: R = cos t I + sin t [u]x + (1 - cos t) u u^T with u = (1,1,1)/sqrt(3), so u u^T = 1/3
  // everywhere and [u]x has entries +-1/sqrt(3) off the diagonal.
  const float c = Cos(hue_rad);
  const float s = Sin(hue_rad) / std::sqrt(3.0f);
  const float k = (1.0f - c) / 3.0f;
  glm::mat3 rotation;  // glm is column-major: rotation[column][row]
  rotation[0] = glm::vec3(c + k, k + s, k - s);
  rotation[1] = glm::vec3(k - s, c + k, k + s);
  rotation[2] = glm::vec3(k + s, k - s, c + k);
  // Saturation: row r = s e_r + (1 - s) w^T.
  glm::mat3 saturate;
  for (int column = 0; column < 3; ++column) {
    for (int row = 0; row < 3; ++row) {
      saturate[column][row] =
          (1.0f - saturation) * luma_weights[column] + (row == column ? saturation : 0.0f);
    }
  }
  const glm::mat3 combined = saturate * rotation;
  glm::mat4x3 matrix(0.0f);
  for (int column = 0; column < 3; ++column) matrix[column] = combined[column];
  return matrix;
}

glm::vec3 ApplyContrast(const glm::vec3& rgb, float power) {
  const float mean = (rgb.x + rgb.y + rgb.z) / 3.0f;
  if (!(mean > 0.0f)) return rgb;
  return rgb * (Pow(mean, power) / mean);
}

glm::vec3 ApplyCompositeColor(const glm::vec3& blended, const CompositeColorParams& params) {
  const glm::vec3 matrixed = ApplyColorMatrix(blended, params.hue_saturation);
  const glm::vec3 contrasted = ApplyContrast(matrixed, params.contrast_power);
  return ApplyToneCurve(contrasted, params.tone_curve);
}

float CompositeLumaAlpha(const glm::vec3& rgb) {
  const float luma = ColorIntensity(rgb);
  return luma > 0.0f ? std::sqrt(luma) : 0.0f;
}

float EncodeSrgb(float linear) {
  const float x = linear > 0.0f ? (linear < 1.0f ? linear : 1.0f) : 0.0f;  // NaN -> 0
  if (x <= 0.0031308f) return 12.92f * x;
  return 1.055f * Pow(x, 1.0f / 2.4f) - 0.055f;
}

uint32_t EncodeDisplayCode(float linear, DisplayTransfer transfer) {
  switch (transfer) {
    case DisplayTransfer::kPwlGamma:
      return formats::EncodeLinearToPwlGammaF32(linear);
    case DisplayTransfer::kSrgb: {
      const float code = EncodeSrgb(linear) * 255.0f + 0.5f;
      const uint32_t truncated = static_cast<uint32_t>(code);
      return truncated > 255u ? 255u : truncated;
    }
  }
  return formats::EncodeLinearToPwlGammaF32(linear);
}

}  // namespace xs::shaders
