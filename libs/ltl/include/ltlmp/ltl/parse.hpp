#pragma once
// Parser for the Spot-compatible LTL syntax of docs/ltl.md (contracts §1).
// Bad input never throws: the result carries diagnostics.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <ltlmp/ltl/formula.hpp>

namespace ltlmp::ltl {

struct Diagnostic {
  std::size_t column = 0;     // 1-based column of the offending token
  std::size_t length = 1;     // characters the caret line underlines
  std::string message;        // "expected ..., found ..."
};

struct ParseResult {
  std::optional<Formula> formula;
  std::vector<Diagnostic> diagnostics;
  std::string input;

  bool ok() const noexcept { return formula.has_value(); }
  explicit operator bool() const noexcept { return ok(); }
  // Multi-line report: "column N: message", the formula, and a caret line.
  std::string error_report() const;
  // One line: "column N: message".
  std::string error_line() const;
};

ParseResult parse(std::string_view text);

// `text` quoted for a message: whole when at most max_chars long, else its
// first max_chars characters, "...", and the length ("'F(a & ...' (5242880
// characters)"): a generated formula of megabytes is never echoed whole.
std::string excerpt(std::string_view text, std::size_t max_chars = 80);

}  // namespace ltlmp::ltl
