// Parallel sweeps over 32-bit inputs for the codec tests (TBB). Owns: iterating a set of inputs (a strided
// subset of all 2^32 float patterns, an explicit list, or a code range), comparing a reference map with an
// implementation map on each, checking monotonicity over value-ordered floats, and reporting the first few
// disagreements in hex. Does not own any codec or reference rule.
// The same test body runs sampled (PatternSweep{stride > 1}) in the default suite and over every pattern
// (kEveryPattern) in the `exhaustive` suite. Results are deterministic: the reported mismatches are the ones
// with the lowest input index, whatever the thread count.
#pragma once

#include <gtest/gtest.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <bit>
#include <cinttypes>
#include <cstdint>
#include <cstdio>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace xs::test {

inline constexpr uint64_t kPatternCount = uint64_t{1} << 32;

// The patterns offset, offset + stride, offset + 2 * stride, ... below 2^32.
struct PatternSweep {
  uint64_t stride = 1;
  uint64_t offset = 0;
  constexpr uint64_t Count() const {
    return offset >= kPatternCount ? 0 : (kPatternCount - offset + stride - 1) / stride;
  }
  constexpr uint32_t Bits(uint64_t index) const { return static_cast<uint32_t>(offset + index * stride); }
};
inline constexpr PatternSweep kEveryPattern{1, 0};

// Keeps the `limit` entries with the lowest .index, whatever order they arrive in.
template <class T>
void KeepLowest(std::vector<T>& kept, const T& item, std::size_t limit) {
  if (kept.size() < limit) {
    kept.push_back(item);
    return;
  }
  auto highest =
      std::max_element(kept.begin(), kept.end(), [](const T& a, const T& b) { return a.index < b.index; });
  if (item.index < highest->index) *highest = item;
}

// One disagreement: input index in the sweep, the input (float bits or a code), and both outputs.
struct Mismatch {
  uint64_t index = 0;
  uint32_t input = 0;
  uint32_t expected = 0;
  uint32_t actual = 0;
};

struct SweepReport {
  static constexpr std::size_t kMaxReported = 8;
  uint64_t checked = 0;
  uint64_t mismatch_count = 0;
  std::vector<Mismatch> first;  // the lowest-index mismatches, at most kMaxReported, in index order

  void Add(const Mismatch& mismatch) {
    ++mismatch_count;
    KeepLowest(first, mismatch, kMaxReported);
  }
  static SweepReport Join(SweepReport a, const SweepReport& b) {
    a.checked += b.checked;
    a.mismatch_count += b.mismatch_count;
    a.first.insert(a.first.end(), b.first.begin(), b.first.end());
    std::sort(a.first.begin(), a.first.end(),
              [](const Mismatch& x, const Mismatch& y) { return x.index < y.index; });
    if (a.first.size() > kMaxReported) a.first.resize(kMaxReported);
    return a;
  }
};

// How to print the input of a mismatch.
enum class InputKind { kFloatBits, kCode };

inline std::string Describe(const SweepReport& report, std::string_view what,
                            InputKind kind = InputKind::kFloatBits) {
  std::string text;
  char line[200];
  std::snprintf(line, sizeof line, "%.*s: %" PRIu64 " of %" PRIu64 " inputs disagree; first ones:\n",
                static_cast<int>(what.size()), what.data(), report.mismatch_count, report.checked);
  text += line;
  std::vector<Mismatch> sorted = report.first;
  std::sort(sorted.begin(), sorted.end(),
            [](const Mismatch& x, const Mismatch& y) { return x.index < y.index; });
  for (const Mismatch& m : sorted) {
    if (kind == InputKind::kFloatBits) {
      std::snprintf(line, sizeof line,
                    "  input 0x%08" PRIX32 " (%.9g): expected 0x%" PRIX32 ", actual 0x%" PRIX32 "\n", m.input,
                    static_cast<double>(std::bit_cast<float>(m.input)), m.expected, m.actual);
    } else {
      std::snprintf(line, sizeof line,
                    "  code 0x%" PRIX32 ": expected 0x%08" PRIX32 ", actual 0x%08" PRIX32 "\n", m.input,
                    m.expected, m.actual);
    }
    text += line;
  }
  return text;
}

inline ::testing::AssertionResult SweepPassed(const SweepReport& report, std::string_view what,
                                              InputKind kind = InputKind::kFloatBits) {
  if (report.mismatch_count == 0 && report.checked > 0) return ::testing::AssertionSuccess();
  if (report.checked == 0) return ::testing::AssertionFailure() << what << ": no input was checked";
  return ::testing::AssertionFailure() << Describe(report, what, kind);
}

inline constexpr uint64_t kSweepGrain = 1u << 14;

// Core: inputs input_of(0 .. count-1); expected(input) and actual(input) are uint32_t -> uint32_t maps.
template <class InputOf, class Expected, class Actual>
SweepReport CompareMaps(uint64_t count, InputOf input_of, Expected expected, Actual actual) {
  return tbb::parallel_reduce(
      tbb::blocked_range<uint64_t>(0, count, kSweepGrain), SweepReport{},
      [&](const tbb::blocked_range<uint64_t>& range, SweepReport acc) {
        for (uint64_t i = range.begin(); i != range.end(); ++i) {
          const uint32_t input = input_of(i);
          const uint32_t e = expected(input);
          const uint32_t a = actual(input);
          if (e != a) acc.Add({i, input, e, a});
        }
        acc.checked += range.size();
        return acc;
      },
      [](SweepReport a, const SweepReport& b) { return SweepReport::Join(std::move(a), b); });
}

// A strided subset of all float patterns (kEveryPattern: all of them). The maps take the float bits.
template <class Expected, class Actual>
SweepReport ComparePatterns(PatternSweep sweep, Expected expected, Actual actual) {
  return CompareMaps(
      sweep.Count(), [sweep](uint64_t i) { return sweep.Bits(i); }, expected, actual);
}

// An explicit list of inputs (float bits or codes).
template <class Expected, class Actual>
SweepReport ComparePoints(std::span<const uint32_t> inputs, Expected expected, Actual actual) {
  return CompareMaps(
      inputs.size(), [inputs](uint64_t i) { return inputs[i]; }, expected, actual);
}

// Every code 0 .. count-1.
template <class Expected, class Actual>
SweepReport CompareCodes(uint64_t count, Expected expected, Actual actual) {
  return CompareMaps(
      count, [](uint64_t i) { return static_cast<uint32_t>(i); }, expected, actual);
}

// ---------------------------------------------------------------------------------------------------------
// Value order of floats. Key k in [0, 2^32) -> bits, increasing in value: -NaNs, -Inf, ..., -0, +0, ...,
// +Inf, +NaNs. The keys from kOrderedKeyNegInf to kOrderedKeyPosInf are exactly the non-NaN floats, in order.
constexpr uint32_t BitsOfOrderedKey(uint32_t key) {
  return (key & 0x80000000u) != 0 ? key ^ 0x80000000u : ~key;
}
inline constexpr uint32_t kOrderedKeyNegInf = 0x007FFFFFu;  // BitsOfOrderedKey -> 0xFF800000
inline constexpr uint32_t kOrderedKeyPosInf = 0xFF800000u;  // BitsOfOrderedKey -> 0x7F800000
static_assert(BitsOfOrderedKey(kOrderedKeyNegInf) == 0xFF800000u &&
              BitsOfOrderedKey(kOrderedKeyPosInf) == 0x7F800000u);

// Two neighbouring sample inputs x < y whose outputs decrease.
struct MonotoneViolation {
  uint64_t index = 0;
  uint32_t lower_input = 0, upper_input = 0;
  uint32_t lower_code = 0, upper_code = 0;
};

struct MonotoneReport {
  uint64_t checked_pairs = 0;
  uint64_t violation_count = 0;
  std::vector<MonotoneViolation> first;
};

// Samples the non-NaN floats in value order at every `stride`-th key (the last, +Inf, always included) and
// checks value_of(encode(x)) <= value_of(encode(y)) for each neighbouring pair x < y. `encode` maps float
// bits to a code; `value_of` maps a code to its value (a double, so signed codes compare by value).
template <class Encode, class ValueOf>
MonotoneReport CheckMonotone(uint64_t stride, Encode encode, ValueOf value_of) {
  const uint64_t span = uint64_t{kOrderedKeyPosInf} - kOrderedKeyNegInf;
  const uint64_t steps = (span + stride - 1) / stride;  // pairs; the last pair ends at +Inf
  auto key_of = [&](uint64_t i) {
    return static_cast<uint32_t>(i >= steps ? kOrderedKeyPosInf : kOrderedKeyNegInf + i * stride);
  };
  return tbb::parallel_reduce(
      tbb::blocked_range<uint64_t>(0, steps, kSweepGrain), MonotoneReport{},
      [&](const tbb::blocked_range<uint64_t>& range, MonotoneReport acc) {
        for (uint64_t i = range.begin(); i != range.end(); ++i) {
          const uint32_t lo_bits = BitsOfOrderedKey(key_of(i));
          const uint32_t hi_bits = BitsOfOrderedKey(key_of(i + 1));
          const uint32_t lo_code = encode(lo_bits);
          const uint32_t hi_code = encode(hi_bits);
          if (value_of(lo_code) > value_of(hi_code)) {
            ++acc.violation_count;
            KeepLowest(acc.first, MonotoneViolation{i, lo_bits, hi_bits, lo_code, hi_code},
                       SweepReport::kMaxReported);
          }
        }
        acc.checked_pairs += range.size();
        return acc;
      },
      [](MonotoneReport a, const MonotoneReport& b) {
        a.checked_pairs += b.checked_pairs;
        a.violation_count += b.violation_count;
        a.first.insert(a.first.end(), b.first.begin(), b.first.end());
        std::sort(a.first.begin(), a.first.end(),
                  [](const MonotoneViolation& x, const MonotoneViolation& y) { return x.index < y.index; });
        if (a.first.size() > SweepReport::kMaxReported) a.first.resize(SweepReport::kMaxReported);
        return a;
      });
}

inline ::testing::AssertionResult MonotonePassed(const MonotoneReport& report, std::string_view what) {
  if (report.violation_count == 0 && report.checked_pairs > 0) return ::testing::AssertionSuccess();
  auto failure = ::testing::AssertionFailure();
  failure << what << ": " << report.violation_count << " of " << report.checked_pairs << " pairs decrease:\n";
  char line[200];
  std::vector<MonotoneViolation> sorted = report.first;
  std::sort(sorted.begin(), sorted.end(),
            [](const MonotoneViolation& x, const MonotoneViolation& y) { return x.index < y.index; });
  for (const MonotoneViolation& v : sorted) {
    std::snprintf(line, sizeof line,
                  "  0x%08" PRIX32 " -> 0x%" PRIX32 " but larger 0x%08" PRIX32 " -> 0x%" PRIX32 "\n",
                  v.lower_input, v.lower_code, v.upper_input, v.upper_code);
    failure << line;
  }
  return failure;
}

}  // namespace xs::test
