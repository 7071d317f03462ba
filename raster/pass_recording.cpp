// Recording a pass (llvmpipe's lp_setup): clears and restores become commands; a draw runs its vertex stage
// and triangle setup at once and bins the triangles by a stable counting sort. Nothing touches EDRAM here.
#include <algorithm>
#include <string>
#include <vector>

#include "raster/renderer.h"
#include "raster/renderer_impl.h"
#include "raster/uniform_blend_lut.h"
#include "xenos_formats/format_traits.h"

namespace xs::raster {

core::Status Renderer::ClearColor(int target, formats::PackedPixel bits) {
  if (!impl_->in_pass) return core::MakeError("ClearColor outside BeginPass/EndPass");
  impl_->commands.emplace_back(ClearCommand{target, bits});
  return core::OkStatus();
}

core::Status Renderer::ClearDepthStencil(uint32_t packed_bits) {
  if (!impl_->in_pass) return core::MakeError("ClearDepthStencil outside BeginPass/EndPass");
  impl_->commands.emplace_back(ClearCommand{-1, {packed_bits, 0}});
  return core::OkStatus();
}

core::Status Renderer::RestoreDepthStencil(SurfaceImage image) {
  if (!impl_->in_pass) return core::MakeError("RestoreDepthStencil outside BeginPass/EndPass");
  const TargetSetup& t = impl_->targets;
  if (!t.depth) return core::MakeError("restore of depth/stencil into a target set without depth");
  if (!image.is_depth || image.depth_format != *t.depth || image.width_px != t.width_px ||
      image.height_px != t.height_px || image.samples != impl_->samples || image.words_per_sample != 1 ||
      image.words.size() != static_cast<std::size_t>(t.width_px) * t.height_px * impl_->samples) {
    return core::MakeError("restored depth/stencil surface does not match the target set");
  }
  impl_->commands.emplace_back(RestoreDepthCommand{std::make_shared<const SurfaceImage>(std::move(image))});
  return core::OkStatus();
}

core::Status Renderer::Draw(const DrawCall& call) {
  Impl& impl = *impl_;
  if (!impl.in_pass) return core::MakeError("Draw outside BeginPass/EndPass");
  if (call.pixel_shader == nullptr) return core::MakeError("draw without a pixel shader");
  if (!call.vertex_stage) return core::MakeError("draw without a vertex stage");
  if (call.varying_count < 0 || call.varying_count > kMaxVaryings)
    return core::MakeError("varying count outside 0..16");
  if (!call.indices16.empty() && !call.indices32.empty())
    return core::MakeError("a draw has one index buffer at most");
  const int outputs =
      std::min<int>(call.pixel_shader->ColorOutputs(), static_cast<int>(impl.targets.colors.size()));
  for (int t = 0; t < outputs; ++t) {
    const formats::ColorFormat format = impl.targets.colors[t].format;
    if (call.state.blend[t].enable && !formats::Traits(format).Blendable() &&
        options_.float_blend == FloatBlendPolicy::kRefuse) {
      return core::MakeError(
          "blending into " + std::string(formats::ColorFormatName(format)) +
          " is refused: Xenos cannot blend fp16/fp32 targets (use the 'host' float-blend policy "
          "for a what-if)");
    }
  }
  const uint64_t index_count = !call.indices16.empty()   ? call.indices16.size()
                               : !call.indices32.empty() ? call.indices32.size()
                                                         : call.vertex_count;
  if (index_count > kMaxIndicesPerDraw) return core::MakeError("draw has more than 2^28 indices");
  const auto index_at = [&](uint64_t i) -> uint32_t {
    if (!call.indices16.empty()) return call.indices16[i];
    if (!call.indices32.empty()) return call.indices32[i];
    return static_cast<uint32_t>(i);
  };
  for (uint64_t i = 0; i < index_count; ++i) {
    if (index_at(i) >= call.vertex_count) {
      return core::MakeError("index " + std::to_string(index_at(i)) + " at position " + std::to_string(i) +
                             " is not below the vertex count " + std::to_string(call.vertex_count));
    }
  }
  if (const TileMask* mask = call.state.tile_mask.get()) {
    const TargetSetup& t = impl.targets;
    if (mask->tile_px < 1 ||
        mask->tiles_x != static_cast<int32_t>((t.width_px + mask->tile_px - 1) / mask->tile_px) ||
        mask->tiles_y != static_cast<int32_t>((t.height_px + mask->tile_px - 1) / mask->tile_px) ||
        mask->on.size() != static_cast<std::size_t>(mask->tiles_x) * mask->tiles_y)
      return core::MakeError("tile mask does not match the target set");
  }
  DrawRecord draw;
  draw.state = call.state;
  SetupContext context = MakeSetupContext(impl.targets.width_px, impl.targets.height_px, options_.snap,
                                          &draw.state, call.varying_count);
  context.sample_offsets = impl.sample_offsets.data();
  context.samples = static_cast<uint32_t>(impl.sample_offsets.size());
  context.drop_sampleless = !options_.reference;
  for (const SampleOffset& o : impl.sample_offsets) {
    context.sample_min_x = std::min(context.sample_min_x, o.x),
    context.sample_max_x = std::max(context.sample_max_x, o.x);
    context.sample_min_y = std::min(context.sample_min_y, o.y),
    context.sample_max_y = std::max(context.sample_max_y, o.y);
  }
  // Vertex stage over every vertex, packed: the position and the draw's varyings only (1 + varying_count
  // Vec4s per vertex instead of a whole VertexOutput), so that setup reads few cache lines per triangle.
  // What the stage does not write is zero (every vertex starts from a cleared position and varyings). Each
  // vertex is projected once, in the same pass (a small-triangle mesh shares each vertex among ~6
  // triangles; one fork-join for both).
  const std::size_t stride = 1 + static_cast<std::size_t>(call.varying_count);
  std::vector<Vec4>& vertices = impl.vertex_scratch;  // reused: no per-draw allocation
  if (vertices.size() < call.vertex_count * stride) vertices.resize(call.vertex_count * stride);
  std::vector<ProjectedVertex>& projected = impl.projected_scratch;
  if (projected.size() < call.vertex_count) projected.resize(call.vertex_count);
  constexpr uint64_t kChunkVertices = 4096;
  impl.RunParallel((call.vertex_count + kChunkVertices - 1) / kChunkVertices, [&](uint64_t c) {
    const uint64_t end = std::min<uint64_t>(call.vertex_count, (c + 1) * kChunkVertices);
    VertexOutput out;
    for (uint64_t v = c * kChunkVertices; v < end; ++v) {
      out.position = {};
      for (int i = 0; i < call.varying_count; ++i) out.varyings[i] = {};
      call.vertex_stage(static_cast<uint32_t>(v), out);
      Vec4* packed = vertices.data() + v * stride;
      packed[0] = out.position;
      for (int i = 0; i < call.varying_count; ++i) packed[1 + i] = out.varyings[i];
      projected[v] = ProjectVertex(context, out.position);
    }
  });

  draw.shader = call.pixel_shader;
  draw.varying_count = call.varying_count;
  draw.color_outputs = outputs;
  draw.early_z =
      !call.pixel_shader->WritesDepth() && !call.pixel_shader->MayDiscard() && !call.state.alpha_test.enable;
  draw.needs_z = impl.targets.depth.has_value() || call.pixel_shader->ReadsDepth();
  draw.uniform =
      !call.pixel_shader->MayDiscard() && !call.pixel_shader->WritesDepth() && !call.state.alpha_test.enable;
  for (int t = 0; t < outputs && draw.uniform; ++t) {
    const Vec4* color = call.pixel_shader->UniformColor(t);
    if (color == nullptr) {
      draw.uniform = false;
      break;
    }
    const ColorTargetSetup& target = impl.targets.colors[t];
    const formats::Float4 src = {(*color)[0], (*color)[1], (*color)[2], (*color)[3]};
    BlendState plain = call.state.blend[t];
    plain.enable = false;
    plain.write_mask = 0xF;
    const float scale = target.exp_bias != 0 ? ExpBiasScale(target.exp_bias) : 1.0f;
    for (int c = 0; c < 4; ++c)
      for (int lane = 0; lane < kBlockLanes; ++lane)
        draw.uniform_block[t][c][lane] = target.exp_bias != 0 ? src[c] * scale : src[c];
    draw.uniform_bits[t] =
        OutputMergeSample(target.format, plain, target.exp_bias, src, {}, {}, options_.unknowns);
    const BlendState& blend = call.state.blend[t];
    if (blend.enable || (blend.write_mask & 0xF) != 0xF) {
      const formats::Float4 constant = {call.state.blend_constant[0], call.state.blend_constant[1],
                                        call.state.blend_constant[2], call.state.blend_constant[3]};
      draw.uniform_lut[t] =
          MakeUniformBlendLut(target.format, blend, target.exp_bias, src, constant, options_.unknowns);
    }
  }
  const uint64_t triangle_count = call.topology == Topology::kTriangleList ? index_count / 3
                                  : index_count >= 3                       ? index_count - 2
                                                                           : 0;
  // Setup and binning in chunks of triangles, in parallel when there are workers. Execution walks the chunks
  // in order, so the result does not depend on the thread count.
  constexpr uint64_t kChunkTriangles = 2048;
  const uint64_t chunk_count = (triangle_count + kChunkTriangles - 1) / kChunkTriangles;
  draw.chunks.resize(chunk_count);
  const int bin_px = options_.bin_tile_px;
  const std::size_t bin_count = static_cast<std::size_t>(impl.bins_x) * impl.bins_y;
  const int bins_x = impl.bins_x;
  // Bins without an on tile of the draw's tile mask get none of its triangles (execution clips to the on
  // tiles pixel-exactly, so this only saves work).
  std::vector<uint8_t> bin_on(bin_count, 1u);
  if (const TileMask* mask = call.state.tile_mask.get()) {
    const int32_t w = static_cast<int32_t>(impl.targets.width_px),
                  h = static_cast<int32_t>(impl.targets.height_px);
    for (int by = 0; by < impl.bins_y; ++by)
      for (int bx = 0; bx < bins_x; ++bx)
        bin_on[static_cast<std::size_t>(by) * bins_x + bx] = mask->AnyOn(
            bx * bin_px, by * bin_px, std::min(w, (bx + 1) * bin_px), std::min(h, (by + 1) * bin_px));
  }
  // The bin of a pixel coordinate (>= 0): a shift for power-of-two bins (the default), else a division.
  const bool bin_pow2 = (bin_px & (bin_px - 1)) == 0;
  int bin_shift = 0;
  while ((1 << bin_shift) < bin_px) ++bin_shift;
  const auto bin_of = [bin_pow2, bin_shift, bin_px](int32_t px) {
    return bin_pow2 ? px >> bin_shift : px / bin_px;
  };
  const auto setup_chunk = [&](uint64_t c) {
    DrawRecord::Chunk& chunk = draw.chunks[c];
    chunk.triangles.reserve(kChunkTriangles);
    chunk.attributes.reserve(kChunkTriangles * 12 * static_cast<std::size_t>(call.varying_count));
    const uint64_t end = std::min(triangle_count, (c + 1) * kChunkTriangles);
    for (uint64_t t = c * kChunkTriangles; t < end; ++t) {
      uint32_t i0, i1, i2;
      if (call.topology == Topology::kTriangleList) {
        i0 = index_at(3 * t), i1 = index_at(3 * t + 1), i2 = index_at(3 * t + 2);
      } else if (t % 2 == 0) {
        i0 = index_at(t), i1 = index_at(t + 1), i2 = index_at(t + 2);
      } else {  // odd strip triangles swap the first two to keep the winding
        i0 = index_at(t + 1), i1 = index_at(t), i2 = index_at(t + 2);
      }
      const ProjectedVertex* triangle_projected[3] = {&projected[i0], &projected[i1], &projected[i2]};
      SetupTriangle(context, &vertices[i0 * stride], &vertices[i1 * stride], &vertices[i2 * stride],
                    chunk.triangles, chunk.attributes, triangle_projected);
    }
    // Counting sort of (bin, triangle) pairs: count, prefix-sum, place (stable, so submission order holds).
    chunk.bin_start.assign(bin_count + 1, 0u);
    for (const TriangleSetup& tri : chunk.triangles)
      for (int by = bin_of(tri.y0_px); by <= bin_of(tri.y1_px - 1); ++by)
        for (int bx = bin_of(tri.x0_px); bx <= bin_of(tri.x1_px - 1); ++bx)
          chunk.bin_start[static_cast<std::size_t>(by) * bins_x + bx + 1] +=
              bin_on[static_cast<std::size_t>(by) * bins_x + bx];
    for (std::size_t b = 0; b < bin_count; ++b) chunk.bin_start[b + 1] += chunk.bin_start[b];
    chunk.bin_triangles.resize(chunk.bin_start[bin_count]);
    std::vector<uint32_t> cursor(chunk.bin_start.begin(), chunk.bin_start.end() - 1);
    for (uint32_t t = 0; t < chunk.triangles.size(); ++t) {
      const TriangleSetup& tri = chunk.triangles[t];
      for (int by = bin_of(tri.y0_px); by <= bin_of(tri.y1_px - 1); ++by)
        for (int bx = bin_of(tri.x0_px); bx <= bin_of(tri.x1_px - 1); ++bx)
          if (bin_on[static_cast<std::size_t>(by) * bins_x + bx])
            chunk.bin_triangles[cursor[static_cast<std::size_t>(by) * bins_x + bx]++] = t;
    }
  };
  impl.RunParallel(chunk_count, setup_chunk);
  impl.stats.triangles_in += triangle_count;
  for (const DrawRecord::Chunk& chunk : draw.chunks) impl.stats.triangles_setup += chunk.triangles.size();
  impl.stats.draws += 1;
  impl.commands.emplace_back(std::move(draw));
  return core::OkStatus();
}

}  // namespace xs::raster
