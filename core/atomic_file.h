// Whole-file output that never leaves a partial file. Owns: writing bytes to a temporary name in the
// destination's folder and renaming it over the destination on success (POSIX rename is atomic within a
// file system), and removing the temporary on any failure. Does not own: what the bytes mean (image
// encoders in core/image_io.h, raw render-target dumps in cli/).
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "core/status.h"

namespace xs::core {

// Writes `bytes` to `path` atomically: readers see either the old file (or none) or the complete new one.
// The temporary is "<folder>/.<name>.tmp-<pid>-<n>", created exclusively, flushed and fsync'ed before
// the rename. Errors are one line: "cannot write '<path>': <reason>".
Status WriteFileAtomically(const std::string& path, std::span<const uint8_t> bytes);

// The file-name prefix every temporary for `path` starts with, "." + file name + ".tmp-" (for tests and
// tools that check nothing was left behind).
std::string AtomicTemporaryPrefix(const std::string& path);

}  // namespace xs::core
