#pragma once
// Per-target counters that the driver (and, at exit, a libFuzzer binary)
// prints in its summary line:
//   fuzz_hull_2d: 100000 inputs, 0 failures, 31234 oracle-checked
// A target bumps its own named counters with count("oracle-checked").

#include <cstdint>
#include <cstring>
#include <string>

namespace hullpoint::fuzz {

class Counters {
 public:
  static constexpr int capacity = 16;

  std::uint64_t inputs = 0;
  std::uint64_t failures = 0;

  // Adds `by` to the counter called `name` (a string literal), created on first use.
  void add(const char* name, std::uint64_t by = 1) {
    for (int k = 0; k < used_; ++k)
      if (std::strcmp(names_[k], name) == 0) {
        values_[k] += by;
        return;
      }
    if (used_ == capacity) return;
    names_[used_] = name;
    values_[used_++] = by;
  }

  std::uint64_t value(const char* name) const {
    for (int k = 0; k < used_; ++k)
      if (std::strcmp(names_[k], name) == 0) return values_[k];
    return 0;
  }

  // "<target>: N inputs, F failures, v1 name1, v2 name2"
  std::string summary(const std::string& target) const {
    std::string s = target + ": " + std::to_string(inputs) + " inputs, " + std::to_string(failures) + " failures";
    for (int k = 0; k < used_; ++k) s += ", " + std::to_string(values_[k]) + " " + names_[k];
    return s;
  }

 private:
  const char* names_[capacity] = {};
  std::uint64_t values_[capacity] = {};
  int used_ = 0;
};

inline Counters& counters() {
  static Counters c;
  return c;
}

inline void count(const char* name, std::uint64_t by = 1) { counters().add(name, by); }

// The target's name for summaries; set by note_input.
inline const char*& target_name() {
  static const char* name = "fuzz";
  return name;
}

// Called by every target at the start of each input.
inline void note_input(const char* target) {
  target_name() = target;
  counters().inputs += 1;
}

}  // namespace hullpoint::fuzz
