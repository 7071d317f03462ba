// Internal to frame/: drawing a light-mapped mesh in the static-lighting pass, one draw per light-map page
// (lightmap_frame.h LightmapDrawBatch), with the light-map uv in varying 2 zw. Owns: that vertex stage.
// Does not own: the mesh draw of the other passes (pass_common.h DrawMesh), whose vertex stage this one
// must match in every position, normal, uv0 and tangent it writes, so that depth EQUAL finds the
// albedo+normal pass's depth bit for bit (the corners are the mesh's own vertices, transformed alike).
#pragma once

#include <cstdint>

#include "core/expected.h"
#include "frame/lightmap_frame.h"
#include "frame/pass_common.h"
#include "raster/renderer.h"

namespace xs::frame {

// Draws the corners of `batch` of scene mesh `m` non-indexed (corner i = vertex indices[batch.corners[i]]);
// the PRT varying is (1, 1, sun visibility, 0): the light map carries the occlusion. Errors name the mesh.
Expected<bool> DrawLightmappedBatch(raster::Renderer& renderer, const LitContext& context, size_t m,
                                    const LightmapDrawBatch& batch, const raster::PixelShader* shader,
                                    const raster::PipelineState& state);

}  // namespace xs::frame
