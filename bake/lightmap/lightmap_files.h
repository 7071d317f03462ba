// The light-map bake's files: the bake folder (lightmap.json + per page a float EXR of the 9 × RGB SH and one
// of the shipped layout), the shard files of a sharded bake, and the merge. Owns: the formats below, their
// atomic writing and the merge's refusals. Does not own: what the numbers are (lightmap_bake.h), DDS/BC3
// files (bake/dxt/, later), the command line (cli/).
//
// DIR/lightmap.json: {"format": "xenoscope-lightmap", "version", "scene", "scene_hash" (16 hex digits,
// SceneContentHash), "options" (LightmapOptionsJson), "basis" and "units" (text), "pages": [{"index",
// "width", "height", "file", "shipped_file", "texels_valid", "texels_invalid", "texels_filled", and unless
// --no-compress "dxt5": {"files": [[A, B] per vector], "range": [5 floats]} (lightmap_compress.h)}],
// "meshes":
// [{"name", "node", "mesh", "primitive", "lightmapped", "uv_source" ("TEXCOORD_1" | "generated" | "none"),
// "charts", "rects": [{"page", "x0", "y0", "x1", "y1" (texels, exclusive ends), "uv": [u0, v0, u1, v1]}]}],
// "rays_traced"}. Everything in it is a pure function of (scene, options): a merged sharded bake writes the
// same bytes. The run's wall-clock seconds, rays per second and thread count go to DIR/lightmap_run.json,
// which is not part of that promise.
// DIR/lightmap_page<P>.exr: FLOAT channels sh<i>.R sh<i>.G sh<i>.B (i = l(l+1)+m, 0..8), P.X P.Y P.Z,
// N.X N.Y N.Z, valid; ZIP compression; scanlines top row first (page y).
// DIR/lightmap_page<P>_shipped.exr: FLOAT channels lsh<i>.R/G/B (i < 4, the linear SH) and dominant.R/G/B
// (the dominant light's intensity): Halo's shipped "linear SH + dominant light" texel, as floats.
// Shard file (binary, little-endian): "XSLMSHRD" magic, u32 version, u32 length + that many bytes of JSON
// header {"scene", "scene_hash", "options", "plan_hash", "shard", "count", "texels", "plan_texels"}, in
// shard 0 only the plan (pages, meshes, texels, seam pairs; the others name it by plan_hash), then for each
// texel of the shard in plan order 27 f64 sums and a u64 ray count.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "bake/lightmap/lightmap_bake.h"
#include "core/expected.h"
#include "core/status.h"

namespace xs::bake {

// Writes the bake folder's files (pages first, lightmap.json last, each atomically). `dir` must exist.
// `seconds` and `threads` go to lightmap_run.json only.
// `compress`: also Halo's DXT5 pages (lightmap_compress.h), named with their range constants in the JSON.
core::Status WriteLightmapFolder(const std::string& dir, const LightmapPlan& plan,
                                 const LightmapResult& result, double seconds, uint32_t threads,
                                 bool compress = true);

// The plan's meshes, pages and rays as lightmap.json text.
std::string LightmapJson(const LightmapPlan& plan, const LightmapResult& result, bool compress = true);

std::string LightmapPageFileName(size_t page);
std::string LightmapShippedFileName(size_t page);

// Writes shard `index` of `count` (its sums in LightmapShardTexels order) atomically to `path`.
core::Status WriteLightmapShard(const std::string& path, const LightmapPlan& plan, uint32_t index,
                                uint32_t count, const std::vector<LightmapTexelSum>& sums);

struct LightmapMerged {
  LightmapPlan plan;
  std::vector<LightmapTexelSum> sums;  // every plan texel
};

// Reads every shard, refuses (one line naming the file) unreadable or malformed files, shards of different
// scenes, options or plans, a count that differs, a duplicate index or a missing one; then places each
// shard's sums, in shard order.
core::Expected<LightmapMerged> MergeLightmapShards(const std::vector<std::string>& paths);

// Every channel of a float EXR, by name (planar, width × height each); for tests and inspection.
struct ExrChannels {
  int width = 0, height = 0;
  std::map<std::string, std::vector<float>> channels;
};
core::Expected<ExrChannels> ReadExrChannels(const std::string& path);

}  // namespace xs::bake
