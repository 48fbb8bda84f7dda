#pragma once
// A manipulation scenario at task level (thesis Def. 2.1, contracts §4):
// locations of interest with labels, objects and where they start, the
// location graph the end effector moves on, and named task formulas.
//
// Node numbering of the location graph: locations of interest first
// (0 .. num_locations()-1), then intermediate areas. Objects rest only on
// locations of interest. A Scenario is immutable once loaded; the loader
// (load.hpp) is the only way to make one, so every Scenario is valid.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <ltlmp/ltl/formula.hpp>

namespace ltlmp::scene {

struct Location {
  std::string name;
  std::vector<std::string> labels;   // as written; the location's own name is implied
};

struct Object {
  std::string name;
  std::uint32_t at = 0;              // initial location of interest (node index)
};

// One manipulator arm (docs/scenarios.md "Arms"): its name, the node its end
// effector starts at, and the location-graph nodes it can be at (reach[k]
// for node k). A scenario without `robot.arms` has one arm, named "arm",
// that reaches every node.
struct Arm {
  std::string name;
  std::uint32_t start = 0;
  std::vector<bool> reach;   // by node
};
// Most arms a scenario may have (the abstraction's packing is sized for them).
inline constexpr std::size_t kMaxArms = 4;

// The proposition "object `object` is at a location carrying label `label`".
struct Proposition {
  std::uint32_t object = 0;
  std::string label;
};

class Scenario {
 public:
  const std::string& name() const noexcept { return name_; }
  // File the scenario was read from (empty when loaded from a string).
  const std::filesystem::path& path() const noexcept { return path_; }

  std::size_t num_locations() const noexcept { return locations_.size(); }
  std::size_t num_nodes() const noexcept { return locations_.size() + intermediates_.size(); }
  std::span<const Location> locations() const noexcept { return locations_; }
  std::span<const std::string> intermediates() const noexcept { return intermediates_; }
  bool is_location(std::uint32_t node) const noexcept { return node < locations_.size(); }
  const std::string& node_name(std::uint32_t node) const noexcept;
  std::optional<std::uint32_t> node_index(std::string_view name) const noexcept;

  std::span<const Object> objects() const noexcept { return objects_; }
  std::size_t num_objects() const noexcept { return objects_.size(); }
  std::optional<std::uint32_t> object_index(std::string_view name) const noexcept;

  // Initial end-effector node (the robot starts in MOVE, gripper empty); of
  // the first arm when there are several.
  std::uint32_t robot_start() const noexcept { return robot_start_; }

  // The arms, at least one. `declares_arms()`: the file has `robot.arms`
  // (the multi-arm abstraction plans for it; the one-arm abstractions refuse
  // a scene whose arms they cannot represent, see one_arm_error()).
  std::span<const Arm> arms() const noexcept { return arms_; }
  std::size_t num_arms() const noexcept { return arms_.size(); }
  bool declares_arms() const noexcept { return declares_arms_; }
  // Nodes where one arm may hand its object to another (both reach it).
  bool is_handoff(std::uint32_t node) const noexcept { return node < handoff_.size() && handoff_[node]; }
  const std::vector<bool>& handoff() const noexcept { return handoff_; }
  // Why a one-arm abstraction cannot plan for this scene (several arms, or
  // one that does not reach every node), or empty when it can.
  std::string one_arm_error() const;

  // Undirected location graph: neighbours of each node, sorted.
  const std::vector<std::vector<std::uint32_t>>& adjacency() const noexcept { return adjacency_; }
  // Fewest location-graph edges between two nodes (kNoPath when disconnected).
  static constexpr std::uint32_t kNoPath = 0xffffffffu;
  std::uint32_t hops(std::uint32_t from, std::uint32_t to) const noexcept {
    return hops_[from * num_nodes() + to];
  }
  // A shortest node path from -> to, both included (empty when disconnected).
  std::vector<std::uint32_t> shortest_path(std::uint32_t from, std::uint32_t to) const;

  // Every label a proposition may name: the written labels and every
  // location's own name, sorted and unique.
  std::span<const std::string> labels() const noexcept { return all_labels_; }
  // Whether location `loc` carries `label` (its own name counts).
  bool has_label(std::uint32_t loc, std::string_view label) const noexcept;

  // Named task formulas, in file order.
  const std::vector<std::pair<std::string, std::string>>& tasks() const noexcept { return tasks_; }
  std::optional<std::string> task(std::string_view name) const;

  // The optional `geometry:` key belongs to the motion layer; the task level
  // only records that it is there (and its YAML text, for the motion loader).
  bool has_geometry() const noexcept { return !geometry_yaml_.empty(); }
  const std::string& geometry_yaml() const noexcept { return geometry_yaml_; }

  // Proposition named by an atom "object@label", or an error that lists
  // what would be valid.
  struct PropositionLookup {
    std::optional<Proposition> proposition;
    std::string error;
  };
  PropositionLookup proposition(std::string_view ap) const;
  // Every atom of `f` must name a proposition of this scenario; the first
  // that does not is reported (empty string: all fine).
  std::string check_formula(const ltl::Formula& f) const;

  // The labelling function (thesis Sec. 2.2) in precomputed form: for a list
  // of atoms (bit i = aps[i]) the mask of atoms made true by object o resting
  // on location loc, at index o * num_locations() + loc. The letter of a
  // placement is the OR over objects (held objects contribute nothing).
  // Throws std::invalid_argument for an atom that is not a proposition here
  // (callers check formulas first with check_formula()).
  std::vector<std::uint64_t> letter_masks(std::span<const std::string> aps) const;

 private:
  friend struct ScenarioBuilder;
  void finish();   // derived tables (labels, hops)

  std::string name_;
  std::filesystem::path path_;
  std::vector<Location> locations_;
  std::vector<std::string> intermediates_;
  std::vector<Object> objects_;
  std::uint32_t robot_start_ = 0;
  std::vector<Arm> arms_;            // empty until finish() (which adds the default arm)
  bool declares_arms_ = false;
  std::vector<bool> handoff_;        // by node
  std::vector<std::vector<std::uint32_t>> adjacency_;
  std::vector<std::uint32_t> hops_;
  std::vector<std::string> all_labels_;
  std::vector<std::pair<std::string, std::string>> tasks_;
  std::string geometry_yaml_;
};

}  // namespace ltlmp::scene
