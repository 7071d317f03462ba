// The G-buffer normal of AlbedoNormalShader (albedo_normal_shader.h) for the 16 lanes of a block at once, on
// the lane layer (shaders_cpp/lanes/) with run-time dispatch: the normal map's tangent frame (the TANGENT
// varying, or QuadDerivedTangent from the quad's differences), PerturbNormal, DecodeNormalTexel, the
// back-face flip, then normalisation and EncodeGBufferNormal. Owns nothing new: every step is
// layered_material_shader.cpp's (LayeredMaterialQuadSurfaces) and gbuffer_view.cpp's, written with the same
// operations in the same order, branches as exact selections, so every lane has the scalar bits
// (tests/shaders_cpp/pixel/albedo_normal_lanes_test.cpp, every compiled Highway target). Texture sampling
// stays with the caller (the texture unit, per quad).
#pragma once
#include <cstdint>

#include "raster/shader.h"

namespace xs::shaders {

// One block's inputs, [component][lane]. The differences are raster/shader.h's fine ones within each quad
// (value[i | 1] − value[i & ~1] for x, value[i | 2] − value[i & ~2] for y).
struct NormalMapBlock {
  alignas(64) float vertex_normal[3][raster::kBlockLanes];  // the varying, before the back-face flip
  alignas(64) float texel[3][raster::kBlockLanes];          // the normal map's rgb (with normal_map)
  alignas(64) float tangent[4][raster::kBlockLanes];        // the TANGENT varying; w == 0: derived
  alignas(64) float dp_dx[3][raster::kBlockLanes];          // of the world position
  alignas(64) float dp_dy[3][raster::kBlockLanes];
  alignas(64) float duv_dx[2][raster::kBlockLanes];  // of the normal map's uv
  alignas(64) float duv_dy[2][raster::kBlockLanes];
};

// encoded[c][lane] = EncodeGBufferNormal(normalize(n)) ((0, 0, 1) for a zero n), n the shading normal of
// LayeredMaterialQuadSurfaces: the normal-mapped one when `normal_map`, else the vertex normal; both negated
// when `flip` (a back face of a two-sided material). Every lane is computed; only texel, tangent and the
// differences of normal-mapped lanes are read.
void EncodeShadingNormalsBlock(const NormalMapBlock& block, bool normal_map, float normal_scale, bool flip,
                               float encoded[3][raster::kBlockLanes]);

}  // namespace xs::shaders
