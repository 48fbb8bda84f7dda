#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>

#include <ltlmp/ltl/parse.hpp>
#include <ltlmp/ltl/task_file.hpp>

using namespace ltlmp;

TEST_CASE("task files: comments skipped, lines joined", "[task_file]") {
  auto phi4 = ltl::read_task_file(LTLMP_SOURCE_DIR "/data/tasks/phi4.ltl");
  REQUIRE(phi4);
  CHECK(phi4.formula->find('#') == std::string::npos);
  CHECK(ltl::parse(*phi4.formula).ok());

  const std::string path = LTLMP_BINARY_DIR "/two_lines.ltl";
  {
    std::ofstream out(path);
    out << "# a comment\n  F a &\n\n   # another\nF b\n";
  }
  auto two = ltl::read_task_file(path);
  REQUIRE(two);
  CHECK(*ltl::parse(*two.formula).formula == *ltl::parse("F a & F b").formula);
  {
    std::ofstream out(path);
    out << "# only a comment\n";
  }
  auto empty = ltl::read_task_file(path);
  CHECK_FALSE(empty);
  CHECK(empty.error.find("holds no formula") != std::string::npos);
  std::remove(path.c_str());

  auto missing = ltl::read_task_file("/no/such/file.ltl");
  CHECK_FALSE(missing);
  CHECK(missing.error.find("cannot read") != std::string::npos);
}
