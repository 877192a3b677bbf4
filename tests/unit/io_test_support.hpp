#pragma once
// Helpers of the hullpoint::io tests: a fresh scratch folder, a file-size
// limit that makes a write fail part way, and a count of leftover
// temporaries.

#include <csignal>
#include <filesystem>
#include <string>
#include <sys/resource.h>
#include <unistd.h>

namespace hullpoint::test {

// This process's scratch folders, removed when the process exits normally
// (ctest runs one process per case, so /tmp does not fill up).
class ScratchRoot {
 public:
  static const std::filesystem::path& path() {
    static const ScratchRoot root;
    return root.path_;
  }
  ~ScratchRoot() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }

 private:
  ScratchRoot()
      : path_(std::filesystem::temp_directory_path() / ("hullpoint-test-" + std::to_string(::getpid()))) {}
  std::filesystem::path path_;
};

// A fresh, empty folder per test (and per process).
inline std::filesystem::path scratch_dir(const std::string& suite, const std::string& name) {
  const auto dir = ScratchRoot::path() / suite / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// Limits the size of the files this process writes, so a write fails part
// way through (EFBIG rather than SIGXFSZ), as on a full disk; restores the
// limit on scope exit.
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    getrlimit(RLIMIT_FSIZE, &saved_);
    previous_ = std::signal(SIGXFSZ, SIG_IGN);
    rlimit lim = saved_;
    lim.rlim_cur = bytes;
    setrlimit(RLIMIT_FSIZE, &lim);
  }
  ~FileSizeLimit() {
    setrlimit(RLIMIT_FSIZE, &saved_);
    std::signal(SIGXFSZ, previous_);
  }
  FileSizeLimit(const FileSizeLimit&) = delete;
  FileSizeLimit& operator=(const FileSizeLimit&) = delete;

 private:
  rlimit saved_{};
  void (*previous_)(int) = nullptr;
};

// Temporaries (".<name>.partial.<pid>") left in a folder.
inline std::size_t partial_files(const std::filesystem::path& dir) {
  std::size_t n = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    n += e.path().filename().string().find(".partial.") != std::string::npos;
  return n;
}

}  // namespace hullpoint::test
