// The texture unit's filtering: the bilinear weighted sums and truncated sub-texel weights, addressing
// outside [0, 1], LOD from quad derivatives and mip selection, trilinear, cube-face selection and sampling,
// and results that do not depend on thread or order. Expected values are written out here from the rules
// (docs/evidence/xenos.md §6, §7 vectors, hand arithmetic in the comments), not by calling the code under
// test. Texel decode per format is in texture_test.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <thread>
#include <vector>

#include "raster/texture.h"
#include "tests/raster/texture_test_util.h"

namespace xs::raster {
namespace {

using texture_test::Bits;
using texture_test::LinearClamp;
using texture_test::PointClamp;
using texture_test::RedF32;

// Every level l of a w x h fp32 texture filled with the constant l.
Texture LevelIndexTexture(uint32_t w, uint32_t h) {
  std::vector<TextureLevel> levels;
  for (uint32_t l = 0; l < FullMipLevelCount(w, h); ++l) {
    const uint32_t lw = std::max(1u, w >> l), lh = std::max(1u, h >> l);
    std::vector<float> rgba(std::size_t{lw} * lh * 4, static_cast<float>(l));
    levels.push_back({lw, lh, EncodeLevelF32(TextureFormat::k_32_32_32_32_FLOAT, rgba, lw, lh)});
  }
  return MakeTexture2DFromLevels(TextureFormat::k_32_32_32_32_FLOAT, std::move(levels));
}

// --- Bilinear
// -------------------------------------------------------------------------------------------------

TEST(Texture, BilinearIsTheWeightedSumOfFourTexels) {
  const Texture t = RedF32(2, 2, {1.0f, 2.0f, 4.0f, 8.0f});
  // u = 0.375: t = 0.375 * 2 - 0.5 = 0.25 -> taps x 0, 1, wx = 0.25; v = 0.625: wy = 0.75.
  const double wx = 0.25, wy = 0.75;
  const double expected =
      (1 - wx) * (1 - wy) * 1 + wx * (1 - wy) * 2 + (1 - wx) * wy * 4 + wx * wy * 8;  // 4.0625
  const formats::Float4 got = SampleLevel(t, LinearClamp(), 0.375f, 0.625f, 0.0f);
  EXPECT_EQ(got[0], static_cast<float>(expected));
  EXPECT_EQ(got[3], 1.0f);
  // At a texel centre the filter returns the texel itself.
  EXPECT_EQ(SampleLevel(t, LinearClamp(), 0.75f, 0.25f, 0.0f)[0], 2.0f);
  // Halfway between all four: the plain average (1 + 2 + 4 + 8) / 4.
  EXPECT_EQ(SampleLevel(t, LinearClamp(), 0.5f, 0.5f, 0.0f)[0], 3.75f);
}

TEST(Texture, SubtexelBitsTruncateTheWeights) {
  const Texture t = RedF32(2, 1, {0.0f, 1.0f});
  SamplerState s = LinearClamp();
  // u = 0.4: t = 0.8 - 0.5 = 0.3 (binary32: 0.30000001) -> weight ~0.3; with 2 bits -> 0.25.
  EXPECT_NEAR(SampleLevel(t, s, 0.4f, 0.5f, 0.0f)[0], 0.3f, 1e-6f);
  s.model.subtexel_bits = 2;
  EXPECT_EQ(SampleLevel(t, s, 0.4f, 0.5f, 0.0f)[0], 0.25f);
}

// --- Addressing
// ------------------------------------------------------------------------------------------------

// The texel index each mode reads for i in [-12, 12) on a 4-texel axis, written out as sequences.
TEST(Texture, AddressModesOutsideTheLevel) {
  const uint32_t n = 4;
  for (int32_t i = -12; i < 12; ++i) {
    const int32_t wrap[] = {0, 1, 2, 3};
    const int32_t mirror[] = {0, 1, 2, 3, 3, 2, 1, 0};  // period 8
    const uint32_t k4 = static_cast<uint32_t>((i + 120) % 4), k8 = static_cast<uint32_t>((i + 120) % 8);
    EXPECT_EQ(AddressTexel(AddressMode::kRepeat, i, n), static_cast<uint32_t>(wrap[k4])) << i;
    EXPECT_EQ(AddressTexel(AddressMode::kMirroredRepeat, i, n), static_cast<uint32_t>(mirror[k8])) << i;
    const int32_t once = i >= 0 ? std::min(i, 3) : std::min(-i - 1, 3);  // -1 -> 0, -2 -> 1, ...
    EXPECT_EQ(AddressTexel(AddressMode::kMirrorClampToEdge, i, n), static_cast<uint32_t>(once)) << i;
    EXPECT_EQ(AddressTexel(AddressMode::kClampToEdge, i, n), static_cast<uint32_t>(std::clamp(i, 0, 3))) << i;
    EXPECT_EQ(AddressTexel(AddressMode::kClampToBorder, i, n).has_value(), i >= 0 && i < 4) << i;
  }
}

TEST(Texture, SampledCoordinatesOutsideZeroOne) {
  const Texture t = RedF32(4, 1, {10.0f, 11.0f, 12.0f, 13.0f});
  SamplerState s = PointClamp();
  const auto at = [&](AddressMode mode, float u) {
    s.address_u = mode;
    return SampleLevel(t, s, u, 0.5f, 0.0f)[0];
  };
  // u = 1.125 -> texel 4; u = -0.125 -> texel -1; u = -0.625 -> texel -3; u = 2.375 -> texel 9.
  EXPECT_EQ(at(AddressMode::kRepeat, 1.125f), 10.0f);
  EXPECT_EQ(at(AddressMode::kRepeat, -0.125f), 13.0f);
  EXPECT_EQ(at(AddressMode::kMirroredRepeat, 1.125f), 13.0f);
  EXPECT_EQ(at(AddressMode::kMirroredRepeat, -0.125f), 10.0f);
  EXPECT_EQ(at(AddressMode::kMirroredRepeat, 2.375f), 11.0f);      // 9 mod 8 = 1
  EXPECT_EQ(at(AddressMode::kMirrorClampToEdge, -0.625f), 12.0f);  // -3 -> 2
  EXPECT_EQ(at(AddressMode::kMirrorClampToEdge, 2.375f), 13.0f);
  EXPECT_EQ(at(AddressMode::kClampToEdge, -0.625f), 10.0f);
  EXPECT_EQ(at(AddressMode::kClampToEdge, 2.375f), 13.0f);
  s.border_color = BorderColorValue(BorderColor::k_ABGR_White);
  EXPECT_EQ(at(AddressMode::kClampToBorder, 1.125f), 1.0f);
  EXPECT_EQ(at(AddressMode::kClampToBorder, 0.875f), 13.0f);
  // Bilinear at u = 0 with a black border: t = -0.5, taps -1 (border 0) and 0 (10), weight 0.5 -> 5.
  s.mag_filter = TextureFilter::kLinear;
  s.border_color = BorderColorValue(BorderColor::k_ABGR_Black);
  EXPECT_EQ(at(AddressMode::kClampToBorder, 0.0f), 5.0f);
  EXPECT_EQ(at(AddressMode::kClampToEdge, 0.0f), 10.0f);
  EXPECT_EQ(at(AddressMode::kRepeat, 0.0f), 11.5f);  // taps 3 (13) and 0 (10)
  // NaN and huge coordinates still read a texel.
  EXPECT_EQ(at(AddressMode::kClampToEdge, std::nanf("")), 10.0f);
  EXPECT_EQ(at(AddressMode::kClampToEdge, 1e30f), 13.0f);
}

// --- LOD and mips
// ----------------------------------------------------------------------------------------------

TEST(Texture, DeterministicLog2) {
  for (int e = -140; e <= 127; ++e)
    EXPECT_EQ(Log2Deterministic(std::ldexp(1.0, e)), static_cast<double>(e)) << e;
  for (double x : {1.5, 3.0, 10.0, 0.1, 1e-30, 7e37, 1.41421356, 1.41421357})
    EXPECT_NEAR(Log2Deterministic(x), std::log2(x), 1e-13) << x;
  EXPECT_EQ(LodFromRhoSquared(32.0f), 2.5f);
  EXPECT_EQ(LodFromRhoSquared(0.0f), -INFINITY);
  EXPECT_TRUE(std::isnan(LodFromRhoSquared(NAN)));
}

TEST(Texture, FootprintIsTheLargerDerivativeLength) {
  // (du/dx W, dv/dx H) = (3, 4) -> 25; (du/dy W, dv/dy H) = (0, 2) -> 4.
  EXPECT_EQ(FootprintSquared(3.0f / 16, 4.0f / 8, 0.0f, 2.0f / 8, 16, 8), 25.0f);
  EXPECT_EQ(FootprintSquared(0.0f, 0.0f, 1.0f / 16, 1.0f / 8, 16, 8), 2.0f);
}

// A quad whose u step per pixel is `du` and v step `dv` (an affine mapping).
void AffineQuad(float du_x, float dv_x, float du_y, float dv_y, float u[4], float v[4]) {
  const float u0 = 0.3125f, v0 = 0.40625f;
  u[0] = u0, v[0] = v0;
  u[1] = u0 + du_x, v[1] = v0 + dv_x;
  u[2] = u0 + du_y, v[2] = v0 + dv_y;
  u[3] = u0 + du_x + du_y, v[3] = v0 + dv_x + dv_y;
}

TEST(Texture, QuadLodPicksTheExpectedLevel) {
  const Texture t = LevelIndexTexture(16, 16);  // levels 0..4, each filled with its index
  SamplerState s = LinearClamp();
  s.mip_filter = MipFilter::kPoint;
  float u[4], v[4];
  formats::Float4 out[4];
  // 4 texels per pixel along x (du/dx = 4/16): rho = 4 -> LOD 2.
  AffineQuad(4.0f / 16, 0.0f, 0.0f, 1.0f / 16, u, v);
  SampleQuad(t, s, u, v, 0.0f, out);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(out[i][0], 2.0f) << i;
  // The y derivative can be the larger: dv/dy = 8/16 -> LOD 3.
  AffineQuad(1.0f / 16, 0.0f, 0.0f, 8.0f / 16, u, v);
  SampleQuad(t, s, u, v, 0.0f, out);
  EXPECT_EQ(out[0][0], 3.0f);
  // Instruction bias and sampler bias add; max_lod clamps; beyond the chain clamps to the last level.
  AffineQuad(4.0f / 16, 0.0f, 0.0f, 0.0f, u, v);
  SampleQuad(t, s, u, v, 1.0f, out);
  EXPECT_EQ(out[0][0], 3.0f);
  s.lod_bias = 5.0f;
  SampleQuad(t, s, u, v, 0.0f, out);
  EXPECT_EQ(out[0][0], 4.0f);
  s.lod_bias = 0.0f;
  s.max_lod = 1.0f;
  SampleQuad(t, s, u, v, 0.0f, out);
  EXPECT_EQ(out[0][0], 1.0f);
  s.max_lod = 1000.0f;
  s.min_lod = 3.0f;
  SampleQuad(t, s, u, v, 0.0f, out);
  EXPECT_EQ(out[0][0], 3.0f);
  // No mips (kBaseMap): always level 0.
  s.min_lod = 0.0f;
  s.mip_filter = MipFilter::kBaseMap;
  SampleQuad(t, s, u, v, 0.0f, out);
  EXPECT_EQ(out[0][0], 0.0f);
}

TEST(Texture, TrilinearBlendsTwoLevelsByTheFraction) {
  const Texture t = LevelIndexTexture(16, 16);
  SamplerState s = LinearClamp();
  s.mip_filter = MipFilter::kLinear;
  float u[4], v[4];
  formats::Float4 out[4];
  // du/dx = dv/dx = 4/16: rho^2 = 4^2 + 4^2 = 32 -> LOD 2.5 -> halfway between levels 2 and 3.
  AffineQuad(4.0f / 16, 4.0f / 16, 0.0f, 0.0f, u, v);
  SampleQuad(t, s, u, v, 0.0f, out);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(out[i][0], 2.5f) << i;
  EXPECT_EQ(SampleLevel(t, s, 0.5f, 0.5f, 1.25f)[0], 1.25f);
  EXPECT_EQ(SampleLevel(t, s, 0.5f, 0.5f, 3.75f)[0], 3.75f);
  EXPECT_EQ(SampleLevel(t, s, 0.5f, 0.5f, 9.0f)[0], 4.0f);  // the last level has no next one
  // Mip point rounds to the nearest level: floor(lod + 0.5).
  s.mip_filter = MipFilter::kPoint;
  EXPECT_EQ(SampleLevel(t, s, 0.5f, 0.5f, 2.49f)[0], 2.0f);
  EXPECT_EQ(SampleLevel(t, s, 0.5f, 0.5f, 2.5f)[0], 3.0f);
  // LOD fraction bits truncate: 1.3 with 2 bits -> 1.25.
  s.mip_filter = MipFilter::kLinear;
  s.model.lod_fraction_bits = 2;
  EXPECT_EQ(SampleLevel(t, s, 0.5f, 0.5f, 1.3f)[0], 1.25f);
}

TEST(Texture, MagnificationUsesTheMagFilter) {
  const Texture t = RedF32(2, 1, {0.0f, 1.0f});
  SamplerState s = PointClamp();
  s.mag_filter = TextureFilter::kLinear;                        // min stays point
  EXPECT_EQ(SampleLevel(t, s, 0.375f, 0.5f, -1.0f)[0], 0.25f);  // magnified: bilinear, t = 0.25
  EXPECT_EQ(SampleLevel(t, s, 0.375f, 0.5f, 0.0f)[0], 0.25f);   // LOD 0 counts as magnification
  EXPECT_EQ(SampleLevel(t, s, 0.375f, 0.5f, 0.5f)[0], 0.0f);    // minified (single level): point
}

TEST(Texture, FineAndCoarseDerivativesDifferOnANonAffineQuad) {
  const Texture t = LevelIndexTexture(16, 16);
  SamplerState s = LinearClamp();
  s.mip_filter = MipFilter::kPoint;
  // Top row steps 1 texel in u, bottom row 4 texels; v steps 1 texel.
  const float u[4] = {0.25f, 0.25f + 1.0f / 16, 0.25f, 0.25f + 4.0f / 16};
  const float v[4] = {0.25f, 0.25f, 0.25f + 1.0f / 16, 0.25f + 1.0f / 16};
  formats::Float4 out[4];
  SampleQuad(t, s, u, v, 0.0f, out);  // fine: lanes 2, 3 use the bottom row's ddx (rho 4 -> LOD 2)
  EXPECT_EQ(out[0][0], 0.0f);
  EXPECT_EQ(out[2][0], 2.0f);
  s.model.derivatives = QuadDerivatives::kCoarse;
  SampleQuad(t, s, u, v, 0.0f, out);  // coarse: every lane uses lane 0's (rho 1 -> LOD 0)
  EXPECT_EQ(out[2][0], 0.0f);
}

// --- Cube maps
// -------------------------------------------------------------------------------------------------

TEST(Texture, CubeFaceSelectionForTheSixAxes) {
  struct Axis {
    float x, y, z;
    CubeFace face;
  };
  for (const Axis& a : {Axis{1, 0, 0, CubeFace::kPositiveX}, Axis{-1, 0, 0, CubeFace::kNegativeX},
                        Axis{0, 1, 0, CubeFace::kPositiveY}, Axis{0, -1, 0, CubeFace::kNegativeY},
                        Axis{0, 0, 1, CubeFace::kPositiveZ}, Axis{0, 0, -1, CubeFace::kNegativeZ}}) {
    const CubeFaceCoord c = SelectCubeFace(a.x, a.y, a.z);
    EXPECT_EQ(c.face, a.face);
    EXPECT_EQ(c.u, 0.5f);
    EXPECT_EQ(c.v, 0.5f);
  }
}

TEST(Texture, CubeFaceCoordinatesFollowTheTable) {
  // Direction with |major| = 2 and the two minor components 0.5 and -1 (so sc/|ma|, tc/|ma| in {0.25, -0.5}).
  // Expected (sc, tc) per face from the OpenGL/D3D table, u = (sc/2 + 1)/2, v = (tc/2 + 1)/2.
  struct Row {
    float x, y, z;
    CubeFace face;
    float sc, tc;
  };
  const Row rows[] = {
      {2, 0.5f, -1, CubeFace::kPositiveX, 1, -0.5f},    // sc = -z, tc = -y
      {-2, 0.5f, -1, CubeFace::kNegativeX, -1, -0.5f},  // sc = +z, tc = -y
      {0.5f, 2, -1, CubeFace::kPositiveY, 0.5f, -1},    // sc = +x, tc = +z
      {0.5f, -2, -1, CubeFace::kNegativeY, 0.5f, 1},    // sc = +x, tc = -z
      {0.5f, -1, 2, CubeFace::kPositiveZ, 0.5f, 1},     // sc = +x, tc = -y
      {0.5f, -1, -2, CubeFace::kNegativeZ, -0.5f, 1},   // sc = -x, tc = -y
  };
  for (const Row& r : rows) {
    const CubeFaceCoord c = SelectCubeFace(r.x, r.y, r.z);
    EXPECT_EQ(c.face, r.face);
    EXPECT_EQ(c.u, (r.sc / 2 + 1) / 2) << static_cast<int>(r.face);
    EXPECT_EQ(c.v, (r.tc / 2 + 1) / 2) << static_cast<int>(r.face);
  }
}

TEST(Texture, CubeNearEdgesAndTies) {
  // Just inside +X next to +Y: still +X, v near 0 (top edge: tc = -y).
  const CubeFaceCoord near_top = SelectCubeFace(1.0f, 0.999f, 0.0f);
  EXPECT_EQ(near_top.face, CubeFace::kPositiveX);
  EXPECT_NEAR(near_top.v, 0.0005f, 1e-6f);
  EXPECT_EQ(SelectCubeFace(0.999f, 1.0f, 0.0f).face, CubeFace::kPositiveY);
  EXPECT_EQ(SelectCubeFace(0.0f, -0.999f, -1.0f).face, CubeFace::kNegativeZ);
  EXPECT_EQ(SelectCubeFace(-1.0f, 0.0f, 0.9999f).face, CubeFace::kNegativeX);
  // Ties: Z over Y and X, Y over X.
  EXPECT_EQ(SelectCubeFace(1, 1, 0).face, CubeFace::kPositiveY);
  EXPECT_EQ(SelectCubeFace(1, 0, 1).face, CubeFace::kPositiveZ);
  EXPECT_EQ(SelectCubeFace(0, -1, 1).face, CubeFace::kPositiveZ);
  EXPECT_EQ(SelectCubeFace(-1, -1, -1).face, CubeFace::kNegativeZ);
  // Exact edge between +X and +Y, a tie: +Y, at its right... u = (x/|y| + 1)/2 = 1, v = (z/|y| + 1)/2 = 0.5.
  const CubeFaceCoord edge = SelectCubeFace(1, 1, 0);
  EXPECT_EQ(edge.u, 1.0f);
  EXPECT_EQ(edge.v, 0.5f);
  // Degenerate directions are total.
  EXPECT_EQ(SelectCubeFace(0, 0, 0).u, 0.5f);
  EXPECT_EQ(SelectCubeFace(0, 0, -0.0f).face, CubeFace::kPositiveZ);
}

Texture FaceIndexCube(uint32_t size) {
  std::array<std::vector<float>, 6> data;
  std::array<std::span<const float>, 6> spans;
  for (int f = 0; f < 6; ++f) {
    data[f].assign(std::size_t{size} * size * 4, static_cast<float>(f + 1));
    spans[f] = data[f];
  }
  return MakeCubeFromF32(TextureFormat::k_32_32_32_32_FLOAT, spans, size, true);
}

TEST(Texture, CubeSamplingReadsTheSelectedFace) {
  const Texture t = FaceIndexCube(8);
  SamplerState s = LinearClamp();
  EXPECT_EQ(SampleCubeLevel(t, s, 1, 0, 0, 0)[0], 1.0f);
  EXPECT_EQ(SampleCubeLevel(t, s, -1, 0.2f, 0, 0)[0], 2.0f);
  EXPECT_EQ(SampleCubeLevel(t, s, 0, 1, 0.99f, 0)[0], 3.0f);
  EXPECT_EQ(SampleCubeLevel(t, s, 0, -1, 0, 0)[0], 4.0f);
  EXPECT_EQ(SampleCubeLevel(t, s, 0.5f, 0.5f, 1, 0)[0], 5.0f);
  EXPECT_EQ(SampleCubeLevel(t, s, 0, 0, -1, 0)[0], 6.0f);
}

TEST(Texture, CubeQuadLodFromProjectedDerivatives) {
  // 16 x 16 faces, every level of every face filled with its level index.
  std::vector<std::vector<TextureLevel>> faces(6);
  for (auto& face : faces) face = LevelIndexTexture(16, 16).faces[0];
  const Texture t = MakeCubeFromLevels(TextureFormat::k_32_32_32_32_FLOAT, std::move(faces));
  SamplerState s = LinearClamp();
  s.mip_filter = MipFilter::kPoint;
  // On +Z at the centre, u = (x + 1)/2: a step of 1/4 in x is 1/8 in u = 2 texels -> LOD 1.
  const float x[4] = {0.0f, 0.25f, 0.0f, 0.25f}, y[4] = {0.0f, 0.0f, 0.25f, 0.25f}, z[4] = {1, 1, 1, 1};
  formats::Float4 out[4];
  SampleCubeQuad(t, s, x, y, z, 0.0f, out);
  EXPECT_EQ(out[0][0], 1.0f);
  // The same directions scaled by 4 (a longer vector, same points on the face): same LOD.
  const float x4[4] = {0.0f, 1.0f, 0.0f, 1.0f}, y4[4] = {0.0f, 0.0f, 1.0f, 1.0f}, z4[4] = {4, 4, 4, 4};
  SampleCubeQuad(t, s, x4, y4, z4, 0.0f, out);
  EXPECT_EQ(out[0][0], 1.0f);
}

// --- Determinism
// -----------------------------------------------------------------------------------------------

TEST(Texture, ResultsDoNotDependOnThreadOrOrder) {
  std::vector<float> rgba;
  for (int i = 0; i < 32 * 32; ++i) {
    const auto fi = static_cast<float>(i);
    rgba.insert(rgba.end(), {fi * 0.01f, 1.0f / (1.0f + fi), 0.5f, 1.0f});
  }
  const Texture t = MakeTexture2DFromF32(TextureFormat::k_16_16_16_16_FLOAT, rgba, 32, 32, true);
  SamplerState s = LinearClamp();
  s.mip_filter = MipFilter::kLinear;
  s.address_u = AddressMode::kMirroredRepeat;
  const auto run = [&](bool reverse, std::vector<uint32_t>& bits) {
    bits.assign(4 * 4 * 200, 0);
    for (int k = 0; k < 200; ++k) {
      const int q = reverse ? 199 - k : k;
      const auto fq = static_cast<float>(q);
      const float u0 = fq * 0.013f - 0.7f, v0 = fq * 0.007f;
      float u[4], v[4];
      AffineQuad(0.01f + fq * 1e-4f, 0.003f, -0.002f, 0.02f, u, v);
      for (int i = 0; i < 4; ++i) u[i] += u0, v[i] += v0;
      formats::Float4 out[4];
      SampleQuad(t, s, u, v, 0.25f, out);
      for (int i = 0; i < 4; ++i)
        for (int c = 0; c < 4; ++c) bits[(q * 4 + i) * 4 + c] = Bits(out[i][c]);
    }
  };
  std::vector<uint32_t> serial, reversed, threaded;
  run(false, serial);
  run(true, reversed);
  std::thread worker([&] { run(false, threaded); });
  worker.join();
  EXPECT_EQ(serial, reversed);
  EXPECT_EQ(serial, threaded);
}

}  // namespace
}  // namespace xs::raster
