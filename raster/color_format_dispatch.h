// From a run-time render-target format to a kernel instantiated for it at compile time: the one expansion of
// the colour-format list (kAllColorFormats, color_format.h) that the output merger's per-format block
// kernels use, instead of one hand-written switch per kernel. Owns: DispatchColorFormat. Does not own: the
// list (a new format is added there and in format_traits.h; every kernel then instantiates for it) or the
// kernels (output_merger.cpp).
#pragma once

#include <cstddef>
#include <type_traits>
#include <utility>

#include "xenos_formats/color_format.h"

namespace xs::raster {

// Calls fn(std::integral_constant<ColorFormat, F>{}) for the F of kAllColorFormats equal to `format`, and
// returns whether one was (false, calling nothing, for a value outside the list).
template <typename Fn>
bool DispatchColorFormat(formats::ColorFormat format, Fn&& fn) {
  return [&]<std::size_t... kIndex>(std::index_sequence<kIndex...>) {
    return (
        (format == formats::kAllColorFormats[kIndex]
             ? (fn(std::integral_constant<formats::ColorFormat, formats::kAllColorFormats[kIndex]>{}), true)
             : false) ||
        ...);
  }
  (std::make_index_sequence<formats::kAllColorFormats.size()>{});
}

}  // namespace xs::raster
