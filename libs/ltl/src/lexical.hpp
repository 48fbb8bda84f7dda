#pragma once
// Lexical rules shared by the parser and the printer.
#include <string_view>

namespace ltlmp::ltl::detail {

inline bool is_ident_start(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}
inline bool is_ident_char(char c) {
  return is_ident_start(c) || (c >= '0' && c <= '9') || c == '.' || c == '@';
}
inline bool is_keyword(std::string_view s) {
  return s == "true" || s == "false" || s == "X" || s == "F" || s == "G" || s == "U" ||
         s == "R" || s == "W" || s == "M";
}

// An atom the printer may write without quotes: an identifier that is no
// keyword and does not start with F, G or X (which the lexer would split off
// as operators, as Spot does for "GFa").
inline bool is_plain_atom(std::string_view s) {
  if (s.empty() || !is_ident_start(s[0]) || is_keyword(s)) return false;
  if (s.size() > 1 && (s[0] == 'F' || s[0] == 'G' || s[0] == 'X')) return false;
  for (char c : s)
    if (!is_ident_char(c)) return false;
  return true;
}

}  // namespace ltlmp::ltl::detail
