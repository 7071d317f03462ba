// Internal to frame/: drawing a light-mapped mesh in the static-lighting pass, one draw per light-map page
// (lightmap_frame.h LightmapDrawBatch), with the light-map uv in varying 2 zw. Owns: the corner list draw.
// Does not own: the vertex rule (pass_common.h WriteMeshVertex, shared with DrawMesh, so that depth EQUAL
// finds the albedo+normal pass's depth bit for bit: the corners are the mesh's own vertices).
#pragma once

#include <cstdint>

#include "core/status.h"
#include "frame/lightmap_frame.h"
#include "frame/pass_common.h"
#include "raster/renderer.h"

namespace xs::frame {

// Draws the corners of `batch` of scene mesh `m` non-indexed (corner i = vertex indices[batch.corners[i]]);
// the PRT varying is (1, 1, sun visibility, 0): the light map carries the occlusion. Errors name the mesh.
core::Status DrawLightmappedBatch(raster::Renderer& renderer, const LitContext& context, size_t m,
                                  const LightmapDrawBatch& batch, const raster::PixelShader* shader,
                                  const raster::PipelineState& state);

}  // namespace xs::frame
