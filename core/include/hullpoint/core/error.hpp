#pragma once
// The one exception type of the host API. Kernels never throw: they write a
// status, and the host call that launched them turns it into an Error whose
// message names the input (field, particle, key) that caused it.

#include <stdexcept>
#include <string>

namespace hullpoint {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what) : std::runtime_error("hullpoint: " + what), message_(what) {}
  // what() without its "hullpoint: " prefix, for messages that quote it.
  const std::string& message() const { return message_; }

 private:
  std::string message_;
};

}  // namespace hullpoint
