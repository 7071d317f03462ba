// The encoder comparisons shared by the default suite (codecs_test.cpp, sampled) and the exhaustive suite
// (codecs_exhaustive.cpp, all 2^32 patterns): one row per encoder and setting, pairing the implementation
// with its reference from reference_codecs.h, plus the boundary inputs of its format. Owns: that table, the
// boundary-point generators and the shared test body. Does not own the references or the sweep machinery.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cinttypes>
#include <cstdint>
#include <cstdio>
#include <ostream>
#include <string>
#include <vector>

#include "tests/xenos_formats/float_sweep.h"
#include "tests/xenos_formats/reference_codecs.h"
#include "xenos_formats/fixed16.h"
#include "xenos_formats/float20e4.h"
#include "xenos_formats/float7e3.h"
#include "xenos_formats/hardware_unknowns.h"
#include "xenos_formats/pwl_gamma.h"
#include "xenos_formats/unorm.h"
#include "xenos_formats/xenos_half.h"

namespace xs::test {

// ---- boundary inputs
// ----------------------------------------------------------------------------------------

inline void AddValue(std::vector<float>& bases, double value) { bases.push_back(static_cast<float>(value)); }

// Every code's value and its midpoint with the next code, for a format with `count` increasing codes.
template <class ValueOf>
void AddValuesAndMidpoints(std::vector<float>& bases, uint32_t count, ValueOf value_of) {
  for (uint32_t c = 0; c < count; ++c) {
    AddValue(bases, value_of(c));
    if (c + 1 < count) AddValue(bases, (value_of(c) + value_of(c + 1)) / 2.0);  // exact: adjacent values
  }
}

inline std::vector<float> Bases7e3() {
  std::vector<float> bases;
  AddValuesAndMidpoints(bases, 1024, ref::Float7e3TableValue);
  // Denormal ties shifted by whole units of the 2^-25 truncation quantum of Xenia's rule (and by less, via
  // the
  // +-ulp neighbours every base gets): the inputs that separate the two 7e3 encoders.
  for (uint32_t m = 0; m < 128; ++m) {
    const double tie = (m + 0.5) / 512.0;
    for (int k = 1; k <= 2; ++k) {
      AddValue(bases, tie + k * 0x1p-25);
      AddValue(bases, tie - k * 0x1p-25);
    }
  }
  for (double v : {31.9, 32.0, 1e9}) AddValue(bases, v);
  return bases;
}

inline std::vector<float> BasesXenosHalf() {
  std::vector<float> bases;
  AddValuesAndMidpoints(bases, 0x8000, ref::XenosHalfTableMagnitude);
  for (double v : {131024.0, 131072.0, 1e6, 1e30}) AddValue(bases, v);  // above the extended maximum
  return bases;
}

// The sampled 20e4 codes: all of the lowest and highest 4096, the edges of every binade, and every 4099th
// code.
inline std::vector<uint32_t> SampledCodes20e4() {
  std::vector<uint32_t> codes;
  for (uint32_t c = 0; c < 4096; ++c) {
    codes.push_back(c);
    codes.push_back(0xFFFFFFu - c);
  }
  for (uint32_t e = 0; e < 16; ++e) {
    for (uint32_t m : {0u, 1u, 2u, 3u, 0x7FFFFu, 0x80000u, 0x80001u, 0xFFFFDu, 0xFFFFEu, 0xFFFFFu}) {
      codes.push_back((e << 20) | m);
    }
  }
  for (uint32_t c = 0; c < ref::kFloat20e4Count; c += 4099) codes.push_back(c);
  std::sort(codes.begin(), codes.end());
  codes.erase(std::unique(codes.begin(), codes.end()), codes.end());
  return codes;
}

inline std::vector<float> Bases20e4() {
  std::vector<float> bases;
  for (uint32_t c : SampledCodes20e4()) {
    AddValue(bases, ref::Float20e4Value(c));
    if (c + 1 < ref::kFloat20e4Count) {
      const double mid = (ref::Float20e4Value(c) + ref::Float20e4Value(c + 1)) / 2.0;
      AddValue(bases, mid);
      if (c < 0x100000u) {  // denormal ties moved by whole units of Xenia's 2^-37 truncation quantum
        for (int k = 1; k <= 2; ++k) {
          AddValue(bases, mid + k * 0x1p-37);
          AddValue(bases, mid - k * 0x1p-37);
        }
      }
    }
  }
  for (double v : {2.0, 4.0, 1e9}) AddValue(bases, v);
  return bases;
}

// Unorm n: each code's decoded value k/(2^n-1) and the rounding boundaries (k +- 1/2)/(2^n-1), to the nearest
// float (the +-3 ulp neighbourhood then covers where the binary32 product crosses k + 1/2).
inline void AddUnormBoundaries(std::vector<float>& bases, uint32_t k, double scale) {
  AddValue(bases, k / scale);
  AddValue(bases, (k + 0.5) / scale);
  AddValue(bases, (k - 0.5) / scale);
}
template <int kBits>
std::vector<float> BasesUnorm() {
  std::vector<float> bases;
  const double scale = ref::UnormScale(kBits);
  for (uint32_t k = 0; k <= (1u << kBits) - 1u; ++k) AddUnormBoundaries(bases, k, scale);
  for (double v : {1.5, 1e9}) AddValue(bases, v);
  return bases;
}

inline std::vector<float> BasesUnorm24() {
  std::vector<float> bases;
  const double scale = 16777215.0;
  for (uint32_t k = 0; k < 4096; ++k) {
    for (uint32_t base : {0u, 0x400000u - 2048u, 0x800000u - 2048u, 0xFFFFFFu - 4095u}) {
      AddUnormBoundaries(bases, base + k, scale);
    }
  }
  for (uint32_t k = 0; k < 0xFFFFFFu; k += 4099) AddUnormBoundaries(bases, k, scale);
  return bases;
}

inline std::vector<float> BasesFixed16() {
  std::vector<float> bases;
  const double scale = 32767.0 / 32.0;
  for (int32_t k = 0; k <= 32767; ++k) {
    AddValue(bases, k / scale);
    AddValue(bases, (k + 0.5) / scale);
    AddValue(bases, (k - 0.5) / scale);
  }
  for (double v : {31.999, 32.0, 32.001, 33.0, 1e9}) AddValue(bases, v);
  return bases;
}

inline std::vector<float> BasesPwlGamma() {
  std::vector<float> bases;
  for (uint32_t j = 0; j <= 1023; ++j) AddUnormBoundaries(bases, j, 1023.0);  // x = L*1023 crosses integers
  for (uint32_t g = 0; g < 256; ++g) AddValue(bases, ref::PwlGammaToLinear10(g) / 1023.0);
  for (double v : {1.5, 1e9}) AddValue(bases, v);
  return bases;
}

// Specials every encoder sees: signed zeros, infinities, NaNs with several payloads, binary32 denormals,
// every power of two (each binade edge of binary32) and the largest float.
inline std::vector<uint32_t> SpecialPatterns() {
  std::vector<uint32_t> bits = {0x00000000u, 0x80000000u, 0x7F800000u, 0xFF800000u, 0x7FC00000u, 0xFFC00000u,
                                0x7F800001u, 0xFF800001u, 0x7FFFFFFFu, 0xFFFFFFFFu, 0x7FA00000u, 0x00000001u,
                                0x80000001u, 0x007FFFFFu, 0x807FFFFFu, 0x00400000u, 0x7F7FFFFFu, 0xFF7FFFFFu};
  for (uint32_t e = 1; e < 255; ++e) {
    for (uint32_t sign : {0u, 0x80000000u}) {
      const uint32_t power = sign | (e << 23);
      bits.push_back(power);
      bits.push_back(power + 1);
      bits.push_back(power - 1);
    }
  }
  return bits;
}

// Each base (as a magnitude), its neighbours up to +-3 ulps, both signs; plus the specials; sorted and
// unique.
inline std::vector<uint32_t> ExpandBoundaries(const std::vector<float>& bases) {
  std::vector<uint32_t> points = SpecialPatterns();
  for (float base : bases) {
    const int64_t center = ref::BitsOf(base) & 0x7FFFFFFFu;
    for (int64_t d = -3; d <= 3; ++d) {
      const int64_t b = center + d;
      if (b < 0 || b > 0x7F800000) continue;
      points.push_back(static_cast<uint32_t>(b));
      points.push_back(static_cast<uint32_t>(b) | 0x80000000u);
    }
  }
  std::sort(points.begin(), points.end());
  points.erase(std::unique(points.begin(), points.end()), points.end());
  return points;
}

// ---- the table
// ----------------------------------------------------------------------------------------------

struct EncodeCase {
  const char* name;                        // also the gtest parameter name
  uint32_t (*reference)(float);            // from reference_codecs.h
  uint32_t (*implementation)(float);       // the codec under test
  double (*code_value)(uint32_t code);     // the reference value of a code (monotonicity compares these)
  std::vector<float> (*boundary_bases)();  // inputs whose +-3 ulp neighbourhoods are checked
  bool exhaustive;                         // part of the all-2^32 suite
};

inline double Value7e3(uint32_t code) { return ref::Float7e3Value(code); }
inline double ValueHalf(uint32_t code) { return ref::XenosHalfValue(code); }
inline double Value20e4(uint32_t code) { return ref::Float20e4Value(code); }
inline double ValueFixed16(uint32_t code) { return static_cast<double>(ref::DecodeFixed16(code)); }
inline double ValueCode(uint32_t code) { return static_cast<double>(code); }  // unorm, PWL: code order

template <formats::Fp16Range kRange, formats::Fp16Rounding kRounding>
uint32_t RefHalf(float x) {
  return ref::EncodeXenosHalf(x, kRange, kRounding);
}
template <formats::Fp16Range kRange, formats::Fp16Rounding kRounding>
uint32_t ImplHalf(float x) {
  return formats::XenosHalf::Encode(x, kRange, kRounding).Bits();
}
template <int kBits>
uint32_t RefUnorm(float x) {
  return ref::EncodeUnormF32(x, kBits);
}
template <int kBits>
uint32_t ImplUnorm(float x) {
  return formats::EncodeUnormF32MulAddTrunc(x, kBits);
}

using R = formats::Fp16Range;
using Q = formats::Fp16Rounding;

inline const std::array<EncodeCase, 14> kEncodeCases = {{
    {"f7e3_xenia", ref::EncodeFloat7e3XeniaShiftThenRne,
     [](float x) { return formats::Float7e3::EncodeXeniaShiftThenRne(x).Bits(); }, Value7e3, Bases7e3, true},
    {"f7e3_exact_rne", ref::EncodeFloat7e3ExactRne,
     [](float x) { return formats::Float7e3::EncodeExactRne(x).Bits(); }, Value7e3, Bases7e3, true},
    {"f16_ieee_rne", RefHalf<R::kIeee65504, Q::kNearestEven>, ImplHalf<R::kIeee65504, Q::kNearestEven>,
     ValueHalf, BasesXenosHalf, true},
    {"f16_ieee_toward_zero", RefHalf<R::kIeee65504, Q::kTowardZero>, ImplHalf<R::kIeee65504, Q::kTowardZero>,
     ValueHalf, BasesXenosHalf, true},
    {"f16_extended_rne", RefHalf<R::kExtended131008, Q::kNearestEven>,
     ImplHalf<R::kExtended131008, Q::kNearestEven>, ValueHalf, BasesXenosHalf, true},
    {"f16_extended_toward_zero", RefHalf<R::kExtended131008, Q::kTowardZero>,
     ImplHalf<R::kExtended131008, Q::kTowardZero>, ValueHalf, BasesXenosHalf, true},
    {"f20e4_rne", ref::EncodeFloat20e4XeniaRne,
     [](float x) { return formats::Float20e4::EncodeXeniaShiftThenRne(x).Bits(); }, Value20e4, Bases20e4,
     true},
    {"f20e4_truncate", ref::EncodeFloat20e4XeniaTruncate,
     [](float x) { return formats::Float20e4::EncodeXeniaShiftThenTruncate(x).Bits(); }, Value20e4, Bases20e4,
     true},
    {"unorm2", RefUnorm<2>, ImplUnorm<2>, ValueCode, BasesUnorm<2>, false},
    {"unorm8", RefUnorm<8>, ImplUnorm<8>, ValueCode, BasesUnorm<8>, false},
    {"unorm10", RefUnorm<10>, ImplUnorm<10>, ValueCode, BasesUnorm<10>, false},
    {"unorm24", ref::EncodeUnorm24, formats::EncodeUnorm24F32MulRne, ValueCode, BasesUnorm24, false},
    {"fixed16", ref::EncodeFixed16, [](float x) { return formats::Fixed16::EncodeRoundHalfAway(x).Bits(); },
     ValueFixed16, BasesFixed16, false},
    {"pwl_gamma8", ref::EncodePwlGamma, formats::EncodeLinearToPwlGammaF32, ValueCode, BasesPwlGamma, false},
}};

inline std::vector<EncodeCase> ExhaustiveEncodeCases() {
  std::vector<EncodeCase> cases;
  for (const EncodeCase& c : kEncodeCases) {
    if (c.exhaustive) cases.push_back(c);
  }
  return cases;
}

// gtest prints a parameter with this (ctest names show the case, not its bytes).
inline void PrintTo(const EncodeCase& c, std::ostream* os) { *os << c.name; }

inline std::string EncodeCaseName(const ::testing::TestParamInfo<EncodeCase>& info) {
  return info.param.name;
}

// The shared body: the implementation equals the reference on every input of the sweep.
inline void ExpectEncoderMatchesReferenceOver(const EncodeCase& c, PatternSweep sweep) {
  const SweepReport report = ComparePatterns(
      sweep, [&c](uint32_t bits) { return c.reference(ref::FloatOf(bits)); },
      [&c](uint32_t bits) { return c.implementation(ref::FloatOf(bits)); });
  EXPECT_TRUE(SweepPassed(report, c.name));
  EXPECT_EQ(report.checked, sweep.Count());
  std::printf("[   info   ] %s: %" PRIu64 " float patterns compared (stride %" PRIu64 ", offset %" PRIu64
              ")\n",
              c.name, report.checked, sweep.stride, sweep.offset);
}

}  // namespace xs::test
