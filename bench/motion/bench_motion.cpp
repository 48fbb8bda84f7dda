// Motion-layer benchmarks (numbers in docs/results.md, "Motion layer"):
// state-validity checks per second, IK time per solution, and one segment
// query per planner on the Baxter scene (median over seeds and segments).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <optional>
#include <random>

#include "ltlmp/motion/collision.hpp"
#include "ltlmp/motion/ik.hpp"
#include "ltlmp/motion/ompl_backend.hpp"
#include "ltlmp/motion/point_cloud.hpp"

using namespace ltlmp::motion;

namespace {

std::shared_ptr<const World> world(const char* name) {
  return load_world(std::filesystem::path(LTLMP_SOURCE_DIR) / "tests/motion/data" / name);
}
const std::shared_ptr<const World>& baxter() {
  static const auto w = world("baxter.yaml");
  return w;
}
const std::shared_ptr<const World>& pr2() {
  static const auto w = world("pr2.yaml");
  return w;
}

std::vector<Configuration> random_configurations(const RobotModel& r, std::size_t n) {
  std::mt19937_64 rng(3);
  std::vector<Configuration> out(n);
  for (auto& q : out)
    for (const auto& j : r.joints()) q.push_back(std::uniform_real_distribution<double>(j.lower, j.upper)(rng));
  return out;
}

// A real robot description with meshes (data/scenarios/panda_table.yaml:
// the Panda as published, STL links).
const std::shared_ptr<const World>& panda() {
  static const auto w = load_world(std::filesystem::path(LTLMP_SOURCE_DIR) / "data/scenarios/panda_table.yaml");
  return w;
}

// The scene's initial state, holding its first object when asked.
WorldState bench_state(const World& w, bool holding) {
  WorldState s = w.initial;
  if (holding) {
    s.placement[0] = WorldState::nowhere;
    s.held = 0;
  }
  return s;
}

void validity(benchmark::State& state, const World& w, bool holding, std::optional<MeshCheck> meshes = {}) {
  CollisionScene scene(w, w.padding, meshes.value_or(w.collision));
  scene.set_state(bench_state(w, holding));
  const auto qs = random_configurations(w.robot, 4096);
  std::size_t i = 0, hits = 0;
  for (auto _ : state) {
    hits += scene.in_collision(qs[i++ & 4095]) ? 1 : 0;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
  state.counters["colliding_%"] = 100.0 * static_cast<double>(hits) / static_cast<double>(state.iterations());
}

void BM_ValidityBaxter(benchmark::State& s) { validity(s, *baxter(), false); }
void BM_ValidityBaxterHolding(benchmark::State& s) { validity(s, *baxter(), true); }
void BM_ValidityPR2(benchmark::State& s) { validity(s, *pr2(), false); }
void BM_ValidityBaxterCapsules(benchmark::State& s) {
  World w = *baxter();
  w.capsules = true;
  validity(s, w, false);
}
BENCHMARK(BM_ValidityBaxter);
BENCHMARK(BM_ValidityBaxterCapsules);
BENCHMARK(BM_ValidityBaxterHolding);
BENCHMARK(BM_ValidityPR2);
// Mesh links: checked as convex hulls (the planner's default) and as exact
// triangle BVHs (validate, or collision: exact), beside the primitive Baxter.
void BM_ValidityPandaConvex(benchmark::State& s) { validity(s, *panda(), false, MeshCheck::convex); }
void BM_ValidityPandaExact(benchmark::State& s) { validity(s, *panda(), false, MeshCheck::exact); }
void BM_ValidityPandaConvexHolding(benchmark::State& s) { validity(s, *panda(), true, MeshCheck::convex); }
BENCHMARK(BM_ValidityPandaConvex);
BENCHMARK(BM_ValidityPandaExact);
BENCHMARK(BM_ValidityPandaConvexHolding);

// collision: spheres (docs/spheres.md): the whole check (spheres, and FCL's
// hulls where they touch something), and the sphere sets alone, on the same
// 4096 configurations as the rows above.
void sphere_layer(benchmark::State& state, const World& w, bool holding) {
  CollisionScene scene(w, w.padding, MeshCheck::spheres);
  scene.set_state(bench_state(w, holding));
  const auto qs = random_configurations(w.robot, 4096);
  std::size_t i = 0, hits = 0;
  for (auto _ : state) hits += *scene.sphere_free(qs[i++ & 4095]) ? 0 : 1;
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
  state.counters["colliding_%"] = 100.0 * static_cast<double>(hits) / static_cast<double>(state.iterations());
  state.counters["spheres"] = static_cast<double>(scene.sphere_count());
}
void BM_ValidityPandaSpheres(benchmark::State& s) { validity(s, *panda(), false, MeshCheck::spheres); }
void BM_ValidityPandaSpheresHolding(benchmark::State& s) { validity(s, *panda(), true, MeshCheck::spheres); }
void BM_SphereLayerPanda(benchmark::State& s) { sphere_layer(s, *panda(), false); }
void BM_SphereLayerPandaHolding(benchmark::State& s) { sphere_layer(s, *panda(), true); }
void BM_ValidityBaxterSpheres(benchmark::State& s) { validity(s, *baxter(), false, MeshCheck::spheres); }
void BM_SphereLayerBaxter(benchmark::State& s) { sphere_layer(s, *baxter(), false); }
// The sphere sets' conservativeness on a million random configurations of
// a real robot in its scene (issue 34): every configuration they call free
// is checked with FCL and the exact meshes at padding 0 and must be free
// (`violations`, which must be 0); `false_blocked_%` is the share of the
// configurations FCL's hulls (with the padding) call free that the spheres
// call blocked, what the mode then asks FCL about.
void sphere_conservative(benchmark::State& state, const char* file) {
  LoadOptions o;
  o.compute_images = false;
  const auto w = load_world(std::filesystem::path(LTLMP_SOURCE_DIR) / "data/scenarios" / file, o);
  CollisionScene spheres(*w, w->padding, MeshCheck::spheres), exact(*w, 0.0, MeshCheck::exact),
      hulls(*w, w->padding, MeshCheck::convex);
  const std::size_t n = 1000000;
  std::mt19937_64 rng(7);
  std::size_t free = 0, violations = 0, hull_free = 0, false_blocked = 0;
  for (auto _ : state) {
    for (std::size_t i = 0; i < n; ++i) {
      Configuration q;
      for (const auto& j : w->robot.joints()) q.push_back(std::uniform_real_distribution<double>(j.lower, j.upper)(rng));
      const bool sf = *spheres.sphere_free(q);
      const bool hf = !hulls.in_collision(q);
      if (sf) {
        ++free;
        if (exact.in_collision(q)) ++violations;
      }
      if (hf) {
        ++hull_free;
        if (!sf) ++false_blocked;
      }
    }
  }
  state.counters["configurations"] = static_cast<double>(n);
  state.counters["sphere_free"] = static_cast<double>(free);
  state.counters["violations"] = static_cast<double>(violations);
  state.counters["false_blocked_%"] = 100.0 * static_cast<double>(false_blocked) / static_cast<double>(hull_free);
  state.counters["spheres"] = static_cast<double>(spheres.sphere_count());
  state.counters["overshoot_mm"] = 1000.0 * spheres.sphere_overshoot();
}
BENCHMARK_CAPTURE(sphere_conservative, panda, "panda_table.yaml")->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK_CAPTURE(sphere_conservative, baxter, "baxter_real.yaml")->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK_CAPTURE(sphere_conservative, ur5, "ur5_table.yaml")->Iterations(1)->Unit(benchmark::kSecond);

// A sphere against a point cloud (docs/point-clouds.md): one read of the
// distance field of panda_scan.yaml's table (35,306 points at 5 mm), at
// random points over and around it.
void BM_SphereVsCloud(benchmark::State& state) {
  const auto cloud = load_point_cloud(std::filesystem::path(LTLMP_SOURCE_DIR) / "data/scenarios/scans/panda_table.ply", 0.005);
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<float> x(-0.3F, 1.0F), y(-0.9F, 0.9F), z(-0.1F, 0.6F);
  std::vector<Eigen::Vector4f> q(4096);
  for (auto& v : q) v = Eigen::Vector4f(x(rng), y(rng), z(rng), 0.05F);
  std::size_t i = 0, hits = 0;
  for (auto _ : state) {
    const auto& v = q[i++ & 4095];
    hits += cloud->field.lower_bound(v.x(), v.y(), v.z()) < v.w() ? 1 : 0;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
  state.counters["touching_%"] = 100.0 * static_cast<double>(hits) / static_cast<double>(state.iterations());
  state.counters["cells"] = static_cast<double>(cloud->field.cells());
}
BENCHMARK(BM_SphereVsCloud);
// The Panda in panda_scan.yaml (its table and clutter point clouds): FCL
// with the octree against spheres, the same configurations.
const std::shared_ptr<const World>& panda_scan() {
  static const auto w = [] {
    LoadOptions o;
    o.compute_images = false;
    return load_world(std::filesystem::path(LTLMP_SOURCE_DIR) / "data/scenarios/panda_scan.yaml", o);
  }();
  return w;
}
void BM_ValidityPandaScanConvex(benchmark::State& s) { validity(s, *panda_scan(), false, MeshCheck::convex); }
void BM_ValidityPandaScanSpheres(benchmark::State& s) { validity(s, *panda_scan(), false, MeshCheck::spheres); }
BENCHMARK(BM_ValidityPandaScanConvex);
BENCHMARK(BM_ValidityPandaScanSpheres);

BENCHMARK(BM_ValidityPandaSpheres);
BENCHMARK(BM_ValidityPandaSpheresHolding);
BENCHMARK(BM_SphereLayerPanda);
BENCHMARK(BM_SphereLayerPandaHolding);
BENCHMARK(BM_ValidityBaxterSpheres);
BENCHMARK(BM_SphereLayerBaxter);

// Loading a scenario: URDF, geometry and every pre-image by IK.
void BM_LoadWorld(benchmark::State& state, const char* file) {
  for (auto _ : state) benchmark::DoNotOptimize(world(file));
}
BENCHMARK_CAPTURE(BM_LoadWorld, baxter, "baxter.yaml")->Unit(benchmark::kMillisecond)->Iterations(5);
BENCHMARK_CAPTURE(BM_LoadWorld, pr2, "pr2.yaml")->Unit(benchmark::kMillisecond)->Iterations(5);

// The images' cost per grasp candidate (a turn of a grasp tried: IK of its
// pre-grasp pose, then its controller's lines): issue 32's "no slower than
// before per candidate" (docs/results.md "Grasps"). Scenes as shipped, and
// with grasps from above as well.
void BM_ImagesPerCandidate(benchmark::State& state, const char* file, bool any) {
  const auto path = std::filesystem::path(LTLMP_SOURCE_DIR) / file;
  std::string text;
  {
    std::ifstream f(path.parent_path() / "geometry" / (path.stem().string() + ".geometry.yaml"));
    std::stringstream ss;
    ss << f.rdbuf();
    text = ss.str();
  }
  std::size_t candidates = 0;
  double seconds = 0.0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    std::shared_ptr<const World> w;
    if (any) {
      // The scene's geometry with every kind of grasp, read as if it were
      // the scenario's own file (relative paths as written).
      std::ifstream sf(path);
      std::stringstream ss;
      ss << sf.rdbuf();
      std::string scenario = ss.str();
      scenario = scenario.substr(0, scenario.find("geometry: {include:"));
      std::string g = text;
      const auto at = g.find("approach: side");
      if (at != std::string::npos) g.replace(at, 14, "approach: any ");
      std::string indented;
      std::istringstream lines(g);
      for (std::string line; std::getline(lines, line);) indented += "  " + line + "\n";
      w = load_world_string(scenario + "geometry:\n" + indented, path.parent_path() / "geometry" / "any.yaml");
    } else {
      w = load_world(path);
    }
    candidates = w->candidates_tried;
    benchmark::DoNotOptimize(w);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  state.counters["candidates"] = static_cast<double>(candidates);
  state.counters["ms_per_candidate"] =
      1e3 * seconds / (static_cast<double>(candidates) * static_cast<double>(state.iterations()));
}
BENCHMARK_CAPTURE(BM_ImagesPerCandidate, panda_side, "data/scenarios/panda_table.yaml", false)
    ->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(BM_ImagesPerCandidate, panda_any, "data/scenarios/panda_table.yaml", true)
    ->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(BM_ImagesPerCandidate, ur5_side, "data/scenarios/ur5_table.yaml", false)
    ->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(BM_ImagesPerCandidate, baxter_real_side, "data/scenarios/baxter_real.yaml", false)
    ->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(BM_ImagesPerCandidate, trays_any, "data/scenarios/panda_trays.yaml", false)
    ->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_ForwardKinematicsBaxter(benchmark::State& state) {
  const auto& r = baxter()->robot;
  const auto qs = random_configurations(r, 1024);
  std::vector<Eigen::Isometry3d> frames(r.dof() + 1);
  std::size_t i = 0;
  for (auto _ : state) {
    r.forward(qs[i++ & 1023], frames);
    benchmark::DoNotOptimize(frames.back());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_ForwardKinematicsBaxter);

// Time per IK solution: random reachable 6-D targets, <= 20 restarts.
void ik(benchmark::State& state, const World& w) {
  const auto qs = random_configurations(w.robot, 256);
  std::size_t i = 0, solved = 0, tried = 0;
  IkOptions o;
  for (auto _ : state) {
    o.seed = i + 1;
    const auto sol = solve_ik(w.robot, w.robot.tool_pose(qs[i++ & 255]), o);
    solved += sol.size();
    ++tried;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(solved));
  state.counters["success_%"] = 100.0 * static_cast<double>(solved) / static_cast<double>(tried);
}
void BM_IkBaxter(benchmark::State& s) { ik(s, *baxter()); }
void BM_IkPR2(benchmark::State& s) { ik(s, *pr2()); }
BENCHMARK(BM_IkBaxter)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_IkPR2)->Unit(benchmark::kMicrosecond);

// Typical Baxter segments: MOVE from the start to each object's GRASP
// pre-images, HOLD the can from L3 to the PLACE pre-images of L2, L4, L6.
std::vector<MotionQuery> baxter_segments() {
  const World& w = *baxter();
  std::vector<MotionQuery> out;
  for (std::size_t o = 0; o < w.objects.size(); ++o) {
    MotionQuery q;
    q.start = w.home;
    q.state = w.initial;
    const auto l = static_cast<std::size_t>(w.initial.placement[o]);
    q.goals = w.pre_images(Action::grasp, l, o);
    out.push_back(q);
  }
  const std::size_t can = *w.object_index("can"), l3 = *w.location_index("L3");
  for (const char* to : {"L2", "L4", "L6"}) {
    MotionQuery q;
    q.start = w.post_images(Action::grasp, l3, can).front();
    q.state = w.initial;
    q.state.placement[can] = WorldState::nowhere;
    q.state.held = can;
    q.goals = w.pre_images(Action::place, *w.location_index(to), can);
    out.push_back(q);
  }
  return out;
}

// PR2: MOVE from the start (base at y = 0) to every object's GRASP pre-images.
std::vector<MotionQuery> pr2_segments() {
  const World& w = *pr2();
  std::vector<MotionQuery> out;
  for (std::size_t o = 0; o < w.objects.size(); ++o) {
    MotionQuery q;
    q.start = w.home;
    q.state = w.initial;
    q.goals = w.pre_images(Action::grasp, static_cast<std::size_t>(w.initial.placement[o]), o);
    out.push_back(q);
  }
  return out;
}

void segment(benchmark::State& state, const char* planner, bool on_pr2 = false) {
  const auto segments = on_pr2 ? pr2_segments() : baxter_segments();
  OmplOptions o;
  o.planner = planner;
  OmplBackend backend(on_pr2 ? pr2() : baxter(), o);
  std::vector<double> ms;
  std::size_t i = 0, solved = 0;
  for (auto _ : state) {
    // Each call draws a fresh sampler seed (the backend's query counter).
    const auto r = backend.plan(segments[i++ % segments.size()], StopCondition::within(5.0));
    ms.push_back(1e3 * r.time_s);
    solved += r ? 1 : 0;
  }
  std::sort(ms.begin(), ms.end());
  state.counters["median_ms"] = ms[ms.size() / 2];
  state.counters["max_ms"] = ms.back();
  state.counters["solved_%"] = 100.0 * static_cast<double>(solved) / static_cast<double>(ms.size());
}
void BM_SegmentBaxter(benchmark::State& s, const char* planner) { segment(s, planner); }
BENCHMARK_CAPTURE(BM_SegmentBaxter, RRTConnect, "RRTConnect")->Unit(benchmark::kMillisecond)->Iterations(60);
BENCHMARK_CAPTURE(BM_SegmentBaxter, KPIECE1, "KPIECE1")->Unit(benchmark::kMillisecond)->Iterations(60);
BENCHMARK_CAPTURE(BM_SegmentBaxter, BiTRRT, "BiTRRT")->Unit(benchmark::kMillisecond)->Iterations(60);
BENCHMARK_CAPTURE(BM_SegmentBaxter, LBKPIECE1, "LBKPIECE1")->Unit(benchmark::kMillisecond)->Iterations(60);
BENCHMARK_CAPTURE(BM_SegmentBaxter, PRM, "PRM")->Unit(benchmark::kMillisecond)->Iterations(60);
BENCHMARK_CAPTURE(BM_SegmentBaxter, RRT, "RRT")->Unit(benchmark::kMillisecond)->Iterations(60);
void BM_SegmentPR2(benchmark::State& s, const char* planner) { segment(s, planner, true); }
BENCHMARK_CAPTURE(BM_SegmentPR2, RRTConnect, "RRTConnect")->Unit(benchmark::kMillisecond)->Iterations(40);
BENCHMARK_CAPTURE(BM_SegmentPR2, KPIECE1, "KPIECE1")->Unit(benchmark::kMillisecond)->Iterations(40);

}  // namespace
