// Halo's compressed light-map pages (issue 10 items 5 and 6; docs/evidence/halo3.md §7; Hu, "Lightmap
// compression in Halo 3", GDC 2008: "two DXT5 textures for each SH coefficient channel"): the shipped
// layout's five RGB vectors per texel (linear SH 0..3, dominant intensity) as pairs of DXT5 (BC3) textures in
// the "bpp16_luvw" form the shader decodes (shaders_cpp/math/lightmap_decode.h DecodeLuvw). Owns: the
// per-channel layout below (a named unknown: the sources give the decode, not the files), the range
// constants, the DDS file names. Does not own: the texel-pair encoder (EncodeLuvw), the block encoder
// (bake/dxt/bc3_encoder.h), the DDS format (bake/dxt/dds_file.h), sampling
// (shaders_cpp/pixel/lightmap_sampling.h).
//
// Layout (ours; docs/hardware-unknowns.md "Light-map DXT5 layout"): for page P and vector k (0..3 = lsh<k>,
// 4 = dominant), two DXT5 textures of the page's size, lightmap_page<P>_<name>_a.dds and _b.dds. Texel x, y
// of A and B is EncodeLuvw(c, r_k, quantise = true) of the vector c (A.rgb + B.rgb = chroma, A.a·B.a·r_k =
// luminance); written as 8-bit codes round(255·v) (exact: the quantised values are code/255), then each
// texture block-encoded on its own (EncodeBc3Image, Xenos palette rounding). Texels outside every chart
// (empty, never read by a filtered fetch inside a chart) are zero vectors. r_k = max over the page's valid
// and filled texels of max_c |c_c| / 2 (so every alpha is at most 1 and the largest texel uses the full
// range), 1 if that is 0; as binary32, in lightmap.json "pages"[P]."dxt5"."range" (Halo's
// p_lightmap_compress_constant_0.xyz, _1.xy: one constant per vector and map).
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "bake/dxt/dds_file.h"
#include "bake/lightmap/lightmap_bake.h"
#include "core/status.h"

namespace xs::bake {

inline constexpr int kLightmapCompressedVectors = 5;

// "lsh0" .. "lsh3", "dominant".
const char* LightmapCompressedVectorName(int vector);
// lightmap_page<P>_<name>_a.dds (b = false) or _b.dds.
std::string LightmapDdsFileName(size_t page, int vector, bool b);

struct LightmapCompressedPage {
  std::array<float, kLightmapCompressedVectors> range{};
  std::array<DdsBc3Image, kLightmapCompressedVectors> a, b;
};

// The range constants of a finished page (header comment).
std::array<float, kLightmapCompressedVectors> LightmapCompressionRanges(const LightmapPageImage& page);

// The page's ten DXT5 images. Deterministic (EncodeBc3Image's blocks do not depend on threads).
LightmapCompressedPage CompressLightmapPage(const LightmapPageImage& page);

// Compresses and writes every page's DDS files into `dir` (each atomically).
core::Status WriteCompressedLightmapPages(const std::string& dir, const LightmapResult& result);

}  // namespace xs::bake
