#include "app_options.hpp"

#include <cstdio>
#include <cstdlib>

namespace hullpoint::app {

namespace {

[[noreturn]] void usage(const std::string& app, const std::string& problem) {
  std::fprintf(stderr, "%s: %s\nusage: %s --deck FILE [--out DIR] [--restart FILE] [--quiet]\n", app.c_str(),
               problem.c_str(), app.c_str());
  std::exit(exit_bad_input);
}

}  // namespace

AppOptions parse_app_options(const std::string& app, const std::filesystem::path& default_out, int argc,
                             char* argv[]) {
  AppOptions o;
  o.out = default_out;
  bool have_deck = false;
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    const auto value = [&]() -> std::string {
      if (k + 1 >= argc) usage(app, a + " needs a value");
      return argv[++k];
    };
    if (a == "--deck") {
      o.deck = value();
      have_deck = true;
    } else if (a == "--out") {
      o.out = value();
    } else if (a == "--restart") {
      o.restart = value();
    } else if (a == "--quiet") {
      o.quiet = true;
    } else if (a == "--help" || a == "-h") {
      usage(app, "help");
    } else if (a.rfind("--kokkos", 0) == 0) {
      o.kokkos_args.push_back(a);  // Kokkos options, read by Kokkos::initialize
    } else {
      usage(app, "unknown argument " + a);
    }
  }
  if (!have_deck) usage(app, "--deck is required");
  return o;
}

std::string unknown_kokkos_argument(const AppOptions& opt, int argc, char* argv[]) {
  for (const auto& a : opt.kokkos_args)
    for (int k = 1; k < argc; ++k)
      if (a == argv[k]) return a;
  return "";
}

}  // namespace hullpoint::app
