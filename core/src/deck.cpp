#include "toml_text.hpp"

#include <hullpoint/core/error.hpp>
#include <hullpoint/core/format_number.hpp>
#include <hullpoint/io/deck.hpp>

// toml++ is compiled header-only into this file alone (core/CMakeLists.txt).
#include <toml++/toml.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace hullpoint::io {

struct Deck::Impl {
  std::string name;
  toml::table root;
};

Deck::Deck(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Deck::Deck(Deck&&) noexcept = default;
Deck& Deck::operator=(Deck&&) noexcept = default;
Deck::~Deck() = default;

namespace {

std::string syntax_error(const std::string& name, const toml::parse_error& e) {
  const auto& at = e.source().begin;
  return "deck " + name + ": TOML syntax error at line " + std::to_string(at.line) + ", column " +
         std::to_string(at.column) + ": " + std::string(e.description());
}

std::vector<std::string> split(const std::string& key) {
  std::vector<std::string> parts;
  std::string part;
  for (char ch : key) {
    if (ch == '.') {
      parts.push_back(part);
      part.clear();
    } else {
      part += ch;
    }
  }
  parts.push_back(part);
  return parts;
}

const toml::node* find(const toml::table& root, const std::string& key) {
  const toml::node* node = &root;
  for (const auto& part : split(key)) {
    const auto* table = node->as_table();
    if (!table) return nullptr;
    node = table->get(part);
    if (!node) return nullptr;
  }
  return node;
}

const char* type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a float";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::date: return "a date";
    case toml::node_type::time: return "a time";
    case toml::node_type::date_time: return "a date-time";
    default: return "nothing";
  }
}

std::string value_text(const toml::node& n) {
  if (auto v = n.as_floating_point()) return format_number(v->get());
  if (auto v = n.as_integer()) return std::to_string(v->get());
  if (auto v = n.as_boolean()) return v->get() ? "true" : "false";
  if (auto v = n.as_string()) return "\"" + v->get() + "\"";
  if (n.is_table()) return "{...}";
  std::ostringstream s;
  if (auto a = n.as_array()) s << *a;
  else s << "(" << type_name(n) << ")";
  std::string text = s.str();
  if (text.size() > 60) text = text.substr(0, 57) + "...";
  return text;
}

// Every value (and empty table) of the deck, as dotted keys.
void collect(const toml::table& table, const std::string& prefix, std::vector<std::pair<std::string, const toml::node*>>& out) {
  for (auto&& [k, v] : table) {
    const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (const auto* sub = v.as_table()) {
      out.emplace_back(key, &v);  // the section itself
      collect(*sub, key, out);
    } else {
      out.emplace_back(key, &v);
    }
  }
}

// Parses text under the deck's name; a syntax error names line and column.
toml::table parse_text(const std::string& text, const std::string& name) {
  const auto bad = detail::first_unreadable_text(text);
  if (bad.line > 0)
    throw Error("deck " + name + ": TOML syntax error at line " + std::to_string(bad.line) + ", column " +
                std::to_string(bad.column) + ": " + bad.what);
  try {
    return toml::parse(text, name);
  } catch (const toml::parse_error& e) {
    throw Error(syntax_error(name, e));
  }
}

}  // namespace

Deck Deck::from_file(const std::filesystem::path& path) {
  auto impl = std::make_unique<Impl>();
  impl->name = path.string();
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("deck " + impl->name + ": cannot open for reading");
  std::ostringstream text;
  text << in.rdbuf();
  impl->root = parse_text(text.str(), impl->name);
  return Deck(std::move(impl));
}

Deck Deck::from_string(const std::string& text, const std::string& name) {
  auto impl = std::make_unique<Impl>();
  impl->name = name;
  impl->root = parse_text(text, name);
  return Deck(std::move(impl));
}

const std::string& Deck::name() const { return impl_->name; }

bool Deck::has(const std::string& key) const { return find(impl_->root, key) != nullptr; }

std::string Deck::describe_key(const std::string& key) {
  const auto dot = key.rfind('.');
  if (dot == std::string::npos) return key;
  return "[" + key.substr(0, dot) + "] " + key.substr(dot + 1);
}

std::string Deck::describe(const std::string& key) const {
  const auto* n = find(impl_->root, key);
  if (!n) return describe_key(key);
  return describe_key(key) + " = " + value_text(*n);
}

int Deck::line(const std::string& key) const {
  const auto* n = find(impl_->root, key);
  return n ? static_cast<int>(n->source().begin.line) : 0;
}

void Deck::fail(const std::string& key, const std::string& problem) const {
  throw Error("deck " + impl_->name + ": " + describe(key) + " " + problem);
}

namespace {

[[noreturn]] void missing(const Deck& deck, const std::string& key) {
  throw Error("deck " + deck.name() + ": missing required key " + Deck::describe_key(key));
}

}  // namespace

double Deck::number(const std::string& key) const {
  const auto* n = find(impl_->root, key);
  if (!n) missing(*this, key);
  if (auto v = n->as_floating_point()) return v->get();
  if (auto v = n->as_integer()) return static_cast<double>(v->get());
  fail(key, std::string("must be a number (it is ") + type_name(*n) + ")");
}

double Deck::number(const std::string& key, double fallback) const { return has(key) ? number(key) : fallback; }

std::int64_t Deck::integer(const std::string& key) const {
  const auto* n = find(impl_->root, key);
  if (!n) missing(*this, key);
  if (auto v = n->as_integer()) return v->get();
  fail(key, std::string("must be an integer (it is ") + type_name(*n) + ")");
}

std::int64_t Deck::integer(const std::string& key, std::int64_t fallback) const {
  return has(key) ? integer(key) : fallback;
}

std::string Deck::string(const std::string& key) const {
  const auto* n = find(impl_->root, key);
  if (!n) missing(*this, key);
  if (auto v = n->as_string()) return v->get();
  fail(key, std::string("must be a string (it is ") + type_name(*n) + ")");
}

std::string Deck::string(const std::string& key, const std::string& fallback) const {
  return has(key) ? string(key) : fallback;
}

bool Deck::boolean(const std::string& key) const {
  const auto* n = find(impl_->root, key);
  if (!n) missing(*this, key);
  if (auto v = n->as_boolean()) return v->get();
  fail(key, std::string("must be true or false (it is ") + type_name(*n) + ")");
}

bool Deck::boolean(const std::string& key, bool fallback) const { return has(key) ? boolean(key) : fallback; }

std::vector<double> Deck::numbers(const std::string& key) const {
  const auto* n = find(impl_->root, key);
  if (!n) missing(*this, key);
  const auto* a = n->as_array();
  if (!a) fail(key, std::string("must be an array of numbers (it is ") + type_name(*n) + ")");
  std::vector<double> out;
  for (std::size_t k = 0; k < a->size(); ++k) {
    const auto& e = *a->get(k);
    if (auto v = e.as_floating_point()) out.push_back(v->get());
    else if (auto w = e.as_integer()) out.push_back(static_cast<double>(w->get()));
    else fail(key, "must be an array of numbers (element " + std::to_string(k) + " is " + type_name(e) + ")");
  }
  return out;
}

std::vector<std::int64_t> Deck::integers(const std::string& key) const {
  const auto* n = find(impl_->root, key);
  if (!n) missing(*this, key);
  const auto* a = n->as_array();
  if (!a) fail(key, std::string("must be an array of integers (it is ") + type_name(*n) + ")");
  std::vector<std::int64_t> out;
  for (std::size_t k = 0; k < a->size(); ++k) {
    const auto& e = *a->get(k);
    if (auto v = e.as_integer()) out.push_back(v->get());
    else fail(key, "must be an array of integers (element " + std::to_string(k) + " is " + type_name(e) + ")");
  }
  return out;
}

void Deck::reject_unknown(const std::vector<std::string>& known) const {
  std::set<std::string> values(known.begin(), known.end());
  std::set<std::string> sections;
  std::map<std::string, std::vector<std::string>> keys_in;  // section -> its known keys, in the given order
  for (const auto& key : known) {
    const auto dot = key.rfind('.');
    const std::string section = dot == std::string::npos ? "" : key.substr(0, dot);
    keys_in[section].push_back(key.substr(dot == std::string::npos ? 0 : dot + 1));
    for (auto d = key.find('.'); d != std::string::npos; d = key.find('.', d + 1)) sections.insert(key.substr(0, d));
  }
  std::vector<std::pair<std::string, const toml::node*>> present;
  collect(impl_->root, "", present);
  for (const auto& [key, node] : present) {
    const bool is_section = node->is_table() && !values.count(key);
    if (is_section ? sections.count(key) : values.count(key)) continue;
    const std::string at = " (line " + std::to_string(node->source().begin.line) + ")";
    if (is_section) throw Error("deck " + impl_->name + ": unknown section [" + key + "]" + at);
    const auto dot = key.rfind('.');
    const std::string section = dot == std::string::npos ? "" : key.substr(0, dot);
    std::string list;
    for (const auto& k : keys_in[section]) list += (list.empty() ? "" : ", ") + k;
    const std::string where = section.empty() ? "at the top level" : "in [" + section + "]";
    throw Error("deck " + impl_->name + ": unknown key " + describe_key(key) + at + "; known keys " + where + ": " +
                (list.empty() ? "none" : list));
  }
}

namespace {

double checked_number(const Deck& deck, const std::string& key, const std::optional<double>& fallback) {
  if (!deck.has(key) && fallback) return *fallback;
  const double v = deck.number(key);
  if (!std::isfinite(v)) deck.fail(key, "must be finite");
  return v;
}

std::string text(double v) { return format_number(v); }

}  // namespace

double require_positive(const Deck& deck, const std::string& key, std::optional<double> fallback) {
  return require_greater(deck, key, 0.0, fallback);
}

double require_positive_in(const Deck& deck, const std::string& key, double unit) {
  const double v = require_positive(deck, key) * unit;
  if (!(v > 0.0) || !std::isfinite(v))
    deck.fail(key, "is out of range once converted to the code's units (times " + text(unit) + ")");
  return v;
}

double require_nonnegative(const Deck& deck, const std::string& key, std::optional<double> fallback) {
  return require_at_least(deck, key, 0.0, fallback);
}

double require_greater(const Deck& deck, const std::string& key, double bound, std::optional<double> fallback) {
  if (!deck.has(key) && fallback) return *fallback;
  const double v = checked_number(deck, key, fallback);
  if (!(v > bound)) deck.fail(key, "must be > " + text(bound));
  return v;
}

double require_at_least(const Deck& deck, const std::string& key, double bound, std::optional<double> fallback) {
  if (!deck.has(key) && fallback) return *fallback;
  const double v = checked_number(deck, key, fallback);
  if (!(v >= bound)) deck.fail(key, "must be >= " + text(bound));
  return v;
}

double require_in_range(const Deck& deck, const std::string& key, double lo, double hi, std::optional<double> fallback) {
  if (!deck.has(key) && fallback) return *fallback;
  const double v = checked_number(deck, key, fallback);
  if (!(v >= lo && v <= hi)) deck.fail(key, "must be in [" + text(lo) + ", " + text(hi) + "]");
  return v;
}

std::int64_t require_positive_integer(const Deck& deck, const std::string& key, std::optional<std::int64_t> fallback) {
  if (!deck.has(key) && fallback) return *fallback;
  const auto v = deck.integer(key);
  if (v <= 0) deck.fail(key, "must be a positive integer");
  return v;
}

std::int64_t require_nonnegative_integer(const Deck& deck, const std::string& key,
                                         std::optional<std::int64_t> fallback) {
  if (!deck.has(key) && fallback) return *fallback;
  const auto v = deck.integer(key);
  if (v < 0) deck.fail(key, "must be >= 0");
  return v;
}

std::string require_one_of(const Deck& deck, const std::string& key, const std::vector<std::string>& choices,
                           std::optional<std::string> fallback) {
  if (!deck.has(key) && fallback) return *fallback;
  const auto v = deck.string(key);
  for (const auto& c : choices)
    if (v == c) return v;
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "\"" : ", \"") + c + "\"";
  deck.fail(key, "must be one of " + list);
}

}  // namespace hullpoint::io
