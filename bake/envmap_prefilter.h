// Offline prefiltering of environment cube maps into a mip chain for Halo 3's mid-frequency glossy term
// (docs/evidence/halo3.md §4.4; [H3SRC] `environment_mapping.fx`, `cubemap_*.hlsl`, used as a reference
// only). Owns: (a) Halo's separable 11-tap binomial blur in (polar, azimuth) and the δ schedule of the chain,
// (b) a reference prefilter that integrates the Beckmann lobe (cook_torrance.h BeckmannDistributionHalo),
// the roughness ↔ level map both share with the sampler (LOD = 4·m·scale), an RGBM ×256 encode/decode, and
// the conversion to a raster::Texture cube. Does not own: the sampling (shaders_cpp/envmap_sample.h), the
// cube layout and texel solid angles (shaders_cpp/sky_map.h), files.
//
// Layout: shaders::SkyCubeRgb32f (six N × N float RGB faces, D3D face order, per-texel directions from
// CubePixelDirection). Level l of a chain has face size max(1, N >> l).
//
// (a) Binomial blur. Spherical coordinates about the glTF up axis +Y: polar φ ∈ [0, π] from +Y, azimuth
// θ = atan2(z, x); d(φ, θ) = (sin φ cos θ, cos φ, sin φ sin θ). Weights w_k = C(10, k)/1024, k = 0…10 (sum 1,
// variance 2.5 steps²). Pass 1 (polar): out(φ, θ) = Σ w_k in(φ + (k − 5)δ, θ); a φ outside [0, π] continues
// across the pole through the formula for d. Pass 2 (azimuth): Σ w_k in(φ, θ + (k − 5)δ/sin φ), the step
// capped at 2π/10 so the 11 taps never wrap more than once around the pole. Each pass gathers at the output
// texel centres of the target size and reads its input bilinearly within a face (texel centres, clamped to
// the face, no cross-face filtering — the same convention as raster's SampleCubeLevel). The blur is a gather,
// not a scatter, so a constant map stays exactly constant but energy (Σ L·Ω) is preserved only approximately:
// the polar gather along meridians moves a lobe's mass towards smaller latitude circles, a factor of about
// Σ w_k cos((k − 5)δ) = cos¹⁰(δ/2) per pass for a lobe on the equator (other latitudes differ). Measured
// (tests, N = 16 delta on the +Z face): energy 0.973, 0.885, 0.745 at levels 1–3 (δ = 0.098, 0.196, 0.393
// rad); a single blur at δ = 0.06 on N = 32 keeps 0.989 (cos¹⁰(0.03) = 0.9955; tested within 2 %). δ schedule
// (our choice; the sources give the shape, not the numbers): level 0 is the source; level l ≥ 1 blurs level
// l − 1 into face size N_l = max(1, N >> l) with δ_l = π/(4 N_l) = half the angle of a level-l texel at the
// face centre, i.e. one level-(l − 1) texel per tap. Blur widths add in quadrature, so the cumulative
// standard deviation per axis is σ_l = √2.5 · √(Σ_{k≤l} δ_k²) ≈ √(2.5·4/3)·δ_l ≈ 1.83 δ_l: the lobe doubles
// per level, as the mip size halves. Equivalence (tests: one blur of a delta at δ = 0.06 rad, N = 32, against
// BeckmannPrefilterAt over m = 0.04…0.12 in steps of 0.0025): best m = 1.125·δ with a relative L2 error
// of 2.9 % (small-angle theory: Beckmann's lobe over L is ≈ exp(−θ²/(4m²)), per-axis variance 2m²,
// against 2.5δ², so m ≈ √1.25·δ = 1.118·δ; the rest is bilinear resampling). So level l of the binomial chain
// is roughly Beckmann m ≈ 1.125·√(Σ_{k≤l} δ_k²); for N = 16 that is m ≈ 0.110, 0.247, 0.506 at levels 1–3,
// which the shader's linear LOD = 4·m·scale reaches with scale ≈ 2.3, 2.0, 1.5: a geometric δ schedule and a
// linear LOD agree at one roughness only. Halo's own δ numbers are not known (docs/evidence/halo3.md §4.4).
//
// (b) Beckmann reference. For an output direction R, with the usual N = V = R assumption, L's density when
// H is drawn from D(N·H)(N·H) dω_H is D(R·H)/4 (dω_L = 4 (V·H) dω_H, V·H = N·H), so
//   out(R) = Σ_texels in(ω) D(R·H(ω)) Ω(ω) / Σ_texels D(R·H(ω)) Ω(ω),   H = normalize(R + ω), R·ω > −1,
// a deterministic quadrature over every texel of the source level 0 (exact texel solid angles, no random
// numbers); normalising by the same sum makes a constant map exactly constant. The lobe is undersampled when
// it is narrower than a source texel (m ≲ 1/N). Roughness of level l: m_l = l / (4·scale) (the inverse of the
// shader's LOD = 4·m·scale); level 0 is the source. D's floor m ≥ 0.05 applies.
//
// RGBM ×256: decoded rgb = (r, g, b)·a·256 with 8-bit unorm codes (docs/evidence/halo3.md §4.4, "rgb·a·256").
// Encode: values clamped to [0, 256]; a = max(1, ceil(max(r, g, b)·255/256)) / 255 (the smallest multiplier
// that holds the largest channel, at least one code so that black is 0 · 1/255); rgb codes = round-half-up
// (c / (a·256)·255), clamped to 255. Error bound per channel: ≤ ½·a·256/255 ≤ (max_c + 256/255)/510.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "raster/texture.h"
#include "shaders_cpp/sh_basis.h"
#include "shaders_cpp/sky_map.h"

namespace xs::bake {

inline constexpr std::array<double, 11> kBinomialWeights11 = {
    1 / 1024.0,   10 / 1024.0,  45 / 1024.0, 120 / 1024.0, 210 / 1024.0, 252 / 1024.0,
    210 / 1024.0, 120 / 1024.0, 45 / 1024.0, 10 / 1024.0,  1 / 1024.0};

// Bilinear read of a float RGB cube at a direction (face by raster::SelectCubeFace; within-face bilinear at
// texel centres, clamped to the face edge). Double precision.
glm::dvec3 SampleCubeBilinear(const shaders::SkyCubeRgb32f& cube, const glm::dvec3& direction);

// One binomial pass or both, gathered at the texel centres of an out_size cube.
enum class BinomialPass : uint8_t { kPolar, kAzimuth };
shaders::SkyCubeRgb32f BinomialBlurPass(const shaders::SkyCubeRgb32f& in, uint32_t out_size, double delta_rad,
                                        BinomialPass pass);
shaders::SkyCubeRgb32f BinomialBlur(const shaders::SkyCubeRgb32f& in, uint32_t out_size, double delta_rad);
// δ_l = π / (4 max(1, N >> l)) for level l ≥ 1 (the schedule above).
double BinomialDeltaForLevel(uint32_t base_size, uint32_t level);

// Beckmann reference at one direction, and over a whole out_size cube (TBB-parallel over faces·rows; every
// texel is an independent serial sum in a fixed order, so the result is independent of thread count).
glm::dvec3 BeckmannPrefilterAt(const shaders::SkyCubeRgb32f& source, const glm::dvec3& reflect_dir, double m);
// The same at many directions (TBB-parallel, per-direction serial sums: thread-count independent).
std::vector<glm::dvec3> BeckmannPrefilterDirections(const shaders::SkyCubeRgb32f& source,
                                                    const std::vector<glm::dvec3>& reflect_dirs, double m);
shaders::SkyCubeRgb32f BeckmannPrefilter(const shaders::SkyCubeRgb32f& source, uint32_t out_size, double m);
// m_l = level / (4·scale) (0 at level 0).
double RoughnessForLevel(uint32_t level, double env_roughness_scale);

enum class EnvmapPrefilterMethod : uint8_t { kHaloBinomial, kBeckmannReference };
struct EnvmapMipChain {
  std::vector<shaders::SkyCubeRgb32f> levels;  // levels[l].face_size_px = max(1, N >> l)
};
// Full chain down to 1 × 1 (or level_count levels if nonzero). Aborts on an empty or inconsistent source.
EnvmapMipChain PrefilterEnvmap(const shaders::SkyCubeRgb32f& source, EnvmapPrefilterMethod method,
                               uint32_t level_count = 0, double env_roughness_scale = 1.0);

// Halo's `cubemap_divide` (docs/evidence/halo3.md §4.4: "divides one cube map by another; probably used to
// normalise a cube map by its own low-frequency version"), our reading: every texel of every level divided,
// per channel, by the order-2 SH reconstruction of the same lighting along the texel's direction, floored at
// `floor_fraction` × the SH's DC radiance (c0·Y0) so that ringing near zero cannot blow a texel up. The
// shader then multiplies by the SH area-specular level (envmap_sample.h), so the cube supplies only the
// shape: a constant environment becomes exactly 1 everywhere (up to the SH's own rounding).
EnvmapMipChain DivideEnvmapBySh(const EnvmapMipChain& chain, const shaders::ShRgb9& radiance_sh,
                                double floor_fraction = 1e-2);

// Solid-angle weighted Σ L·Ω per channel (the "energy" the tests compare).
glm::dvec3 CubeEnergy(const shaders::SkyCubeRgb32f& cube);

// RGBM ×256 as above.
inline constexpr double kRgbmRange = 256.0;
std::array<uint8_t, 4> EncodeRgbm256(const glm::dvec3& rgb);
glm::dvec3 DecodeRgbm256(const std::array<uint8_t, 4>& rgbm);

// The chain as a raster cube: k_32_32_32_32_FLOAT with alpha 1, or k_8_8_8_8 RGBM codes (the shader decodes
// rgb·a·256; envmap_sample.h EnvmapEncoding::kRgbm256).
raster::Texture EnvmapChainToTextureF32(const EnvmapMipChain& chain);
raster::Texture EnvmapChainToTextureRgbm(const EnvmapMipChain& chain);

}  // namespace xs::bake
