#pragma once
#include <ltlmp/scene/scenario.hpp>

namespace ltlmp::scene {
// The loader's access to a Scenario's innards.
struct ScenarioBuilder {
  Scenario s;
  std::string& name() { return s.name_; }
  std::filesystem::path& path() { return s.path_; }
  std::vector<Location>& locations() { return s.locations_; }
  std::vector<std::string>& intermediates() { return s.intermediates_; }
  std::vector<Object>& objects() { return s.objects_; }
  std::uint32_t& robot_start() { return s.robot_start_; }
  std::vector<Arm>& arms() { return s.arms_; }
  bool& declares_arms() { return s.declares_arms_; }
  std::vector<bool>& handoff() { return s.handoff_; }
  std::vector<std::vector<std::uint32_t>>& adjacency() { return s.adjacency_; }
  std::vector<std::pair<std::string, std::string>>& tasks() { return s.tasks_; }
  std::string& geometry() { return s.geometry_yaml_; }
  Scenario finish() { s.finish(); return std::move(s); }
};
}  // namespace ltlmp::scene
