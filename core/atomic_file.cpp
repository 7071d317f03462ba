#include "core/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>

#include "core/signal_cleanup.h"

namespace xs::core {

namespace {

Error WriteError(const std::string& path, const std::string& reason) {
  return MakeError("cannot write '" + path + "': " + reason);
}

std::string ErrnoText(int error_number) { return std::strerror(error_number); }

}  // namespace

std::string AtomicTemporaryPrefix(const std::string& path) {
  // Built by append: GCC 12 warns falsely (-Wrestrict) on "." + std::string + "...".
  std::string prefix = ".";
  prefix.append(std::filesystem::path(path).filename().string());
  prefix.append(".tmp-");
  return prefix;
}

Status WriteFileAtomically(const std::string& path, std::span<const uint8_t> bytes) {
  if (path.empty()) return WriteError(path, "empty file name");
  const std::filesystem::path target(path);
  if (!target.has_filename()) return WriteError(path, "not a file name");
  std::error_code ec;
  if (std::filesystem::is_directory(target, ec)) return WriteError(path, "is a directory");

  // A process-wide counter keeps concurrent writers in one process apart; the pid keeps processes apart;
  // O_EXCL makes a clash an error instead of a shared file.
  static std::atomic<unsigned> counter{0};
  std::string temp_name = AtomicTemporaryPrefix(path);
  temp_name.append(std::to_string(::getpid()));
  temp_name.append("-");
  temp_name.append(std::to_string(counter.fetch_add(1, std::memory_order_relaxed)));
  const std::string temp_path = (target.parent_path() / temp_name).string();

  // Leftovers of a run killed by SIGKILL (their pid is gone) go first; an interrupt (SIGINT, SIGTERM)
  // removes this temporary through the registry (core/signal_cleanup.h).
  RemoveStaleTemporaries(target.parent_path().string(), AtomicTemporaryPrefix(path));
  const int fd = ::open(temp_path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) return WriteError(path, ErrnoText(errno));
  struct Registered {
    int slot;
    ~Registered() { UnregisterTemporary(slot); }
  } registered{RegisterTemporary(temp_path)};

  const auto fail = [&](int error_number) -> Status {
    ::close(fd);
    ::unlink(temp_path.c_str());
    return WriteError(path, ErrnoText(error_number));
  };

  std::size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      return fail(errno);
    }
    written += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) return fail(errno);
  if (::close(fd) != 0) {
    const int error_number = errno;
    ::unlink(temp_path.c_str());
    return WriteError(path, ErrnoText(error_number));
  }
  if (::rename(temp_path.c_str(), path.c_str()) != 0) {
    const int error_number = errno;
    ::unlink(temp_path.c_str());
    return WriteError(path, ErrnoText(error_number));
  }
  return OkStatus();
}

}  // namespace xs::core
