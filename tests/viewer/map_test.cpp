// The reachability map page (viewer/map_page.hpp) and `ltlmp reach --html`:
// the page's data is the map's records, the scene at the robot's home, and
// the command prints what it printed without --html.
#include <catch2/catch.hpp>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include <ltlmp/motion/reach_map.hpp>
#include <ltlmp/motion/world.hpp>
#include <ltlmp/scene/load.hpp>
#include <ltlmp/viewer/map_page.hpp>
#include <ltlmp/viewer/page.hpp>

#include "viewer_support.hpp"

using namespace ltlmp;
using test::scenario_path;

namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The JSON a page carries in <script id="ltlmp-data">.
nlohmann::json page_data(const std::string& html) {
  const std::string open = "id=\"ltlmp-data\">";
  const auto a = html.find(open);
  REQUIRE(a != std::string::npos);
  const auto b = html.find("</script>", a);
  REQUIRE(b != std::string::npos);
  return nlohmann::json::parse(html.substr(a + open.size(), b - a - open.size()));
}

struct Panda {
  scene::Scenario scenario;
  std::shared_ptr<const motion::World> world;
};

const Panda& panda() {
  static const Panda p = [] {
    auto s = scene::load_scenario_file(scenario_path("panda_table.yaml"));
    REQUIRE(s);
    motion::LoadOptions lo;
    lo.compute_images = false;
    return Panda{*s.scenario, motion::load_world(scenario_path("panda_table.yaml"), lo)};
  }();
  return p;
}

}  // namespace

TEST_CASE("map page: the data is the map's records, the robot at home, no plan", "[viewer][map]") {
  const auto& [s, world] = panda();
  motion::ReachMapOptions mo;
  mo.max_points = 40;  // a small map: this checks the page, not the map
  const auto map = motion::reach_map(*world, mo);
  REQUIRE(map.points.size() <= 40);
  REQUIRE_FALSE(map.points.empty());
  const auto j = nlohmann::json::parse(viewer::reach_map_json(s, *world, map));
  CHECK(j["mode"] == "3d");
  CHECK(j["status"] == "map");
  CHECK(j["steps"].empty());
  CHECK(j["title"] == "panda-table: reachability map (cup)");
  // One sample: every chain frame where forward kinematics puts it at home.
  REQUIRE(j["samples"]["t"].size() == 1);
  std::vector<Eigen::Isometry3d> frames(world->robot.dof() + 1);
  world->robot.forward(world->home, frames);
  for (std::size_t f = 0; f <= world->robot.dof(); ++f) {
    const auto& P = j["samples"]["poses"];
    const Eigen::Vector3d want = (world->base_pose * frames[f]).translation();
    for (int k = 0; k < 3; ++k) CHECK(std::abs(P[f * 7 + k].get<double>() - want[k]) < 1e-5);
  }
  CHECK(j["scene"]["obstacles"].size() == world->obstacles.size());
  CHECK(j["scene"]["locations"].size() == world->locations.size());

  const auto& m = j["map"];
  CHECK(m["object"] == "cup");
  CHECK(m["probe"]["approach"] == "side");
  REQUIRE(m["surfaces"].size() == map.surfaces.size());
  CHECK(m["surfaces"][0]["name"] == "table");
  CHECK(m["surfaces"][0]["points"] == map.points.size());
  REQUIRE(m["points"].size() == map.points.size());
  std::map<std::string, int> counts;
  for (std::size_t k = 0; k < map.points.size(); ++k) {
    const auto& p = m["points"][k];
    const auto& a = map.points[k].arms[0];
    CHECK(p["name"] == map.points[k].name);
    CHECK(p["class"] == motion::map_class(map.points[k]));
    ++counts[p["class"].get<std::string>()];
    CHECK(p["arms"][0]["side"]["reachable"] == a.side.reachable);
    CHECK(p["arms"][0]["top"]["reachable"] == a.top.reachable);
    CHECK(p["arms"][0]["side"]["text"] == a.side.text);
    if (!a.top.reachable) CHECK(p["arms"][0]["top"]["cause"] == motion::to_string(a.top.cause));
    else CHECK(p["arms"][0]["top"]["cause"].is_null());
    for (int i = 0; i < 3; ++i) CHECK(std::abs(p["xyz"][i].get<double>() - map.points[k].xyz[i]) < 1e-6);
  }
  for (const char* c : {"both", "top", "side", "neither"}) {
    CHECK(m["counts"][c] == counts[c]);
    CHECK(m["colours"][c] == viewer::map_colour(c));
  }
  // The whole page: inlined, nothing fetched.
  const std::string html = viewer::reach_map_html(s, *world, map);
  CHECK(html.find("<script src") == std::string::npos);
  CHECK(page_data(html)["map"]["points"].size() == map.points.size());

  // Another scenario's world is refused.
  auto baxter = scene::load_scenario_file(scenario_path("baxter.yaml"));
  REQUIRE(baxter);
  CHECK_THROWS_AS(viewer::reach_map_json(*baxter.scenario, *world, map), viewer::PlanMismatch);
}

// The map's grid: coarser under the sanitizers, where every IK descent is
// 20-30x slower (this checks the command, not the map).
#ifdef LTLMP_SANITIZED
const std::string map_spacing = "0.25";
constexpr std::size_t kMinPoints = 20;
#else
const std::string map_spacing = "0.1";
constexpr std::size_t kMinPoints = 50;
#endif

TEST_CASE("ltlmp reach --html writes the map page and prints the records as without it", "[viewer][map][cli]") {
  const std::string scen = scenario_path("panda_table.yaml");
  const auto html = test::viewer_tmp("reach_map.html");
  std::filesystem::remove(html);
  const auto plain = test::run_ltlmp("reach " + scen);
  REQUIRE(plain.rc == 0);
  CHECK(plain.out.find("reach map") == std::string::npos);
  const auto r = test::run_ltlmp("reach " + scen + " --html " + html.string() + " --map-spacing " + map_spacing);
  INFO(r.out);
  REQUIRE(r.rc == 0);
  // The text report first, as without --html, then one line for the map.
  REQUIRE(r.out.size() > plain.out.size());
  CHECK(r.out.substr(0, plain.out.size()) == plain.out);
  CHECK(r.out.find("reach map: wrote " + html.string() + " (") != std::string::npos);
  REQUIRE(std::filesystem::exists(html));
  const auto data = page_data(slurp(html));
  CHECK(data["map"]["object"] == "cup");
  CHECK(data["map"]["surfaces"][0]["spacing"].get<double>() >= std::stod(map_spacing));
  const std::size_t n = data["map"]["points"].size();
  CHECK(n > kMinPoints);
  CHECK(r.out.find("(" + std::to_string(n) + " points on 1 surface for cup: ") != std::string::npos);

  // --format json: stdout is the same JSON array; the map's line on stderr.
  const auto html2 = test::viewer_tmp("reach_map_json.html");
  const auto json_plain = test::run_ltlmp_split("reach " + scen + " --format json", test::viewer_tmp("reach_err0.txt"));
  const auto json_map = test::run_ltlmp_split(
      "reach " + scen + " --format json --html " + html2.string() + " --map-spacing " + map_spacing + " --map-object juice",
      test::viewer_tmp("reach_err1.txt"));
  REQUIRE(json_plain.rc == 0);
  REQUIRE(json_map.rc == 0);
  CHECK(nlohmann::json::parse(json_map.out) == nlohmann::json::parse(json_plain.out));
  CHECK(nlohmann::json::parse(json_map.out).size() == 54);  // 5 objects x 9 locations, the juice with two side grasps
  CHECK(json_map.err.find("reach map: wrote " + html2.string()) != std::string::npos);
  CHECK(page_data(slurp(html2))["map"]["object"] == "juice");
}

TEST_CASE("ltlmp reach --html: bad map options and unwritable pages are exit 2 before any work", "[viewer][map][cli]") {
  const std::string scen = scenario_path("panda_table.yaml");
  auto r = test::run_ltlmp("reach " + scen + " --html /nonexistent-folder/map.html");
  CHECK(r.rc == 2);
  CHECK(r.out.find("--html /nonexistent-folder/map.html: cannot write") != std::string::npos);
  r = test::run_ltlmp("reach " + scen + " --html " + test::viewer_tmp("x.html").string() + " --map-object mug");
  CHECK(r.rc == 2);
  CHECK(r.out.find("--map-object mug: not an object of") != std::string::npos);
  CHECK(r.out.find("cup, can, juice, bottle, block") != std::string::npos);
  r = test::run_ltlmp("reach " + scen + " --html " + test::viewer_tmp("x.html").string() + " --map-spacing 0");
  CHECK(r.rc == 2);
  CHECK(r.out.find("--map-spacing 0: must be at least 0.005 m") != std::string::npos);
}
