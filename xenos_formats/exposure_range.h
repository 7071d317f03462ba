// The exposure-range model: how many stops of scene radiance below display white a render-target scheme
// holds without visible banding (docs/evidence/halo3.md §1.3; the talk's slide "Xbox 360 Render
// Targets"). Owns: the criterion, the value ladder of a scheme or format, and the talk's published values.
// Does not own: any codec (it reads them through scalar_codec.h) or the scheme rules (hdr_scheme.h).
//
// Criterion (documented defaults, all settable):
//   1. The scheme's representable grey levels form a ladder; step(v) is the gap between the two levels around
//   v.
//   2. The relative step step(v)/v is averaged over a window of one stop in log2(v) centred on v. A float's
//      step is a sawtooth with a period of one stop, so the window judges a float binade by its mean relative
//      step (0.72 * 2^-mantissa_bits) rather than its peak; for fixed-point formats it changes little
//      (x1.02).
//   3. White sits `headroom_stops` (default 5, Tchou's "5 stop headroom") below the largest level.
//   4. The usable range is the log2-measure of levels v in (0, white] whose averaged relative step is at most
//      `banding_threshold` (default 1.5 %, near where Tchou's 6e4 is "barely above the visual curve").
// With these defaults 7e3 gives ~3 stops and a 6e4 float ~10, the two numbers Tchou's notes state.
#pragma once

#include <optional>
#include <string_view>
#include <vector>

#include "xenos_formats/color_format.h"
#include "xenos_formats/hardware_unknowns.h"
#include "xenos_formats/hdr_scheme.h"

namespace xs::formats {

struct ExposureCriterion {
  double banding_threshold = 0.015;  // relative step, averaged over the window
  double headroom_stops = 5.0;       // white = max level / 2^headroom_stops
  double window_stops = 1.0;
  int samples_per_stop = 64;  // resolution of the measure (result is a multiple of 1/samples_per_stop)
};

struct ExposureRange {
  double usable_stops = 0.0;  // the model's answer
  double max_value = 0.0;     // largest representable level
  double white = 0.0;         // max_value / 2^headroom
  double min_positive = 0.0;  // smallest positive level
};

// A monotone ladder of levels built from segments of codec codes, each scaled and optionally squared.
class ValueLadder {
 public:
  struct Segment {
    double lo = 0.0;  // the segment serves values in (lo, hi]
    double hi = 0.0;
    std::vector<double> levels;  // increasing, levels[0] may be 0
    // 0: `levels` lists every level. > 0: a float too large to list (binary32); `levels` holds the binade
    // edges and the spacing inside binade i is levels[max(i, 1)] * 2^-analytic_mantissa_bits.
    int analytic_mantissa_bits = 0;
  };

  // One channel of a render-target format (its first colour channel), at scale 1.
  static ValueLadder ForFormat(ColorFormat format, const XenosUnknowns& unknowns = {});
  // The reconstructed grey value of a scheme (dual: RT0 below 1, RT1 * M above).
  static ValueLadder ForScheme(const HdrScheme& scheme, const XenosUnknowns& unknowns = {});
  // A test-only unsigned minifloat with denormals and no Inf/NaN (e.g. Tchou's PC "6e4": 4 exponent bits,
  // 6 mantissa bits). The bias only moves the ladder, not its stop count.
  static ValueLadder ForMiniFloat(int exponent_bits, int mantissa_bits, int bias);
  // Unsigned fixed point with `bits` bits over [0, max_value] (the talk's "16-bit linear" reading).
  static ValueLadder ForUnsignedFixed(int bits, double max_value);

  double StepAt(double value) const;
  double MaxValue() const;
  double MinPositive() const;

 private:
  std::vector<Segment> segments_;
};

ExposureRange ComputeExposureRange(const ValueLadder& ladder, const ExposureCriterion& criterion = {});

// The talk's table (slide "Xbox 360 Render Targets", Chen, GDC 2008), beside which `formats` prints the
// model.
struct TalkExposureEntry {
  std::string_view scheme;      // HdrScheme::Name()
  std::string_view talk_label;  // the column heading in the talk
  double talk_stops;
  std::string_view note;  // where the model agrees or why it differs
};
const std::vector<TalkExposureEntry>& TalkExposureTable();

}  // namespace xs::formats
