#pragma once
// The command line of the reference codes (taylor_reference.cpp,
// noh_reference.cpp): "-name value" pairs; a bad one prints
// "PROGRAM: option NAME: WHAT" and exits 2. Plain C++, no hullpoint code.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace reference {

class Arguments {
 public:
  Arguments(const char* program, int argc, char** argv) : program_(program), argc_(argc), argv_(argv) {}

  // Moves to the next option; false past the last.
  bool next() {
    if (++at_ >= argc_) return false;
    option_ = argv_[at_];
    return true;
  }
  const std::string& option() const { return option_; }

  const char* value() {
    if (at_ + 1 >= argc_) fail("missing value");
    return argv_[++at_];
  }

  // The value as a number >= 0 (> 0 unless zero_allowed).
  double number(bool zero_allowed) {
    const char* text = value();
    char* end = nullptr;
    const double x = std::strtod(text, &end);
    if (end == text || *end != '\0' || !std::isfinite(x)) fail(std::string("invalid number '") + text + "'");
    if (x < 0 || (!zero_allowed && x == 0))
      fail(std::string("value ") + text + (zero_allowed ? " must be >= 0" : " must be > 0"));
    return x;
  }

  // The value as an integer in lo..hi.
  int integer(long lo, long hi) {
    const char* text = value();
    char* end = nullptr;
    const long v = std::strtol(text, &end, 10);
    if (end == text || *end != '\0' || v < lo || v > hi)
      fail("expected an integer in " + std::to_string(lo) + ".." + std::to_string(hi) + ", got '" + text + "'");
    return static_cast<int>(v);
  }

  [[noreturn]] void fail(const std::string& what) const {
    std::fprintf(stderr, "%s: option %s: %s\n", program_, option_.c_str(), what.c_str());
    std::exit(2);
  }

 private:
  const char* program_;
  int argc_;
  char** argv_;
  int at_ = 0;
  std::string option_;
};

}  // namespace reference
