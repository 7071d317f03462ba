// An exclusive, non-blocking lock on a path, so that two runs writing the same output refuse to mix.
// Owns: creating the lock file, flock(LOCK_EX | LOCK_NB) on it, checking that the locked file is still the
// one at the path (a finished run unlinks it; without the check a third run could lock a fresh file while a
// second still holds the unlinked one), and unlinking it on release (also registered with
// core/signal_cleanup.h, so an interrupted run leaves no lock file). A SIGKILLed run leaves the file but not
// the lock: the kernel drops flock locks with the process, so the next run locks the stale file and goes on.
// Does not own: what is protected (compare's output folder).
#pragma once

#include <string>

#include "core/expected.h"

namespace xs::core {

class LockFile {
 public:
  LockFile(LockFile&& other) noexcept;
  LockFile& operator=(LockFile&&) = delete;
  LockFile(const LockFile&) = delete;
  LockFile& operator=(const LockFile&) = delete;
  ~LockFile();  // unlocks and unlinks

  // Takes the lock at `path`. Errors, one line: "'<path>' is held by another run (pid N)" when another
  // process has it (then *held_elsewhere is set, if given), otherwise the reason alone (strerror).
  static Expected<LockFile> Acquire(const std::string& path, bool* held_elsewhere = nullptr);

 private:
  LockFile(std::string path, int fd, int slot) : path_(std::move(path)), fd_(fd), slot_(slot) {}
  std::string path_;
  int fd_ = -1;
  int slot_ = -1;
};

}  // namespace xs::core
