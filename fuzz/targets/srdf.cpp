// SRDF files (docs/robots.md) as `ltlmp robot --srdf` and a scenario's
// `srdf:` read them: parsed, the robot-name prefix stripped, read against
// the URDF of the robot the SRDF names (one of the four published robots in
// data/robots; the Panda when it names none of them), and every group turned
// into a planning chain.
#include <ltlmp/motion/errors.hpp>
#include <ltlmp/motion/planning_group.hpp>
#include <ltlmp/motion/robot_model.hpp>
#include <ltlmp/motion/srdf.hpp>

#include <map>

#include "common.hpp"

using namespace ltlmp;

namespace {
const std::map<std::string, motion::UrdfInfo>& robots() {
  static const auto r = [] {
    const auto d = fuzz::source_dir() / "data/robots/example-robot-data/robots";
    std::map<std::string, motion::UrdfInfo> m;
    m["panda"] = motion::RobotModel::inspect(d / "panda_description/urdf/panda.urdf");
    m["ur5"] = motion::RobotModel::inspect(d / "ur_description/urdf/ur5_robot.urdf");
    m["baxter"] = motion::RobotModel::inspect(d / "baxter_description/urdf/baxter.urdf");
    m["pr2"] = motion::RobotModel::inspect(d / "pr2_description/urdf/pr2.urdf");
    return m;
  }();
  return r;
}
}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  (void)robots();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto& known = robots();
  const auto file = fuzz::as_file(fuzz::text(data, size), "robot.srdf");
  try {
    motion::Srdf srdf = motion::read_srdf(file);
    auto it = known.find(srdf.robot_name);
    const motion::UrdfInfo& urdf = it != known.end() ? it->second : known.at("panda");
    // Lenient: what the URDF lacks is skipped with a warning, never thrown.
    (void)motion::check_srdf(srdf, urdf);
    for (const auto& g : srdf.groups) {
      try {
        (void)motion::planning_chain(srdf, urdf, g.name);
      } catch (const motion::GeometryError&) {
      }
    }
  } catch (const motion::GeometryError&) {
  }
  return 0;
}
