#include <hullpoint/core/error.hpp>
#include <hullpoint/io/atomic_file.hpp>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <regex>
#include <system_error>
#include <fcntl.h>
#include <sys/types.h>
#include <unistd.h>

namespace hullpoint::io {

std::filesystem::path temporary_path_for(const std::filesystem::path& target) {
  auto name = target.filename().string();
  return target.parent_path() / ("." + name + ".partial." + std::to_string(::getpid()));
}

namespace {

// fsync(2) of a file or folder by name; errno on failure, else 0. A folder
// that cannot be synced (EINVAL: the file system does not support it) is no
// failure.
int sync_path(const std::filesystem::path& path, bool folder) {
  const int fd = ::open(path.c_str(), (folder ? O_DIRECTORY : 0) | O_RDONLY | O_CLOEXEC);
  if (fd < 0) return errno;
  int err = ::fsync(fd) == 0 ? 0 : errno;
  if (folder && err == EINVAL) err = 0;
  ::close(fd);
  return err;
}

}  // namespace

void commit_file(const std::filesystem::path& temporary, const std::filesystem::path& target) {
  // The data reach the disk before the name does, and the new name before
  // the function returns: a power cut leaves the old file or the new one.
  std::error_code ec;
  if (const int err = sync_path(temporary, false)) {
    std::filesystem::remove(temporary, ec);
    throw Error("cannot sync " + temporary.string() + " to disk: " + std::generic_category().message(err));
  }
  std::filesystem::rename(temporary, target, ec);
  if (ec) {
    std::filesystem::remove(temporary, ec);
    throw Error("cannot move " + temporary.string() + " onto " + target.string() + ": " + ec.message());
  }
  const auto folder = target.parent_path().empty() ? std::filesystem::path(".") : target.parent_path();
  if (const int err = sync_path(folder, true))
    throw Error("cannot sync folder " + folder.string() + " after writing " + target.filename().string() + ": " +
                std::generic_category().message(err));
}

void write_file_atomically(const std::filesystem::path& target, const std::function<void(std::ostream&)>& write) {
  const auto temporary = temporary_path_for(target);
  try {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw Error("cannot open " + temporary.string() + " for writing");
    write(out);
    out.flush();
    if (!out) throw Error("writing " + target.string() + " failed (disk full?)");
    out.close();
    if (!out) throw Error("closing " + target.string() + " failed (disk full?)");
  } catch (...) {
    std::error_code ec;
    std::filesystem::remove(temporary, ec);
    throw;
  }
  commit_file(temporary, target);
}

std::size_t remove_files_matching(const std::filesystem::path& dir, const std::regex& name,
                                  const std::function<bool(const std::smatch&)>& keep) {
  std::size_t removed = 0;
  std::error_code ec;
  std::filesystem::directory_iterator it(dir, ec), end;
  for (; !ec && it != end; it.increment(ec)) {
    std::smatch m;
    std::error_code type, rm;
    const std::string file = it->path().filename().string();
    if (!std::regex_match(file, m, name) || !it->is_regular_file(type) || (keep && keep(m))) continue;
    if (std::filesystem::remove(it->path(), rm)) ++removed;
  }
  return removed;
}

std::size_t remove_stale_temporaries(const std::filesystem::path& dir) {
  static const std::regex pattern(R"(\..+\.partial\.([0-9]{1,9})(\.png)?)");
  return remove_files_matching(dir, pattern, [](const std::smatch& m) {
    const auto pid = static_cast<pid_t>(std::stol(m[1].str()));
    // kill(pid, 0) probes without signalling: EPERM is a live process of
    // another user, so only ESRCH marks the writer as gone.
    return pid == ::getpid() || pid <= 0 || ::kill(pid, 0) == 0 || errno != ESRCH;
  });
}

}  // namespace hullpoint::io
