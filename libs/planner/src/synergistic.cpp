#include "ltlmp/planner/synergistic.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <set>
#include <fmt/core.h>
#include <map>
#include <stdexcept>
#include <tuple>
#include <utility>

#include <ltlmp/abstraction/manipulation.hpp>
#include <ltlmp/abstraction/naive.hpp>
#include <ltlmp/automaton/translate.hpp>
#include <ltlmp/ltl/parse.hpp>
#include <ltlmp/motion/controller.hpp>
#include <ltlmp/planner/steps.hpp>
#include <ltlmp/planner/task_plan.hpp>
#include <ltlmp/product/dispatch.hpp>
#include <ltlmp/product/guide.hpp>
#include <ltlmp/product/product.hpp>
#include <ltlmp/scene/relevance.hpp>

#include "dead_facts.hpp"

namespace ltlmp::planner {

// ------------------------------------------------------------ geometry

WorldGeometry::WorldGeometry(std::shared_ptr<const motion::World> world) : world_(std::move(world)) {
  if (!world_) throw std::invalid_argument("WorldGeometry: no world");
}
motion::Configuration WorldGeometry::start() const { return world_->home; }
const std::vector<motion::Configuration>& WorldGeometry::pre_images(motion::Action a, std::size_t location,
                                                                    std::size_t object) const {
  return world_->pre_images(a, location, object);
}
const std::vector<motion::Configuration>& WorldGeometry::post_images(motion::Action a, std::size_t location,
                                                                     std::size_t object) const {
  return world_->post_images(a, location, object);
}
bool WorldGeometry::controller_free(std::size_t location, std::size_t object, std::size_t image,
                                    const motion::WorldState& state) const {
  if (world_->images.at(location).at(object).approach.size() <= image) return true;  // no lines recorded
  // Exact meshes, as load_world checked the lines (a concave gripper's hull fills its jaws).
  if (!exact_) exact_ = std::make_shared<motion::CollisionScene>(*world_, 0.0, motion::MeshCheck::exact);
  return !motion::controller_contact(*exact_, location, object, image, state);
}
std::vector<std::size_t> WorldGeometry::objects_touched(const std::vector<motion::Configuration>& path,
                                                       const motion::WorldState& state,
                                                       const std::vector<std::size_t>& candidates) const {
  std::vector<std::size_t> found;
  if (path.empty() || candidates.empty()) return found;
  if (!planner_) planner_ = std::make_shared<motion::CollisionScene>(*world_, world_->padding, world_->collision);
  auto candidate = [&](const std::string& who) -> std::optional<std::size_t> {
    if (who.rfind("object:", 0) != 0) return std::nullopt;
    const auto o = world_->object_index(who.substr(7));
    if (!o || std::find(candidates.begin(), candidates.end(), *o) == candidates.end()) return std::nullopt;
    return o;
  };
  // Every configuration along the path, no joint moving more than 0.01 rad
  // between two; a colliding one names its first contact. When that is not
  // a candidate (a touch the planner's own check tolerated), the candidates
  // are tried one by one on it below.
  constexpr double kStep = 0.01;
  constexpr std::size_t kAmbiguous = 64;
  std::vector<motion::Configuration> ambiguous;
  planner_->set_state(state);
  auto look = [&](const motion::Configuration& q) {
    if (!planner_->in_collision(q)) return;
    const auto c = planner_->first_contact(q);
    if (!c) return;
    if (auto o = candidate(c->second)) found.push_back(*o);
    else if (ambiguous.size() < kAmbiguous) ambiguous.push_back(q);
  };
  motion::Configuration q;
  for (std::size_t w = 0; w < path.size(); ++w) {
    look(path[w]);
    if (w + 1 == path.size()) break;
    const auto& a = path[w];
    const auto& b = path[w + 1];
    // The short way round for a continuous joint, as the planner moved it.
    const double d = world_->robot.max_difference(a, b);
    const auto n = static_cast<std::size_t>(std::ceil(d / kStep));
    q.resize(a.size());
    for (std::size_t t = 1; t < n; ++t) {
      const double f = static_cast<double>(t) / static_cast<double>(n);
      world_->robot.interpolate(a, b, f, q);
      look(q);
    }
  }
  std::sort(found.begin(), found.end());
  found.erase(std::unique(found.begin(), found.end()), found.end());
  if (!ambiguous.empty()) {
    // Those free with every candidate taken away collide with candidates
    // only; each candidate alone then says whether it is one of them.
    motion::WorldState none = state;
    for (auto e : candidates)
      if (e < none.placement.size()) none.placement[e] = motion::WorldState::nowhere;
    planner_->set_state(none);
    std::erase_if(ambiguous, [&](const motion::Configuration& a) { return planner_->in_collision(a); });
    for (auto d : candidates) {
      if (ambiguous.empty()) break;
      if (std::binary_search(found.begin(), found.end(), d) || d >= state.placement.size()) continue;
      motion::WorldState only = none;
      only.placement[d] = state.placement[d];
      planner_->set_state(only);
      if (std::any_of(ambiguous.begin(), ambiguous.end(), [&](const auto& a) { return planner_->in_collision(a); }))
        found.push_back(d);
    }
    std::sort(found.begin(), found.end());
  }
  return found;
}

std::vector<std::string> WorldGeometry::joint_names() const {
  std::vector<std::string> out;
  for (const auto& j : world_->robot.joints()) out.push_back(j.name);
  return out;
}

std::size_t WorldGeometry::num_arms() const { return world_->arms.empty() ? 1 : world_->arms.size(); }
const motion::World& WorldGeometry::arm(std::size_t k) const {
  if (world_->arms.empty()) {
    if (k != 0) throw std::out_of_range("WorldGeometry: the robot has one arm");
    return *world_;
  }
  return *world_->arms.at(k);
}
motion::CollisionScene& WorldGeometry::exact_scene(std::size_t k) const {
  if (arm_exact_.size() <= k) arm_exact_.resize(k + 1);
  if (!arm_exact_[k]) arm_exact_[k] = std::make_shared<motion::CollisionScene>(arm(k), 0.0, motion::MeshCheck::exact);
  return *arm_exact_[k];
}
std::string WorldGeometry::arm_name(std::size_t k) const { return arm(k).arm_name; }
motion::Configuration WorldGeometry::arm_start(std::size_t k) const { return arm(k).home; }
const std::vector<motion::Configuration>& WorldGeometry::arm_pre_images(std::size_t k, motion::Action a,
                                                                        std::size_t location, std::size_t object) const {
  return arm(k).pre_images(a, location, object);
}
const std::vector<motion::Configuration>& WorldGeometry::arm_post_images(std::size_t k, motion::Action a,
                                                                         std::size_t location, std::size_t object) const {
  return arm(k).post_images(a, location, object);
}
std::vector<std::string> WorldGeometry::arm_joint_names(std::size_t k) const {
  std::vector<std::string> out;
  for (const auto& j : arm(k).robot.joints()) out.push_back(j.name);
  return out;
}
bool WorldGeometry::arm_controller_free(std::size_t k, std::size_t location, std::size_t object, std::size_t image,
                                        const motion::WorldState& state) const {
  if (arm(k).images.at(location).at(object).approach.size() <= image) return true;  // no lines recorded
  return !motion::controller_contact(exact_scene(k), location, object, image, state);
}
const motion::HandoffImages* WorldGeometry::handoff(const std::string& node, std::size_t object, std::size_t giver,
                                                    std::size_t receiver) const {
  const auto site = world_->handoff_site(node);
  return site ? world_->handoff(*site, object, giver, receiver) : nullptr;
}
bool WorldGeometry::handoff_free(const std::string& node, std::size_t object, std::size_t giver, std::size_t receiver,
                                 std::size_t image, const motion::WorldState& state) const {
  const motion::HandoffImages* h = handoff(node, object, giver, receiver);
  if (!h || image >= h->giver.size()) return false;
  return !motion::handoff_contact(exact_scene(receiver), exact_scene(giver), *h, object, giver, receiver, image, state);
}

std::size_t WorldGeometry::arm_image_grasp(std::size_t k, std::size_t location, std::size_t object,
                                           std::size_t image) const {
  return arm(k).image_grasp(location, object, image);
}
std::optional<PlanGrasp> WorldGeometry::arm_grasp_record(std::size_t k, std::size_t location, std::size_t object,
                                                         std::size_t image) const {
  const auto& im = arm(k).images.at(location).at(object);
  if (image >= im.grasp.size()) return std::nullopt;
  const motion::ImageGrasp& ig = im.grasp[image];
  const motion::Grasp& g = arm(k).objects.at(object).grasps.at(ig.grasp);
  return PlanGrasp{g.name, motion::to_string(g.kind), ig.yaw, {ig.approach.x(), ig.approach.y(), ig.approach.z()}};
}
std::size_t WorldGeometry::handoff_grasp(std::size_t object) const { return arm(0).side_grasp(object).value_or(0); }
std::optional<PlanGrasp> WorldGeometry::handoff_grasp_record(std::size_t object) const {
  const auto g = arm(0).side_grasp(object);
  if (!g) return std::nullopt;
  const motion::Grasp& gr = arm(0).objects.at(object).grasps.at(*g);
  return PlanGrasp{gr.name, motion::to_string(gr.kind), 0.0, {0.0, 0.0, 0.0}};
}

std::vector<std::pair<std::size_t, std::size_t>> unreachable_pairs(const Geometry& geometry, std::size_t locations,
                                                                   std::size_t objects) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (std::size_t l = 0; l < locations; ++l)
    for (std::size_t o = 0; o < objects; ++o) {
      bool none = true;  // several arms: no arm has one
      for (std::size_t k = 0; k < geometry.num_arms() && none; ++k)
        none = geometry.arm_pre_images(k, motion::Action::grasp, l, o).empty();
      if (none) out.emplace_back(l, o);
    }
  return out;
}

// ------------------------------------------------------------ segments

namespace {
bool free_motion(abstraction::Action a) { return a == abstraction::Action::Move || a == abstraction::Action::Hold; }
}  // namespace

std::vector<Segment> split_segments(const std::vector<abstraction::Step>& steps) {
  std::vector<Segment> out;
  std::size_t i = 0;
  while (i < steps.size()) {
    if (!free_motion(steps[i].action)) { ++i; continue; }
    std::size_t j = i;
    while (j + 1 < steps.size() && free_motion(steps[j + 1].action)) ++j;
    if (j + 1 < steps.size()) out.push_back({i, j, j + 1});
    i = j + 1;
  }
  return out;
}

std::vector<Segment> split_segments(const std::vector<product::GuideStep>& steps) {
  std::vector<abstraction::Step> s;
  s.reserve(steps.size());
  for (const auto& g : steps) s.push_back(g.step);
  return split_segments(s);
}

// ------------------------------------------------------------ the loop

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// A query's identity: a solved one recalled under this key is exactly valid
// (same start, same goals, same obstacles).
struct QueryKey {
  motion::Configuration start;
  motion::Action action;
  std::size_t location, object;
  std::vector<int> placement;
  std::optional<std::size_t> held;
  // Several arms: the arm, what its segment ends at (0 GRASP/PLACE, 1 the
  // giver's and 2 the receiver's side of a handoff, with its image), and
  // the other arms where they stand (arm, held + 1, joints...).
  std::size_t arm = 0;
  int role = 0;
  std::size_t image = 0;
  std::vector<double> others = {};
  // Grasps: how the held object is held, and the grasps the goals may have
  // (a GRASP's: those the next PLACE of its object can use; a PLACE's: the
  // held one). Empty: any.
  std::size_t held_grasp = 0;
  std::vector<std::size_t> allowed = {};
  friend bool operator<(const QueryKey& a, const QueryKey& b) {
    return std::tie(a.start, a.action, a.location, a.object, a.placement, a.held, a.arm, a.role, a.image, a.others,
                    a.held_grasp, a.allowed) <
           std::tie(b.start, b.action, b.location, b.object, b.placement, b.held, b.arm, b.role, b.image, b.others,
                    b.held_grasp, b.allowed);
  }
};

std::vector<double> others_key(const std::vector<motion::ArmPose>& others) {
  std::vector<double> out;
  for (const auto& a : others) {
    out.push_back(static_cast<double>(a.arm));
    out.push_back(a.held ? static_cast<double>(*a.held + 1) : 0.0);
    out.push_back(static_cast<double>(a.held_grasp));
    out.insert(out.end(), a.q.begin(), a.q.end());
  }
  return out;
}

struct Entry {
  std::uint64_t resume_key = 0;
  bool solved = false;
  bool dead = false;  // failed for a reason more time will not cure (invalid start/goal, no goals)
  // Why, when the reason is the world state alone: the transition into the
  // segment's GRASP/PLACE is removed wherever a guide reaches this entry.
  std::optional<std::string> dead_because;
  bool looked_for_blockers = false;  // relevance: planned once without the left-out objects
  std::vector<motion::Configuration> path;
  std::size_t goal_index = 0;
};

enum class Outcome { solved, failed, readd };

template <class A>
class Loop {
 public:
  using P = product::Product<A>;
  using S = typename P::state_type;

  Loop(const scene::Scenario& s, const automaton::Dfa& dfa, const Geometry& geo, motion::MotionBackend& backend,
       const SynergisticOptions& opt)
      : s_(s), dfa_(dfa), geo_(geo), backend_(backend), opt_(opt),
        unreachable_(unreachable_pairs(geo, s.num_locations(), s.num_objects())) {
    // Several arms: no relevance reduction (its probe for left-out blockers
    // plans one arm's segment; docs/planner.md "Several arms").
    if (opt_.relevance && !opt_.heuristic && !kArms) red_ = scene::reduce_irrelevant(s_, dfa_.aps());
    build();
  }

  SynergisticResult run(const std::string& formula) {
    const auto t0 = Clock::now();
    SynergisticResult r;
    PlanFile& pf = r.plan;
    pf.formula = formula;
    pf.semantics = std::string(automaton::to_string(opt_.semantics));
    pf.abstraction = std::string(abs_->name());
    pf.stats.dfa_states = prod_->dfa().num_states();
    pf.stats.automaton = prod_->dfa().on_the_fly() ? "lazy" : "explicit";
    pf.joints = geo_.joint_names();
    for (const auto& [l, o] : unreachable_)
      pf.stats.unreachable.emplace_back(s_.locations()[l].name, s_.objects()[o].name);
    pf.status = "timeout";
    // The budget a run that stops names in stats.stopped_at (cli.md).
    search::StopCondition whole;
    whole.time_limit_s = opt_.time_limit_s;
    whole.max_memory_bytes = opt_.max_memory_bytes;
    whole.max_stored = opt_.max_stored;
    const auto interrupted = [&] {
      pf.status = "stopped";
      pf.stats.stopped_at = search::describe(search::StopReason::Interrupted, whole);
    };
    while (true) {
      if (cancelled()) { interrupted(); break; }
      const double left = opt_.time_limit_s - since(t0);
      if (left <= 0) {
        pf.stats.stopped_at = search::describe(search::StopReason::Time, whole);
        break;
      }
      if (opt_.max_iterations != 0 && pf.stats.iterations >= opt_.max_iterations) {
        pf.status = "stopped";
        pf.stats.stopped_at = "the iteration limit (" + std::to_string(opt_.max_iterations) + ")";
        break;
      }
      // The reduction's bet is that a left-out object found in the way is
      // found by the probe (blockers()); a geometry that cannot tell (no
      // shapes) or a blocker no probe motion touches would keep the loop in
      // the reduced scene forever: half the time limit is all it gets.
      if (red_ && since(t0) > opt_.time_limit_s / 2) {
        if (opt_.progress)
          opt_.progress(fmt::format("half the time limit spent with {} objects left out; searching the whole scene",
                                    red_->dropped.size()));
        red_.reset();
        build();
      }
      ++pf.stats.iterations;
      product::GuideOptions go;
      go.strategy = opt_.search;
      go.weight = opt_.weight;
      go.stop.time_limit_s = left;
      go.stop.max_memory_bytes = opt_.max_memory_bytes;
      go.stop.max_stored = opt_.max_stored;
      go.symmetry = opt_.symmetry;
      go.stop.cancel = opt_.cancel;
      // Auto: a guide fast, and a bounded effort to improve it, so that
      // proofs on large scenes leave the motion planner its time.
      if (opt_.search == product::Strategy::Auto) go.improve_time_s = std::max(0.5, opt_.time_limit_s / 20);
      go.heuristic = opt_.heuristic;
      go.heuristic_admissible = opt_.heuristic_admissible;
      auto g = product::find_guide(*prod_, go);
      pf.stats.task_time_s += g.stats.time_s;
      pf.stats.expanded += g.stats.expanded;
      pf.stats.product_nodes = std::max<std::size_t>(pf.stats.product_nodes, g.stats.stored);
      if (g.status == search::Status::Infeasible && red_) {
        // Exact under the initial weights, the reduction need not be once
        // transitions are removed: the whole scene decides.
        if (opt_.progress)
          opt_.progress(fmt::format("iteration {}: no guide with {} objects left out; searching the whole scene",
                                    pf.stats.iterations, red_->dropped.size()));
        red_.reset();
        build();
        --pf.stats.iterations;  // the same iteration, on the whole scene
        continue;
      }
      if (g.status == search::Status::Infeasible) {
        pf.status = "infeasible";
        r.guide.clear();
        PlanExplanation e = conjuncts_without_guide(formula, t0);
        // One fact per action and cause, the arrangements of objects that
        // do not matter folded; led by what cannot be moved.
        detail::FoldedFacts folded = detail::fold_facts(facts_, s_, unreachable_);
        e.facts = std::move(folded.facts);
        e.causes = std::move(folded.causes);
        if (facts_.empty()) {
          e.text = "no guide exists in the " + pf.abstraction + " abstraction";
          if (!unreachable_.empty()) e.text += " without the grasps and places that have no pre-image (stats.unreachable)";
        } else {
          e.text = facts_.size() == 1
                       ? std::string("no guide remains once the transition that the geometry rules out is removed")
                       : fmt::format("no guide remains once the {} transitions that the geometry rules out are removed",
                                     facts_.size());
        }
        if (e.conjuncts.size() > 1 || (e.conjuncts.size() == 1 && e.conjuncts.front() != formula))
          e.text += "; " + minimal_text(e);
        if (!e.causes.empty()) {
          std::string lead;
          for (const auto& c : e.causes) lead += (lead.empty() ? "" : "; ") + c.substr(0, c.find(':'));
          e.text = lead + ", so " + e.text;
        }
        pf.explanation = std::move(e);
        break;
      }
      if (!g) {  // stopped: out of time, or another budget
        pf.status = search::to_string(g.status, g.stats.stop_reason);
        pf.stats.stopped_at = search::describe(cancelled() ? search::StopReason::Interrupted : g.stats.stop_reason, whole);
        break;
      }
      if (cancelled()) { interrupted(); break; }
      // The guide in the whole scene's terms: the left-out objects where
      // they stand. Geometry, motions and the plan file speak only these.
      std::vector<product::GuideStep> steps = g.steps;
      if (red_)
        for (auto& st : steps) st.step = lift(*red_, s_, st.step);
      r.guide = readable_guide(s_, steps);
      std::vector<PlanMotion> motions;
      const Outcome out = realize(g, steps, motions, r, pf.stats.motion_time_s, t0);
      if (opt_.progress)
        opt_.progress(fmt::format("iteration {}: guide cost {:g} ({} steps), {}; {} queries ({} solved, {} failed), "
                                  "{} dead without a query, {} recalled, {:.2f} s",
                                  pf.stats.iterations, g.cost, g.steps.size(),
                                  out == Outcome::solved ? "all segments solved"
                                  : out == Outcome::readd ? "left-out objects in the way: " + names(readd_)
                                                          : std::string("a segment failed"),
                                  r.queries, r.segments_solved, r.segments_failed, r.segments_dead,
                                  r.segments_recalled, since(t0)));
      if (out == Outcome::readd) {
        for (auto o : readd_) {
          kept_.push_back(static_cast<std::uint32_t>(o));
          pf.stats.readded_objects.push_back(s_.objects()[o].name);
        }
        red_ = scene::reduce_irrelevant(s_, dfa_.aps(), kept_);
        build();
        continue;
      }
      if (out == Outcome::solved) {
        pf.status = "solved";
        pf.cost = g.initial_cost;
        for (const auto& st : steps) pf.steps.push_back(to_plan_step(s_, st));
        if (kArms) {
          pf.joints.clear();
          for (std::size_t k = 0; k < geo_.num_arms(); ++k) {
            auto js = geo_.arm_joint_names(k);
            pf.joints.insert(pf.joints.end(), js.begin(), js.end());
            pf.arm_joints.emplace_back(geo_.arm_name(k), std::move(js));
          }
        }
        pf.motions = std::move(motions);
        break;
      }
    }
    if (red_) pf.stats.left_out_objects = red_->dropped.size();
    r.time_s = since(t0);
    return r;
  }

 private:
  // The scene the guide searches run on: the reduction's, or the whole.
  const scene::Scenario& scene() const { return red_ ? red_->scenario : s_; }

  // A fresh abstraction and product on scene(): weights start again; the
  // solved and dead segments in cache_ (whole-scene keys) carry over.
  void build() {
    prod_.reset();
    abs_ = std::make_unique<A>(scene());
    prod_ = std::make_unique<P>(*abs_, dfa_, scene());
    forbid_unreachable(*prod_);
    // Dead transitions are facts about the whole world: they stay removed
    // (where the abstraction can encode a step; otherwise a guide meeting
    // one finds it dead in the cache and removes it again).
    if constexpr (kEncodes)
      for (const auto& [a, b] : removed_) {
        const auto la = red_ ? lower(*red_, s_, a) : std::optional<abstraction::Step>(a);
        const auto lb = red_ ? lower(*red_, s_, b) : std::optional<abstraction::Step>(b);
        if (la && lb) prod_->remove_transition(abs_->encode(*la), abs_->encode(*lb));
      }
  }

  static constexpr bool kArms = abstraction::is_multi_arm_v<A>;

  static constexpr bool kEncodes = requires(const A& a, const typename A::node_type& n, const abstraction::Step& st) {
    { a.decode(n) } -> std::same_as<abstraction::Step>;
    { a.encode(st) } -> std::same_as<typename A::node_type>;
  };

  void remember_removed(const typename A::node_type& a, const typename A::node_type& b) {
    if constexpr (kEncodes) {
      auto whole = [&](const typename A::node_type& n) {
        return red_ ? lift(*red_, s_, abs_->decode(n)) : abs_->decode(n);
      };
      removed_.emplace_back(whole(a), whole(b));
    }
  }

  // A pair without a pre-image can never get a motion: leave its GRASP and
  // PLACE out of the product before the first guide search, instead of
  // letting every guide through it fail (weights only change costs).
  void forbid_unreachable(P& p) const {
    std::vector<std::uint32_t> reduced_object(s_.num_objects(), 0xffffffffu);
    for (std::uint32_t o = 0; o < s_.num_objects(); ++o) reduced_object[o] = o;
    if (red_) {
      std::fill(reduced_object.begin(), reduced_object.end(), 0xffffffffu);
      for (std::uint32_t k = 0; k < red_->object_of.size(); ++k) reduced_object[red_->object_of[k]] = k;
    }
    for (const auto& [l, o] : unreachable_) {
      const std::uint32_t rl = red_ ? red_->reduced_node(static_cast<std::uint32_t>(l)) : static_cast<std::uint32_t>(l);
      const std::uint32_t ro = reduced_object[o];
      if (rl != 0xffffffffu && ro != 0xffffffffu) p.forbid_grasp_place(rl, ro);
    }
    // Several arms: a pair one arm has no image for is forbidden to that arm.
    if (geo_.num_arms() > 1 && p.num_arms() == geo_.num_arms())
      for (std::uint32_t k = 0; k < geo_.num_arms(); ++k)
        for (std::uint32_t l = 0; l < s_.num_locations(); ++l)
          for (std::uint32_t o = 0; o < s_.num_objects(); ++o)
            if (geo_.arm_pre_images(k, motion::Action::grasp, l, o).empty()) {
              const std::uint32_t rl = red_ ? red_->reduced_node(l) : l;
              const std::uint32_t ro = reduced_object[o];
              if (rl != 0xffffffffu && ro != 0xffffffffu) p.forbid_grasp_place(rl, ro, k);
            }
  }

  std::string names(const std::vector<std::size_t>& objects) const {
    std::string out;
    for (auto o : objects) out += (out.empty() ? "" : ", ") + s_.objects()[o].name;
    return out;
  }

  // Steps each product edge covers: edge k (states k -> k+1) makes explicit
  // steps cover_[k] + 1 .. cover_[k + 1] (one each in the manipulation
  // abstraction; a naive move may become several).
  std::vector<std::size_t> cover(const std::vector<S>& states, std::size_t num_steps) const {
    std::vector<std::size_t> c(states.size());
    if constexpr (abstraction::is_manipulation_v<A> || abstraction::is_multi_arm_v<A>) {
      for (std::size_t k = 0; k < states.size(); ++k) c[k] = k;
    } else {
      std::vector<typename A::node_type> nodes;
      for (std::size_t k = 0; k < states.size(); ++k) {
        nodes.push_back(prod_->node(states[k]));
        c[k] = abs_->explain(nodes).size() - 1;
      }
    }
    if (!c.empty() && c.back() + 1 != num_steps) throw std::logic_error("guide steps do not follow its states");
    return c;
  }

  // The abstraction transitions of a segment: those making steps first+1 .. end
  // (its MOVE/HOLD edges and the edge into its GRASP/PLACE).
  std::vector<std::pair<typename A::node_type, typename A::node_type>> transitions(
      const std::vector<S>& states, const std::vector<std::size_t>& cov, const Segment& seg) const {
    std::vector<std::pair<typename A::node_type, typename A::node_type>> out;
    for (std::size_t k = 0; k + 1 < states.size(); ++k) {
      const std::size_t lo = cov[k] + 1, hi = cov[k + 1];
      if (hi >= seg.first + 1 && lo <= seg.end) out.emplace_back(prod_->node(states[k]), prod_->node(states[k + 1]));
    }
    return out;
  }

  // `steps`: the guide's steps in the whole scene's terms (lifted).
  Outcome realize(const product::Guide<S>& g, const std::vector<product::GuideStep>& steps,
                  std::vector<PlanMotion>& motions, SynergisticResult& r, double& motion_time, Clock::time_point t0) {
    if constexpr (kArms) return realize_arms(g, steps, motions, r, motion_time, t0);
    const auto segments = split_segments(steps);
    const auto cov = cover(g.states, steps.size());
    motion::Configuration start = geo_.start();
    std::optional<std::size_t> from;  // location of the previous GRASP/PLACE
    std::size_t held_grasp = 0;       // how the held object is held
    for (const auto& seg : segments) {
      const auto& end = steps[seg.end].step;
      const auto& first = steps[seg.first].step;
      const bool grasp = end.action == abstraction::Action::Grasp;
      const motion::Action action = grasp ? motion::Action::grasp : motion::Action::place;
      const std::size_t loc = end.ee;
      std::size_t obj = 0;
      if (grasp) {
        const auto it = std::find(end.objects.begin(), end.objects.end(), end.ee);
        if (it == end.objects.end()) throw std::logic_error("a guide grasps where nothing is");
        obj = static_cast<std::size_t>(it - end.objects.begin());
      } else {
        obj = *end.holding;
      }
      motion::WorldState state;
      for (auto p : first.objects)
        state.placement.push_back(p < s_.num_locations() ? static_cast<int>(p) : motion::WorldState::nowhere);
      if (first.holding) state.held = *first.holding;
      // Grasps: a PLACE uses the grasp that holds the object; a GRASP one
      // that its object's next PLACE in the guide has images for.
      std::vector<std::size_t> allowed;
      if (grasp) {
        if (const auto next = next_place(steps, seg.end, obj)) allowed = place_grasps(0, *next, obj);
      } else {
        state.held_grasp = held_grasp;
        allowed = {held_grasp};
      }

      const QueryKey key{start, action, loc, obj, state.placement, state.held, 0, 0, 0, {}, state.held_grasp, allowed};
      auto [it, fresh] = cache_.try_emplace(key);
      Entry& e = it->second;
      if (fresh) e.resume_key = next_key_++;
      const auto trans = transitions(g.states, cov, seg);
      const motion::SegmentLabel segment{from, loc,
                                        first.holding ? std::optional<std::size_t>(*first.holding) : std::nullopt};

      if (e.solved) {
        ++r.segments_recalled;
      } else {
        const auto [goals, usable] = goals_in(action, loc, obj, state, allowed);
        double spent = opt_.query_time_s;  // charged for a segment that cannot be queried
        bool solved = false, queried = false;
        // No goal of the grasp this guide needs (while other grasps have
        // some): a property of the guide, not of the world — it only fails.
        const bool wrong_grasp = goals.empty() && !allowed.empty() && !goals_in(action, loc, obj, state, {}).first.empty();
        if (!e.dead && !goals.empty()) {
          const double left = opt_.time_limit_s - since(t0);
          if (left <= 0 || cancelled()) return Outcome::failed;
          motion::MotionQuery q;
          q.start = start;
          q.goals = goals;
          q.state = state;
          q.resume_key = e.resume_key;
          q.segment = segment;
          const auto res = backend_.plan(q, stop_within(std::min(opt_.query_time_s, left)));
          ++r.queries;
          queried = true;
          // An interrupted query says nothing about the segment: no weight
          // change, no cache entry beyond its kept exploration.
          if (cancelled() && !res) return Outcome::failed;
          motion_time += res.time_s;
          if (res) {
            solved = true;
            e.solved = true;
            e.path = res.path;
            e.goal_index = usable.at(res.goal_index);
          } else if (res.status == motion::MotionStatus::timeout) {
            spent = res.time_s;
          } else {
            e.dead = true;
            backend_.forget(e.resume_key);
            if (res.status == motion::MotionStatus::invalid_goal)
              e.dead_because = fmt::format("every pre-image is in collision ({})", res.message);
          }
        } else if (!e.dead && !wrong_grasp) {
          e.dead = true;
          e.dead_because = "every pre-image's approach or lift line is blocked";
        }
        if (solved) {
          ++r.segments_solved;
        } else {
          ++(queried ? r.segments_failed : r.segments_dead);
          if (e.dead_because && !trans.empty()) {
            // No goal of this GRASP/PLACE exists in this world state, from
            // any start: the transition into it is removed, not re-weighted
            // (docs/planner.md, "Dead transitions").
            // (A dead entry met again after the search was rebuilt is
            // removed again; its fact is listed once.)
            prod_->remove_transition(trans.back().first, trans.back().second);
            remember_removed(trans.back().first, trans.back().second);
            remember_fact(fmt::format("{} of {} at {}", grasp ? "GRASP" : "PLACE", s_.objects()[obj].name,
                                      s_.locations()[loc].name),
                          state, *e.dead_because);
          } else {
            const double amount = opt_.weight_increase * std::max(spent, 1e-3);
            for (const auto& [a, b] : trans) prod_->raise_weight(a, b, amount);
          }
          // Relevance: is a left-out object what stands in the way? Once
          // per segment: a motion without them that touches some.
          if (red_ && !e.looked_for_blockers) {
            e.looked_for_blockers = true;
            readd_ = blockers(start, action, loc, obj, state, allowed, segment, r, motion_time, t0);
            if (!readd_.empty()) return Outcome::readd;
          }
          return Outcome::failed;
        }
      }
      for (const auto& [a, b] : trans) prod_->zero_weight(a, b);
      PlanMotion m;
      m.first_step = seg.first;
      m.last_step = seg.last;
      if (first.holding) m.holding = s_.objects()[*first.holding].name;
      m.path = e.path;
      m.grasp = geo_.arm_grasp_record(0, loc, obj, e.goal_index);
      motions.push_back(std::move(m));
      start = geo_.post_images(action, loc, obj).at(e.goal_index);
      held_grasp = grasp ? geo_.arm_image_grasp(0, loc, obj, e.goal_index) : 0;
      from = loc;
    }
    return Outcome::solved;
  }

  // The step of the first PLACE of `obj` after step `after`, if the guide has one.
  static std::optional<std::size_t> next_place(const std::vector<product::GuideStep>& steps, std::size_t after,
                                               std::size_t obj) {
    for (std::size_t j = after + 1; j < steps.size(); ++j) {
      const auto& st = steps[j].step;
      if (st.action == abstraction::Action::Place && st.holding && *st.holding == obj) return st.ee;
    }
    return std::nullopt;
  }
  // The grasps arm k's PLACE of `obj` at `loc` has pre-images of (sorted, distinct).
  std::vector<std::size_t> place_grasps(std::size_t k, std::size_t loc, std::size_t obj) const {
    std::vector<std::size_t> out;
    const auto& images = geo_.arm_pre_images(k, motion::Action::place, loc, obj);
    for (std::size_t i = 0; i < images.size(); ++i) out.push_back(geo_.arm_image_grasp(k, loc, obj, i));
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }

  // ---------------------------------------------------------- several arms
  //
  // The guide's steps executed one at a time in its order (docs/planner.md,
  // "Several arms"): before each GRASP, PLACE or handoff, the arm (both, for
  // a handoff: the giver first) moves from where its previous controller
  // left it to a pre-image, the other arms standing where they are; their
  // links and held objects are obstacles of the query (WorldState::others).
  struct ArmNow {
    motion::Configuration q;
    std::size_t first = 0;       // the first step of its next segment
    std::size_t held_grasp = 0;  // how it holds what it holds
  };

  // Product edges of arm k's segment ending at step e: its own steps from
  // `first` on and the edge into e (a handoff's is the receiver's step).
  std::vector<std::pair<typename A::node_type, typename A::node_type>> arm_transitions(
      const std::vector<S>& states, const std::vector<product::GuideStep>& steps, std::size_t first, std::size_t e,
      std::size_t k) const {
    std::vector<std::pair<typename A::node_type, typename A::node_type>> out;
    for (std::size_t j = first + 1; j <= e && j < states.size(); ++j)
      if (j == e || steps[j].step.arm == k) out.emplace_back(prod_->node(states[j - 1]), prod_->node(states[j]));
    return out;
  }

  // The world before step e: resting objects, arm k's held object, the
  // other arms where `now` has them with what they hold.
  motion::WorldState arm_state(const abstraction::Step& before, std::size_t k, const std::vector<ArmNow>& now) const {
    motion::WorldState state;
    for (auto p : before.objects)
      state.placement.push_back(p < s_.num_locations() ? static_cast<int>(p) : motion::WorldState::nowhere);
    if (before.arms[k].holding) {
      state.held = *before.arms[k].holding;
      state.held_grasp = now[k].held_grasp;
    }
    for (std::size_t j = 0; j < now.size(); ++j)
      if (j != k) {
        std::optional<std::size_t> h;
        if (before.arms[j].holding) h = *before.arms[j].holding;
        state.others.push_back({j, now[j].q, h, h ? now[j].held_grasp : 0});
      }
    return state;
  }

  // One arm's segment query (cached like one arm's). `objects_only`: the
  // goals that remain with the other arms taken away; none of them is a fact
  // about the world (the transition into e is removed), while goals the
  // other arms block only make this guide fail.
  struct ArmGoal {
    std::vector<motion::Configuration> goals;
    std::vector<std::size_t> usable;  // image index of each goal
    bool objects_only_empty = false;
    std::string why;  // when objects_only_empty
    // The grasps the goals may have (empty: any), and whether that alone
    // left none: the guide fails, the world is not to blame.
    std::vector<std::size_t> allowed;
    bool wrong_grasp = false;
  };
  std::optional<std::size_t> arm_segment(const product::Guide<S>& g, const std::vector<product::GuideStep>& steps,
                                         std::size_t k, std::size_t e, std::vector<ArmNow>& now, int role,
                                         motion::Action action, std::size_t loc, std::size_t obj, std::size_t image,
                                         const ArmGoal& goal, const std::string& what, std::vector<PlanMotion>& motions,
                                         SynergisticResult& r, double& motion_time, Clock::time_point t0,
                                         bool& interrupted) {
    const abstraction::Step& before = steps[e - 1].step;
    const motion::WorldState state = arm_state(before, k, now);
    const QueryKey key{now[k].q,    action, loc,   obj, state.placement, state.held, k, role, image, others_key(state.others),
                       state.held_grasp, goal.allowed};
    auto [it, fresh] = cache_.try_emplace(key);
    Entry& en = it->second;
    if (fresh) en.resume_key = next_key_++;
    const auto trans = arm_transitions(g.states, steps, now[k].first, e, k);
    if (en.solved) {
      ++r.segments_recalled;
    } else {
      double spent = opt_.query_time_s;
      bool solved = false, queried = false;
      if (!en.dead && !goal.goals.empty()) {
        const double left = opt_.time_limit_s - since(t0);
        if (left <= 0 || cancelled()) {
          interrupted = true;
          return std::nullopt;
        }
        motion::MotionQuery q;
        q.start = now[k].q;
        q.goals = goal.goals;
        q.state = state;
        q.resume_key = en.resume_key;
        q.arm = k;
        q.segment = motion::SegmentLabel{std::nullopt, loc < s_.num_locations() ? std::optional<std::size_t>(loc) : std::nullopt,
                                         state.held};
        const auto res = backend_.plan(q, stop_within(std::min(opt_.query_time_s, left)));
        ++r.queries;
        queried = true;
        if (cancelled() && !res) {
          interrupted = true;
          return std::nullopt;
        }
        motion_time += res.time_s;
        if (res) {
          solved = true;
          en.solved = true;
          en.path = res.path;
          en.goal_index = goal.usable.at(res.goal_index);
        } else if (res.status == motion::MotionStatus::timeout) {
          spent = res.time_s;
        } else {
          en.dead = true;  // in this world, with the other arms where they are
          backend_.forget(en.resume_key);
        }
      } else if (!en.dead && !goal.wrong_grasp) {
        en.dead = true;
        if (goal.objects_only_empty) en.dead_because = goal.why;
      }
      if (!solved) {
        ++(queried ? r.segments_failed : r.segments_dead);
        if (en.dead_because && !trans.empty()) {
          prod_->remove_transition(trans.back().first, trans.back().second);
          remember_removed(trans.back().first, trans.back().second);
          remember_fact(what, state, *en.dead_because);
        } else {
          const double amount = opt_.weight_increase * std::max(spent, 1e-3);
          for (const auto& [a, b] : trans) prod_->raise_weight(a, b, amount);
        }
        return std::nullopt;
      }
      ++r.segments_solved;
    }
    for (const auto& [a, b] : trans) prod_->zero_weight(a, b);
    PlanMotion m;
    m.first_step = now[k].first;
    m.last_step = e - 1;
    m.arm = geo_.arm_name(k);
    if (before.arms[k].holding) m.holding = s_.objects()[*before.arms[k].holding].name;
    m.path = en.path;
    m.grasp = role == 0 ? geo_.arm_grasp_record(k, loc, obj, en.goal_index) : geo_.handoff_grasp_record(obj);
    motions.push_back(std::move(m));
    return en.goal_index;
  }

  // A GRASP, PLACE or handoff at step e (a handoff: `arm` the receiver).
  struct ArmEvent {
    std::size_t e = 0, arm = 0;
    std::optional<std::size_t> giver;  // a handoff
    bool grasp = false;
    std::size_t loc = 0, obj = 0;
  };
  std::vector<ArmEvent> arm_events(const std::vector<product::GuideStep>& steps) const {
    using abstraction::Action;
    std::vector<ArmEvent> out;
    const std::size_t K = geo_.num_arms();
    for (std::size_t e = 1; e < steps.size(); ++e) {
      const abstraction::Step& st = steps[e].step;
      const abstraction::Step& before = steps[e - 1].step;
      ArmEvent ev;
      ev.e = e;
      ev.arm = st.arm;
      for (std::size_t k = 0; k < K; ++k)
        if (k != ev.arm && before.arms[k].action == Action::Hold && st.arms[k].action == Action::Move &&
            before.arms[k].holding && !st.arms[k].holding)
          ev.giver = k;
      if (ev.giver) {
        ev.obj = *before.arms[*ev.giver].holding;
        ev.loc = st.arms[ev.arm].ee;
        out.push_back(ev);
        continue;
      }
      const auto& now = st.arms[ev.arm];
      if (before.arms[ev.arm].action == now.action || (now.action != Action::Grasp && now.action != Action::Place))
        continue;
      ev.grasp = now.action == Action::Grasp;
      ev.loc = now.ee;
      if (ev.grasp) {
        // An arm may go into GRASP where nothing rests and stay there to the
        // guide's end (the other arms finish the task; the abstraction has
        // that edge for every arm): no action, no motion.
        const auto it = std::find(st.objects.begin(), st.objects.end(), now.ee);
        if (it == st.objects.end()) continue;
        ev.obj = static_cast<std::size_t>(it - st.objects.begin());
      } else {
        // Likewise a PLACE where another object rests.
        if (std::find(st.objects.begin(), st.objects.end(), now.ee) != st.objects.end()) continue;
        ev.obj = *now.holding;
      }
      out.push_back(ev);
    }
    return out;
  }

  // The goals of arm `a`'s GRASP/PLACE of event `ev` in the objects' world
  // `objects` (no other arms).
  ArmGoal arm_goal(const ArmEvent& ev, const motion::WorldState& objects, std::vector<std::size_t> allowed) const {
    const motion::Action action = ev.grasp ? motion::Action::grasp : motion::Action::place;
    ArmGoal goal;
    goal.allowed = std::move(allowed);
    const auto& images = geo_.arm_pre_images(ev.arm, action, ev.loc, ev.obj);
    bool any_free = false;
    for (std::size_t i = 0; i < images.size(); ++i)
      if (geo_.arm_controller_free(ev.arm, ev.loc, ev.obj, i, objects)) {
        any_free = true;
        if (!grasp_allowed(goal.allowed, geo_.arm_image_grasp(ev.arm, ev.loc, ev.obj, i))) continue;
        goal.goals.push_back(images[i]);
        goal.usable.push_back(i);
      }
    goal.wrong_grasp = goal.goals.empty() && any_free;
    goal.objects_only_empty = !any_free;
    goal.why = images.empty() ? "the arm has no collision-free pre-image there"
                              : "every pre-image's approach or lift line is blocked";
    return goal;
  }

  // The grasps event n's goals may have: a PLACE's, the one the arm holds
  // with; a GRASP's, those the object's next event can continue with (its
  // next PLACE's images by this arm, a handoff's grasp); empty: any.
  std::vector<std::size_t> event_grasps(const std::vector<ArmEvent>& events, std::size_t n,
                                        const std::vector<ArmNow>& now) const {
    const ArmEvent& ev = events[n];
    if (!ev.grasp) return {now[ev.arm].held_grasp};
    for (std::size_t m = n + 1; m < events.size(); ++m) {
      const ArmEvent& nx = events[m];
      if (nx.obj != ev.obj) continue;
      if (nx.giver) return *nx.giver == ev.arm ? std::vector<std::size_t>{geo_.handoff_grasp(ev.obj)} : std::vector<std::size_t>{};
      if (!nx.grasp && nx.arm == ev.arm) return place_grasps(ev.arm, nx.loc, ev.obj);
      return {};
    }
    return {};
  }

  motion::WorldState objects_before(const abstraction::Step& before) const {
    motion::WorldState state;
    for (auto p : before.objects)
      state.placement.push_back(p < s_.num_locations() ? static_cast<int>(p) : motion::WorldState::nowhere);
    return state;
  }

  // Two consecutive GRASPs/PLACEs of different arms, on different objects at
  // different locations, planned as one motion of both arms (their joint
  // space: MotionQuery::with_arm), then the two controllers in step order,
  // each checked with the other arm where it then is. False (nothing
  // changed) when that does not work out: the caller plans them one after
  // the other.
  bool arm_pair(const product::Guide<S>& g, const std::vector<product::GuideStep>& steps,
                const std::vector<ArmEvent>& events, std::size_t n, std::vector<ArmNow>& now,
                std::vector<PlanMotion>& motions, SynergisticResult& r, double& motion_time, Clock::time_point t0,
                bool& interrupted) {
    const ArmEvent& ea = events[n];
    const ArmEvent& eb = events[n + 1];
    const std::size_t a = ea.arm, b = eb.arm;
    const abstraction::Step& before_a = steps[ea.e - 1].step;
    const abstraction::Step& before_b = steps[eb.e - 1].step;
    const ArmGoal ga = arm_goal(ea, objects_before(before_a), event_grasps(events, n, now));
    const ArmGoal gb = arm_goal(eb, objects_before(before_b), event_grasps(events, n + 1, now));
    if (ga.goals.empty() || gb.goals.empty()) return false;
    const motion::WorldState state = arm_state(before_a, a, now);  // b at its start, holding what it holds
    // Key: the arms, their starts, both events, the world.
    std::vector<double> key{static_cast<double>(a), static_cast<double>(b), static_cast<double>(ea.loc),
                            static_cast<double>(ea.obj), ea.grasp ? 1.0 : 0.0, static_cast<double>(eb.loc),
                            static_cast<double>(eb.obj), eb.grasp ? 1.0 : 0.0};
    key.insert(key.end(), now[a].q.begin(), now[a].q.end());
    for (int p : state.placement) key.push_back(p);
    for (int p : objects_before(before_b).placement) key.push_back(p);
    key.push_back(state.held ? static_cast<double>(*state.held) : -1.0);
    key.push_back(static_cast<double>(state.held_grasp));
    const auto ok = others_key(state.others);
    key.insert(key.end(), ok.begin(), ok.end());
    // The grasps each may use (a separator between the two lists).
    for (auto x : ga.allowed) key.push_back(static_cast<double>(x));
    key.push_back(-1.0);
    for (auto x : gb.allowed) key.push_back(static_cast<double>(x));
    auto [it, fresh] = pairs_.try_emplace(key);
    PairEntry& pe = it->second;
    if (!fresh && !pe.solved) return false;
    if (fresh) {
      const double left = opt_.time_limit_s - since(t0);
      if (left <= 0 || cancelled()) {
        interrupted = true;
        return false;
      }
      motion::MotionQuery q;
      q.arm = a;
      q.with_arm = b;
      q.start = now[a].q;
      q.start.insert(q.start.end(), now[b].q.begin(), now[b].q.end());
      std::vector<std::pair<std::size_t, std::size_t>> combo;
      for (std::size_t i = 0; i < ga.goals.size(); ++i)
        for (std::size_t j = 0; j < gb.goals.size(); ++j) {
          auto c = ga.goals[i];
          c.insert(c.end(), gb.goals[j].begin(), gb.goals[j].end());
          q.goals.push_back(std::move(c));
          combo.emplace_back(ga.usable[i], gb.usable[j]);
        }
      q.state = state;
      const auto res = backend_.plan(q, stop_within(std::min(opt_.query_time_s, left)));
      ++r.queries;
      motion_time += res.time_s;
      if (cancelled() && !res) {
        interrupted = true;
        return false;
      }
      if (!res) {  // pe stays unsolved: these two go one after the other
        ++r.segments_failed;
        return false;
      }
      const std::size_t na = now[a].q.size();
      for (const auto& c : res.path) {
        pe.path_a.emplace_back(c.begin(), c.begin() + static_cast<std::ptrdiff_t>(na));
        pe.path_b.emplace_back(c.begin() + static_cast<std::ptrdiff_t>(na), c.end());
      }
      pe.image_a = combo.at(res.goal_index).first;
      pe.image_b = combo.at(res.goal_index).second;
      // The controllers where the arms then are: a's with b waiting at its
      // pre-image, b's with a at its post-image.
      const motion::Action act_a = ea.grasp ? motion::Action::grasp : motion::Action::place;
      const auto post_a = geo_.arm_post_images(a, act_a, ea.loc, ea.obj).at(pe.image_a);
      motion::WorldState wa = objects_before(before_a);
      wa.others = state.others;
      for (auto& p : wa.others)
        if (p.arm == b) p.q = pe.path_b.back();
      motion::WorldState wb = objects_before(before_b);
      wb.others = arm_state(before_b, b, now).others;
      for (auto& p : wb.others)
        if (p.arm == a) p.q = post_a;
      pe.solved = geo_.arm_controller_free(a, ea.loc, ea.obj, pe.image_a, wa) &&
                  geo_.arm_controller_free(b, eb.loc, eb.obj, pe.image_b, wb);
      if (!pe.solved) {
        ++r.segments_failed;
        return false;
      }
      ++r.segments_solved;
    } else {
      ++r.segments_recalled;
    }
    for (const auto& [x, y] : arm_transitions(g.states, steps, now[a].first, ea.e, a)) prod_->zero_weight(x, y);
    for (const auto& [x, y] : arm_transitions(g.states, steps, now[b].first, eb.e, b)) prod_->zero_weight(x, y);
    PlanMotion ma, mb;
    ma.first_step = now[a].first;
    ma.last_step = ea.e - 1;
    ma.arm = geo_.arm_name(a);
    if (before_a.arms[a].holding) ma.holding = s_.objects()[*before_a.arms[a].holding].name;
    ma.path = pe.path_a;
    ma.grasp = geo_.arm_grasp_record(a, ea.loc, ea.obj, pe.image_a);
    mb.first_step = now[b].first;
    mb.last_step = eb.e - 1;
    mb.arm = geo_.arm_name(b);
    if (before_b.arms[b].holding) mb.holding = s_.objects()[*before_b.arms[b].holding].name;
    mb.path = pe.path_b;
    mb.grasp = geo_.arm_grasp_record(b, eb.loc, eb.obj, pe.image_b);
    mb.with_previous = true;
    motions.push_back(std::move(ma));
    motions.push_back(std::move(mb));
    const motion::Action act_a = ea.grasp ? motion::Action::grasp : motion::Action::place;
    const motion::Action act_b = eb.grasp ? motion::Action::grasp : motion::Action::place;
    now[a].q = geo_.arm_post_images(a, act_a, ea.loc, ea.obj).at(pe.image_a);
    now[a].first = ea.e + 1;
    now[a].held_grasp = ea.grasp ? geo_.arm_image_grasp(a, ea.loc, ea.obj, pe.image_a) : 0;
    now[b].q = geo_.arm_post_images(b, act_b, eb.loc, eb.obj).at(pe.image_b);
    now[b].first = eb.e + 1;
    now[b].held_grasp = eb.grasp ? geo_.arm_image_grasp(b, eb.loc, eb.obj, pe.image_b) : 0;
    return true;
  }

  Outcome realize_arms(const product::Guide<S>& g, const std::vector<product::GuideStep>& steps,
                       std::vector<PlanMotion>& motions, SynergisticResult& r, double& motion_time,
                       Clock::time_point t0) {
    const std::size_t K = geo_.num_arms();
    std::vector<ArmNow> now(K);
    for (std::size_t k = 0; k < K; ++k) now[k].q = geo_.arm_start(k);
    bool interrupted = false;
    const auto events = arm_events(steps);
    for (std::size_t n = 0; n < events.size(); ++n) {
      const ArmEvent& ev = events[n];
      const std::size_t e = ev.e, a = ev.arm;
      const abstraction::Step& before = steps[e - 1].step;
      if (ev.giver) {
        // A handoff at the receiver's node: the giver to a handoff image,
        // then the receiver to the paired one.
        const std::size_t obj = ev.obj;
        const std::string& node = s_.node_name(static_cast<std::uint32_t>(ev.loc));
        const motion::HandoffImages* h = geo_.handoff(node, obj, *ev.giver, a);
        motion::WorldState objects = objects_before(before);
        ArmGoal gg;
        // Both arms hold the object with the handoff's grasp: a giver that
        // holds it otherwise cannot hand it over in this guide.
        gg.wrong_grasp = now[*ev.giver].held_grasp != geo_.handoff_grasp(obj);
        if (h && !gg.wrong_grasp)
          for (std::size_t i = 0; i < h->giver.size(); ++i)
            if (geo_.handoff_free(node, obj, *ev.giver, a, i, objects)) {
              gg.goals.push_back(h->giver[i]);
              gg.usable.push_back(i);
            }
        gg.objects_only_empty = gg.goals.empty() && !gg.wrong_grasp;
        gg.why = h ? "every handoff image's approach or retreat line is blocked"
                   : "the geometry has no handoff pose there (geometry.handoffs) or no pair of arm configurations for it";
        const std::string what = fmt::format("the handoff of {} from {} to {} at {}", s_.objects()[obj].name,
                                             geo_.arm_name(*ev.giver), geo_.arm_name(a), node);
        const auto i = arm_segment(g, steps, *ev.giver, e, now, 1, motion::Action::place, ev.loc, obj, 0, gg, what,
                                   motions, r, motion_time, t0, interrupted);
        if (!i) return Outcome::failed;
        // The giver waits at its image, holding the object, while the receiver comes.
        now[*ev.giver].q = h->giver[*i];
        ArmGoal rg;
        rg.goals.push_back(h->receiver[*i]);
        rg.usable.push_back(*i);
        const auto j = arm_segment(g, steps, a, e, now, 2, motion::Action::grasp, ev.loc, obj, *i, rg, what,
                                   motions, r, motion_time, t0, interrupted);
        if (!j) return Outcome::failed;
        now[*ev.giver].q = h->giver_post[*i];
        now[a].q = h->receiver_post[*i];
        now[*ev.giver].first = now[a].first = e;
        now[a].held_grasp = geo_.handoff_grasp(obj);
        continue;
      }
      // Two arms at once where the next action is another arm's, on another
      // object at another location.
      if (opt_.arms_at_once && n + 1 < events.size()) {
        const ArmEvent& nx = events[n + 1];
        if (!nx.giver && nx.arm != a && nx.loc != ev.loc && nx.obj != ev.obj &&
            arm_pair(g, steps, events, n, now, motions, r, motion_time, t0, interrupted)) {
          ++n;
          continue;
        }
        if (interrupted) return Outcome::failed;
      }
      const motion::Action action = ev.grasp ? motion::Action::grasp : motion::Action::place;
      const ArmGoal goal = arm_goal(ev, objects_before(before), event_grasps(events, n, now));
      const std::string what = fmt::format("{} of {} at {} by {}", ev.grasp ? "GRASP" : "PLACE", s_.objects()[ev.obj].name,
                                           s_.locations()[ev.loc].name, geo_.arm_name(a));
      const auto i = arm_segment(g, steps, a, e, now, 0, action, ev.loc, ev.obj, 0, goal, what, motions, r,
                                 motion_time, t0, interrupted);
      if (!i) return Outcome::failed;
      now[a].q = geo_.arm_post_images(a, action, ev.loc, ev.obj).at(*i);
      now[a].first = e + 1;
      now[a].held_grasp = ev.grasp ? geo_.arm_image_grasp(a, ev.loc, ev.obj, *i) : 0;
    }
    return Outcome::solved;
  }

  // The goals of a GRASP/PLACE in `state`: pre-images whose controller
  // (approach, lift) is blocked there are none; usable[k] is goal k's image
  // index.
  std::pair<std::vector<motion::Configuration>, std::vector<std::size_t>> goals_in(
      motion::Action action, std::size_t loc, std::size_t obj, const motion::WorldState& state,
      const std::vector<std::size_t>& allowed) const {
    const auto& images = geo_.pre_images(action, loc, obj);
    std::pair<std::vector<motion::Configuration>, std::vector<std::size_t>> out;
    for (std::size_t i = 0; i < images.size(); ++i)
      if (grasp_allowed(allowed, geo_.arm_image_grasp(0, loc, obj, i)) && geo_.controller_free(loc, obj, i, state)) {
        out.first.push_back(images[i]);
        out.second.push_back(i);
      }
    return out;
  }

  static bool grasp_allowed(const std::vector<std::size_t>& allowed, std::size_t g) {
    return allowed.empty() || std::find(allowed.begin(), allowed.end(), g) != allowed.end();
  }

  motion::StopCondition stop_within(double seconds) const {
    auto stop = motion::StopCondition::within(seconds);
    if (opt_.cancel) stop.cancel = [flag = opt_.cancel] { return flag->load(std::memory_order_relaxed); };
    return stop;
  }

  // The left-out objects in the way of a failed segment: it is planned once
  // more with them taken away (a query of its own, its exploration not
  // kept); those the motion found touches, or whose absence alone freed the
  // approach or lift line of the pre-image it reached, are the answer. None
  // when no such motion is found in the query time.
  std::vector<std::size_t> blockers(const motion::Configuration& start, motion::Action action, std::size_t loc,
                                    std::size_t obj, const motion::WorldState& state,
                                    const std::vector<std::size_t>& allowed,
                                    const motion::SegmentLabel& segment, SynergisticResult& r, double& motion_time,
                                    Clock::time_point t0) {
    const std::vector<std::size_t> candidates(red_->dropped.begin(), red_->dropped.end());
    motion::WorldState without = state;
    for (auto d : candidates) without.placement[d] = motion::WorldState::nowhere;
    const auto [goals, usable] = goals_in(action, loc, obj, without, allowed);
    const double left = opt_.time_limit_s - since(t0);
    if (goals.empty() || left <= 0 || cancelled()) return {};
    motion::MotionQuery q;
    q.start = start;
    q.goals = goals;
    q.state = without;
    q.segment = segment;  // no resume key: nothing of it is kept
    const auto res = backend_.plan(q, stop_within(std::min(opt_.query_time_s, left)));
    ++r.queries;
    ++r.relevance_probes;
    motion_time += res.time_s;
    if (!res) return {};
    auto found = geo_.objects_touched(res.path, state, candidates);
    const std::size_t image = usable.at(res.goal_index);
    if (!geo_.controller_free(loc, obj, image, state))
      for (auto d : candidates) {
        motion::WorldState w = without;
        w.placement[d] = state.placement[d];
        if (!geo_.controller_free(loc, obj, image, w)) found.push_back(d);
      }
    std::sort(found.begin(), found.end());
    found.erase(std::unique(found.begin(), found.end()), found.end());
    return found;
  }

  bool cancelled() const { return opt_.cancel && opt_.cancel->load(std::memory_order_relaxed); }

  // The smallest set of top-level conjuncts without a guide on this
  // product as it stands (grasps without pre-images left out, dead
  // transitions removed): a product of the same abstraction per candidate,
  // given the same removals (minimise_conjuncts).
  PlanExplanation conjuncts_without_guide(const std::string& formula, Clock::time_point t0) const {
    auto infeasible = [&](const ltl::Formula& f) -> std::optional<bool> {
      auto t = automaton::translate(f, opt_.semantics, automaton::Tier::Auto);
      if (!t) return std::nullopt;
      try {
        P sub(*abs_, *t.dfa, scene());
        forbid_unreachable(sub);
        prod_->weights().for_each_changed([&](const auto& a, const auto& b, double w) {
          if (P::weights_type::removed(w)) sub.remove_transition(a, b);
        });
        product::GuideOptions go;
        go.strategy = product::Strategy::AStar;
        go.stop.time_limit_s = std::max(0.0, opt_.time_limit_s - since(t0));
        go.stop.max_memory_bytes = opt_.max_memory_bytes;
        go.stop.max_stored = opt_.max_stored;
        go.stop.cancel = opt_.cancel;
        go.symmetry = opt_.symmetry;
        const auto g = product::find_guide(sub, go);
        if (g.status == search::Status::Stopped) return std::nullopt;
        return g.status == search::Status::Infeasible;
      } catch (const std::length_error&) {  // its DFA does not fit this node type
        return std::nullopt;
      }
    };
    return minimise_conjuncts(formula, std::string(abs_->name()), infeasible);
  }
  static std::string minimal_text(const PlanExplanation& e) {
    std::string joined;
    for (const auto& c : e.conjuncts) joined += (joined.empty() ? "" : " & ") + c;
    return e.conjuncts.size() == 1 ? joined + " alone has no guide" : "these conjuncts together have none: " + joined;
  }

  // A removed transition's fact, once (a dead entry met again after the
  // search was rebuilt is removed again).
  void remember_fact(std::string action, const motion::WorldState& state, const std::string& because) {
    detail::DeadFact f{std::move(action), state.placement, state.held, because};
    if (std::find(facts_.begin(), facts_.end(), f) == facts_.end()) facts_.push_back(std::move(f));
  }

  const scene::Scenario& s_;   // the whole scene
  const automaton::Dfa& dfa_;
  const Geometry& geo_;
  motion::MotionBackend& backend_;
  const SynergisticOptions& opt_;
  const std::vector<std::pair<std::size_t, std::size_t>> unreachable_;   // (location, object) without images
  std::optional<scene::Reduction> red_;   // relevance: what the guide searches leave out
  std::vector<std::uint32_t> kept_;       // left-out objects found in the way, kept from then on
  std::vector<std::size_t> readd_;        // the last realize()'s finds
  // Transitions removed as dead, in the whole scene's steps (kEncodes).
  std::vector<std::pair<abstraction::Step, abstraction::Step>> removed_;
  std::unique_ptr<A> abs_;                // on scene()
  std::unique_ptr<P> prod_;
  std::map<QueryKey, Entry> cache_;
  // Two arms at once (arm_pair): a solved pair's two paths and images; an
  // unsolved entry means those two go one after the other.
  struct PairEntry {
    bool solved = false;
    std::vector<motion::Configuration> path_a, path_b;
    std::size_t image_a = 0, image_b = 0;
  };
  std::map<std::vector<double>, PairEntry> pairs_;
  std::vector<detail::DeadFact> facts_;   // why each removed transition was removed
  std::uint64_t next_key_ = 1;
};

}  // namespace

SynergisticResult plan(const scene::Scenario& scenario, const automaton::Dfa& dfa, const std::string& formula,
                       const Geometry& geometry, motion::MotionBackend& backend, const SynergisticOptions& options) {
  if (!(options.query_time_s > 0)) throw std::invalid_argument("query time must be positive");
  if (scenario.declares_arms()) {
    if (options.abstraction != "multi" && !scenario.one_arm_error().empty())
      throw std::invalid_argument("the scene's robot.arms need the multi abstraction (" + scenario.one_arm_error() + ")");
    if (options.abstraction == "multi") {
      if (geometry.num_arms() != scenario.num_arms())
        throw std::invalid_argument(fmt::format("the scene has {} arms (robot.arms) but the geometry {}",
                                                scenario.num_arms(), geometry.num_arms()));
      for (std::size_t k = 0; k < scenario.num_arms(); ++k)
        if (geometry.arm_name(k) != scenario.arms()[k].name)
          throw std::invalid_argument(fmt::format("arm {} is '{}' in the scene but '{}' in the geometry", k,
                                                  scenario.arms()[k].name, geometry.arm_name(k)));
    }
  } else if (geometry.num_arms() > 1) {
    throw std::invalid_argument(fmt::format("the geometry has {} arms (geometry.robot.arms) but the scene none "
                                            "(robot.arms)", geometry.num_arms()));
  }
  return product::with_abstraction(options.abstraction, scenario, dfa, [&]<class A>() {
    return Loop<A>(scenario, dfa, geometry, backend, options).run(formula);
  });
}

SynergisticResult plan(const scene::Scenario& scenario, const std::string& formula, const Geometry& geometry,
                       motion::MotionBackend& backend, const SynergisticOptions& options) {
  auto parsed = ltl::parse(formula);
  if (!parsed) throw std::invalid_argument("formula: " + parsed.error_report());
  if (std::string err = scenario.check_formula(*parsed.formula); !err.empty())
    throw std::invalid_argument(fmt::format("formula '{}': {}", formula, err));
  auto t = automaton::translate(*parsed.formula, options.semantics, automaton::Tier::Auto);
  if (!t) throw std::invalid_argument(fmt::format("formula '{}': {}", formula, t.error));
  return plan(scenario, *t.dfa, formula, geometry, backend, options);
}

}  // namespace ltlmp::planner
