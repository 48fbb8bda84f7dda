// The replay data the page draws: poses from ltlmp::motion's FK, objects where
// the plan puts them, the timeline, and the task's progress per step.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include <ltlmp/motion/world.hpp>
#include <ltlmp/planner/plan_file.hpp>
#include <ltlmp/scene/load.hpp>
#include <ltlmp/viewer/page.hpp>

#include "viewer_support.hpp"

using namespace ltlmp;
using test::make_plan;
using test::scenario_path;

namespace {

struct Loaded {
  std::unique_ptr<scene::Scenario> scenario;
  planner::PlanFile plan;
  std::shared_ptr<const motion::World> world;
};

Loaded load(const std::string& scenario_file, const std::filesystem::path& plan_file, bool geometry) {
  Loaded l;
  auto s = scene::load_scenario_file(scenario_path(scenario_file));
  REQUIRE(s);
  l.scenario = std::make_unique<scene::Scenario>(*s.scenario);
  auto p = planner::read_plan_file(plan_file);
  REQUIRE(p);
  l.plan = *p.plan;
  if (geometry) l.world = motion::load_world(scenario_path(scenario_file));
  return l;
}

const Loaded& baxter_phi4() {
  static const Loaded l =
      load("baxter.yaml", make_plan("baxter_phi4.json", "plan " + scenario_path("baxter.yaml") + " --task phi4"), true);
  return l;
}

// Pose [x y z qx qy qz qw] of frame f of sample k.
Eigen::Isometry3d pose_at(const nlohmann::json& poses, std::size_t frames, std::size_t k, std::size_t f) {
  const std::size_t i = (k * frames + f) * 7;
  Eigen::Quaterniond q(poses[i + 6].get<double>(), poses[i + 3].get<double>(), poses[i + 4].get<double>(),
                       poses[i + 5].get<double>());
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.linear() = q.normalized().toRotationMatrix();
  p.translation() = Eigen::Vector3d(poses[i].get<double>(), poses[i + 1].get<double>(), poses[i + 2].get<double>());
  return p;
}

bool near(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double tol) {
  return (a.translation() - b.translation()).norm() < tol && (a.linear() - b.linear()).norm() < tol;
}

}  // namespace

TEST_CASE("viewer: every motion waypoint is a sample whose frames are motion's FK", "[viewer]") {
  const auto& l = baxter_phi4();
  REQUIRE(l.plan.status == "solved");
  const auto j = nlohmann::json::parse(viewer::replay_json(*l.scenario, l.plan, l.world.get()));
  REQUIRE(j["mode"] == "3d");
  const auto& smp = j["samples"];
  const std::size_t dof = l.world->robot.dof(), F = j["scene"]["robot"]["frames"].get<std::size_t>();
  REQUIRE(l.world->fingers);
  REQUIRE(F == dof + 2 + 2);  // chain frames, the two fingers, the tool
  const std::size_t n = smp["t"].size();
  REQUIRE(smp["poses"].size() == n * F * 7);
  REQUIRE(smp["step"].size() == n);

  // Walk the samples in order, finding each waypoint of each motion.
  std::vector<Eigen::Isometry3d> frames(dof + 1);
  std::size_t k = 0, found = 0, total = 0;
  for (const auto& m : l.plan.motions) {
    for (const auto& q : m.path) {
      ++total;
      l.world->robot.forward(q, frames);
      const Eigen::Isometry3d tool = l.world->base_pose * frames[dof] * l.world->robot.tool_offset();
      for (; k < n; ++k) {
        bool all = near(pose_at(smp["poses"], F, k, F - 1), tool, 1e-5);
        for (std::size_t f = 0; all && f <= dof; ++f)
          all = near(pose_at(smp["poses"], F, k, f), l.world->base_pose * frames[f], 1e-5);
        if (all) break;
      }
      if (k < n) ++found;
    }
  }
  CHECK(total > 20);
  CHECK(found == total);

  // The fingers are drawn where CollisionScene has them: while an object is
  // held, the two finger frames are apart by its width less the URDF's gap
  // (each slides by half along the closing axis); empty, they coincide.
  std::size_t held_samples = 0;
  for (std::size_t s = 0; s < n; ++s) {
    const Eigen::Vector3d a = pose_at(smp["poses"], F, s, dof + 1).translation(),
                          b = pose_at(smp["poses"], F, s, dof + 2).translation();
    const int h = smp["held"][s].get<int>();
    if (h < 0) continue;
    ++held_samples;
    const double want = std::abs(l.world->object_width(static_cast<std::size_t>(h)) - l.world->fingers->rest_opening);
    REQUIRE((a - b).norm() == Approx(want).margin(1e-5));
  }
  CHECK(held_samples > 10);

  // Time runs forward; steps are in order and cover the duration.
  const auto& t = smp["t"];
  for (std::size_t i = 1; i < n; ++i) REQUIRE(t[i].get<double>() >= t[i - 1].get<double>());
  CHECK(std::abs(t[n - 1].get<double>() - j["duration"].get<double>()) < 1e-5);
  const auto& steps = j["steps"];
  REQUIRE(steps.size() == l.plan.steps.size());
  for (std::size_t i = 0; i < steps.size(); ++i) {
    CHECK(steps[i]["t1"].get<double>() >= steps[i]["t0"].get<double>());
    if (i) CHECK(steps[i]["t0"].get<double>() >= steps[i - 1]["t0"].get<double>() - 1e-9);
  }
  // While a HOLD step is shown, its object rides in the gripper.
  for (std::size_t i = 0; i < n; ++i) {
    const auto& st = steps[smp["step"][i].get<std::size_t>()];
    if (st["action"] == "HOLD") REQUIRE(smp["held"][i] == st["holding"]);
    if (st["action"] == "MOVE") REQUIRE(smp["held"][i] == -1);
  }
}

TEST_CASE("viewer: resting poses are the world's and the task is done at the end", "[viewer]") {
  const auto& l = baxter_phi4();
  const auto j = nlohmann::json::parse(viewer::replay_json(*l.scenario, l.plan, l.world.get()));
  const auto& objs = j["scene"]["objects"];
  REQUIRE(objs.size() == l.world->objects.size());
  for (std::size_t o = 0; o < objs.size(); ++o)
    for (std::size_t loc = 0; loc < l.world->locations.size(); ++loc) {
      const auto& p = objs[o]["rest"][loc];
      const Eigen::Vector3d c = l.world->resting_pose(loc, o).translation();
      CHECK((Eigen::Vector3d(p[0].get<double>(), p[1].get<double>(), p[2].get<double>()) - c).norm() < 1e-6);
    }
  const auto& last = j["steps"].back();
  CHECK(last["accepting"] == true);
  for (const auto& c : last["conjuncts"]) CHECK(c == "done");
  CHECK(j["steps"].front()["accepting"] == false);
  // The last step's placements are the plan's.
  for (const auto& [object, at] : l.plan.steps.back().objects) {
    const auto o = *l.scenario->object_index(object);
    CHECK(j["nodes"][last["at"][o].get<std::size_t>()] == at);
  }
}

TEST_CASE("viewer: PR2-2 k = 4 task-level guide, conjuncts ticked off as the snack reaches each customer",
          "[viewer]") {
  const std::string file = "generated/pr2_2_k4.yaml";
  const auto plan = make_plan("pr2_2_k4.json", "task-plan " + scenario_path(file) + " --task phi3 --search astar");
  const auto l = load(file, plan, false);
  const auto j = nlohmann::json::parse(viewer::replay_json(*l.scenario, l.plan, nullptr));
  REQUIRE(j["mode"] == "schematic");
  REQUIRE(j["conjuncts"].size() == 4);
  CHECK(j["layout"]["nodes"].size() == l.scenario->num_nodes());
  CHECK(j["layout"]["edges"].size() == l.scenario->num_locations());  // the star around I

  // Independently: conjunct "F snack@cusK" is done from the first step with
  // the snack on a cusK location on.
  const auto snack = *l.scenario->object_index("snack");
  const auto& steps = j["steps"];
  for (std::size_t c = 0; c < 4; ++c) {
    const std::string text = j["conjuncts"][c];
    const std::string label = text.substr(text.find('@') + 1);
    bool reached = false;
    for (std::size_t i = 0; i < steps.size(); ++i) {
      const int at = steps[i]["at"][snack];
      if (at >= 0 && l.scenario->has_label(static_cast<std::uint32_t>(at), label)) reached = true;
      INFO(text << " at step " << i);
      CHECK(steps[i]["conjuncts"][c] == (reached ? "done" : "open"));
    }
    CHECK(reached);
  }
  // The whole formula holds exactly when all four do.
  for (const auto& st : steps) {
    bool all = true;
    for (const auto& c : st["conjuncts"]) all = all && c == "done";
    CHECK(st["accepting"] == all);
  }
}

TEST_CASE("viewer: a two-arm guide replays every arm's end effector and held object", "[viewer][multi]") {
  const std::string file = "two_arms/handoff.yaml";
  const auto plan = make_plan("handoff.json", "task-plan " + scenario_path(file) + " --task deliver");
  const auto l = load(file, plan, false);
  const auto j = nlohmann::json::parse(viewer::replay_json(*l.scenario, l.plan, nullptr));
  REQUIRE(j["arms"].size() == 2);
  CHECK(j["arms"][0]["name"] == "left");
  CHECK(j["arms"][1]["start"] == *l.scenario->node_index("IR"));
  const auto cup = 0;
  bool right_had_it = false;
  for (std::size_t i = 0; i < j["steps"].size(); ++i) {
    const auto& st = j["steps"][i];
    REQUIRE(st["arms"].size() == 2);
    // The plan file's parts, by index: the acting arm's is the step's own.
    const auto& p = l.plan.steps[i];
    for (std::size_t k = 0; k < 2; ++k) CHECK(st["arms"][k]["ee"] == *l.scenario->node_index(p.arms[k].ee));
    const std::size_t k = st["arm"];
    CHECK(st["ee"] == st["arms"][k]["ee"]);
    right_had_it = right_had_it || st["arms"][1]["holding"] == cup;
    if (st["arms"][0]["holding"] == cup) CHECK(st["arms"][1]["holding"] == -1);
    // The schedule's times, as the plan file has them.
    REQUIRE(p.start);
    CHECK(st["when"][0] == *p.start);
    CHECK(st["when"][1] == *p.end);
  }
  CHECK(right_had_it);
  CHECK(l.plan.steps.back().end == 6.0);   // the makespan: the arms at once
}

TEST_CASE("viewer: an LTLf safety conjunct the plan breaks is marked failed", "[viewer]") {
  const auto plan = make_plan("pr2_1_phi1.json", "task-plan " + scenario_path("pr2_1.yaml") + " --task phi1");
  auto l = load("pr2_1.yaml", plan, false);
  // The PR2-1 phi1 guide parks the snack on B1 (cus2) to clear A1.
  l.plan.formula = "F(drink1@cus1) & G(!snack@cus2)";
  l.plan.semantics = "ltlf";
  const auto j = nlohmann::json::parse(viewer::replay_json(*l.scenario, l.plan, nullptr));
  REQUIRE(j["conjuncts"].size() == 2);
  std::size_t g = j["conjuncts"][0].get<std::string>().rfind("G", 0) == 0 ? 0 : 1;
  const auto snack = *l.scenario->object_index("snack");
  bool broken = false;
  for (const auto& st : j["steps"]) {
    const int at = st["at"][snack];
    if (at >= 0 && l.scenario->has_label(static_cast<std::uint32_t>(at), "cus2")) broken = true;
    CHECK(st["conjuncts"][g] == (broken ? "failed" : "done"));
    if (broken) CHECK(st["accepting"] == false);
  }
  CHECK(broken);
}

TEST_CASE("viewer: a plan that does not belong to the scenario is refused with the reason", "[viewer]") {
  const auto& l = baxter_phi4();
  auto refused = [&](planner::PlanFile p, const std::string& what, const motion::World* w) {
    try {
      (void)viewer::replay_json(*l.scenario, p, w);
      FAIL("accepted a plan with " << what);
    } catch (const viewer::PlanMismatch& e) {
      INFO(e.what());
      CHECK(std::string(e.what()).find(what) != std::string::npos);
    }
  };
  auto p = l.plan;
  p.steps[3].objects[0].first = "mug";
  refused(p, "unknown object 'mug'", l.world.get());
  p = l.plan;
  p.steps[2].ee = "L9";
  refused(p, "'L9'", l.world.get());
  p = l.plan;
  p.steps[1].objects.pop_back();
  refused(p, "is missing", l.world.get());
  p = l.plan;
  p.joints.pop_back();
  refused(p, "6 joint names, but the robot of scenario 'baxter' has 7", l.world.get());
  p = l.plan;
  p.joints[2] = "elbow";
  refused(p, "joint 2 is 'elbow'", l.world.get());
  p = l.plan;
  REQUIRE(p.motions.size() > 1);
  p.motions[1].path[0].push_back(0.0);
  refused(p, "motion 1: waypoint 0 has 8 joint values", l.world.get());
  p = l.plan;
  p.formula = "F(can@attic)";
  refused(p, "attic", l.world.get());
  refused(l.plan, "has no geometry", nullptr);
  // The schematic of the same plan needs no world.
  viewer::PageOptions o;
  o.schematic = true;
  CHECK(nlohmann::json::parse(viewer::replay_json(*l.scenario, l.plan, nullptr, o))["mode"] == "schematic");
}

TEST_CASE("viewer: the page is one file that fetches nothing", "[viewer]") {
  const auto& l = baxter_phi4();
  const std::string page = viewer::page_html(*l.scenario, l.plan, l.world.get());
  CHECK(page.rfind("<!doctype html>", 0) == 0);
  CHECK(page.find("@DATA@") == std::string::npos);
  CHECK(page.find("REVISION=\"111\"") != std::string::npos);  // three.js inlined
  CHECK(page.find("THREE.OrbitControls") != std::string::npos);
  CHECK(page.find("window.ltlmpViewer") != std::string::npos);
  CHECK(page.find("<script src") == std::string::npos);
  CHECK(page.find("<link") == std::string::npos);
  CHECK(page.find("import(") == std::string::npos);
  // The data block cannot end its <script> early.
  const auto data = page.find("id=\"ltlmp-data\">");
  REQUIRE(data != std::string::npos);
  const auto end = page.find("</script>", data);
  CHECK(nlohmann::json::parse(page.substr(data + 16, end - data - 16))["scenario"] == "baxter");
}

TEST_CASE("ltlmp view: writes the page, refuses foreign plans with exit 2", "[viewer][cli]") {
  const auto plan = make_plan("baxter_phi4_cli.json", "plan " + scenario_path("baxter.yaml") + " --task phi4 --html " +
                                                           test::viewer_tmp("direct.html").string());
  const auto out = test::viewer_tmp("view.html");
  auto r = test::run_ltlmp("view " + scenario_path("baxter.yaml") + " " + plan.string() + " -o " + out.string());
  INFO(r.out);
  REQUIRE(r.rc == 0);
  CHECK(r.out.find("3D replay") != std::string::npos);
  CHECK(std::filesystem::file_size(out) > 500000);
  // `plan --html` writes the same page as `view` of its JSON, byte for byte.
  auto slurp = [](const std::filesystem::path& f) {
    std::ifstream in(f, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  };
  CHECK(slurp(out) == slurp(test::viewer_tmp("direct.html")));

  r = test::run_ltlmp("view " + scenario_path("pr2_1.yaml") + " " + plan.string() + " -o " + out.string());
  CHECK(r.rc == 2);
  CHECK(r.out.find("ltlmp view: plan: step 0") != std::string::npos);
  r = test::run_ltlmp("view " + scenario_path("generated/pr2_2_k2.yaml") + " " + plan.string() + " -o " + out.string());
  CHECK(r.rc == 2);
  r = test::run_ltlmp("view " + scenario_path("baxter.yaml") + " /nonexistent.json -o " + out.string());
  CHECK(r.rc == 2);
  r = test::run_ltlmp("view " + scenario_path("baxter.yaml") + " " + plan.string() + " -o /nonexistent/dir/x.html");
  CHECK(r.rc == 2);
  CHECK(r.out.find("cannot write") != std::string::npos);
  // A task-level guide: the schematic.
  const auto tp = make_plan("k8.json", "task-plan " + scenario_path("generated/pr2_2_k8.yaml") +
                                           " --task phi3 --search astar --html " + test::viewer_tmp("k8.html").string());
  r = test::run_ltlmp("view " + scenario_path("generated/pr2_2_k8.yaml") + " " + tp.string() + " -o " + out.string());
  CHECK(r.rc == 0);
  CHECK(r.out.find("schematic replay") != std::string::npos);
}

TEST_CASE("replay: an infeasible plan's explanation reaches the panel's data", "[viewer]") {
  auto loaded = scene::load_scenario_file(std::string(LTLMP_SOURCE_DIR) + "/data/scenarios/pr2_1.yaml");
  REQUIRE(loaded);
  planner::PlanFile p;
  p.status = "infeasible";
  p.formula = "F(snack@cus1 & tipjar@cus1 & drink1@cus1)";
  p.cost.reset();
  p.explanation = planner::PlanExplanation{"F(snack@cus1 & tipjar@cus1 & drink1@cus1) cannot be achieved",
                                          {"F(snack@cus1 & tipjar@cus1 & drink1@cus1)"}, {"a fact"}, true, {}};
  const auto j = nlohmann::json::parse(viewer::replay_json(*loaded.scenario, p, nullptr));
  CHECK(j["status"] == "infeasible");
  REQUIRE(j.contains("explanation"));
  CHECK(j["explanation"]["text"] == p.explanation->text);
  CHECK(j["explanation"]["facts"][0] == "a fact");
  p.explanation.reset();
  CHECK_FALSE(nlohmann::json::parse(viewer::replay_json(*loaded.scenario, p, nullptr)).contains("explanation"));
}
