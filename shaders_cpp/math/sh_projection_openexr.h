// OpenEXR's own environment-map conventions (ImfEnvmap.h: LatLongMap and CubeMap, the maps a file marks
// with the `envmap` header attribute) and the SH projection of maps stored that way. Owns: those two
// texel -> direction rules, the solid angle each texel stands for, and the projections. Does not own: the
// cell-centred equirect and D3D cube layouts (sh_projection.h), reading files or the header attribute
// (core/image_header.h).
//
// ImfEnvmap places texels at POINTS, not cell centres: texel i of n along an axis sits at parameter
// c_i = 2i/(n − 1) − 1 ∈ [−1, 1] (n = 1: c = 0), so the first and last texels lie ON the cube's edges
// (cube) or on the poles and the ±π seam (lat-long). To integrate, each texel stands for the interval
// [c_i − 1/(n − 1), c_i + 1/(n − 1)] clipped to [−1, 1] (half an interval at either end): the intervals tile
// each face (or the sphere) exactly, so the weights of a map sum to 4π up to rounding and a constant map
// projects to exactly L·2√π in L_0, as in sh_projection.h. Edge texels shared by two faces (or the seam
// column) are counted with half weight on each side.
//
// Input is plain RGB binary32, 3 floats per texel, rows top to bottom; accumulation in double, in texel
// order.
#pragma once

#include <cstdint>
#include <span>

#include <glm/glm.hpp>

#include "raster/sampler.h"
#include "shaders_cpp/math/sh_basis.h"

namespace xs::shaders {

// --- Cube: ImfEnvmap.h CubeMap ---------------------------------------------------------------------------
// An N × 6N image (width × height): six N × N faces stacked top to bottom in the order +X, −X, +Y, −Y, +Z,
// −Z (Imf::CubeMapFace 0..5, the same order as raster::CubeFace), so row-major the faces simply follow one
// another: rgb[((face · N + row) · N + col) · 3 + c]. With a = 2·col/(N − 1) − 1 and b = 2·row/(N − 1) − 1
// (col to the right, row down within the face), the direction of a texel is (normalised)
//   +X ( 1, −b,  a)   −X (−1, −b, −a)   +Y ( a,  1, −b)
//   −Y ( a, −1,  b)   +Z (−a, −b,  1)   −Z ( a, −b, −1)
// — what Imf::CubeMap::direction(face, dw, p) gives for the image pixel Imf::CubeMap::pixelPosition(face,
// dw, p) (tests/shaders_cpp check this against the library, texel for texel). On the four side faces the
// top row looks up (+Y); seen from the cube's centre in glTF's right-handed frame the faces are NOT
// mirrored, unlike the D3D table of sh_projection.h (a face converts between the two by a horizontal flip).
glm::dvec3 OpenExrCubeTexelDirection(raster::CubeFace face, int face_size_px, int col, int row);

// Exact solid angle of the face rectangle a texel stands for (the same on every face).
double OpenExrCubeTexelSolidAngle(int face_size_px, int col, int row);

// L_i of an OpenEXR cube map; rgb.size() must be 3 · N · 6N (checked; a mismatch aborts).
ShRgb9 ProjectOpenExrCubeToSh(int face_size_px, std::span<const float> rgb);

// --- Lat-long: ImfEnvmap.h LatLongMap --------------------------------------------------------------------
// A W × H image whose column col has longitude λ = π − 2π·col/(W − 1) and row row latitude
// φ = π/2 − π·row/(H − 1) (0 when the size is 1), direction (sin λ cos φ, sin φ, cos λ cos φ): the first
// row is the +Y pole, the last the −Y pole, the first and last columns both the λ = ±π seam (−Z side). The
// same axes as sh_projection.h's equirect, but point samples instead of cells.
glm::dvec3 OpenExrLatLongTexelDirection(int width_px, int height_px, int col, int row);

// Solid angle of the (λ, φ) rectangle a texel stands for: Δλ · (sin φ_top − sin φ_bottom).
double OpenExrLatLongTexelSolidAngle(int width_px, int height_px, int col, int row);

// L_i of an OpenEXR lat-long map; rgb.size() must be 3 · W · H (checked; a mismatch aborts).
ShRgb9 ProjectOpenExrLatLongToSh(int width_px, int height_px, std::span<const float> rgb);

}  // namespace xs::shaders
