#pragma once
// Numbers in messages: the shortest text that reads back as the same double,
// so 1e-20 does not print as 0.000000, 0.38 not as 0.38000000000000001 and
// 1e300 not as 301 digits; NaN and infinities print as nan, inf, -inf.

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace hullpoint {

inline std::string format_number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buffer[32];
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(buffer, sizeof buffer, "%.*g", digits, v);
    if (std::strtod(buffer, nullptr) == v) break;
  }
  return buffer;
}

}  // namespace hullpoint
