#pragma once
// PNG figures drawn by a Python script with /usr/bin/python3 and
// matplotlib: a missing interpreter, matplotlib or script, or a failing
// script, is reported and writes nothing (an earlier figure under the same
// name is removed first), so a run never fails for its plot.

#include <filesystem>
#include <string>
#include <vector>

namespace hullpoint::app {

struct PlotOutcome {
  bool written = false;
  std::string message;  // what happened, for the log
};

// Runs `python script args...` (no shell, so paths need no quoting), where
// the script writes `png`.
PlotOutcome run_plot_script(const std::filesystem::path& script, const std::filesystem::path& png,
                            const std::vector<std::string>& args,
                            const std::filesystem::path& python = "/usr/bin/python3");

// %.17g: a double as text that reads back bit for bit.
std::string exact_text(double v);

}  // namespace hullpoint::app
