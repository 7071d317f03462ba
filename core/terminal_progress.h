// Progress for long work (renders, bakes, projections): a stage line on stderr, overwritten in place and
// erased when done — only when stderr is a terminal, so piped and CI output stays clean. Owns: that one
// behaviour.
#pragma once

#include <unistd.h>

#include <cstdio>
#include <string>
#include <utility>

namespace xs::core {

class TerminalProgress {
 public:
  // `prefix` starts every line, e.g. "xenoscope render".
  explicit TerminalProgress(std::string prefix)
      : prefix_(std::move(prefix)), enabled_(isatty(STDERR_FILENO) == 1) {}
  ~TerminalProgress() { Done(); }
  TerminalProgress(const TerminalProgress&) = delete;
  TerminalProgress& operator=(const TerminalProgress&) = delete;

  void Stage(const std::string& text) {
    if (!enabled_) return;
    std::fprintf(stderr, "\r%s: %s...\033[K", prefix_.c_str(), text.c_str());
    std::fflush(stderr);
    shown_ = true;
  }
  void Done() {
    if (!shown_) return;
    std::fprintf(stderr, "\r\033[K");
    std::fflush(stderr);
    shown_ = false;
  }

 private:
  std::string prefix_;
  bool enabled_;
  bool shown_ = false;
};

}  // namespace xs::core
