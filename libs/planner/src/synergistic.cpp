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
#include "segment_query.hpp"

namespace ltlmp::planner {

// ------------------------------------------------------------ the loop

namespace {

using detail::Clock;
using detail::Entry;
using detail::QueryKey;
using detail::RunContext;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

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
    RunContext run{opt_, backend_, r, t0};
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
      const Outcome out = realize(g, steps, motions, run);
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
                  std::vector<PlanMotion>& motions, RunContext& run) {
    if constexpr (kArms) return realize_arms(g, steps, motions, run);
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

      detail::SegmentAsk ask;
      ask.key = QueryKey{start, action, loc, obj, state.placement, state.held, 0, 0, 0, {}, state.held_grasp, allowed};
      const motion::SegmentLabel segment{from, loc,
                                        first.holding ? std::optional<std::size_t>(*first.holding) : std::nullopt};
      if (!cache_.entry(ask.key).solved) {  // the goals' controller checks only for a segment to ask
        auto [goals, usable] = goals_in(action, loc, obj, state, allowed);
        // No goal of the grasp this guide needs (while other grasps have
        // some): a property of the guide, not of the world — it only fails.
        ask.wrong_grasp = goals.empty() && !allowed.empty() && !goals_in(action, loc, obj, state, {}).first.empty();
        ask.dead_without_goals = "every pre-image's approach or lift line is blocked";
        ask.collision_is_fact = true;
        ask.query.start = start;
        ask.query.goals = std::move(goals);
        ask.query.state = state;
        ask.query.segment = segment;
        ask.usable = std::move(usable);
      }
      const auto trans = transitions(g.states, cov, seg);
      const auto answer = cache_.ask(ask, run);
      if (answer.answer == detail::SegmentAnswer::interrupted) return Outcome::failed;
      if (!answer.ok()) {
        charge(answer, trans,
               fmt::format("{} of {} at {}", grasp ? "GRASP" : "PLACE", s_.objects()[obj].name, s_.locations()[loc].name),
               state);
        // Relevance: is a left-out object what stands in the way? Once
        // per segment: a motion without them that touches some.
        Entry& e = cache_.entry(ask.key);
        if (red_ && !e.looked_for_blockers) {
          e.looked_for_blockers = true;
          readd_ = blockers(start, action, loc, obj, state, allowed, segment, run);
          if (!readd_.empty()) return Outcome::readd;
        }
        return Outcome::failed;
      }
      const Entry& e = *answer.entry;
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

  // A failed segment's edit of the product: the transition into its
  // GRASP/PLACE removed when no goal exists in this world state from any
  // start (docs/planner.md, "Dead transitions"; a dead entry met again after
  // the search was rebuilt is removed again, its fact listed once), else its
  // edges re-weighted by the time spent on it.
  void charge(const detail::SegmentResult& a, const std::vector<std::pair<typename A::node_type, typename A::node_type>>& trans,
              const std::string& what, const motion::WorldState& state) {
    if (a.entry->dead_because && !trans.empty()) {
      prod_->remove_transition(trans.back().first, trans.back().second);
      remember_removed(trans.back().first, trans.back().second);
      remember_fact(what, state, *a.entry->dead_because);
    } else {
      const double amount = opt_.weight_increase * std::max(a.spent, 1e-3);
      for (const auto& [x, y] : trans) prod_->raise_weight(x, y, amount);
    }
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
                                         RunContext& run, bool& interrupted) {
    const abstraction::Step& before = steps[e - 1].step;
    const motion::WorldState state = arm_state(before, k, now);
    detail::SegmentAsk ask;
    ask.key = QueryKey{now[k].q,    action, loc,   obj, state.placement, state.held, k, role, image, detail::others_key(state.others),
                       state.held_grasp, goal.allowed};
    ask.query.start = now[k].q;
    ask.query.goals = goal.goals;
    ask.query.state = state;
    ask.query.arm = k;
    ask.query.segment = motion::SegmentLabel{
        std::nullopt, loc < s_.num_locations() ? std::optional<std::size_t>(loc) : std::nullopt, state.held};
    ask.usable = goal.usable;
    ask.wrong_grasp = goal.wrong_grasp;
    // A failed query is dead in this world with the other arms where they
    // are: not a fact about the objects alone.
    if (goal.objects_only_empty) ask.dead_without_goals = goal.why;
    const auto trans = arm_transitions(g.states, steps, now[k].first, e, k);
    const auto answer = cache_.ask(ask, run);
    if (answer.answer == detail::SegmentAnswer::interrupted) {
      interrupted = true;
      return std::nullopt;
    }
    if (!answer.ok()) {
      charge(answer, trans, what, state);
      return std::nullopt;
    }
    const Entry& en = *answer.entry;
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
                std::vector<PlanMotion>& motions, RunContext& run, bool& interrupted) {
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
    const auto ok = detail::others_key(state.others);
    key.insert(key.end(), ok.begin(), ok.end());
    // The grasps each may use (a separator between the two lists).
    for (auto x : ga.allowed) key.push_back(static_cast<double>(x));
    key.push_back(-1.0);
    for (auto x : gb.allowed) key.push_back(static_cast<double>(x));
    auto [it, fresh] = pairs_.try_emplace(key);
    PairEntry& pe = it->second;
    if (!fresh && !pe.solved) return false;
    if (fresh) {
      const double left = run.left();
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
      const auto res = run.plan(q, left);
      if (cancelled() && !res) {
        interrupted = true;
        return false;
      }
      if (!res) {  // pe stays unsolved: these two go one after the other
        ++run.result.segments_failed;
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
        ++run.result.segments_failed;
        return false;
      }
      ++run.result.segments_solved;
    } else {
      ++run.result.segments_recalled;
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
                       std::vector<PlanMotion>& motions, RunContext& run) {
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
                                   motions, run, interrupted);
        if (!i) return Outcome::failed;
        // The giver waits at its image, holding the object, while the receiver comes.
        now[*ev.giver].q = h->giver[*i];
        ArmGoal rg;
        rg.goals.push_back(h->receiver[*i]);
        rg.usable.push_back(*i);
        const auto j = arm_segment(g, steps, a, e, now, 2, motion::Action::grasp, ev.loc, obj, *i, rg, what,
                                   motions, run, interrupted);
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
            arm_pair(g, steps, events, n, now, motions, run, interrupted)) {
          ++n;
          continue;
        }
        if (interrupted) return Outcome::failed;
      }
      const motion::Action action = ev.grasp ? motion::Action::grasp : motion::Action::place;
      const ArmGoal goal = arm_goal(ev, objects_before(before), event_grasps(events, n, now));
      const std::string what = fmt::format("{} of {} at {} by {}", ev.grasp ? "GRASP" : "PLACE", s_.objects()[ev.obj].name,
                                           s_.locations()[ev.loc].name, geo_.arm_name(a));
      const auto i = arm_segment(g, steps, a, e, now, 0, action, ev.loc, ev.obj, 0, goal, what, motions, run,
                                 interrupted);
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

  // The left-out objects in the way of a failed segment: it is planned once
  // more with them taken away (a query of its own, its exploration not
  // kept); those the motion found touches, or whose absence alone freed the
  // approach or lift line of the pre-image it reached, are the answer. None
  // when no such motion is found in the query time.
  std::vector<std::size_t> blockers(const motion::Configuration& start, motion::Action action, std::size_t loc,
                                    std::size_t obj, const motion::WorldState& state,
                                    const std::vector<std::size_t>& allowed,
                                    const motion::SegmentLabel& segment, RunContext& run) {
    const std::vector<std::size_t> candidates(red_->dropped.begin(), red_->dropped.end());
    motion::WorldState without = state;
    for (auto d : candidates) without.placement[d] = motion::WorldState::nowhere;
    const auto [goals, usable] = goals_in(action, loc, obj, without, allowed);
    const double left = run.left();
    if (goals.empty() || left <= 0 || cancelled()) return {};
    motion::MotionQuery q;
    q.start = start;
    q.goals = goals;
    q.state = without;
    q.segment = segment;  // no resume key: nothing of it is kept
    const auto res = run.plan(q, left);
    ++run.result.relevance_probes;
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
  detail::SegmentCache cache_;            // one arm's and each arm's segments
  // Two arms at once (arm_pair): a solved pair's two paths and images; an
  // unsolved entry means those two go one after the other.
  struct PairEntry {
    bool solved = false;
    std::vector<motion::Configuration> path_a, path_b;
    std::size_t image_a = 0, image_b = 0;
  };
  std::map<std::vector<double>, PairEntry> pairs_;
  std::vector<detail::DeadFact> facts_;   // why each removed transition was removed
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
