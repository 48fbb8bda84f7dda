#include "ltlmp/motion/effector.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <cmath>
#include <limits>
#include <set>

#include "gripper.hpp"
#include "ltlmp/motion/errors.hpp"
#include "ltlmp/motion/mesh.hpp"
#include "ltlmp/motion/planning_group.hpp"
#include "ltlmp/motion/robot_model.hpp"

namespace ltlmp::motion {

const char* to_string(Effector::Kind k) {
  switch (k) {
    case Effector::Kind::fingers: return "fingers";
    case Effector::Kind::jaws: return "jaws";
    case Effector::Kind::rigid: return "rigid";
  }
  return "?";
}

namespace {

bool movable_type(const std::string& t) { return t == "revolute" || t == "prismatic" || t == "continuous"; }

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// The URDF's tree with what arm and finger detection asks of it.
struct Tree {
  const UrdfInfo& info;
  std::map<std::string, std::vector<const UrdfJointInfo*>> children;  // link -> child joints
  std::set<std::string> mimicked;                                     // joints some joint mimics
  std::set<std::string> with_geometry;                                // links with collision geometry

  explicit Tree(const UrdfInfo& i) : info(i) {
    for (const auto& j : info.joints) {
      children[j.parent].push_back(&j);
      if (!j.mimic.empty()) mimicked.insert(j.mimic);
    }
    for (const auto& l : info.links)
      if (!l.collisions.empty()) with_geometry.insert(l.name);
  }
  bool movable(const UrdfJointInfo& j) const { return movable_type(j.type); }
  // A joint of a gripper or hand, not of an arm.
  bool finger_like(const UrdfJointInfo& j) const {
    if (!movable(j)) return false;
    const std::string n = lower(j.name);
    for (const char* w : {"finger", "gripper", "hand", "thumb", "jaw", "claw", "knuckle", "pinch"})
      if (n.find(w) != std::string::npos) return true;
    return !j.mimic.empty() || mimicked.contains(j.name);
  }
  // Links below `link` (itself excluded), depth first.
  void below(const std::string& link, std::vector<std::string>& out) const {
    auto it = children.find(link);
    if (it == children.end()) return;
    for (const auto* j : it->second) {
      out.push_back(j->child);
      below(j->child, out);
    }
  }
  bool subtree_has_geometry(const std::string& link) const {
    if (with_geometry.contains(link)) return true;
    std::vector<std::string> b;
    below(link, b);
    return std::any_of(b.begin(), b.end(), [&](const std::string& l) { return with_geometry.contains(l); });
  }
  // Whether the subtree below joint j holds an arm-like joint.
  bool holds_arm_joint(const UrdfJointInfo& j) const {
    if (movable(j) && !finger_like(j)) return true;
    std::vector<std::string> b;
    below(j.child, b);
    for (const auto& l : b)
      if (const auto* pj = info.joint(info.link(l)->parent_joint); pj && movable(*pj) && !finger_like(*pj)) return true;
    return false;
  }
  std::vector<std::string> path_joints(const std::string& to) const {
    return info.path(info.root, to).value_or(std::vector<std::string>{});
  }
};

// The shapes of the links below `tip` (and of tip itself) in tip's frame,
// the description frozen at `frozen`.
struct Placed {
  RobotModel model;
  std::vector<const Shape*> shapes;       // every shape
  std::vector<std::string> shape_link;    // its link
};

Placed place_effector(const std::filesystem::path& urdf, const std::string& tip, const FindOptions& opt,
                      const std::vector<std::string>& links) {
  RobotLoadOptions ro;
  ro.packages = opt.packages;
  ro.fixed_joints = opt.frozen;
  Placed p{RobotModel::load(urdf, tip, tip, ro), {}, {}};
  for (const auto& l : links) {
    const auto b = p.model.body_index(l);
    if (b == p.model.bodies().size()) continue;
    for (const auto& s : p.model.bodies()[b].shapes) {
      p.shapes.push_back(&s);
      p.shape_link.push_back(l);
    }
  }
  return p;
}

Eigen::Vector3d centroid(const Shape& s) {
  if (s.kind != Shape::Kind::mesh) return s.pose.translation();
  const auto& vs = s.mesh->hull_vertices.empty() ? s.mesh->vertices : s.mesh->hull_vertices;
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& v : vs) c += s.pose * v;
  return vs.empty() ? s.pose.translation() : Eigen::Vector3d(c / static_cast<double>(vs.size()));
}

struct Interval {
  double lo = 0.0, hi = 0.0;
};
Interval along(const Shape& s, const Eigen::Vector3d& d) {
  Interval i;
  detail::extent_along(s, s.pose, d, i.lo, i.hi);
  return i;
}

// A direction within 5 degrees of an axis of `r` (or its opposite) is that axis:
// descriptions are drawn along their frames' axes, meshes only nearly so.
Eigen::Vector3d snap(const Eigen::Vector3d& v, const Eigen::Matrix3d& r, double degrees = 5.0) {
  for (int i = 0; i < 3; ++i) {
    const double d = v.dot(r.col(i));
    if (std::abs(d) > std::cos(degrees * 3.14159265358979 / 180.0)) return d > 0 ? Eigen::Vector3d(r.col(i)) : Eigen::Vector3d(-r.col(i));
  }
  return v;
}

// A tool frame: z along a, y along c (both unit, orthogonal), origin p.
Eigen::Isometry3d frame(const Eigen::Vector3d& a, const Eigen::Vector3d& c, const Eigen::Vector3d& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear().col(2) = a;
  t.linear().col(1) = c;
  t.linear().col(0) = c.cross(a);
  t.translation() = p;
  return t;
}

Eigen::Vector3d any_perpendicular(const Eigen::Vector3d& a) {
  Eigen::Vector3d c = Eigen::Vector3d::UnitY() - a.y() * a;
  if (c.norm() < 0.3) c = Eigen::Vector3d::UnitX() - a.x() * a;
  return c.normalized();
}

// The end effector below `tip`: its links and joints, then fingers, jaws or
// a rigid front face.
// The effector's extent below its tool point in a side grasp: along the
// tool frame's x (= -(z x y), the object's up is z x y).
double below_of(const Effector& e, const std::vector<const Shape*>& shapes, const Eigen::Isometry3d& palm_in_tip) {
  const Eigen::Isometry3d to_tool = (palm_in_tip * e.tool).inverse();
  double below = 0.0;
  for (const Shape* s : shapes) {
    double lo = 0.0, hi = 0.0;
    detail::extent_along(*s, to_tool * s->pose, Eigen::Vector3d::UnitX(), lo, hi);
    below = std::max(below, hi);
  }
  return below;
}

Effector analyse_effector_kind(const Tree& tree, const std::filesystem::path& urdf, const std::string& tip,
                               const FindOptions& opt, Placed& placed_out, Eigen::Isometry3d& palm_out);

Effector analyse_effector(const Tree& tree, const std::filesystem::path& urdf, const std::string& tip,
                          const FindOptions& opt) {
  Placed placed{RobotModel{}, {}, {}};
  Eigen::Isometry3d palm = Eigen::Isometry3d::Identity();
  Effector e = analyse_effector_kind(tree, urdf, tip, opt, placed, palm);
  e.below = below_of(e, placed.shapes, palm);
  return e;
}

Effector analyse_effector_kind(const Tree& tree, const std::filesystem::path& urdf, const std::string& tip,
                               const FindOptions& opt, Placed& placed_out, Eigen::Isometry3d& palm_out) {
  Effector e;
  e.palm = tip;
  std::vector<std::string> below;
  tree.below(tip, below);
  for (const auto& l : below)
    if (tree.with_geometry.contains(l)) e.links.push_back(l);
  // Finger roots: the topmost finger joints below the tip with geometry under them.
  std::vector<const UrdfJointInfo*> roots;
  for (const auto& l : below) {
    const UrdfJointInfo* j = tree.info.joint(tree.info.link(l)->parent_joint);
    if (!j || !tree.movable(*j)) continue;
    e.joints.push_back(j->name);
    if (!tree.finger_like(*j) || !tree.subtree_has_geometry(j->child)) continue;
    bool topmost = true;
    for (const auto* r : roots) {
      std::vector<std::string> under;
      tree.below(r->child, under);
      if (std::find(under.begin(), under.end(), j->child) != under.end()) topmost = false;
    }
    if (topmost) roots.push_back(j);
  }
  // A linkage's bars (a parallel gripper's second link, turned through a
  // mimic joint and carrying no joint below) are no fingers of their own:
  // when exactly two roots carry a further joint, those two are the fingers.
  if (roots.size() > 2) {
    std::vector<const UrdfJointInfo*> deep;
    for (const auto* r : roots) {
      std::vector<std::string> under;
      tree.below(r->child, under);
      for (const auto& l : under)
        if (const UrdfJointInfo* j = tree.info.joint(tree.info.link(l)->parent_joint); j && tree.movable(*j)) {
          deep.push_back(r);
          break;
        }
    }
    if (deep.size() == 2) roots = deep;
  }
  // The tip's own geometry is the effector's too (a flange's face).
  std::vector<std::string> with_tip = below;
  with_tip.push_back(tip);
  placed_out = place_effector(urdf, tip, opt, with_tip);
  const Placed& placed = placed_out;
  if (placed.shapes.empty()) {
    e.why = "no collision geometry below '" + tip + "': a rigid tool at its origin";
    return e;
  }
  Eigen::Vector3d all = Eigen::Vector3d::Zero();
  for (const Shape* s : placed.shapes) all += centroid(*s);
  all /= static_cast<double>(placed.shapes.size());

  if (roots.size() == 2) {
    e.kind = Effector::Kind::fingers;
    std::array<Eigen::Vector3d, 2> tipc;
    for (std::size_t i = 0; i < 2; ++i) {
      std::vector<std::string> under{roots[i]->child};
      tree.below(roots[i]->child, under);
      for (const auto& l : under)
        if (tree.with_geometry.contains(l)) e.fingers[i].push_back(l);
      Eigen::Vector3d c = Eigen::Vector3d::Zero();
      int n = 0;
      for (std::size_t k = 0; k < placed.shapes.size(); ++k)
        if (placed.shape_link[k] == e.fingers[i].back()) {
          c += centroid(*placed.shapes[k]);
          ++n;
        }
      tipc[i] = n ? Eigen::Vector3d(c / n) : Eigen::Vector3d::Zero();
    }
    e.palm = roots[0]->parent == roots[1]->parent ? roots[0]->parent : tip;
    RobotLoadOptions ro;
    ro.packages = opt.packages;
    ro.fixed_joints = opt.frozen;
    const Eigen::Isometry3d palm = e.palm == tip ? Eigen::Isometry3d::Identity()
                                                 : RobotModel::load(urdf, tip, e.palm, ro).tool_offset();
    palm_out = palm;
    Eigen::Vector3d c = tipc[1] - tipc[0];
    if (c.norm() < 1e-6) c = palm.linear().col(1);
    c = snap(c.normalized(), palm.linear());
    const Eigen::Vector3d mid = 0.5 * (tipc[0] + tipc[1]);
    Eigen::Vector3d a = mid - palm.translation();
    a -= a.dot(c) * c;
    if (a.norm() < 1e-4) {
      a = palm.linear().col(2) - palm.linear().col(2).dot(c) * c;
      if (a.norm() < 1e-4) a = any_perpendicular(c);
    }
    a = snap(a.normalized(), palm.linear());
    a = (a - a.dot(c) * c).normalized();
    e.tool = palm.inverse() * frame(a, c, mid);
    e.why = "two fingers on joints '" + roots[0]->name + "' and '" + roots[1]->name + "'";
    // A finger's links whose shapes reach across the closing axis (a
    // linkage's base) are no part of its gap: only those wholly on its side.
    for (std::size_t i = 0; i < 2; ++i) {
      const double side = (tipc[i] - mid).dot(c) > 0.0 ? 1.0 : -1.0;
      std::vector<std::string> kept;
      for (std::size_t n = 0; n < e.fingers[i].size(); ++n) {
        const std::string& l = e.fingers[i][n];
        bool across = false;
        for (std::size_t k = 0; k < placed.shapes.size(); ++k) {
          if (placed.shape_link[k] != l) continue;
          const Interval x = along(*placed.shapes[k], c);
          const double m = mid.dot(c);
          if (side > 0 ? x.lo <= m : x.hi >= m) across = true;
        }
        if (!across || n + 1 == e.fingers[i].size()) kept.push_back(l);
      }
      e.fingers[i] = std::move(kept);
    }
    // The gap is the tips': a link nearer the closing axis than its tip (a
    // linkage's gear, meshing with the other finger's at the middle) holds
    // nothing and would close the gap; it stays a link of the hand.
    for (std::size_t i = 0; i < 2; ++i) {
      const double side = (tipc[i] - mid).dot(c) > 0.0 ? 1.0 : -1.0;
      auto inner = [&](const std::string& l) {
        double in = std::numeric_limits<double>::infinity();
        for (std::size_t k = 0; k < placed.shapes.size(); ++k)
          if (placed.shape_link[k] == l) {
            const Interval x = along(*placed.shapes[k], c);
            in = std::min(in, side > 0 ? x.lo - mid.dot(c) : mid.dot(c) - x.hi);
          }
        return in;
      };
      const std::string tip_link = e.fingers[i].back();
      const double tip_inner = inner(tip_link);
      std::erase_if(e.fingers[i], [&](const std::string& l) { return l != tip_link && inner(l) < tip_inner - 1e-3; });
    }
    // Measured between the fingertips across the closing axis (y of the tool frame).
    try {
      RobotLoadOptions mo = ro;
      mo.tool_offset = e.tool;
      const Eigen::Isometry3d to_tool = e.tool.inverse() * palm.inverse();
      auto side = [&](std::size_t i) { return (to_tool * tipc[i]).y() > 0.0 ? 1 : -1; };
      const auto m = detail::measure_opening(urdf, mo, e.palm, {e.fingers[0].back(), e.fingers[1].back()},
                                             {side(0), side(1)}, Eigen::Vector3d::UnitY());
      e.opening = m.rest;
      e.max_opening = m.open;
      e.driving = m.joints;
    } catch (const GeometryError& err) {
      e.why += std::string(" (opening not measured: ") + err.what() + ")";
    }
    // How far the fingertips reach back from the tool point.
    const Eigen::Isometry3d to_tool = e.tool.inverse() * palm.inverse();
    for (std::size_t k = 0; k < placed.shapes.size(); ++k)
      for (std::size_t i = 0; i < 2; ++i)
        if (placed.shape_link[k] == e.fingers[i].back()) {
          double lo = 0.0, hi = 0.0;
          detail::extent_along(*placed.shapes[k], to_tool * placed.shapes[k]->pose, Eigen::Vector3d::UnitZ(), lo, hi);
          e.reach = std::max(e.reach, -lo);
        }
    return e;
  }

  // The approach: from the tip's origin towards the effector's geometry.
  Eigen::Vector3d a = all;
  if (a.norm() < 1e-3) a = Eigen::Vector3d::UnitZ();
  a = snap(a.normalized(), Eigen::Matrix3d::Identity());
  double front = -std::numeric_limits<double>::infinity();
  for (const Shape* s : placed.shapes) front = std::max(front, along(*s, a).hi);

  // Jaws: two shapes at the front with a free slot between them across c,
  // open towards the front.
  struct Best {
    double score = 0.0, gap = 0.0, reach = 0.0;
    Eigen::Isometry3d tool;
  } best;
  // A hand of several fingers is held still as a whole (its front face).
  // Otherwise, jaws: across some axis c the shapes at the front fall on two
  // sides with a slot between them (each side one or more shapes: a
  // three-finger gripper's two tips face its third), open towards the front;
  // what sits deeper in the slot (a palm) is its floor.
  std::vector<std::size_t> front_shapes;
  for (std::size_t k = 0; k < placed.shapes.size(); ++k)
    if (along(*placed.shapes[k], a).hi >= front - 0.015) front_shapes.push_back(k);
  std::vector<Eigen::Vector3d> axes;
  auto add_axis = [&](Eigen::Vector3d c) {
    c -= c.dot(a) * a;
    if (c.norm() < 0.3) return;
    c.normalize();
    for (const auto& x : axes)
      if (std::abs(x.dot(c)) > 0.999) return;
    axes.push_back(c);
  };
  if (roots.size() <= 1 && front_shapes.size() >= 2) {
    for (int i = 0; i < 3; ++i) add_axis(Eigen::Vector3d::Unit(i));
    for (std::size_t i : front_shapes)
      for (std::size_t j : front_shapes)
        if (i < j) add_axis(centroid(*placed.shapes[j]) - centroid(*placed.shapes[i]));
  }
  for (const Eigen::Vector3d& c : axes) {
    const Eigen::Vector3d b = a.cross(c);
    const double mid = all.dot(c);
    Interval lc{-1e9, -1e9}, rc{1e9, 1e9}, la{-1e9, 1e9}, ra{-1e9, 1e9}, lb{1e9, -1e9}, rb{1e9, -1e9};
    bool left = false, right = false;
    for (std::size_t k : front_shapes) {
      const Shape& sk = *placed.shapes[k];
      const Interval kc = along(sk, c), ka = along(sk, a), kb = along(sk, b);
      if (centroid(sk).dot(c) < mid) {
        if (!left) la = ka;
        left = true;
        lc.hi = std::max(lc.hi, kc.hi);
        la = {std::min(la.lo, ka.lo), std::max(la.hi, ka.hi)};
        lb = {std::min(lb.lo, kb.lo), std::max(lb.hi, kb.hi)};
      } else {
        if (!right) ra = ka;
        right = true;
        rc.lo = std::min(rc.lo, kc.lo);
        ra = {std::min(ra.lo, ka.lo), std::max(ra.hi, ka.hi)};
        rb = {std::min(rb.lo, kb.lo), std::max(rb.hi, kb.hi)};
      }
    }
    if (!left || !right) continue;
    const double gap = rc.lo - lc.hi;
    Interval oa{std::max(la.lo, ra.lo), std::min(la.hi, ra.hi)};
    const Interval ob{std::max(lb.lo, rb.lo), std::min(lb.hi, rb.hi)};
    if (gap < 0.01 || gap > 0.25 || oa.hi - oa.lo < 0.01 || ob.hi - ob.lo < 0.005) continue;
    bool free = true;
    double floor = oa.lo;
    for (std::size_t k = 0; k < placed.shapes.size() && free; ++k) {
      const Shape& sk = *placed.shapes[k];
      const Interval kc = along(sk, c), ka = along(sk, a), kb = along(sk, b);
      const bool in_c = kc.hi > lc.hi + 1e-3 && kc.lo < rc.lo - 1e-3;
      const bool in_b = kb.hi > ob.lo + 1e-3 && kb.lo < ob.hi - 1e-3;
      if (!in_c || !in_b || ka.hi <= floor) continue;
      if (ka.hi > oa.hi - 0.01) free = false;
      else floor = ka.hi;
    }
    if (!free || oa.hi - floor < 0.01) continue;
    oa.lo = floor;
    const double score = (oa.hi - oa.lo) * (1.0 + 10.0 * gap);
    if (score <= best.score) continue;
    const Eigen::Vector3d centre = 0.5 * (lc.hi + rc.lo) * c + 0.5 * (oa.lo + oa.hi) * a + 0.5 * (ob.lo + ob.hi) * b;
    best = {score, gap, 0.5 * (oa.hi - oa.lo), frame(a, c, centre)};
  }
  if (best.score > 0.0) {
    e.kind = Effector::Kind::jaws;
    e.tool = best.tool;
    e.opening = e.max_opening = best.gap;
    e.reach = best.reach;
    e.why = roots.size() > 2 ? "a hand of " + std::to_string(roots.size()) + " fingers with a slot between two shapes"
                              : "two jaws fixed in the geometry with a free slot between them";
    return e;
  }
  // Rigid: what the front face touches (on the axis through the geometry's centre).
  if (tree.with_geometry.contains(tip) && std::find(e.links.begin(), e.links.end(), tip) == e.links.end())
    e.links.push_back(tip);
  const Eigen::Vector3d p = all + (front - all.dot(a)) * a;
  e.tool = frame(a, any_perpendicular(a), p);
  e.why = roots.size() > 2 ? "a hand of " + std::to_string(roots.size()) + " fingers, held still: its front face"
                            : "no fingers: the front face of the geometry below '" + tip + "'";
  return e;
}

std::string arm_name_of(const std::string& tip, const std::vector<std::string>& joints) {
  std::string s = lower(tip);
  for (const auto& j : joints) s += " " + lower(j);
  if (s.find("left") != std::string::npos) return "left";
  if (s.find("right") != std::string::npos) return "right";
  const std::string t = lower(tip);
  if (t.rfind("l_", 0) == 0) return "left";
  if (t.rfind("r_", 0) == 0) return "right";
  return "arm";
}

// Every arm of the URDF's tree.
std::vector<ArmFound> arms_of_tree(const Tree& tree) {
  const UrdfInfo& info = tree.info;
  std::vector<ArmFound> out;
  std::set<std::string> tips;
  for (const auto& l : info.links) {
    std::vector<std::string> arm;
    for (const auto& jn : tree.path_joints(l.name)) {
      const UrdfJointInfo* j = info.joint(jn);
      if (j && tree.movable(*j) && !tree.finger_like(*j)) arm.push_back(jn);
    }
    if (arm.size() >= 3) tips.insert(info.joint(arm.back())->child);
  }
  // Maximal tips only: a tip above another is part of that arm.
  std::vector<std::string> maximal;
  for (const auto& t : tips) {
    bool above = false;
    for (const auto& u : tips)
      if (u != t && info.path(t, u)) above = true;
    if (!above) maximal.push_back(t);
  }
  for (const auto& t : maximal) {
    std::vector<std::string> path = tree.path_joints(t);
    // Trunk joints (a torso another arm or the head hangs from too) are
    // left out: the arm begins below the last link that branches into
    // several arm-like subtrees.
    std::size_t start = 0;
    for (std::size_t k = 0; k < path.size(); ++k) {
      const std::string& parent = info.joint(path[k])->parent;
      int branches = 0;
      auto it = tree.children.find(parent);
      if (it != tree.children.end())
        for (const auto* cj : it->second) branches += tree.holds_arm_joint(*cj) ? 1 : 0;
      if (branches >= 2) start = k;
    }
    ArmFound a;
    for (std::size_t k = start; k < path.size(); ++k) {
      const UrdfJointInfo* j = info.joint(path[k]);
      if (tree.movable(*j) && !tree.finger_like(*j)) a.joints.push_back(path[k]);
    }
    if (a.joints.size() < 3) continue;
    // Legs, heads and wheels are no arms.
    bool limb = false;
    for (const auto& n : [&] {
           std::vector<std::string> v{lower(t)};
           for (const auto& j : a.joints) v.push_back(lower(j));
           return v;
         }())
      for (const char* w : {"leg", "knee", "ankle", "hip", "foot", "sole", "head", "neck", "wheel", "caster"})
        if (n.find(w) != std::string::npos) limb = true;
    if (limb) continue;
    a.base = info.root;
    a.tip = t;
    a.name = arm_name_of(t, a.joints);
    out.push_back(std::move(a));
  }
  // Heads and other short chains are no arms; of several arms the longer ones.
  std::erase_if(out, [](const ArmFound& a) { return a.joints.size() < 4; });
  // Distinct names.
  std::map<std::string, int> count;
  for (const auto& a : out) ++count[a.name];
  std::map<std::string, int> seen;
  for (auto& a : out)
    if (count[a.name] > 1) a.name += std::to_string(++seen[a.name]);
  return out;
}

// An SRDF group as an arm: its chain, or its joints with the finger ones
// (a group that lists the hand too) left to the end effector.
std::optional<ArmFound> arm_of_group(const Tree& tree, const Srdf& srdf, const std::string& name, std::string& why) {
  ArmFound a;
  a.name = name;
  a.group = name;
  try {
    const PlanningChain c = planning_chain(srdf, tree.info, name);
    a.joints = c.joints;
    a.base = tree.info.root;
    a.tip = tree.info.joint(c.joints.back())->child;
  } catch (const GeometryError& e) {
    // Joints of the arm and of its hand: plan the chain, the hand grips.
    std::vector<std::string> js;
    try {
      for (const auto& j : srdf.expand(name).joints)
        if (const UrdfJointInfo* ji = tree.info.joint(j); ji && tree.movable(*ji) && !tree.finger_like(*ji))
          js.push_back(j);
      if (js.size() < 3) {
        why = e.what();
        return std::nullopt;
      }
      const auto [base, tip] = tree.info.chain_of(js, "group '" + name + "'");
      (void)base;
      a.joints = js;
      a.base = tree.info.root;
      a.tip = tip;
      a.notes.push_back("group '" + name + "' lists the hand's joints too: its chain plans, the hand grips");
    } catch (const GeometryError& e2) {
      why = e2.what();
      return std::nullopt;
    }
  }
  // Finger joints in a chain group are the hand's, not the arm's.
  std::erase_if(a.joints, [&](const std::string& j) { return tree.finger_like(*tree.info.joint(j)); });
  if (a.joints.size() < 3) {
    why = "group '" + name + "' has fewer than three arm joints";
    return std::nullopt;
  }
  a.tip = tree.info.joint(a.joints.back())->child;
  return a;
}

// The SRDF state that gives every joint of the arm (a home), preferring the usual names.
std::string state_for(const Srdf& srdf, const ArmFound& a) {
  std::string found;
  int rank = 100;
  const std::vector<std::string> preferred{"home", "ready", "default", "neutral", "rest", "init", "initial", "start"};
  for (const auto& s : srdf.group_states) {
    if (!std::all_of(a.joints.begin(), a.joints.end(), [&](const std::string& j) { return s.joints.contains(j); }))
      continue;
    const auto it = std::find(preferred.begin(), preferred.end(), lower(s.name));
    const int r = it == preferred.end() ? 50 : static_cast<int>(it - preferred.begin());
    if (r < rank) {
      rank = r;
      found = s.name;
    }
  }
  return found;
}

}  // namespace

std::vector<ArmFound> find_arms(const std::filesystem::path& urdf, const Srdf* srdf, const FindOptions& opt) {
  const UrdfInfo info = RobotModel::inspect(urdf);
  const Tree tree(info);
  std::vector<ArmFound> out;
  if (opt.tool_link) {
    ArmFound a;
    a.base = opt.base_link.value_or(info.root);
    if (!info.link(a.base)) throw GeometryError("base link '" + a.base + "' is not a link of " + urdf.string());
    if (!info.link(*opt.tool_link))
      throw GeometryError("tool link '" + *opt.tool_link + "' is not a link of " + urdf.string());
    const auto path = info.path(a.base, *opt.tool_link);
    if (!path)
      throw GeometryError("tool link '" + *opt.tool_link + "' is not below base link '" + a.base + "'");
    for (const auto& j : *path)
      if (tree.movable(*info.joint(j)) && !tree.finger_like(*info.joint(j))) a.joints.push_back(j);
    if (a.joints.empty()) throw GeometryError("no movable joint from '" + a.base + "' to '" + *opt.tool_link + "'");
    a.tip = info.joint(a.joints.back())->child;
    a.name = arm_name_of(a.tip, a.joints);
    out.push_back(std::move(a));
  } else {
    const auto from_tree = arms_of_tree(tree);
    std::vector<std::string> wanted = opt.groups;
    if (wanted.empty() && srdf) {
      // The SRDF's arm groups: chains of at least four joints that no
      // larger arm group contains (an "arm_and_torso" holds the arm).
      std::vector<ArmFound> groups;
      for (const auto& g : srdf->groups) {
        std::string why;
        if (auto a = arm_of_group(tree, *srdf, g.name, why); a && a->joints.size() >= 4) groups.push_back(*a);
      }
      for (const auto& g : groups) {
        const bool contains_other = std::any_of(groups.begin(), groups.end(), [&](const ArmFound& h) {
          return &h != &g && h.joints.size() < g.joints.size() &&
                 std::all_of(h.joints.begin(), h.joints.end(), [&](const std::string& j) {
                   return std::find(g.joints.begin(), g.joints.end(), j) != g.joints.end();
                 });
        });
        const bool same_as_kept = std::any_of(out.begin(), out.end(), [&](const ArmFound& h) { return h.joints == g.joints; });
        if (!contains_other && !same_as_kept) out.push_back(g);
      }
    }
    if (!wanted.empty()) {
      for (const auto& name : wanted) {
        std::string why;
        if (srdf && srdf->group(name)) {
          auto a = arm_of_group(tree, *srdf, name, why);
          if (!a) throw GeometryError("group '" + name + "' is not an arm: " + why);
          out.push_back(std::move(*a));
          continue;
        }
        const auto it = std::find_if(from_tree.begin(), from_tree.end(),
                                     [&](const ArmFound& a) { return a.name == name || a.tip == name; });
        if (it == from_tree.end()) {
          std::string names;
          for (const auto& a : from_tree) names += (names.empty() ? "" : ", ") + a.name + " (" + a.tip + ")";
          if (srdf)
            for (const auto& g : srdf->groups) names += (names.empty() ? "" : ", ") + g.name;
          throw GeometryError("'" + name + "' is no SRDF group and no arm of " + urdf.string() + " (arms: " +
                              (names.empty() ? "none" : names) + ")");
        }
        out.push_back(*it);
      }
    } else if (out.empty()) {
      out = from_tree;
    }
  }
  if (out.empty())
    throw GeometryError(urdf.string() + ": no arm found (no run of four or more movable joints that are not a "
                                        "gripper's; give --base-link and --tool-link)");
  for (auto& a : out) {
    a.effector = analyse_effector(tree, urdf, a.tip, opt);
    if (srdf) a.state = state_for(*srdf, a);
  }
  return out;
}

}  // namespace ltlmp::motion
