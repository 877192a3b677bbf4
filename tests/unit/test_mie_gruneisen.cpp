// T-C1 (METHOD.md 8.1): the Mie-Grueneisen EOS (G11) and its sound speed
// (G12), evaluated inside kernels on every backend, for OFHC copper.
#include <hullpoint/kernels/materials/copper.hpp>
#include <hullpoint/kernels/materials/mie_gruneisen.hpp>

#include <backends.hpp>
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

namespace {

using hullpoint::MieGruneisen;

// p and c at host-chosen (rho, e) pairs, evaluated on the device.
template <class Space>
void evaluate(const MieGruneisen& eos, const std::vector<double>& rho, const std::vector<double>& e,
              std::vector<double>& p, std::vector<double>& c) {
  const int n = static_cast<int>(rho.size());
  auto d_rho = hullpoint::test::to_device<Space>(rho, "hullpoint::test::rho");
  auto d_e = hullpoint::test::to_device<Space>(e, "hullpoint::test::e");
  Kokkos::View<double*, typename Space::memory_space> d_p("hullpoint::test::p", n), d_c("hullpoint::test::c", n);
  Kokkos::parallel_for(
      "hullpoint::test::mie_gruneisen", Kokkos::RangePolicy<Space>(0, n), KOKKOS_LAMBDA(int k) {
        d_p(k) = eos.pressure(d_rho(k), d_e(k));
        d_c(k) = eos.sound_speed(d_rho(k), d_e(k));
      });
  auto hp = hullpoint::test::to_host(d_p);
  auto hc = hullpoint::test::to_host(d_c);
  p.assign(hp.data(), hp.data() + n);
  c.assign(hc.data(), hc.data() + n);
}

}  // namespace

TEMPLATE_LIST_TEST_CASE("T-C1 Mie-Gruneisen reference state and Hugoniot", "[materials][eos]", Backends) {
  using Space = TestType;
  const MieGruneisen eos = hullpoint::ofhc_copper::equation_of_state();
  const double rho0 = eos.rho0, c0 = eos.c0, s = eos.s, g0 = eos.gamma0;
  // Index 0: the reference state; then Hugoniot states e = p_H eta / (2 rho0).
  std::vector<double> rho{rho0}, e{0.0}, pH{0.0};
  for (int k = 1; k <= 30; ++k) {
    const double eta = 0.01 * k;  // up to rho / rho0 = 1.43
    const double r = rho0 / (1.0 - eta);
    const double ph = rho0 * c0 * c0 * eta / ((1.0 - s * eta) * (1.0 - s * eta));
    rho.push_back(r);
    e.push_back(ph * eta / (2.0 * rho0));
    pH.push_back(ph);
  }
  std::vector<double> p, c;
  evaluate<Space>(eos, rho, e, p, c);
  CHECK(p[0] == 0.0);
  CHECK(std::abs(c[0] - c0) <= 1e-15 * c0);
  for (std::size_t k = 1; k < rho.size(); ++k) {
    INFO("rho / rho0 = " << rho[k] / rho0);
    CHECK(std::abs(p[k] - pH[k]) <= 1e-13 * pH[k]);  // a few ulps of round-off
  }
  // The same pressure as p_H(eta) (1 - gamma0 eta / 2) + gamma0 rho0 e off the
  // Hugoniot, and the linear branch in tension.
  std::vector<double> rho2, e2, expected;
  for (int k = 0; k < 21; ++k) {
    const double r = rho0 * (0.8 + 0.03 * k);
    const double en = 1e-3 * (k % 7) - 2e-3;
    const double mu = r / rho0 - 1.0, eta = 1.0 - rho0 / r;
    rho2.push_back(r);
    e2.push_back(en);
    const double ph = rho0 * c0 * c0 * eta / ((1.0 - s * eta) * (1.0 - s * eta));
    expected.push_back(mu >= 0.0 ? ph * (1.0 - 0.5 * g0 * eta) + g0 * rho0 * en : rho0 * c0 * c0 * mu + g0 * rho0 * en);
  }
  evaluate<Space>(eos, rho2, e2, p, c);
  for (std::size_t k = 0; k < rho2.size(); ++k) {
    INFO("rho / rho0 = " << rho2[k] / rho0 << ", e = " << e2[k]);
    CHECK(std::abs(p[k] - expected[k]) <= 1e-13 * (std::abs(expected[k]) + rho0 * c0 * c0 * 1e-3));
  }
}

TEMPLATE_LIST_TEST_CASE("T-C1 Mie-Gruneisen sound speed is the isentropic derivative", "[materials][eos]",
                        Backends) {
  using Space = TestType;
  const MieGruneisen eos = hullpoint::ofhc_copper::equation_of_state();
  const double rho0 = eos.rho0;
  // c^2 = dp/drho at constant entropy, de = (p / rho^2) drho, by a central
  // difference: O(h^2) truncation (~1e-9 here) plus ~1e-11 round-off; states
  // on both branches, away from the kink of A'' at mu = 0.
  const double ratios[] = {0.85, 0.9, 0.95, 0.98, 1.02, 1.05, 1.1, 1.2, 1.3, 1.5};
  const double energies[] = {0.0, 1e-3, 5e-3};
  std::vector<double> rho, e;
  for (double ratio : ratios)
    for (double en : energies) {
      rho.push_back(rho0 * ratio);
      e.push_back(en);
    }
  std::vector<double> p, c;
  evaluate<Space>(eos, rho, e, p, c);
  const double h_rel = 1e-5;
  std::vector<double> rho_fd, e_fd;
  for (std::size_t k = 0; k < rho.size(); ++k) {
    const double h = h_rel * rho[k], de = p[k] / (rho[k] * rho[k]) * h;
    rho_fd.push_back(rho[k] + h);
    e_fd.push_back(e[k] + de);
    rho_fd.push_back(rho[k] - h);
    e_fd.push_back(e[k] - de);
  }
  std::vector<double> p_fd, c_fd;
  evaluate<Space>(eos, rho_fd, e_fd, p_fd, c_fd);
  for (std::size_t k = 0; k < rho.size(); ++k) {
    const double h = h_rel * rho[k];
    const double c2_fd = (p_fd[2 * k] - p_fd[2 * k + 1]) / (2.0 * h);
    INFO("rho / rho0 = " << rho[k] / rho0 << ", e = " << e[k] << ": c^2 = " << c[k] * c[k] << ", FD " << c2_fd);
    CHECK(std::abs(c[k] * c[k] - c2_fd) <= 1e-7 * c[k] * c[k]);
  }
}

TEMPLATE_LIST_TEST_CASE("T-C1 Mie-Gruneisen stays finite and monotone past the Hugoniot singularity",
                        "[materials][eos]", Backends) {
  using Space = TestType;
  const MieGruneisen eos = hullpoint::ofhc_copper::equation_of_state();
  // 1 - (s - 1) mu = 0 at rho / rho0 = 1 + 1 / (s - 1) = 3.04 for copper.
  std::vector<double> rho, e;
  for (int k = 0; k <= 400; ++k) {
    rho.push_back(eos.rho0 * (1.0 + 0.01 * k));
    e.push_back(0.0);
  }
  std::vector<double> p, c;
  evaluate<Space>(eos, rho, e, p, c);
  for (std::size_t k = 0; k < rho.size(); ++k) {
    INFO("rho / rho0 = " << rho[k] / eos.rho0);
    CHECK(std::isfinite(p[k]));
    CHECK(std::isfinite(c[k]));
    CHECK(c[k] >= eos.c0);
    if (k > 0) CHECK(p[k] >= p[k - 1]);
  }
  const double mu_cap = eos.compression_cap / (eos.s - 1.0);
  CHECK(eos.compression(4.0 * eos.rho0) == mu_cap);
  CHECK(p.back() == eos.reference_pressure(mu_cap));
}

TEMPLATE_LIST_TEST_CASE("T-C1 Mie-Gruneisen with s = 1 and gamma0 = 2 is linear in mu and e",
                        "[materials][eos]", Backends) {
  using Space = TestType;
  // s = 1, gamma0 = 2 make both branches p = rho0 c0^2 mu + 2 rho0 e, and
  // A' = rho0 c0^2, so c^2 = c0^2 + 2 rho0 p / rho^2: an independent closed
  // form through both branches and the stiffness; where that is negative
  // (deep tension at low e) the sound speed is floored at 0.
  const double rho0 = 2.0, c0 = 0.5;
  const MieGruneisen eos{rho0, c0, 1.0, 2.0};
  std::vector<double> rho, e;
  for (int k = 0; k < 20; ++k) {
    rho.push_back(rho0 * (0.7 + 0.05 * k));
    e.push_back(0.01 * k);
  }
  std::vector<double> p, c;
  evaluate<Space>(eos, rho, e, p, c);
  for (std::size_t k = 0; k < rho.size(); ++k) {
    const double mu = rho[k] / rho0 - 1.0;
    const double p_exact = rho0 * c0 * c0 * mu + 2.0 * rho0 * e[k];
    const double c2_exact = c0 * c0 + 2.0 * rho0 * p_exact / (rho[k] * rho[k]);
    INFO("rho / rho0 = " << rho[k] / rho0 << ", e = " << e[k]);
    CHECK(std::abs(p[k] - p_exact) <= 1e-15);
    if (c2_exact > 0.0)
      CHECK(std::abs(c[k] * c[k] - c2_exact) <= 1e-14 * c2_exact);
    else
      CHECK(c[k] == 0.0);
  }
}
