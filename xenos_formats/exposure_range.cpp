#include "xenos_formats/exposure_range.h"

#include <algorithm>
#include <cmath>

#include "xenos_formats/format_traits.h"
#include "xenos_formats/scalar_codec.h"

namespace xs::formats {
namespace {

ScalarCodec CodecForChannel(ChannelKind kind, int bits) {
  switch (kind) {
    case ChannelKind::kUnorm:
      return bits == 2 ? ScalarCodec::kUnorm2 : bits == 8 ? ScalarCodec::kUnorm8 : ScalarCodec::kUnorm10;
    case ChannelKind::kPwlGamma8:
      return ScalarCodec::kPwlGamma8;
    case ChannelKind::kFloat7e3:
      return ScalarCodec::k7e3;
    case ChannelKind::kFixed16:
      return ScalarCodec::kFixed16;
    case ChannelKind::kXenosHalf:
      return ScalarCodec::kF16;
    case ChannelKind::kFloat32:
    case ChannelKind::kNone:
      return ScalarCodec::kF32;
  }
  return ScalarCodec::kF32;
}

// Binary32 has 2^31 non-negative codes: too many to list, so its ladder is analytic (see Segment).
constexpr uint64_t kMaxListedCodes = uint64_t{1} << 17;

std::vector<double> LevelsOfCodec(ScalarCodec codec, const XenosUnknowns& unknowns, double scale,
                                  bool squared) {
  const uint32_t max_code = MaxNonNegativeCode(codec, unknowns);
  std::vector<double> levels;
  levels.reserve(max_code + 1u);
  for (uint32_t code = 0; code <= max_code; ++code) {
    double v = static_cast<double>(DecodeScalar(codec, code));
    if (squared) v *= v;
    levels.push_back(v * scale);
  }
  return levels;
}

}  // namespace

ValueLadder ValueLadder::ForFormat(ColorFormat format, const XenosUnknowns& unknowns) {
  const ChannelLayout& channel = Traits(format).channels[0];
  ValueLadder ladder;
  if (channel.kind == ChannelKind::kFloat32) {
    // Binary32 as a minifloat: 8 exponent bits, 23 mantissa bits, bias 127, top binade excluded (Inf/NaN).
    return ForMiniFloat(8, 23, 127);
  }
  const ScalarCodec codec = CodecForChannel(channel.kind, channel.bits);
  Segment segment;
  segment.levels = LevelsOfCodec(codec, unknowns, 1.0, false);
  segment.lo = 0.0;
  segment.hi = segment.levels.back();
  ladder.segments_.push_back(std::move(segment));
  return ladder;
}

ValueLadder ValueLadder::ForScheme(const HdrScheme& scheme, const XenosUnknowns& unknowns) {
  if (scheme.kind != HdrSchemeKind::kDual) {
    const HdrTarget target = scheme.Target(0);
    return target.format ? ForFormat(*target.format, unknowns) : ForMiniFloat(8, 23, 127);
  }
  ValueLadder ladder;
  const double m = scheme.Multiplier();
  for (int t = 0; t < 2; ++t) {
    const ChannelLayout& channel = Traits(*scheme.Target(t).format).channels[0];
    const bool squared = t == 0 ? scheme.dual.rt0_gamma2 : scheme.dual.rt1_gamma2;
    Segment segment;
    segment.levels =
        LevelsOfCodec(CodecForChannel(channel.kind, channel.bits), unknowns, t == 0 ? 1.0 : m, squared);
    // RT0 serves (0, 1]: max(RT0, RT1*M) takes the precise LDR value there. RT1*M serves values above 1.
    segment.lo = t == 0 ? 0.0 : 1.0;
    segment.hi = t == 0 ? 1.0 : segment.levels.back();
    ladder.segments_.push_back(std::move(segment));
  }
  return ladder;
}

ValueLadder ValueLadder::ForMiniFloat(int exponent_bits, int mantissa_bits, int bias) {
  ValueLadder ladder;
  Segment segment;
  const int max_exponent = (1 << exponent_bits) - 1;
  const bool ieee_like = exponent_bits == 8 && mantissa_bits == 23;  // binary32: top exponent is Inf/NaN
  const int top = ieee_like ? max_exponent - 1 : max_exponent;
  const uint64_t mantissa_count = uint64_t{1} << mantissa_bits;
  if (mantissa_count * static_cast<uint64_t>(top + 1) <= kMaxListedCodes) {
    for (int e = 0; e <= top; ++e) {
      for (uint64_t m = 0; m < mantissa_count; ++m) {
        const double frac = static_cast<double>(m) / static_cast<double>(mantissa_count);
        segment.levels.push_back(e == 0 ? std::ldexp(frac, 1 - bias) : std::ldexp(1.0 + frac, e - bias));
      }
    }
    segment.hi = segment.levels.back();
  } else {
    for (int e = 0; e <= top + 1; ++e) segment.levels.push_back(e == 0 ? 0.0 : std::ldexp(1.0, e - bias));
    segment.analytic_mantissa_bits = mantissa_bits;
    segment.hi = std::ldexp(2.0 - std::ldexp(1.0, -mantissa_bits), top - bias);
  }
  ladder.segments_.push_back(std::move(segment));
  return ladder;
}

ValueLadder ValueLadder::ForUnsignedFixed(int bits, double max_value) {
  ValueLadder ladder;
  Segment segment;
  const uint32_t max_code = (1u << bits) - 1u;
  for (uint32_t code = 0; code <= max_code; ++code) {
    segment.levels.push_back(max_value * static_cast<double>(code) / static_cast<double>(max_code));
  }
  segment.hi = max_value;
  ladder.segments_.push_back(std::move(segment));
  return ladder;
}

double ValueLadder::MaxValue() const { return segments_.back().hi; }

double ValueLadder::MinPositive() const {
  const Segment& first = segments_.front();
  if (first.analytic_mantissa_bits > 0) {
    return first.levels[1] * std::ldexp(1.0, -first.analytic_mantissa_bits);  // smallest denormal
  }
  for (double v : first.levels) {
    if (v > 0.0) return v;
  }
  return 0.0;
}

double ValueLadder::StepAt(double value) const {
  const Segment* segment = &segments_.back();
  for (const Segment& s : segments_) {
    if (value <= s.hi) {
      segment = &s;
      break;
    }
  }
  const std::vector<double>& levels = segment->levels;
  if (segment->analytic_mantissa_bits > 0) {  // levels hold binade edges
    auto it = std::upper_bound(levels.begin(), levels.end(), value);
    std::size_t binade = it == levels.begin() ? 0 : static_cast<std::size_t>(it - levels.begin()) - 1;
    binade = std::clamp<std::size_t>(binade, 1, levels.size() - 2);  // denormals share binade 1's spacing
    return levels[binade] * std::ldexp(1.0, -segment->analytic_mantissa_bits);
  }
  auto it = std::upper_bound(levels.begin(), levels.end(), value);  // first level > value
  std::size_t upper = static_cast<std::size_t>(it - levels.begin());
  if (upper >= levels.size()) upper = levels.size() - 1;
  if (upper == 0) upper = 1;
  return levels[upper] - levels[upper - 1];
}

ExposureRange ComputeExposureRange(const ValueLadder& ladder, const ExposureCriterion& criterion) {
  ExposureRange range;
  range.max_value = ladder.MaxValue();
  range.white = range.max_value * std::exp2(-criterion.headroom_stops);
  range.min_positive = ladder.MinPositive();
  if (range.min_positive <= 0.0 || range.white <= range.min_positive) return range;
  constexpr int kWindowSamples = 32;
  const int spp = criterion.samples_per_stop;
  const double top_log2 = std::log2(range.white);
  const double bottom_log2 = std::log2(range.min_positive);
  int usable_samples = 0;
  for (int k = 0;; ++k) {
    const double log2_v = top_log2 - (static_cast<double>(k) + 0.5) / spp;  // sample centres in (bottom, top]
    if (log2_v < bottom_log2) break;
    double mean_relative_step = 0.0;
    for (int j = 0; j < kWindowSamples; ++j) {
      const double offset = ((static_cast<double>(j) + 0.5) / kWindowSamples - 0.5) * criterion.window_stops;
      const double u = std::exp2(log2_v + offset);
      mean_relative_step += ladder.StepAt(u) / u;
    }
    mean_relative_step /= kWindowSamples;
    if (mean_relative_step <= criterion.banding_threshold) ++usable_samples;
  }
  range.usable_stops = static_cast<double>(usable_samples) / spp;
  return range;
}

const std::vector<TalkExposureEntry>& TalkExposureTable() {
  static const std::vector<TalkExposureEntry> table = {
      {"16f", "16f", 30.0,
       "talk's 30 = the 30 normal binades of fp16; the model adds ~4 usable denormal stops and loses the 5 "
       "of "
       "headroom (IEEE range; the extended 131008 range adds one)"},
      {"7e3", "10-bit 7e3", 3.0, "agrees: 2 normal binades + ~1 denormal binade below white"},
      {"10bit", "10-bit lin.", 0.0, "agrees: with white 5 stops below 1.0 the step is 3 % at white"},
      {"8bit", "8-bit xRGB", 0.0, "agrees: no headroom is possible"},
      {"16bit", "16-bit lin.", 5.0,
       "talk's 5 fits an unsigned 16-bit [0, 32] target (step 32/65535); Xenos k_16_16_16_16 is signed "
       "(step 32/32767), one stop less"},
      {"dual8+8", "8-bit xRGB + 8-bit xRGB", 7.0,
       "talk counts the log2(M) = 7 stops RT1 adds above white; above 1.0 RT1*M steps by M/255, far over the "
       "threshold, so the model counts only RT0's stops below white"},
  };
  return table;
}

}  // namespace xs::formats
