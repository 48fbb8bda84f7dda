// Calls from several threads at once, as the Python module allows (it
// releases the GIL around every search, motion query and load; docs/python.md)
// and as an embedding program may: ltlmp itself starts no thread, so these
// are the only concurrency there is (docs/reliability.md, "Threads"). Each
// case compares what the threads got with a sequential run. Built with
// ThreadSanitizer by the tsan preset, which runs exactly these cases, and
// with the other presets as ordinary tests.
#include <catch2/catch.hpp>

#include <atomic>
#include <cmath>
#include <string>
#include <thread>
#include <vector>

#include <ltlmp/automaton/translate.hpp>
#include <ltlmp/ltl/parse.hpp>
#include <ltlmp/motion/collision.hpp>
#include <ltlmp/motion/ompl_backend.hpp>
#include <ltlmp/motion/world.hpp>
#include <ltlmp/scene/load.hpp>

using namespace ltlmp;

namespace {
std::string source(const std::string& f) { return std::string(LTLMP_SOURCE_DIR) + "/" + f; }

// Runs body(i) on n threads at once (released together) and joins them.
template <class F>
void together(int n, F body) {
  std::atomic<int> ready{0};
  std::vector<std::thread> threads;
  for (int i = 0; i < n; ++i)
    threads.emplace_back([&, i] {
      ready.fetch_add(1);
      while (ready.load() < n) std::this_thread::yield();
      body(i);
    });
  for (auto& t : threads) t.join();
}
}  // namespace

TEST_CASE("concurrent parsing and translation share the formula table safely", "[concurrency]") {
  const std::vector<std::string> formulas = {
      "F(a & F(b & F c))", "F(a & X b) & F c", "(a U b) & F(c@L1 | d@L2)", "F(x@A) & F(y@B) & F(z@C)",
      "!a U (b & X c)", "F(drink1@cus1 & F(snack@cus2 & F(tipjar@cus2)))"};
  std::vector<std::size_t> expected;
  for (const auto& f : formulas) {
    const auto t = automaton::translate(f);
    INFO(f << ": " << t.error);
    REQUIRE(t);
    expected.push_back(t.dfa->num_states());
  }
  std::vector<std::vector<std::size_t>> got(4);
  together(4, [&](int i) {
    // Each thread builds the formulas in another order, so that they race
    // to create the same sub-formulas.
    for (std::size_t k = 0; k < formulas.size(); ++k) {
      const std::size_t at = (k + static_cast<std::size_t>(i)) % formulas.size();
      auto t = automaton::translate(formulas[at]);
      got[static_cast<std::size_t>(i)].push_back(t ? t.dfa->num_states() : 0);
      auto p = ltl::parse(formulas[at]);
      if (!p || !(*ltl::parse(p.formula->to_string()).formula == *p.formula)) got[static_cast<std::size_t>(i)].back() = 0;
    }
  });
  for (int i = 0; i < 4; ++i)
    for (std::size_t k = 0; k < formulas.size(); ++k) {
      INFO("thread " << i << ", formula " << k);
      CHECK(got[static_cast<std::size_t>(i)][k] == expected[(k + static_cast<std::size_t>(i)) % formulas.size()]);
    }
}

TEST_CASE("concurrent loads of scenes with meshes share the mesh and collision caches safely", "[concurrency]") {
  // The Panda's links are meshes (load_mesh's cache, the FCL geometry cache);
  // PR2-1's are primitives. Both with their IK pre-images.
  const std::vector<std::string> scenes = {"data/scenarios/panda_table.yaml", "data/scenarios/pr2_1.yaml"};
  std::vector<std::size_t> expected;
  auto images = [](const motion::World& w) {
    std::size_t n = 0;
    for (std::size_t l = 0; l < w.locations.size(); ++l)
      for (std::size_t o = 0; o < w.objects.size(); ++o) n += w.pre_images(motion::Action::grasp, l, o).size();
    return n;
  };
  std::vector<std::size_t> got(4);
  together(4, [&](int i) {
    const auto& file = scenes[static_cast<std::size_t>(i) % scenes.size()];
    auto loaded = scene::load_scenario_file(source(file));
    const auto w = motion::load_world(source(file));
    got[static_cast<std::size_t>(i)] = loaded ? images(*w) : 0;
  });
  for (const auto& f : scenes) expected.push_back(images(*motion::load_world(source(f))));
  for (int i = 0; i < 4; ++i) {
    INFO("thread " << i);
    CHECK(got[static_cast<std::size_t>(i)] == expected[static_cast<std::size_t>(i) % scenes.size()]);
    CHECK(got[static_cast<std::size_t>(i)] > 0);
  }
}

TEST_CASE("concurrent motion queries on one shared world, one backend per thread", "[concurrency]") {
  const auto w = motion::load_world(source("data/scenarios/panda_table.yaml"));
  std::vector<int> solved(3, 0);
  together(3, [&](int i) {
    motion::OmplOptions o;
    o.seed = static_cast<std::uint32_t>(7 + i);
    motion::OmplBackend backend(w, o);
    for (std::size_t l = 0; l < w->locations.size() && l < 3; ++l) {
      motion::MotionQuery q;
      q.start = w->home;
      q.state = w->initial;
      q.goals = w->pre_images(motion::Action::grasp, l, 0);
      q.segment.to = static_cast<std::uint32_t>(l);
      if (q.goals.empty()) continue;
      const auto r = backend.plan(q, motion::StopCondition::within(20.0));
      if (!r) continue;
      // The path as found is collision-free at its waypoints in this
      // thread's own scene.
      motion::CollisionScene scene(*w, 0.0);
      scene.set_state(q.state);
      bool ok = true;
      for (const auto& c : r.path) ok = ok && scene.valid(c);
      if (ok) ++solved[static_cast<std::size_t>(i)];
    }
  });
  for (int i = 0; i < 3; ++i) {
    INFO("thread " << i);
    CHECK(solved[static_cast<std::size_t>(i)] >= 1);
  }
}
