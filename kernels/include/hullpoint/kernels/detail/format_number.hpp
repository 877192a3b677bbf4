#pragma once
// Numbers in error messages: shortest round-trip form, so 1e-20 does not
// print as 0.000000 and NaN prints as nan.

#include <cstdio>
#include <string>

namespace hullpoint::detail {

inline std::string format_number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

}  // namespace hullpoint::detail
