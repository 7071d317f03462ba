// A baked light map as the frame uses it (issue 10 item 8): the bake folder (bake/lightmap/lightmap_files.h)
// checked against the scene, its pages as sampler sources (shaders_cpp/pixel/lightmap_sampling.h), and the
// light-map layout rebuilt from the scene and the bake's options (the files carry no per-vertex UVs).
// Owns: the refusal rules, the per-mesh, per-page corner lists the static-lighting pass draws, and the
// provenance text compare and render print. Does not own: the bake (bake/lightmap/), the cache
// (lightmap_cache.h), the shading (material.h MaterialLightmapTexel).
//
// Refusals (one line naming the folder): no lightmap.json, another format or version, a scene_hash that is
// not SceneContentHash(scene) ("baked from another scene"), options the reader does not know, a rebuilt
// layout whose pages or per-mesh rectangles differ from the JSON's ("layout differs"), a missing page file or
// channel, a page of another size. Everything else the frame needs is rebuilt: BuildLightmapLayout(scene,
// options) is a pure function of the two, so the texel a pixel samples is the texel the bake wrote.
//
// Which meshes: IsLightmapped (bake/lightmap/lightmap_layout.h: static, not blended). Every other mesh (the
// hangar's figure) keeps the probe × PRT path. Light-mapped meshes do not take the sun as a frame-time
// light (the bake traced it); with options.punctual static the bake also holds the punctual lights, which the
// frame then still draws (not removed yet; the default is dynamic).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "bake/lightmap/lightmap_layout.h"
#include "bake/lightmap/lightmap_options.h"
#include "core/expected.h"
#include "raster/texture.h"
#include "scenes/scene.h"
#include "shaders_cpp/pixel/lightmap_sampling.h"

namespace xs::frame {

// Which stored form the frame samples (CLI --lightmap-source).
enum class LightmapSource : uint8_t {
  kFloat,  // the float shipped layout, lightmap_page<P>_shipped.exr (bilinear on floats)
  kDxt5,   // Halo's DXT5 luvw pages through the texture unit (bake/lightmap/lightmap_compress.h)
};
const char* LightmapSourceName(LightmapSource source);  // "float", "dxt5"

struct FrameLightmapOptions {
  LightmapSource source = LightmapSource::kFloat;
  // true: the 9-coefficient layout (lightmap_page<P>.exr, Halo's early lightmap_sampling_old.fx), for
  // comparisons and tests; the default is the shipped linear SH + dominant light.
  bool full_sh = false;
};

// One draw of a light-mapped mesh: the triangle corners (indices into MeshInstance::indices) whose chart is
// on `page`, and their light-map uv (corner_px / page size).
struct LightmapDrawBatch {
  uint32_t page = 0;
  std::vector<uint32_t> corners;
  std::vector<float> uv;  // 2 per corner
};

struct FrameLightmap {
  std::string dir;
  bake::LightmapOptions options;
  FrameLightmapOptions frame_options;
  uint64_t scene_hash = 0;
  std::vector<bake::LightmapPageSize> pages;
  std::vector<bool> lightmapped;                        // per scene mesh
  std::vector<std::vector<LightmapDrawBatch>> batches;  // per scene mesh (empty when not light-mapped)
  std::vector<std::unique_ptr<shaders::LightmapPageSource>> sources;  // per page
  std::vector<raster::Texture> textures;                              // the DXT5 pages' textures
  std::string origin;  // how it was made, for the summaries: "from DIR", "from cache DIR", "baked now ..."
};

// Reads and checks the bake in `dir` for `scene` (header comment).
core::Expected<std::shared_ptr<FrameLightmap>> LoadFrameLightmap(const scenes::Scene& scene,
                                                                 const std::string& dir,
                                                                 const FrameLightmapOptions& options = {});

}  // namespace xs::frame
