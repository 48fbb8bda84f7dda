// What the fuzz targets found (docs/reliability.md, "Findings"), each kept
// as the CLI a user runs: exit 2 with a message naming the problem, where
// the reader used to leak, exhaust memory or end in "internal error". The
// inputs themselves are replayed under ASan by fuzz_replay_* (CMakeLists).
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>

#include <ltlmp/automaton/io.hpp>

#include "run_cli.hpp"
#include "scratch.hpp"

namespace {
namespace fs = std::filesystem;
const fs::path regressions = fs::path(LTLMP_SOURCE_DIR) / "tests/fuzz/regressions";

fs::path write(const fs::path& dir, const std::string& name, const std::string& text) {
  std::ofstream(dir / name, std::ios::binary) << text;
  return dir / name;
}

// A two-link robot whose joint is given; the links have boxes.
std::string robot(const std::string& joints, const std::string& collision = "<box size=\"0.1 0.1 0.1\"/>") {
  return "<robot name=\"r\">\n"
         "  <link name=\"a\"><collision><geometry>" + collision + "</geometry></collision></link>\n"
         "  <link name=\"b\"><collision><geometry>" + collision + "</geometry></collision></link>\n"
         "  <link name=\"c\"/>\n" + joints + "</robot>\n";
}
std::string joint(const std::string& name, const std::string& parent, const std::string& child) {
  return "  <joint name=\"" + name + "\" type=\"revolute\"><parent link=\"" + parent + "\"/><child link=\"" + child +
         "\"/><axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n";
}
// `ltlmp validate` of a plan regression input against PR2-1 (the plan
// target's scene).
ltlmp::test::CliRun validate_regression(const std::string& name) {
  return ltlmp::test::run_ltlmp("validate " + std::string(LTLMP_SOURCE_DIR) + "/data/scenarios/pr2_1.yaml " +
                                (regressions / "plan" / name).string());
}
}  // namespace

TEST_CASE("fuzz finding: a URDF joint whose child is its parent is refused by name (urdfdom leaked)", "[fuzz]") {
  const auto found = ltlmp::test::run_ltlmp("robot " + (regressions / "urdf/joint-child-of-itself-urdfdom-leak.urdf").string());
  INFO(found.out);
  CHECK(found.rc == 2);
  CHECK(found.out.find("joint 'panda_joint7' (line 196) makes link 'panda_link6' its own child") != std::string::npos);

  // Each broken tree, written small, and the line `ltlmp robot` must say.
  const auto dir = ltlmp::test::scratch_dir("fuzz_findings", "urdf");
  const std::pair<std::string, std::pair<std::string, std::string>> cases[] = {
      {"self", {robot(joint("j1", "a", "b") + joint("j2", "b", "b")), "joint 'j2' (line 6) makes link 'b' its own child"}},
      {"two", {robot(joint("j1", "a", "b") + joint("j2", "c", "b")), "link 'b' is the child of two joints, 'j1' and 'j2'"}},
      {"pieces", {robot(joint("j1", "a", "b")), "2 links have no parent joint ('a', 'c'): the links must form one tree"}},
      {"unknown",
       {robot(joint("j1", "a", "b") + joint("j2", "b", "d")), "joint 'j2' (line 6) names link 'd', which the URDF does not define"}},
      {"cycle",
       {robot(joint("j1", "a", "b") + joint("j2", "b", "c") + joint("j3", "c", "a")), "the joints form a cycle through link"}},
      {"noparent",
       {robot("  <joint name=\"j\" type=\"fixed\"><child link=\"b\"/></joint>\n"), "joint 'j' (line 5) has no <parent link="}},
      {"notxml", {"<robot name=\"r\"><link name=\"a\">", "is not XML: line 1"}},
  };
  for (const auto& [name, c] : cases) {
    const auto r = ltlmp::test::run_ltlmp("robot " + write(dir, name + ".urdf", c.first).string());
    INFO(name << "\n" << r.out);
    CHECK(r.rc == 2);
    CHECK(r.out.find(c.second) != std::string::npos);
  }
}

TEST_CASE("fuzz finding: a Collada mesh whose <p> is not indices, whose counts are not what its arrays hold, or "
          "whose accessor reads past its array is refused (assimp ran out of memory or dereferenced null)",
          "[fuzz]") {
  const auto dir = ltlmp::test::scratch_dir("fuzz_findings", "mesh");
  for (const auto& [file, message] :
       {std::pair{"collada-p-not-indices-assimp-oom.dae", "line 11: <p> holds something other than unsigned integers"},
        std::pair{"collada-count-beyond-file.dae", "line 6: <float_array> count=\"1200000000\" is more elements than"},
        std::pair{"collada-count-not-a-number-assimp-segv.dae",
                  "line 6: <float_array> count=\"0<\" is not an unsigned integer"},
        std::pair{"collada-array-count-short-assimp-segv.dae",
                  "line 6: <float_array> count=\"0\" but it holds 12 values"},
        std::pair{"collada-accessor-past-array.dae",
                  "line 7: <accessor> reads 4 elements of stride 3 from 'pa', which holds 6 values"}}) {
    fs::copy_file(regressions / "mesh" / file, dir / file);
    const auto urdf = write(dir, std::string(file) + ".urdf",
                            robot(joint("j1", "a", "b") + joint("j2", "b", "c"), std::string("<mesh filename=\"") + file + "\"/>"));
    const auto r = ltlmp::test::run_ltlmp("robot " + urdf.string());
    INFO(file << "\n" << r.out);
    CHECK(r.rc == 2);
    CHECK(r.out.find(message) != std::string::npos);
  }
}

TEST_CASE("fuzz finding: a plan file with a number beyond a double is bad input, not an internal error", "[fuzz]") {
  const auto r = validate_regression("number-overflow.json");
  INFO(r.out);
  CHECK(r.rc == 2);
  CHECK(r.out.find("number-overflow.json: not valid JSON: number overflow parsing '1e999'") != std::string::npos);
  CHECK(r.out.find("internal error") == std::string::npos);
}

TEST_CASE("fuzz finding: a plan's integer stats given as a huge float is bad input (its conversion was undefined)",
          "[fuzz]") {
  const auto r = validate_regression("stats-integer-as-huge-float.json");
  INFO(r.out);
  CHECK(r.rc == 2);
  CHECK(r.out.find("stats-integer-as-huge-float.json: stats.expanded: expected an integer from 0 to 18446744073709551615") !=
        std::string::npos);
  CHECK(r.out.find("internal error") == std::string::npos);
}

TEST_CASE("fuzz finding: a multi-arm plan whose step leaves an object out is invalid, not a crash", "[fuzz]") {
  const auto r = validate_regression("multi-arm-object-missing.json");
  INFO(r.out);
  CHECK(r.rc == 1);
  CHECK(r.out.find("invalid: ") != std::string::npos);
  CHECK(r.out.find("internal error") == std::string::npos);
}

TEST_CASE("fuzz finding: an HOA automaton declaring 10^26 states costs what it describes (the reader allocated them all)",
          "[fuzz]") {
  // The found file: refused for its broken label, at once.
  std::ifstream in(regressions / "hoa/states-beyond-reason-timeout.hoa", std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  const auto found = ltlmp::automaton::from_hoa(text.str());
  INFO(found.error);
  CHECK(!found);
  // A valid automaton that declares far more states than it names: "F a",
  // state 1 accepting, the other 999,999,999,998 never mentioned.
  const auto big = ltlmp::automaton::from_hoa(
      "HOA: v1\nStates: 999999999999\nStart: 0\nAP: 1 \"a\"\nacc-name: Buchi\nAcceptance: 1 Inf(0)\n"
      "properties: trans-labels explicit-labels state-acc\n--BODY--\n"
      "State: 0\n[!0] 0\n[0] 1\nState: 1 {0}\n[t] 1\n--END--\n");
  INFO(big.error);
  REQUIRE(big);
  CHECK(big.dfa->num_states() == 2);
  CHECK(!big.dfa->accepting(big.dfa->initial()));
  CHECK(big.dfa->accepting(big.dfa->step(big.dfa->initial(), 1)));
  // A state named but never described is the rejecting sink, as before.
  const auto undescribed = ltlmp::automaton::from_hoa(
      "HOA: v1\nStates: 3\nStart: 0\nAP: 1 \"a\"\nacc-name: Buchi\nAcceptance: 1 Inf(0)\n"
      "properties: trans-labels explicit-labels state-acc\n--BODY--\n"
      "State: 0\n[!0] 2\n[0] 1\nState: 1 {0}\n[t] 1\n--END--\n");
  INFO(undescribed.error);
  REQUIRE(undescribed);
  CHECK(!undescribed.dfa->accepting(undescribed.dfa->step(undescribed.dfa->initial(), 0)));
  CHECK(undescribed.dfa->accepting(undescribed.dfa->step(undescribed.dfa->initial(), 1)));
}

TEST_CASE("fuzz finding: validate answers a plan whose GRASP location holds another object (the collision scene threw)",
          "[fuzz]") {
  // The location grasped at holding a second object (campaign 2), and two
  // other objects sharing a location elsewhere (campaign 4).
  for (const char* file : {"controller-check-two-objects-at-a-location.json",
                           "controller-check-two-objects-elsewhere.json"}) {
    const auto r = ltlmp::test::run_ltlmp("validate " + std::string(LTLMP_SOURCE_DIR) + "/data/scenarios/pr2_1.yaml " +
                                          (regressions / "plan" / file).string());
    INFO(file << "\n" << r.out);
    CHECK(r.rc == 1);
    CHECK(r.out.find("invalid: ") != std::string::npos);
    CHECK(r.out.find("internal error") == std::string::npos);
  }
}

TEST_CASE("fuzz finding: validate answers at once a plan whose formula's explicit DFA is slow to build", "[fuzz]") {
  // F(… & F(snack@cus1 & X^28 F(tipjar@cus1)) …): the minimal DFA is small,
  // its construction exponential in the X-depth (minutes); validate checks
  // such a plan on the fly (the word against the formula, the DFA numbers up
  // to a renaming). The steps are the fuzzer's: invalid, said at once.
  const auto r = validate_regression("formula-deep-next-explicit-dfa.json");
  INFO(r.out);
  CHECK(r.rc == 1);
  CHECK(r.out.find("invalid: ") != std::string::npos);
  CHECK(r.out.find("internal error") == std::string::npos);
}
