// Rotation of order-2 SH lighting by a 3×3 rotation (docs/evidence/halo3.md §3.5), and Halo's local-frame
// subset. Owns: the direct rotation rule, the full 9×9 rotation matrix, an independent reference (evaluate
// and solve) that tests compare against, and the 6 local-frame coefficients Halo's pixel shaders compute.
// Does not own: the basis (sh_basis.h); the talk's ZXZXZ Euler factorisation [Green03] is not used.
//
// Convention: a rotation R maps directions, v ↦ R·v (glm: R * v). Rotating lighting f by R gives
// f'(v) = f(Rᵀ·v), so f'(R·n) = f(n); its CS coefficients are c' = D(R)·c, where y(R·v) = D(R)·y(v). D is
// block-diagonal (1, 3×3, 5×5), orthogonal, and D(R1·R2) = D(R1)·D(R2). Orthogonal matrices with det −1
// (reflections) follow the same rule.
//
// Method (derived here from the basis table of sh_basis.h): band 1 of f is K1·(l·v) with the vector
// l = (−c3, −c1, c2), so l' = R·l. Band 2 of f is vᵀ·P·v with P symmetric and traceless (ShBand2Form), and
// (Rᵀv)ᵀ·P·(Rᵀv) = vᵀ·(R·P·Rᵀ)·v, so P' = R·P·Rᵀ, read back with the kShBand2FromForm* factors. The band-2
// functions, as quadratic forms Q_j, are orthogonal under tr(Q_j·Q_k) with tr(Q_j²) = 15/(8π), which gives
// the read-back.
#pragma once

#include <array>
#include <numbers>

#include "shaders_cpp/sh_basis.h"

namespace xs::shaders {

template <typename T>
using ShMat3T = glm::mat<3, 3, T, glm::defaultp>;

// D(R), row-major: out[row][col]; entries outside the three diagonal blocks are exactly zero.
template <typename T>
using ShRotation9T = std::array<std::array<T, 9>, 9>;
using ShRotation9 = ShRotation9T<double>;

// --- Band 2 as a quadratic form
// ------------------------------------------------------------------------------------------------
// P with Σ_{j=4..8} c_j·y_j(v) = vᵀ·P·v on the unit sphere (y6 written as K20·(2z² − x² − y²)):
//   P_xy = K2·c4/2, P_yz = −K2·c5/2, P_xz = −K2·c7/2, P_xx = −K20·c6 + K22·c8, P_yy = −K20·c6 − K22·c8,
//   P_zz = 2·K20·c6.
// Returned as {P_xx, P_yy, P_zz, P_xy, P_xz, P_yz}.
template <typename V>
std::array<V, 6> ShBand2Form(const Sh9<V>& c) {
  using T = ShScalar<V>;
  const T half_k2 = T(kShK2 / 2.0), k20 = T(kShK20), k22 = T(kShK22);
  return {-k20 * c[6] + k22 * c[8], -k20 * c[6] - k22 * c[8], T(2) * k20 * c[6],
          half_k2 * c[4],           -half_k2 * c[7],          -half_k2 * c[5]};
}

// c_j = tr(Q_j·P)/tr(Q_j²) for a traceless symmetric P: c4 = K2·P_xy·s, c5 = −K2·P_yz·s,
// c6 = 3·K20·P_zz·s, c7 = −K2·P_xz·s, c8 = K22·(P_xx − P_yy)·s, with s = 8π/15.
inline constexpr double kShBand2FormScale = 8.0 * std::numbers::pi / 15.0;
inline constexpr double kShBand2FromFormK2 = kShK2 * kShBand2FormScale;
inline constexpr double kShBand2FromFormK20 = 3.0 * kShK20 * kShBand2FormScale;
inline constexpr double kShBand2FromFormK22 = kShK22 * kShBand2FormScale;

// --- Direct rotation
// ------------------------------------------------------------------------------------------------
// c' = D(R)·c without building D: l' = R·l and P' = R·P·Rᵀ. No check that R is orthogonal (per-vertex use).
template <typename T, ShValue<T> V>
Sh9<V> RotateSh(const ShMat3T<T>& r, const Sh9<V>& c) {
  // Row a of R, element b: r[b][a] (glm stores columns).
  auto at = [&r](int a, int b) { return r[b][a]; };
  Sh9<V> out{};
  out[0] = c[0];
  const std::array<V, 3> l = {-c[3], -c[1], c[2]};
  std::array<V, 3> lr{};
  for (int a = 0; a < 3; ++a) lr[a] = (at(a, 0) * l[0] + at(a, 1) * l[1]) + at(a, 2) * l[2];
  out[1] = -lr[1];
  out[2] = lr[2];
  out[3] = -lr[0];
  // P as a full symmetric matrix, then P' = R·P·Rᵀ for the five entries the read-back needs.
  const std::array<V, 6> f = ShBand2Form(c);
  const std::array<std::array<V, 3>, 3> p = {{{f[0], f[3], f[4]}, {f[3], f[1], f[5]}, {f[4], f[5], f[2]}}};
  auto rotated = [&](int a, int b) {  // (R·P·Rᵀ)_ab = Σ_ij R_ai·P_ij·R_bj
    V sum = p[0][0] * (at(a, 0) * at(b, 0));
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        if (i != 0 || j != 0) sum += p[i][j] * (at(a, i) * at(b, j));
    return sum;
  };
  const T k2 = T(kShBand2FromFormK2), k20 = T(kShBand2FromFormK20), k22 = T(kShBand2FromFormK22);
  out[4] = k2 * rotated(0, 1);
  out[5] = -k2 * rotated(1, 2);
  out[6] = k20 * rotated(2, 2);
  out[7] = -k2 * rotated(0, 2);
  out[8] = k22 * (rotated(0, 0) - rotated(1, 1));
  return out;
}

// --- The 9×9 matrix
// ------------------------------------------------------------------------------------------------
// D(R), column k = RotateSh(R, e_k). Checks that R is orthogonal to 1e−3 (max |RᵀR − I|); aborts if not.
template <typename T>
ShRotation9T<T> ShRotationMatrix9(const ShMat3T<T>& r);

// The same matrix by an independent route: evaluate the basis at 9 fixed directions v_k and at R·v_k,
// Y = [y(v_k)], Y' = [y(R·v_k)], and solve D·Y = Y' by Gaussian elimination with partial pivoting.
ShRotation9 ReferenceShRotationMatrix9(const glm::dmat3& r);

// c' = D·c over the three diagonal blocks (1 + 9 + 25 multiplications).
template <typename T, ShValue<T> V>
Sh9<V> RotateSh(const ShRotation9T<T>& d, const Sh9<V>& c) {
  Sh9<V> out{};
  out[0] = d[0][0] * c[0];
  for (std::size_t row = 1; row < 4; ++row)
    out[row] = (d[row][1] * c[1] + d[row][2] * c[2]) + d[row][3] * c[3];
  for (std::size_t row = 4; row < 9; ++row) {
    V sum = d[row][4] * c[4];
    for (std::size_t col = 5; col < 9; ++col) sum += d[row][col] * c[col];
    out[row] = sum;
  }
  return out;
}

// --- Halo's local-frame subset
// ------------------------------------------------------------------------------------------------
// Halo's pixel shaders (`sh_rotate_0236`, `sh_rotate_78` in [H3SRC] spherical_harmonics.fx;
// docs/evidence/halo3.md §3.5) do not rotate the whole set: they take the rows t, b, n of the world→local
// matrix (tangent, bitangent, normal; local z = n) and compute only the local coefficients 0, 2, 3, 6, 7, 8 —
// all that the zonal irradiance and the area-specular tables (whose view lies in the local x–z plane) read.
// Here:
//   c0' = c0, c2' = n·l, c3' = −t·l (l as above), c6' = 3·K20·s·nᵀPn, c7' = −K2·s·tᵀPn,
//   c8' = K22·s·(tᵀPt − bᵀPb),
// the quadratic monomials of the rows contracted with P. Elements 1, 4, 5 are not computed and are zero.
// Equals RotateSh(M, c) on the six elements, M having rows t, b, n (tests check it).
template <typename T, ShValue<T> V>
Sh9<V> HaloRotateShToLocalFrame(const Sh9<V>& world_cs, const ShVec3T<T>& t, const ShVec3T<T>& b,
                                const ShVec3T<T>& n) {
  const V l0 = -world_cs[3], l1 = -world_cs[1], l2 = world_cs[2];
  const std::array<V, 6> f = ShBand2Form(world_cs);  // P_xx, P_yy, P_zz, P_xy, P_xz, P_yz
  // uᵀ·P·w for row vectors u, w.
  auto form = [&f](const ShVec3T<T>& u, const ShVec3T<T>& w) {
    return ((u.x * w.x) * f[0] + (u.y * w.y) * f[1] + (u.z * w.z) * f[2]) +
           ((u.x * w.y + u.y * w.x) * f[3] + (u.x * w.z + u.z * w.x) * f[4] + (u.y * w.z + u.z * w.y) * f[5]);
  };
  Sh9<V> out{};
  out[0] = world_cs[0];
  out[2] = (n.x * l0 + n.y * l1) + n.z * l2;
  out[3] = -((t.x * l0 + t.y * l1) + t.z * l2);
  out[6] = T(kShBand2FromFormK20) * form(n, n);
  out[7] = -T(kShBand2FromFormK2) * form(t, n);
  out[8] = T(kShBand2FromFormK22) * (form(t, t) - form(b, b));
  return out;
}

}  // namespace xs::shaders
