// core/atomic_folder.h: the destination rules (absent, ours, foreign: a file, a symlink, a folder without the
// marker; refused unless forced; not a folder name; no parent), the sibling temporary's name, and every way
// out — a first commit, replacing our folder (old contents gone), a folder that appeared meanwhile (refused,
// untouched), no commit at all, a moved-from folder — each leaving nothing but the destination behind.
#include "core/atomic_folder.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace xs::core {
namespace {

namespace fs = std::filesystem;

constexpr const char* kMarker = ".test-marker";

class AtomicFolderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("xs_atomic_folder_" + std::to_string(::getpid()) + "_" + std::string(info->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    options_.marker_file_name = kMarker;
    options_.owner = "the test";
    options_.writer = "the test";
  }
  void TearDown() override { fs::remove_all(dir_); }

  static void WriteFile(const fs::path& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
  }
  static std::string ReadFile(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }
  static std::vector<std::string> Names(const fs::path& folder) {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(folder))
      names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }
  // A folder of ours holding `file` with `text`.
  void MakeOurs(const fs::path& folder, const std::string& file, const std::string& text) const {
    fs::create_directory(folder);
    WriteFile(folder / kMarker, "");
    WriteFile(folder / file, text);
  }

  fs::path dir_;
  AtomicFolderOptions options_;
};

TEST_F(AtomicFolderTest, DestinationPathDropsTrailingSeparators) {
  EXPECT_EQ(FolderDestinationPath("out/"), fs::path("out"));
  EXPECT_EQ(FolderDestinationPath("a/out//"), fs::path("a/out"));
  EXPECT_EQ(FolderDestinationPath("out"), fs::path("out"));
}

TEST_F(AtomicFolderTest, InspectTellsAbsentOursAndForeign) {
  EXPECT_EQ(InspectFolderDestination(dir_ / "none", kMarker), FolderDestination::kAbsent);
  MakeOurs(dir_ / "ours", "a", "1");
  EXPECT_EQ(InspectFolderDestination(dir_ / "ours", kMarker), FolderDestination::kOurs);
  fs::create_directory(dir_ / "plain");
  EXPECT_EQ(InspectFolderDestination(dir_ / "plain", kMarker), FolderDestination::kForeign);
  WriteFile(dir_ / "file", "x");
  EXPECT_EQ(InspectFolderDestination(dir_ / "file", kMarker), FolderDestination::kForeign);
  fs::create_directory_symlink(dir_ / "ours", dir_ / "link");
  EXPECT_EQ(InspectFolderDestination(dir_ / "link", kMarker), FolderDestination::kForeign);
  // A marker that is a symlink or a folder does not make the folder ours.
  fs::create_directory(dir_ / "fake");
  fs::create_symlink(dir_ / "ours" / kMarker, dir_ / "fake" / kMarker);
  EXPECT_EQ(InspectFolderDestination(dir_ / "fake", kMarker), FolderDestination::kForeign);
  fs::create_directories(dir_ / "fake2" / kMarker);
  EXPECT_EQ(InspectFolderDestination(dir_ / "fake2", kMarker), FolderDestination::kForeign);
}

TEST_F(AtomicFolderTest, CheckRefusesForeignUnlessForcedAndBadNames) {
  fs::create_directory(dir_ / "plain");
  const Expected<FolderDestination> refused = CheckFolderDestination(dir_ / "plain", options_);
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().message,
            "output folder '" + (dir_ / "plain").string() +
                "' exists and was not made by the test (no .test-marker); use --force "
                "to replace it");
  options_.force = true;
  const Expected<FolderDestination> forced = CheckFolderDestination(dir_ / "plain", options_);
  ASSERT_TRUE(forced) << forced.error().message;
  EXPECT_EQ(*forced, FolderDestination::kForeign);

  const Expected<FolderDestination> dot = CheckFolderDestination(dir_ / ".", options_);
  ASSERT_FALSE(dot);
  EXPECT_NE(dot.error().message.find("not a folder name"), std::string::npos) << dot.error().message;
  const Expected<FolderDestination> orphan = CheckFolderDestination(dir_ / "missing" / "out", options_);
  ASSERT_FALSE(orphan);
  EXPECT_EQ(orphan.error().message, "output folder '" + (dir_ / "missing" / "out").string() +
                                        "': no folder '" + (dir_ / "missing").string() + "'");
  const Expected<FolderDestination> absent = CheckFolderDestination(dir_ / "new", options_);
  ASSERT_TRUE(absent);
  EXPECT_EQ(*absent, FolderDestination::kAbsent);
}

TEST_F(AtomicFolderTest, FirstCommitMovesTheTemporaryIntoPlace) {
  const fs::path destination = dir_ / "out";
  Expected<AtomicFolder> made = AtomicFolder::Create(destination, options_);
  ASSERT_TRUE(made) << made.error().message;
  AtomicFolder folder = std::move(made).value();
  EXPECT_EQ(folder.destination(), destination);
  EXPECT_EQ(folder.temporary().parent_path(), dir_);
  EXPECT_EQ(folder.temporary().filename().string().rfind(".out.tmp-" + std::to_string(::getpid()) + "-", 0),
            0u)
      << folder.temporary();
  EXPECT_TRUE(fs::is_directory(folder.temporary()));
  EXPECT_FALSE(fs::exists(destination));  // nothing visible before the commit
  WriteFile(folder.temporary() / "a", "new");
  const Status committed = folder.Commit(false);
  ASSERT_TRUE(committed) << committed.error().message;
  EXPECT_EQ(ReadFile(destination / "a"), "new");
  EXPECT_EQ(Names(dir_), std::vector<std::string>{"out"});
}

TEST_F(AtomicFolderTest, ReplacingOursLeavesOnlyTheNewContents) {
  const fs::path destination = dir_ / "out";
  MakeOurs(destination, "old_only", "old");
  WriteFile(destination / "a", "old");
  Expected<AtomicFolder> made = AtomicFolder::Create(destination, options_);
  ASSERT_TRUE(made) << made.error().message;
  AtomicFolder folder = std::move(made).value();
  WriteFile(folder.temporary() / kMarker, "");
  WriteFile(folder.temporary() / "a", "new");
  EXPECT_EQ(ReadFile(destination / "a"), "old");  // untouched until the commit
  const Status committed = folder.Commit(true);
  ASSERT_TRUE(committed) << committed.error().message;
  EXPECT_EQ(Names(destination), (std::vector<std::string>{kMarker, "a"}));
  EXPECT_EQ(ReadFile(destination / "a"), "new");
  EXPECT_EQ(Names(dir_), std::vector<std::string>{"out"});
}

TEST_F(AtomicFolderTest, AFolderThatAppearedIsNotOverwritten) {
  const fs::path destination = dir_ / "out";
  {
    Expected<AtomicFolder> made = AtomicFolder::Create(destination, options_);
    ASSERT_TRUE(made) << made.error().message;
    AtomicFolder folder = std::move(made).value();
    WriteFile(folder.temporary() / "a", "new");
    fs::create_directory(destination);  // someone else's, empty, made after the check
    const Status committed = folder.Commit(false);
    ASSERT_FALSE(committed);
    EXPECT_EQ(committed.error().message, "output folder '" + destination.string() +
                                             "' appeared while the test ran; nothing was replaced");
  }
  EXPECT_EQ(Names(dir_), std::vector<std::string>{"out"});  // the destructor removed the temporary
  EXPECT_TRUE(fs::is_empty(destination));
}

TEST_F(AtomicFolderTest, NoCommitRemovesTheTemporaryAndKeepsTheDestination) {
  const fs::path destination = dir_ / "out";
  MakeOurs(destination, "a", "old");
  {
    Expected<AtomicFolder> made = AtomicFolder::Create(destination, options_);
    ASSERT_TRUE(made) << made.error().message;
    AtomicFolder folder = std::move(made).value();
    WriteFile(folder.temporary() / "a", "new");
    AtomicFolder moved = std::move(folder);  // the moved-from folder removes nothing, the new owner does
    EXPECT_TRUE(fs::is_directory(moved.temporary()));
  }
  EXPECT_EQ(Names(dir_), std::vector<std::string>{"out"});
  EXPECT_EQ(ReadFile(destination / "a"), "old");
}

TEST_F(AtomicFolderTest, TwoTemporariesForOneDestinationAreDistinct) {
  Expected<AtomicFolder> first = AtomicFolder::Create(dir_ / "out", options_);
  Expected<AtomicFolder> second = AtomicFolder::Create(dir_ / "out", options_);
  ASSERT_TRUE(first && second);
  EXPECT_NE(first->temporary(), second->temporary());
}

TEST_F(AtomicFolderTest, CreateFailsWithoutAParent) {
  const Expected<AtomicFolder> made = AtomicFolder::Create(dir_ / "missing" / "out", options_);
  ASSERT_FALSE(made);
  EXPECT_EQ(
      made.error().message.rfind("cannot write '" + (dir_ / "missing" / "out").string() + "': creating", 0),
      0u)
      << made.error().message;
}

}  // namespace
}  // namespace xs::core
