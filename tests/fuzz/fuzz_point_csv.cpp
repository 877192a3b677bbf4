// Fuzz target: bytes through the point CSV reader of hullpoint-neighbors
// (hullpoint::io::parse_point_csv, point_csv.hpp). An input whose first byte
// is below 0x80 is the CSV text itself; otherwise the rest of the input
// builds a CSV from the documented grammar with random damage (columns in any
// order, unknown, repeated or missing ones, a byte order mark, blanks, CRLF,
// blank lines, short and long rows, numbers in every spelling strtod knows,
// NaN, Inf, overflow, junk). The reader must succeed or throw a
// hullpoint::Error naming the input, and agree with the reference reader
// below, written from the header's description alone: accept exactly the
// same texts and return the same table, bit for bit.
#include "byte_reader.hpp"
#include "fuzz_check.hpp"
#include "fuzz_counters.hpp"

#include <hullpoint/core/error.hpp>
#include <hullpoint/io/point_csv.hpp>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <optional>
#include <sstream>
#include <string>
#include <typeinfo>
#include <vector>

namespace {

using hullpoint::fuzz::ByteReader;
using hullpoint::fuzz::count;
using hullpoint::io::PointTable;

// --- the reference reader --------------------------------------------------------

std::string trim(const std::string& s) {
  std::size_t b = 0, e = s.size();
  while (b < e && (s[b] == ' ' || s[b] == '\t')) ++b;
  while (e > b && (s[e - 1] == ' ' || s[e - 1] == '\t')) --e;
  return s.substr(b, e - b);
}

std::vector<std::string> fields_of(const std::string& line) {
  std::vector<std::string> out(1);
  for (char ch : line) {
    if (ch == ',') out.emplace_back();
    else out.back() += ch;
  }
  for (auto& f : out) f = trim(f);
  return out;
}

// A whole field that strtod reads completely, as a finite number.
std::optional<double> number(const std::string& f) {
  if (f.empty()) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(f.c_str(), &end);
  if (end != f.c_str() + f.size()) return std::nullopt;  // junk after the number, or an embedded NUL
  if (!std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<PointTable> reference(const std::string& text) {
  std::vector<std::string> lines;
  std::vector<int> numbers;
  {
    std::size_t start = 0;
    int n = 0;
    while (start < text.size()) {
      std::size_t nl = text.find('\n', start);
      std::string l = text.substr(start, nl == std::string::npos ? std::string::npos : nl - start);
      start = nl == std::string::npos ? text.size() : nl + 1;
      ++n;
      if (n == 1 && l.compare(0, 3, "\xEF\xBB\xBF") == 0) l.erase(0, 3);
      if (!l.empty() && l.back() == '\r') l.pop_back();
      if (trim(l).empty()) continue;
      lines.push_back(l);
      numbers.push_back(n);
    }
  }
  if (lines.empty()) return std::nullopt;
  static const char* const known[] = {"x", "y", "z", "boundary", "nx", "ny", "nz"};
  const auto header = fields_of(lines[0]);
  int position[7] = {-1, -1, -1, -1, -1, -1, -1};
  for (std::size_t c = 0; c < header.size(); ++c) {
    int k = -1;
    for (int q = 0; q < 7; ++q)
      if (header[c] == known[q]) k = q;
    if (k < 0 || position[k] >= 0) return std::nullopt;
    position[k] = static_cast<int>(c);
  }
  if (position[0] < 0 || position[1] < 0) return std::nullopt;
  PointTable t;
  t.dim = position[2] >= 0 ? 3 : 2;
  const bool normals = position[4] >= 0 || position[5] >= 0 || position[6] >= 0;
  if (normals && (position[4] < 0 || position[5] < 0 || (position[6] >= 0) != (t.dim == 3))) return std::nullopt;
  std::vector<std::vector<double>> values(header.size());
  for (std::size_t r = 1; r < lines.size(); ++r) {
    const auto f = fields_of(lines[r]);
    if (f.size() != header.size()) return std::nullopt;
    for (std::size_t c = 0; c < f.size(); ++c) {
      const auto v = number(f[c]);
      if (!v) return std::nullopt;
      if (static_cast<int>(c) == position[3] && *v != 0.0 && *v != 1.0) return std::nullopt;
      values[c].push_back(*v);
    }
    t.line.push_back(numbers[r]);
  }
  t.rows = t.line.size();
  if (t.rows == 0) return std::nullopt;
  auto put = [&](std::vector<double>& out, int k) {
    const auto& v = values[static_cast<std::size_t>(position[k])];
    out.insert(out.end(), v.begin(), v.end());
  };
  put(t.x, 0);
  put(t.x, 1);
  if (t.dim == 3) put(t.x, 2);
  if (normals) {
    put(t.normals, 4);
    put(t.normals, 5);
    if (t.dim == 3) put(t.normals, 6);
  }
  if (position[3] >= 0)
    for (double v : values[static_cast<std::size_t>(position[3])]) t.boundary.push_back(v != 0.0);
  return t;
}

// --- structured inputs ---------------------------------------------------------------

std::string field_text(ByteReader& in) {
  static const char* const odd[] = {"",     "nan",   "inf",   "-inf",  "1e400", "-1e400", "1e-400", "0x1p-3",
                                    "0x",   "1e",    "-",     "+",     ".",     ".5",     "5.",     "+1",
                                    "1.2.3", "1,5",  "1 2",   "\t2\t", " 3 ",   "0",      "1",      "2",
                                    "-0",   "1e308", "4.9e-324", "infinity", "nan(1)", "x", "1\r", "1d0",
                                    "1e+5", "1E5",   "0.0",   "00001", "1_0",  ("\xC2\xA0" "1")};
  const int n = static_cast<int>(sizeof odd / sizeof odd[0]);
  char buf[64];
  switch (in.pick(4)) {
    case 0: return odd[in.pick(n)];
    case 1:
      std::snprintf(buf, sizeof buf, "%.17g", in.rng().uniform(-1e3, 1e3));
      return buf;
    case 2:
      std::snprintf(buf, sizeof buf, "%a", (in.flag() ? -1.0 : 1.0) * in.rng().log_uniform(-300.0, 300.0));
      return buf;
    default:
      std::snprintf(buf, sizeof buf, in.flag() ? "%g" : "%.3e", in.rng().normal());
      return buf;
  }
}

std::string generated_csv(ByteReader& in) {
  std::vector<std::string> cols = {"x", "y"};
  if (in.flag()) cols.push_back("z");
  if (in.flag()) cols.push_back("boundary");
  if (in.chance(96)) {
    cols.push_back("nx");
    cols.push_back("ny");
    if (cols[2] == "z" || in.chance(32)) cols.push_back("nz");
  }
  if (in.chance(24)) cols.erase(cols.begin() + in.pick(static_cast<int>(cols.size())));  // a missing column
  if (in.chance(24)) cols.push_back(in.flag() ? "w" : cols[0]);                           // unknown or repeated
  if (in.chance(16)) cols.push_back("");
  for (std::size_t k = cols.size(); k > 1; --k) std::swap(cols[k - 1], cols[static_cast<std::size_t>(in.pick(static_cast<int>(k)))]);
  const char* eol = in.chance(48) ? "\r\n" : "\n";
  std::string s = in.chance(24) ? "\xEF\xBB\xBF" : "";
  for (std::size_t c = 0; c < cols.size(); ++c) s += (c ? "," : "") + std::string(in.chance(32) ? " " : "") + cols[c];
  s += eol;
  const int rows = in.pick(12);
  for (int r = 0; r < rows; ++r) {
    if (in.chance(16)) s += in.flag() ? eol : std::string("  \t") + eol;  // blank lines
    int n = static_cast<int>(cols.size());
    if (in.chance(16)) n += in.flag() ? 1 : -1;
    for (int c = 0; c < n; ++c) {
      std::string f;
      const bool boundary = c < static_cast<int>(cols.size()) && cols[static_cast<std::size_t>(c)] == "boundary";
      if (boundary && !in.chance(32)) f = in.flag() ? "1" : "0";
      else f = in.chance(8) ? field_text(in) : [&] {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.17g", in.rng().uniform(-10.0, 10.0));
        return std::string(buf);
      }();
      s += (c ? "," : "") + f;
    }
    if (r + 1 < rows || in.flag()) s += eol;
  }
  if (in.chance(8)) s.insert(static_cast<std::size_t>(in.pick(static_cast<int>(s.size()) + 1)), 1, '\0');
  return s;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  hullpoint::fuzz::summary_at_exit();
  hullpoint::fuzz::note_input("fuzz_point_csv");
  std::string text;
  if (size > 0 && data[0] >= 0x80) {
    ByteReader in(data + 1, size - 1);
    text = generated_csv(in);
    count("generated");
  } else {
    text.assign(reinterpret_cast<const char*>(data), size);
  }
  std::optional<PointTable> got;
  std::string error;
  bool other = false;
  try {
    std::istringstream in(text);
    got = hullpoint::io::parse_point_csv(in, "fuzz.csv");
  } catch (const hullpoint::Error& e) {
    error = e.what();
  } catch (const std::exception& e) {
    other = true;
    error = std::string(typeid(e).name()) + ": " + e.what();
  } catch (...) {
    other = true;
    error = "a non-standard exception";
  }
  auto quoted = [&] {
    std::string q;
    for (unsigned char ch : text.substr(0, 400)) {
      char buf[8];
      if (ch >= 32 && ch < 127 && ch != '\\') q += static_cast<char>(ch);
      else {
        std::snprintf(buf, sizeof buf, "\\x%02X", ch);
        q += buf;
      }
    }
    return "input \"" + q + (text.size() > 400 ? "...\"" : "\"");
  };
  HULLPOINT_FUZZ_CHECK(!other, "parse_point_csv threw something other than hullpoint::Error: " << error << "; "
                                                                                               << quoted());
  const std::optional<PointTable> ref = reference(text);
  if (!got) {
    HULLPOINT_FUZZ_CHECK(error.rfind("hullpoint: fuzz.csv", 0) == 0,
                         "the message does not start with the input's name: " << error << "; " << quoted());
    HULLPOINT_FUZZ_CHECK(!ref, "rejected what the grammar accepts (" << error << "); " << quoted());
    count("rejected");
    return 0;
  }
  HULLPOINT_FUZZ_CHECK(ref.has_value(), "accepted what the grammar rejects; " << quoted());
  const PointTable& t = *got;
  HULLPOINT_FUZZ_CHECK((t.dim == 2 || t.dim == 3) && t.rows >= 1 && t.x.size() == t.rows * t.dim &&
                           t.line.size() == t.rows &&
                           (t.boundary.empty() || t.boundary.size() == t.rows) &&
                           (t.normals.empty() || t.normals.size() == t.rows * t.dim),
                       "inconsistent table shape; " << quoted());
  for (double v : t.x) HULLPOINT_FUZZ_CHECK(std::isfinite(v), "a non-finite coordinate; " << quoted());
  for (double v : t.normals) HULLPOINT_FUZZ_CHECK(std::isfinite(v), "a non-finite normal; " << quoted());
  for (int b : t.boundary) HULLPOINT_FUZZ_CHECK(b == 0 || b == 1, "boundary " << b << "; " << quoted());
  HULLPOINT_FUZZ_CHECK(t.dim == ref->dim && t.rows == ref->rows && same_bits(t.x, ref->x) &&
                           same_bits(t.normals, ref->normals) && t.boundary == ref->boundary && t.line == ref->line,
                       "the table differs from the reference reader's; " << quoted());
  count("accepted");
  return 0;
}
