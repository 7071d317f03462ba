#include "core/signal_cleanup.h"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

namespace xs::core {
namespace {

constexpr int kSlots = 64;
constexpr size_t kMaxPath = 4096;

// A slot is free (0), being written (1) or holds a path (2). The handler only reads slots in state 2.
struct Slot {
  std::atomic<int> state{0};
  std::array<char, kMaxPath> path{};
};
static_assert(std::atomic<int>::is_always_lock_free);

std::array<Slot, kSlots> g_slots;

// SignalDeferral: how many are alive, and the signal that arrived meanwhile (0: none).
std::atomic<int> g_deferrals{0};
std::atomic<int> g_deferred_signal{0};

// getdents64 records (linux_dirent64).
struct Dirent64 {
  uint64_t ino;
  int64_t off;
  unsigned short reclen;
  unsigned char type;
  char name[1];
};

// Removes the entry `name` of the directory `dir_fd`, and if it is a directory everything in it first,
// depth at most `depth`. Only async-signal-safe calls (getdents64 through syscall(2)).
void RemoveAt(int dir_fd, const char* name, int depth) {
  if (::unlinkat(dir_fd, name, 0) == 0 || errno == ENOENT) return;
  if (errno != EISDIR && errno != EPERM) return;  // Linux: EISDIR for a directory
  if (depth <= 0) return;
  const int fd = ::openat(dir_fd, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) return;
  for (int pass = 0; pass < 4; ++pass) {  // again if a worker thread added a file meanwhile
    alignas(8) char buffer[4096];
    bool any = false;
    ::lseek(fd, 0, SEEK_SET);
    for (;;) {
      const long n = ::syscall(SYS_getdents64, fd, buffer, sizeof buffer);
      if (n <= 0) break;
      for (long at = 0; at < n;) {
        const auto* entry = reinterpret_cast<const Dirent64*>(buffer + at);
        at += entry->reclen;
        if (std::strcmp(entry->name, ".") == 0 || std::strcmp(entry->name, "..") == 0) continue;
        any = true;
        RemoveAt(fd, entry->name, depth - 1);
      }
    }
    if (!any) break;
  }
  ::close(fd);
  (void)::unlinkat(dir_fd, name, AT_REMOVEDIR);
}

void RemoveRegistered() {
  for (Slot& slot : g_slots) {
    if (slot.state.load(std::memory_order_acquire) != 2) continue;
    RemoveAt(AT_FDCWD, slot.path.data(), 8);
  }
}

void CleanUpAndReraise(int signal_number);

void Handler(int signal_number) {
  if (g_deferrals.load(std::memory_order_acquire) > 0) {
    int none = 0;
    g_deferred_signal.compare_exchange_strong(none, signal_number);  // the first one wins
    return;
  }
  CleanUpAndReraise(signal_number);
}

void CleanUpAndReraise(int signal_number) {
  const int saved_errno = errno;
  RemoveRegistered();
  struct sigaction action {};
  action.sa_handler = SIG_DFL;
  sigemptyset(&action.sa_mask);
  ::sigaction(signal_number, &action, nullptr);
  errno = saved_errno;
  ::raise(signal_number);
}

}  // namespace

void InstallSignalCleanup() {
  static std::atomic<bool> installed{false};
  if (installed.exchange(true)) return;
  struct sigaction action {};
  action.sa_handler = &Handler;
  sigemptyset(&action.sa_mask);
  for (int s : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&action.sa_mask, s);  // one handler run at a time
  for (int s : {SIGINT, SIGTERM, SIGHUP}) {
    struct sigaction previous {};
    ::sigaction(s, nullptr, &previous);
    if (previous.sa_handler == SIG_IGN) continue;  // e.g. started under nohup: keep ignoring
    ::sigaction(s, &action, nullptr);
  }
}

SignalDeferral::SignalDeferral() { g_deferrals.fetch_add(1, std::memory_order_acq_rel); }

SignalDeferral::~SignalDeferral() {
  // A signal after the decrement takes the normal path in the handler; one before it was stored.
  if (g_deferrals.fetch_sub(1, std::memory_order_acq_rel) != 1) return;
  const int pending = g_deferred_signal.exchange(0, std::memory_order_acq_rel);
  if (pending != 0) CleanUpAndReraise(pending);
}

int RegisterTemporary(const std::string& path) {
  if (path.empty() || path.size() >= kMaxPath) return -1;
  for (int i = 0; i < kSlots; ++i) {
    int expected = 0;
    if (!g_slots[static_cast<size_t>(i)].state.compare_exchange_strong(expected, 1)) continue;
    Slot& slot = g_slots[static_cast<size_t>(i)];
    std::memcpy(slot.path.data(), path.c_str(), path.size() + 1);
    slot.state.store(2, std::memory_order_release);
    return i;
  }
  return -1;
}

void UnregisterTemporary(int slot) {
  if (slot < 0 || slot >= kSlots) return;
  g_slots[static_cast<size_t>(slot)].state.store(0, std::memory_order_release);
}

int RemoveStaleTemporaries(const std::string& folder, const std::string& prefix) {
  std::error_code ec;
  int removed = 0;
  std::filesystem::directory_iterator it(folder.empty() ? "." : folder, ec);
  for (; !ec && it != std::filesystem::directory_iterator(); it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    // "<prefix><pid>-<n>": the pid is the digits up to the next '-'.
    const size_t dash = name.find('-', prefix.size());
    if (dash == std::string::npos || dash == prefix.size()) continue;
    long long pid = 0;
    bool digits = true;
    for (size_t i = prefix.size(); i < dash; ++i) {
      if (name[i] < '0' || name[i] > '9' || pid > 1'000'000'000) {
        digits = false;
        break;
      }
      pid = pid * 10 + (name[i] - '0');
    }
    if (!digits || pid <= 0 || pid == ::getpid()) continue;
    if (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;  // alive (or not ours to judge)
    std::error_code remove_error;
    if (std::filesystem::remove_all(it->path(), remove_error) > 0 && !remove_error) ++removed;
  }
  return removed;
}

}  // namespace xs::core
