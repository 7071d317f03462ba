#include "core/atomic_folder.h"

#include "core/signal_cleanup.h"

#include <fcntl.h>
#include <stdio.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <utility>

namespace xs::core {

namespace fs = std::filesystem;

namespace {

void RemoveQuietly(const fs::path& path) {
  std::error_code ec;
  fs::remove_all(path, ec);
}

fs::path ParentOrDot(const fs::path& folder) {
  fs::path parent = folder.parent_path();
  return parent.empty() ? fs::path(".") : parent;
}

}  // namespace

fs::path FolderDestinationPath(const std::string& folder) {
  fs::path path(folder);
  while (!path.has_filename() && path.has_relative_path()) path = path.parent_path();  // "out/" = "out"
  return path;
}

FolderDestination InspectFolderDestination(const fs::path& folder, const std::string& marker_file_name) {
  std::error_code ec;
  const fs::file_status status = fs::symlink_status(folder, ec);
  if (ec || status.type() == fs::file_type::not_found) return FolderDestination::kAbsent;
  if (status.type() != fs::file_type::directory) return FolderDestination::kForeign;
  const fs::file_status marker = fs::symlink_status(folder / marker_file_name, ec);
  return !ec && marker.type() == fs::file_type::regular ? FolderDestination::kOurs
                                                        : FolderDestination::kForeign;
}

Expected<FolderDestination> CheckFolderDestination(const fs::path& folder,
                                                   const AtomicFolderOptions& options) {
  const std::string shown = folder.string();
  if (!folder.has_filename() || folder.filename() == "." || folder.filename() == "..")
    return MakeError("output folder '" + shown + "': not a folder name (give e.g. 'out' or 'path/out')");
  const fs::path parent = ParentOrDot(folder);
  std::error_code ec;
  if (!fs::is_directory(parent, ec))
    return MakeError("output folder '" + shown + "': no folder '" + parent.string() + "'");
  const FolderDestination destination = InspectFolderDestination(folder, options.marker_file_name);
  if (destination == FolderDestination::kForeign && !options.force)
    return MakeError("output folder '" + shown + "' exists and was not made by " + options.owner + " (no " +
                     options.marker_file_name + "); use --force to replace it");
  return destination;
}

Expected<AtomicFolder> AtomicFolder::Create(const fs::path& destination, const AtomicFolderOptions& options) {
  static std::atomic<unsigned> counter{0};
  const fs::path parent = ParentOrDot(destination);
  // Leftovers of a run killed by SIGKILL (their pid is gone): core/signal_cleanup.h.
  RemoveStaleTemporaries(parent.string(),
                         std::string(".").append(destination.filename().string()).append(".tmp-"));
  for (int attempt = 0; attempt < 100; ++attempt) {
    // Built by append: GCC 12 warns falsely (-Wrestrict) on "." + std::string + "..." (as
    // core/atomic_file.cpp).
    std::string name = ".";
    name.append(destination.filename().string());
    name.append(".tmp-");
    name.append(std::to_string(::getpid()));
    name.append("-");
    name.append(std::to_string(counter.fetch_add(1, std::memory_order_relaxed)));
    fs::path temporary = parent / name;
    if (::mkdir(temporary.c_str(), 0777) == 0)
      return AtomicFolder(destination, std::move(temporary), options);
    if (errno != EEXIST)
      return MakeError("cannot write '" + destination.string() + "': creating '" + temporary.string() +
                       "': " + std::strerror(errno));
  }
  return MakeError("cannot write a temporary folder beside '" + destination.string() + "'");
}

AtomicFolder::AtomicFolder(fs::path destination, fs::path temporary, AtomicFolderOptions options)
    : destination_(std::move(destination)),
      temporary_(std::move(temporary)),
      options_(std::move(options)),
      signal_slot_(RegisterTemporary(temporary_.string())) {}

AtomicFolder::AtomicFolder(AtomicFolder&& other) noexcept
    : destination_(std::move(other.destination_)),
      temporary_(std::move(other.temporary_)),
      options_(std::move(other.options_)),
      live_(std::exchange(other.live_, false)),
      signal_slot_(std::exchange(other.signal_slot_, -1)) {}

AtomicFolder::~AtomicFolder() {
  if (live_) RemoveQuietly(temporary_);
  if (signal_slot_ >= 0) UnregisterTemporary(signal_slot_);
}

Status AtomicFolder::Commit(bool replace) {
  const std::string shown = destination_.string();
  const char* temp = temporary_.c_str();
  const char* folder = destination_.c_str();
  if (!replace) {
    // NOREPLACE: a folder that appeared since the last check (even an empty one) is not overwritten.
    if (::renameat2(AT_FDCWD, temp, AT_FDCWD, folder, RENAME_NOREPLACE) == 0) {
      live_ = false;
      return OkStatus();
    }
    if (errno == EEXIST)
      return MakeError("output folder '" + shown + "' appeared while " + options_.writer +
                       " ran; nothing was replaced");
    if ((errno == EINVAL || errno == ENOSYS || errno == ENOTSUP) && ::rename(temp, folder) == 0) {
      live_ = false;
      return OkStatus();
    }
    return MakeError("cannot write '" + shown + "': " + std::strerror(errno));
  }
  if (::renameat2(AT_FDCWD, temp, AT_FDCWD, folder, RENAME_EXCHANGE) == 0) {
    RemoveQuietly(temporary_);  // now the old contents
    live_ = false;
    return OkStatus();
  }
  if (errno != EINVAL && errno != ENOSYS && errno != ENOTSUP)
    return MakeError("cannot write '" + shown + "': " + std::strerror(errno));
  // No atomic exchange on this file system: old aside, new in, old removed (or put back on failure).
  fs::path old = temporary_;
  old += ".old";
  if (::rename(folder, old.c_str()) != 0)
    return MakeError("cannot write '" + shown + "': " + std::strerror(errno));
  if (::rename(temp, folder) != 0) {
    const int error_number = errno;
    (void)::rename(old.c_str(), folder);
    return MakeError("cannot write '" + shown + "': " + std::strerror(error_number));
  }
  live_ = false;
  RemoveQuietly(old);
  return OkStatus();
}

}  // namespace xs::core
