#pragma once
// The jittered collocated lattices of the interior-hull benchmarks, with
// their candidate lists: built once per dimension and size, shared by
// interior_hull.cpp and hull_engine.cpp.

#include "common.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <random>
#include <utility>
#include <vector>

namespace hullpoint::bench {

using Lists = std::vector<std::vector<int>>;

struct Lattice {
  int dim = 2;
  int side = 0;
  std::vector<double> x;  // rows of dim
  std::vector<bool> deep;  // at least 3 spacings inside the block
  Lists candidates;
  int size() const { return static_cast<int>(x.size()) / dim; }
};

// Jittered collocated lattice, jitter uniform in +-0.2 spacings per axis;
// candidates within 2.1 spacings by binning into cells of that size.
inline Lattice make_lattice(int dim, int side) {
  Lattice L;
  L.dim = dim;
  L.side = side;
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> jitter(-0.2, 0.2);
  const int n = dim == 2 ? side * side : side * side * side;
  for (int p = 0; p < n; ++p) {
    int c[3] = {p % side, (p / side) % side, dim == 3 ? p / (side * side) : 0};
    bool deep = true;
    for (int a = 0; a < dim; ++a) {
      L.x.push_back(c[a] + jitter(rng));
      deep = deep && c[a] >= 3 && c[a] < side - 3;
    }
    L.deep.push_back(deep);
  }
  const double radius = 2.1;
  const int cells = static_cast<int>(std::ceil((side + 1.0) / radius)) + 1;
  auto cell_of = [&](const double* q, int a) { return std::clamp(static_cast<int>((q[a] + 0.5) / radius), 0, cells - 1); };
  std::map<long, std::vector<int>> bins;
  auto key = [&](int cx, int cy, int cz) { return (static_cast<long>(cz) * cells + cy) * cells + cx; };
  for (int p = 0; p < n; ++p) {
    const double* q = &L.x[static_cast<std::size_t>(p) * dim];
    bins[key(cell_of(q, 0), cell_of(q, 1), dim == 3 ? cell_of(q, 2) : 0)].push_back(p);
  }
  L.candidates.resize(n);
  for (int p = 0; p < n; ++p) {
    const double* q = &L.x[static_cast<std::size_t>(p) * dim];
    const int c0 = cell_of(q, 0), c1 = cell_of(q, 1), c2 = dim == 3 ? cell_of(q, 2) : 0;
    for (int dz = (dim == 3 ? -1 : 0); dz <= (dim == 3 ? 1 : 0); ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          auto it = bins.find(key(c0 + dx, c1 + dy, c2 + dz));
          if (it == bins.end()) continue;
          for (int j : it->second) {
            if (j == p) continue;
            double d2 = 0.0;
            for (int a = 0; a < dim; ++a) {
              const double d = L.x[static_cast<std::size_t>(j) * dim + a] - q[a];
              d2 += d * d;
            }
            if (d2 <= radius * radius) L.candidates[p].push_back(j);
          }
        }
    std::sort(L.candidates[p].begin(), L.candidates[p].end());
  }
  return L;
}

inline long side_of(int dim) { return dim == 2 ? problem_size(256, 16) : problem_size(32, 7); }

// One lattice per dimension and size, shared by every benchmark of the run.
inline const Lattice& lattice(int dim) {
  static std::map<std::pair<int, long>, std::unique_ptr<Lattice>> cache;
  auto& slot = cache[{dim, side_of(dim)}];
  if (!slot) slot = std::make_unique<Lattice>(make_lattice(dim, static_cast<int>(side_of(dim))));
  return *slot;
}


}  // namespace hullpoint::bench
