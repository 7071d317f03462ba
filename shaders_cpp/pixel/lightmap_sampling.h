// Sampling a light-map page at a pixel's uv1 (varying 2 zw, layered_material_shader.h), as Halo's
// light-mapped pixel shader fetches its texel (docs/evidence/halo3.md §7, lightmap_sampling.fx). Owns: the
// page sources (float texels, or DXT5 luvw texture pairs through raster's texture unit) and their filtering.
// Does not own: what a texel means (lightmap_decode.h), how the material uses it (material.h
// MaterialLightmapTexel), the files (frame/lightmap_frame.h reads bakes), the bake (bake/lightmap/).
//
// Filtering of FloatLightmapPage: bilinear on the float texels with clamp-to-edge, texel (x, y) centred at
// ((x + 0.5)/w, (y + 0.5)/h) — the bake's texel centres (bake/lightmap/lightmap_layout.h page coordinates) —
// so a uv at a texel centre returns that texel exactly. With s = u·w − 0.5, x0 = floor(s), fx = s − x0
// (likewise y), each channel is (t00·(1 − fx) + t10·fx)·(1 − fy) + (t01·(1 − fx) + t11·fx)·fy in binary32,
// each operation rounded to nearest even (no contraction). No mips: a light-map page is minified little in
// these frames, and the bake writes none. Why not a hardware format: these are the bake's own binary32
// values, the reference the compressed form is measured against; the texture unit would have to round them
// to FP16 first (Halo's early layout, 11 significant bits per coefficient), or filter 32-bit floats, which
// the sources do not establish the Xenos texture unit does (docs/evidence/xenos.md §6.2: filtering precision
// unknown). The DXT5 pages (Dxt5LightmapPage) are the hardware path.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "raster/sampler.h"
#include "raster/texture.h"
#include "shaders_cpp/math/lightmap_decode.h"
#include "shaders_cpp/math/material.h"
#include "shaders_cpp/math/material_lanes.h"

namespace xs::shaders {

// One page of a light map, sampled per pixel. Implementations are immutable and thread-safe.
class LightmapPageSource {
 public:
  virtual ~LightmapPageSource() = default;
  virtual MaterialLightmapTexel Sample(float u, float v) const = 0;
  // Whether every texel of Sample is the shipped layout (MaterialLightmapTexel::full false), the one
  // MaterialSurfaceBlock holds.
  virtual bool ShippedLayout() const { return true; }
  // Sample(u[lane], v[lane]).shipped into block.lightmap_* for the lanes of `live` (zeros elsewhere); the
  // page must be ShippedLayout. The same bits as Sample per lane.
  virtual void SampleBlock(const float* u, const float* v, uint32_t live, MaterialSurfaceBlock& block) const;
};

// Float texels, planar: shipped[3i + c] (i < 4 linear SH, i = 4 dominant intensity; c = R, G, B), and, when
// `full`, sh9[3i + c] (9 coefficients), each width × height, row 0 = page y 0.
class FloatLightmapPage final : public LightmapPageSource {
 public:
  uint32_t width = 0, height = 0;
  bool full = false;  // sample the 9-coefficient layout instead of the shipped one
  std::array<std::vector<float>, 15> shipped;
  std::array<std::vector<float>, 27> sh9;
  MaterialLightmapTexel Sample(float u, float v) const override;
  bool ShippedLayout() const override { return !full; }
  // The taps once per lane, the 15 channels straight into the block (the bits of Sample).
  void SampleBlock(const float* u, const float* v, uint32_t live, MaterialSurfaceBlock& block) const override;
};

// The bilinear weights and texel indices of FloatLightmapPage's rule (header comment), for tests.
struct LightmapBilinearTaps {
  uint32_t x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  float fx = 0.0f, fy = 0.0f;
};
LightmapBilinearTaps LightmapBilinear(uint32_t width, uint32_t height, float u, float v);

// DXT5 luvw pairs through raster's texture unit (SampleLightmapLinearDominant at LOD 0; bilinear,
// clamp-to-edge, base map only): always the shipped layout. The textures must outlive the page.
class Dxt5LightmapPage final : public LightmapPageSource {
 public:
  CompressedLightmapLinearDominant map;
  raster::SamplerState sampler = LightmapDxt5Sampler();
  MaterialLightmapTexel Sample(float u, float v) const override;
  static raster::SamplerState LightmapDxt5Sampler();
};

}  // namespace xs::shaders
