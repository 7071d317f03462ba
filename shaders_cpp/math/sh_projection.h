// Projection of radiance maps onto the 9 CS-phase basis functions of sh_basis.h:
//   L_i = ∮ L(ω) y_i(ω) dω   (RH01 eq. 7; the talk's "L_lm = ∬ L(θ,φ) Y_lm(θ,φ) sin θ dθ dφ"),
// computed as Σ_texels L_texel · y_i(centre direction) · Ω_texel with the EXACT solid angle Ω of each texel,
// so the weights of a map sum to 4π (up to rounding) and a constant map projects to exactly L·2√π in L_0.
// Owns: the texel <-> direction rule and the per-texel solid angle of two layouts, and the projections.
// Does not own: image files (core/image_io.h), resampling or prefiltering (bake/), cube-map sampling
// (raster/sampler.h, whose face rule the cube layout here matches).
//
// Input is plain RGB binary32: 3 floats per texel, rows top to bottom, texels left to right within a row.
// Accumulation is in double, in texel order, so the result depends only on the input.
#pragma once

#include <cstdint>
#include <span>

#include "raster/sampler.h"
#include "shaders_cpp/math/sh_basis.h"

namespace xs::shaders {

// --- Equirectangular (latitude-longitude) maps
// ------------------------------------------------------------------------------------------------
// Axes of OpenEXR's ImfEnvmap.h LatLongMap (the same as glTF's: +Y up): latitude +π/2 is +Y, latitude 0 /
// longitude 0 points along +Z and longitude +π/2 along +X; direction = (sin λ cos φ, sin φ, cos λ cos φ)
// for latitude φ, longitude λ. Longitude falls from +π at the left edge to −π at the right edge and
// latitude from +π/2 at the top edge to −π/2 at the bottom edge, so the centre of the image looks along +Z,
// a quarter of the way across along +X and three quarters across along −X.
// Texel (col, row) of a W×H map is the cell λ ∈ [π − 2π(col+1)/W, π − 2π·col/W],
// φ ∈ [π/2 − π(row+1)/H, π/2 − π·row/H]; its direction is the cell centre. (ImfEnvmap's own
// latLong(dataWindow, pixel) instead puts the centres of the first and last rows on the poles and of the
// first and last columns at λ = ±π; that differs from the cell rule by up to half a texel at the edges and
// double-counts the seam. The cell rule is what equal-angle HDRIs such as Blender's studio lights use.)
// Any W, H >= 1 is accepted; 2:1 is the usual shape.
glm::dvec3 EquirectTexelDirection(int width_px, int height_px, int col, int row);

// Exact solid angle of a texel of row `row`: Δλ·(sin φ_top − sin φ_bottom), with Δλ = 2π/W, evaluated as
// Δλ · 2 cos(φ_centre) sin(π/(2H)) so that thin polar rows keep their relative precision.
double EquirectTexelSolidAngle(int width_px, int height_px, int row);

// L_i of a W×H equirectangular map; rgb.size() must be 3·W·H (checked; a mismatch aborts).
ShRgb9 ProjectEquirectToSh(int width_px, int height_px, std::span<const float> rgb);

// --- Cube maps
// ------------------------------------------------------------------------------------------------
// Six square N×N faces stored one after the other in D3DCUBEMAP_FACES order (+X, −X, +Y, −Y, +Z, −Z =
// raster::CubeFace 0..5), each top row first. A texel's face coordinates are u = (col + ½)/N, v = (row + ½)/N
// and its direction is the one raster::SelectCubeFace maps to (face, u, v) — the D3D/OpenGL table, with
// s = 2u − 1 and t = 2v − 1:
//   +X: ( 1, −t, −s)   −X: (−1, −t,  s)   +Y: ( s,  1,  t)
//   −Y: ( s, −1, −t)   +Z: ( s, −t,  1)   −Z: (−s, −t, −1)
// (normalised). So a map projected here and the texture unit sampling that map agree on every direction,
// in whatever handedness the caller's directions are; tests check the round trip through SelectCubeFace.
glm::dvec3 CubeTexelDirection(raster::CubeFace face, int face_size_px, int col, int row);

// Exact solid angle of a cube texel: with F(a, b) = atan2(a·b, sqrt(a² + b² + 1)) the solid angle of the
// face rectangle [0, a] × [0, b] at unit distance, Ω = F(a1, b1) − F(a0, b1) − F(a1, b0) + F(a0, b0) for
// the texel's square [a0, a1] × [b0, b1] in face coordinates (s, t) ∈ [−1, 1]². The same for every face.
double CubeTexelSolidAngle(int face_size_px, int col, int row);

// L_i of a cube map; rgb.size() must be 6·3·N·N (checked; a mismatch aborts).
ShRgb9 ProjectCubeToSh(int face_size_px, std::span<const float> rgb);

}  // namespace xs::shaders
