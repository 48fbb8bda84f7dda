// The scenario scene init writes, as YAML with a comment on every key that
// says what it does (docs/geometry.md, docs/scenarios.md are the reference).
#include <fmt/core.h>

#include <cmath>
#include <sstream>

#include <ltlmp/motion/errors.hpp>

#include "draft.hpp"

namespace ltlmp::sceneinit::detail {
namespace {

namespace fs = std::filesystem;

std::string num(double v) {
  if (std::abs(v) < 5e-5) v = 0.0;
  std::string s = fmt::format("{:.4f}", v);
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return s == "-0" ? "0" : s;
}

std::string vec(const Eigen::Vector3d& v) { return "[" + num(v.x()) + ", " + num(v.y()) + ", " + num(v.z()) + "]"; }

std::string list(const std::vector<double>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + num(v[i]);
  return s + "]";
}

std::string names(const std::vector<std::string>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + v[i];
  return s + "]";
}

// A path as written in the file: relative to its folder when that is shorter to read.
std::string path_text(const fs::path& p, const fs::path& dir) {
  std::error_code ec;
  const fs::path abs = fs::absolute(p, ec);
  const fs::path rel = fs::relative(abs, fs::absolute(dir, ec), ec);
  const std::string s = (!ec && !rel.empty()) ? rel.generic_string() : abs.generic_string();
  return "\"" + s + "\"";
}

// Pads `line` with spaces to column `col` and adds `# comment`.
std::string commented(const std::string& line, const std::string& comment, std::size_t col = 44) {
  if (comment.empty()) return line + "\n";
  std::string s = line;
  if (s.size() + 1 < col) s.append(col - s.size(), ' ');
  else s += "  ";
  return s + "# " + comment + "\n";
}

void write_arm(std::ostringstream& out, const ArmKeys& a, const std::string& in, bool listed) {
  const std::string k = listed ? in + "  " : in;
  const auto& e = a.found.effector;
  if (listed) out << commented(in + "- name: " + a.name, "this arm's name (robot.arms above)");
  if (!a.group.empty()) out << commented(k + "group: " + a.group, "the SRDF group that plans: its chain's joints move");
  if (!a.base_link.empty()) out << commented(k + "base_link: " + a.base_link, "the chain's root");
  out << commented(k + "tool_link: " + a.tool_link, "the link the tool frame below is given in");
  const Eigen::Vector3d rpy = a.tool_offset.linear().eulerAngles(2, 1, 0).reverse();
  out << commented(k + "tool_offset: {xyz: " + vec(a.tool_offset.translation()) + ", rpy: " + vec(rpy) + "}",
                   e.kind == motion::Effector::Kind::rigid
                       ? "the tool frame: z out of the front face, at its centre"
                       : "the tool frame: z towards the fingertips, y across them, at the grasp point");
  if (!a.state.empty())
    out << commented(k + "state: " + a.state, "SRDF group_state: the home, and the joints that do not move");
  if (!a.fixed.empty()) {
    std::string s = k + "fixed_joints: {";
    bool first = true;
    for (const auto& [j, v] : a.fixed) {
      s += (first ? "" : ", ") + j + ": " + num(v);
      first = false;
    }
    out << commented(s + "}", "joints held still (a trunk, another arm)");
  }
  if (!a.fingers.empty()) {
    std::string s = k + "fingers: {links: [";
    for (std::size_t i = 0; i < a.fingers.size(); ++i) s += (i ? ", " : "") + names(a.fingers[i]);
    out << commented(s + "]}", fmt::format("the two fingers; opening measured at the tips: {:.3f} m wide open",
                                           e.max_opening));
  }
  if (!a.gripper_links.empty())
    out << commented(k + "gripper_links: " + names(a.gripper_links),
                     "the hand: touches the held object by design, not checked against it");
  if (!a.disable.empty()) {
    std::string s = k + "disable_collisions: [";
    for (std::size_t i = 0; i < a.disable.size(); ++i)
      s += (i ? ", " : "") + std::string("[") + a.disable[i].first + ", " + a.disable[i].second + "]";
    out << commented(s + "]", "in contact at home or in nearly every sample: never checked (as MoveIt's Setup Assistant)");
  }
  if (!a.home.empty()) out << commented(k + "home: " + list(a.home), "the start configuration (collision-free)");
  if (listed && a.approach_from)
    out << commented(k + "approach_from: [" + num(a.approach_from->x()) + ", " + num(a.approach_from->y()) + "]",
                     "this arm's side grasps point away from here (its shoulder)");
}

}  // namespace

std::string write_yaml(const Draft& draft, const fs::path& dir) {
  // Objects not placed yet (a draft's) are left out.
  Draft d = draft;
  std::erase_if(d.objects, [](const Thing& t) { return t.at.empty(); });
  std::ostringstream out;
  for (const auto& h : d.header) out << "# " << h << "\n";
  out << "name: " << d.name << "\n";
  out << commented("locations:", "where objects may rest; tasks name them or their labels (docs/scenarios.md)");
  for (const auto& l : d.locations) {
    std::string s = "  - {name: " + l.name;
    if (!l.labels.empty()) s += ", labels: " + names(l.labels);
    out << commented(s + "}", l.comment);
  }
  if (!d.objects.empty()) {
    out << commented("objects:", "what the robot moves, and where each starts (one per location)");
    for (const auto& o : d.objects) out << "  - {name: " << o.name << ", at: " << o.at << "}\n";
  }
  if (!d.intermediate.empty()) {
    out << commented("location_graph:", "how the end effectors move between the locations");
    out << commented("  intermediate: " + names(d.intermediate), "areas between the locations (no objects rest there)");
    std::string e = "  edges: [";
    for (std::size_t i = 0; i < d.edges.size(); ++i) e += (i ? ", " : "") + std::string("[") + d.edges[i].first + ", " + d.edges[i].second + "]";
    out << e << "]\n";
  }
  if (d.arms.size() > 1) {
    out << commented("robot:", "several arms (docs/scenarios.md \"Arms\")");
    out << "  arms:\n";
    for (std::size_t a = 0; a < d.arms.size(); ++a)
      out << commented("    - {name: " + d.arms[a].name + ", at: " + d.reach.at(a).front() + ", reach: " + names(d.reach.at(a)) + "}",
                       "the nodes this arm's end effector reaches");
    out << commented("  handoff: [H]", "where one arm may hand an object to the other");
  }
  if (!d.tasks.empty()) {
    out << commented("tasks:", "ltlmp plan THIS_FILE --task NAME");
    for (const auto& [n, f] : d.tasks) out << "  " << n << ": \"" << f << "\"\n";
  }
  out << "\n" << commented("geometry:", "the continuous world (docs/geometry.md)");
  if (!d.packages.empty()) {
    std::string s = "  packages: {";
    for (std::size_t i = 0; i < d.packages.size(); ++i)
      s += (i ? ", " : "") + d.packages[i].first + ": " + path_text(d.packages[i].second, dir);
    out << commented(s + "}", "where package://NAME/... URIs of the description are found");
  }
  out << commented("  padding: " + num(d.padding), "metres kept between the robot and everything it does not hold");
  out << "  robot:\n";
  out << commented("    urdf: " + path_text(d.urdf, dir), "the robot as its authors publish it");
  if (d.srdf) out << commented("    srdf: " + path_text(*d.srdf, dir), "MoveIt SRDF: disabled pairs, groups, states");
  if (!d.shared_fixed.empty()) {
    std::string s = "    fixed_joints: {";
    bool first = true;
    for (const auto& [j, v] : d.shared_fixed) {
      s += (first ? "" : ", ") + j + ": " + num(v);
      first = false;
    }
    out << commented(s + "}", "joints held still (a trunk shared by the arms)");
  }
  if (d.arms.size() == 1) {
    write_arm(out, d.arms.front(), "    ", false);
  } else {
    out << commented("    arms:", "one chain per arm, in robot.arms' order");
    for (const auto& a : d.arms) write_arm(out, a, "      ", true);
  }
  if (!d.obstacles.empty()) {
    out << commented("  obstacles:", "static boxes: [x, y, z] sizes, centres, yaw");
    for (const auto& b : d.obstacles) {
      std::string s = "    - {name: " + b.name + ", box: " + vec(b.size) + ", xyz: " + vec(b.xyz);
      if (b.yaw != 0.0) s += ", rpy: [0, 0, " + num(b.yaw) + "]";
      if (b.padding) s += ", padding: " + num(*b.padding);
      out << commented(s + "}", b.comment);
    }
  }
  out << commented("  locations:", "a point on the table top per location; a box there faces yaw");
  for (const auto& l : d.locations)
    out << "    " << l.name << ": {xyz: " << vec(l.xyz) << ", yaw: " << num(l.yaw) << "}\n";
  if (!d.objects.empty()) {
    out << commented("  objects:", "cylinder: [radius, height]; box: [x, y, z] (x faces the location's yaw)");
    for (const auto& o : d.objects) {
      std::string s = "    " + o.name + ": {";
      if (o.cylinder) s += "cylinder: [" + num(0.5 * o.width) + ", " + num(o.height) + "]";
      else s += "box: [" + num(o.depth) + ", " + num(o.width) + ", " + num(o.height) + "]";
      if (o.grasp_height) s += ", grasp_height: " + num(*o.grasp_height);
      out << s << "}\n";
    }
  }
  if (d.handoff)
    out << commented("  handoffs: {H: {xyz: " + vec(*d.handoff) + "}}", "where a handed object's bottom is");
  out << commented("  grasp:", "how the gripper holds things (docs/geometry.md \"Grasps\")");
  out << commented("    approach_axis: z", "the tool frame's axis that points into the object");
  out << commented("    closing_axis: y", "the axis the fingers close along");
  out << commented("    approach: any", "side grasps and grasps from above; side or top to keep one kind");
  if (d.surface) out << commented("    contact: surface", "no fingers: the tool holds what its front face touches");
  {
    std::string top = "angle_step_deg: " + num(d.top_step_deg);
    if (d.top_depth) top += ", depth: " + num(*d.top_depth);
    out << commented("    grasps: {side: {angle_step_deg: 15}, top: {" + top + "}}",
                     "candidates about a round object's axis, and how deep a grasp from above holds");
  }
  if (d.arms.size() == 1 && d.arms.front().approach_from)
    out << commented("    approach_from: [" + num(d.arms.front().approach_from->x()) + ", " +
                         num(d.arms.front().approach_from->y()) + "]",
                     "side grasps point away from here (the shoulder)");
  if (d.restarts) out << commented("    restarts: " + std::to_string(*d.restarts), "IK restarts per candidate");
  if (d.max_solutions)
    out << commented("    max_solutions: " + std::to_string(*d.max_solutions), "pre-images kept per grasp");
  out << commented("    pregrasp_distance: 0.1", "the approach starts this far back");
  out << commented("    lift: 0.05", "and lifts the object this far");
  return out.str();
}

std::shared_ptr<const motion::World> load_draft(const Draft& d, const Options& o, bool images) {
  motion::LoadOptions lo;
  lo.compute_images = images;
  lo.check_home = images;  // drafts: the home is moved clear of the table on the way
  lo.package_paths = o.package_paths;
  const fs::path out = fs::absolute(o.output);
  return motion::load_world_string(write_yaml(d, out.parent_path()), out, lo);
}

}  // namespace ltlmp::sceneinit::detail
