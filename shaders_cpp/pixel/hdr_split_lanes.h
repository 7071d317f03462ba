// The HDR split of HdrSplitShader (hdr_split_shader.h) on all 16 lanes of a block at once, on the lane layer
// (shaders_cpp/lanes/) with run-time dispatch to the best Highway target of the CPU. Owns: the lane version
// and its scalar reference. Does not own: the split rule (xenos_formats/hdr_scheme.h SplitRadiance, which
// the scalar reference calls lane by lane), the fp32 reference's layout (hdr_split_shader.h).
//
// Both read target 0's (rgb, alpha) and write every target of the scheme; the lane version gives exactly the
// scalar bytes on every target (only comparisons, selection, multiplication by a power of two and sqrt:
// tests/shaders_cpp/pixel/hdr_split_lanes_test.cpp).
#pragma once

#include "raster/shader.h"
#include "xenos_formats/hdr_scheme.h"

namespace xs::shaders {

// The reference: SplitRadiance per lane.
void SplitRadianceBlockScalar(const formats::HdrScheme& scheme, raster::PixelOutputs& out);

// The same on lanes (HWY_DYNAMIC_DISPATCH to the chosen target).
void SplitRadianceBlockLanes(const formats::HdrScheme& scheme, raster::PixelOutputs& out);

}  // namespace xs::shaders
