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
  std::vector<xs::ScalarCodec> codecs;
  if (const auto codec = xs::ParseScalarCodec(name)) {
    codecs.push_back(*codec);
  } else {
    for (const xs::ScalarCodecInfo& info : xs::kScalarCodecs) codecs.push_back(info.codec);
  }
  xs::XenosUnknowns extended;
  extended.fp16_range = xs::Fp16Range::kExtended131008;
  extended.fp16_rounding = xs::Fp16Rounding::kTowardZero;
  if (newline == std::string_view::npos) return 0;
  std::string_view rest = text.substr(newline + 1);
  while (!rest.empty()) {
    const size_t end = rest.find('\n');
    const std::string_view line = rest.substr(0, end);
    const xs::Expected<float> value = xs::ParseFloatInput(line);
    for (const xs::ScalarCodec codec : codecs) {
      const xs::ScalarCodecInfo& info = xs::Info(codec);
      if (value) {
        for (const xs::XenosUnknowns& unknowns : {xs::XenosUnknowns{}, extended}) {
          const uint32_t code = xs::EncodeScalar(codec, *value, unknowns);
          if (info.code_bits < 32 && code >> info.code_bits != 0)
            __builtin_trap();  // a code wider than its field
          (void)xs::DecodeScalar(codec, code);
        }
      }
      if (const xs::Expected<uint32_t> code = xs::ParseCodeInput(line, info.code_bits)) {
        (void)xs::DecodeScalar(codec, *code);
      }
    }
    if (end == std::string_view::npos) break;
    rest = rest.substr(end + 1);
  }
  return 0;
}
