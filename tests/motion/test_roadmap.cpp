// OmplBackend with reuse = roadmap (docs/motion.md, "Reuse across queries"):
// LazyPRM roadmaps kept across queries must never trust a validity mark made
// in another world state, keep one roadmap per held object, resume failed
// queries, stay under their vertex cap, and report bad input like fresh mode.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <optional>

#include "ltlmp/motion/collision.hpp"
#include "ltlmp/motion/ompl_backend.hpp"
#include "support.hpp"

using namespace ltlmp::motion;

namespace {

// True when some point of the path, its edges sampled at 0.01 rad (max
// norm), is invalid in `state`: an independent CollisionScene, not the
// backend's.
bool path_collides(const World& w, const WorldState& state, const std::vector<Configuration>& path) {
  CollisionScene scene(w);
  scene.set_state(state);
  if (path.size() == 1) return !scene.valid(path[0]);
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const auto& a = path[i];
    const auto& b = path[i + 1];
    double d = 0;
    for (std::size_t k = 0; k < a.size(); ++k) d = std::max(d, std::abs(a[k] - b[k]));
    const int steps = 1 + static_cast<int>(std::ceil(d / 0.01));
    Configuration c(a.size());
    for (int s = 0; s <= steps; ++s) {
      const double t = static_cast<double>(s) / steps;
      for (std::size_t k = 0; k < a.size(); ++k) c[k] = a[k] + t * (b[k] - a[k]);
      if (!scene.valid(c)) return true;
    }
  }
  return false;
}

void roadmap_check_path(const World& w, const MotionQuery& q, const MotionResult& r) {
  REQUIRE(r.path.size() >= 2);
  CHECK(r.path.front() == q.start);
  REQUIRE(r.goal_index < q.goals.size());
  CHECK(r.path.back() == q.goals[r.goal_index]);
  CHECK_FALSE(path_collides(w, q.state, r.path));
}

OmplOptions roadmap(std::uint32_t seed = 42) {
  OmplOptions o;
  o.reuse = MotionReuse::roadmap;
  o.seed = seed;
  return o;
}

MotionQuery to_grasp(const World& w, const WorldState& state, const std::string& location, const std::string& object) {
  MotionQuery q;
  q.start = w.home;
  q.state = state;
  const auto l = *w.location_index(location), o = *w.object_index(object);
  q.goals = w.pre_images(Action::grasp, l, o);
  q.segment.to = l;
  return q;
}

bool occupied(const WorldState& s, std::size_t l) {
  return std::any_of(s.placement.begin(), s.placement.end(), [l](int p) { return p == static_cast<int>(l); });
}

// A state in which `path` collides but `q`'s start and some goal are valid:
// `q.state` with one more object (not the held one) moved onto a free location.
std::optional<WorldState> blocking_state(const World& w, const MotionQuery& q, const std::vector<Configuration>& path) {
  CollisionScene probe(w);
  for (std::size_t o = 0; o < w.objects.size(); ++o) {
    if (q.state.held == o) continue;
    for (std::size_t l = 0; l < w.locations.size(); ++l) {
      if (occupied(q.state, l)) continue;
      WorldState s = q.state;
      s.placement[o] = static_cast<int>(l);
      if (!path_collides(w, s, path)) continue;
      probe.set_state(s);
      if (!probe.valid(q.start)) continue;
      if (std::none_of(q.goals.begin(), q.goals.end(), [&](const Configuration& g) { return probe.valid(g); })) continue;
      return s;
    }
  }
  return std::nullopt;
}

}  // namespace

TEST_CASE("Roadmap reuse never trusts validity marks from another world state", "[motion][ompl][roadmap]") {
  const auto w = ltlmp::motion::test::baxter();
  // Unsimplified: the paths returned are the roadmap's own vertices and edges,
  // the ones whose validity marks are at stake.
  auto options = roadmap(3);
  options.simplify = false;
  OmplBackend backend(w, options);
  CHECK(backend.name() == "ompl:roadmap+RRTConnect");
  // MOVE and HOLD segments of the initial state, planned with one backend,
  // until one's path is blocked by moving another object where it went.
  std::vector<MotionQuery> queries;
  for (std::size_t o = 0; o < w->objects.size(); ++o) {
    const auto lo = static_cast<std::size_t>(w->initial.placement[o]);
    queries.push_back(to_grasp(*w, w->initial, w->locations[lo].name, w->objects[o].name));
    for (std::size_t l = 0; l < w->locations.size(); ++l) {
      if (occupied(w->initial, l) || w->pre_images(Action::place, l, o).empty()) continue;
      MotionQuery hold;
      hold.start = w->post_images(Action::grasp, lo, o).front();
      hold.state = w->initial;
      hold.state.placement[o] = WorldState::nowhere;
      hold.state.held = o;
      hold.goals = w->pre_images(Action::place, l, o);
      queries.push_back(hold);
    }
  }
  std::optional<MotionQuery> q;
  std::optional<WorldState> blocked;
  MotionResult r;
  for (const auto& candidate : queries) {
    r = backend.plan(candidate, StopCondition::within(10.0));
    INFO(r.message);
    REQUIRE(r);
    roadmap_check_path(*w, candidate, r);
    blocked = blocking_state(*w, candidate, r.path);
    if (blocked) {
      q = candidate;
      break;
    }
  }
  REQUIRE(blocked);  // else the scene does not test what it should
  REQUIRE(path_collides(*w, *blocked, r.path));
  const std::size_t roadmap_before = backend.roadmap_size(q->state.held);
  CHECK(roadmap_before > 0);

  // Same backend, same start and goals, the new state: the roadmap still
  // holds the old path's vertices and edges, marked valid in the old state.
  auto q2 = *q;
  q2.state = *blocked;
  const auto r2 = backend.plan(q2, StopCondition::within(10.0));
  INFO(r2.message);
  REQUIRE(r2);
  roadmap_check_path(*w, q2, r2);
  CHECK(r2.path != r.path);

  // And back: the marks made in the new state are not trusted in the old one.
  const auto r3 = backend.plan(*q, StopCondition::within(10.0));
  INFO(r3.message);
  REQUIRE(r3);
  roadmap_check_path(*w, *q, r3);
}

TEST_CASE("Roadmap reuse after a change of held object", "[motion][ompl][roadmap]") {
  const auto w = ltlmp::motion::test::baxter();
  OmplBackend backend(w, roadmap(5));
  const std::size_t can = *w->object_index("can"), l3 = *w->location_index("L3"), l2 = *w->location_index("L2");
  // MOVE to the can at L3, HOLD it to L2, MOVE to the snack, twice over so that
  // each roadmap is searched again after the other one was used.
  for (int round = 0; round < 2; ++round) {
    INFO("round " << round);
    const auto move = to_grasp(*w, w->initial, "L3", "can");
    const auto r = backend.plan(move, StopCondition::within(10.0));
    INFO(r.message);
    REQUIRE(r);
    roadmap_check_path(*w, move, r);

    const MotionQuery hold = ltlmp::motion::test::carry(*w, l3, l2, can, r.goal_index);
    const auto h = backend.plan(hold, StopCondition::within(10.0));
    INFO(h.message);
    REQUIRE(h);
    roadmap_check_path(*w, hold, h);  // the held can included
    CHECK(backend.roadmap_size(can) > 0);

    WorldState after = w->initial;
    after.placement[can] = static_cast<int>(l2);
    MotionQuery next;
    next.start = w->post_images(Action::place, l2, can)[h.goal_index];
    next.state = after;
    next.goals = w->pre_images(Action::grasp, *w->location_index("L1"), *w->object_index("snack"));
    const auto n = backend.plan(next, StopCondition::within(10.0));
    INFO(n.message);
    REQUIRE(n);
    roadmap_check_path(*w, next, n);
  }
  CHECK(backend.roadmaps() == 2);
  CHECK(backend.roadmap_size(std::nullopt) > 0);
}

TEST_CASE("Roadmap query that fails resumes and the roadmap stays under its cap", "[motion][ompl][roadmap]") {
  const auto w = ltlmp::motion::test::planar();
  auto o = roadmap();
  o.roadmap_vertices = 100;     // uncapped, a quarter of 0.3 s grows about 1,000 here
  o.roadmap_samples = 1000000;  // the roadmap phase ends at its time share only
  OmplBackend backend(w, o);
  MotionQuery q;
  q.start = w->home;            // outside the pocket
  q.goals = {{0.0, 0.0, 0.0}};  // inside it: unreachable
  q.state = w->initial;
  q.resume_key = 7;
  const double limit = 0.3;
  // The cancel callback is polled while the planner runs: it sees the
  // roadmap's size in the middle of the query.
  std::size_t peak = 0;
  StopCondition watched = StopCondition::within(limit);
  watched.cancel = [&] {
    peak = std::max(peak, backend.roadmap_size(std::nullopt));
    return false;
  };
  const auto r = backend.plan(q, watched);
  CHECK(peak <= 100);
  CHECK(peak >= 50);  // it grew (to the cap and was rebuilt, unless the build is slow)
  CHECK(r.status == MotionStatus::timeout);
  CHECK(r.path.empty());
  CHECK(r.time_s >= limit * 0.9);
  CHECK(r.time_s < limit + 0.2);
  CHECK(!r.resumed);
  CHECK(backend.kept() == 1);
  CHECK(backend.roadmap_size(std::nullopt) > 0);
  CHECK(backend.roadmap_size(std::nullopt) <= 100);

  peak = 0;
  const auto again = backend.plan(q, watched);
  CHECK(peak <= 100);
  CHECK(again.status == MotionStatus::timeout);
  CHECK(again.resumed);
  CHECK(again.total_time_s >= r.time_s + again.time_s - 1e-3);
  CHECK(backend.kept() == 1);
  CHECK(backend.roadmap_size(std::nullopt) <= 100);

  // A different query under the key is not a resumption; a solved one drops it.
  auto other = q;
  other.goals = {{-2.2, 0.5, 0.5}};
  const auto s = backend.plan(other, StopCondition::within(2.0));
  INFO(s.message);
  REQUIRE(s);
  CHECK(!s.resumed);
  roadmap_check_path(*w, other, s);
  CHECK(backend.kept() == 0);

  CHECK(backend.plan(q, StopCondition::within(0.05)).status == MotionStatus::timeout);
  CHECK(backend.kept() == 1);
  backend.forget(7);
  CHECK(backend.kept() == 0);

  StopCondition cancel = StopCondition::within(10.0);
  cancel.cancel = [] { return true; };
  q.resume_key.reset();
  const auto c = backend.plan(q, cancel);
  CHECK(c.status == MotionStatus::timeout);
  CHECK(c.time_s < 1.0);
  CHECK(backend.kept() == 0);
}

TEST_CASE("Roadmap mode reports bad queries like fresh mode", "[motion][ompl][roadmap]") {
  const auto w = ltlmp::motion::test::planar();
  OmplBackend b(w, roadmap());
  MotionQuery q;
  q.start = w->home;
  q.goals = {{-2.2, 0.5, 0.5}, {-1.0, -0.5, 0.3}};
  q.state = w->initial;
  ltlmp::motion::test::check_bad_queries(b, q);
  auto bad = q;
  bad.state.placement = {3};
  CHECK(b.plan(bad, StopCondition::within(1.0)).status == MotionStatus::invalid_query);
  // Two goals, one of them unreachable in the pocket: goal_index names the reached one.
  q.goals = {{0.0, 0.0, 0.0}, {-2.2, 0.5, 0.5}};
  const auto ok = b.plan(q, StopCondition::within(2.0));
  INFO(ok.message);
  REQUIRE(ok);
  CHECK(ok.goal_index == 1);
  roadmap_check_path(*w, q, ok);
}

TEST_CASE("Motion reuse names are parsed and a bad one is rejected by name", "[motion][roadmap]") {
  CHECK(parse_motion_reuse("fresh") == MotionReuse::fresh);
  CHECK(parse_motion_reuse("roadmap") == MotionReuse::roadmap);
  CHECK(std::string(to_string(MotionReuse::roadmap)) == "roadmap");
  CHECK(std::string(to_string(MotionReuse::fresh)) == "fresh");
  CHECK(OmplOptions{}.reuse == MotionReuse::fresh);
  try {
    (void)parse_motion_reuse("lazy");
    FAIL("accepted an unknown reuse mode");
  } catch (const std::invalid_argument& e) {
    CHECK_THAT(e.what(), Catch::Contains("'lazy'") && Catch::Contains("roadmap"));
  }
  CHECK_THROWS_AS(parse_motion_reuse(""), std::invalid_argument);
  CHECK_THROWS_AS(parse_motion_reuse("Roadmap"), std::invalid_argument);
}
