// hullpoint-neighbors: Interior Hull neighbors of a point set given as CSV.
//
//   hullpoint-neighbors --input FILE --output FILE [--sources FILE] [--radius R]
//                       [--scaling anisotropic|isotropic] [--blend B] [--quiet]
//
// Input: CSV with header x,y or x,y,z, optional columns boundary (0/1) and
// nx,ny[,nz] (io/point_csv.hpp). Without --sources the input is one
// collocated set (a point is never its own neighbor); with it, the input
// points are the targets and the --sources points their candidates.
// Default --radius: 2.1 x the median over the candidate set of each point's
// distance to its nearest other point (spacing.hpp). Scaling anisotropic
// (default): an isotropic selection, then a second one with the anisotropy
// tensor of the first result and --blend (default 0.75); isotropic: the
// first selection only. Output: CSV "i,j", 0-based data rows, sorted by i
// then j, written atomically; stdout: one key=value summary line.
//
// --help prints the options, --kokkos-help Kokkos's; both exit with 0.
// Exit codes: 0 done; 2 bad command line or input (message on stderr naming
// the option, or the file, line and column; no output file written, an
// existing one untouched); 1 any other failure.

#include "neighbors.hpp"
#include "spacing.hpp"

#include <hullpoint/core/error.hpp>

#include <CLI/CLI.hpp>
#include <Kokkos_Core.hpp>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <string>

namespace {

constexpr int exit_bad_input = 2;

std::string factor_text() {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", hullpoint::apps::default_radius_factor);
  return buffer;
}

void report(const std::string& message) { std::cerr << "hullpoint-neighbors: error: " << message << "\n"; }

}  // namespace

int main(int argc, char* argv[]) {
  hullpoint::apps::NeighborsOptions options;
  std::string scaling = "anisotropic";
  double radius = 0.0, blend = 0.0;
  bool quiet = false;
  CLI::App app{"Interior Hull neighbors (Randles, Libersky and Petschek 1999) of points given as CSV.\n"
               "Writes the selected pairs as CSV \"i,j\" (0-based data rows, sorted by i then j) and prints\n"
               "a one-line key=value summary.",
               "hullpoint-neighbors"};
  app.add_option("--input", options.input,
                 "Points as CSV: header x,y or x,y,z; optional columns boundary (0/1) and nx,ny[,nz] (outward normal). "
                 "They are the targets, and also the candidates unless --sources is given")
      ->required();
  app.add_option("--output", options.output, "Selected neighbors as CSV i,j, written atomically")->required();
  app.add_option("--sources", options.sources,
                 "Second point set (same CSV format and dimension): dual mode, neighbors of each input point are "
                 "chosen among these. Without it: collocated mode, one set, a point is never its own neighbor");
  auto* radius_option = app.add_option(
      "--radius", radius,
      "Candidate radius. Default: " + factor_text() +
          " x the median over the candidate set of each point's distance to its nearest other point");
  app.add_option("--scaling", scaling,
                 "anisotropic: isotropic selection, then a second one scaled by the anisotropy tensor of the first "
                 "result (METHOD 2.2); isotropic: the first selection only")
      ->check(CLI::IsMember({"anisotropic", "isotropic"}))
      ->capture_default_str();
  auto* blend_option = app.add_option("--blend", blend,
                                      "Weight of the anisotropic scales in [0, 1] (anisotropic scaling only; "
                                      "default 0.75: three parts anisotropic, one part isotropic)");
  app.add_flag("--quiet", quiet, "Do not print the summary line");

  app.footer("Kokkos options (--kokkos-help lists them) are passed on to Kokkos.");

  // Help first, before Kokkos, which would print its own for --help;
  // --kokkos-help only starts Kokkos, which prints its options.
  for (int k = 1; k < argc; ++k) {
    const std::string arg = argv[k];
    if (arg == "--help" || arg == "-h") {
      std::cout << app.help();
      return EXIT_SUCCESS;
    }
    if (arg == "--kokkos-help") {
      Kokkos::ScopeGuard kokkos(argc, argv);
      return EXIT_SUCCESS;
    }
  }
  // Kokkos 3.4 prints an OMP_PROC_BIND advice on stdout, where the summary
  // goes; an explicit setting in the environment still wins.
  setenv("OMP_PROC_BIND", "false", /*overwrite=*/0);
  Kokkos::ScopeGuard kokkos(argc, argv);  // takes its --kokkos-* arguments out of argv

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(e);  // --help
    report(e.what());
    std::cerr << "Run with --help for more information.\n";
    return exit_bad_input;
  }
  options.scaling = scaling == "isotropic" ? hullpoint::apps::Scaling::isotropic : hullpoint::apps::Scaling::anisotropic;
  if (radius_option->count()) options.radius = radius;
  if (blend_option->count()) options.blend = blend;

  try {
    const auto summary = hullpoint::apps::run_neighbors(options);
    if (!quiet) std::cout << summary.line() << std::endl;
  } catch (const hullpoint::Error& e) {
    report(e.message());
    return exit_bad_input;
  } catch (const std::exception& e) {
    report(e.what());
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
