// The SH light-map bake end to end, in the shape of Halo 3's farm bake (docs/evidence/bake_report.md §1, §4):
// a plan every worker derives alike from the scene (layout, texels, positions), raw per-texel sums for any
// fixed share of the texels, and one finish that normalises, dilates and derives the shipped layout.
// Owns: the plan, the texel partition of shards, the finish (normalisation, dilation, shipped layout) and the
// scene content hash. Does not own: the layout, texels and transport rules (lightmap_layout.h,
// lightmap_texels.h, lightmap_transport.h), files (lightmap_files.h), compression (bake/dxt/, later).
//
// Shards: shard i of N bakes the covered texels k (in plan order: page, row, column) with k mod N = i. A
// texel's sums depend only on the texel (lightmap_transport.h), so the union of any N shards equals the
// unsharded sums exactly, and the finish runs once on the combined sums: any N gives the same bytes. Finish:
// coefficient = float(sum / samples) (double sum, one division, rounded to nearest float); invalid texels are
// zero until filled; then, unless --no-denoise, the edge-aware filter of lightmap_denoise.h on each page;
// then, unless --no-seam-blend, the seam blending of lightmap_seams.h. Dilation: `gutter` rounds; in each,
// every empty or invalid texel with at least one valid or already-filled 8-neighbour (as of the previous
// round) takes the mean of those neighbours (double, fixed neighbour order), and becomes kFilled. A chart's
// rectangle holds its content plus `gutter` texels, so `gutter` >= 1 rounds fill every texel a bilinear fetch
// inside a chart reads, and never reach into another chart's content. P and N are those of covered texels
// (zero elsewhere); valid = 1 only for kValid. Shipped layout per valid or filled texel:
// shaders_cpp/math/lightmap_decode.h LightmapTexelLinearDominantFromSh9 (linear SH + least-squares
// dominant-light intensity, direction from the linear SH's luminance).
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "bake/lightmap/lightmap_layout.h"
#include "bake/lightmap/lightmap_options.h"
#include "bake/lightmap/lightmap_texels.h"
#include "bake/lightmap/lightmap_transport.h"
#include "core/expected.h"
#include "scenes/scene.h"

namespace xs::bake {

inline constexpr int kLightmapFormatVersion = 1;
// The bake's own revision: raised whenever the same scene and options bake to different numbers (transport,
// denoiser, seams, the libm-free maths), so that caches keyed by (scene, options) do not hand out a bake of
// an older program. 2 = denoiser + seam blending + shaders_cpp/math/transcendentals_f64.h instead of libm.
inline constexpr int kLightmapBakeRevision = 2;

// FNV-1a 64 of a fixed serialisation of everything in the Scene the bake reads: meshes (name, ids, flags,
// material, every vertex attribute and index as stored bytes), materials (factors, texture references),
// images (pixels), samplers, lights, the environment (for an environment map its texels, layout, rotation
// and scale, so a bake is never reused under another map). Equal hashes: the same bake input.
uint64_t SceneContentHash(const scenes::Scene& scene);

struct LightmapPlanTexel {
  uint32_t page = 0, x = 0, y = 0;
  LightmapTexelState state = LightmapTexelState::kValid;  // kValid or kInvalid
  glm::vec3 position{0.0f}, normal{0.0f};
};

struct LightmapPlanMesh {
  std::string name;
  int node = -1, mesh = -1, primitive = -1;
  bool lightmapped = false, from_texcoord1 = false;
  uint32_t charts = 0;
  std::vector<LightmapChartRect> page_bounds;  // per page it uses: the bounding rectangle of its charts
};

// What every shard and the merge agree on; a pure function of (scene, options).
struct LightmapPlan {
  std::string scene_source;
  uint64_t scene_hash = 0;
  LightmapOptions options;
  std::string options_json;
  std::vector<LightmapPageSize> pages;
  std::vector<LightmapPlanMesh> meshes;
  std::vector<LightmapPlanTexel> texels;
  std::vector<std::pair<uint32_t, uint32_t>> seams;  // texel pairs across UV seams (lightmap_seams.h)
  uint64_t setup_rays = 0;                           // unocclude rays
};

// The scene's layout, texels, tracer and transport, ready to bake any share of the texels. Keeps a reference
// to the Scene, which must outlive it.
class LightmapSession {
 public:
  static core::Expected<std::unique_ptr<LightmapSession>> Prepare(const scenes::Scene& scene,
                                                                  const LightmapOptions& options);
  const LightmapPlan& Plan() const { return plan_; }
  const LightmapLayout& Layout() const { return layout_; }

  // Sums of the texels of shard `index` of `count` (plan order; invalid texels: zeros, no rays), on
  // options.threads threads. `progress` (may be empty) is called with the fraction done, from one thread.
  std::vector<LightmapTexelSum> BakeShard(uint32_t index, uint32_t count,
                                          const std::function<void(double)>& progress) const;

 private:
  LightmapSession(const scenes::Scene& scene, LightmapTracer tracer);
  const scenes::Scene& scene_;
  LightmapTracer tracer_;
  LightmapLayout layout_;
  LightmapSurfaces surfaces_;
  std::unique_ptr<LightmapTransport> transport_;
  LightmapPlan plan_;
};

// The texel indices (into LightmapPlan::texels) of shard `index` of `count`.
std::vector<size_t> LightmapShardTexels(size_t texel_count, uint32_t index, uint32_t count);

// A finished page: planar float channels.
struct LightmapPageImage {
  uint32_t width = 0, height = 0;
  std::array<std::vector<float>, 27> sh;  // sh[3i + c]: coefficient i, channel c (R, G, B)
  std::array<std::vector<float>, 3> position, normal;
  std::vector<float> valid;
  std::vector<LightmapTexelState> state;
  std::array<std::vector<float>, 12> linear;   // shipped: linear SH, linear[3i + c], i < 4
  std::array<std::vector<float>, 3> dominant;  // shipped: dominant-light intensity RGB
  uint32_t count_valid = 0, count_invalid = 0, count_filled = 0;
};

struct LightmapResult {
  std::vector<LightmapPageImage> pages;
  uint64_t rays = 0;  // setup + every texel's
};

// `sums[k]` for every plan texel k (invalid texels' entries are ignored).
LightmapResult FinishLightmap(const LightmapPlan& plan, const std::vector<LightmapTexelSum>& sums);

}  // namespace xs::bake
