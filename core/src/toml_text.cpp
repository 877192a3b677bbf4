#include "toml_text.hpp"

#include <cstdio>

namespace hullpoint::io::detail {

namespace {

// Where the scanner is. TOML's four kinds of string and its comments end at
// their own delimiters; comments, basic and literal strings also at a line
// end (an unterminated string is then toml++'s to report).
enum class Context { plain, comment, basic, literal, multiline_basic, multiline_literal };

bool starts(std::string_view text, std::size_t k, std::string_view what) { return text.substr(k, what.size()) == what; }

bool blank(char ch) { return ch == ' ' || ch == '\t'; }

bool key_start(char ch) {
  return (ch >= 'A' && ch <= 'Z') || (ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9') || ch == '_' || ch == '-' ||
         ch == '"' || ch == '\'';
}

// The code point of the UTF-8 sequence at k; U+FFFD when it is malformed.
char32_t decode(std::string_view text, std::size_t k) {
  const auto b = static_cast<unsigned char>(text[k]);
  if (b < 0x80) return b;
  const int extra = b >= 0xF0 ? 3 : b >= 0xE0 ? 2 : b >= 0xC0 ? 1 : 0;
  char32_t c = extra == 3 ? b & 0x07u : extra == 2 ? b & 0x0Fu : b & 0x1Fu;
  if (extra == 0 || b >= 0xF8 || k + extra >= text.size()) return 0xFFFD;
  for (int e = 1; e <= extra; ++e) {
    const auto t = static_cast<unsigned char>(text[k + e]);
    if ((t & 0xC0u) != 0x80u) return 0xFFFD;
    c = (c << 6) | (t & 0x3Fu);
  }
  return c;
}

std::string code_point(char32_t c) {
  char buffer[24];
  if (c > 0x20 && c < 0x7F) std::snprintf(buffer, sizeof buffer, "U+%04X ('%c')", static_cast<unsigned>(c), static_cast<char>(c));
  else std::snprintf(buffer, sizeof buffer, "U+%04X", static_cast<unsigned>(c));
  return buffer;
}

// Walks the text a character at a time, keeping line and column.
struct Cursor {
  std::string_view text;
  std::size_t k = 0;
  int line = 1, column = 1;

  bool done() const { return k >= text.size(); }
  char at(std::size_t ahead = 0) const { return k + ahead < text.size() ? text[k + ahead] : '\0'; }
  void next() {
    if (text[k] == '\n') {
      ++line;
      column = 1;
      ++k;
      return;
    }
    ++k;
    while (k < text.size() && (static_cast<unsigned char>(text[k]) & 0xC0u) == 0x80u) ++k;  // the rest of a sequence
    ++column;
  }
  void skip(int n) {
    for (int i = 0; i < n && !done(); ++i) next();
  }
  TextProblem problem(const std::string& what) const { return {line, column, what}; }
  // Past the closing delimiter of a multi-line string if it stands here:
  // three quotes, and up to two more before them that belong to the string.
  bool close_multiline(char quote) {
    int run = 0;
    while (run < 5 && at(static_cast<std::size_t>(run)) == quote) ++run;
    if (run < 3) return false;
    skip(run);
    return true;
  }
};

}  // namespace

TextProblem first_unreadable_text(std::string_view text) {
  Cursor c{text};
  Context in = Context::plain;
  int depth = 0;             // unclosed [ and { of values: a [ at a line start inside one is no header
  bool line_start = true;    // only blanks so far on this line
  while (!c.done()) {
    const char ch = c.at();
    if (ch == '\n') {
      if (in == Context::comment || in == Context::basic || in == Context::literal) in = Context::plain;
      c.next();
      line_start = true;
      continue;
    }
    const bool first_on_line = line_start && !blank(ch);
    if (!blank(ch)) line_start = false;
    switch (in) {
      case Context::plain:
        if (static_cast<unsigned char>(ch) >= 0x80)
          return c.problem("the character " + code_point(decode(text, c.k)) +
                           " stands outside a string or comment, where TOML allows only ASCII");
        if (ch == '[' && first_on_line && depth == 0) {  // a table header, [name] or [[name]]
          c.skip(c.at(1) == '[' ? 2 : 1);
          while (blank(c.at())) c.next();
          if (c.at() != ']' && !key_start(c.at())) {  // "[]" toml++ reports itself
            const std::string found = c.done()                             ? "the end of the deck"
                                      : c.at() == '\n' || c.at() == '\r' ? "the end of the line"
                                                                         : code_point(decode(text, c.k));
            return c.problem("a table header must begin with a key (a letter, digit, _, - or a quote), not " + found);
          }
          continue;
        }
        if (ch == '#') in = Context::comment;
        else if (starts(text, c.k, "\"\"\"")) { in = Context::multiline_basic; c.skip(3); continue; }
        else if (starts(text, c.k, "'''")) { in = Context::multiline_literal; c.skip(3); continue; }
        else if (ch == '"') in = Context::basic;
        else if (ch == '\'') in = Context::literal;
        else if (ch == '[' || ch == '{') ++depth;
        else if ((ch == ']' || ch == '}') && depth > 0) --depth;
        break;
      case Context::comment: break;
      case Context::basic:
        if (ch == '\\' && c.at(1) != '\n') { c.skip(2); continue; }  // an escape: what it escapes is no delimiter
        if (ch == '"') in = Context::plain;
        break;
      case Context::multiline_basic:
        if (ch == '\\' && (blank(c.at(1)) || c.at(1) == '\n' || c.at(1) == '\r')) {
          // Perhaps a line-ending backslash: toml++ classifies the first
          // character after the blanks and line ends that follow it.
          c.next();
          while (blank(c.at()) || c.at() == '\n' || c.at() == '\r') c.next();
          if (!c.done() && static_cast<unsigned char>(c.at()) >= 0x80)
            return c.problem("the character " + code_point(decode(text, c.k)) +
                             " follows a line-ending backslash, which this build's TOML reader (toml++ 3.3) "
                             "cannot parse; put an ASCII character before it");
          continue;
        }
        if (ch == '\\') { c.skip(2); continue; }
        if (c.close_multiline('"')) {
          in = Context::plain;
          continue;
        }
        break;
      case Context::literal:
        if (ch == '\'') in = Context::plain;
        break;
      case Context::multiline_literal:
        if (c.close_multiline('\'')) {
          in = Context::plain;
          continue;
        }
        break;
    }
    c.next();
  }
  return {};
}

}  // namespace hullpoint::io::detail
