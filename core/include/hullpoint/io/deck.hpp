#pragma once
// Input decks: TOML files read with toml++ (kept private to hullpoint::io)
// and checked key by key before a run writes anything. Keys are dotted
// paths, "gas.gamma" for `gamma` in section [gas]; every failure throws
// hullpoint::Error with a message naming the deck and the key, e.g.
//   deck noh-rz.toml: [gas] gamma = 0.9 must be > 1
//   deck noh-rz.toml: missing required key [gas] gamma
//   deck noh-rz.toml: [gas] gamma = "fast" must be a number (it is a string)
//   deck noh-rz.toml: unknown key [gas] gama (line 7); known keys in [gas]: gamma, rho0, inflow_speed

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace hullpoint::io {

class Deck {
 public:
  // Throws on an unreadable file or a TOML syntax error (with line and column).
  static Deck from_file(const std::filesystem::path& path);
  // `name` stands for the file in messages.
  static Deck from_string(const std::string& text, const std::string& name = "<string>");

  Deck(Deck&&) noexcept;
  Deck& operator=(Deck&&) noexcept;
  ~Deck();

  const std::string& name() const;
  bool has(const std::string& key) const;

  // Typed values. Without a fallback the key is required; with one, a
  // missing key gives the fallback, a present key of the wrong type throws.
  double number(const std::string& key) const;  // integer or float
  double number(const std::string& key, double fallback) const;
  std::int64_t integer(const std::string& key) const;
  std::int64_t integer(const std::string& key, std::int64_t fallback) const;
  std::string string(const std::string& key) const;
  std::string string(const std::string& key, const std::string& fallback) const;
  bool boolean(const std::string& key) const;
  bool boolean(const std::string& key, bool fallback) const;
  std::vector<double> numbers(const std::string& key) const;  // array of numbers
  std::vector<std::int64_t> integers(const std::string& key) const;

  // Throws on the first key or section of the deck that is not one of
  // `known` (dotted names of values; a section is known when some key lies
  // in it). Call it first, so a misspelt key is reported as such.
  void reject_unknown(const std::vector<std::string>& known) const;

  // "[gas] gamma" for "gas.gamma", "title" for "title".
  static std::string describe_key(const std::string& key);
  // "[gas] gamma = 0.9": the key and its value as the deck has it.
  std::string describe(const std::string& key) const;
  // 1-based line of the key's value in the deck, 0 if unknown.
  int line(const std::string& key) const;
  // Throws "deck NAME: [gas] gamma = 0.9 <problem>".
  [[noreturn]] void fail(const std::string& key, const std::string& problem) const;

 private:
  struct Impl;
  explicit Deck(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// Validation helpers: read a number (or integer, or string) and check it.
// A fallback makes the key optional; the fallback is not checked.
double require_positive(const Deck& deck, const std::string& key, std::optional<double> fallback = std::nullopt);
double require_nonnegative(const Deck& deck, const std::string& key, std::optional<double> fallback = std::nullopt);
// A required positive value times `unit` (the deck's unit in the code's):
// the product must stay positive and finite, where a subnormal value times a
// small unit would round to 0.
double require_positive_in(const Deck& deck, const std::string& key, double unit);
double require_greater(const Deck& deck, const std::string& key, double bound,
                       std::optional<double> fallback = std::nullopt);  // > bound
double require_at_least(const Deck& deck, const std::string& key, double bound,
                        std::optional<double> fallback = std::nullopt);  // >= bound
double require_in_range(const Deck& deck, const std::string& key, double lo, double hi,
                        std::optional<double> fallback = std::nullopt);  // lo <= v <= hi
std::int64_t require_positive_integer(const Deck& deck, const std::string& key,
                                      std::optional<std::int64_t> fallback = std::nullopt);
std::int64_t require_nonnegative_integer(const Deck& deck, const std::string& key,
                                         std::optional<std::int64_t> fallback = std::nullopt);
std::string require_one_of(const Deck& deck, const std::string& key, const std::vector<std::string>& choices,
                           std::optional<std::string> fallback = std::nullopt);

}  // namespace hullpoint::io
