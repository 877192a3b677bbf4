// Writes what hullpoint-noh writes, from the Noh initial state and the exact
// solution, for check_noh_output.py to read with h5py: a snapshot series per
// geometry (with a restart in the middle of the rz one), profile.csv and,
// where /usr/bin/python3 has matplotlib, profile.png.
//   noh_output_writer OUT_DIR PLOT_SCRIPT
#include <hullpoint/core/geometry.hpp>
#include <hullpoint/io/particle_snapshot.hpp>
#include <hullpoint/io/snapshot.hpp>
#include <hullpoint/kernels/problems/noh_metrics.hpp>
#include <hullpoint/kernels/problems/noh_setup.hpp>

#include "noh_output.hpp"

#include <Kokkos_Core.hpp>

#include <cstdio>
#include <exception>
#include <filesystem>

namespace fs = std::filesystem;

namespace {

template <class Geometry>
void write_series(const fs::path& dir, double spacing, double extent, bool with_resume) {
  using Space = Kokkos::DefaultHostExecutionSpace;
  hullpoint::noh::Setup setup;
  setup.spacing = spacing;
  setup.extent = extent;
  auto state = hullpoint::noh::initial_state<Geometry>(Space(), setup);
  fs::create_directories(dir);
  hullpoint::io::SnapshotSeries series(dir, "snapshot");
  series.write(hullpoint::io::dual_snapshot<Geometry>(state.stress, state.velocity, 0, 0.0));
  // A later "state": every stress point a little denser and warmer.
  for (int i = 0; i < state.stress.size(); ++i) {
    state.stress.rho(i) = 1.0 + 1e-3 * i;
    state.stress.e(i) = 0.5;
    for (int c = 0; c < Geometry::stress_components; ++c) state.stress.S(i, c) = c + 1.0;
  }
  series.write(hullpoint::io::dual_snapshot<Geometry>(state.stress, state.velocity, 5, 1.5));
  if (with_resume) {
    // A run restarted from step 0: the series forgets step 5 and goes on.
    hullpoint::io::SnapshotSeries resumed(dir, "snapshot");
    resumed.resume(0);
    resumed.write(hullpoint::io::dual_snapshot<Geometry>(state.stress, state.velocity, 7, 2.5));
  }
}

}  // namespace

int main(int argc, char* argv[]) {
  Kokkos::ScopeGuard kokkos(argc, argv);
  if (argc != 3) {
    std::fprintf(stderr, "usage: noh_output_writer OUT_DIR PLOT_SCRIPT\n");
    return 2;
  }
  try {
    const fs::path out = argv[1];
    fs::remove_all(out);
    write_series<hullpoint::Axisymmetric2D>(out / "rz", 2.0, 100.0, true);
    write_series<hullpoint::Planar2D>(out / "planar", 10.0, 100.0, false);
    write_series<hullpoint::Cartesian3D>(out / "cartesian", 10.0, 50.0, false);

    // The exact rz profile at 60 us on the paper's lattice, as profile.csv.
    const hullpoint::noh::Exact exact{3, 5.0 / 3.0, 1.0, 1.0};
    hullpoint::noh::Setup setup;
    auto state = hullpoint::noh::initial_state<hullpoint::Axisymmetric2D>(Kokkos::DefaultHostExecutionSpace(), setup);
    auto profile = hullpoint::noh::make_profile(state.stress);
    for (std::size_t i = 0; i < profile.size(); ++i) {
      const double R = profile.radius[i];
      profile.density[i] = exact.density(R, 60.0);
      profile.pressure[i] = exact.pressure(R, 60.0);
      profile.energy[i] = exact.energy(R, 60.0);
      profile.velocity[i] = exact.velocity(R, 60.0);
    }
    noh_app::write_profile_csv(out / "profile.csv", profile, exact, 60.0,
                               hullpoint::noh::axis_names<hullpoint::Axisymmetric2D>());
    const auto plot = noh_app::plot_profile(argv[2], out / "profile.csv", out / "profile.png",
                                            "Noh rz (spherical), exact profile", exact, 60.0);
    std::printf("%s\n", plot.message.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "noh_output_writer: %s\n", e.what());
    return 1;
  }
  return 0;
}
