#include <hullpoint/core/error.hpp>
#include <hullpoint/io/point_csv.hpp>

#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <system_error>

namespace hullpoint::io {

namespace {

enum class Column { x, y, z, boundary, nx, ny, nz };

struct ColumnName {
  const char* name;
  Column column;
};
constexpr ColumnName known_columns[] = {{"x", Column::x},   {"y", Column::y},   {"z", Column::z},
                                        {"boundary", Column::boundary},
                                        {"nx", Column::nx}, {"ny", Column::ny}, {"nz", Column::nz}};

std::string trim(const std::string& s) {
  const auto begin = s.find_first_not_of(" \t");
  if (begin == std::string::npos) return "";
  const auto end = s.find_last_not_of(" \t");
  return s.substr(begin, end - begin + 1);
}

std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  while (true) {
    const auto comma = line.find(',', start);
    fields.push_back(trim(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
    if (comma == std::string::npos) return fields;
    start = comma + 1;
  }
}

std::string at(const std::string& name, std::size_t line) { return name + ", line " + std::to_string(line); }

std::string at(const std::string& name, std::size_t line, std::size_t column, const std::string& header) {
  return at(name, line) + ", column " + std::to_string(column) + " (" + header + ")";
}

}  // namespace

PointTable parse_point_csv(std::istream& in, const std::string& name) {
  std::string text;
  std::size_t line_number = 0;
  auto next_line = [&](std::string& out) {
    while (std::getline(in, out)) {
      ++line_number;
      if (line_number == 1 && out.compare(0, 3, "\xEF\xBB\xBF") == 0) out.erase(0, 3);  // UTF-8 byte order mark
      if (!out.empty() && out.back() == '\r') out.pop_back();
      if (!trim(out).empty()) return true;
    }
    if (in.bad()) throw Error(name + ": read error after line " + std::to_string(line_number));
    return false;
  };

  if (!next_line(text)) throw Error(name + ": empty file; expected a header line such as x,y or x,y,z");
  const std::size_t header_line = line_number;
  const std::vector<std::string> headers = split_fields(text);
  std::vector<Column> columns;
  int position[7];
  for (int& p : position) p = -1;
  for (std::size_t c = 0; c < headers.size(); ++c) {
    const std::string& h = headers[c];
    const ColumnName* match = nullptr;
    for (const auto& k : known_columns)
      if (h == k.name) match = &k;
    if (h.empty()) throw Error(at(name, header_line) + ", column " + std::to_string(c + 1) + ": empty column name");
    if (!match)
      throw Error(at(name, header_line, c + 1, h) + ": unknown column; expected x, y, z, boundary, nx, ny, nz");
    int& p = position[static_cast<int>(match->column)];
    if (p >= 0) throw Error(at(name, header_line, c + 1, h) + ": column " + h + " appears twice");
    p = static_cast<int>(c);
    columns.push_back(match->column);
  }
  auto has = [&](Column c) { return position[static_cast<int>(c)] >= 0; };
  if (!has(Column::x) || !has(Column::y))
    throw Error(at(name, header_line) + ": the header needs columns x and y (and z for 3-D points), got \"" + text + "\"");
  PointTable table;
  table.dim = has(Column::z) ? 3 : 2;
  const bool normals = has(Column::nx) || has(Column::ny) || has(Column::nz);
  if (normals) {
    const char* need = table.dim == 3 ? "nx, ny and nz" : "nx and ny";
    if (!has(Column::nx) || !has(Column::ny) || (table.dim == 3) != has(Column::nz))
      throw Error(at(name, header_line) + ": normals of " + std::to_string(table.dim) + "-D points need columns " +
                  need + (table.dim == 2 && has(Column::nz) ? " (nz without z)" : ""));
  }

  std::vector<std::vector<double>> values(columns.size());
  while (next_line(text)) {
    const std::vector<std::string> fields = split_fields(text);
    if (fields.size() != columns.size())
      throw Error(at(name, line_number) + ": " + std::to_string(fields.size()) + " fields, expected " +
                  std::to_string(columns.size()) + " (one per header column)");
    for (std::size_t c = 0; c < fields.size(); ++c) {
      const std::string& f = fields[c];
      if (f.empty()) throw Error(at(name, line_number, c + 1, headers[c]) + ": empty field");
      errno = 0;
      char* end = nullptr;
      const double v = std::strtod(f.c_str(), &end);
      if (end == f.c_str() || end != f.c_str() + f.size())  // junk after the number, or an embedded NUL byte
        throw Error(at(name, line_number, c + 1, headers[c]) + ": \"" + f + "\" is not a number");
      if (!std::isfinite(v))
        throw Error(at(name, line_number, c + 1, headers[c]) + ": \"" + f + "\" is not a finite number");
      if (columns[c] == Column::boundary && v != 0.0 && v != 1.0)
        throw Error(at(name, line_number, c + 1, headers[c]) + ": \"" + f + "\" is not 0 or 1");
      values[c].push_back(v);
    }
    table.line.push_back(static_cast<int>(line_number > INT_MAX ? INT_MAX : line_number));
  }
  table.rows = table.line.size();
  if (table.rows == 0) throw Error(name + ": no data rows after the header on line " + std::to_string(header_line));
  if (table.rows > static_cast<std::size_t>(INT_MAX)) throw Error(name + ": more than 2^31 - 1 points");

  auto append = [&](std::vector<double>& out, Column c) {
    const auto& v = values[position[static_cast<int>(c)]];
    out.insert(out.end(), v.begin(), v.end());
  };
  append(table.x, Column::x);
  append(table.x, Column::y);
  if (table.dim == 3) append(table.x, Column::z);
  if (normals) {
    append(table.normals, Column::nx);
    append(table.normals, Column::ny);
    if (table.dim == 3) append(table.normals, Column::nz);
  }
  if (has(Column::boundary))
    for (double v : values[position[static_cast<int>(Column::boundary)]]) table.boundary.push_back(v != 0.0);
  return table;
}

PointTable read_point_csv(const std::filesystem::path& file) {
  const std::string name = file.string();
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) throw Error("cannot read " + name + ": it is a directory");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error("cannot open " + name + " for reading: " + std::strerror(errno));
  return parse_point_csv(in, name);
}

}  // namespace hullpoint::io
