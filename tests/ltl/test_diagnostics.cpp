// Syntax errors: 1-based column of the offending token, what was expected,
// and a report with the formula and a caret under the problem.
#include <string>
#include <vector>

#include "helpers.hpp"

using namespace ltlmp::ltl;

namespace {

struct Bad {
  const char* text;
  std::size_t column;
  const char* says;  // a piece of the message
};

const std::vector<Bad>& bad_formulas() {
  static const std::vector<Bad> cases{
      {"", 1, "empty formula"},
      {"   ", 4, "empty formula"},
      {"a &", 4, "expected a formula after '&', found end of formula"},
      {"& a", 1, "found '&'"},
      {"(a", 1, "unbalanced '('"},
      {"a)", 2, "unbalanced ')'"},
      {"a U", 4, "expected a formula after 'U'"},
      {"F", 2, "expected a formula after 'F'"},
      {"X[", 2, "unexpected character '['"},
      {"X[!]", 5, "expected a formula after 'X[!]'"},
      {"a b", 3, "found proposition 'b'"},
      {"\"unterminated", 1, "unterminated quoted proposition"},
      {"a & \"open", 5, "missing closing '\"'"},
      {"a $ b", 3, "unexpected character '$'"},
      {"2", 1, "unexpected number '2'"},
      {"a & 42", 5, "unexpected number '42'"},
      {"()", 2, "empty parentheses"},
      {"a -> ", 6, "expected a formula after '->', found end of formula"},
      {"!", 2, "expected a formula after '!'"},
      {"a <-> <-> b", 7, "expected a formula after '<->', found '<->'"},
      {"a || | b", 6, "expected a formula after '||', found '|'"},
      {"a && && b", 6, "found '&&'"},
      {"a /\\ \\/ b", 6, "expected a formula after '/\\', found '\\/'"},
      {"\"\"", 1, "empty quoted proposition"},
      {"(a & b", 1, "expected ')'"},
      {"(a & b))", 8, "unbalanced ')'"},
      {"(a b)", 4, "expected ')' or a binary operator, found proposition 'b'"},
      {"F(a U)", 6, "expected a formula after 'U', found ')'"},
      {"a U U b", 5, "found 'U'"},
      {"G", 2, "after 'G'"},
      {"a & b |", 8, "after '|'"},
      {"a = b", 3, "unexpected character '='"},
      {"a < b", 3, "unexpected character '<'"},
      {"a - b", 3, "unexpected character '-'"},
      {"a ^ b", 3, "unexpected character '^'"},
      {"F(can@trash & F(snack@cus1)", 2, "unbalanced '('"},
      {"F(snack@cus1) & & F(snack@cus2)", 17, "found '&'"},
      {"a U b)", 6, "unbalanced ')'"},
      {"X[!", 2, "unexpected character '['"},
      {"<>", 3, "after '<>'"},
      {"[]", 3, "after '[]'"},
      {"a R", 4, "after 'R'"},
      {"a W !", 6, "after '!'"},
      {"M b", 1, "found 'M'"},
      {"true false", 6, "found 'false'"},
      {"a ∧ b", 3, "unexpected character '∧'"},
      {"#a", 1, "unexpected character '#'"},
      {"a @b", 3, "unexpected character '@'"},
  };
  return cases;
}

}  // namespace

TEST_CASE("malformed formulas: column and message", "[parse][diagnostics]") {
  REQUIRE(bad_formulas().size() >= 20);
  for (const Bad& c : bad_formulas()) {
    INFO("formula: [" << c.text << "]");
    ParseResult r = parse(c.text);
    REQUIRE(!r.ok());
    REQUIRE(!r);
    REQUIRE(r.diagnostics.size() >= 1);
    const Diagnostic& d = r.diagnostics.front();
    INFO("message: " << d.message);
    CHECK(d.column == c.column);
    CHECK(d.message.find(c.says) != std::string::npos);
    CHECK(d.length >= 1);
    CHECK(r.input == c.text);
    CHECK(r.error_line() == "column " + std::to_string(c.column) + ": " + d.message);
  }
}

TEST_CASE("error report shows the formula and a caret", "[parse][diagnostics]") {
  for (const Bad& c : bad_formulas()) {
    INFO("formula: [" << c.text << "]");
    ParseResult r = parse(c.text);
    REQUIRE(!r.ok());
    const std::string report = r.error_report();
    INFO("report:\n" << report);
    // Three lines: the message with its column, the formula, the caret.
    const auto nl1 = report.find('\n');
    REQUIRE(nl1 != std::string::npos);
    const auto nl2 = report.find('\n', nl1 + 1);
    REQUIRE(nl2 != std::string::npos);
    const std::string head = report.substr(0, nl1);
    const std::string shown = report.substr(nl1 + 1, nl2 - nl1 - 1);
    const std::string caret = report.substr(nl2 + 1);
    CHECK(head.find("column " + std::to_string(c.column)) != std::string::npos);
    CHECK(head.find(r.diagnostics.front().message) != std::string::npos);
    CHECK(shown == "  " + std::string(c.text));
    // The caret sits under the offending byte (the formula is indented by 2).
    REQUIRE(caret.size() >= c.column + 2);
    CHECK(caret.substr(0, c.column + 1) == std::string(c.column + 1, ' '));
    CHECK(caret[c.column + 1] == '^');
    CHECK(caret.find_first_not_of(" ^~") == std::string::npos);
    CHECK(caret.find('\n') == std::string::npos);
  }
}

TEST_CASE("error report underlines the whole token", "[parse][diagnostics]") {
  ParseResult r = parse("a <-> <-> b");
  REQUIRE(!r.ok());
  CHECK(r.diagnostics.front().length == 3);
  CHECK(r.error_report() ==
        "syntax error at column 7: expected a formula after '<->', found '<->'\n"
        "  a <-> <-> b\n"
        "        ^~~");
  ParseResult q = parse("a & 42");
  REQUIRE(!q.ok());
  CHECK(q.error_report().substr(q.error_report().rfind('\n') + 1) == "      ^~");
}

TEST_CASE("a good parse has no diagnostics", "[parse][diagnostics]") {
  ParseResult r = parse("F a");
  REQUIRE(r.ok());
  CHECK(r.diagnostics.empty());
  CHECK(r.error_report().empty());
  CHECK(r.error_line().empty());
}

TEST_CASE("no exception escapes for hostile input", "[parse][diagnostics]") {
  for (std::string s : {std::string(1, '\0'), std::string("a\0b", 3), std::string(5000, '('),
                        std::string(5000, '!'), std::string(100000, '['), std::string("\xff\xfe"), std::string("\"\\"),
                        std::string("a U"), std::string(3000, ')')}) {
    ParseResult r = parse(s);
    CHECK(!r.ok());
    CHECK(!r.error_report().empty());
  }
  // Deep but well-formed nesting parses.
  std::string deep = std::string(200, '(') + "a" + std::string(200, ')');
  CHECK(parse(deep).ok());
  CHECK(parse(std::string(300, '!') + "a").ok());
  CHECK(parse(std::string(300, 'X') + "a").ok());
}

TEST_CASE("too deep nesting is a diagnostic, not a stack overflow", "[parse][diagnostics]") {
  std::string fs;
  for (int i = 0; i < 100000; ++i) fs += "F(";
  for (const std::string& s :
       {std::string(100000, '('), std::string(100000, '(') + "a" + std::string(100000, ')'),
        std::string(200000, '!') + "a", fs + "a", std::string(1001, '(') + "a" + std::string(1001, ')')}) {
    ParseResult r = parse(s);
    REQUIRE(!r.ok());
    CHECK(r.diagnostics.front().message.find("nested too deeply") != std::string::npos);
    CHECK(r.diagnostics.front().column <= 2002);
  }
  std::string chain = "a";
  for (int i = 0; i < 3000; ++i) chain += " U a";
  CHECK(!parse(chain).ok());
  // Long flat chains of & and | are no nesting.
  std::string flat = "a0";
  for (int i = 1; i < 5000; ++i) flat += " & a" + std::to_string(i);
  ParseResult r = parse(flat);
  REQUIRE(r.ok());
  CHECK(r.formula->arity() == 5000);
  CHECK(parse(std::string(999, '(') + "a" + std::string(999, ')')).ok());
}

TEST_CASE("a long malformed formula is quoted as a window around the error", "[parse][diagnostics]") {
  // 5 MB of conjuncts with one stray operator in the middle.
  std::string text;
  while (text.size() < 5'000'000) text += "F(a) & ";
  const std::size_t bad = text.size();
  text += "& F(b) & ";
  while (text.size() < 10'000'000) text += "F(c) & ";
  text += "F(d)";
  const ParseResult r = parse(text);
  REQUIRE(!r.ok());
  const std::string report = r.error_report();
  INFO(report);
  CHECK(report.size() < 400);
  CHECK(report.find("column " + std::to_string(bad + 1)) != std::string::npos);
  // The caret still sits under the stray '&' of the window shown.
  const auto nl1 = report.find('\n'), nl2 = report.find('\n', nl1 + 1);
  const std::string shown = report.substr(nl1 + 1, nl2 - nl1 - 1);
  const std::string caret = report.substr(nl2 + 1);
  CHECK(shown.substr(0, 5) == "  ...");
  CHECK(shown.substr(shown.size() - 3) == "...");
  const auto at = caret.find('^');
  REQUIRE(at != std::string::npos);
  REQUIRE(at >= 2);
  CHECK(shown.substr(at - 2, 3) == "& &");
  // A huge proposition is quoted by its start and length, not whole.
  const ParseResult atom = parse("a " + std::string(2'000'000, 'p'));
  REQUIRE(!atom.ok());
  CHECK(atom.error_report().size() < 600);
  CHECK(atom.error_line().find("(2000000 characters)") != std::string::npos);
}

TEST_CASE("excerpt quotes short text whole and long text by its start", "[parse][diagnostics]") {
  CHECK(excerpt("F(a)") == "'F(a)'");
  CHECK(excerpt(std::string(100, 'x'), 10) == "'xxxxxxxxxx...' (100 characters)");
}
