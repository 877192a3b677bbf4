#include "app_options.hpp"

#include <cstdio>
#include <cstdlib>

namespace hullpoint::app {

namespace {

void print_usage(std::FILE* to, const std::string& app) {
  std::fprintf(to, "usage: %s --deck FILE [--out DIR] [--restart FILE] [--quiet]\n", app.c_str());
}

[[noreturn]] void usage(const std::string& app, const std::string& problem) {
  std::fprintf(stderr, "%s: %s\n", app.c_str(), problem.c_str());
  print_usage(stderr, app);
  std::exit(exit_bad_input);
}

[[noreturn]] void help(const std::string& app, const std::filesystem::path& default_out) {
  print_usage(stdout, app);
  std::printf("  --deck FILE     the input deck (TOML); the whole deck is checked before anything is written\n"
              "  --out DIR       output folder (default %s)\n"
              "  --restart FILE  resume from a restart file an earlier run of this deck wrote\n"
              "  --quiet         no progress lines\n"
              "  --kokkos-help   Kokkos's own options (threads, devices), which the app passes on\n",
              default_out.c_str());
  std::exit(0);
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
      help(app, default_out);
    } else if (a.rfind("--kokkos", 0) == 0) {
      o.kokkos_args.push_back(a);  // Kokkos options, read by Kokkos::initialize
      if (a == "--kokkos-help") o.kokkos_help = true;
    } else {
      usage(app, "unknown argument " + a);
    }
  }
  if (!have_deck && !o.kokkos_help) usage(app, "--deck is required");
  return o;
}

std::string unknown_kokkos_argument(const AppOptions& opt, int argc, char* argv[]) {
  for (const auto& a : opt.kokkos_args)
    for (int k = 1; k < argc; ++k)
      if (a == argv[k]) return a;
  return "";
}

}  // namespace hullpoint::app
