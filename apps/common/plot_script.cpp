#include "plot_script.hpp"

#include <cstdio>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace hullpoint::app {

namespace {

// Runs argv[0] with argv; returns the exit status, or -1 when it could not
// start. quiet sends its output to /dev/null.
int run(const std::vector<std::string>& args, bool quiet) {
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (quiet) {
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  }
  pid_t pid;
  const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) return -1;
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

std::string exact_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

PlotOutcome run_plot_script(const std::filesystem::path& script, const std::filesystem::path& png,
                            const std::vector<std::string>& args, const std::filesystem::path& python) {
  PlotOutcome out;
  // A figure that is not drawn leaves none: never an earlier run's.
  std::error_code gone;
  std::filesystem::remove(png, gone);
  if (::access(python.c_str(), X_OK) != 0) {
    out.message = png.string() + " not written: " + python.string() + " not found";
    return out;
  }
  if (run({python.string(), "-c", "import matplotlib"}, true) != 0) {
    out.message = png.string() + " not written: " + python.string() + " has no matplotlib";
    return out;
  }
  if (!std::filesystem::exists(script)) {
    out.message = png.string() + " not written: plot script " + script.string() + " not found";
    return out;
  }
  std::vector<std::string> command = {python.string(), script.string()};
  command.insert(command.end(), args.begin(), args.end());
  const int rc = run(command, false);
  if (rc != 0) {
    out.message = png.string() + " not written: " + script.string() + " exited with status " + std::to_string(rc);
    return out;
  }
  out.written = true;
  out.message = "wrote " + png.string();
  return out;
}

}  // namespace hullpoint::app
