#pragma once
// Checks inside fuzz targets. A failed check prints its reason to stderr,
// then aborts (the default, which libFuzzer turns into a crash report and a
// saved reproducer) or, under the seeded driver, throws CheckFailed so the
// driver can count it, save the input and go on.
//
//   HULLPOINT_FUZZ_CHECK(sel.size() <= m, "target " << i << " selected " << sel.size());

#include "fuzz_counters.hpp"

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>

namespace hullpoint::fuzz {

// Not a std::exception, so no `catch (const std::exception&)` in a target swallows it.
struct CheckFailed {
  std::string what;
};

enum class OnFailure { abort, raise };

inline OnFailure& on_failure() {
  static OnFailure mode = OnFailure::abort;
  return mode;
}

// Under libFuzzer (abort mode) the summary line goes to stderr at exit; the
// seeded driver prints its own.
inline void summary_at_exit() {
  static const bool registered = [] {
    std::atexit([] {
      if (on_failure() == OnFailure::abort)
        std::fprintf(stderr, "%s\n", counters().summary(target_name()).c_str());
    });
    return true;
  }();
  (void)registered;
}

[[noreturn]] inline void fail(const char* file, int line, const char* condition, const std::string& message) {
  counters().failures += 1;
  const std::string text = std::string("hullpoint fuzz check failed at ") + file + ":" + std::to_string(line) + ": " +
                           condition + (message.empty() ? "" : ": " + message);
  std::fprintf(stderr, "%s\n", text.c_str());
  std::fflush(stderr);
  if (on_failure() == OnFailure::abort) std::abort();
  throw CheckFailed{text};
}

}  // namespace hullpoint::fuzz

#define HULLPOINT_FUZZ_CHECK(condition, message)                                           \
  do {                                                                                     \
    if (!(condition)) {                                                                    \
      std::ostringstream hullpoint_fuzz_message_;                                          \
      hullpoint_fuzz_message_ << message;                                                  \
      ::hullpoint::fuzz::fail(__FILE__, __LINE__, #condition, hullpoint_fuzz_message_.str()); \
    }                                                                                      \
  } while (0)
