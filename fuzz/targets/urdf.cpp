// URDF robot descriptions (docs/robots.md) as `ltlmp robot` reads them: the
// links, joints and collision elements, then the chain from the root to the
// deepest leaf and to the first leaf loaded with its meshes (package:// URIs
// resolve in data/robots, as --package-path data/robots does).
#include <ltlmp/motion/errors.hpp>
#include <ltlmp/motion/robot_model.hpp>

#include <set>

#include "common.hpp"

using namespace ltlmp;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = fuzz::as_file(fuzz::text(data, size), "robot.urdf");
  try {
    const motion::UrdfInfo info = motion::RobotModel::inspect(file);
    std::set<std::string> parents;
    for (const auto& j : info.joints) parents.insert(j.parent);
    std::vector<std::string> leaves;
    std::size_t deepest = 0, depth = 0;
    for (const auto& l : info.links) {
      if (parents.count(l.name) != 0) continue;
      const auto path = info.path(info.root, l.name);
      if (!path) continue;
      if (leaves.empty() || path->size() > depth) deepest = leaves.size(), depth = path->size();
      leaves.push_back(l.name);
    }
    motion::RobotLoadOptions ro;
    ro.packages.search.push_back(fuzz::source_dir() / "data" / "robots");
    std::set<std::string> tried;
    for (std::size_t k : {deepest, std::size_t{0}}) {
      if (k >= leaves.size() || !tried.insert(leaves[k]).second) continue;
      try {
        const auto robot = motion::RobotModel::load(file, info.root, leaves[k], ro);
        std::vector<double> q(robot.dof(), 0.0);
        robot.clamp(q);
        std::vector<Eigen::Isometry3d> frames(robot.dof() + 1);
        robot.forward(q, frames);
      } catch (const motion::GeometryError&) {
      }
    }
  } catch (const motion::GeometryError&) {
  }
  return 0;
}
