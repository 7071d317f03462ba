// Success-or-error results that carry no value. Owns: Status, the Expected<T> of operations such as writing
// a file, whose success needs no payload. Does not own: Error or Expected (core/expected.h).
#pragma once

#include <variant>

#include "core/expected.h"

namespace xs::core {

// Expected<std::monostate>: `if (!status) return status.error();` reads like any other Expected.
using Status = Expected<std::monostate>;

inline Status OkStatus() { return std::monostate{}; }

}  // namespace xs::core
