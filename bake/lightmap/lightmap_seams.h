// Seam blending of the light-map bake: where one mesh edge is mapped to two chart edges (a UV seam), the
// texels on both sides are made to agree, so that a renderer's bilinear fetches from either side of the
// edge meet. Owns: finding seam texel pairs and the blending rule. Does not own: the layout
// (lightmap_layout.h), the texels (lightmap_texels.h), the finish that calls it (lightmap_bake.h).
//
// Seams (from the meshes, when the plan is made): two triangle edges of light-mapped meshes with the same
// two end positions (bit-exact, either direction; any two meshes) are a seam when they lie on different
// charts, or on one chart at different page positions. Along each seam, n = max(2, ⌈2·L⌉) points at
// t = (k + ½)/n (L the longer of the two chart edges in texels) are looked up on both sides: the texel
// containing the point on each side's page. A pair (a, b) is kept when both are valid, a ≠ b, and their
// normals agree (n_a·n_b ≥ 0.9, the denoiser's threshold): a hard crease (a box's edge) is a seam in UV but
// not in the lighting, and stays sharp. Pairs are sorted and unique.
// Blending (at the finish, after the denoiser, before dilation, so that the gutters take blended values):
// 4 rounds; in each, every texel of some pair takes the mean (double) of its own value and those of all its
// partners as of the previous round, rounded to float; all 27 SH channels alike. A texel with one partner
// that has only it meets it exactly after one round; chains of partners (a texel between two across the
// seam) converge towards agreement.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "bake/lightmap/lightmap_layout.h"
#include "bake/lightmap/lightmap_texels.h"
#include "scenes/scene.h"

namespace xs::bake {

struct LightmapPageImage;

inline constexpr uint32_t kLightmapSeamRounds = 4;

// Pairs of texel indices (into surfaces.texels, which is the plan's texel order), first < second.
std::vector<std::pair<uint32_t, uint32_t>> FindLightmapSeams(const scenes::Scene& scene,
                                                             const LightmapLayout& layout,
                                                             const LightmapSurfaces& surfaces);

// Blends the pairs' SH on the finished pages. page_of / at_of: the page and the offset in it of every plan
// texel.
void BlendLightmapSeams(std::vector<LightmapPageImage>& pages,
                        const std::vector<std::pair<uint32_t, uint32_t>>& pairs,
                        const std::vector<uint32_t>& page_of, const std::vector<size_t>& at_of);

}  // namespace xs::bake
