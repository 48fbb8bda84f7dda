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
#include "guide_world.hpp"
#include "segment_query.hpp"

namespace ltlmp::planner {

// ------------------------------------------------------------ the loop

namespace {

using detail::ArmEvent;
using detail::ArmGoal;
using detail::ArmNow;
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
  using Edges = std::vector<std::pair<typename A::node_type, typename A::node_type>>;  // abstraction transitions

  Loop(const scene::Scenario& s, const automaton::Dfa& dfa, const Geometry& geo, motion::MotionBackend& backend,
       const SynergisticOptions& opt)
      : s_(s), dfa_(dfa), geo_(geo), backend_(backend), opt_(opt),
        unreachable_(unreachable_pairs(geo, s.num_locations(), s.num_objects())), world_(s, geo) {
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
        detail::explain_infeasible(e, facts_, s_, unreachable_, pf.abstraction, formula);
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
  Edges transitions(const std::vector<S>& states, const std::vector<std::size_t>& cov, const Segment& seg) const {
    Edges out;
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
        if (const auto next = world_.next_place(steps, seg.end, obj)) allowed = world_.place_grasps(0, *next, obj);
      } else {
        state.held_grasp = held_grasp;
        allowed = {held_grasp};
      }

      detail::SegmentAsk ask;
      ask.key = QueryKey{start, action, loc, obj, state.placement, state.held, 0, 0, 0, {}, state.held_grasp, allowed};
      const motion::SegmentLabel segment{from, loc,
                                        first.holding ? std::optional<std::size_t>(*first.holding) : std::nullopt};
      if (!cache_.entry(ask.key).solved) {  // the goals' controller checks only for a segment to ask
        auto [goals, usable] = world_.goals_in(action, loc, obj, state, allowed);
        // No goal of the grasp this guide needs (while other grasps have
        // some): a property of the guide, not of the world — it only fails.
        ask.wrong_grasp = goals.empty() && !allowed.empty() && !world_.goals_in(action, loc, obj, state, {}).first.empty();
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
          readd_ = world_.blockers({red_->dropped.begin(), red_->dropped.end()}, start, action, loc, obj, state,
                                   allowed, segment, run);
          if (!readd_.empty()) return Outcome::readd;
        }
        return Outcome::failed;
      }
      const Entry& e = *answer.entry;
      for (const auto& [a, b] : trans) prod_->zero_weight(a, b);
      motions.push_back(world_.plan_motion(seg.first, seg.last, "", first.holding, e.path,
                                          geo_.arm_grasp_record(0, loc, obj, e.goal_index)));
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
  void charge(const detail::SegmentResult& a, const Edges& trans, const std::string& what,
              const motion::WorldState& state) {
    if (a.entry->dead_because && !trans.empty()) {
      prod_->remove_transition(trans.back().first, trans.back().second);
      remember_removed(trans.back().first, trans.back().second);
      detail::add_fact(facts_, {what, state.placement, state.held, *a.entry->dead_because});
    } else {
      const double amount = opt_.weight_increase * std::max(a.spent, 1e-3);
      for (const auto& [x, y] : trans) prod_->raise_weight(x, y, amount);
    }
  }

  // ---------------------------------------------------------- several arms
  // (executed one event at a time, in the guide's order: guide_world.hpp)

  // Product edges of arm k's segment ending at step e: its own steps from
  // `first` on and the edge into e (a handoff's is the receiver's step).
  Edges arm_transitions(const std::vector<S>& states, const std::vector<product::GuideStep>& steps, std::size_t first,
                        std::size_t e, std::size_t k) const {
    Edges out;
    for (std::size_t j = first + 1; j <= e && j < states.size(); ++j)
      if (j == e || steps[j].step.arm == k) out.emplace_back(prod_->node(states[j - 1]), prod_->node(states[j]));
    return out;
  }

  std::optional<std::size_t> arm_segment(const product::Guide<S>& g, const std::vector<product::GuideStep>& steps,
                                         std::size_t k, std::size_t e, std::vector<ArmNow>& now, int role,
                                         motion::Action action, std::size_t loc, std::size_t obj, std::size_t image,
                                         const ArmGoal& goal, const std::string& what, std::vector<PlanMotion>& motions,
                                         RunContext& run, bool& interrupted) {
    const abstraction::Step& before = steps[e - 1].step;
    const motion::WorldState state = world_.arm_state(before, k, now);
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
    motions.push_back(world_.plan_motion(
        now[k].first, e - 1, geo_.arm_name(k), before.arms[k].holding, en.path,
        role == 0 ? geo_.arm_grasp_record(k, loc, obj, en.goal_index) : geo_.handoff_grasp_record(obj)));
    return en.goal_index;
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
    const ArmGoal ga = world_.arm_goal(ea, world_.objects_before(before_a), world_.event_grasps(events, n, now));
    const ArmGoal gb = world_.arm_goal(eb, world_.objects_before(before_b), world_.event_grasps(events, n + 1, now));
    if (ga.goals.empty() || gb.goals.empty()) return false;
    const motion::WorldState state = world_.arm_state(before_a, a, now);  // b at its start, holding what it holds
    const auto key = world_.pair_key(ea, eb, now[a].q, state, ga, gb, world_.objects_before(before_b));
    auto [it, fresh] = pairs_.try_emplace(key);
    detail::PairEntry& pe = it->second;
    if (!fresh && !pe.solved) return false;
    if (fresh) {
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
      const auto answer = run.query(q);
      if (!answer) {
        pairs_.erase(it);   // asked again when the run goes on
        interrupted = true;
        return false;
      }
      const motion::MotionResult& res = *answer;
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
      motion::WorldState wa = world_.objects_before(before_a);
      wa.others = state.others;
      for (auto& p : wa.others)
        if (p.arm == b) p.q = pe.path_b.back();
      motion::WorldState wb = world_.objects_before(before_b);
      wb.others = world_.arm_state(before_b, b, now).others;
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
    motions.push_back(world_.plan_motion(now[a].first, ea.e - 1, geo_.arm_name(a), before_a.arms[a].holding, pe.path_a,
                                        geo_.arm_grasp_record(a, ea.loc, ea.obj, pe.image_a)));
    motions.push_back(world_.plan_motion(now[b].first, eb.e - 1, geo_.arm_name(b), before_b.arms[b].holding, pe.path_b,
                                        geo_.arm_grasp_record(b, eb.loc, eb.obj, pe.image_b)));
    motions.back().with_previous = true;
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
    const auto events = world_.arm_events(steps);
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
        const ArmGoal gg = world_.handoff_goal(ev, h, node, world_.objects_before(before), now);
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
      const ArmGoal goal = world_.arm_goal(ev, world_.objects_before(before), world_.event_grasps(events, n, now));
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
  const scene::Scenario& s_;   // the whole scene
  const automaton::Dfa& dfa_;
  const Geometry& geo_;
  motion::MotionBackend& backend_;
  const SynergisticOptions& opt_;
  const std::vector<std::pair<std::size_t, std::size_t>> unreachable_;   // (location, object) without images
  detail::GuideWorld world_;              // the guide's steps in the world's terms
  std::optional<scene::Reduction> red_;   // relevance: what the guide searches leave out
  std::vector<std::uint32_t> kept_;       // left-out objects found in the way, kept from then on
  std::vector<std::size_t> readd_;        // the last realize()'s finds
  // Transitions removed as dead, in the whole scene's steps (kEncodes).
  std::vector<std::pair<abstraction::Step, abstraction::Step>> removed_;
  std::unique_ptr<A> abs_;                // on scene()
  std::unique_ptr<P> prod_;
  detail::SegmentCache cache_;            // one arm's and each arm's segments
  std::map<std::vector<double>, detail::PairEntry> pairs_;  // two arms at once (arm_pair)
  std::vector<detail::DeadFact> facts_;   // why each removed transition was removed
};

}  // namespace

SynergisticResult plan(const scene::Scenario& scenario, const automaton::Dfa& dfa, const std::string& formula,
                       const Geometry& geometry, motion::MotionBackend& backend, const SynergisticOptions& options) {
  if (!(options.query_time_s > 0)) throw std::invalid_argument("query time must be positive");
  // Empty: the scene's default (multi for robot.arms, else manipulation).
  const std::string abstraction =
      options.abstraction.empty() ? std::string(product::default_abstraction(scenario)) : options.abstraction;
  if (scenario.declares_arms()) {
    if (abstraction != "multi" && !scenario.one_arm_error().empty())
      throw std::invalid_argument("the scene's robot.arms need the multi abstraction (" + scenario.one_arm_error() + ")");
    if (abstraction == "multi") {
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
  return product::with_abstraction(abstraction, scenario, dfa, [&]<class A>() {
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
