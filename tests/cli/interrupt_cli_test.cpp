// Interrupted runs (compare, render, bake tables, bake lightmap): the real binary is started, interrupted
// mid-run (SIGINT, SIGTERM, SIGKILL) and the output folder inspected: the previous output is byte-for-byte
// what it was, and no temporary, partial or lock file is left (after SIGKILL: until the next run, which
// removes them). Two compares into one folder: the second refuses with one line.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "tests/cli/cli_fixtures.h"
#include "tests/cli/run_cli.h"

extern char** environ;

namespace xs::cli {
namespace {

namespace fs = std::filesystem;

// Starts xenoscope with `args` (no shell), stdout/stderr to files in `dir`.
pid_t Start(const std::vector<std::string>& args, const std::string& dir) {
  std::vector<std::string> all = {XS_CLI_PATH};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, (dir + "/../run.out").c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0644);
  posix_spawn_file_actions_addopen(&actions, 2, (dir + "/../run.err").c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0644);
  pid_t pid = -1;
  EXPECT_EQ(posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&actions);
  return pid;
}

// Waits until a name in `dir` starts with `prefix` (or the process ends); true if it appeared.
bool WaitForEntry(const std::string& dir, const std::string& prefix, pid_t pid, double seconds = 120) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
      if (e.path().filename().string().rfind(prefix, 0) == 0) return true;
    }
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

// Waits until a folder in `dir` whose name starts with `prefix` holds a file (or the process ends).
bool WaitForFileInEntry(const std::string& dir, const std::string& prefix, pid_t pid, double seconds = 120) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
      if (e.path().filename().string().rfind(prefix, 0) == 0 && e.is_directory(ec) &&
          !fs::is_empty(e.path(), ec))
        return true;
    }
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

int WaitStatus(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return status;
}

std::map<std::string, std::string> Contents(const std::string& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file()) out[fs::relative(e.path(), dir).string()] = test::ReadWhole(e.path().string());
  }
  return out;
}

class Interrupt : public test::TempFolderTest {
 protected:
  void SetUp() override {
    TempFolderTest::SetUp();
    fs::create_directory(Path("work"));
    Write("work/quad.gltf", test::QuadGltf());
  }
  std::string Work(const std::string& name = "") const {
    return Path("work") + (name.empty() ? "" : "/" + name);
  }
  // A fast compare of the quad into work/out: the "previous output".
  void PreviousCompare() {
    const test::CliResult r =
        test::RunCli("compare '" + Work("quad.gltf") + "' --width 16 --height 16 --schemes 7e3 --out '" +
                     Work("out") + "'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  // A slow compare (the hangar, large) into work/out.
  std::vector<std::string> SlowCompare() const {
    // --no-lightmap: this is about interruption, not lighting (and no first-use bake outside the build tree).
    return {"compare", "hangar",    "--width",   "2048", "--height",     "2048",
            "--out",   Work("out"), "--threads", "1",    "--no-lightmap"};
  }
  std::vector<std::string> Names() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(Work())) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }
};

TEST_F(Interrupt, SigintDuringCompareKeepsThePreviousFolderAndLeavesNothing) {
  PreviousCompare();
  const auto before = Contents(Work("out"));
  for (int signal_number : {SIGINT, SIGTERM}) {
    const pid_t pid = Start(SlowCompare(), Work());
    ASSERT_TRUE(WaitForEntry(Work(), ".out.tmp-", pid)) << test::ReadWhole(Path("run.err"));
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    kill(pid, signal_number);
    const int status = WaitStatus(pid);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == signal_number) << status;
    EXPECT_EQ(Names(), (std::vector<std::string>{"out", "quad.gltf"}));
    EXPECT_EQ(Contents(Work("out")), before);
  }
}

TEST_F(Interrupt, TemporariesOfASigkilledCompareAreRemovedByTheNextRun) {
  PreviousCompare();
  const auto before = Contents(Work("out"));
  const pid_t pid = Start(SlowCompare(), Work());
  ASSERT_TRUE(WaitForEntry(Work(), ".out.tmp-", pid));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  kill(pid, SIGKILL);
  WaitStatus(pid);
  EXPECT_GT(Names().size(), 2u);  // the temporary folder and the lock file are left
  EXPECT_EQ(Contents(Work("out")), before);
  PreviousCompare();  // the next run
  EXPECT_EQ(Names(), (std::vector<std::string>{"out", "quad.gltf"}));
}

TEST_F(Interrupt, ASecondCompareIntoTheSameFolderRefusesWithOneLine) {
  const pid_t pid = Start(SlowCompare(), Work());
  ASSERT_TRUE(WaitForEntry(Work(), ".out.tmp-", pid));
  const test::CliResult second =
      test::RunCli("compare '" + Work("quad.gltf") + "' --width 16 --height 16 --out '" + Work("out") + "'");
  kill(pid, SIGINT);
  WaitStatus(pid);
  EXPECT_EQ(second.exit_code, 1);
  EXPECT_EQ(second.err.find('\n'), second.err.size() - 1) << second.err;
  EXPECT_NE(second.err.find("is in use"), std::string::npos) << second.err;
  EXPECT_NE(second.err.find("pid " + std::to_string(pid)), std::string::npos) << second.err;
  EXPECT_EQ(Names(), (std::vector<std::string>{"quad.gltf"}));
}

TEST_F(Interrupt, SigtermDuringBakeTablesLeavesNoPartials) {
  Write("work/area_specular_cc0236.exr", "previous");
  const pid_t pid =
      Start({"bake", "tables", "--out", Work(), "--resolution", "64x64", "--quadrature", "16384"}, Work());
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  kill(pid, SIGTERM);
  const int status = WaitStatus(pid);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM) << status;
  EXPECT_EQ(Names(), (std::vector<std::string>{"area_specular_cc0236.exr", "quad.gltf"}));
  EXPECT_EQ(test::ReadWhole(Work("area_specular_cc0236.exr")), "previous");
}

TEST_F(Interrupt, SigintDuringRenderKeepsThePreviousImage) {
  Write("work/frame.png", "previous");
  const pid_t pid = Start({"render", "hangar", "--width", "4096", "--height", "4096", "--threads", "1",
                           "--no-lightmap", "--out", Work("frame.png")},
                          Work());
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  kill(pid, SIGINT);
  const int status = WaitStatus(pid);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGINT) << status;
  EXPECT_EQ(Names(), (std::vector<std::string>{"frame.png", "quad.gltf"}));
  EXPECT_EQ(test::ReadWhole(Work("frame.png")), "previous");
}

// A bake of the hangar that spends seconds writing (one 394 x 396 page: EXR pages and ten DXT5 pages)
// after a short bake, into work/out; the "previous bake" there is a stand-in whose bytes must survive.
std::vector<std::string> SlowWriteBake(const std::string& out) {
  return {"bake", "lightmap", "hangar", "--samples", "1", "--bounces", "0", "--threads", "1", "--out", out};
}

TEST_F(Interrupt, SignalsDuringBakeLightmapKeepThePreviousBakeAndLeaveNothing) {
  fs::create_directory(Work("out"));
  Write("work/out/lightmap.json", "previous bake");
  Write("work/out/lightmap_page0.exr", "previous page");
  Write("work/out/notes.txt", "the user's own file");
  const auto before = Contents(Work("out"));
  // Interrupted while writing (the temporary holds a first file: the bake is done, its files are being
  // written): SIGINT into the existing folder, SIGTERM into one that does not exist yet.
  for (const auto& [signal_number, out] : {std::pair<int, std::string>{SIGINT, "out"}, {SIGTERM, "fresh"}}) {
    const pid_t pid = Start(SlowWriteBake(Work(out)), Work());
    ASSERT_TRUE(WaitForFileInEntry(Work(), "." + out + ".tmp-", pid)) << test::ReadWhole(Path("run.err"));
    kill(pid, signal_number);
    const int status = WaitStatus(pid);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == signal_number)
        << status << " " << test::ReadWhole(Path("run.err"));
    EXPECT_EQ(Names(), (std::vector<std::string>{"out", "quad.gltf"})) << out;
    EXPECT_EQ(Contents(Work("out")), before);
  }
}

TEST_F(Interrupt, TemporariesOfASigkilledBakeAreRemovedByTheNextBake) {
  const pid_t pid = Start(SlowWriteBake(Work("lm")), Work());
  ASSERT_TRUE(WaitForFileInEntry(Work(), ".lm.tmp-", pid)) << test::ReadWhole(Path("run.err"));
  kill(pid, SIGKILL);
  WaitStatus(pid);
  const std::vector<std::string> left = Names();  // the temporary folder is left, and no lm
  ASSERT_EQ(left.size(), 2u);
  EXPECT_EQ(left[0].rfind(".lm.tmp-" + std::to_string(pid) + "-", 0), 0u) << left[0];
  const test::CliResult next =
      test::RunCli("bake lightmap '" + Work("quad.gltf") + "' --quality draft --out '" + Work("lm") + "'");
  ASSERT_EQ(next.exit_code, 0) << next.err;
  EXPECT_EQ(Names(), (std::vector<std::string>{"lm", "quad.gltf"}));
  EXPECT_TRUE(fs::is_regular_file(Work("lm/lightmap.json")));
}

TEST_F(Interrupt, ABakeIntoAnExistingFolderReplacesItsFilesAndKeepsOthers) {
  fs::create_directory(Work("out"));
  Write("work/out/lightmap.json", "previous bake");
  Write("work/out/notes.txt", "the user's own file");
  const test::CliResult r =
      test::RunCli("bake lightmap '" + Work("quad.gltf") + "' --quality draft --out '" + Work("out") + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(Names(), (std::vector<std::string>{"out", "quad.gltf"}));
  EXPECT_NE(test::ReadWhole(Work("out/lightmap.json")), "previous bake");
  EXPECT_EQ(test::ReadWhole(Work("out/notes.txt")), "the user's own file");
}

}  // namespace
}  // namespace xs::cli
