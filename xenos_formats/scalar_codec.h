// The scalar codecs by name, as `xenoscope encode/decode --codec NAME` and the exposure-range model use
// them: one channel value <-> one code. Owns: the registry (names, code widths, signedness) and dispatch.
// Does not own any rounding rule: each entry calls the value type that defines it.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

#include "xenos_formats/hardware_unknowns.h"

namespace xs::formats {

enum class ScalarCodec : uint8_t {
  k7e3,        // Float7e3::EncodeXeniaShiftThenRne
  k7e3Exact,   // Float7e3::EncodeExactRne
  kUnorm2,     // 2-bit alpha, trunc(sat*3 + 0.5)
  kUnorm8,     // trunc(sat*255 + 0.5)
  kPwlGamma8,  // k_8_8_8_8_GAMMA channel: linear float <-> 8-bit gamma code
  kUnorm10,    // trunc(sat*1023 + 0.5)
  kFixed16,    // [-32, 32], round half away from zero
  kF16,        // Xenos fp16 (range and rounding from XenosUnknowns)
  kF32,        // raw binary32
  kUnorm24,    // D24 depth, RNE(z*16777215)
  k20e4,       // D24FS8 depth, RNE
  k20e4Trunc,  // D24FS8 depth, truncating
};

struct ScalarCodecInfo {
  ScalarCodec codec;
  std::string_view name;
  uint8_t code_bits;
  std::string_view rounding;  // one line: what the encoder's rounding is
};

inline constexpr std::array<ScalarCodecInfo, 12> kScalarCodecs = {{
    {ScalarCodec::k7e3, "7e3", 10,
     "clamp [0,31.875] (NaN,-0 -> 0); RNE at bit 16, denormals shifted before rounding"},
    {ScalarCodec::k7e3Exact, "7e3-exact", 10, "clamp [0,31.875] (NaN,-0 -> 0); exact round-to-nearest-even"},
    {ScalarCodec::kUnorm2, "unorm2", 2, "trunc(f32(f32(sat(x)*3) + 0.5)), NaN -> 0"},
    {ScalarCodec::kUnorm8, "unorm8", 8, "trunc(f32(f32(sat(x)*255) + 0.5)), NaN -> 0"},
    {ScalarCodec::kPwlGamma8, "pwl-gamma8", 8,
     "x = f32(sat(L)*1023); truncating PWL pieces 1, 1/2, 1/4, 1/8"},
    {ScalarCodec::kUnorm10, "unorm10", 10, "trunc(f32(f32(sat(x)*1023) + 0.5)), NaN -> 0"},
    {ScalarCodec::kFixed16, "fixed16", 16,
     "clamp [-32,32] (NaN -> 0); f32 x*32767/32, +-0.5 by sign, truncate"},
    {ScalarCodec::kF16, "f16", 16, "Xenos fp16: clamp to range max, round (default RNE), NaN -> +0"},
    {ScalarCodec::kF32, "f32", 32, "raw bits"},
    {ScalarCodec::kUnorm24, "unorm24", 24, "RNE(f32(sat(z)*16777215)), NaN -> 0"},
    {ScalarCodec::k20e4, "20e4", 24, "NaN,<=0 -> 0; >=2-2^-20 -> max; RNE at bit 3, denormals shifted first"},
    {ScalarCodec::k20e4Trunc, "20e4-trunc", 24, "as 20e4 but truncating"},
}};

std::optional<ScalarCodec> ParseScalarCodec(std::string_view name);
const ScalarCodecInfo& Info(ScalarCodec codec);

// Encode one value; the result fits in Info(codec).code_bits.
uint32_t EncodeScalar(ScalarCodec codec, float value, const XenosUnknowns& unknowns = {});
// Decode one code; bits above code_bits are ignored (callers validate input codes first).
float DecodeScalar(ScalarCodec codec, uint32_t code);
// The code to which DecodeScalar is monotone non-decreasing over [0, this], i.e. the non-negative half of
// signed codecs (fixed16, f16, f32) and the whole code space of unsigned ones.
uint32_t MaxNonNegativeCode(ScalarCodec codec, const XenosUnknowns& unknowns = {});

}  // namespace xs::formats
