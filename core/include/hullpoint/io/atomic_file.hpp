#pragma once
// Files that appear complete or not at all: written under a temporary name
// beside the target and renamed into place, so an interrupted run never
// leaves a truncated file under the final name; both the data and the
// rename are synced to disk (fsync), so neither does a power cut.

#include <cstddef>
#include <filesystem>
#include <functional>
#include <regex>
#include <ostream>
#include <string>

namespace hullpoint::io {

// Temporary name used while `target` is being written (same folder, so the
// rename is atomic on POSIX file systems).
std::filesystem::path temporary_path_for(const std::filesystem::path& target);

// Moves a fully written temporary file onto target; throws hullpoint::Error.
void commit_file(const std::filesystem::path& temporary, const std::filesystem::path& target);

// Calls write(stream) on a temporary file, flushes, then renames it onto
// target. On any failure the temporary is removed and hullpoint::Error thrown.
void write_file_atomically(const std::filesystem::path& target, const std::function<void(std::ostream&)>& write);

// Removes the temporaries a killed process left in dir (not its
// subfolders): files named as temporary_path_for names them,
// ".NAME.partial.PID" (and the plot scripts' ".NAME.partial.PID.png"),
// whose PID is no running process. Returns how many it removed; never
// throws (a file it cannot remove stays).
std::size_t remove_stale_temporaries(const std::filesystem::path& dir);

// Removes the regular files directly in dir whose whole name matches the
// ECMAScript regex `name` and for which keep(name match) is false (no keep:
// all of them). Returns how many it removed; never throws.
std::size_t remove_files_matching(const std::filesystem::path& dir, const std::regex& name,
                                  const std::function<bool(const std::smatch&)>& keep = {});

}  // namespace hullpoint::io
