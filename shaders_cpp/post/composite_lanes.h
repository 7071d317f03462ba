// The composite's colour steps (tone_curve.h ApplyCompositeColor: hue/saturation matrix, contrast, tone
// curve) for many pixels at once, 16 at a time on the lane layer (shaders_cpp/lanes/) with run-time dispatch.
// Owns: the span form. Does not own the steps or their order (tone_curve.h/.cpp; each is written here again
// with the same binary32 operations in the same order), the bloom combine or the display encode (frame/).
//
// Bit for bit: out[i] = ApplyCompositeColor(in[i], params) on every compiled target (the contrast's Pow is
// the project's own, lanes and scalar alike; tests/shaders_cpp/post/composite_lanes_test.cpp over random and
// edge inputs). A NaN result is a NaN in both (which NaN propagates is not specified).
#pragma once

#include <cstddef>

#include <glm/glm.hpp>

#include "shaders_cpp/post/tone_curve.h"

namespace xs::shaders {

// out[i] = ApplyCompositeColor(in[i], params) for i in [0, count); `out` may be `in`.
void ApplyCompositeColorSpan(const glm::vec3* in, glm::vec3* out, size_t count,
                             const CompositeColorParams& params = {});

}  // namespace xs::shaders
