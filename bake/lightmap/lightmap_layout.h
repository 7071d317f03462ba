// Light-map UVs: which meshes are light-mapped, their charts and the pages the charts are packed into.
// Owns: the chart rules below, the shelf packer and the page sizes. Does not own: texels (lightmap_texels.h).
//
// Light-mapped: a mesh with is_static set whose material is not alpha-blended (glass stays a frame-time
// surface; it neither receives nor blocks baked light).
// Charts:
//  - A mesh with TEXCOORD_1 is one chart: the file's UVs, scaled uniformly so that the chart's texel density
//    is --texels-per-meter on average (s = tpm·sqrt(world area / UV area) texels per UV unit) and offset to
//    the chart's rectangle. Overlaps inside the file's UVs are the file's (not detected).
//  - Any other mesh (every built-in scene mesh, and glTF meshes without TEXCOORD_1) gets planar-group charts:
//    triangles joined across shared edges (vertices welded by exact position) while their geometric normal
//    stays within 30° of the chart's first triangle, visited breadth first from the lowest unassigned
//    triangle; each chart is projected orthographically onto the plane of that first normal (FrameAbout, so
//    axis-aligned walls get axis-aligned texels) at tpm texels per metre. So every grid quad of the built-in
//    scenes, and every coplanar group of them, is one undistorted chart; curved surfaces get one chart per
//    ~30° patch (stretched by at most 1/cos 30° = 15 %). Not xatlas: it is not a Debian package, and a
//    vendored copy would need its own determinism review; this generator is 100 lines, deterministic by
//    construction, and exact for the planar geometry the scenes have. Its limit: a projected patch may fold
//    onto itself (a spiral); not detected.
//  - Every chart's rectangle is ceil(extent) texels plus `gutter` on each side (at least 1 content texel).
// Packing: charts sorted by rectangle height (then width, then mesh and chart order), placed left to right
// on shelves; a page is page_size_cap wide (or the smallest multiple of 4 that holds the widest chart and
// about √(total area)·1.25, if smaller) and a new page starts when a shelf would pass the cap. Page sizes
// are multiples of 4 (whole DXT blocks). A chart larger than the cap is an error naming the mesh.
// Page coordinates: x right, y down, in texels; a page UV is (x / width, y / height), (0, 0) at the top left
// as in every texture here.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "bake/lightmap/lightmap_options.h"
#include "core/expected.h"
#include "scenes/scene.h"

namespace xs::bake {

inline constexpr double kChartMaxNormalAngleDeg = 30.0;

bool IsLightmapped(const scenes::Scene& scene, const scenes::MeshInstance& mesh);

struct LightmapPageSize {
  uint32_t width = 0, height = 0;
};

// One chart's rectangle on its page (texels, x1/y1 exclusive).
struct LightmapChartRect {
  uint32_t page = 0;
  uint32_t x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

struct LightmapMeshLayout {
  bool lightmapped = false;
  bool from_texcoord1 = false;
  std::vector<LightmapChartRect> charts;
  std::vector<int32_t> triangle_chart;  // per triangle, index into charts; -1 for degenerate triangles
  // Per triangle corner (3 per triangle, order of MeshInstance::indices): the position on its chart's page
  // in texels. What a renderer needs to sample the light map: uv = corner_px / page size.
  std::vector<glm::dvec2> corner_px;
};

struct LightmapLayout {
  std::vector<LightmapPageSize> pages;
  std::vector<LightmapMeshLayout> meshes;  // one per Scene::meshes entry
};

// Deterministic: a pure function of the scene's meshes, materials and the options' density, cap and gutter.
core::Expected<LightmapLayout> BuildLightmapLayout(const scenes::Scene& scene,
                                                   const LightmapOptions& options);

}  // namespace xs::bake
