// core/signal_cleanup.h in a child process (gtest death tests): a registered
// temporary is removed by the handler and the signal still kills the process; inside a SignalDeferral the
// signal only takes effect when the deferral ends, and the code inside it runs to its end first.
#include "core/signal_cleanup.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace xs::core {
namespace {

namespace fs = std::filesystem;

class SignalCleanup : public ::testing::Test {
 protected:
  void SetUp() override {
    // "threadsafe": the child re-runs the binary up to this test (no fork of a process with TBB's and
    // OpenImageIO's threads); it finds the parent's folder through the environment it inherits.
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    const char* inherited = std::getenv("XS_SIGNAL_CLEANUP_TEST_DIR");
    dir_ = inherited != nullptr
               ? fs::path(inherited)
               : fs::temp_directory_path() / ("xs_signal_cleanup_" + std::to_string(::getpid()));
    ::setenv("XS_SIGNAL_CLEANUP_TEST_DIR", dir_.c_str(), 1);
    fs::create_directories(dir_);
    temporary_ = (dir_ / ".out.tmp-1-0").string();
    marker_ = (dir_ / "after_the_deferred_work").string();
  }
  void TearDown() override {
    fs::remove_all(dir_);
    ::unsetenv("XS_SIGNAL_CLEANUP_TEST_DIR");
  }
  fs::path dir_;
  std::string temporary_, marker_;
};

void Touch(const std::string& path) { std::ofstream(path) << "x"; }

TEST_F(SignalCleanup, TheHandlerRemovesARegisteredTemporaryAndReraises) {
  EXPECT_EXIT(
      {
        InstallSignalCleanup();
        Touch(temporary_);
        RegisterTemporary(temporary_);
        ::raise(SIGTERM);
        ::_exit(0);  // not reached
      },
      ::testing::KilledBySignal(SIGTERM), "");
  EXPECT_FALSE(fs::exists(temporary_));
}

TEST_F(SignalCleanup, ASignalInsideADeferralTakesEffectWhenItEnds) {
  EXPECT_EXIT(
      {
        InstallSignalCleanup();
        Touch(temporary_);
        RegisterTemporary(temporary_);
        {
          const SignalDeferral outer;
          {
            const SignalDeferral inner;
            ::raise(SIGINT);
            ::raise(SIGTERM);  // the first signal is the one re-raised
          }
          // Still alive and the temporary still there: the work inside the deferral goes on.
          if (!fs::exists(temporary_)) ::_exit(3);
          Touch(marker_);
        }
        ::_exit(0);  // not reached: the outer deferral's end re-raised SIGINT
      },
      ::testing::KilledBySignal(SIGINT), "");
  EXPECT_TRUE(fs::exists(marker_));
  EXPECT_FALSE(fs::exists(temporary_));
}

TEST_F(SignalCleanup, ADeferralWithoutASignalChangesNothing) {
  EXPECT_EXIT(
      {
        InstallSignalCleanup();
        { const SignalDeferral deferral; }
        Touch(marker_);
        ::_exit(7);
      },
      ::testing::ExitedWithCode(7), "");
  EXPECT_TRUE(fs::exists(marker_));
}

}  // namespace
}  // namespace xs::core
