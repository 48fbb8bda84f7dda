#pragma once
// The synergistic layer for manipulation (thesis Sec. 4.2, docs/planner.md):
// find a guide on the product under the current weights, split its explicit
// steps into segments (maximal runs of MOVE/HOLD between GRASP/PLACE), ask the
// motion planner for each segment in guide order, recall solved segments,
// lower the weights of solved segments to 0 and raise those of failed ones in
// proportion to the motion planning time spent, and search again, until a
// whole guide has motions (solved), no guide exists (infeasible) or the time
// limit passes (timeout).

#include <atomic>
#include <cstddef>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <ltlmp/abstraction/abstraction.hpp>
#include <ltlmp/automaton/dfa.hpp>
#include <ltlmp/motion/backend.hpp>
#include <ltlmp/motion/collision.hpp>
#include <ltlmp/motion/world.hpp>
#include <ltlmp/planner/plan_file.hpp>
#include <ltlmp/product/guide.hpp>
#include <ltlmp/scene/scenario.hpp>
#include <ltlmp/search/memory.hpp>

namespace ltlmp::planner {

// What the planner needs of the geometry: the robot's start configuration and
// the pre-/post-images of GRASP and PLACE per (location, object), paired by
// index (the controller started at pre-image i ends at post-image i).
// Location and object indices are the scenario's.
class Geometry {
 public:
  virtual ~Geometry() = default;
  [[nodiscard]] virtual motion::Configuration start() const = 0;
  [[nodiscard]] virtual const std::vector<motion::Configuration>& pre_images(motion::Action a, std::size_t location,
                                                                             std::size_t object) const = 0;
  [[nodiscard]] virtual const std::vector<motion::Configuration>& post_images(motion::Action a, std::size_t location,
                                                                              std::size_t object) const = 0;
  [[nodiscard]] virtual std::vector<std::string> joint_names() const = 0;
  // Whether the controller of image i at (location, object) can run in
  // `state`, the world at the GRASP (object resting there) or PLACE (object
  // held) step; images that cannot are not offered as goals. Default: all can.
  [[nodiscard]] virtual bool controller_free(std::size_t /*location*/, std::size_t /*object*/, std::size_t /*image*/,
                                             const motion::WorldState& /*state*/) const {
    return true;
  }
  // The objects among `candidates` (resting in `state`) that `path` touches:
  // the robot or the held object collides with them somewhere along it,
  // edges interpolated. The relevance reduction asks this of a motion
  // planned with the left-out objects taken away (docs/planner.md,
  // "Relevance"). Default: none (a geometry without shapes sees nothing in
  // the way).
  [[nodiscard]] virtual std::vector<std::size_t> objects_touched(const std::vector<motion::Configuration>& /*path*/,
                                                                 const motion::WorldState& /*state*/,
                                                                 const std::vector<std::size_t>& /*candidates*/) const {
    return {};
  }

  // Several arms (the scene's robot.arms; World::arms): arm k's start, images
  // and joints, by the same rules; one arm: 1, and the functions above.
  [[nodiscard]] virtual std::size_t num_arms() const { return 1; }
  [[nodiscard]] virtual std::string arm_name(std::size_t /*arm*/) const { return {}; }
  [[nodiscard]] virtual motion::Configuration arm_start(std::size_t /*arm*/) const { return start(); }
  [[nodiscard]] virtual const std::vector<motion::Configuration>& arm_pre_images(std::size_t /*arm*/, motion::Action a,
                                                                                 std::size_t location,
                                                                                 std::size_t object) const {
    return pre_images(a, location, object);
  }
  [[nodiscard]] virtual const std::vector<motion::Configuration>& arm_post_images(std::size_t /*arm*/, motion::Action a,
                                                                                  std::size_t location,
                                                                                  std::size_t object) const {
    return post_images(a, location, object);
  }
  [[nodiscard]] virtual std::vector<std::string> arm_joint_names(std::size_t /*arm*/) const { return joint_names(); }
  [[nodiscard]] virtual bool arm_controller_free(std::size_t /*arm*/, std::size_t location, std::size_t object,
                                                 std::size_t image, const motion::WorldState& state) const {
    return controller_free(location, object, image, state);
  }
  // Grasps (docs/planner.md "Grasps"): the grasp image i of arm k at
  // (location, object) holds the object with (an index into the object's
  // grasps; a PLACE must use a pre-image of the grasp that holds it), and
  // what the plan file records of it. Default: one grasp, nothing recorded.
  [[nodiscard]] virtual std::size_t arm_image_grasp(std::size_t /*arm*/, std::size_t /*location*/,
                                                    std::size_t /*object*/, std::size_t /*image*/) const {
    return 0;
  }
  [[nodiscard]] virtual std::optional<PlanGrasp> arm_grasp_record(std::size_t /*arm*/, std::size_t /*location*/,
                                                                  std::size_t /*object*/, std::size_t /*image*/) const {
    return std::nullopt;
  }
  // The grasp both arms hold `object` with in a handoff, and its record.
  [[nodiscard]] virtual std::size_t handoff_grasp(std::size_t /*object*/) const { return 0; }
  [[nodiscard]] virtual std::optional<PlanGrasp> handoff_grasp_record(std::size_t /*object*/) const {
    return std::nullopt;
  }
  // A handoff of `object` at scenario node `node` (its name) from arm
  // `giver` to arm `receiver`: its paired images, or nullptr when there are
  // none (no handoff pose at that node, or no IK solution).
  [[nodiscard]] virtual const motion::HandoffImages* handoff(const std::string& /*node*/, std::size_t /*object*/,
                                                             std::size_t /*giver*/, std::size_t /*receiver*/) const {
    return nullptr;
  }
  // Whether handoff image i's lines (the receiver's approach with the giver
  // holding, the giver's retreat with the receiver holding) are free in
  // `state` (the objects resting; its `others`, the arms taking no part).
  [[nodiscard]] virtual bool handoff_free(const std::string& /*node*/, std::size_t /*object*/, std::size_t /*giver*/,
                                          std::size_t /*receiver*/, std::size_t /*image*/,
                                          const motion::WorldState& /*state*/) const {
    return true;
  }
};

// Geometry of a motion::World (its `home`, its images, its robot's joints).
class WorldGeometry final : public Geometry {
 public:
  explicit WorldGeometry(std::shared_ptr<const motion::World> world);
  [[nodiscard]] motion::Configuration start() const override;
  [[nodiscard]] const std::vector<motion::Configuration>& pre_images(motion::Action a, std::size_t location,
                                                                     std::size_t object) const override;
  [[nodiscard]] const std::vector<motion::Configuration>& post_images(motion::Action a, std::size_t location,
                                                                      std::size_t object) const override;
  [[nodiscard]] std::vector<std::string> joint_names() const override;
  // The approach and lift lines (motion::controller_contact), exact shapes.
  [[nodiscard]] bool controller_free(std::size_t location, std::size_t object, std::size_t image,
                                     const motion::WorldState& state) const override;
  // With the planner's padding and mesh check (World::padding,
  // World::collision), every edge interpolated at 0.01 rad.
  [[nodiscard]] std::vector<std::size_t> objects_touched(const std::vector<motion::Configuration>& path,
                                                         const motion::WorldState& state,
                                                         const std::vector<std::size_t>& candidates) const override;
  [[nodiscard]] std::size_t num_arms() const override;
  [[nodiscard]] std::string arm_name(std::size_t arm) const override;
  [[nodiscard]] motion::Configuration arm_start(std::size_t arm) const override;
  [[nodiscard]] const std::vector<motion::Configuration>& arm_pre_images(std::size_t arm, motion::Action a,
                                                                         std::size_t location,
                                                                         std::size_t object) const override;
  [[nodiscard]] const std::vector<motion::Configuration>& arm_post_images(std::size_t arm, motion::Action a,
                                                                          std::size_t location,
                                                                          std::size_t object) const override;
  [[nodiscard]] std::vector<std::string> arm_joint_names(std::size_t arm) const override;
  [[nodiscard]] bool arm_controller_free(std::size_t arm, std::size_t location, std::size_t object, std::size_t image,
                                         const motion::WorldState& state) const override;
  [[nodiscard]] const motion::HandoffImages* handoff(const std::string& node, std::size_t object, std::size_t giver,
                                                     std::size_t receiver) const override;
  [[nodiscard]] bool handoff_free(const std::string& node, std::size_t object, std::size_t giver, std::size_t receiver,
                                  std::size_t image, const motion::WorldState& state) const override;
  [[nodiscard]] std::size_t arm_image_grasp(std::size_t arm, std::size_t location, std::size_t object,
                                            std::size_t image) const override;
  [[nodiscard]] std::optional<PlanGrasp> arm_grasp_record(std::size_t arm, std::size_t location, std::size_t object,
                                                          std::size_t image) const override;
  [[nodiscard]] std::size_t handoff_grasp(std::size_t object) const override;
  [[nodiscard]] std::optional<PlanGrasp> handoff_grasp_record(std::size_t object) const override;

 private:
  const motion::World& arm(std::size_t k) const;
  motion::CollisionScene& exact_scene(std::size_t k) const;
  std::shared_ptr<const motion::World> world_;
  mutable std::vector<std::shared_ptr<motion::CollisionScene>> arm_exact_;  // per arm, made on first use
  mutable std::shared_ptr<motion::CollisionScene> exact_;    // made on first use; one planner thread
  mutable std::shared_ptr<motion::CollisionScene> planner_;  // likewise, the planner's padding
};

// The (location, object) pairs, in that order, without a GRASP pre-image
// (for a WorldGeometry: World::unreachable; several arms: of any arm). The planner leaves GRASP and
// PLACE of those objects there out of the product from the first guide
// search on (Product::forbid_grasp_place).
std::vector<std::pair<std::size_t, std::size_t>> unreachable_pairs(const Geometry& geometry, std::size_t locations,
                                                                   std::size_t objects);

// One run of MOVE/HOLD steps first..last followed by the GRASP or PLACE step
// `end` (= last + 1). A trailing run after the guide's last GRASP/PLACE is no
// segment: it needs no motion (the robot stays at the last post-image).
struct Segment {
  std::size_t first = 0, last = 0, end = 0;
  friend bool operator==(const Segment&, const Segment&) = default;
};
std::vector<Segment> split_segments(const std::vector<abstraction::Step>& steps);
std::vector<Segment> split_segments(const std::vector<product::GuideStep>& steps);

// The defaults are `ltlmp plan`'s (tests/planner/defaults_test.cpp holds
// them to it).
struct SynergisticOptions {
  // "manipulation", "naive" or "multi"; empty: the scene's default (multi
  // when it declares robot.arms, else manipulation).
  std::string abstraction;
  // The semantics the DFA was translated under; written into the plan file
  // (the translate-for-you overload of plan() uses it too).
  automaton::Semantics semantics = automaton::Semantics::CoSafe;
  // Auto: A* for a moment, then the anytime schedule (guide_search.hpp);
  // Dijkstra is the thesis' search.
  product::Strategy search = product::Strategy::Auto;
  double weight = 2.0;           // of weighted A*
  double query_time_s = 1.0;     // motion planning budget per segment query
  double time_limit_s = 60.0;    // the whole run (task search + motion planning)
  // A failed segment's transitions get weight += weight_increase * (seconds
  // the motion planner spent on that call).
  double weight_increase = 10.0;
  std::size_t max_iterations = 0;  // 0: no limit
  // Budget of each guide search (stop.hpp); reaching it ends the run with
  // status "stopped".
  // Default: half of this machine's physical memory (search::default_memory_budget).
  std::uint64_t max_memory_bytes = search::default_memory_budget();
  std::uint64_t max_stored = std::numeric_limits<std::uint64_t>::max();   // stored product nodes
  bool symmetry = true;            // guide searches on the product's quotient (exact)
  // Called after every iteration with a one-line summary (progress reports).
  std::function<void(std::string_view)> progress;
  // When set and true (a signal handler, another thread), the run stops
  // within milliseconds: guide searches at their next budget check, motion
  // queries through motion::StopCondition::cancel. Status "stopped".
  const std::atomic<bool>* cancel = nullptr;
  // A caller's heuristic for the guide searches (product::GuideOptions).
  product::NodeHeuristic heuristic;
  bool heuristic_admissible = false;
  // Relevance (docs/planner.md): guide searches leave out the objects the
  // task cannot need moved (scene::reduce_irrelevant); the motion planner
  // still sees them where they stand. When a segment fails, it is planned
  // once more without them: if that motion touches some, they are taken back
  // into the search. A reduced product without a guide falls back to the
  // whole scene. Off with a caller's heuristic (it is written for the whole
  // scene's nodes).
  bool relevance = true;
  // Several arms: two consecutive GRASPs/PLACEs of different arms (other
  // objects, other locations) are planned as one motion of both arms in
  // their joint space and run at once (PlanMotion::with_previous); when that
  // fails they go one after the other. Off: every motion alone.
  bool arms_at_once = true;
};

struct SynergisticResult {
  PlanFile plan;                   // contracts §5; status solved, infeasible, timeout or stopped
  std::vector<std::string> guide;  // readable actions of the last guide searched
  std::size_t queries = 0;            // motion planner calls
  std::size_t segments_solved = 0;    // queries that found a path
  std::size_t segments_recalled = 0;  // segments taken from the cache instead of a query
  std::size_t segments_failed = 0;    // queries that did not (or whose controller lines were blocked)
  std::size_t segments_dead = 0;      // segments known impossible without a query (no goal, or dead before)
  std::size_t relevance_probes = 0;   // queries asking which left-out objects are in the way
  // queries == segments_solved + segments_failed + relevance_probes (an
  // interrupted query aside: it says nothing about its segment)
  double time_s = 0;                  // wall clock of the whole run
  [[nodiscard]] bool solved() const { return plan.status == "solved"; }
};

// Throws std::invalid_argument for an unknown abstraction name and
// std::length_error when a product state does not fit in the widest node type
// (product/dispatch.hpp).
SynergisticResult plan(const scene::Scenario& scenario, const automaton::Dfa& dfa, const std::string& formula,
                       const Geometry& geometry, motion::MotionBackend& backend,
                       const SynergisticOptions& options = {});

// The same for a formula (co-safe LTL, docs/ltl.md), translated as `ltlmp
// plan` does (the automatic tier: a large automaton is built on the fly);
// throws std::invalid_argument when it does not parse, names no proposition
// of the scenario or cannot be translated.
SynergisticResult plan(const scene::Scenario& scenario, const std::string& formula, const Geometry& geometry,
                       motion::MotionBackend& backend, const SynergisticOptions& options = {});

}  // namespace ltlmp::planner
