#include <hullpoint/core/error.hpp>
#include <hullpoint/io/atomic_file.hpp>

#include <cstdio>
#include <fstream>
#include <system_error>
#include <unistd.h>

namespace hullpoint::io {

std::filesystem::path temporary_path_for(const std::filesystem::path& target) {
  auto name = target.filename().string();
  return target.parent_path() / ("." + name + ".partial." + std::to_string(::getpid()));
}

void commit_file(const std::filesystem::path& temporary, const std::filesystem::path& target) {
  std::error_code ec;
  std::filesystem::rename(temporary, target, ec);
  if (ec) {
    std::filesystem::remove(temporary, ec);
    throw Error("cannot move " + temporary.string() + " onto " + target.string() + ": " + ec.message());
  }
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

}  // namespace hullpoint::io
