#include "shaders_cpp/math/sh_rotation.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <utility>

namespace xs::shaders {
namespace {

template <typename T>
void CheckOrthogonal(const ShMat3T<T>& r) {
  const ShMat3T<T> gram = glm::transpose(r) * r;
  double worst = 0.0;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      worst = std::fmax(worst, std::fabs(static_cast<double>(gram[a][b]) - (a == b ? 1.0 : 0.0)));
  if (worst <= 1e-3) return;
  std::fprintf(stderr,
               "shaders_cpp/sh_rotation: check failed: R is orthogonal (max |R^T R - I| = %g, limit 1e-3); "
               "R columns = (%g %g %g) (%g %g %g) (%g %g %g)\n",
               worst, static_cast<double>(r[0][0]), static_cast<double>(r[0][1]),
               static_cast<double>(r[0][2]), static_cast<double>(r[1][0]), static_cast<double>(r[1][1]),
               static_cast<double>(r[1][2]), static_cast<double>(r[2][0]), static_cast<double>(r[2][1]),
               static_cast<double>(r[2][2]));
  std::abort();
}

}  // namespace

template <typename T>
ShRotation9T<T> ShRotationMatrix9(const ShMat3T<T>& r) {
  CheckOrthogonal(r);
  ShRotation9T<T> d{};
  for (std::size_t k = 0; k < 9; ++k) {
    ShCoefficients9T<T> e{};
    e[k] = T(1);
    const ShCoefficients9T<T> column = RotateSh<T, T>(r, e);
    for (std::size_t row = 0; row < 9; ++row) d[row][k] = column[row];
  }
  // Outside the blocks the rule gives exact zeros already (no band mixes with another); make that explicit.
  for (std::size_t row = 0; row < 9; ++row)
    for (std::size_t col = 0; col < 9; ++col)
      if (ShBand(static_cast<int>(row)) != ShBand(static_cast<int>(col))) d[row][col] = T(0);
  return d;
}

template ShRotation9T<float> ShRotationMatrix9(const ShMat3T<float>&);
template ShRotation9T<double> ShRotationMatrix9(const ShMat3T<double>&);

ShRotation9 ReferenceShRotationMatrix9(const glm::dmat3& r) {
  CheckOrthogonal(r);
  // Nine fixed directions in general position (no two related by a symmetry of the basis), so that
  // Y = [y(v_k)] is well conditioned.
  static constexpr std::array<std::array<double, 3>, 9> kDirections = {{{1.0, 0.2, 0.1},
                                                                        {0.1, 1.0, -0.3},
                                                                        {-0.2, 0.3, 1.0},
                                                                        {0.7, 0.7, 0.1},
                                                                        {0.6, -0.1, 0.8},
                                                                        {-0.1, 0.6, 0.7},
                                                                        {-0.8, 0.5, -0.3},
                                                                        {0.4, -0.9, 0.5},
                                                                        {-0.5, -0.4, -0.7}}};
  // D·Y = Y'  <=>  Yᵀ·Dᵀ = Y'ᵀ: for every row of D, solve Yᵀ·x = (row of Y'). Augmented system:
  // a[k][0..8] = y(v_k), a[k][9 + row] = y_row(R·v_k).
  std::array<std::array<double, 18>, 9> a{};
  for (std::size_t k = 0; k < 9; ++k) {
    const glm::dvec3 v = glm::normalize(glm::dvec3(kDirections[k][0], kDirections[k][1], kDirections[k][2]));
    const ShCoefficients9 y = ShBasis9(v);
    const ShCoefficients9 y_rotated = ShBasis9(glm::dvec3(r * v));
    for (std::size_t i = 0; i < 9; ++i) {
      a[k][i] = y[i];
      a[k][9 + i] = y_rotated[i];
    }
  }
  for (std::size_t col = 0; col < 9; ++col) {
    std::size_t pivot = col;
    for (std::size_t k = col + 1; k < 9; ++k)
      if (std::fabs(a[k][col]) > std::fabs(a[pivot][col])) pivot = k;
    std::swap(a[col], a[pivot]);
    for (std::size_t k = 0; k < 9; ++k) {
      if (k == col) continue;
      const double factor = a[k][col] / a[col][col];
      for (std::size_t j = col; j < 18; ++j) a[k][j] -= factor * a[col][j];
    }
  }
  ShRotation9 d{};
  for (std::size_t i = 0; i < 9; ++i)
    for (std::size_t row = 0; row < 9; ++row) d[row][i] = a[i][9 + row] / a[i][i];
  return d;
}

}  // namespace xs::shaders
