// Sky maps: a sky model (Preetham or CIE clear, optionally with the sun's disk, ground below the horizon)
// rendered into an equirectangular (latitude-longitude) image and into a cube map, as plain float RGB arrays
// in scene radiance units, for the SH projection and prefiltering in bake/. Owns: the two layouts' exact
// pixel ↔ direction mappings and per-pixel solid angles, the sky-map parameters, and the area integration
// of the sun's disk over pixels. Does not own: the sky formulas (sky_preetham.h, sky_cie_clear.h,
// sun_disk.h), SH projection, texture creation (raster/texture.h MakeCubeFromF32 takes these faces once an
// alpha channel is added) or files.
// Directions are glTF world directions (+Y up, right-handed), double precision; need not be unit length
// unless stated. Images: row-major, top row first, 3 floats per pixel: rgb[(y · width + x) · 3 + c].
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "raster/sampler.h"
#include "shaders_cpp/math/sky_cie_clear.h"
#include "shaders_cpp/math/sky_preetham.h"
#include "shaders_cpp/math/sun_disk.h"

namespace xs::shaders {

struct SkyImageRgb32f {
  uint32_t width_px = 0;
  uint32_t height_px = 0;
  std::vector<float> rgb;  // width_px · height_px · 3
};

// Six square N × N faces stored one after the other in raster::CubeFace (D3DCUBEMAP_FACES) order +X, −X, +Y,
// −Y, +Z, −Z, each top row first: rgb[((face · N + y) · N + x) · 3 + c], 6 · N · N · 3 floats in all.
struct SkyCubeRgb32f {
  uint32_t face_size_px = 0;
  std::vector<float> rgb;
  size_t FaceOffset(uint32_t face) const {
    return static_cast<size_t>(face) * face_size_px * face_size_px * 3;
  }
  std::span<const float> Face(uint32_t face) const {
    return std::span<const float>(rgb).subspan(FaceOffset(face), FaceOffset(1));  // FaceOffset(1): one face
  }
};

// --- Equirectangular layout ------------------------------------------------------------------------------
// OpenEXR's latitude-longitude convention (ImfEnvmap.h, LatLongMap): latitude φ ∈ [−π/2, π/2] with +π/2 along
// +Y; longitude λ ∈ [−π, π] with λ = 0 along +Z and λ = +π/2 along +X; direction
//   d(φ, λ) = (sin λ · cos φ, sin φ, cos λ · cos φ).
// Image coordinates (u, v) ∈ [0, 1]² (u to the right, v down) map linearly and decreasingly:
//   λ = π · (1 − 2u),  φ = π · (1/2 − v),
// so the left edge is λ = +π (−Z), u = 1/4 is +X, the centre column edge u = 1/2 is +Z, u = 3/4 is −X; the
// top edge is the +Y pole. Seen from inside, the image is not mirrored (+X lies to the left of +Z for a
// viewer facing +Z with +Y up, as on the image). Pixels are CELLS: pixel (x, y) covers u ∈ [x/W, (x+1)/W], v
// ∈ [y/H, (y+1)/H] and is sampled at its centre u = (x + ½)/W, v = (y + ½)/H, so the W × H cells tile the
// sphere exactly (what SH projection needs). ImfEnvmap's LatLongMap::direction instead puts pixel index i at
// u = i/(W − 1) (first and last columns both on the ±π seam, first and last rows on the poles); the
// continuous map above is the same, the samples are half a pixel apart from it. W = 2H gives square cells at
// the equator; any W, H ≥ 1 work.

// d(u, v) as above, unit length.
glm::dvec3 EquirectDirection(double u, double v);
// The inverse: λ = atan2(x, z), φ = atan2(y, √(x² + z²)); u = ½ − λ/(2π) ∈ [0, 1], v = ½ − φ/π ∈ [0, 1]. The
// seam direction (x = +0, z < 0) gives u = 0, (x = −0, z < 0) u = 1; the poles give u = ½; zero gives (½, ½).
glm::dvec2 EquirectUv(const glm::dvec3& direction);
// Pixel centre direction and the pixel that contains a direction (x = ⌊u·W⌋, y = ⌊v·H⌋, clamped to the
// image).
glm::dvec3 EquirectPixelDirection(uint32_t x, uint32_t y, uint32_t width_px, uint32_t height_px);
glm::uvec2 EquirectPixelOf(const glm::dvec3& direction, uint32_t width_px, uint32_t height_px);
// Exact solid angle of any pixel in row y: (2π/W) · (cos(πy/H) − cos(π(y+1)/H)). Rows sum to 4π.
double EquirectPixelSolidAngleSr(uint32_t y, uint32_t width_px, uint32_t height_px);

// --- Cube layout -----------------------------------------------------------------------------------------
// Face orientation is raster::SelectCubeFace's table (the D3D / OpenGL cube-map table), applied to glTF world
// directions unchanged, so a face written here samples back through raster's texture unit texel for texel.
// Texel (x, y) of an N × N face has centre (u, v) = ((x + ½)/N, (y + ½)/N) and s = 2u − 1, t = 2v − 1
// (x to the right, y down, top row first). Unnormalised directions:
//   +X (1, −t, −s)   −X (−1, −t, s)   +Y (s, 1, t)   −Y (s, −1, −t)   +Z (s, −t, 1)   −Z (−s, −t, −1)
// So on the four side faces the top row looks up (+Y) and the right edge of +X is −Z, of +Z is +X, of −X is
// +Z, of −Z is −X; the top row of +Y looks towards −Z, the top row of −Y towards +Z. Because D3D's table was
// made for a left-handed world, every face seen from the cube's centre in this right-handed world appears
// mirrored left-right; that is harmless while writer and sampler share the table, but a face exchanged with a
// left-handed tool must be flipped horizontally (or z negated).

// Unit direction through face point (u, v) ∈ [0, 1]².
glm::dvec3 CubeFaceDirection(raster::CubeFace face, double u, double v);
glm::dvec3 CubePixelDirection(raster::CubeFace face, uint32_t x, uint32_t y, uint32_t face_size_px);
// Exact solid angle of texel (x, y) (the same on every face): with A(s, t) = atan2(s·t, √(s² + t² + 1)),
// Ω = A(s0, t0) − A(s0, t1) − A(s1, t0) + A(s1, t1) over the texel's corners. Each face sums to 4π/6.
double CubePixelSolidAngleSr(uint32_t x, uint32_t y, uint32_t face_size_px);

// --- What is rendered ------------------------------------------------------------------------------------

enum class SkyModel : uint8_t { kPreetham, kCieClear };

struct SkyMapParams {
  SkyModel model = SkyModel::kPreetham;
  // Towards the sun. Default 45° elevation in the +Z azimuth: a choice, not a source.
  glm::dvec3 sun_direction{0.0, 0.70710678118654752, 0.70710678118654752};
  double turbidity = 3.0;  // Preetham; also picks the CIE default zenith luminance
  PreethamPrecision preetham_precision = PreethamPrecision::kPaper4Decimals;
  CieClearSkyForm cie_form = CieClearSkyForm::kCie1973;
  // CIE clear sky zenith luminance in kcd/m²; absent: Preetham's Y_z(turbidity, θ_s), so both models can be
  // compared at one brightness. The CIE sky has no colour: it is rendered as D65 grey, RGB = (L, L, L).
  std::optional<double> cie_zenith_luminance_kcd_m2;
  // The sun's disk, area-integrated per pixel and added to the sky. Absent by default: a scene that also has
  // the sun as a directional light (KHR_lights_punctual) would otherwise count it twice.
  std::optional<SunDisk> sun_disk;
  // Linear Rec.709 radiance in kcd/m² for every direction with y < 0 (black by default). The sun's disk is
  // hidden below the horizon too. Directions with y = 0 exactly are sky.
  glm::dvec3 ground_rgb_kcd_m2{0.0, 0.0, 0.0};
  double scene_radiance_per_kcd_m2 = kSceneRadiancePerKcdM2;  // output = kcd/m² value × this
};

// The sky (or ground) without the sun's disk, set up once from the parameters. Aborts on parameters the
// models reject (turbidity outside [1, 30], zero or non-finite sun direction, negative or non-finite scale).
class SkyEvaluator {
 public:
  explicit SkyEvaluator(const SkyMapParams& params);
  // Linear Rec.709 scene radiance along `direction` (clamped ≥ 0).
  glm::dvec3 RadianceRgb(const glm::dvec3& direction) const;
  const SkyMapParams& Params() const { return params_; }

 private:
  SkyMapParams params_;
  PreethamSky preetham_;
  double cie_zenith_kcd_m2_ = 0.0;
};

// Each pixel holds the sky at its centre direction (sky models are smooth: no supersampling) plus, if
// enabled, the disk's radiance times the fraction of the pixel's solid angle the disk covers above the
// horizon. Sizes must be 1 … 16384 per side.
SkyImageRgb32f RenderSkyEquirect(const SkyMapParams& params, uint32_t width_px, uint32_t height_px);
SkyCubeRgb32f RenderSkyCube(const SkyMapParams& params, uint32_t face_size_px);

// Adds luminance × tint × covered fraction × scale to every pixel the disk touches. The covered fraction is
// the disk's solid angle within the pixel, above the horizon, over the pixel's: integrated by a quadtree in
// the layout's parameters ((λ, φ) or (s, t)) whose nodes are counted whole when a rigorous bound on their
// angular radius puts them wholly inside the disk, dropped when wholly outside (or below the horizon), and
// split until that bound is r/256, where a leaf counts with a linear edge ramp (sky_test: within 5e−5
// of 2π(1 − cos r) on maps from 8² cube faces to 1024 × 512). Candidates: the disk's exact latitude band and
// longitude span (equirect); texels whose centre lies within r + √2/N of the sun (cube). The radius must lie
// in (0, π/2).
void AddSunDiskEquirect(SkyImageRgb32f& image, const glm::dvec3& sun_direction, const SunDisk& disk,
                        double scene_radiance_per_kcd_m2);
void AddSunDiskCube(SkyCubeRgb32f& cube, const glm::dvec3& sun_direction, const SunDisk& disk,
                    double scene_radiance_per_kcd_m2);

}  // namespace xs::shaders
