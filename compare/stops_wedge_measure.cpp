#include "compare/stops_wedge_measure.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "scenes/stops_wedge.h"

namespace xs::compare {
namespace {

// Window-averaged relative steps -> usable columns (x <= white), in stops.
double UsableStops(const std::vector<double>& x, const std::vector<double>& relative, double white,
                   const formats::ExposureCriterion& criterion) {
  const int half =
      static_cast<int>(std::lround(criterion.window_stops * scenes::StopsWedge::kColumnsPerStop / 2.0));
  const int n = static_cast<int>(x.size());
  int usable = 0;
  for (int i = 0; i < n; ++i) {
    if (!(x[static_cast<std::size_t>(i)] <= white)) continue;
    double sum = 0.0;
    int count = 0;
    for (int j = std::max(0, i - half); j <= std::min(n - 1, i + half); ++j) {
      sum += relative[static_cast<std::size_t>(j)];
      ++count;
    }
    usable += sum / count <= criterion.banding_threshold;
  }
  return static_cast<double>(usable) / scenes::StopsWedge::kColumnsPerStop;
}

std::string Fixed2(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", v);
  return text;
}

}  // namespace

core::Expected<WedgeRange> MeasureStopsWedge(const core::ImageRgba32f& radiance, float exposure_stops,
                                             const formats::HdrScheme& scheme,
                                             const formats::ExposureCriterion& criterion) {
  const auto width = static_cast<uint32_t>(radiance.width), height = static_cast<uint32_t>(radiance.height);
  const double exposure = std::exp2(static_cast<double>(exposure_stops));
  // Columns from the darkest band (bottom) up, each band left to right: increasing input.
  std::vector<double> x, y;
  for (int band = scenes::StopsWedge::kBands - 1; band >= 0; --band) {
    for (int c = 0; c < scenes::StopsWedge::kColumnsPerStop; ++c) {
      const std::optional<scenes::StopsWedge::Pixel> p =
          scenes::StopsWedge::CellPixel(band, c, scenes::StopsWedge::kColumnsPerStop, width, height);
      if (!p)
        return core::MakeError(
            "the stops wedge needs a frame of aspect >= 1.6 with cells of at least 2 px (e.g. "
            "256x144 or larger); got " +
            std::to_string(width) + "x" + std::to_string(height));
      x.push_back(static_cast<double>(scenes::StopsWedge::BandRadiance(band, c)) * exposure);
      const std::size_t at = (static_cast<std::size_t>(p->y) * width + p->x) * 4;
      y.push_back(static_cast<double>(radiance.pixels[at]) * exposure);
    }
  }
  const formats::ValueLadder ladder = formats::ValueLadder::ForScheme(scheme);
  const formats::ExposureRange model = formats::ComputeExposureRange(ladder, criterion);
  WedgeRange out;
  out.usable_stops_model = model.usable_stops;
  out.white = model.white;

  std::vector<double> levels = y;
  levels.push_back(0.0);
  std::sort(levels.begin(), levels.end());
  levels.erase(std::unique(levels.begin(), levels.end()), levels.end());
  std::vector<double> measured(x.size()), modelled(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const std::size_t p =
        static_cast<std::size_t>(std::lower_bound(levels.begin(), levels.end(), y[i]) - levels.begin());
    double step = 0.0;
    if (y[i] <= x[i]) {
      step = p + 1 < levels.size() ? levels[p + 1] - levels[p] : levels[p] - levels[p - 1];
    } else {
      step = levels[p] - levels[p - 1];
    }
    measured[i] = step / x[i];
    modelled[i] = ladder.StepAt(x[i]) / x[i];
  }
  out.usable_stops_measured = UsableStops(x, measured, out.white, criterion);
  out.usable_stops_model_in_wedge = UsableStops(x, modelled, out.white, criterion);
  const double top = x.back(), bottom = x.front();
  out.wedge_limited = out.white > top || ladder.MinPositive() < bottom;
  for (const formats::TalkExposureEntry& t : formats::TalkExposureTable())
    if (t.scheme == scheme.Name()) out.usable_stops_talk = t.talk_stops;

  std::string note;
  if (out.white > top)
    note = "the model's white (max/2^" + Fixed2(criterion.headroom_stops) + " = 2^" +
           Fixed2(std::log2(out.white)) + ") lies above the wedge's top (2^" + Fixed2(std::log2(top)) +
           "): the wedge shows " + Fixed2(out.usable_stops_model_in_wedge) + " of the model's " +
           Fixed2(out.usable_stops_model) + " stops";
  else if (out.usable_stops_model - out.usable_stops_model_in_wedge > 0.25)
    note = "the model's range reaches below the wedge's floor (2^" + Fixed2(std::log2(bottom)) + ")";
  else if (scheme.kind == formats::HdrSchemeKind::kDual &&
           scheme.dual.reconstruction == formats::DualReconstruction::kMax &&
           out.usable_stops_measured < out.usable_stops_model - 0.5)
    note =
        "measured < model: the shipped max(RT0, RT1*M) lets RT1's coarse rounding (steps of M/255 or M/1023) "
        "win below white (xenos_formats/hdr_scheme.h), the model's ladder takes RT0 there (measure the "
        "-ldr reconstruction to see it)";
  else
    note = "measured and model agree within " +
           Fixed2(std::fabs(out.usable_stops_measured - out.usable_stops_model)) + " stop";
  for (const formats::TalkExposureEntry& t : formats::TalkExposureTable())
    if (t.scheme == scheme.Name()) note += "; talk " + Fixed2(t.talk_stops) + ": " + std::string(t.note);
  if (!out.usable_stops_talk) note += "; not in the talk's table";
  out.note = note;
  return out;
}

std::string WedgeRangeTable(const std::vector<std::pair<std::string, WedgeRange>>& schemes) {
  std::string out =
      "usable exposure range in stops below white, measured from the wedge (formats' criterion: relative "
      "step "
      "averaged over 1 stop <= 1.5 %, white = max level / 2^5):\n";
  char line[160];
  std::snprintf(line, sizeof line, "%-10s %9s %12s %7s %6s  %s\n", "scheme", "measured", "model(wedge)",
                "model", "talk", "note");
  out += line;
  for (const auto& [name, w] : schemes) {
    char talk[16] = "-";
    if (w.usable_stops_talk) std::snprintf(talk, sizeof talk, "%.0f", *w.usable_stops_talk);
    std::snprintf(line, sizeof line, "%-10s %9.2f %12.2f %7.2f %6s  ", name.c_str(), w.usable_stops_measured,
                  w.usable_stops_model_in_wedge, w.usable_stops_model, talk);
    out += line + w.note + "\n";
  }
  return out;
}

}  // namespace xs::compare
