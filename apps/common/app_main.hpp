#pragma once
// The main of a simulation app and its closing status:
//   int main(int argc, char* argv[]) {
//     return hullpoint::app::app_main("hullpoint-x", "x-out", argc, argv, read_config, run);
//   }
// Arguments and the whole deck come first, so a bad one costs no Kokkos
// start and writes nothing (exit_bad_input, the message names the key);
// then Kokkos (a --kokkos-* argument it does not take is bad input too),
// the output folder and run(config, options). --kokkos-help only starts
// Kokkos, which prints its options, and exits with 0.

#include "app_options.hpp"

#include <hullpoint/core/error.hpp>
#include <hullpoint/io/atomic_file.hpp>

#include <Kokkos_Core.hpp>

#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>

namespace hullpoint::app {

template <class ReadConfig, class Run>
int app_main(const char* app, const std::filesystem::path& default_out, int argc, char* argv[],
             ReadConfig&& read_config, Run&& run) {
  const auto opt = parse_app_options(app, default_out, argc, argv);
  if (opt.kokkos_help) {  // Kokkos::initialize prints its options; nothing else is read or written
    Kokkos::ScopeGuard kokkos(argc, argv);
    return 0;
  }
  decltype(read_config(opt.deck)) cfg;
  try {
    cfg = read_config(opt.deck);
  } catch (const Error& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return exit_bad_input;
  }
  Kokkos::ScopeGuard kokkos(argc, argv);
  if (const auto unknown = unknown_kokkos_argument(opt, argc, argv); !unknown.empty()) {
    const char* threads = KOKKOS_VERSION >= 30700 ? "--kokkos-num-threads=N" : "--kokkos-threads=N";
    std::fprintf(stderr, "%s: unknown argument %s: not an option of Kokkos %d.%d.%d (its thread count: %s or "
                 "OMP_NUM_THREADS)\n", app, unknown.c_str(), KOKKOS_VERSION / 10000, KOKKOS_VERSION / 100 % 100,
                 KOKKOS_VERSION % 100, threads);
    return exit_bad_input;
  }
  try {
    std::filesystem::create_directories(opt.out);
    // What a killed earlier run left half-written under temporary names.
    if (const auto stale = io::remove_stale_temporaries(opt.out); stale > 0 && !opt.quiet)
      std::fprintf(stderr, "%s: removed %zu temporary files of an interrupted run from %s\n", app, stale,
                   opt.out.c_str());
    return run(cfg, opt);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", app, e.what());
    return 1;
  }
}

// 0 without a failure; otherwise prints it with where the run stopped and
// where its last good state is, and returns exit_run_failed.
inline int run_status(const char* app, const std::string& failure, double t, double t_end,
                      const std::filesystem::path& last_restart) {
  if (failure.empty()) return 0;
  std::fprintf(stderr, "%s: %s\n%s: stopped at t = %g of %g us; the last good state is in %s\n", app,
               failure.c_str(), app, t, t_end, last_restart.c_str());
  return exit_run_failed;
}

}  // namespace hullpoint::app
