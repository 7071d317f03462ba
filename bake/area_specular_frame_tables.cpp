// The frame's area-specular tables, embedded at build time (bake/area_specular_frame_tables.h).
#include "bake/area_specular_frame_tables.h"

#include <bit>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <span>

namespace xs::bake {

namespace {

// Written by xs_area_specular_table_gen (bake/tools/area_specular_table_gen.cpp) into the build folder:
// kFrameAreaSpecularTalkBits and kFrameAreaSpecularDefaultBits, the std::bit_cast<uint32_t> of each table's
// texels (AreaSpecularTables::texels order).
#include "area_specular_frame_tables.inc"

constexpr std::size_t FloatCount(const AreaSpecularTableResolution& resolution) {
  return static_cast<std::size_t>(resolution.view_count) *
         static_cast<std::size_t>(resolution.roughness_count) *
         static_cast<std::size_t>(xs::shaders::kAreaSpecularFloatsPerTexel);
}
static_assert(std::size(kFrameAreaSpecularDefaultBits) == FloatCount(kAreaSpecularDefaultResolution));
static_assert(std::size(kFrameAreaSpecularTalkBits) == FloatCount(kAreaSpecularTalkResolution));

bool SameResolution(const AreaSpecularTableResolution& a, const AreaSpecularTableResolution& b) {
  return a.view_count == b.view_count && a.roughness_count == b.roughness_count;
}

std::span<const std::uint32_t> EmbeddedBits(const AreaSpecularTableResolution& resolution) {
  if (SameResolution(resolution, kAreaSpecularDefaultResolution)) return kFrameAreaSpecularDefaultBits;
  if (SameResolution(resolution, kAreaSpecularTalkResolution)) return kFrameAreaSpecularTalkBits;
  return {};
}

}  // namespace

bool HasEmbeddedFrameAreaSpecularTables(const AreaSpecularTableResolution& resolution) {
  return !EmbeddedBits(resolution).empty();
}

xs::shaders::AreaSpecularTables FrameAreaSpecularTables(const AreaSpecularTableResolution& resolution) {
  const std::span<const std::uint32_t> bits = EmbeddedBits(resolution);
  if (bits.empty()) return BakeAreaSpecularTables(resolution, kFrameAreaSpecularQuadrature);
  xs::shaders::AreaSpecularTables tables;
  tables.view_count = resolution.view_count;
  tables.roughness_count = resolution.roughness_count;
  tables.texels.resize(bits.size());
  for (std::size_t k = 0; k < bits.size(); ++k) tables.texels[k] = std::bit_cast<float>(bits[k]);
  return tables;
}

}  // namespace xs::bake
