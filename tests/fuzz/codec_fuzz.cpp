// Fuzzes the number and code parsers of `xenoscope encode` / `decode` (core/parse_number.h) and the codec
// names (xenos_formats/scalar_codec.h): line 1 of the input is a codec name, every further line a value to
// encode and a code to decode with it (or with every codec when the name is unknown).
#include <string_view>
#include <vector>

#include "core/parse_number.h"
#include "tests/fuzz/fuzz_input.h"
#include "xenos_formats/scalar_codec.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const size_t newline = text.find('\n');
  const std::string_view name = text.substr(0, newline);
  std::vector<xs::formats::ScalarCodec> codecs;
  if (const auto codec = xs::formats::ParseScalarCodec(name)) {
    codecs.push_back(*codec);
  } else {
    for (const xs::formats::ScalarCodecInfo& info : xs::formats::kScalarCodecs) codecs.push_back(info.codec);
  }
  xs::formats::XenosUnknowns extended;
  extended.fp16_range = xs::formats::Fp16Range::kExtended131008;
  extended.fp16_rounding = xs::formats::Fp16Rounding::kTowardZero;
  if (newline == std::string_view::npos) return 0;
  std::string_view rest = text.substr(newline + 1);
  while (!rest.empty()) {
    const size_t end = rest.find('\n');
    const std::string_view line = rest.substr(0, end);
    const xs::core::Expected<float> value = xs::core::ParseFloatInput(line);
    for (const xs::formats::ScalarCodec codec : codecs) {
      const xs::formats::ScalarCodecInfo& info = xs::formats::Info(codec);
      if (value) {
        for (const xs::formats::XenosUnknowns& unknowns : {xs::formats::XenosUnknowns{}, extended}) {
          const uint32_t code = xs::formats::EncodeScalar(codec, *value, unknowns);
          if (info.code_bits < 32 && code >> info.code_bits != 0)
            __builtin_trap();  // a code wider than its field
          (void)xs::formats::DecodeScalar(codec, code);
        }
      }
      if (const xs::core::Expected<uint32_t> code = xs::core::ParseCodeInput(line, info.code_bits)) {
        (void)xs::formats::DecodeScalar(codec, *code);
      }
    }
    if (end == std::string_view::npos) break;
    rest = rest.substr(end + 1);
  }
  return 0;
}
