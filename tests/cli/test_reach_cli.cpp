// `ltlmp reach` (contracts §3, docs/reach.md): one line or one JSON record
// per location x object x grasp with the first cause that kills it; bad
// names exit 2 listing the valid ones; `plan` on a scene with a location no
// object can be grasped at says why and points at `ltlmp reach`.
#include <catch2/catch.hpp>

#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "run_cli.hpp"

namespace {
std::string src(const std::string& f) { return std::string(LTLMP_SOURCE_DIR) + "/" + f; }
const std::string causes = src("tests/motion/data/reach_causes.yaml");
}  // namespace

TEST_CASE("reach: every cause in the JSON records", "[cli][reach]") {
  auto r = ltlmp::test::run_ltlmp_split("reach " + causes + " --format json", "reach_err.txt");
  INFO(r.out << r.err);
  REQUIRE(r.rc == 0);
  const auto j = nlohmann::json::parse(r.out);
  REQUIRE(j.is_array());
  std::map<std::string, nlohmann::json> by;
  for (const auto& rec : j) by[rec["location"].get<std::string>() + " " + rec["object"].get<std::string>() + " " +
                               rec["kind"].get<std::string>()] = rec;
  CHECK(by.at("OK can side")["reachable"] == true);
  CHECK(by.at("OK can side")["cause"].is_null());
  CHECK(by.at("OK can side")["images"].get<int>() > 0);
  CHECK(by.at("FAR can side")["cause"] == "ik");
  CHECK(by.at("FAR can side")["position_error"].get<double>() > 0.1);
  CHECK(by.at("BEHIND can top")["cause"] == "joint_limits");
  CHECK(by.at("BEHIND can top")["limits"].size() > 0);
  CHECK(by.at("BEHIND can side")["cause"] == "self_collision");
  CHECK(by.at("CAGE can top")["cause"] == "collision");
  CHECK(by.at("CAGE can top")["contact"][1] == "obstacle:board");
  CHECK(by.at("POST can side")["cause"] == "approach_line");
  CHECK(by.at("POST can side")["contact"][1] == "obstacle:post");
  CHECK(by.at("LOW can side")["cause"] == "lift_line");
  CHECK(by.at("LOW can side")["contact"][0] == "held:can");
  CHECK(by.at("OK wide side")["cause"] == "too_wide");
  CHECK(by.at("OK wide side")["width"].get<double>() > by.at("OK wide side")["opening"].get<double>());
}

TEST_CASE("reach: text lines and the summary, names narrow it, unknown ones exit 2", "[cli][reach]") {
  auto r = ltlmp::test::run_ltlmp("reach " + causes + " --location POST --object can");
  INFO(r.out);
  REQUIRE(r.rc == 0);
  CHECK(r.out.find("POST can side: approach_line: the approach line is blocked at") != std::string::npos);
  CHECK(r.out.find("of 2 grasps reachable") != std::string::npos);
  auto bad = ltlmp::test::run_ltlmp("reach " + causes + " --location NOPE");
  CHECK(bad.rc == 2);
  CHECK(bad.out.find("--location NOPE: not a location of") != std::string::npos);
  CHECK(bad.out.find("(locations: OK, FAR, BEHIND, CAGE, POST, LOW)") != std::string::npos);
  auto bad_o = ltlmp::test::run_ltlmp("reach " + causes + " --object nope");
  CHECK(bad_o.rc == 2);
  CHECK(bad_o.out.find("(objects: can, wide)") != std::string::npos);
}

TEST_CASE("plan: a location no object can be grasped at names the cause and the nearest candidate", "[cli][reach]") {
  auto r = ltlmp::test::run_ltlmp("plan " + causes + " --formula 'F(can@OK)' -q");
  INFO(r.out);
  CHECK(r.rc == 2);
  CHECK(r.out.find("location 'FAR' is not reachable") != std::string::npos);
  CHECK(r.out.find("fail by ik") != std::string::npos);
  CHECK(r.out.find("the nearest: FAR can") != std::string::npos);
}
