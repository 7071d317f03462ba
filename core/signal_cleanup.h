// Cleanup when a run is interrupted. Owns: a fixed registry of temporary paths (files and folders) that the
// SIGINT / SIGTERM / SIGHUP handler removes with async-signal-safe calls only (open, getdents64, unlinkat,
// close; no allocation, no locks, no stdio), after which the handler restores the default action and
// re-raises the signal, so the process still ends "killed by SIGINT" (status 130 from a shell); and the
// removal of temporaries a SIGKILLed run left behind, recognised by name. Does not own: where temporaries
// are made (core/atomic_file.h, compare/, cli/bake_command.cpp) or the lock (core/lock_file.h).
//
// Why a handler and not a flag polled by the long loops: the loops live in raster/, frame/, compare/ and
// bake/ (TBB tasks), and a poll in each would be invasive and still leave the time between polls; every
// output is written to a registered temporary and renamed, so removing the temporaries and dying at once
// leaves the previous output untouched wherever the signal lands. The one non-atomic moment is the
// fallback folder swap without renameat2 (compare), which is not interruptible cleanly.
#pragma once

#include <string>

namespace xs::core {

// Installs the handler for SIGINT, SIGTERM and SIGHUP (once; later calls do nothing).
void InstallSignalCleanup();

// Registers `path` (a file, or a folder removed with everything in it) for removal on a signal and returns
// its slot, or -1 when the registry (64 slots) is full or the path longer than 4095 bytes; the caller's own
// cleanup still runs on normal exits, this is only the signal path. Thread-safe.
int RegisterTemporary(const std::string& path);
// Forgets a slot (after the path was renamed into place or removed). -1 is ignored. Thread-safe.
void UnregisterTemporary(int slot);

// Temporary names all start with "." + <final name> + ".tmp-<pid>-" (core/atomic_file.h, compare).
// Removes every entry of `folder` whose name starts with `prefix` ("." + name + ".tmp-") and whose pid
// names no running process (kill(pid, 0) fails with ESRCH): leftovers of a run killed by SIGKILL. Returns
// how many were removed; errors are ignored (a leftover that cannot be removed stays).
int RemoveStaleTemporaries(const std::string& folder, const std::string& prefix);

// Holds off the signal path while alive: a SIGINT / SIGTERM / SIGHUP that arrives (on any thread) is only
// remembered, and acted on (temporaries removed, signal re-raised) when the last deferral ends. For a short
// sequence of renames that must not be cut in half (cli/bake_lightmap_command.cpp moving a finished bake's
// files into an existing folder); never around long work, or Ctrl-C would seem ignored. Nests; thread-safe.
class SignalDeferral {
 public:
  SignalDeferral();
  ~SignalDeferral();
  SignalDeferral(const SignalDeferral&) = delete;
  SignalDeferral& operator=(const SignalDeferral&) = delete;
};

}  // namespace xs::core
