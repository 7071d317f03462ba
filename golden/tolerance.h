// The display-image tolerance of a golden case, after OpenImageIO's idiff (-fail / -failpercent / -hardfail,
// -warn / -warnpercent / -hardwarn; docs/evidence/bake_report.md §6). Owns: the rule, the per-pixel error,
// the verdict and the difference image. Does not own: checksums or files (golden_run.h).
//
// Per pixel the error is the largest absolute difference of the 8-bit codes over R, G, B and A of the two
// display images (0 ... 255). With N pixels:
//   FAIL  if more than failpercent % of N pixels have an error above `fail`, or any pixel's error is above
//         `hardfail`;
//   WARN  (not failing) if more than warnpercent % of N pixels have an error above `warn`, or any pixel's
//         error is above `hardwarn`;
//   PASS  otherwise.
// "More than p % of N" is count * 100 > p * N, in double. An absent threshold never triggers (fail and warn
// default to "no limit" only when the rule leaves them out; see the manifest keys in golden/manifest.h).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "core/image_io.h"

namespace xs::golden {

struct ToleranceRule {
  std::optional<int> fail;  // codes; pixels above it count against failpercent
  double fail_percent = 0.0;
  std::optional<int> hard_fail;  // codes; any pixel above it fails
  std::optional<int> warn;
  double warn_percent = 0.0;
  std::optional<int> hard_warn;
};

enum class Verdict { kPass, kWarn, kFail };

struct DisplayDiff {
  uint64_t pixels = 0;        // compared pixels
  uint64_t differing_px = 0;  // error > 0
  int max_error = 0;          // codes
  uint64_t over_fail_px = 0;  // error > fail (0 when fail is absent)
  uint64_t over_warn_px = 0;  // error > warn (0 when warn is absent)
  Verdict verdict = Verdict::kPass;
};

// Both images must have the same size (the caller reports a size mismatch before).
DisplayDiff JudgeDisplay(const core::ImageRgba8& actual, const core::ImageRgba8& expected,
                         const ToleranceRule& rule);

// |actual - expected| x 8 per colour channel, clamped to 255, alpha opaque (same size required).
core::ImageRgba8 DifferenceImage(const core::ImageRgba8& actual, const core::ImageRgba8& expected);

// "fail 0 in 0.1 %, hardfail 1" style description for messages.
std::string DescribeRule(const ToleranceRule& rule);

const char* VerdictName(Verdict verdict);

}  // namespace xs::golden
