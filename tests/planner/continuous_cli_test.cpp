// End to end through the CLI: the turntable arm (a continuous joint, a post
// at angle 0) plans, validates and views with its turn written in [-pi, pi];
// a description read leniently (an SRDF naming a link its URDF lacks) makes
// plan, validate and view print its warning once on stderr and go on.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include <ltlmp/planner/plan_file.hpp>

#include "run_cli.hpp"

namespace {
namespace fs = std::filesystem;
std::string src(const std::string& f) { return std::string(LTLMP_SOURCE_DIR) + "/" + f; }
fs::path continuous_tmp(const std::string& f) {
  auto dir = fs::path(LTLMP_BINARY_DIR) / "continuous_cli_test";
  fs::create_directories(dir);
  return dir / f;
}
std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}
}  // namespace

TEST_CASE("the turntable plans across the seam, and its plan validates and views", "[planner][cli][continuous]") {
  const std::string scene = src("tests/motion/data/turntable.yaml");
  const std::string json = continuous_tmp("turntable.json").string();
  auto r = ltlmp::test::run_ltlmp("plan " + scene + " --task to_C -q --seed 3 --json " + json);
  INFO(r.out);
  REQUIRE(r.rc == 0);
  CHECK(r.out.find("warning") == std::string::npos);
  auto p = ltlmp::planner::read_plan_file(json);
  REQUIRE(p);
  REQUIRE(p.plan->joints.front() == "turn");
  REQUIRE_FALSE(p.plan->motions.empty());
  for (const auto& m : p.plan->motions)
    for (const auto& q : m.path) {
      CHECK(q[0] >= -std::numbers::pi);
      CHECK(q[0] <= std::numbers::pi);
    }
  auto v = ltlmp::test::run_ltlmp("validate " + scene + " " + json);
  INFO(v.out);
  CHECK(v.rc == 0);
  auto h = ltlmp::test::run_ltlmp("view " + scene + " " + json + " -q -o " + continuous_tmp("turntable.html").string());
  INFO(h.out);
  CHECK(h.rc == 0);
}

TEST_CASE("plan, validate and view print the description's warnings once and go on", "[planner][cli][srdf]") {
  // The turntable with an SRDF that disables a pair naming a link its URDF lacks.
  std::ostringstream srdf, yaml;
  srdf << std::ifstream(src("tests/motion/data/turntable.srdf")).rdbuf();
  yaml << std::ifstream(src("tests/motion/data/turntable.yaml")).rdbuf();
  std::string s = srdf.str(), y = yaml.str();
  s.replace(s.find("</robot>"), 8, "  <disable_collisions link1=\"link1\" link2=\"camera\" reason=\"Never\"/>\n</robot>\n");
  const fs::path srdf_file = continuous_tmp("lax.srdf");
  std::ofstream(srdf_file) << s;
  y.replace(y.find("urdf: turntable.urdf"), 20, "urdf: " + src("tests/motion/data/turntable.urdf"));
  y.replace(y.find("srdf: turntable.srdf"), 20, "srdf: " + srdf_file.string());
  const fs::path scene = continuous_tmp("lax.yaml");
  std::ofstream(scene) << y;
  const std::string line = srdf_file.string() + ": line 21: <disable_collisions link1='link1' link2='camera'>: unknown "
                                                "link 'camera'; pair skipped\n";
  const std::string json = continuous_tmp("lax.json").string();
  auto r = ltlmp::test::run_ltlmp_split("plan " + scene.string() + " --task to_A -q --json " + json, continuous_tmp("plan.err"));
  INFO(r.err);
  REQUIRE(r.rc == 0);
  CHECK(count(r.err, "ltlmp plan: warning: " + line) == 1);
  CHECK(count(r.err, "warning") == 1);
  auto v = ltlmp::test::run_ltlmp_split("validate " + scene.string() + " " + json, continuous_tmp("validate.err"));
  INFO(v.err);
  CHECK(v.rc == 0);
  CHECK(v.err == "ltlmp validate: warning: " + line);
  auto h = ltlmp::test::run_ltlmp_split("view " + scene.string() + " " + json + " -q -o " + continuous_tmp("lax.html").string(),
                                        continuous_tmp("view.err"));
  INFO(h.err);
  CHECK(h.rc == 0);
  CHECK(h.err == "ltlmp view: warning: " + line);
}
