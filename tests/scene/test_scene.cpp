#include <catch2/catch.hpp>

#include <string>

#include <ltlmp/ltl/parse.hpp>
#include <ltlmp/scene/load.hpp>

using namespace ltlmp::scene;

namespace {
const char* kBase = R"Y(
name: bar
locations:
  - name: A1
    labels: [cus1]
  - name: C
    labels: [trash]
  - name: P
objects:
  - name: can
    at: A1
  - name: snack
    at: P
tasks:
  phi4: "F(can@trash & F(snack@cus1))"
)Y";

std::string refused(const std::string& yaml) {
  auto r = load_scenario_string(yaml, "s.yaml");
  REQUIRE_FALSE(r);
  return r.error;
}
}  // namespace

TEST_CASE("a valid scenario loads with the default location graph", "[scene]") {
  auto r = load_scenario_string(kBase);
  REQUIRE(r);
  const Scenario& s = *r.scenario;
  CHECK(s.name() == "bar");
  CHECK(s.num_locations() == 3);
  REQUIRE(s.intermediates().size() == 1);
  CHECK(s.intermediates()[0] == "I");
  CHECK(s.robot_start() == 3);
  CHECK(s.adjacency()[3] == std::vector<std::uint32_t>{0, 1, 2});
  CHECK(s.adjacency()[0] == std::vector<std::uint32_t>{3});
  CHECK(s.hops(0, 2) == 2);
  CHECK(s.shortest_path(0, 2) == std::vector<std::uint32_t>{0, 3, 2});
  CHECK(s.objects()[0].at == 0);
  CHECK(s.has_label(0, "cus1"));
  CHECK(s.has_label(0, "A1"));       // every location carries its own name
  CHECK_FALSE(s.has_label(1, "cus1"));
  CHECK(s.task("phi4").value() == "F(can@trash & F(snack@cus1))");
  CHECK_FALSE(s.has_geometry());
}

TEST_CASE("flow style and JSON load", "[scene]") {
  auto r = load_scenario_string(
      R"Y({"name": "j", "locations": [{"name": "A"}, {"name": "B", "labels": ["x"]}],
          "objects": [{"name": "o", "at": "A"}], "tasks": {"t": "F(o@x)"}})Y");
  REQUIRE(r);
  CHECK(r.scenario->num_locations() == 2);
}

TEST_CASE("letter masks implement the labelling function", "[scene]") {
  auto r = load_scenario_string(kBase);
  REQUIRE(r);
  std::vector<std::string> aps{"can@trash", "snack@cus1", "can@A1"};
  auto m = r.scenario->letter_masks(aps);
  // index o * |L| + loc
  CHECK(m[0 * 3 + 0] == 0b100);   // can at A1: can@A1
  CHECK(m[0 * 3 + 1] == 0b001);   // can at C: can@trash
  CHECK(m[1 * 3 + 0] == 0b010);   // snack at A1: snack@cus1
  CHECK(m[1 * 3 + 2] == 0);
}

TEST_CASE("explicit location graph and robot start", "[scene]") {
  auto r = load_scenario_string(R"Y(
locations: [{name: A}, {name: B}]
location_graph:
  intermediate: [M, N]
  edges: [[A, M], [M, N], [N, B]]
robot: {at: N}
)Y");
  REQUIRE(r);
  CHECK(r.scenario->robot_start() == 3);
  CHECK(r.scenario->hops(0, 1) == 3);
}

TEST_CASE("geometry key is accepted and recorded", "[scene]") {
  auto r = load_scenario_string(std::string(kBase) + "geometry: {include: geometry/baxter.geometry.yaml}\n");
  REQUIRE(r);
  CHECK(r.scenario->has_geometry());
  CHECK(r.scenario->geometry_yaml().find("include") != std::string::npos);
  CHECK(refused(std::string(kBase) + "geometry: 3\n").find("geometry") != std::string::npos);
}

TEST_CASE("bad scenarios are refused with the key, the value and what is valid", "[scene]") {
  std::string e = refused(std::string(kBase) + "colour: red\n");
  CHECK(e.find("colour") != std::string::npos);
  CHECK(e.find("valid keys") != std::string::npos);

  e = refused("locations: [{name: A}, {name: A}]\n");
  CHECK(e.find("locations[1].name") != std::string::npos);
  CHECK(e.find("duplicate") != std::string::npos);

  e = refused("locations: [{name: A}]\nobjects: [{name: o, at: Z}]\n");
  CHECK(e.find("objects[0].at") != std::string::npos);
  CHECK(e.find("'Z'") != std::string::npos);
  CHECK(e.find("valid: A") != std::string::npos);

  e = refused("locations: [{name: A}]\nobjects: [{name: o, at: I}]\n");   // intermediate, not of interest
  CHECK(e.find("not a location of interest") != std::string::npos);

  e = refused("locations: [{name: A}, {name: B}]\nobjects: [{name: o, at: A}, {name: p, at: A}]\n");
  CHECK(e.find("already holds object 'o'") != std::string::npos);

  e = refused("locations: [{name: A}]\nobjects: [{name: o, at: A}, {name: o, at: A}]\n");
  CHECK(e.find("duplicate object") != std::string::npos);

  e = refused("locations: [{name: A, labels: [B]}, {name: B}]\n");
  CHECK(e.find("name of another location") != std::string::npos);

  e = refused("locations: [{name: A}]\nlocation_graph: {intermediate: [M], edges: [[A, Q]]}\n");
  CHECK(e.find("edges[0][1]") != std::string::npos);
  CHECK(e.find("unknown node 'Q'") != std::string::npos);

  e = refused("locations: [{name: A}]\nrobot: {at: Q}\n");
  CHECK(e.find("robot.at") != std::string::npos);

  e = refused("locations: [{name: A}]\nobjects: [{name: o, at: A}]\ntasks: {t: \"F(cup@A)\"}\n");
  CHECK(e.find("tasks.t") != std::string::npos);
  CHECK(e.find("unknown object 'cup'") != std::string::npos);
  CHECK(e.find("valid objects: o") != std::string::npos);

  e = refused("locations: [{name: A}]\nobjects: [{name: o, at: A}]\ntasks: {t: \"F(o@bar)\"}\n");
  CHECK(e.find("unknown label 'bar'") != std::string::npos);
  CHECK(e.find("valid labels: A") != std::string::npos);

  e = refused("locations: [{name: A}]\ntasks: {t: \"F(\"}\n");
  CHECK(e.find("column") != std::string::npos);

  e = refused("locations: [{name: A}\n");
  CHECK(e.find("YAML error") != std::string::npos);

  e = refused("locations: []\n");
  CHECK(e.find("locations") != std::string::npos);
}

TEST_CASE("check_formula names the first bad proposition", "[scene]") {
  auto r = load_scenario_string(kBase);
  REQUIRE(r);
  CHECK(r.scenario->check_formula(*ltlmp::ltl::parse("F(can@cus1)").formula).empty());
  CHECK(r.scenario->check_formula(*ltlmp::ltl::parse("F(can@mars)").formula).find("mars") != std::string::npos);
  CHECK(r.scenario->check_formula(*ltlmp::ltl::parse("F(plain)").formula).find("OBJECT@LABEL") != std::string::npos);
}

TEST_CASE("bundled scenarios load", "[scene]") {
  for (const char* f : {"baxter.yaml", "pr2_1.yaml", "generated/pr2_2_k2.yaml", "generated/pr2_2_k8.yaml",
                        "generated/table52_o3_l12.yaml", "generated/table52_o5_l6.yaml"}) {
    auto r = load_scenario_file(std::string(LTLMP_SOURCE_DIR) + "/data/scenarios/" + f);
    INFO(f << ": " << r.error);
    REQUIRE(r);
    // The two case studies carry geometry for `ltlmp plan`; generated ones do not.
    CHECK(r.scenario->has_geometry() == (std::string(f).find('/') == std::string::npos));
  }
  auto missing = load_scenario_file("/nonexistent.yaml");
  CHECK(missing.error.find("cannot open") != std::string::npos);
}

TEST_CASE("a key given twice is refused with its line, at any depth", "[scene]") {
  // yaml-cpp keeps both and answers the first: the second list of objects
  // would be dropped without a word.
  const std::string twice = std::string(kBase) + "objects:\n  - name: cup\n    at: C\n";
  const auto e = refused(twice);
  CHECK_THAT(e, Catch::Contains("s.yaml: line 16: duplicate key 'objects' (first at line 9)"));
  std::string deep = kBase;
  deep.replace(deep.find("    at: A1"), 10, "    at: A1\n    at: C");
  CHECK_THAT(refused(deep), Catch::Contains("duplicate key 'objects[0].at'"));
  // The same key in two mappings is no duplicate.
  CHECK(load_scenario_string(kBase));
}
