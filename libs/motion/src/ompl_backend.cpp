#include "ltlmp/motion/ompl_backend.hpp"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/est/BiEST.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/kpiece/LBKPIECE1.h>
#include <ompl/geometric/planners/pdst/PDST.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/LazyRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/rrt/TRRT.h>
#include <ompl/geometric/planners/sbl/SBL.h>
#include <ompl/geometric/planners/stride/STRIDE.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <list>
#include <map>
#include <mutex>
#include <stdexcept>

#include "ltlmp/motion/collision.hpp"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace ltlmp::motion {
namespace {

using Factory = std::function<ob::PlannerPtr(const ob::SpaceInformationPtr&, double range)>;

template <class P>
Factory make() {
  return [](const ob::SpaceInformationPtr& si, double range) -> ob::PlannerPtr {
    auto p = std::make_shared<P>(si);
    if constexpr (requires { p->setRange(range); }) {
      if (range > 0.0) p->setRange(range);
    }
    return p;
  };
}

const std::map<std::string, Factory>& factories() {
  static const std::map<std::string, Factory> f = {
      {"RRT", make<og::RRT>()},           {"RRTConnect", make<og::RRTConnect>()},
      {"RRTstar", make<og::RRTstar>()},   {"BiTRRT", make<og::BiTRRT>()},
      {"TRRT", make<og::TRRT>()},         {"LazyRRT", make<og::LazyRRT>()},
      {"KPIECE1", make<og::KPIECE1>()},   {"BKPIECE1", make<og::BKPIECE1>()},
      {"LBKPIECE1", make<og::LBKPIECE1>()}, {"PRM", make<og::PRM>()},
      {"PRMstar", make<og::PRMstar>()},   {"LazyPRM", make<og::LazyPRM>()},
      {"EST", make<og::EST>()},           {"BiEST", make<og::BiEST>()},
      {"SBL", make<og::SBL>()},           {"STRIDE", make<og::STRIDE>()},
      {"PDST", make<og::PDST>()},
  };
  return f;
}

// A uniform sampler with its own seed: a query's samples do not depend on
// what ran before it in the process.
class SeededSampler final : public ob::RealVectorStateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::uint32_t seed) : ob::RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

std::uint32_t mix(std::uint64_t a, std::uint64_t b) {
  std::uint64_t x = a * 0x9E3779B97F4A7C15ULL ^ (b + 0x632BE59BD9B4E019ULL + (a << 6) + (a >> 2));
  x ^= x >> 31;
  x *= 0xBF58476D1CE4E5B9ULL;
  x ^= x >> 29;
  const auto s = static_cast<std::uint32_t>(x & 0xffffffffU);
  return s == 0 ? 1U : s;
}

void seed_process_once(std::uint32_t seed) {
  static std::once_flag once;
  std::call_once(once, [seed] {
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    ompl::RNG::setSeed(seed == 0 ? 1U : seed);
  });
}

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// One planning problem, kept alive while it is unsolved so that solve() can
// be called again.
struct Context {
  MotionQuery query;
  std::unique_ptr<CollisionScene> scene;
  ob::SpaceInformationPtr si;
  ob::ProblemDefinitionPtr pdef;
  ob::PlannerPtr planner;
  std::vector<std::size_t> goal_map;  // OMPL goal state index -> query goal index
  double total_time_s = 0.0;
};

}  // namespace

struct OmplBackend::Impl {
  std::shared_ptr<const World> world;
  OmplOptions options;
  Factory factory;
  std::uint64_t counter = 0;
  std::list<std::pair<std::uint64_t, std::unique_ptr<Context>>> kept;  // most recent first

  std::unique_ptr<Context> make_context(const MotionQuery& q, std::uint32_t seed) {
    auto c = std::make_unique<Context>();
    c->query = q;
    c->scene = std::make_unique<CollisionScene>(*world);
    c->scene->set_state(q.state);
    const auto& joints = world->robot.joints();
    auto space = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned>(joints.size()));
    ob::RealVectorBounds bounds(static_cast<unsigned>(joints.size()));
    for (std::size_t i = 0; i < joints.size(); ++i) {
      bounds.setLow(static_cast<unsigned>(i), joints[i].lower);
      bounds.setHigh(static_cast<unsigned>(i), joints[i].upper);
    }
    space->setBounds(bounds);
    space->setStateSamplerAllocator(
        [seed](const ob::StateSpace* s) -> ob::StateSamplerPtr { return std::make_shared<SeededSampler>(s, seed); });
    c->si = std::make_shared<ob::SpaceInformation>(space);
    CollisionScene* scene = c->scene.get();
    const std::size_t n = joints.size();
    c->si->setStateValidityChecker([scene, n, space](const ob::State* s) {
      const auto* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
      return space->satisfiesBounds(s) && !scene->in_collision(std::span<const double>(v, n));
    });
    c->si->setStateValidityCheckingResolution(options.resolution);
    c->si->setup();
    c->pdef = std::make_shared<ob::ProblemDefinition>(c->si);
    ob::ScopedState<ob::RealVectorStateSpace> start(space);
    for (std::size_t i = 0; i < n; ++i) start[static_cast<unsigned>(i)] = q.start[i];
    c->pdef->addStartState(start);
    auto goals = std::make_shared<ob::GoalStates>(c->si);
    for (std::size_t g = 0; g < q.goals.size(); ++g) {
      ob::ScopedState<ob::RealVectorStateSpace> gs(space);
      for (std::size_t i = 0; i < n; ++i) gs[static_cast<unsigned>(i)] = q.goals[g][i];
      if (!c->si->isValid(gs.get())) continue;  // the planner's own check, bounds included
      goals->addState(gs);
      c->goal_map.push_back(g);
    }
    c->pdef->setGoal(goals);
    c->planner = factory(c->si, options.range);
    c->planner->setProblemDefinition(c->pdef);
    c->planner->setup();
    return c;
  }

  // Greedy shortcutting: from each kept vertex jump to the farthest vertex it
  // sees by a valid straight motion. Deterministic.
  static std::vector<Configuration> shortcut(const ob::SpaceInformationPtr& si, og::PathGeometric& path,
                                             std::size_t n) {
    std::vector<const ob::State*> s(path.getStates().begin(), path.getStates().end());
    std::vector<Configuration> out;
    auto to_conf = [n](const ob::State* st) {
      const auto* v = st->as<ob::RealVectorStateSpace::StateType>()->values;
      return Configuration(v, v + n);
    };
    if (s.empty()) return out;
    std::size_t i = 0;
    out.push_back(to_conf(s[0]));
    while (i + 1 < s.size()) {
      std::size_t j = s.size() - 1;
      while (j > i + 1 && !si->checkMotion(s[i], s[j])) --j;
      out.push_back(to_conf(s[j]));
      i = j;
    }
    return out;
  }
};

OmplBackend::OmplBackend(std::shared_ptr<const World> world, OmplOptions options)
    : impl_(std::make_unique<Impl>()) {
  if (!world) throw std::invalid_argument("OmplBackend needs a world");
  const auto& f = factories();
  auto it = f.find(options.planner);
  if (it == f.end()) {
    std::string names;
    for (const auto& [k, v] : f) names += (names.empty() ? "" : ", ") + k;
    throw std::invalid_argument("unknown OMPL planner '" + options.planner + "' (known: " + names + ")");
  }
  if (!(options.resolution > 0.0 && options.resolution < 1.0))
    throw std::invalid_argument("OMPL motion-check resolution must be in (0, 1)");
  seed_process_once(options.seed);
  impl_->world = std::move(world);
  impl_->options = std::move(options);
  impl_->factory = it->second;
}

OmplBackend::~OmplBackend() = default;

std::vector<std::string> OmplBackend::planner_names() {
  std::vector<std::string> out;
  for (const auto& [k, v] : factories()) out.push_back(k);
  return out;
}

std::string OmplBackend::name() const { return "ompl:" + impl_->options.planner; }
std::size_t OmplBackend::kept() const { return impl_->kept.size(); }

void OmplBackend::forget(std::uint64_t key) {
  impl_->kept.remove_if([key](const auto& e) { return e.first == key; });
}

MotionResult OmplBackend::plan(const MotionQuery& q, const StopCondition& stop) {
  const auto t0 = Clock::now();
  Impl& m = *impl_;
  const World& w = *m.world;
  MotionResult r;
  auto finish = [&](MotionStatus s, std::string msg) {
    r.status = s;
    r.message = std::move(msg);
    r.time_s = seconds_since(t0);
    if (r.total_time_s < r.time_s) r.total_time_s = r.time_s;
    return r;
  };
  const std::size_t n = w.robot.dof();
  if (q.start.size() != n) return finish(MotionStatus::invalid_query, "start has " + std::to_string(q.start.size()) + " joints, robot has " + std::to_string(n));
  if (q.goals.empty()) return finish(MotionStatus::invalid_query, "no goal configuration");
  for (const auto& g : q.goals)
    if (g.size() != n) return finish(MotionStatus::invalid_query, "a goal has " + std::to_string(g.size()) + " joints, robot has " + std::to_string(n));
  if (!(stop.time_limit_s > 0.0) || !std::isfinite(stop.time_limit_s))
    return finish(MotionStatus::invalid_query, "time limit must be positive and finite");
  auto finite = [](const Configuration& c) { return std::all_of(c.begin(), c.end(), [](double v) { return std::isfinite(v); }); };
  if (!finite(q.start) || !std::all_of(q.goals.begin(), q.goals.end(), finite))
    return finish(MotionStatus::invalid_query, "a joint value is not finite");

  std::unique_ptr<Context> ctx;
  if (q.resume_key) {
    for (auto it = m.kept.begin(); it != m.kept.end(); ++it) {
      if (it->first != *q.resume_key) continue;
      if (it->second->query.start == q.start && it->second->query.goals == q.goals &&
          it->second->query.state == q.state) {
        ctx = std::move(it->second);
        r.resumed = true;
      }
      m.kept.erase(it);
      break;
    }
  }
  if (!ctx) {
    try {
      CollisionScene probe(w);
      probe.set_state(q.state);
      if (!w.robot.within_limits(q.start)) return finish(MotionStatus::invalid_start, "start outside the joint limits");
      if (auto c = probe.first_contact(q.start))
        return finish(MotionStatus::invalid_start, "start in collision: " + c->first + " vs " + c->second);
    } catch (const std::invalid_argument& e) {
      return finish(MotionStatus::invalid_query, e.what());
    }
    const std::uint64_t salt = q.resume_key ? *q.resume_key : (1ULL << 63) + m.counter;
    ++m.counter;
    ctx = m.make_context(q, mix(m.options.seed, salt));
    if (ctx->goal_map.empty()) return finish(MotionStatus::invalid_goal, "every goal configuration is in collision or outside the limits");
  }

  const double limit = stop.time_limit_s;
  const auto deadline = t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(limit));
  ob::PlannerTerminationCondition ptc([&] { return Clock::now() >= deadline || (stop.cancel && stop.cancel()); });
  const ob::PlannerStatus status = ctx->planner->solve(ptc);
  (void)status;
  ctx->total_time_s += seconds_since(t0);
  r.total_time_s = ctx->total_time_s;
  if (ctx->pdef->hasExactSolution()) {
    auto path = ctx->pdef->getSolutionPath()->as<og::PathGeometric>();
    if (m.options.simplify) {
      r.path = Impl::shortcut(ctx->si, *path, n);
    } else {
      for (const ob::State* s : path->getStates()) {
        const auto* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
        r.path.emplace_back(v, v + n);
      }
    }
    // Which goal was reached: the nearest to the path's end.
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t g : ctx->goal_map) {
      double d = 0.0;
      for (std::size_t i = 0; i < n; ++i) d += (q.goals[g][i] - r.path.back()[i]) * (q.goals[g][i] - r.path.back()[i]);
      if (d < best) best = d, r.goal_index = g;
    }
    r.path.back() = q.goals[r.goal_index];
    r.path.front() = q.start;
    return finish(MotionStatus::solved, {});
  }
  if (q.resume_key) {
    m.kept.emplace_front(*q.resume_key, std::move(ctx));
    while (m.kept.size() > m.options.max_kept) m.kept.pop_back();
  }
  return finish(MotionStatus::timeout, "no path within " + std::to_string(limit) + " s");
}

}  // namespace ltlmp::motion
