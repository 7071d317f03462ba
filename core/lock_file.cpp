#include "core/lock_file.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

#include "core/signal_cleanup.h"

namespace xs::core {

LockFile::LockFile(LockFile&& other) noexcept
    : path_(std::move(other.path_)),
      fd_(std::exchange(other.fd_, -1)),
      slot_(std::exchange(other.slot_, -1)) {}

LockFile::~LockFile() {
  if (fd_ < 0) return;
  ::unlink(path_.c_str());  // while still locked: no other run can be holding this inode
  UnregisterTemporary(slot_);
  ::close(fd_);
}

Expected<LockFile> LockFile::Acquire(const std::string& path, bool* held_elsewhere) {
  if (held_elsewhere != nullptr) *held_elsewhere = false;
  for (int attempt = 0; attempt < 16; ++attempt) {
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
    if (fd < 0) return MakeError(std::strerror(errno));
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int error = errno;
      char text[32] = {};
      const ssize_t n = ::pread(fd, text, sizeof text - 1, 0);
      ::close(fd);
      if (error != EWOULDBLOCK) return MakeError(std::strerror(error));
      if (held_elsewhere != nullptr) *held_elsewhere = true;
      std::string holder = n > 0 ? std::string(text, static_cast<size_t>(n)) : std::string("unknown");
      while (!holder.empty() && (holder.back() == '\n' || holder.back() == ' ')) holder.pop_back();
      return MakeError("'" + path + "' is held by another run (pid " + holder + ")");
    }
    // Locked; but a run that just finished may have unlinked this inode: then try again on the new file.
    struct stat held {
    }, now{};
    if (::fstat(fd, &held) != 0 || ::stat(path.c_str(), &now) != 0 || held.st_ino != now.st_ino ||
        held.st_dev != now.st_dev) {
      ::close(fd);
      continue;
    }
    const std::string pid = std::to_string(::getpid()) + "\n";
    if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, pid.data(), pid.size(), 0) < 0) {
      // The pid is only for the message; the lock holds without it.
    }
    const int slot = RegisterTemporary(path);
    return LockFile(path, fd, slot);
  }
  return MakeError("the lock file '" + path + "' keeps being replaced");
}

}  // namespace xs::core
