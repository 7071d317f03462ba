// `xenoscope encode --codec NAME [VALUE...]` and `xenoscope decode --codec NAME [CODE...]`: one scalar codec
// applied to values given as arguments or, with none, one per line on standard input. Output is produced
// only when every input parsed, so a bad line never leaves a partial result behind.
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli/cli_common.h"
#include "cli/commands.h"
#include "core/parse_number.h"
#include "xenos_formats/f32_bits.h"
#include "xenos_formats/scalar_codec.h"

namespace xs::cli {
namespace {

struct CodecOptions {
  std::string codec_name;
  std::vector<std::string> inputs;
  std::string fp16_range = "ieee";
  std::string fp16_rounding = "nearest-even";
};

std::string CodecNameList() {
  std::string names;
  for (const formats::ScalarCodecInfo& info : formats::kScalarCodecs) {
    if (!names.empty()) names += ", ";
    names += info.name;
  }
  return names;
}

std::string HexCode(uint32_t code, int bits) {
  char buffer[16];
  std::snprintf(buffer, sizeof buffer, "0x%0*X", (bits + 3) / 4, code);
  return buffer;
}

// Each input with where it came from, for error messages.
struct Input {
  std::string text;
  std::string where;
};

std::vector<Input> GatherInputs(const CodecOptions& options) {
  std::vector<Input> inputs;
  if (!options.inputs.empty()) {
    for (std::size_t i = 0; i < options.inputs.size(); ++i) {
      inputs.push_back({options.inputs[i], "argument " + std::to_string(i + 1)});
    }
    return inputs;
  }
  std::string line;
  std::size_t line_number = 0;
  while (std::getline(std::cin, line)) {
    ++line_number;
    if (core::TrimBlanks(line).empty()) continue;  // blank lines are skipped
    inputs.push_back({std::string(core::TrimBlanks(line)), "stdin line " + std::to_string(line_number)});
  }
  return inputs;
}

int RunCodec(const CodecOptions& options, bool encode) {
  const char* command = encode ? "encode" : "decode";
  const auto codec = formats::ParseScalarCodec(options.codec_name);
  if (!codec) {
    PrintError(command, "unknown codec '" + options.codec_name + "' (known: " + CodecNameList() + ")");
    return kExitBadInput;
  }
  formats::XenosUnknowns unknowns;
  unknowns.fp16_range =
      options.fp16_range == "extended" ? formats::Fp16Range::kExtended131008 : formats::Fp16Range::kIeee65504;
  unknowns.fp16_rounding = options.fp16_rounding == "toward-zero" ? formats::Fp16Rounding::kTowardZero
                                                                  : formats::Fp16Rounding::kNearestEven;
  const formats::ScalarCodecInfo& info = formats::Info(*codec);
  const std::vector<Input> inputs = GatherInputs(options);
  std::string output;
  output.reserve(inputs.size() * 32);
  for (const Input& input : inputs) {
    if (encode) {
      const core::Expected<float> value = core::ParseFloatInput(input.text);
      if (!value) {
        PrintError(command, input.where + ": " + value.error().message);
        return kExitBadInput;
      }
      output += input.text;
      output += ' ';
      output += HexCode(formats::EncodeScalar(*codec, *value, unknowns), info.code_bits);
      output += '\n';
    } else {
      const core::Expected<uint32_t> code = core::ParseCodeInput(input.text, info.code_bits);
      if (!code) {
        PrintError(command,
                   input.where + ": " + code.error().message + " for codec " + std::string(info.name));
        return kExitBadInput;
      }
      const float value = formats::DecodeScalar(*codec, *code);
      char buffer[96];
      std::snprintf(buffer, sizeof buffer, "%s 0x%08X %.9g\n", HexCode(*code, info.code_bits).c_str(),
                    formats::F32Bits(value), static_cast<double>(value));
      output += buffer;
    }
  }
  std::fwrite(output.data(), 1, output.size(), stdout);
  return 0;
}

void AddCodecCommand(CLI::App& app, bool encode, int& exit_code) {
  auto options = std::make_shared<CodecOptions>();
  CLI::App* cmd = app.add_subcommand(
      encode ? "encode" : "decode",
      encode ? "Encode values (decimal, hex-float, nan, inf, -0) with a codec; prints 'input 0xCODE'"
             : "Decode codes (hex 0x... or decimal) with a codec; prints 'CODE 0xF32BITS value'");
  cmd->add_option("--codec", options->codec_name, "Codec: " + CodecNameList())->required();
  // Values are taken from the unparsed arguments in order, so that "-1", "-inf" and "-0" are values, not
  // options (CLI11 would reject "-inf" as an unknown option).
  cmd->allow_extras();
  cmd->footer(encode ? "Values: VALUE... after the options; none: one per line from stdin."
                     : "Codes: CODE... after the options; none: one per line from stdin.");
  cmd->add_option("--fp16-range", options->fp16_range, "f16 range policy: ieee (65504) or extended (131008)")
      ->check(CLI::IsMember({"ieee", "extended"}))
      ->capture_default_str();
  cmd->add_option("--fp16-rounding", options->fp16_rounding, "f16 rounding: nearest-even or toward-zero")
      ->check(CLI::IsMember({"nearest-even", "toward-zero"}))
      ->capture_default_str();
  cmd->callback([cmd, options, encode, &exit_code] {
    options->inputs = cmd->remaining();
    exit_code = RunCodec(*options, encode);
  });
}

}  // namespace

void AddEncodeDecodeCommands(CLI::App& app, int& exit_code) {
  AddCodecCommand(app, true, exit_code);
  AddCodecCommand(app, false, exit_code);
}

}  // namespace xs::cli
