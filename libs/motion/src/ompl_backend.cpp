#include "ltlmp/motion/ompl_backend.hpp"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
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
#include <limits>
#include <list>
#include <map>
#include <mutex>
#include <numbers>
#include <optional>
#include <span>
#include <stdexcept>

#include "ltlmp/motion/collision.hpp"
#include "ompl_space.hpp"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace ltlmp::motion {
namespace {
using detail::JointLayout;
using detail::JointSpace;
using detail::LocalSeed;
using detail::SeededSampler;

// OMPL 1.5's ~LazyPRM is empty: the states of its roadmap's vertices leak
// (LeakSanitizer finds them). This one frees them (freeMemory also clears
// the graph, so a later clear() has nothing left to free).
class OwningLazyPRM : public og::LazyPRM {
 public:
  using og::LazyPRM::LazyPRM;
  ~OwningLazyPRM() override { freeMemory(); }
};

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
      {"PRMstar", make<og::PRMstar>()},   {"LazyPRM", make<OwningLazyPRM>()},
      {"EST", make<og::EST>()},           {"BiEST", make<og::BiEST>()},
      {"SBL", make<og::SBL>()},           {"STRIDE", make<og::STRIDE>()},
      {"PDST", make<og::PDST>()},
  };
  return f;
}

// LazyPRM with the goal list filled by us: LazyPRM::solve takes one goal
// state per call from a GoalStates, we give it every valid one at once.
class RoadmapPRM final : public OwningLazyPRM {
 public:
  using OwningLazyPRM::OwningLazyPRM;
  void add_goal(const ob::State* s) { goalM_.push_back(addMilestone(si_->cloneState(s))); }
  // Adds a path whose vertices and edges were checked in the current world
  // state, marked valid (the caller resets the marks whenever the state
  // changes): later queries in the roadmap find it.
  void add_valid_path(const std::vector<const ob::State*>& states) {
    Vertex prev{};
    for (std::size_t i = 0; i < states.size(); ++i) {
      const Vertex v = addMilestone(si_->cloneState(states[i]));
      vertexValidityProperty_[v] = VALIDITY_TRUE;
      if (i > 0) {
        auto [e, exists] = boost::edge(prev, v, g_);
        if (!exists) {
          const Graph::edge_property_type properties(opt_->motionCost(stateProperty_[prev], stateProperty_[v]));
          e = boost::add_edge(prev, v, properties, g_).first;
          uniteComponents(prev, v);
        }
        edgeValidityProperty_[e] = VALIDITY_TRUE;
      }
      prev = v;
    }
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

// Ends a query, in both reuse modes: its status and message, the time spent
// in this call, and at least that much in total.
MotionResult finished(MotionResult& r, MotionStatus s, std::string msg, Clock::time_point t0) {
  r.status = s;
  r.message = std::move(msg);
  r.time_s = seconds_since(t0);
  if (r.total_time_s < r.time_s) r.total_time_s = r.time_s;
  return r;
}

// One planning problem, kept alive while it is unsolved so that solve() can
// be called again.
struct Context {
  MotionQuery query;
  std::unique_ptr<CollisionScene> scene;
  std::optional<JointSpace> joints;
  ob::SpaceInformationPtr si;
  ob::ProblemDefinitionPtr pdef;
  ob::PlannerPtr planner;
  std::vector<std::size_t> goal_map;  // OMPL goal state index -> query goal index
  double total_time_s = 0.0;
};

// Roadmap mode: one roadmap per held object (or none). `validated` is the
// world state its validity marks were made in; in any other state they are
// reset before the roadmap is searched.
struct Roadmap {
  std::optional<std::size_t> held;
  std::shared_ptr<RoadmapPRM> planner;
  LocalSeed* sampler = nullptr;  // owned by the planner
  std::optional<WorldState> validated;
  std::size_t rebuilds = 0;
};

// Roadmap mode: a failed query with a key, for `resumed` and `total_time_s`
// (the exploration itself went into the shared roadmap).
struct KeptQuery {
  MotionQuery query;
  double total_time_s = 0.0;
  std::uint64_t attempts = 0;
};

void set_validity(const ob::SpaceInformationPtr& si, const JointSpace& js, CollisionScene* scene, double resolution) {
  si->setStateValidityChecker([scene, js](const ob::State* s) {
    return js.space()->satisfiesBounds(s) &&
           js.with_values(s, [scene](std::span<const double> q) { return !scene->in_collision(q); });
  });
  si->setStateValidityCheckingResolution(resolution);
  si->setup();
}

}  // namespace

const char* to_string(MotionReuse r) { return r == MotionReuse::roadmap ? "roadmap" : "fresh"; }

MotionReuse parse_motion_reuse(std::string_view name) {
  if (name == "fresh") return MotionReuse::fresh;
  if (name == "roadmap") return MotionReuse::roadmap;
  throw std::invalid_argument("unknown motion reuse '" + std::string(name) + "' (known: fresh, roadmap)");
}

struct OmplBackend::Impl {
  std::shared_ptr<const World> world;
  OmplOptions options;
  Factory factory;
  std::uint64_t counter = 0;
  std::list<std::pair<std::uint64_t, std::unique_ptr<Context>>> kept;  // most recent first

  // Roadmap mode: long-lived space, SpaceInformation and scene; the roadmaps
  // (most recently used first) and the failed queries kept.
  std::optional<JointSpace> joints;
  ob::SpaceInformationPtr si;
  std::unique_ptr<CollisionScene> scene;
  LocalSeed* last_sampler = nullptr;
  std::uint32_t next_seed = 1;  // the seed of the next sampler allocated
  std::list<Roadmap> roadmaps;
  std::list<std::pair<std::uint64_t, KeptQuery>> kept_queries;  // most recent first

  void init_roadmap_mode() {
    scene = std::make_unique<CollisionScene>(*world);
    joints.emplace(world->robot.joints());
    next_seed = options.seed;
    joints->seed_samplers([this] { return next_seed; }, [this](LocalSeed* p) { last_sampler = p; });
    si = std::make_shared<ob::SpaceInformation>(joints->space());
    set_validity(si, *joints, scene.get(), options.resolution);
  }

  Roadmap& roadmap_for(std::optional<std::size_t> held) {
    for (auto it = roadmaps.begin(); it != roadmaps.end(); ++it)
      if (it->held == held) {
        roadmaps.splice(roadmaps.begin(), roadmaps, it);
        return roadmaps.front();
      }
    Roadmap r;
    r.held = held;
    r.planner = std::make_shared<RoadmapPRM>(si);
    if (options.range > 0.0) r.planner->setRange(options.range);
    roadmaps.push_front(std::move(r));
    while (roadmaps.size() > std::max<std::size_t>(1, options.max_roadmaps)) roadmaps.pop_back();
    return roadmaps.front();
  }

  MotionResult plan_roadmap(const MotionQuery& q, const StopCondition& stop, Clock::time_point t0,
                            MotionResult r);

  std::unique_ptr<Context> make_context(const MotionQuery& q, std::uint32_t seed) {
    auto c = std::make_unique<Context>();
    c->query = q;
    c->scene = std::make_unique<CollisionScene>(*world);
    c->scene->set_state(q.state);
    c->joints.emplace(world->robot.joints());
    const JointSpace& js = *c->joints;
    c->joints->seed_samplers(seed);
    c->si = std::make_shared<ob::SpaceInformation>(js.space());
    set_validity(c->si, js, c->scene.get(), options.resolution);
    c->pdef = std::make_shared<ob::ProblemDefinition>(c->si);
    c->pdef->addStartState(js.state(q.start));
    auto goals = std::make_shared<ob::GoalStates>(c->si);
    for (std::size_t g = 0; g < q.goals.size(); ++g) {
      const ob::ScopedState<> gs = js.state(q.goals[g]);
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

  // The solution as configurations, shortcut greedily when `simplify` (from
  // each kept vertex jump to the farthest vertex it sees by a valid straight
  // motion; deterministic). With `verify` every edge of the result is known
  // valid in the current state: the ones the shortcut did not check are
  // checked, and false is returned when one fails.
  static bool extract(const ob::SpaceInformationPtr& si, const JointSpace& js, og::PathGeometric& path,
                      bool simplify, bool verify, std::vector<Configuration>& out) {
    std::vector<const ob::State*> s(path.getStates().begin(), path.getStates().end());
    out.clear();
    auto to_conf = [&js](const ob::State* st) { return js.config(st); };
    if (s.empty()) return !verify;
    if (!simplify) {
      for (std::size_t i = 0; i < s.size(); ++i) {
        if (verify && i > 0 && !si->checkMotion(s[i - 1], s[i])) return false;
        out.push_back(to_conf(s[i]));
      }
      return true;
    }
    std::size_t i = 0;
    out.push_back(to_conf(s[0]));
    while (i + 1 < s.size()) {
      std::size_t j = s.size() - 1;
      while (j > i + 1 && !si->checkMotion(s[i], s[j])) --j;
      if (verify && j == i + 1 && !si->checkMotion(s[i], s[j])) return false;
      out.push_back(to_conf(s[j]));
      i = j;
    }
    return true;
  }

  // Which goal the path reached (the nearest to its end); the path's ends
  // made exactly the query's start and that goal, and every continuous
  // joint's angle wrapped into [-pi, pi) (docs/plan-format.md).
  static void pin_ends(const MotionQuery& q, const std::vector<std::size_t>& goal_map, const JointSpace& js,
                       MotionResult& r) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t g : goal_map) {
      const double d = js.squared_distance(q.goals[g], r.path.back());
      if (d < best) best = d, r.goal_index = g;
    }
    r.path.back() = q.goals[r.goal_index];
    r.path.front() = q.start;
    for (auto& c : r.path) js.wrap(c);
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
  for (std::size_t k = 0; k < world->arms.size(); ++k)
    arms_.push_back(std::make_unique<OmplBackend>(arm_world(world, k), options));
  impl_->world = std::move(world);
  impl_->options = std::move(options);
  impl_->factory = it->second;
  if (impl_->options.reuse == MotionReuse::roadmap) impl_->init_roadmap_mode();
}

OmplBackend::~OmplBackend() = default;

std::vector<std::string> OmplBackend::planner_names() {
  std::vector<std::string> out;
  for (const auto& [k, v] : factories()) out.push_back(k);
  return out;
}

std::string OmplBackend::name() const {
  return impl_->options.reuse == MotionReuse::roadmap ? "ompl:roadmap+" + impl_->options.planner
                                                      : "ompl:" + impl_->options.planner;
}
std::size_t OmplBackend::kept() const {
  std::size_t n = impl_->kept.size() + impl_->kept_queries.size();
  for (const auto& a : arms_) n += a->kept();
  return n;
}

std::size_t OmplBackend::roadmap_size(std::optional<std::size_t> held) const {
  for (const auto& rm : impl_->roadmaps)
    if (rm.held == held) return rm.planner->milestoneCount();
  return 0;
}
std::size_t OmplBackend::roadmaps() const { return impl_->roadmaps.size(); }

void OmplBackend::forget(std::uint64_t key) {
  for (auto& a : arms_) a->forget(key);
  impl_->kept.remove_if([key](const auto& e) { return e.first == key; });
  impl_->kept_queries.remove_if([key](const auto& e) { return e.first == key; });
}

MotionResult OmplBackend::plan(const MotionQuery& q, const StopCondition& stop) {
  const auto t0 = Clock::now();
  Impl& m = *impl_;
  const World& w = *m.world;
  MotionResult r;
  auto finish = [&](MotionStatus s, std::string msg) { return finished(r, s, std::move(msg), t0); };
  if (q.with_arm) {
    if (arms_.empty() || q.arm >= arms_.size() || *q.with_arm >= arms_.size() || *q.with_arm == q.arm)
      return finish(MotionStatus::invalid_query, "with_arm: two different arms of a robot with several arms");
    return plan_together(q, stop, t0);
  }
  if (!arms_.empty()) {
    if (q.arm >= arms_.size())
      return finish(MotionStatus::invalid_query, "no arm " + std::to_string(q.arm) + " (the robot has " +
                                                     std::to_string(arms_.size()) + ")");
    return arms_[q.arm]->plan(q, stop);
  }
  if (q.arm != 0 && w.arms.empty() && w.peers.empty())
    return finish(MotionStatus::invalid_query, "arm " + std::to_string(q.arm) + " asked of a robot with one arm");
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

  if (m.options.reuse == MotionReuse::roadmap) return m.plan_roadmap(q, stop, t0, std::move(r));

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
    (void)Impl::extract(ctx->si, *ctx->joints, *path, m.options.simplify, false, r.path);
    Impl::pin_ends(q, ctx->goal_map, *ctx->joints, r);
    return finish(MotionStatus::solved, {});
  }
  if (q.resume_key) {
    m.kept.emplace_front(*q.resume_key, std::move(ctx));
    while (m.kept.size() > m.options.max_kept) m.kept.pop_back();
  }
  return finish(MotionStatus::timeout, "no path within " + std::to_string(limit) + " s");
}

}  // namespace ltlmp::motion

namespace ltlmp::motion {

MotionResult OmplBackend::Impl::plan_roadmap(const MotionQuery& q, const StopCondition& stop, Clock::time_point t0,
                                             MotionResult r) {
  auto finish = [&](MotionStatus st, std::string msg) { return finished(r, st, std::move(msg), t0); };

  KeptQuery kq;
  if (q.resume_key) {
    for (auto it = kept_queries.begin(); it != kept_queries.end(); ++it) {
      if (it->first != *q.resume_key) continue;
      if (it->second.query.start == q.start && it->second.query.goals == q.goals && it->second.query.state == q.state) {
        kq = std::move(it->second);
        r.resumed = true;
      }
      kept_queries.erase(it);
      break;
    }
  }

  // The one scene every roadmap's validity checker reads: this query's state.
  try {
    scene->set_state(q.state);
  } catch (const std::invalid_argument& e) {
    return finish(MotionStatus::invalid_query, e.what());
  }
  if (!world->robot.within_limits(q.start)) return finish(MotionStatus::invalid_start, "start outside the joint limits");
  if (auto c = scene->first_contact(q.start))
    return finish(MotionStatus::invalid_start, "start in collision: " + c->first + " vs " + c->second);

  const JointSpace& js = *joints;
  const ob::ScopedState<> start = js.state(q.start);
  std::vector<ob::ScopedState<>> goal_states;
  std::vector<std::size_t> goal_map;
  for (std::size_t g = 0; g < q.goals.size(); ++g) {
    ob::ScopedState<> gs = js.state(q.goals[g]);
    if (!si->isValid(gs.get())) continue;
    goal_states.push_back(gs);
    goal_map.push_back(g);
  }
  if (goal_map.empty())
    return finish(MotionStatus::invalid_goal, "every goal configuration is in collision or outside the limits");

  Roadmap& rm = roadmap_for(q.state.held);
  // Validity marks made in another world state are never trusted.
  if (!rm.validated || *rm.validated != q.state) {
    rm.planner->clearValidity();
    rm.validated = q.state;
  }

  std::uint64_t salt = 0;
  if (q.resume_key) {
    salt = *q.resume_key;
  } else {
    salt = (1ULL << 63) + counter;
    ++counter;
  }
  const std::uint32_t query_seed = mix(mix(options.seed, salt), kq.attempts);

  const auto deadline = t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(stop.time_limit_s));
  auto out_of_time = [&] { return Clock::now() >= deadline || (stop.cancel && stop.cancel()); };
  const std::size_t cap = std::max<std::size_t>(options.roadmap_vertices, q.goals.size() + 64);
  // Phase 1, the roadmap: at most `roadmap_samples` new vertices (and a
  // quarter of the time), so that a roadmap that cannot answer yet costs
  // little. Phase 2: the configured planner (default RRTConnect) on the same
  // SpaceInformation for the rest of the time; its path, checked in this
  // state, goes into the roadmap for later queries.
  bool solved = false, first = true;
  const auto phase1_end =
      t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(0.25 * stop.time_limit_s));
  while (!solved && options.roadmap_samples > 0) {
    // Memory: a roadmap at its cap is dropped and grown again from nothing.
    if (rm.planner->milestoneCount() + goal_states.size() + 1 >= cap) {
      rm.planner->clear();
      ++rm.rebuilds;
    }
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    pdef->addStartState(start);
    auto goals = std::make_shared<ob::GoalStates>(si);
    for (const auto& gs : goal_states) goals->addState(gs);
    pdef->setGoal(goals);
    rm.planner->setProblemDefinition(pdef);  // clears the previous query, keeps the roadmap
    if (!rm.planner->isSetup()) {
      next_seed = query_seed;
      rm.planner->setup();
      rm.sampler = last_sampler;
    }
    if (first && rm.sampler) rm.sampler->reseed(query_seed);
    first = false;
    for (const auto& gs : goal_states) rm.planner->add_goal(gs.get());
    RoadmapPRM* planner = rm.planner.get();
    std::size_t polls = 0;
    const std::size_t samples = options.roadmap_samples;
    bool hit_cap = false;
    ob::PlannerTerminationCondition ptc([&] {
      hit_cap = planner->milestoneCount() >= cap;
      return out_of_time() || Clock::now() >= phase1_end || ++polls > samples || hit_cap;
    });
    (void)rm.planner->solve(ptc);
    if (pdef->hasExactSolution()) {
      auto path = pdef->getSolutionPath()->as<og::PathGeometric>();
      if (extract(si, js, *path, options.simplify, true, r.path)) {
        solved = true;
        break;
      }
      // LazyPRM checked every vertex and edge of its path in this state, so
      // this does not happen; if it did, no mark is trusted any more.
      rm.planner->clearValidity();
    }
    if (!hit_cap) break;  // else: rebuilt at the top, then tried again
  }
  rm.planner->clearQuery();
  if (!solved && !out_of_time()) {
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    pdef->addStartState(start);
    auto goals = std::make_shared<ob::GoalStates>(si);
    for (const auto& gs : goal_states) goals->addState(gs);
    pdef->setGoal(goals);
    next_seed = mix(query_seed, 0x5eed);
    auto fallback = factory(si, options.range);
    fallback->setProblemDefinition(pdef);
    fallback->setup();
    ob::PlannerTerminationCondition ptc([&] { return out_of_time(); });
    (void)fallback->solve(ptc);
    if (pdef->hasExactSolution()) {
      auto path = pdef->getSolutionPath()->as<og::PathGeometric>();
      std::vector<Configuration> out;
      if (extract(si, js, *path, options.simplify, true, out)) {
        solved = true;
        r.path = std::move(out);
        std::vector<ob::ScopedState<>> kept_states;
        std::vector<const ob::State*> states;
        for (const auto& c : r.path) kept_states.push_back(js.state(c));
        for (const auto& st : kept_states) states.push_back(st.get());
        if (rm.planner->isSetup() && rm.planner->milestoneCount() + states.size() < cap)
          rm.planner->add_valid_path(states);
      }
    }
  }
  rm.planner->clearQuery();
  const double spent = seconds_since(t0);
  kq.total_time_s += spent;
  r.total_time_s = kq.total_time_s;
  if (solved) {
    pin_ends(q, goal_map, js, r);
    return finish(MotionStatus::solved, {});
  }
  if (q.resume_key) {
    kq.query = q;
    ++kq.attempts;
    kept_queries.emplace_front(*q.resume_key, std::move(kq));
    while (kept_queries.size() > options.max_kept) kept_queries.pop_back();
  }
  r.path.clear();
  return finish(MotionStatus::timeout, "no path within " + std::to_string(stop.time_limit_s) + " s");
}

// Two arms along one path of their joint space (MotionQuery::with_arm): arm
// a's scene with arm b moved to each checked configuration in place
// (CollisionScene::move_other), b's own scene for b against the world and
// itself; a fresh planner per query.
MotionResult OmplBackend::plan_together(const MotionQuery& q, const StopCondition& stop,
                                        std::chrono::steady_clock::time_point t0) {
  MotionResult r;
  auto finish = [&](MotionStatus st, std::string msg) { return finished(r, st, std::move(msg), t0); };
  const World& top = *impl_->world;
  const World& A = *top.arms[q.arm];
  const World& B = *top.arms[*q.with_arm];
  const std::size_t na = A.robot.dof(), nb = B.robot.dof(), n = na + nb;
  if (q.start.size() != n) return finish(MotionStatus::invalid_query, "start has " + std::to_string(q.start.size()) + " joint values, the two arms " + std::to_string(n));
  if (q.goals.empty()) return finish(MotionStatus::invalid_query, "no goal configuration");
  for (const auto& g : q.goals)
    if (g.size() != n) return finish(MotionStatus::invalid_query, "a goal has " + std::to_string(g.size()) + " joint values, the two arms " + std::to_string(n));
  if (!(stop.time_limit_s > 0.0) || !std::isfinite(stop.time_limit_s))
    return finish(MotionStatus::invalid_query, "time limit must be positive and finite");
  const auto b_pose = std::find_if(q.state.others.begin(), q.state.others.end(),
                                   [&](const ArmPose& p) { return p.arm == *q.with_arm; });
  if (b_pose == q.state.others.end())
    return finish(MotionStatus::invalid_query, "with_arm: the state's others must hold that arm");
  WorldState bstate = q.state;
  bstate.held = b_pose->held;
  bstate.others.clear();
  for (const auto& p : q.state.others)
    if (p.arm != *q.with_arm) bstate.others.push_back(p);
  auto sa = std::make_shared<CollisionScene>(A);
  auto sb = std::make_shared<CollisionScene>(B);
  try {
    WorldState astate = q.state;
    for (auto& p : astate.others)
      if (p.arm == *q.with_arm) p.q.assign(q.start.begin() + static_cast<std::ptrdiff_t>(na), q.start.end());
    sa->set_state(astate);
    sb->set_state(bstate);
  } catch (const std::invalid_argument& e) {
    return finish(MotionStatus::invalid_query, e.what());
  }
  // The two arms' joints, arm a's first: one joint space (continuous joints
  // as SO2 components, as for one arm).
  std::vector<Joint> both = A.robot.joints();
  both.insert(both.end(), B.robot.joints().begin(), B.robot.joints().end());
  JointSpace js(std::move(both));
  js.seed_samplers(mix(impl_->options.seed, (1ULL << 62) + impl_->counter++));
  auto si = std::make_shared<ob::SpaceInformation>(js.space());
  const std::size_t other = *q.with_arm;
  auto valid = [sa, sb, na, nb, other](std::span<const double> v) {
    sa->move_other(other, v.subspan(na, nb));
    return !sa->in_collision(v.first(na)) && !sb->in_collision(v.subspan(na, nb));
  };
  si->setStateValidityChecker([valid, js](const ob::State* st) {
    return js.space()->satisfiesBounds(st) && js.with_values(st, valid);
  });
  si->setStateValidityCheckingResolution(impl_->options.resolution);
  si->setup();
  const ob::ScopedState<> start = js.state(q.start);
  if (!si->isValid(start.get())) return finish(MotionStatus::invalid_start, "the two arms' start is in collision or outside the limits");
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->addStartState(start);
  auto goals = std::make_shared<ob::GoalStates>(si);
  std::vector<std::size_t> goal_map;
  for (std::size_t g = 0; g < q.goals.size(); ++g) {
    const ob::ScopedState<> gs = js.state(q.goals[g]);
    if (!si->isValid(gs.get())) continue;
    goals->addState(gs);
    goal_map.push_back(g);
  }
  if (goal_map.empty()) return finish(MotionStatus::invalid_goal, "every goal of the two arms is in collision or outside the limits");
  pdef->setGoal(goals);
  auto planner = impl_->factory(si, impl_->options.range);
  planner->setProblemDefinition(pdef);
  planner->setup();
  const auto deadline = t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(stop.time_limit_s));
  ob::PlannerTerminationCondition ptc([&] { return Clock::now() >= deadline || (stop.cancel && stop.cancel()); });
  (void)planner->solve(ptc);
  r.total_time_s = seconds_since(t0);
  if (!pdef->hasExactSolution())
    return finish(MotionStatus::timeout, "no path of the two arms within " + std::to_string(stop.time_limit_s) + " s");
  auto path = pdef->getSolutionPath()->as<og::PathGeometric>();
  (void)Impl::extract(si, js, *path, impl_->options.simplify, false, r.path);
  Impl::pin_ends(q, goal_map, js, r);
  return finish(MotionStatus::solved, {});
}

}  // namespace ltlmp::motion
