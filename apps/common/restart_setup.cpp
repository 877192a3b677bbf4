#include "restart_setup.hpp"

#include <hullpoint/core/error.hpp>
#include <hullpoint/io/deck.hpp>

#include <cstdio>

namespace hullpoint::app {

void put_setup(io::RestartData& r, const std::vector<SetupValue>& values) {
  for (const auto& v : values) r.put_scalar("setup/" + v.name, v.value);
}

void check_setup(const io::RestartData& r, const std::vector<SetupValue>& values, const std::string& deck) {
  for (const auto& v : values) {
    const double stored = r.scalar("setup/" + v.name);
    if (stored == v.value) continue;
    char buf[1024];
    std::snprintf(buf, sizeof buf, " = %.17g, deck %s has %.17g", stored, deck.c_str(), v.value);
    throw Error("restart " + r.source + " was written for " + io::Deck::describe_key(v.key) + buf);
  }
}

}  // namespace hullpoint::app
