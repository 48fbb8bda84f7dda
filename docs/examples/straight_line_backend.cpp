// A motion backend of one's own (docs/extending.md): the synergistic loop
// asks a MotionBackend for one HOLD/MOVE segment at a time. This one only
// tries straight joint-space lines: from the start to each goal, else to
// the robot's home configuration and on to the goal, each checked for
// collisions every 0.01 rad with the library's CollisionScene. A segment it
// cannot do is reported as a timeout, so the loop raises its weights and
// looks for a guide around it, as with any planner.
//
//   straight_line_backend data/scenarios/pr2_1.yaml phi1
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>

#include <ltlmp/motion/backend.hpp>
#include <ltlmp/motion/collision.hpp>
#include <ltlmp/motion/errors.hpp>
#include <ltlmp/motion/world.hpp>
#include <ltlmp/planner/synergistic.hpp>
#include <ltlmp/planner/validate.hpp>
#include <ltlmp/scene/load.hpp>

namespace {

using namespace ltlmp;

class StraightLineBackend final : public motion::MotionBackend {
 public:
  explicit StraightLineBackend(std::shared_ptr<const motion::World> world) : world_(std::move(world)), scene_(*world_) {}

  motion::MotionResult plan(const motion::MotionQuery& q, const motion::StopCondition&) override {
    const auto t0 = std::chrono::steady_clock::now();
    motion::MotionResult r;
    scene_.set_state(q.state);
    if (!scene_.valid(q.start)) {
      r.status = motion::MotionStatus::invalid_start;
    } else {
      r.status = motion::MotionStatus::timeout;   // "not found": the loop re-weights and moves on
      r.message = "no straight line to any goal";
      const motion::Configuration& home = world_->home;
      for (int via = 0; via < 2 && !r; ++via)
        for (std::size_t i = 0; i < q.goals.size() && !r; ++i) {
          const bool ok = via == 0 ? line_free(q.start, q.goals[i])
                                   : line_free(q.start, home) && line_free(home, q.goals[i]);
          if (!ok) continue;
          r.status = motion::MotionStatus::solved;
          r.path = via == 0 ? std::vector{q.start, q.goals[i]} : std::vector{q.start, home, q.goals[i]};
          r.goal_index = i;
          r.message.clear();
        }
    }
    r.time_s = r.total_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
  }
  std::string name() const override { return "straight-line"; }

 private:
  bool line_free(const motion::Configuration& a, const motion::Configuration& b) {
    double longest = 0;
    for (std::size_t j = 0; j < a.size(); ++j) longest = std::max(longest, std::abs(b[j] - a[j]));
    const int n = std::max(1, static_cast<int>(std::ceil(longest / 0.01)));
    motion::Configuration q(a.size());
    for (int k = 0; k <= n; ++k) {
      const double s = static_cast<double>(k) / n;
      for (std::size_t j = 0; j < a.size(); ++j) q[j] = a[j] + s * (b[j] - a[j]);
      if (!scene_.valid(q)) return false;
    }
    return true;
  }

  std::shared_ptr<const motion::World> world_;
  motion::CollisionScene scene_;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: straight_line_backend SCENARIO TASK\n");
    return 2;
  }
  try {
    auto loaded = scene::load_scenario_file(argv[1]);
    if (!loaded) throw std::invalid_argument(loaded.error);
    const scene::Scenario& s = *loaded.scenario;
    auto world = motion::load_world(argv[1]);
    StraightLineBackend backend(world);
    planner::WorldGeometry geometry(world);
    planner::SynergisticOptions options;
    options.search = product::Strategy::AStar;
    options.time_limit_s = 30;
    auto r = planner::plan(s, s.task(argv[2]).value_or("false"), geometry, backend, options);
    // Check the plan as `ltlmp validate` does, motions included.
    const auto report = planner::validate(s, r.plan, world.get());
    std::printf("%s with %s: %s after %zu iterations, %zu queries (%zu failed); validate: %s\n", argv[2],
                backend.name().c_str(), r.plan.status.c_str(), r.plan.stats.iterations, r.queries, r.segments_failed,
                report.valid() ? "valid" : report.lines().front().c_str());
    return r.solved() && report.valid() ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
}
