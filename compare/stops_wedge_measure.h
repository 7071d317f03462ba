// The usable exposure range of a scheme MEASURED from a rendered `stops` wedge (scenes/stops_wedge.h), beside
// the model's figure (xenos_formats/exposure_range.h, what `xenoscope formats` prints) and the talk's. Owns:
// the measurement and its comparison note. Does not own: the wedge, the criterion (ExposureCriterion).
//
// Measurement, with the model's criterion: the wedge's grey columns, in order of their exposed input x (the
// column's emission x 2^exposure), give the rendered exposed values y (red channel, as the model reads the
// first channel). The distinct rendered values, with 0, form the measured ladder L. A column's step is the
// gap of L around its input: from y to the next level above when x >= y, else to the level below, i.e. the
// two levels between which the scheme put x; its relative step is step / x (a column rendered as 0 gets
// L[1] / x, like the model's step below its smallest level). The relative step is averaged over the columns
// within half a stop on either side (the model's one-stop window); a column counts as usable when the
// average is <= banding_threshold and x <= white, white = the scheme's largest exposed level / 2^headroom
// (the model's white). usable_stops_measured = usable columns / kColumnsPerStop. usable_stops_model_in_wedge
// applies the same steps to the model's ladder (ValueLadder::StepAt) on the same columns: where the model's
// range reaches past the wedge (16f's white is 2^11 above the wedge's top; fp32's range is ~266 stops) it is
// the part the wedge can show, and measured must agree with it; elsewhere it equals the model's figure to
// within the column grid.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/expected.h"
#include "core/image_io.h"
#include "xenos_formats/exposure_range.h"
#include "xenos_formats/hdr_scheme.h"

namespace xs::compare {

struct WedgeRange {
  double usable_stops_measured = 0.0;
  double usable_stops_model = 0.0;           // ComputeExposureRange(ForScheme)
  double usable_stops_model_in_wedge = 0.0;  // the model on the wedge's columns
  std::optional<double> usable_stops_talk;   // TalkExposureTable, when the talk lists the scheme
  double white = 0.0;                        // exposed
  bool wedge_limited = false;                // the model's range reaches beyond the wedge
  std::string note;                          // why measured, model and talk differ (one line)
};

// `radiance` is a frame of the stops scene (scene-referred, FrameResult::radiance) rendered at
// `exposure_stops`; errors: a frame too narrow or too small for the wedge's cells.
core::Expected<WedgeRange> MeasureStopsWedge(const core::ImageRgba32f& radiance, float exposure_stops,
                                             const formats::HdrScheme& scheme,
                                             const formats::ExposureCriterion& criterion = {});

// The table `compare` prints for the stops scene: scheme | measured | model on the wedge | model | talk |
// note.
std::string WedgeRangeTable(const std::vector<std::pair<std::string, WedgeRange>>& schemes);

}  // namespace xs::compare
