#pragma once
// Shared helpers for the ltlmp::ltl tests.
#include <catch2/catch.hpp>
#include <string>
#include <string_view>

#include <ltlmp/ltl/formula.hpp>
#include <ltlmp/ltl/parse.hpp>

namespace ltlmp::ltl::test {

// Parses `text`, failing the test (with the report) when it does not parse.
inline Formula must_parse(std::string_view text) {
  ParseResult r = parse(text);
  INFO("formula: " << text << "\n" << r.error_report());
  REQUIRE(r.ok());
  return *r.formula;
}

inline Formula a() { return ap("a"); }
inline Formula b() { return ap("b"); }
inline Formula c() { return ap("c"); }
inline Formula d() { return ap("d"); }

}  // namespace ltlmp::ltl::test

// Catch2 prints formulas as their text.
namespace Catch {
template <>
struct StringMaker<ltlmp::ltl::Formula> {
  static std::string convert(ltlmp::ltl::Formula f) { return f.to_string(); }
};
}  // namespace Catch
