#pragma once
// The deck values a restart file must agree with: stored as scalars
// "setup/<name>" when the file is written, compared bit for bit when a run
// restarts, so a restart under a changed deck stops with a message naming
// the key instead of continuing a different problem.

#include <hullpoint/io/restart.hpp>

#include <string>
#include <vector>

namespace hullpoint::app {

struct SetupValue {
  std::string name;  // restart scalar "setup/<name>"
  std::string key;   // the deck key it comes from ("gas.gamma")
  double value;
};

void put_setup(io::RestartData& r, const std::vector<SetupValue>& values);

// Throws hullpoint::Error naming the restart file, the key and both values
// at the first difference.
void check_setup(const io::RestartData& r, const std::vector<SetupValue>& values, const std::string& deck);

}  // namespace hullpoint::app
