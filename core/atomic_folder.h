// Whole-folder output that never leaves a half-written folder (the folder twin of core/atomic_file.h). Owns:
// the rules for a destination folder (absent, ours — it holds a marker file —, or foreign, refused unless
// forced), the sibling temporary folder ".<name>.tmp-<pid>-<n>" that the caller fills, and swapping it in at
// the end (renameat2 RENAME_EXCHANGE, else two renames; RENAME_NOREPLACE when there was nothing to replace),
// so a reader never sees old and new contents mixed and an error leaves the destination as it was, with no
// temporary behind. Does not own: what goes into the folder, writing its files (WriteFileAtomically), why a
// run failed (the caller classifies these errors as input or output).
//
// Lifetime of the temporary: made by AtomicFolder::Create, removed by Commit (which moves it into place and
// removes what it replaced) or by the destructor (every other way out, exceptions included). Those three are
// the only places that touch it, so a signal-time cleanup (a registry of live temporaries, removed from a
// handler) and a lock on the destination (a lock file beside it, held from Create to Commit or destruction)
// each hook in there and in AtomicFolderOptions without changing callers. A process killed by a signal today
// can leave its temporary behind; the destination is untouched.
#pragma once

#include <filesystem>
#include <string>

#include "core/expected.h"
#include "core/status.h"

namespace xs::core {

enum class FolderDestination { kAbsent, kOurs, kForeign };

struct AtomicFolderOptions {
  std::string marker_file_name;     // a regular file in the folder that marks it as ours, e.g. ".xenoscope-x"
  std::string owner = "xenoscope";  // who makes such folders, in "... was not made by <owner> ..."
  std::string writer = "xenoscope";  // who is writing, in "... appeared while <writer> ran ..."
  bool force = false;                // replace a foreign destination too
};

// The destination as given, without trailing separators ("out/" names "out").
std::filesystem::path FolderDestinationPath(const std::string& folder);

// What is at `folder` now: nothing, a folder holding the marker (a regular file, not a symlink), or anything
// else (a file, a symlink, a folder without the marker).
FolderDestination InspectFolderDestination(const std::filesystem::path& folder,
                                           const std::string& marker_file_name);

// InspectFolderDestination plus the rules: `folder` must name a folder ("." and ".." do not), its parent must
// exist, and a foreign destination is refused unless options.force. Errors are one line naming the folder.
Expected<FolderDestination> CheckFolderDestination(const std::filesystem::path& folder,
                                                   const AtomicFolderOptions& options);

// The temporary folder for one destination; see the header comment for its lifetime.
class AtomicFolder {
 public:
  // Makes the empty sibling temporary of `destination` (the destination itself is not looked at: call
  // CheckFolderDestination first). Errors: "cannot write '<destination>': ...".
  static Expected<AtomicFolder> Create(const std::filesystem::path& destination,
                                       const AtomicFolderOptions& options);

  AtomicFolder(AtomicFolder&& other) noexcept;
  AtomicFolder& operator=(AtomicFolder&&) = delete;
  AtomicFolder(const AtomicFolder&) = delete;
  AtomicFolder& operator=(const AtomicFolder&) = delete;
  ~AtomicFolder();

  const std::filesystem::path& temporary() const { return temporary_; }  // write the contents here
  const std::filesystem::path& destination() const { return destination_; }

  // Puts the temporary in place of the destination. `replace` says the destination exists (as the last
  // CheckFolderDestination found it): it is exchanged and the old contents removed. Without `replace` a
  // destination that appeared meanwhile (even an empty folder) is not overwritten: an error. After success
  // the destination holds the contents and nothing else is left; on error the destination is as it was and
  // the destructor removes the temporary.
  Status Commit(bool replace);

 private:
  AtomicFolder(std::filesystem::path destination, std::filesystem::path temporary,
               AtomicFolderOptions options);

  std::filesystem::path destination_;
  std::filesystem::path temporary_;
  AtomicFolderOptions options_;
  bool live_ = true;      // the temporary is ours to remove (false once committed or moved from)
  int signal_slot_ = -1;  // the temporary's entry in core/signal_cleanup.h (removed on SIGINT / SIGTERM)
};

}  // namespace xs::core
