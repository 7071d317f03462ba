// The area-specular tables every frame uses (frame/prepare.cpp), integrated once at build time instead of on
// every run. Owns: the frame's quadrature, and the tables BakeAreaSpecularTables
// (bake/area_specular_tables.h) gives at it for the two frame resolutions (kAreaSpecularDefaultResolution,
// kAreaSpecularTalkResolution): the build runs the integrator in the host tool
// bake/tools/area_specular_table_gen.cpp (the same object code as the product's, compiled once with the
// project's strict FP flags) and embeds its float bits. tests/bake/area_specular_test.cpp integrates both
// anew and compares every bit. Does not own: the integrator (area_specular_tables.h) or the lookup
// (shaders_cpp/math/area_specular.h).
#pragma once

#include "bake/area_specular_tables.h"
#include "shaders_cpp/math/area_specular.h"

namespace xs::bake {

// 128 x 128 midpoints (the bake default is 512): moves table texels by ~1e-3 relative, far below the
// tables' own interpolation error (area_specular_tables.h).
inline constexpr AreaSpecularQuadrature kFrameAreaSpecularQuadrature{128, 128};

// BakeAreaSpecularTables(resolution, kFrameAreaSpecularQuadrature), bit for bit: the tables embedded at build
// time for the two frame resolutions, integrated here for any other.
xs::shaders::AreaSpecularTables FrameAreaSpecularTables(const AreaSpecularTableResolution& resolution);

// True when FrameAreaSpecularTables(resolution) reads embedded tables (no integration).
bool HasEmbeddedFrameAreaSpecularTables(const AreaSpecularTableResolution& resolution);

}  // namespace xs::bake
