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
#include "realize.hpp"
#include "segment_query.hpp"

namespace ltlmp::planner {

// ------------------------------------------------------------ the loop

namespace {

using detail::Clock;
using detail::RunContext;

using detail::Outcome;

template <class A>
class Loop {
 public:
  using P = product::Product<A>;
  using S = typename P::state_type;
  using Edges = std::vector<std::pair<typename A::node_type, typename A::node_type>>;  // abstraction transitions

  Loop(const scene::Scenario& s, const automaton::Dfa& dfa, const Geometry& geo, motion::MotionBackend& backend,
       const SynergisticOptions& opt)
      : s_(s), dfa_(dfa), geo_(geo), backend_(backend), opt_(opt),
        unreachable_(unreachable_pairs(geo, s.num_locations(), s.num_objects())), realize_(s, geo, opt) {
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
    RunContext run{opt_, backend_, r, t0};
    const search::StopCondition whole = run.budgets();
    const auto interrupted = [&] {
      pf.status = "stopped";
      pf.stats.stopped_at = search::describe(search::StopReason::Interrupted, whole);
    };
    while (true) {
      if (run.cancelled()) { interrupted(); break; }
      if (run.left() <= 0) {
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
      if (red_ && run.elapsed() > opt_.time_limit_s / 2) {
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
      go.stop = run.remaining();
      go.symmetry = opt_.symmetry;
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
        PlanExplanation e = conjuncts_without_guide(formula, run);
        detail::explain_infeasible(e, realize_.facts(), s_, unreachable_, pf.abstraction, formula);
        pf.explanation = std::move(e);
        break;
      }
      if (!g) {  // stopped: out of time, or another budget
        pf.status = search::to_string(g.status, g.stats.stop_reason);
        pf.stats.stopped_at = search::describe(run.cancelled() ? search::StopReason::Interrupted : g.stats.stop_reason, whole);
        break;
      }
      if (run.cancelled()) { interrupted(); break; }
      // The guide in the whole scene's terms: the left-out objects where
      // they stand. Geometry, motions and the plan file speak only these.
      std::vector<product::GuideStep> steps = g.steps;
      if (red_)
        for (auto& st : steps) st.step = lift(*red_, s_, st.step);
      r.guide = readable_guide(s_, steps);
      std::vector<std::size_t> left_out;
      if (red_) left_out.assign(red_->dropped.begin(), red_->dropped.end());
      detail::Realization real =
          kArms ? realize_.arms(steps, run) : realize_.one_arm(steps, red_ ? &left_out : nullptr, run);
      apply(real.edits, g.states, steps);
      const Outcome out = real.outcome;
      if (opt_.progress)
        opt_.progress(fmt::format("iteration {}: guide cost {:g} ({} steps), {}; {} queries ({} solved, {} failed), "
                                  "{} dead without a query, {} recalled, {:.2f} s",
                                  pf.stats.iterations, g.cost, g.steps.size(),
                                  out == Outcome::solved ? "all segments solved"
                                  : out == Outcome::readd ? "left-out objects in the way: " + names(real.readd)
                                                          : real.failure.empty() ? std::string("a segment failed")
                                                                          : "failed: " + real.failure,
                                  r.queries, r.segments_solved, r.segments_failed, r.segments_dead,
                                  r.segments_recalled, run.elapsed()));
      if (out == Outcome::readd) {
        for (auto o : real.readd) {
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
        pf.motions = std::move(real.motions);
        break;
      }
    }
    if (red_) pf.stats.left_out_objects = red_->dropped.size();
    r.time_s = run.elapsed();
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

  // The abstraction transitions an edit covers: edge k (states k -> k+1)
  // makes steps cov[k] + 1 .. cov[k + 1]; with an arm (several arms, one
  // step per edge), only the arm's own steps and the edge into `last`.
  Edges edges_of(const std::vector<S>& states, const std::vector<std::size_t>& cov,
                 const std::vector<product::GuideStep>& steps, const detail::ProductEdit& ed) const {
    Edges out;
    for (std::size_t k = 0; k + 1 < states.size(); ++k) {
      const std::size_t lo = cov[k] + 1, hi = cov[k + 1];
      if (hi < ed.first || lo > ed.last) continue;
      if (ed.arm && !(lo == ed.last || steps[lo].step.arm == *ed.arm)) continue;
      out.emplace_back(prod_->node(states[k]), prod_->node(states[k + 1]));
    }
    return out;
  }

  // A realisation's edits of the product, in the order they were made
  // (docs/planner.md, "Dead transitions": a dead edit removes the
  // transition into its GRASP/PLACE for good, a failed one raises its
  // weights by the time it cost, a solved one zeroes them).
  void apply(const std::vector<detail::ProductEdit>& edits, const std::vector<S>& states,
             const std::vector<product::GuideStep>& steps) {
    if (edits.empty()) return;
    // Several arms: one step per edge, read as arm_transitions always did
    // (edges past the states, if any, are not the product's).
    std::vector<std::size_t> cov(states.size());
    if constexpr (kArms)
      for (std::size_t k = 0; k < states.size(); ++k) cov[k] = k;
    else
      cov = cover(states, steps.size());
    for (const auto& ed : edits) {
      const Edges trans = edges_of(states, cov, steps, ed);
      switch (ed.kind) {
        case detail::ProductEdit::Kind::solved:
          for (const auto& [a, b] : trans) prod_->zero_weight(a, b);
          break;
        case detail::ProductEdit::Kind::dead:
          if (!trans.empty()) {
            prod_->remove_transition(trans.back().first, trans.back().second);
            remember_removed(trans.back().first, trans.back().second);
            break;
          }
          [[fallthrough]];
        case detail::ProductEdit::Kind::raise:
          for (const auto& [a, b] : trans) prod_->raise_weight(a, b, ed.amount);
          break;
      }
    }
  }

  // The smallest set of top-level conjuncts without a guide on this
  // product as it stands (grasps without pre-images left out, dead
  // transitions removed): a product of the same abstraction per candidate,
  // given the same removals (minimise_conjuncts).
  PlanExplanation conjuncts_without_guide(const std::string& formula, const RunContext& run) const {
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
        go.stop = run.remaining();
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
  std::optional<scene::Reduction> red_;   // relevance: what the guide searches leave out
  std::vector<std::uint32_t> kept_;       // left-out objects found in the way, kept from then on
  // Transitions removed as dead, in the whole scene's steps (kEncodes).
  std::vector<std::pair<abstraction::Step, abstraction::Step>> removed_;
  std::unique_ptr<A> abs_;                // on scene()
  std::unique_ptr<P> prod_;
  detail::Realizer realize_;              // the guides' motions: segment caches, dead facts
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
