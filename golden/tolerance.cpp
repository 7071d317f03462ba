#include "golden/tolerance.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace xs::golden {
namespace {

bool MoreThanPercent(uint64_t count, double percent, uint64_t total) {
  return static_cast<double>(count) * 100.0 > percent * static_cast<double>(total);
}

std::string Fmt(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

}  // namespace

DisplayDiff JudgeDisplay(const core::ImageRgba8& actual, const core::ImageRgba8& expected,
                         const ToleranceRule& rule) {
  DisplayDiff d;
  const std::size_t count = std::min(actual.pixels.size(), expected.pixels.size()) / 4;
  d.pixels = count;
  for (std::size_t i = 0; i < count; ++i) {
    int error = 0;
    for (std::size_t c = 0; c < 4; ++c)
      error = std::max(error, std::abs(static_cast<int>(actual.pixels[i * 4 + c]) -
                                       static_cast<int>(expected.pixels[i * 4 + c])));
    d.differing_px += error > 0;
    d.max_error = std::max(d.max_error, error);
    if (rule.fail) d.over_fail_px += error > *rule.fail;
    if (rule.warn) d.over_warn_px += error > *rule.warn;
  }
  const bool fails = (rule.fail && MoreThanPercent(d.over_fail_px, rule.fail_percent, count)) ||
                     (rule.hard_fail && d.max_error > *rule.hard_fail);
  const bool warns = (rule.warn && MoreThanPercent(d.over_warn_px, rule.warn_percent, count)) ||
                     (rule.hard_warn && d.max_error > *rule.hard_warn);
  d.verdict = fails ? Verdict::kFail : warns ? Verdict::kWarn : Verdict::kPass;
  return d;
}

core::ImageRgba8 DifferenceImage(const core::ImageRgba8& actual, const core::ImageRgba8& expected) {
  core::ImageRgba8 diff = actual;
  for (std::size_t i = 0; i < diff.pixels.size() && i < expected.pixels.size(); ++i) {
    diff.pixels[i] =
        i % 4 == 3 ? uint8_t{255}
                   : static_cast<uint8_t>(std::min(255, 8 * std::abs(static_cast<int>(actual.pixels[i]) -
                                                                     static_cast<int>(expected.pixels[i]))));
  }
  return diff;
}

std::string DescribeRule(const ToleranceRule& rule) {
  std::string out;
  const auto add = [&out](const std::string& part) { out += (out.empty() ? "" : ", ") + part; };
  if (rule.fail) add("fail " + std::to_string(*rule.fail) + " in " + Fmt(rule.fail_percent) + " %");
  if (rule.hard_fail) add("hardfail " + std::to_string(*rule.hard_fail));
  if (rule.warn) add("warn " + std::to_string(*rule.warn) + " in " + Fmt(rule.warn_percent) + " %");
  if (rule.hard_warn) add("hardwarn " + std::to_string(*rule.hard_warn));
  return out.empty() ? "no limit" : out;
}

const char* VerdictName(Verdict verdict) {
  switch (verdict) {
    case Verdict::kPass:
      return "pass";
    case Verdict::kWarn:
      return "warn";
    case Verdict::kFail:
      return "fail";
  }
  return "?";
}

}  // namespace xs::golden
