#pragma once
// Host-side argument checks of the MLS entry points: each mismatch throws a
// hullpoint::Error that names the function and the argument.

#include <hullpoint/core/error.hpp>
#include <hullpoint/core/neighbor_list.hpp>

#include <cstddef>
#include <string>

namespace hullpoint::detail {

// extent(0) == rows and, unless cols < 0, extent(1) == cols.
template <class View>
void require_shape(const View& v, std::size_t rows, long cols, const char* fn, const char* arg) {
  // extent(r) is 1 beyond a View's rank, so extent(1) is safe on rank 1.
  const bool ok = v.extent(0) == rows && (cols < 0 || v.extent(1) == static_cast<std::size_t>(cols));
  if (ok) return;
  std::string shape = std::to_string(v.extent(0));
  if (cols >= 0) shape += " x " + std::to_string(v.extent(1));
  std::string want = std::to_string(rows);
  if (cols >= 0) want += " x " + std::to_string(cols);
  throw Error(std::string(fn) + ": " + arg + " is " + shape + ", expected " + want);
}

template <class Mem>
void require_list(const NeighborList<Mem>& list, std::size_t n, const char* fn, const char* arg) {
  if (static_cast<std::size_t>(list.size()) != n)
    throw Error(std::string(fn) + ": " + arg + " has " + std::to_string(list.size()) + " particles, expected " +
                std::to_string(n));
}

}  // namespace hullpoint::detail
