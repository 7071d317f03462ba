// The number of lanes of the lane layer (shaders_cpp/lanes/): one per pixel of raster's 4x4 pixel block.
// Owns: kLanes. Does not own: the block's lane order (raster/shader.h).
#pragma once

#include <cstddef>

#include "raster/limits.h"

namespace xs::shaders::lanes {

inline constexpr size_t kLanes = 16;
static_assert(kLanes == static_cast<size_t>(raster::kBlockLanes), "one lane per pixel of raster's block");

}  // namespace xs::shaders::lanes
