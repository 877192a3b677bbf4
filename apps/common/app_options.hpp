#pragma once
// The command line every simulation app shares:
//   APP --deck FILE [--out DIR] [--restart FILE] [--quiet]
// plus the exit codes of its outcomes. Kokkos options (--kokkos-...) pass
// through to Kokkos::initialize; app_main refuses those it does not take.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace hullpoint::app {

constexpr int exit_bad_input = 2;   // bad arguments or deck (the message names the key)
constexpr int exit_run_failed = 4;  // the run failed mid-way (the last good state is written)

struct AppOptions {
  std::filesystem::path deck;
  std::filesystem::path out;
  std::optional<std::filesystem::path> restart;
  bool quiet = false;
  std::vector<std::string> kokkos_args;  // the --kokkos* arguments, left to Kokkos::initialize
  bool kokkos_help = false;              // --kokkos-help: Kokkos prints its options, the app runs nothing
};

// Parses argv; on a bad or missing argument prints the problem and the usage
// line to stderr and exits with exit_bad_input; --help prints the usage and
// the options to stdout and exits with 0. With --kokkos-help no --deck is
// needed.
AppOptions parse_app_options(const std::string& app, const std::filesystem::path& default_out, int argc,
                             char* argv[]);

// After Kokkos::initialize(argc, argv), which removes the --kokkos-* options
// it knows (3.4 to 5.x): the first of opt.kokkos_args still in argv, which
// this Kokkos does not know (a misspelling, or --kokkos-threads from 4.3 on),
// or "" when Kokkos took them all.
std::string unknown_kokkos_argument(const AppOptions& opt, int argc, char* argv[]);

}  // namespace hullpoint::app
