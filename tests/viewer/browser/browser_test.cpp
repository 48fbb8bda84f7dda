// The plan viewer in a real browser: Debian's headless chromium opens the
// pages `ltlmp` writes (WebGL on SwiftShader) and the test reads the page's
// state through window.ltlmpViewer. Screenshots go to the artifacts folder
// (LTLMP_VIEWER_ARTIFACTS, default BUILD/viewer_artifacts). Without a
// chromium the cases print "skipped: chromium not found" (CTest counts them
// as skipped).
#include <algorithm>
#include <catch2/catch.hpp>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <thread>

#include <ltlmp/motion/mesh.hpp>
#include <ltlmp/motion/reach_map.hpp>
#include <ltlmp/motion/world.hpp>
#include <ltlmp/planner/plan_file.hpp>
#include <ltlmp/scene/load.hpp>
#include <ltlmp/viewer/map_page.hpp>

#include "../viewer_support.hpp"
#include "cdp.hpp"

using namespace ltlmp;
using test::scenario_path;

namespace {

std::filesystem::path artifacts() {
  const char* env = std::getenv("LTLMP_VIEWER_ARTIFACTS");
  std::filesystem::path dir = env && *env ? env : std::filesystem::path(LTLMP_BINARY_DIR) / "viewer_artifacts";
  std::filesystem::create_directories(dir);
  return dir;
}

struct Session {
  std::unique_ptr<test::Chromium> browser;
  std::filesystem::path profile;
  explicit Session(const std::string& exe, const std::string& name) {
    profile = test::viewer_tmp("profile-" + name);
    std::filesystem::remove_all(profile);
    browser = std::make_unique<test::Chromium>(exe, profile, artifacts() / (name + ".chromium.log"));
  }
  ~Session() {
    browser.reset();
    std::error_code ec;
    std::filesystem::remove_all(profile, ec);
  }
};

// The page of `args` (a plan or task-plan command line with --html).
std::filesystem::path page(const std::string& name, const std::string& args) {
  const auto html = test::viewer_tmp(name + ".html");
  test::make_plan(name + ".json", args + " --html " + html.string());
  return html;
}

void open_paused(test::Tab& tab, const std::filesystem::path& html) {
  tab.open("file://" + html.string() + "#paused");
  tab.wait_for("window.ltlmpViewer && window.ltlmpViewer.state().rendered > 0");
}

// A browser session with one 1280 x 800 tab on `html`, opened paused.
struct OpenPage {
  Session session;
  test::Tab tab;
  OpenPage(const std::string& exe, const std::string& name, const std::filesystem::path& html)
      : session(exe, name), tab(*session.browser, 1280, 800) {
    open_paused(tab, html);
  }
};

// Final placements of the plan file: object -> location name.
std::map<std::string, std::string> final_placements(const std::filesystem::path& plan_json) {
  auto p = planner::read_plan_file(plan_json);
  REQUIRE(p);
  REQUIRE_FALSE(p.plan->steps.empty());
  std::map<std::string, std::string> out;
  for (const auto& [o, at] : p.plan->steps.back().objects) out[o] = at;
  return out;
}

// No console error, uncaught exception or error log entry in the tab so far.
void check_no_errors(const test::Tab& tab) {
  const auto errors = tab.errors();
  for (const auto& e : errors) UNSCOPED_INFO(e);
  CHECK(errors.empty());
}

#define REQUIRE_CHROMIUM(exe)                                  \
  const auto exe##_found = test::find_chromium();              \
  if (!exe##_found) {                                          \
    std::cout << "skipped: chromium not found" << std::endl;  \
    return;                                                    \
  }                                                            \
  const std::string exe = *exe##_found

}  // namespace

TEST_CASE("viewer in chromium: Baxter phi4 replays without errors and ends where the plan does", "[viewer][browser]") {
  REQUIRE_CHROMIUM(exe);
  const auto html = page("browser_baxter_phi4", "plan " + scenario_path("baxter.yaml") + " --task phi4");
  OpenPage opened(exe, "baxter_phi4", html);
  auto& tab = opened.tab;
  CHECK(tab.eval("ltlmpViewer.mode") == "3d");
  const double duration = tab.eval("ltlmpViewer.duration").get<double>();
  REQUIRE(duration > 1);

  // Not blank: many colours, a good part of it not background.
  tab.eval("ltlmpViewer.seek(0)");
  const auto p0 = tab.eval("ltlmpViewer.pixels()");
  INFO(p0.dump());
  CHECK(p0["distinct"].get<int>() > 50);
  CHECK(p0["foreground"].get<double>() > 0.05);
  tab.screenshot(artifacts() / "baxter_phi4_start.png");

  // The picture changes between two moments of the animation.
  tab.eval("ltlmpViewer.seek(ltlmpViewer.duration * 0.3)");
  const auto p1 = tab.eval("ltlmpViewer.pixels()");
  INFO(p1.dump());
  CHECK(p1["hash"] != p0["hash"]);
  CHECK(p1["changed"].get<double>() > 0.001);
  tab.screenshot(artifacts() / "baxter_phi4_middle.png");
  auto mid = tab.eval("ltlmpViewer.state()");
  CHECK(mid["step"].get<int>() > 0);

  // Stepping moves by one guide step.
  const int before = tab.eval("ltlmpViewer.state().step").get<int>();
  tab.eval("ltlmpViewer.stepForward()");
  CHECK(tab.eval("ltlmpViewer.state().step").get<int>() == before + 1);
  tab.eval("ltlmpViewer.stepBack()");
  CHECK(tab.eval("ltlmpViewer.state().step").get<int>() == before);

  // Scrubbed to the end: every object where the plan leaves it, at the
  // world's resting pose (computed here by ltlmp::motion, not by the page).
  tab.eval("ltlmpViewer.seek(ltlmpViewer.duration)");
  tab.screenshot(artifacts() / "baxter_phi4_end.png");
  const auto end = tab.eval("ltlmpViewer.state()");
  INFO(end.dump());
  motion::LoadOptions lo;
  lo.compute_images = false;
  const auto world = motion::load_world(scenario_path("baxter.yaml"), lo);
  const auto expected = final_placements(test::viewer_tmp("browser_baxter_phi4.json"));
  REQUIRE(end["objects"].size() == expected.size());
  for (const auto& [object, at] : expected) {
    CHECK(end["objects"][object]["at"] == at);
    const Eigen::Vector3d c = world->resting_pose(*world->location_index(at), *world->object_index(object)).translation();
    const auto& p = end["objects"][object]["position"];
    CHECK(std::abs(p[0].get<double>() - c.x()) < 1e-4);
    CHECK(std::abs(p[1].get<double>() - c.y()) < 1e-4);
    CHECK(std::abs(p[2].get<double>() - c.z()) < 1e-4);
  }
  CHECK(end["accepting"] == true);
  for (const auto& c : end["conjuncts"]) CHECK(c["status"] == "done");

  // Playing advances time and renders frames.
  const int frames = tab.eval("ltlmpViewer.state().rendered").get<int>();
  tab.eval("ltlmpViewer.seek(0); ltlmpViewer.setSpeed(4); ltlmpViewer.play()");
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  const auto playing = tab.eval("ltlmpViewer.state()");
  CHECK(playing["time"].get<double>() > 0);
  CHECK(playing["rendered"].get<int>() > frames + 2);

  check_no_errors(tab);
}

TEST_CASE("viewer in chromium: PR2-1 phi1 in 3D and the PR2-2 k = 8 guide as a schematic", "[viewer][browser]") {
  REQUIRE_CHROMIUM(exe);
  const auto pr2 = page("browser_pr2_1_phi1", "plan " + scenario_path("pr2_1.yaml") + " --task phi1");
  const auto k8 = page("browser_pr2_2_k8", "task-plan " + scenario_path("generated/pr2_2_k8.yaml") +
                                               " --task phi3 --search astar");
  Session s(exe, "pr2");
  test::Tab tab(*s.browser, 1280, 800);

  open_paused(tab, pr2);
  CHECK(tab.eval("ltlmpViewer.mode") == "3d");
  const char* moments[] = {"start", "middle", "end"};
  for (int k = 0; k < 3; ++k) {
    tab.eval("ltlmpViewer.seek(ltlmpViewer.duration * " + std::to_string(k * 0.5) + ")");
    tab.screenshot(artifacts() / (std::string("pr2_1_phi1_") + moments[k] + ".png"));
  }
  auto end = tab.eval("ltlmpViewer.state()");
  for (const auto& [object, at] : final_placements(test::viewer_tmp("browser_pr2_1_phi1.json")))
    CHECK(end["objects"][object]["at"] == at);

  open_paused(tab, k8);
  CHECK(tab.eval("ltlmpViewer.mode") == "schematic");
  tab.eval("ltlmpViewer.seek(ltlmpViewer.duration * 0.4)");
  const auto p = tab.eval("ltlmpViewer.pixels()");
  CHECK(p["distinct"].get<int>() > 20);
  tab.screenshot(artifacts() / "pr2_2_k8_schematic.png");
  tab.eval("ltlmpViewer.seek(ltlmpViewer.duration)");
  end = tab.eval("ltlmpViewer.state()");
  for (const auto& [object, at] : final_placements(test::viewer_tmp("browser_pr2_2_k8.json")))
    CHECK(end["objects"][object]["at"] == at);
  CHECK(end["conjuncts"].size() == 8);
  CHECK(end["accepting"] == true);

  check_no_errors(tab);
}

TEST_CASE("viewer in chromium: PR2-1 phi2 page size, time to first frame, frame rate", "[viewer][browser][measure]") {
  REQUIRE_CHROMIUM(exe);
  const auto html = page("browser_pr2_1_phi2", "plan " + scenario_path("pr2_1.yaml") + " --task phi2");
  Session s(exe, "measure");
  test::Tab tab(*s.browser, 1280, 800);
  open_paused(tab, html);
  const double first = tab.eval("ltlmpViewer.state().firstFrameMs").get<double>();
  tab.eval("ltlmpViewer.seek(0); ltlmpViewer.play()");
  const int f0 = tab.eval("ltlmpViewer.state().rendered").get<int>();
  const auto t0 = std::chrono::steady_clock::now();
  std::this_thread::sleep_for(std::chrono::seconds(3));
  const int f1 = tab.eval("ltlmpViewer.state().rendered").get<int>();
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double fps = (f1 - f0) / secs;
  const auto bytes = std::filesystem::file_size(html);
  std::ofstream(artifacts() / "pr2_1_phi2_measure.json")
      << nlohmann::json{{"page_bytes", bytes}, {"first_frame_ms", first}, {"fps", fps}}.dump(2) << "\n";
  std::cout << "PR2-1 phi2 page: " << bytes << " bytes, first frame " << first << " ms after navigation start, "
            << fps << " frames/s while playing (1280x800, SwiftShader)" << std::endl;
  CHECK(first > 0);
  CHECK(f1 > f0);
  check_no_errors(tab);
}

namespace {

// World-space bounding box of a mesh shape's vertices placed by `pose`.
Eigen::AlignedBox3d placed_box(const motion::Mesh& m, const Eigen::Isometry3d& pose) {
  Eigen::AlignedBox3d box;
  for (const auto& v : m.vertices) box.extend(pose * v);
  return box;
}

// Every robot mesh the page draws, by owner ("link NAME"): its box in the
// world as drawn, against the box of the Mesh placed by `frame_pose(body)`.
template <typename FramePose>
void check_link_boxes(const nlohmann::json& shapes, const motion::World& w, FramePose frame_pose, double tol) {
  std::size_t checked = 0;
  for (const auto& body : w.robot.bodies())
    for (const auto& sh : body.shapes) {
      if (sh.kind != motion::Shape::Kind::mesh) continue;
      const auto want = placed_box(*sh.mesh, frame_pose(body) * sh.pose);
      std::size_t found = 0;
      for (const auto& s : shapes) {
        if (s["owner"] != "link " + body.link) continue;
        ++found;
        INFO(body.link << ": drawn " << s.dump() << ", expected min " << want.min().transpose() << " max "
                       << want.max().transpose());
        for (int k = 0; k < 3; ++k) {
          CHECK(std::abs(s["min"][k].get<double>() - want.min()[k]) < tol);
          CHECK(std::abs(s["max"][k].get<double>() - want.max()[k]) < tol);
        }
      }
      CHECK(found == 1);
      ++checked;
    }
  CHECK(checked == 9);
}

}  // namespace

TEST_CASE("viewer in chromium: the Panda's STL link meshes are drawn, each where motion's FK puts it",
          "[viewer][browser]") {
  REQUIRE_CHROMIUM(exe);
  const auto html = page("browser_panda_deliver", "plan " + scenario_path("panda_table.yaml") + " --task deliver");
  std::cout << "Panda table deliver page: " << std::filesystem::file_size(html) << " bytes" << std::endl;
  Session s(exe, "panda_table");
  test::Tab tab(*s.browser, 1280, 800);
  open_paused(tab, html);
  REQUIRE(tab.eval("ltlmpViewer.mode") == "3d");
  motion::LoadOptions lo;
  lo.compute_images = false;
  const auto world = motion::load_world(scenario_path("panda_table.yaml"), lo);
  const auto& w = *world;

  // The mesh table as drawn: the nine STL meshes, each one geometry with
  // the Mesh's vertex and triangle counts, used by one link each.
  tab.eval("ltlmpViewer.seek(0)");
  const auto m = tab.eval("ltlmpViewer.meshes()");
  std::map<std::string, const motion::Mesh*> by_name;
  for (const auto& body : w.robot.bodies())
    for (const auto& sh : body.shapes)
      if (sh.kind == motion::Shape::Kind::mesh)
        by_name[std::filesystem::path(sh.mesh->source).filename().string()] = sh.mesh.get();
  REQUIRE(by_name.size() == 9);
  REQUIRE(m["entries"].size() == 9);
  for (const auto& e : m["entries"]) {
    INFO(e.dump());
    const auto it = by_name.find(e["name"].get<std::string>());
    REQUIRE(it != by_name.end());
    CHECK(e["hull"] == false);
    CHECK(e["vertices"] == it->second->vertices.size());
    CHECK(e["triangles"] == it->second->triangles.size());
    CHECK(e["uses"] == 1);
  }
  REQUIRE(m["shapes"].size() == 9);

  // At the start (the home configuration), each link's mesh covers the box
  // that motion's forward kinematics gives it: not exploded, not rotated
  // (float32 vertices, poses rounded to 1e-6).
  std::vector<Eigen::Isometry3d> frames(w.robot.dof() + 1);
  w.robot.forward(w.home, frames);
  check_link_boxes(m["shapes"], w, [&](const motion::Body& b) { return w.base_pose * frames[b.frame]; }, 1e-4);

  const auto p0 = tab.eval("ltlmpViewer.pixels()");
  INFO(p0.dump());
  CHECK(p0["distinct"].get<int>() > 50);
  CHECK(p0["foreground"].get<double>() > 0.05);

  // Mid-plan, between samples: each mesh rides its chain frame as drawn.
  tab.eval("ltlmpViewer.seek(ltlmpViewer.duration * 0.3)");
  const auto mid = tab.eval("ltlmpViewer.meshes()");
  const auto drawn = tab.eval("ltlmpViewer.state().frames");
  REQUIRE(drawn.size() == w.robot.dof() + 2 + 2);
  check_link_boxes(mid["shapes"], w, [&](const motion::Body& b) { return test::page_pose(drawn[b.frame]); }, 1e-4);
  const auto p1 = tab.eval("ltlmpViewer.pixels()");
  CHECK(p1["changed"].get<double>() > 0.001);
  tab.screenshot(artifacts() / "panda_table_middle.png");

  check_no_errors(tab);
}

TEST_CASE("viewer in chromium: panda_scan's point clouds are drawn, without errors", "[viewer][browser]") {
  REQUIRE_CHROMIUM(exe);
  const auto html = page("browser_panda_scan", "plan " + scenario_path("panda_scan.yaml") + " --task deliver --collision spheres");
  OpenPage opened(exe, "panda_scan", html);
  auto& tab = opened.tab;
  REQUIRE(tab.eval("ltlmpViewer.mode") == "3d");
  tab.eval("ltlmpViewer.seek(0)");
  const auto p0 = tab.eval("ltlmpViewer.pixels()");
  INFO(p0.dump());
  CHECK(p0["distinct"].get<int>() > 50);
  CHECK(p0["foreground"].get<double>() > 0.05);
  tab.screenshot(artifacts() / "panda_scan_start.png");
  check_no_errors(tab);
}

TEST_CASE("viewer in chromium: two arms hand the bottle over, and it ends where the plan leaves it",
          "[viewer][browser][arms]") {
  REQUIRE_CHROMIUM(exe);
  const auto html = page("browser_two_arms", "plan " + scenario_path("two_arms/baxter_handoff.yaml") +
                                                 " --task there_and_back");
  Session s(exe, "two_arms");
  test::Tab tab(*s.browser, 1280, 800);
  open_paused(tab, html);
  CHECK(tab.eval("ltlmpViewer.mode") == "3d");
  motion::LoadOptions lo;
  lo.compute_images = false;
  const auto world = motion::load_world(scenario_path("two_arms/baxter_handoff.yaml"), lo);
  // Halfway the bottle is in some gripper or on the table; at the end back at A.
  tab.eval("ltlmpViewer.seek(ltlmpViewer.duration * 0.5)");
  tab.screenshot(artifacts() / "two_arms_middle.png");
  tab.eval("ltlmpViewer.seek(ltlmpViewer.duration)");
  tab.screenshot(artifacts() / "two_arms_end.png");
  const auto end = tab.eval("ltlmpViewer.state()");
  INFO(end.dump());
  for (const auto& [object, at] : final_placements(test::viewer_tmp("browser_two_arms.json"))) {
    CHECK(end["objects"][object]["at"] == at);
    const Eigen::Vector3d c = world->resting_pose(*world->location_index(at), *world->object_index(object)).translation();
    const auto& p = end["objects"][object]["position"];
    CHECK(std::abs(p[0].get<double>() - c.x()) < 1e-4);
    CHECK(std::abs(p[1].get<double>() - c.y()) < 1e-4);
  }
  // Somewhere on the way a gripper carries it, lifted off the table.
  bool carried = false;
  for (int k = 1; k < 20 && !carried; ++k) {
    tab.eval("ltlmpViewer.seek(ltlmpViewer.duration * " + std::to_string(k / 20.0) + ")");
    const auto st = tab.eval("ltlmpViewer.state()");
    carried = st["objects"]["bottle"]["at"] == "gripper" &&
              st["objects"]["bottle"]["position"][2].get<double>() > -0.18 + 0.11 + 0.02;
  }
  CHECK(carried);
  CHECK(end["accepting"] == true);
  check_no_errors(tab);
}

TEST_CASE("viewer in chromium: two arms moving at once end where the plan leaves their objects",
          "[viewer][browser][arms]") {
  REQUIRE_CHROMIUM(exe);
  const auto html = page("browser_two_arms_at_once", "plan " + scenario_path("two_arms/baxter_handoff.yaml") +
                                                         " --task at_once");
  const auto plan = planner::read_plan_file(test::viewer_tmp("browser_two_arms_at_once.json"));
  REQUIRE(plan);
  CHECK(std::any_of(plan.plan->motions.begin(), plan.plan->motions.end(),
                    [](const planner::PlanMotion& m) { return m.with_previous; }));
  Session s(exe, "two_arms_at_once");
  test::Tab tab(*s.browser, 1280, 800);
  open_paused(tab, html);
  CHECK(tab.eval("ltlmpViewer.mode") == "3d");
  tab.eval("ltlmpViewer.seek(ltlmpViewer.duration * 0.3)");
  tab.screenshot(artifacts() / "two_arms_at_once.png");
  tab.eval("ltlmpViewer.seek(ltlmpViewer.duration)");
  const auto end = tab.eval("ltlmpViewer.state()");
  INFO(end.dump());
  for (const auto& [object, at] : final_placements(test::viewer_tmp("browser_two_arms_at_once.json")))
    CHECK(end["objects"][object]["at"] == at);
  CHECK(end["accepting"] == true);
  check_no_errors(tab);
}

TEST_CASE("viewer in chromium: the Panda table's reachability map, a disc per record in its class's colour, "
          "the cause on hover and click",
          "[viewer][browser][map]") {
  REQUIRE_CHROMIUM(exe);
  const auto html = test::viewer_tmp("browser_panda_map.html");
  const auto r = test::run_ltlmp("reach " + scenario_path("panda_table.yaml") + " --html " + html.string());
  INFO(r.out);
  REQUIRE(r.rc == 0);
  std::cout << "Panda table reachability map page: " << std::filesystem::file_size(html) << " bytes" << std::endl;
  // The records, computed here by the library (the page's are the CLI's).
  motion::LoadOptions lo;
  lo.compute_images = false;
  const auto world = motion::load_world(scenario_path("panda_table.yaml"), lo);
  const auto map = motion::reach_map(*world);
  REQUIRE(map.points.size() > 100);

  Session s(exe, "panda_map");
  test::Tab tab(*s.browser, 1280, 800);
  open_paused(tab, html);
  REQUIRE(tab.eval("ltlmpViewer.mode") == "3d");
  CHECK(tab.eval("ltlmpViewer.steps") == 0);
  tab.eval("ltlmpViewer.seek(0)");
  const auto m = tab.eval("ltlmpViewer.map()");
  REQUIRE(m.is_object());
  REQUIRE(m["discs"].size() == map.points.size());
  std::map<std::string, int> want;
  std::size_t on_screen = 0, as_drawn = 0;
  for (std::size_t k = 0; k < map.points.size(); ++k) {
    const auto& d = m["discs"][k];
    const auto& p = map.points[k];
    const std::string c = motion::map_class(p);
    ++want[c];
    INFO(p.name << ": " << d.dump());
    CHECK(d["point"] == k);
    CHECK(d["class"] == c);  // by the colour it is drawn in
    CHECK(d["colour"] == viewer::map_colour(c));
    for (int i = 0; i < 3; ++i) CHECK(std::abs(d["position"][i].get<double>() - p.xyz[i]) < 1e-3);
    if (!d["drawn"].is_null()) {
      ++on_screen;
      as_drawn += d["drawn"] == d["colour"];
    }
  }
  for (const char* c : {"both", "top", "side", "neither"}) CHECK(m["counts"][c] == want[c]);
  CHECK(m["counts"]["other"] == 0);
  CHECK(want["neither"] > 0);
  CHECK(want["both"] + want["side"] > 0);
  // Most discs show their colour where they are (some hide under the robot
  // or a location's disc).
  INFO(as_drawn << " of " << on_screen << " discs on screen drawn in their colour");
  CHECK(on_screen * 10 >= map.points.size() * 9);
  CHECK(as_drawn * 10 >= on_screen * 6);
  // The legend counts them.
  const auto legend = tab.eval("Array.from(document.querySelectorAll('#map-legend li')).map(li => li.textContent)");
  REQUIRE(legend.size() == 4);
  CHECK(legend[0].get<std::string>().find(": " + std::to_string(want["both"])) != std::string::npos);
  CHECK(legend[3].get<std::string>().find(": " + std::to_string(want["neither"])) != std::string::npos);

  // Hovering the farthest disc on the stage (beyond the Panda's reach)
  // shows its causes next to the pointer; a click keeps them in the panel.
  std::optional<std::size_t> far;
  for (std::size_t k = 0; k < map.points.size(); ++k) {
    const auto& at = m["discs"][k]["screen"];
    const double x = at[0].get<double>(), y = at[1].get<double>();
    if (x < 20 || y < 20 || x > 1280 - 320 - 20 || y > 800 - 60) continue;
    if (!far || map.points[k].xyz.head<2>().norm() > map.points[*far].xyz.head<2>().norm()) far = k;
  }
  REQUIRE(far);
  const auto& fp = map.points[*far];
  INFO(fp.name << ": " << fp.arms[0].side.text);
  REQUIRE(fp.arms[0].side.cause == motion::ReachCause::ik);
  const auto at = m["discs"][*far]["screen"];
  tab.mouse("mouseMoved", at[0].get<double>(), at[1].get<double>());
  const auto tip = tab.eval("ltlmpViewer.mapTip()");
  INFO(tip.dump());
  CHECK(tip["shown"] == true);
  CHECK(tip["point"] == *far);
  const std::string text = tip["text"];
  CHECK(text.find(fp.name + " on table") == 0);
  CHECK(text.find("no grasp reaches it") != std::string::npos);
  // The record's text without the point's and the object's names.
  const std::string side_text = fp.arms[0].side.text;
  const std::string prefix = fp.name + " cup side: ";
  REQUIRE(side_text.rfind(prefix, 0) == 0);
  CHECK(text.find("\nside \u2718 " + side_text.substr(prefix.size()) + "\n") != std::string::npos);
  CHECK(text.find("\ntop \u2718 ik: ") != std::string::npos);
  tab.mouse("mousePressed", at[0].get<double>(), at[1].get<double>());
  tab.mouse("mouseReleased", at[0].get<double>(), at[1].get<double>());
  const auto picked = tab.eval("ltlmpViewer.mapPicked()");
  CHECK(picked["point"] == *far);
  CHECK(picked["text"] == text);
  tab.eval("ltlmpViewer.renderNow()");
  tab.screenshot(artifacts() / "panda_table_reach_map.png");  // docs/viewer.md's
  // Off the discs, the tip goes.
  tab.mouse("mouseMoved", 30, 30);
  CHECK(tab.eval("ltlmpViewer.mapTip().shown") == false);

  check_no_errors(tab);
}
