// MLS derivatives on jittered staggered lattices (velocity points at the
// nodes, stress points at the cell centres, every point moved by up to 0.2
// cells): the velocity gradient at stress points from their 2^dim corner
// nodes (4 in 2D, 8 in 3D) and the stress divergence at interior nodes from
// their 2^dim cells; ~1e6 targets at full size, W1 weights.
//
// mls_*/2d|3d run the hullpoint kernel on the default execution space and
// eigen_mls_*/2d|3d the same per-particle fits written with Eigen
// fixed-size matrices and LDLT, in a host loop over the default host space,
// i.e. the same thread count on a CPU build. The /serial variants run the
// kernel on Kokkos::Serial and the Eigen loop in a plain single-threaded for.
// The /in_cache variants run the kernel on the default space over a lattice
// small enough to stay in cache: if their rate is about the full size's,
// memory bandwidth is not what bounds the kernel, and so neither is its
// fraction of the triad.
//
// bytes_per_second counts the compulsory traffic, each array touched once
// (neighbour data is shared by 2^dim targets and comes from cache):
//   gradient:   n_s (8 d [x_s] + 8 d [u_s] + 4 [offset] + 4 k [indices] + 8 d^2 [L] + 4 [status])
//               + n_v 16 d [x_v, u_v]
//   divergence: n_t (8 d [x_v] + 4 [offset] + 4 k [indices] + 8 d [div] + 4 [status])
//               + n_s (8 d [x_s] + 8 n_c [sigma])
// with k = 2^dim and n_c = 3 or 6; write-allocate traffic is not counted.
// Divided by stream_triad's bytes_per_second from the same run it gives the
// fraction of the attainable bandwidth.
#include "common.hpp"

#include <hullpoint/core/geometry.hpp>
#include <hullpoint/kernels/mls_divergence.hpp>
#include <hullpoint/kernels/mls_gradient.hpp>

#include <Eigen/Dense>

#include <cstdint>
#include <string>

namespace {

// (n, k) host tables over std::vector storage: the lattice is a function
// static that outlives Kokkos::finalize, so it must not own Kokkos memory.
using Rows = Kokkos::View<double**, Kokkos::LayoutLeft, Kokkos::HostSpace, Kokkos::MemoryTraits<Kokkos::Unmanaged>>;

// The lattice on the host: positions, a velocity field and a stress field,
// and the neighbour lists as flat CSR arrays.
template <int D>
struct Lattice {
  static constexpr int k = 1 << D;
  long N = 0;  // cells per side
  Rows vx, vu, sx, su, sigma;
  std::vector<int> s2v_off, s2v_idx;      // stress point -> corner nodes
  std::vector<int> v2s_off, v2s_idx;      // interior node -> cells
  std::vector<long> interior;             // node index of each divergence target
  Rows tx;                                // divergence targets' positions
  std::vector<std::vector<double>> storage;

  Rows table(long n, int cols) {
    storage.emplace_back(static_cast<std::size_t>(n) * cols);
    return Rows(storage.back().data(), n, cols);
  }

  explicit Lattice(long n) : N(n) {
    const long nn = N + 1;
    long n_v = 1, n_s = 1, n_t = 1;
    for (int a = 0; a < D; ++a) {
      n_v *= nn;
      n_s *= N;
      n_t *= N - 1;
    }
    const double h = 1.0 / N;
    constexpr int nc = D * (D + 1) / 2;
    vx = table(n_v, D);
    vu = table(n_v, D);
    sx = table(n_s, D);
    su = table(n_s, D);
    sigma = table(n_s, nc);
    tx = table(n_t, D);
    auto field = [&](const double* x, int c) {
      double v = 0.1 * c;
      for (int b = 0; b < D; ++b) v += (c + b + 1) * 0.25 * x[b] + 0.1 * x[b] * x[(b + 1) % D];
      return v;
    };
    for (long id = 0; id < n_v; ++id) {
      double x[D];
      long t = id;
      for (int a = 0; a < D; ++a, t /= nn) x[a] = ((t % nn) + 0.2 * hullpoint::bench::hash_unit(id, a)) * h;
      for (int a = 0; a < D; ++a) vx(id, a) = x[a];
      for (int a = 0; a < D; ++a) vu(id, a) = field(x, a);
    }
    s2v_off.assign(n_s + 1, 0);
    s2v_idx.reserve(n_s * k);
    for (long id = 0; id < n_s; ++id) {
      double x[D];
      long m[D], t = id;
      for (int a = 0; a < D; ++a, t /= N) {
        m[a] = t % N;
        x[a] = (m[a] + 0.5 + 0.2 * hullpoint::bench::hash_unit(id + n_v, a)) * h;
      }
      for (int a = 0; a < D; ++a) sx(id, a) = x[a];
      for (int a = 0; a < D; ++a) su(id, a) = field(x, a);
      for (int c = 0; c < nc; ++c) sigma(id, c) = field(x, c);
      for (int corner = 0; corner < k; ++corner) {
        long node = 0;
        for (int a = D - 1; a >= 0; --a) node = node * nn + m[a] + ((corner >> a) & 1);
        s2v_idx.push_back(static_cast<int>(node));
      }
      s2v_off[id + 1] = static_cast<int>(s2v_idx.size());
    }
    v2s_off.assign(n_t + 1, 0);
    v2s_idx.reserve(n_t * k);
    for (long q = 0; q < n_t; ++q) {
      long m[D], t = q;
      for (int a = 0; a < D; ++a, t /= N - 1) m[a] = t % (N - 1) + 1;  // interior node
      long node = 0;
      for (int a = D - 1; a >= 0; --a) node = node * nn + m[a];
      for (int a = 0; a < D; ++a) tx(q, a) = vx(node, a);
      for (int corner = 0; corner < k; ++corner) {
        long cell = 0;
        for (int a = D - 1; a >= 0; --a) cell = cell * N + m[a] - 1 + ((corner >> a) & 1);
        v2s_idx.push_back(static_cast<int>(cell));
      }
      v2s_off[q + 1] = static_cast<int>(v2s_idx.size());
    }
  }
  long n_s() const { return static_cast<long>(sx.extent(0)); }
  long n_v() const { return static_cast<long>(vx.extent(0)); }
  long n_t() const { return static_cast<long>(tx.extent(0)); }
  double gradient_bytes() const {
    return n_s() * (8.0 * D + 8.0 * D + 4.0 + 4.0 * k + 8.0 * D * D + 4.0) + n_v() * 16.0 * D;
  }
  double divergence_bytes() const {
    return n_t() * (8.0 * D + 4.0 + 4.0 * k + 8.0 * D + 4.0) + n_s() * (8.0 * D + 8.0 * D * (D + 1) / 2);
  }
};

// Built once per dimension and size and shared by the benchmarks: the host
// setup of 1e6 points takes longer than the kernels. 1000^2 and 100^3 cells;
// in_cache: 128^2 and 24^3 cells, whose arrays (2-4 MB) stay in the last-level
// cache, so that the memory system cannot be what limits the kernel there.
template <int D>
const Lattice<D>& lattice(bool in_cache = false) {
  // Each built on first use only: an in_cache run alone never builds the 1e6 points.
  if (in_cache) {
    static const Lattice<D> cached(hullpoint::bench::problem_size(D == 2 ? 128 : 24, D == 2 ? 16 : 6));
    return cached;
  }
  static const Lattice<D> full(hullpoint::bench::problem_size(D == 2 ? 1000 : 100, D == 2 ? 16 : 6));
  return full;
}

template <class Space, class HostView>
auto to_space(const HostView& h) {
  auto d = Kokkos::create_mirror_view_and_copy(typename Space::memory_space(), h);
  return d;
}

template <class Space>
hullpoint::NeighborList<typename Space::memory_space> to_list(const std::vector<int>& off, const std::vector<int>& idx) {
  using Mem = typename Space::memory_space;
  const int n = static_cast<int>(off.size()) - 1;
  Kokkos::View<const int*, Kokkos::HostSpace, Kokkos::MemoryTraits<Kokkos::Unmanaged>> ho(off.data(), off.size()),
      hi(idx.data(), idx.size());
  Kokkos::View<int*, Mem> d_off("hullpoint::bench::offsets", off.size()), d_idx("hullpoint::bench::indices", idx.size());
  Kokkos::deep_copy(d_off, ho);
  Kokkos::deep_copy(d_idx, hi);
  return hullpoint::build_neighbor_list(
      Space(), n, KOKKOS_LAMBDA(int i) { return d_off(i + 1) - d_off(i); },
      KOKKOS_LAMBDA(int i, hullpoint::NeighborSlot s) {
        for (int q = 0; q < s.count; ++q) s[q] = d_idx(d_off(i) + q);
      },
      "hullpoint::bench::neighbors");
}

template <class G, class Space, bool InCache = false>
void mls_gradient(benchmark::State& state) {
  constexpr int D = G::dim;
  const auto& lat = lattice<D>(InCache);
  auto sx = to_space<Space>(lat.sx), su = to_space<Space>(lat.su), vx = to_space<Space>(lat.vx),
       vu = to_space<Space>(lat.vu);
  const auto list = to_list<Space>(lat.s2v_off, lat.s2v_idx);
  Kokkos::View<double**, Kokkos::LayoutLeft, typename Space::memory_space> L("hullpoint::bench::L", lat.n_s(),
                                                                             G::gradient_components);
  Kokkos::View<std::uint32_t*, typename Space::memory_space> status("hullpoint::bench::status", lat.n_s());
  const hullpoint::MlsParams p;
  for (auto _ : state) {
    hullpoint::bench::time_iteration(
        state, [&] { hullpoint::mls_velocity_gradient<G>(Space(), sx, su, vx, vu, list, p, L, status); });
  }
  hullpoint::bench::set_rates(state, static_cast<double>(lat.n_s()), lat.gradient_bytes());
}

template <class G, class Space, bool InCache = false>
void mls_divergence(benchmark::State& state) {
  constexpr int D = G::dim;
  const auto& lat = lattice<D>(InCache);
  auto tx = to_space<Space>(lat.tx), sx = to_space<Space>(lat.sx), sigma = to_space<Space>(lat.sigma);
  const auto list = to_list<Space>(lat.v2s_off, lat.v2s_idx);
  Kokkos::View<double**, Kokkos::LayoutLeft, typename Space::memory_space> div("hullpoint::bench::div", lat.n_t(), D);
  Kokkos::View<std::uint32_t*, typename Space::memory_space> status("hullpoint::bench::status", lat.n_t());
  const hullpoint::MlsParams p;
  for (auto _ : state) {
    hullpoint::bench::time_iteration(
        state, [&] { hullpoint::mls_stress_divergence<G>(Space(), tx, sx, sigma, list, p, div, status); });
  }
  hullpoint::bench::set_rates(state, static_cast<double>(lat.n_t()), lat.divergence_bytes());
}

// ---- Eigen baseline: the same fits per particle (scaled coordinates, W1,
// coincident neighbours skipped), LDLT instead of the register inverse.

template <int D>
struct EigenGradient {
  const Lattice<D>* lat;
  double* L;
  std::uint32_t* status;
  void operator()(long i) const {
    using V = Eigen::Matrix<double, D, 1>;
    using M = Eigen::Matrix<double, D, D>;
    const long ns = lat->n_s();
    V xi, ui;
    for (int a = 0; a < D; ++a) {
      xi(a) = lat->sx(i, a);
      ui(a) = lat->su(i, a);
    }
    const int b = lat->s2v_off[i], e = lat->s2v_off[i + 1];
    double max2 = 0.0;
    for (int q = b; q < e; ++q) {
      V d;
      for (int a = 0; a < D; ++a) d(a) = lat->vx(lat->s2v_idx[q], a) - xi(a);
      max2 = std::max(max2, d.squaredNorm());
    }
    const double inv_ell = max2 > 0.0 ? 1.0 / std::sqrt(max2) : 0.0;
    M B = M::Zero(), R = M::Zero();
    for (int q = b; q < e; ++q) {
      const int j = lat->s2v_idx[q];
      V y, du;
      for (int a = 0; a < D; ++a) {
        y(a) = (lat->vx(j, a) - xi(a)) * inv_ell;
        du(a) = lat->vu(j, a) - ui(a);
      }
      const double q2 = y.squaredNorm();
      if (!(q2 > 1e-16)) continue;
      const double w = 1.0 / q2;
      B.noalias() += w * y * y.transpose();
      R.noalias() += w * du * y.transpose();
    }
    // Row a of L solves B l_a = R_a^T; one vector solve per row (a matrix
    // right-hand side takes a host-only path in Eigen that nvcc warns about).
    const Eigen::LDLT<M> ldlt(B);
    M Lm;
    for (int a = 0; a < D; ++a) Lm.row(a) = (ldlt.solve(R.row(a).transpose()) * inv_ell).transpose();
    const bool ok = Lm.allFinite();
    for (int a = 0; a < D; ++a)
      for (int c = 0; c < D; ++c) L[(a * D + c) * ns + i] = ok ? Lm(a, c) : 0.0;
    status[i] = ok ? 0u : hullpoint::neighbor_status::not_finite;
  }
};

template <int D>
struct EigenDivergence {
  static constexpr int NC = D * (D + 1) / 2;
  const Lattice<D>* lat;
  double* div;
  std::uint32_t* status;
  void operator()(long i) const {
    using V = Eigen::Matrix<double, D, 1>;
    using M = Eigen::Matrix<double, D, D>;
    using F = Eigen::Matrix<double, NC, 1>;
    const long nt = lat->n_t();
    V xi;
    for (int a = 0; a < D; ++a) xi(a) = lat->tx(i, a);
    const int b = lat->v2s_off[i], e = lat->v2s_off[i + 1];
    double max2 = 0.0;
    for (int q = b; q < e; ++q) {
      V d;
      for (int a = 0; a < D; ++a) d(a) = lat->sx(lat->v2s_idx[q], a) - xi(a);
      max2 = std::max(max2, d.squaredNorm());
    }
    const double inv_ell = max2 > 0.0 ? 1.0 / std::sqrt(max2) : 0.0;
    auto scaled = [&](int j, V& y) {
      for (int a = 0; a < D; ++a) y(a) = (lat->sx(j, a) - xi(a)) * inv_ell;
      const double q2 = y.squaredNorm();
      return q2 > 1e-16 ? 1.0 / q2 : 0.0;
    };
    double W = 0.0;
    V ybar = V::Zero();
    F fref = F::Zero();
    bool first = true;
    for (int q = b; q < e; ++q) {
      V y;
      const double w = scaled(lat->v2s_idx[q], y);
      if (w == 0.0) continue;
      if (first)
        for (int c = 0; c < NC; ++c) fref(c) = lat->sigma(lat->v2s_idx[q], c);
      first = false;
      W += w;
      ybar += w * y;
    }
    ybar /= W;
    M C = M::Zero();
    Eigen::Matrix<double, D, NC> R = Eigen::Matrix<double, D, NC>::Zero();
    for (int q = b; q < e; ++q) {
      const int j = lat->v2s_idx[q];
      V y;
      const double w = scaled(j, y);
      if (w == 0.0) continue;
      const V dy = y - ybar;
      F df;
      for (int c = 0; c < NC; ++c) df(c) = lat->sigma(j, c) - fref(c);
      C.noalias() += w * dy * dy.transpose();
      R.noalias() += w * dy * df.transpose();
    }
    const Eigen::LDLT<M> ldlt(C);
    Eigen::Matrix<double, D, NC> g;  // column c: gradient of component c
    for (int c = 0; c < NC; ++c) g.col(c) = ldlt.solve(R.col(c)) * inv_ell;
    V d = V::Zero();
    for (int a = 0; a < D; ++a)
      for (int c = 0; c < D; ++c) d(a) += g(c, hullpoint::sym_index<D>(a, c));
    const bool ok = d.allFinite();
    for (int a = 0; a < D; ++a) div[a * nt + i] = ok ? d(a) : 0.0;
    status[i] = ok ? 0u : hullpoint::neighbor_status::not_finite;
  }
};

template <class Kernel>
void host_loop(bool threaded, long n, const Kernel& kernel) {
  if (threaded) {
    Kokkos::parallel_for("hullpoint::bench::eigen_loop",
                         Kokkos::RangePolicy<Kokkos::DefaultHostExecutionSpace, Kokkos::IndexType<long>>(0, n), kernel);
  } else {
    for (long i = 0; i < n; ++i) kernel(i);
  }
}

template <int D>
void eigen_mls_gradient(benchmark::State& state, bool threaded) {
  const auto& lat = lattice<D>();
  std::vector<double> L(lat.n_s() * D * D);
  std::vector<std::uint32_t> status(lat.n_s());
  const EigenGradient<D> kernel{&lat, L.data(), status.data()};
  for (auto _ : state) {
    hullpoint::bench::time_iteration(state, [&] {
      host_loop(threaded, lat.n_s(), kernel);
      benchmark::DoNotOptimize(L.data());
    });
  }
  hullpoint::bench::set_rates(state, static_cast<double>(lat.n_s()), lat.gradient_bytes());
}

template <int D>
void eigen_mls_divergence(benchmark::State& state, bool threaded) {
  const auto& lat = lattice<D>();
  std::vector<double> div(lat.n_t() * D);
  std::vector<std::uint32_t> status(lat.n_t());
  const EigenDivergence<D> kernel{&lat, div.data(), status.data()};
  for (auto _ : state) {
    hullpoint::bench::time_iteration(state, [&] {
      host_loop(threaded, lat.n_t(), kernel);
      benchmark::DoNotOptimize(div.data());
    });
  }
  hullpoint::bench::set_rates(state, static_cast<double>(lat.n_t()), lat.divergence_bytes());
}

using Default = Kokkos::DefaultExecutionSpace;

void register_all() {
  auto add = [](const std::string& name, void (*fn)(benchmark::State&)) {
    benchmark::RegisterBenchmark(name.c_str(), fn)->UseManualTime()->Unit(benchmark::kMillisecond);
  };
  add("mls_gradient/2d", mls_gradient<hullpoint::Planar2D, Default>);
  add("mls_gradient/3d", mls_gradient<hullpoint::Cartesian3D, Default>);
  add("mls_divergence/2d", mls_divergence<hullpoint::Planar2D, Default>);
  add("mls_divergence/3d", mls_divergence<hullpoint::Cartesian3D, Default>);
  // The same kernels on the small lattice: a rate close to the full size's
  // means the full-size run is not limited by memory bandwidth.
  add("mls_gradient/2d/in_cache", mls_gradient<hullpoint::Planar2D, Default, true>);
  add("mls_gradient/3d/in_cache", mls_gradient<hullpoint::Cartesian3D, Default, true>);
  add("mls_divergence/2d/in_cache", mls_divergence<hullpoint::Planar2D, Default, true>);
  add("mls_divergence/3d/in_cache", mls_divergence<hullpoint::Cartesian3D, Default, true>);
  add("eigen_mls_gradient/2d", [](benchmark::State& s) { eigen_mls_gradient<2>(s, true); });
  add("eigen_mls_gradient/3d", [](benchmark::State& s) { eigen_mls_gradient<3>(s, true); });
  add("eigen_mls_divergence/2d", [](benchmark::State& s) { eigen_mls_divergence<2>(s, true); });
  add("eigen_mls_divergence/3d", [](benchmark::State& s) { eigen_mls_divergence<3>(s, true); });
#ifdef KOKKOS_ENABLE_SERIAL
  add("mls_gradient/2d/serial", mls_gradient<hullpoint::Planar2D, Kokkos::Serial>);
  add("mls_gradient/3d/serial", mls_gradient<hullpoint::Cartesian3D, Kokkos::Serial>);
  add("mls_divergence/2d/serial", mls_divergence<hullpoint::Planar2D, Kokkos::Serial>);
  add("mls_divergence/3d/serial", mls_divergence<hullpoint::Cartesian3D, Kokkos::Serial>);
#endif
  add("eigen_mls_gradient/2d/serial", [](benchmark::State& s) { eigen_mls_gradient<2>(s, false); });
  add("eigen_mls_gradient/3d/serial", [](benchmark::State& s) { eigen_mls_gradient<3>(s, false); });
  add("eigen_mls_divergence/2d/serial", [](benchmark::State& s) { eigen_mls_divergence<2>(s, false); });
  add("eigen_mls_divergence/3d/serial", [](benchmark::State& s) { eigen_mls_divergence<3>(s, false); });
}

// Registered at static initialisation like BENCHMARK(), in the order above.
const bool registered = (register_all(), true);

}  // namespace
