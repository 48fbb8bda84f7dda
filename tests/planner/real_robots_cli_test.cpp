// Real robot descriptions end to end through the CLI (docs/robots.md): the
// Panda scene plans with motions and validates with exact meshes over 20
// seeds; `ltlmp robot` reports what it reads; bad descriptions exit 2 naming
// the file and the element.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include <ltlmp/planner/plan_file.hpp>

#include "run_cli.hpp"
#include "seeds.hpp"

namespace {
namespace fs = std::filesystem;
// Under the sanitizers one seed each: memory errors show in any seed, and a
// real-robot plan with its exact-mesh validation takes 5-10 s there.
int seeds(int n) { return ltlmp::test::seeds(n, 1); }
std::string src(const std::string& f) { return std::string(LTLMP_SOURCE_DIR) + "/" + f; }
std::string robots_tmp(const std::string& f) {
  auto dir = fs::path(LTLMP_BINARY_DIR) / "real_robots_test";
  fs::create_directories(dir);
  return (dir / f).string();
}
const std::string robots = src("data/robots/example-robot-data/robots");
}  // namespace

TEST_CASE("panda_table: the published Panda plans three sequenced deliveries, valid with exact meshes (20 seeds)",
          "[planner][robots]") {
  const std::string scene = src("data/scenarios/panda_table.yaml");
  for (int seed = 1; seed <= seeds(20); ++seed) {
    INFO("seed " << seed);
    const std::string json = robots_tmp("panda_" + std::to_string(seed) + ".json");
    auto r = ltlmp::test::run_ltlmp("plan " + scene + " --task deliver -q --seed " + std::to_string(seed) +
                                    ltlmp::test::solving_budgets() + " --json " + json);
    INFO(r.out);
    REQUIRE(r.rc == 0);
    auto p = ltlmp::planner::read_plan_file(json);
    REQUIRE(p);
    CHECK(p.plan->collision == "convex");
    CHECK(p.plan->joints.size() == 7);
    CHECK(p.plan->joints.front() == "panda_joint1");
    // The deliveries in their order: the cup on the tray (T5), then the
    // juice at the customer (U2), then the can in the bin (T1).
    // The can may already rest in the bin when the juice arrives (F(can@bin)
    // holds then): it is there at or after that step.
    auto first_at = [&](const std::string& object, const std::string& where, std::size_t from) {
      for (std::size_t i = from; i < p.plan->steps.size(); ++i)
        for (const auto& [o, at] : p.plan->steps[i].objects)
          if (o == object && at == where) return i;
      return p.plan->steps.size();
    };
    const std::size_t cup = first_at("cup", "T5", 0);
    const std::size_t juice = first_at("juice", "U2", cup);
    const std::size_t can = first_at("can", "T1", juice);
    CHECK(cup > 0);
    CHECK(juice > cup);
    CHECK(juice < p.plan->steps.size());
    CHECK(can < p.plan->steps.size());
    auto v = ltlmp::test::run_ltlmp("validate " + scene + " " + json);
    INFO(v.out);
    CHECK(v.rc == 0);
    CHECK(v.out.find("valid:") != std::string::npos);
  }
  // Exact meshes for planning too: recorded, and validate loads its images.
  const std::string json = robots_tmp("panda_exact.json");
  auto r = ltlmp::test::run_ltlmp("plan " + scene + " --task serve -q --collision exact" +
                                  ltlmp::test::solving_budgets() + " --json " + json);
  INFO(r.out);
  REQUIRE(r.rc == 0);
  auto p = ltlmp::planner::read_plan_file(json);
  REQUIRE(p);
  CHECK(p.plan->collision == "exact");
  CHECK(ltlmp::test::run_ltlmp("validate " + scene + " " + json).rc == 0);
}

namespace {
// Plans `task` on `scene` for seeds 1..n, each solved and valid (exact meshes).
// `sanitized`: the cap under the sanitizers (a UR5 plan with its exact-mesh
// validation takes about 40 s there).
void plan_seeds(const std::string& scene, const std::string& task, int n, int sanitized = 1) {
  for (int seed = 1; seed <= ltlmp::test::seeds(n, sanitized); ++seed) {
    INFO(scene << " " << task << " seed " << seed);
    const std::string json = robots_tmp(fs::path(scene).stem().string() + "_" + task + "_" + std::to_string(seed) + ".json");
    auto r = ltlmp::test::run_ltlmp("plan " + src("data/scenarios/" + scene) + " --task " + task + " -q --seed " +
                                    std::to_string(seed) + ltlmp::test::solving_budgets() + " --json " + json);
    INFO(r.out);
    REQUIRE(r.rc == 0);
    auto v = ltlmp::test::run_ltlmp("validate " + src("data/scenarios/" + scene) + " " + json);
    INFO(v.out);
    CHECK(v.rc == 0);
  }
}
}  // namespace

TEST_CASE("the thesis case studies on the published Baxter and PR2 plan and validate (20 seeds)", "[planner][robots]") {
  plan_seeds("baxter_real.yaml", "phi4", 20);
  plan_seeds("pr2_1_real.yaml", "phi1", 20);
  plan_seeds("pr2_1_real.yaml", "phi2", 5);
}

TEST_CASE("collision: spheres plans the real robots' scenes, every plan valid with exact meshes", "[planner][robots]") {
  // Under the sanitizers the Panda alone (a UR5 plan's exact-mesh
  // validation takes 40 s there; the sphere checks are the same code).
  std::vector<std::pair<std::string, std::string>> cases{{"panda_table.yaml", "deliver"}};
  if (seeds(3) > 1) {
    cases.emplace_back("ur5_table.yaml", "ordered");
    cases.emplace_back("baxter_real.yaml", "phi4");
    cases.emplace_back("pr2_1_real.yaml", "phi1");
  }
  for (const auto& [scene, task] : cases)
    for (int seed = 1; seed <= seeds(3); ++seed) {
      INFO(scene << " " << task << " seed " << seed);
      const std::string json =
          robots_tmp(fs::path(scene).stem().string() + "_spheres_" + std::to_string(seed) + ".json");
      auto r = ltlmp::test::run_ltlmp("plan " + src("data/scenarios/" + scene) + " --task " + task +
                                      " -q --collision spheres --seed " + std::to_string(seed) +
                                      ltlmp::test::solving_budgets() + " --json " + json);
      INFO(r.out);
      REQUIRE(r.rc == 0);
      auto p = ltlmp::planner::read_plan_file(json);
      REQUIRE(p);
      CHECK(p.plan->collision == "spheres");  // validate loads the images the planner had
      auto v = ltlmp::test::run_ltlmp("validate " + src("data/scenarios/" + scene) + " " + json);
      INFO(v.out);
      CHECK(v.rc == 0);
    }
  auto bad = ltlmp::test::run_ltlmp("plan " + src("data/scenarios/panda_table.yaml") +
                                    " --task deliver -q --collision balls");
  CHECK(bad.rc == 2);
  CHECK_THAT(bad.out, Catch::Contains("spheres"));
}

TEST_CASE("panda_scan: point clouds plan with spheres and validate with FCL's octree", "[planner][robots][points]") {
  const std::string scene = src("data/scenarios/panda_scan.yaml");
  const std::string json = robots_tmp("panda_scan.json");
  auto r = ltlmp::test::run_ltlmp("plan " + scene + " --task deliver -q --collision spheres" +
                                  ltlmp::test::solving_budgets() + " --json " + json);
  INFO(r.out);
  REQUIRE(r.rc == 0);
  auto v = ltlmp::test::run_ltlmp("validate " + scene + " " + json);
  INFO(v.out);
  CHECK(v.rc == 0);

  // The clouds are what `scene scan` makes of panda_clutter.yaml
  // (data/scenarios/generate_scan.sh): the same bytes again.
  const std::string cams = " --camera 1.6,0.0,1.1 --look-at 0.45,0.0,0.0 --camera 0.5,1.5,1.0 --look-at 0.45,0.0,0.0"
                           " --camera 0.5,-1.5,1.0 --look-at 0.45,0.0,0.0 --width 240 --height 180 --fov 70 -q";
  const std::string clutter = src("data/scenarios/panda_clutter.yaml");
  const std::string ply = robots_tmp("table.ply");
  auto s = ltlmp::test::run_ltlmp("scene scan " + clutter + cams + " --obstacle table -o " + ply);
  INFO(s.out);
  REQUIRE(s.rc == 0);
  auto bytes = [](const std::string& f) {
    std::ifstream in(f, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  };
  CHECK(bytes(ply) == bytes(src("data/scenarios/scans/panda_table.ply")));

  auto bad = [&](const std::string& args, const std::string& says) {
    auto b = ltlmp::test::run_ltlmp("scene scan " + clutter + " " + args);
    INFO(args << ": " << b.out);
    CHECK(b.rc == 2);
    CHECK_THAT(b.out, Catch::Contains(says));
  };
  bad("--camera 1,0 --look-at 0,0,0 -o " + ply, "three numbers");
  bad("--camera 1,0,1 --look-at 1,0,1 -o " + ply, "looks at its own position");
  bad("--camera 1,0,1 --look-at 0,0,0 --obstacle nope -o " + ply, "nope");
  bad("--camera 1,0,1 --camera 2,0,1 --look-at 0,0,0 -o " + ply, "one --look-at per camera");
}

TEST_CASE("the UR5 scenes plan and validate", "[planner][robots]") {
  plan_seeds("ur5_table.yaml", "ordered", 20, 1);
  plan_seeds("ur5_platform.yaml", "restock", 5, 1);
}

TEST_CASE("ltlmp robot: chains, groups, meshes, disabled pairs and the home check of the Panda", "[cli][robots]") {
  auto r = ltlmp::test::run_ltlmp("robot " + robots + "/panda_description/urdf/panda.urdf --srdf " + robots +
                                  "/panda_description/srdf/panda.srdf --package-path " + src("data/robots") +
                                  " --state default --format json");
  INFO(r.out);
  REQUIRE(r.rc == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["robot"] == "panda");
  CHECK(j["links"].size() == 13);
  CHECK(j["meshes"] == 9);
  CHECK(j["disabled_pairs"].size() == 35);
  bool arm = false;
  for (const auto& g : j["groups"])
    if (g["name"] == "arm") {
      arm = true;
      CHECK(g["joints"].size() == 7);
      CHECK(g["tool"] == "panda_hand_tcp");
      CHECK(g["base"] == "panda_link0");
    }
  CHECK(arm);
  for (const auto& l : j["links"])
    if (l["name"] == "panda_link0") {
      REQUIRE(l["collision"].size() == 1);
      CHECK(l["collision"][0]["kind"] == "mesh");
      CHECK(l["collision"][0]["vertices"].get<int>() > 50);
      CHECK(l["collision"][0]["bounds"][2].get<double>() == Approx(0.14).margin(0.001));
    }
  for (const auto& h : j["home_self_collision"]) {
    CHECK(h["exact"]["collision"] == false);
    CHECK(h["convex"]["collision"] == false);
  }
  // The text form names the same things.
  auto t = ltlmp::test::run_ltlmp("robot " + robots + "/panda_description/urdf/panda.urdf --srdf " + robots +
                                  "/panda_description/srdf/panda.srdf --package-path " + src("data/robots"));
  CHECK(t.rc == 0);
  CHECK(t.out.find("arm: panda_link0 -> panda_link7, tool 'panda_hand_tcp'") != std::string::npos);
  CHECK(t.out.find("link0.stl") != std::string::npos);
  CHECK(t.out.find("disabled collision pairs (SRDF): 35") != std::string::npos);
}

TEST_CASE("ltlmp robot: Talos' whole-robot SRDF with its left arm's URDF: every warning, and the arm as a chain",
          "[cli][robots]") {
  const std::string urdf = robots + "/talos_data/robots/talos_left_arm.urdf";
  const std::string srdf = robots + "/talos_data/srdf/talos.srdf";
  auto r = ltlmp::test::run_ltlmp_split("robot " + urdf + " --srdf " + srdf + " --package-path " + src("data/robots") +
                                            " --format json",
                                        robots_tmp("talos.err"));
  INFO(r.err);
  REQUIRE(r.rc == 0);
  const auto j = nlohmann::json::parse(r.out);
  // Every warning on stderr, one line each, and in the JSON.
  std::vector<std::string> lines;
  std::istringstream err(r.err);
  for (std::string line; std::getline(err, line);) lines.push_back(line);
  REQUIRE(j["warnings"].size() == lines.size());
  CHECK(lines.size() > 100);
  for (std::size_t i = 0; i < lines.size(); ++i) CHECK(lines[i] == "ltlmp robot: warning: " + j["warnings"][i].get<std::string>());
  auto warned = [&](const std::string& text) {
    return std::find(lines.begin(), lines.end(), "ltlmp robot: warning: " + srdf + ": " + text) != lines.end();
  };
  // What `ltlmp robot` refused with before (line 4's group, its chain on line 12).
  CHECK(warned("line 12: <group name='r_leg'>: <chain base_link='base_link' tip_link='right_sole_link'>: unknown links "
               "'base_link' and 'right_sole_link'; chain skipped"));
  CHECK(warned("line 46: <group name='l_arm'>: <chain base_link='torso_2_link' tip_link='wrist_left_ft_tool_link'>: "
               "unknown link 'torso_2_link'; read from the URDF's root 'arm_left_1_link' (the chain from the URDF's "
               "root 'arm_left_1_link' to 'wrist_left_ft_tool_link' moves 'arm_left_2_joint', 'arm_left_3_joint', "
               "'arm_left_4_joint', 'arm_left_5_joint', 'arm_left_6_joint', 'arm_left_7_joint', the group's other "
               "joints)"));
  bool l_arm = false, r_leg = false;
  for (const auto& g : j["groups"]) {
    if (g["name"] == "l_arm") {
      l_arm = true;
      CHECK(g["joints"].size() == 6);
      CHECK(g["base"] == "arm_left_1_link");
      CHECK(g["tip"] == "wrist_left_ft_tool_link");
    }
    if (g["name"] == "r_leg") {
      r_leg = true;
      CHECK_THAT(g["skipped"].get<std::string>(), Catch::Contains("line 4: <group name='r_leg'>: nothing of it is left"));
    }
  }
  CHECK(l_arm);
  CHECK(r_leg);
  CHECK(j["meshes"] == 15);
  // The home of the arm at the state half_sitting, whose group 'all' holds it.
  r = ltlmp::test::run_ltlmp_split("robot " + urdf + " --srdf " + srdf + " --package-path " + src("data/robots") +
                                       " --group l_arm --state half_sitting",
                                   robots_tmp("talos2.err"));
  INFO(r.out);
  CHECK(r.rc == 0);
  CHECK(r.out.find("home of group 'l_arm' (state half_sitting, 6 dof)") != std::string::npos);
  CHECK(r.out.find("half_sitting (all)") != std::string::npos);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == static_cast<std::ptrdiff_t>(lines.size()));
}

TEST_CASE("ltlmp robot with spheres: every collision element gets its sphere set within the cap", "[cli][robots]") {
  auto r = ltlmp::test::run_ltlmp("robot " + robots + "/panda_description/urdf/panda.urdf --spheres --max-spheres 16 "
                                  "--format json --package-path " + src("data/robots"));
  REQUIRE(r.rc == 0);
  const auto j = nlohmann::json::parse(r.out);
  std::size_t elements = 0;
  for (const auto& l : j["links"])
    for (const auto& c : l["collision"]) {
      INFO(l["name"] << " " << c["kind"]);
      REQUIRE(c.contains("sphere_set"));
      const auto& ss = c["sphere_set"];
      CHECK(ss["count"].get<std::size_t>() >= 1);
      CHECK(ss["count"].get<std::size_t>() <= 16);
      CHECK(ss["spheres"].size() == ss["count"].get<std::size_t>());
      CHECK(ss["overshoot"].get<double>() >= 0);
      for (const auto& sp : ss["spheres"]) CHECK(sp[3].get<double>() > 0);
      ++elements;
    }
  CHECK(elements == 17);
  auto t = ltlmp::test::run_ltlmp("robot " + robots + "/panda_description/urdf/panda.urdf --spheres --package-path " +
                                  src("data/robots"));
  REQUIRE(t.rc == 0);
  CHECK(t.out.find("sphere sets: ") != std::string::npos);
  auto bad = ltlmp::test::run_ltlmp("robot " + robots + "/panda_description/urdf/panda.urdf --spheres "
                                    "--sphere-overshoot 0 --package-path " + src("data/robots"));
  CHECK(bad.rc == 2);
  CHECK(bad.out.find("--sphere-overshoot") != std::string::npos);
}

TEST_CASE("bad robot descriptions exit 2 naming the file and the element", "[cli][robots]") {
  // Without a package path, package:// cannot resolve: the link and URI are named.
  auto r = ltlmp::test::run_ltlmp("robot " + robots + "/panda_description/urdf/panda.urdf");
  CHECK(r.rc == 2);
  CHECK(r.out.find("link 'panda_hand'") != std::string::npos);
  CHECK(r.out.find("unknown package 'example-robot-data'") != std::string::npos);

  // A mesh that is missing in the package.
  const std::string urdf = robots_tmp("missing_mesh.urdf");
  std::ofstream(urdf) << R"(<robot name="m"><link name="base"/>
  <link name="arm"><collision><geometry><mesh filename="package://example-robot-data/robots/none.stl"/></geometry></collision></link>
  <joint name="j" type="revolute"><parent link="base"/><child link="arm"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint></robot>)";
  r = ltlmp::test::run_ltlmp("robot " + urdf + " --package-path " + src("data/robots"));
  CHECK(r.rc == 2);
  CHECK(r.out.find("link 'arm'") != std::string::npos);
  CHECK(r.out.find("file not found") != std::string::npos);
  CHECK(r.out.find("example-robot-data/robots/none.stl") != std::string::npos);

  // SRDF naming a link the URDF lacks: a warning (srdfdom skips it too),
  // and the rest is read; --group naming the group it emptied says why.
  const std::string srdf = robots_tmp("bad.srdf");
  std::ofstream(srdf) << "<robot name='panda'><group name='arm'><chain base_link='panda_link0' "
                         "tip_link='panda_link9'/></group></robot>";
  r = ltlmp::test::run_ltlmp("robot " + robots + "/panda_description/urdf/panda.urdf --srdf " + srdf +
                             " --package-path " + src("data/robots"));
  INFO(r.out);
  CHECK(r.rc == 0);
  CHECK(r.out.find("ltlmp robot: warning: " + srdf + ": line 1: <group name='arm'>: <chain base_link='panda_link0' "
                   "tip_link='panda_link9'>: unknown link 'panda_link9'; chain skipped\n") != std::string::npos);
  CHECK(r.out.find("ltlmp robot: warning: " + srdf + ": line 1: <group name='arm'>: nothing of it is left") !=
        std::string::npos);
  CHECK(r.out.find("  arm: skipped (") != std::string::npos);
  r = ltlmp::test::run_ltlmp("robot " + robots + "/panda_description/urdf/panda.urdf --srdf " + srdf +
                             " --group arm --package-path " + src("data/robots"));
  CHECK(r.rc == 2);
  CHECK(r.out.find("--group arm: skipped: " + srdf + ": line 1: <group name='arm'>: nothing of it is left") !=
        std::string::npos);
  // An unknown group.
  r = ltlmp::test::run_ltlmp("robot " + robots + "/panda_description/urdf/panda.urdf --srdf " + robots +
                             "/panda_description/srdf/panda.srdf --group leg --package-path " + src("data/robots"));
  CHECK(r.rc == 2);
  CHECK(r.out.find("--group leg") != std::string::npos);

  // plan names the scenario key the problem is under.
  const std::string scen = robots_tmp("panda_bad_group.yaml");
  std::ostringstream text;
  text << std::ifstream(src("data/scenarios/geometry/panda_table.geometry.yaml")).rdbuf();
  std::string geometry = text.str();
  const auto at = geometry.find("group: arm");
  REQUIRE(at != std::string::npos);
  geometry.replace(at, 10, "group: hand_and_foot");
  // Paths in the geometry are relative to its own folder: made absolute.
  for (std::size_t k; (k = geometry.find("../../robots")) != std::string::npos;)
    geometry.replace(k, 12, src("data/robots"));
  const std::string gfile = robots_tmp("bad_group.geometry.yaml");
  std::ofstream(gfile) << geometry;
  std::ofstream(scen) << "name: t\nlocations:\n  - {name: T1}\n  - {name: T2}\n  - {name: T3}\n  - {name: T4}\n"
                         "  - {name: T5}\n  - {name: U1}\n  - {name: U2}\n  - {name: U3}\n  - {name: U4}\n"
                         "objects:\n  - {name: cup, at: T3}\n  - {name: can, at: U3}\n  - {name: juice, at: T2}\n"
                         "  - {name: bottle, at: U2}\n  - {name: block, at: T4}\n"
                         "geometry: {include: " + gfile + "}\n";
  r = ltlmp::test::run_ltlmp("plan " + scen + " --formula 'F(cup@T1)'");
  CHECK(r.rc == 2);
  CHECK(r.out.find("geometry.robot.group") != std::string::npos);
  CHECK(r.out.find("'hand_and_foot' is not a group") != std::string::npos);
}

TEST_CASE("panda_trays: only grasps from above reach into the trays, with side grasps alone the scene is refused "
          "naming why",
          "[planner][robots]") {
  const std::string scene = src("data/scenarios/panda_trays.yaml");
  for (int seed = 1; seed <= seeds(5); ++seed) {
    INFO("seed " << seed);
    const std::string json = robots_tmp("trays_" + std::to_string(seed) + ".json");
    auto r = ltlmp::test::run_ltlmp("plan " + scene + " --task deliver -q --seed " + std::to_string(seed) +
                                    ltlmp::test::solving_budgets() + " --json " + json);
    INFO(r.out);
    REQUIRE(r.rc == 0);
    auto p = ltlmp::planner::read_plan_file(json);
    REQUIRE(p);
    REQUIRE(!p.plan->motions.empty());
    for (const auto& m : p.plan->motions) {
      REQUIRE(m.grasp);
      CHECK(m.grasp->kind == "top");
      CHECK(m.grasp->approach[2] == Approx(-1.0).margin(1e-6));  // straight down
    }
    auto v = ltlmp::test::run_ltlmp("validate " + scene + " " + json);
    INFO(v.out);
    CHECK(v.rc == 0);
  }
  // The same scene with side grasps only: refused, the cause named.
  std::ifstream g(src("data/scenarios/geometry/panda_trays.geometry.yaml"));
  std::stringstream gs;
  gs << g.rdbuf();
  std::string geometry = gs.str();
  const auto at = geometry.find("  approach: any");
  REQUIRE(at != std::string::npos);
  geometry.replace(at, 15, "  approach: side");
  const std::string dir = src("data/scenarios/geometry");
  // (No std::regex: GCC 12 warns of its insides under the sanitizers.)
  const std::string robots = src("data/robots");
  for (auto p = geometry.find("../../robots"); p != std::string::npos; p = geometry.find("../../robots", p + robots.size()))
    geometry.replace(p, 12, robots);
  const std::string side_geometry = robots_tmp("trays_side.geometry.yaml");
  std::ofstream(side_geometry) << geometry;
  std::ifstream sc(scene);
  std::stringstream ss;
  ss << sc.rdbuf();
  std::string scenario = ss.str();
  scenario.replace(scenario.find("geometry/panda_trays.geometry.yaml"), 34, side_geometry);
  const std::string side_scene = robots_tmp("trays_side.yaml");
  std::ofstream(side_scene) << scenario;
  auto r = ltlmp::test::run_ltlmp("plan " + side_scene + " --task deliver -q");
  INFO(r.out);
  CHECK(r.rc == 2);
  CHECK(r.out.find("location 'A1' is not reachable") != std::string::npos);
  CHECK(r.out.find("fail by approach_line") != std::string::npos);
  CHECK(r.out.find("touches obstacle:tray_A1") != std::string::npos);
}
