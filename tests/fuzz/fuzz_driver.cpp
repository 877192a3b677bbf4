// Seeded randomized driver for the fuzz targets, linked in place of
// libFuzzer (g++ builds, CI): it calls the target's LLVMFuzzerTestOneInput on
//   1. each FILE given on the command line, as is (to replay a saved input;
//      then --runs defaults to 0);
//   2. each file of each --corpus DIR, as is, in name order;
//   3. --runs N generated inputs: mutations of the corpus files (bit flips,
//      byte edits, inserted tokens and numbers, deleted, duplicated and
//      swapped ranges and lines, splices) and random byte strings,
// all drawn from --seed S, so a run is reproducible. It prints one line,
//   fuzz_hull_2d: 100000 inputs, 0 failures, 31234 oracle-checked
// and exits 0 only when no check failed. A failing input is saved as
// <artifacts>/<target>-failure-<k>.bin, a crashing one as <target>-crash.bin.
//
//   fuzz_hull_2d --runs 1000000 --seed 7 [--max-len 4096] [--corpus DIR]... [--artifacts DIR] [FILE...]
// --only K runs only generated input K of the sequence (to reproduce one).

#include "fuzz_check.hpp"
#include "fuzz_counters.hpp"
#include "rng.hpp"

#include <algorithm>
#include <cctype>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <fcntl.h>
#include <unistd.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

using Bytes = std::vector<std::uint8_t>;
using hullpoint::fuzz::Rng;

struct Options {
  std::uint64_t runs = 1000;  // 0 by default when FILEs are given (a replay)
  bool runs_given = false;
  std::uint64_t seed = 1;
  std::size_t max_len = 4096;
  std::vector<std::string> corpus_dirs;
  std::string artifacts = ".";
  std::vector<std::string> files;
  std::string target = "fuzz";
  long long only = -1;  // run just this generated input (the others are generated and skipped)
};

// What the crash handler saves: the input being run.
const std::uint8_t* g_data = nullptr;
std::size_t g_size = 0;
char g_crash_path[4096] = {0};

extern "C" void on_fatal_signal(int sig) {
  const int fd = open(g_crash_path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd >= 0) {
    if (g_size > 0 && write(fd, g_data, g_size) < 0) {
    }
    close(fd);
  }
  const char msg[] = "fuzz driver: fatal signal; the input is saved as ";
  if (write(2, msg, sizeof msg - 1) < 0 || write(2, g_crash_path, std::strlen(g_crash_path)) < 0 ||
      write(2, "\n", 1) < 0) {
  }
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

[[noreturn]] void usage(const char* argv0, const std::string& problem) {
  std::fprintf(stderr,
               "%s: %s\nusage: %s [--runs N] [--seed S] [--max-len L] [--corpus DIR]... [--artifacts DIR] [--only K] [FILE...]\n",
               argv0, problem.c_str(), argv0);
  std::exit(2);
}

Options parse(int argc, char** argv) {
  Options o;
  o.target = std::filesystem::path(argv[0]).filename().string();
  auto number = [&](int& k) -> std::uint64_t {
    if (k + 1 >= argc) usage(argv[0], std::string(argv[k]) + " needs a value");
    char* end = nullptr;
    const unsigned long long v = std::strtoull(argv[++k], &end, 10);
    if (!end || *end != '\0' || end == argv[k]) usage(argv[0], std::string("not a number: ") + argv[k]);
    return v;
  };
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    if (a == "--runs") {
      o.runs = number(k);
      o.runs_given = true;
    }
    else if (a == "--seed") o.seed = number(k);
    else if (a == "--only") o.only = static_cast<long long>(number(k));
    else if (a == "--max-len") o.max_len = std::max<std::size_t>(1, static_cast<std::size_t>(number(k)));
    else if (a == "--corpus" || a == "--artifacts") {
      if (k + 1 >= argc) usage(argv[0], a + " needs a folder");
      if (a == "--corpus") o.corpus_dirs.emplace_back(argv[++k]);
      else o.artifacts = argv[++k];
    } else if (a == "--help" || a == "-h") usage(argv[0], "help");
    else if (a.size() > 1 && a[0] == '-') usage(argv[0], "unknown option " + a);
    else o.files.push_back(a);
  }
  if (!o.files.empty() && !o.runs_given) o.runs = 0;
  return o;
}

Bytes read_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) {
    std::fprintf(stderr, "fuzz driver: cannot read %s\n", p.string().c_str());
    std::exit(2);
  }
  return Bytes(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// Tokens worth inserting into text inputs (decks, CSV) and harmless in binary ones.
const char* const tokens[] = {
    "0",      "-1",      "1",     "2",      "1e308", "1e-308", "1e999", "-1e999", "nan",   "inf",  "-inf", "+nan",
    "0x1p3",  "1e-300",  "1e300", "4.9e-324", "1.5", "-0.0",  "9223372036854775807", "-9223372036854775808",
    "99999999999999999999", "true", "false", "\"\"", "\"rz\"", "\"3d\"", "\"spherical\"", "\"cylindrical\"",
    "[",      "]",       "[[",    "]]",     "{",     "}",      "=",     ",",      ".",     "#",    "\n",   "\r\n",
    " ",      "\t",      "\"",    "'",      "\\",    "x",      "y",     "z",      "nx",    "ny",   "nz",   "boundary",
    "x,y\n",  "x,y,z\n", "\xEF\xBB\xBF", "[mesh]\n", "[time]\n", "[gas]\n", "spacing = ", "gamma = ",
    "1979-05-27T07:32:00Z", "[a.b.c]", "a = { b = 1 }", "[1, 2, 3]", "\"\"\"", "'''"};
const char* const numbers[] = {"0",     "-1",    "1e308", "1e-308", "nan",  "inf",     "-inf", "1e300", "1e-300",
                               "1e999", "-0.0",  "2",     "0.5",    "1e-9", "4.9e-324", "1e6",  "1e12",  "3.0",
                               "9223372036854775807", "18446744073709551616", "0x10", "1_000"};

void insert_text(Bytes& v, std::size_t at, const char* t) {
  v.insert(v.begin() + static_cast<std::ptrdiff_t>(at), t, t + std::strlen(t));
}

// Line boundaries [begin, end) of v, newline included.
std::vector<std::pair<std::size_t, std::size_t>> lines_of(const Bytes& v) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  std::size_t b = 0;
  for (std::size_t k = 0; k < v.size(); ++k)
    if (v[k] == '\n') {
      out.emplace_back(b, k + 1);
      b = k + 1;
    }
  if (b < v.size()) out.emplace_back(b, v.size());
  return out;
}

void mutate_once(Bytes& v, Rng& r, const std::vector<Bytes>& corpus) {
  auto pos = [&](bool end_ok) {
    const std::size_t n = v.size() + (end_ok ? 1 : 0);
    return n == 0 ? std::size_t(0) : static_cast<std::size_t>(r.next() % n);
  };
  switch (r.below(11)) {
    case 0:  // flip a bit
      if (!v.empty()) v[pos(false)] ^= static_cast<std::uint8_t>(1u << r.below(8));
      break;
    case 1:  // a random byte
      if (!v.empty()) v[pos(false)] = static_cast<std::uint8_t>(r.next());
      break;
    case 2: {  // insert random bytes
      const std::size_t at = pos(true);
      const int n = r.between(1, 8);
      for (int k = 0; k < n; ++k) v.insert(v.begin() + static_cast<std::ptrdiff_t>(at), static_cast<std::uint8_t>(r.next()));
      break;
    }
    case 3: {  // erase a range
      if (v.empty()) break;
      const std::size_t at = pos(false), n = std::min<std::size_t>(v.size() - at, static_cast<std::size_t>(r.between(1, 16)));
      v.erase(v.begin() + static_cast<std::ptrdiff_t>(at), v.begin() + static_cast<std::ptrdiff_t>(at + n));
      break;
    }
    case 4: {  // duplicate a range
      if (v.empty()) break;
      const std::size_t at = pos(false), n = std::min<std::size_t>(v.size() - at, static_cast<std::size_t>(r.between(1, 32)));
      const Bytes piece(v.begin() + static_cast<std::ptrdiff_t>(at), v.begin() + static_cast<std::ptrdiff_t>(at + n));
      const std::size_t to = pos(true);
      v.insert(v.begin() + static_cast<std::ptrdiff_t>(to), piece.begin(), piece.end());
      break;
    }
    case 5: {  // splice: our head, another entry's tail
      if (corpus.empty()) break;
      const Bytes& o = corpus[static_cast<std::size_t>(r.below(static_cast<int>(corpus.size())))];
      const std::size_t cut = pos(true), from = o.empty() ? 0 : static_cast<std::size_t>(r.next() % o.size());
      v.resize(cut);
      v.insert(v.end(), o.begin() + static_cast<std::ptrdiff_t>(from), o.end());
      break;
    }
    case 6:  // insert a token
      insert_text(v, pos(true), tokens[r.below(static_cast<int>(sizeof tokens / sizeof tokens[0]))]);
      break;
    case 7: {  // replace a number with an interesting one
      std::vector<std::size_t> starts;
      for (std::size_t k = 0; k < v.size(); ++k)
        if (std::isdigit(v[k]) && (k == 0 || (!std::isdigit(v[k - 1]) && v[k - 1] != '.')))
          starts.push_back(k);
      if (starts.empty()) break;
      const std::size_t b = starts[static_cast<std::size_t>(r.below(static_cast<int>(starts.size())))];
      std::size_t e = b;
      while (e < v.size() && (std::isdigit(v[e]) || v[e] == '.' || v[e] == 'e' || v[e] == 'E' || v[e] == '-' || v[e] == '+')) ++e;
      v.erase(v.begin() + static_cast<std::ptrdiff_t>(b), v.begin() + static_cast<std::ptrdiff_t>(e));
      insert_text(v, b, numbers[r.below(static_cast<int>(sizeof numbers / sizeof numbers[0]))]);
      break;
    }
    case 8: {  // delete a line
      const auto L = lines_of(v);
      if (L.empty()) break;
      const auto l = L[static_cast<std::size_t>(r.below(static_cast<int>(L.size())))];
      v.erase(v.begin() + static_cast<std::ptrdiff_t>(l.first), v.begin() + static_cast<std::ptrdiff_t>(l.second));
      break;
    }
    case 9: {  // duplicate a line elsewhere
      const auto L = lines_of(v);
      if (L.empty()) break;
      const auto l = L[static_cast<std::size_t>(r.below(static_cast<int>(L.size())))];
      const Bytes piece(v.begin() + static_cast<std::ptrdiff_t>(l.first), v.begin() + static_cast<std::ptrdiff_t>(l.second));
      const auto to = L[static_cast<std::size_t>(r.below(static_cast<int>(L.size())))].first;
      v.insert(v.begin() + static_cast<std::ptrdiff_t>(to), piece.begin(), piece.end());
      break;
    }
    default: {  // swap two lines
      const auto L = lines_of(v);
      if (L.size() < 2) break;
      const int a = r.below(static_cast<int>(L.size())), b = r.below(static_cast<int>(L.size()));
      if (a == b) break;
      const auto lo = L[static_cast<std::size_t>(std::min(a, b))], hi = L[static_cast<std::size_t>(std::max(a, b))];
      Bytes out(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(lo.first));
      out.insert(out.end(), v.begin() + static_cast<std::ptrdiff_t>(hi.first), v.begin() + static_cast<std::ptrdiff_t>(hi.second));
      out.insert(out.end(), v.begin() + static_cast<std::ptrdiff_t>(lo.second), v.begin() + static_cast<std::ptrdiff_t>(hi.first));
      out.insert(out.end(), v.begin() + static_cast<std::ptrdiff_t>(lo.first), v.begin() + static_cast<std::ptrdiff_t>(lo.second));
      out.insert(out.end(), v.begin() + static_cast<std::ptrdiff_t>(hi.second), v.end());
      v.swap(out);
      break;
    }
  }
}

Bytes generate(Rng& r, const Options& o, const std::vector<Bytes>& corpus) {
  Bytes v;
  if (!corpus.empty() && r.chance(0.75)) {
    v = corpus[static_cast<std::size_t>(r.below(static_cast<int>(corpus.size())))];
    const int n = 1 << r.below(4);  // 1, 2, 4 or 8 stacked mutations
    for (int k = 0; k < n; ++k) mutate_once(v, r, corpus);
  } else {
    const double u = r.uniform();
    const std::size_t cap = u < 0.5 ? 16 : u < 0.8 ? 256 : o.max_len;
    v.resize(static_cast<std::size_t>(r.next() % (std::min(cap, o.max_len) + 1)));
    for (auto& b : v) b = static_cast<std::uint8_t>(r.next());
  }
  if (v.size() > o.max_len) v.resize(o.max_len);
  return v;
}

struct Runner {
  const Options& o;
  int saved = 0;

  void save(const Bytes& v, const std::string& why, bool keep) {
    if (!keep || saved >= 10) {
      std::fprintf(stderr, "fuzz driver: %s\n", why.c_str());
      return;
    }
    const std::string path = o.artifacts + "/" + o.target + "-failure-" + std::to_string(saved++) + ".bin";
    std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size()));
    std::fprintf(stderr, "fuzz driver: %s; the input is saved as %s\n", why.c_str(), path.c_str());
  }

  // keep: save a failing input (not for a replayed file, which exists already).
  void run(const Bytes& v, const std::string& label, bool keep = true) {
    g_data = v.data();
    g_size = v.size();
    try {
      LLVMFuzzerTestOneInput(v.data(), v.size());
    } catch (const hullpoint::fuzz::CheckFailed&) {
      save(v, "check failed on " + label, keep);
    } catch (const std::exception& e) {
      hullpoint::fuzz::counters().failures += 1;
      save(v, "uncaught exception on " + label + ": " + e.what(), keep);
    } catch (...) {
      hullpoint::fuzz::counters().failures += 1;
      save(v, "uncaught non-standard exception on " + label, keep);
    }
    g_data = nullptr;
    g_size = 0;
  }
};

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse(argc, argv);
  hullpoint::fuzz::on_failure() = hullpoint::fuzz::OnFailure::raise;
  std::snprintf(g_crash_path, sizeof g_crash_path, "%s/%s-crash.bin", o.artifacts.c_str(), o.target.c_str());
  for (int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT}) std::signal(sig, on_fatal_signal);

  Runner runner{o};
  for (const auto& f : o.files) runner.run(read_file(f), f, false);
  std::vector<Bytes> corpus;
  for (const auto& d : o.corpus_dirs) {
    std::vector<std::filesystem::path> paths;
    std::error_code ec;
    if (!std::filesystem::is_directory(d, ec)) usage(argv[0], "--corpus " + d + " is not a folder");
    for (const auto& e : std::filesystem::directory_iterator(d))
      if (e.is_regular_file()) paths.push_back(e.path());
    std::sort(paths.begin(), paths.end());
    for (const auto& p : paths) {
      corpus.push_back(read_file(p));
      runner.run(corpus.back(), p.string());
    }
  }
  Rng rng(o.seed);
  for (std::uint64_t k = 0; k < o.runs; ++k) {
    const Bytes v = generate(rng, o, corpus);
    if (o.only >= 0 && static_cast<long long>(k) != o.only) continue;
    runner.run(v, "input " + std::to_string(k) + " of seed " + std::to_string(o.seed));
  }
  const auto& c = hullpoint::fuzz::counters();
  std::printf("%s\n", c.summary(o.target).c_str());
  std::fflush(stdout);
  return c.failures == 0 ? 0 : 1;
}
