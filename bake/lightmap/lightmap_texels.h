// Light-map texels: the charts rasterized in UV space, each covered texel's world position and normal, its
// material (albedo and emission averaged over its footprint), and the texels pushed out of walls or marked
// invalid. Owns: the coverage rule, the footprint average and the "unocclude" rule below. Does not own: the
// layout (lightmap_layout.h), light transport (lightmap_transport.h).
//
// Coverage: a texel is covered by a triangle when its centre lies inside the triangle (edges inclusive), or
// else — the conservative pass, so that every texel a bilinear fetch inside the triangle can reach has a
// value — when its square overlaps the triangle with positive area (separating axes: x, y and the three edge
// normals). A centre-inside claim beats a conservative one; between conservative claims the triangle nearest
// the centre wins; ties keep the earlier triangle (mesh order, then triangle order). A conservative texel
// takes the point of its triangle nearest its centre, so its position lies on the surface, never
// extrapolated. Position = barycentric interpolation of the corners; normal = the interpolated vertex normal,
// normalised (the geometric normal when that is zero, absent or on the back side). Footprint: albedo =
// baseColorFactor.rgb × COLOR_0 × base colour texture (sRGB decoded with the IEC 61966-2-1 formula, nearest
// texel, the texture's wrap and KHR_texture_transform) × (1 − metallicFactor) (the frame's diffuse,
// material_mapping.h), emission = emissiveFactor × emissive_strength × emissive texture, each averaged over 4
// × 4 points of the texel square (points outside the triangle are moved to its nearest point). The
// metallic-roughness texture is ignored (metallicFactor only): a named simplification. Unocclude (after
// Godot's LightmapGI, docs/evidence/bake_report.md §2): from each covered texel 8 rays in its tangent plane
// (every 45°, starting at the FrameAbout tangent), 0.45 texel long (0.45 / texels-per-meter, just under half;
// Godot uses one texel), leave 1 ray epsilon above the surface; if the nearest hit is a back face of a
// one-sided surface, the texel's own footprint reaches behind or into geometry and it is moved along that ray
// to 4 epsilons past the hit. Under half a texel, so that a texel lying wholly beside the back of a one-sided
// wall (the dark side of a wall between two rooms) is left alone; a texel whose footprint straddles such a
// wall is moved to its front side, which is right for a floor running under a wall and wrong when both sides
// are rooms (then the texel takes the front room's light: a known limit). If from there the nearest hit is
// again a back face, the texel is invalid (not baked, filled by dilation). 8 rays, or 16 when moved, counted
// as rays traced.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "bake/lightmap/lightmap_layout.h"
#include "bake/lightmap/lightmap_tracer.h"

namespace xs::bake {

enum class LightmapTexelState : uint8_t {
  kEmpty = 0,    // no triangle covers it (gutter or space between charts)
  kValid = 1,    // baked
  kInvalid = 2,  // covered but inside or behind geometry: not baked
  kFilled = 3,   // given a value by dilation (set when the bake is finished)
};

struct LightmapTexel {
  uint32_t page = 0, x = 0, y = 0;
  uint32_t mesh = 0, triangle = 0;
  glm::dvec3 position{0.0};
  glm::dvec3 normal{0.0, 0.0, 1.0};            // shading normal: the SH hemisphere
  glm::dvec3 geometric_normal{0.0, 0.0, 1.0};  // front side of the triangle: ray offsets
  LightmapTexelState state = LightmapTexelState::kEmpty;
};

struct LightmapPageTexels {
  uint32_t width = 0, height = 0;
  std::vector<int32_t> texel;  // per page texel, index into LightmapSurfaces::texels, or -1 (empty)
  // Per page texel (zero where empty): albedo and emission side by side, so a ray hit reads one cache line.
  struct Surface {
    glm::vec3 albedo{0.0f}, emission{0.0f};
  };
  std::vector<Surface> surface;
};

struct LightmapSurfaces {
  std::vector<LightmapTexel> texels;  // every covered texel, ordered by page, then row, then column
  std::vector<LightmapPageTexels> pages;
  std::vector<glm::vec3> mesh_albedo, mesh_emission;  // the factors alone, per mesh (fallback)
  std::vector<bool> mesh_double_sided;
  uint64_t unocclude_rays = 0;
};

LightmapSurfaces RasterizeLightmapTexels(const scenes::Scene& scene, const LightmapLayout& layout,
                                         const LightmapTracer& tracer, const LightmapOptions& options);

// Albedo and emission at a point of a light-mapped triangle (barycentrics b1, b2 of corners 1 and 2): those
// of the texel under it on its page (the mesh's factors if that texel is empty).
void LightmapSurfaceAt(const LightmapLayout& layout, const LightmapSurfaces& surfaces, uint32_t mesh,
                       uint32_t triangle, double b1, double b2, glm::dvec3& albedo, glm::dvec3& emission);

}  // namespace xs::bake
