#include "shaders_cpp/math/sh_irradiance.h"

namespace xs::shaders {

template <typename T>
glm::mat<4, 4, T, glm::defaultp> IrradianceMatrixRh(const ShCoefficients9T<T>& rh) {
  const T c1 = T(kRhC1), c2 = T(kRhC2), c3 = T(kRhC3), c4 = T(kRhC4), c5 = T(kRhC5);
  // RH names: L00 = rh[0], L1−1 = rh[1], L10 = rh[2], L11 = rh[3], L2−2 = rh[4], L2−1 = rh[5],
  // L20 = rh[6], L21 = rh[7], L22 = rh[8].
  using Col = glm::vec<4, T, glm::defaultp>;
  return glm::mat<4, 4, T, glm::defaultp>(Col(c1 * rh[8], c1 * rh[4], c1 * rh[7], c2 * rh[3]),
                                          Col(c1 * rh[4], -c1 * rh[8], c1 * rh[5], c2 * rh[1]),
                                          Col(c1 * rh[7], c1 * rh[5], c3 * rh[6], c2 * rh[2]),
                                          Col(c2 * rh[3], c2 * rh[1], c2 * rh[2], c4 * rh[0] - c5 * rh[6]));
}

template glm::mat<4, 4, float, glm::defaultp> IrradianceMatrixRh(const ShCoefficients9T<float>&);
template glm::mat<4, 4, double, glm::defaultp> IrradianceMatrixRh(const ShCoefficients9T<double>&);

}  // namespace xs::shaders
