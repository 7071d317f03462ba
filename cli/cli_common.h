// The conventions every xenoscope command shares: the exit status, the one-line error on stderr and the
// default worker-thread count. Owns: those three. Does not own: parsing (CLI11, each command), the messages
// themselves (each command names its input), progress lines (core/terminal_progress.h).
//
// Exit status (main.cpp's CLI11 parse errors included):
//   0  success;
//   1  runtime failure: the request was valid but the work failed — an output file or standard output
//      could not be written, a built-in scene could not be made; nothing partial is left behind;
//   2  bad input or usage: an unknown option or value, an unreadable or invalid input file or scene, an
//      output folder that is not ours; nothing was written.
#pragma once

#include <string_view>

namespace xs::cli {

inline constexpr int kExitSuccess = 0;
inline constexpr int kExitRuntimeFailure = 1;
inline constexpr int kExitBadInput = 2;

// Prints "xenoscope <command>: <message>" and a newline to stderr ("xenoscope: <message>" for an empty
// command). Line breaks in `message` (a library's text) become spaces, so every error is one line.
void PrintError(std::string_view command, std::string_view message);

// PrintError(command, "warning: " + message): a note that does not change the exit status.
void PrintWarning(std::string_view command, std::string_view message);

// The --threads value meaning "the hardware concurrency" (0 means synchronous on the calling thread).
inline constexpr int kDefaultThreads = -1;

// `threads` when it is >= 0, else the hardware concurrency (at least 1).
int ResolveThreads(int threads);

}  // namespace xs::cli
