#pragma once
// A check of a deck's text before toml++ reads it (private to hullpoint_io).
//
// toml++ 3.3.0, the distribution's, misbehaves on some malformed or unusual
// text instead of reporting it:
//  - a non-ASCII character where whitespace may stand (after a value or a
//    key, after a backslash and blanks in a multi-line string) reaches a
//    switch whose default is __builtin_unreachable(), undefined behaviour for
//    U+00A1..U+0499 and U+2D8E..U+3187 (upstream issues 190 and 295, fixed by
//    pull request 305 in later releases);
//  - a table header whose first character is no key character ("[.a]",
//    "[$a]") fails an assertion in debug builds, and is assumed away
//    (__builtin_assume) in release builds with clang.
// This finds the first such place so that the reader can report it instead.

#include <string>
#include <string_view>

namespace hullpoint::io::detail {

struct TextProblem {
  int line = 0;    // 1-based; 0: none found
  int column = 0;  // 1-based, in characters (a UTF-8 sequence counts once)
  std::string what;
};

// The first of: a non-ASCII character outside strings and comments (where
// TOML allows none), one right after a multi-line string's line-ending
// backslash and the blanks after it, a table header not starting with a key.
TextProblem first_unreadable_text(std::string_view text);

}  // namespace hullpoint::io::detail
