// Parsing numbers typed by a person or piped in a file. Owns: the accepted spellings of float inputs and
// of integer codes, with one-line errors that quote the input. Does not own: what a value means.
#pragma once

#include <cstdint>
#include <string_view>

#include "core/expected.h"

namespace xs::core {

// Decimal ("0.5", "1e-3"), hex-float ("0x1.8p+0"), "nan", "inf", "+inf", "-inf", "-0" (case-insensitive,
// surrounding blanks ignored). The decimal and hex-float forms are converted with round-to-nearest-even to
// binary32 directly (strtof), never through double. Anything else, or trailing characters, is an error.
Expected<float> ParseFloatInput(std::string_view text);

// A code: hex with 0x prefix or decimal, at most `max_bits` wide.
Expected<uint32_t> ParseCodeInput(std::string_view text, int max_bits);

// Trim ASCII blanks (space, tab, CR, LF) at both ends.
std::string_view TrimBlanks(std::string_view text);

}  // namespace xs::core
