#include "ltlmp/motion/robot_model.hpp"

#include <console_bridge/console.h>
#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <set>
#include <limits>
#include <mutex>
#include <unordered_map>

#include "ltlmp/motion/errors.hpp"
#include "ltlmp/motion/mesh.hpp"
#include "urdf_tree.hpp"

namespace ltlmp::motion {
namespace {

Eigen::Isometry3d to_eigen(const urdf::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  t.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  return t;
}

// Motion of a joint frozen at value v (identity for fixed/floating/planar).
Eigen::Isometry3d frozen_motion(const urdf::Joint& j, double v) {
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d axis(j.axis.x, j.axis.y, j.axis.z);
  if (j.type == urdf::Joint::REVOLUTE || j.type == urdf::Joint::CONTINUOUS) {
    m.linear() = Eigen::AngleAxisd(v, axis.normalized()).toRotationMatrix();
  } else if (j.type == urdf::Joint::PRISMATIC) {
    m.translation() = v * axis.normalized();
  }
  return m;
}

bool movable(const urdf::Joint& j) {
  return j.type == urdf::Joint::REVOLUTE || j.type == urdf::Joint::CONTINUOUS ||
         j.type == urdf::Joint::PRISMATIC;
}

// The value a frozen joint keeps: the one given (NaN: none given), else a
// mimic joint follows its leader, else 0 clamped into the limits.
double frozen_value(const urdf::Joint& j, const std::map<std::string, double>& fixed,
                    const urdf::ModelInterface* model = nullptr, int depth = 0) {
  if (auto it = fixed.find(j.name); it != fixed.end() && !std::isnan(it->second)) return it->second;
  if (j.mimic && model && depth < 16)
    if (auto leader = model->getJoint(j.mimic->joint_name))
      return j.mimic->multiplier * frozen_value(*leader, fixed, model, depth + 1) + j.mimic->offset;
  if (j.limits && j.type != urdf::Joint::CONTINUOUS)
    return std::clamp(0.0, j.limits->lower, j.limits->upper);
  return 0.0;
}

urdf::ModelInterfaceSharedPtr parse(const std::filesystem::path& urdf_path) {
  const std::string file = urdf_path.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(urdf_path, ec))
    throw GeometryError("robot URDF '" + file + "' not found");
  check_urdf_tree(urdf_path);
  // urdfdom reports parse errors on stderr through console_bridge; ours is
  // the one-line GeometryError, so silence it while parsing.
  // The level is process-wide: loads on several threads (Python releases
  // the GIL) take turns, so that none restores another's "none".
  static std::mutex mutex;
  std::lock_guard lock(mutex);
  const auto level = console_bridge::getLogLevel();
  console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_NONE);
  urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(file);
  console_bridge::setLogLevel(level);
  if (!model) throw GeometryError("robot URDF '" + file + "' could not be parsed");
  return model;
}

const char* type_name(const urdf::Joint& j) {
  switch (j.type) {
    case urdf::Joint::REVOLUTE: return "revolute";
    case urdf::Joint::CONTINUOUS: return "continuous";
    case urdf::Joint::PRISMATIC: return "prismatic";
    case urdf::Joint::FLOATING: return "floating";
    case urdf::Joint::PLANAR: return "planar";
    default: return "fixed";
  }
}

}  // namespace

RobotModel RobotModel::load(const std::filesystem::path& urdf_path, const std::string& base_link,
                            const std::string& tool_link,
                            const std::map<std::string, double>& fixed_joints) {
  RobotLoadOptions o;
  o.fixed_joints = fixed_joints;
  return load(urdf_path, base_link, tool_link, o);
}

RobotModel RobotModel::load(const std::filesystem::path& urdf_path, const std::string& base_link,
                            const std::string& tool_link, const RobotLoadOptions& options) {
  const std::string file = urdf_path.string();
  urdf::ModelInterfaceSharedPtr model = parse(urdf_path);

  auto link_of = [&](const std::string& name, const char* what) {
    urdf::LinkConstSharedPtr l = model->getLink(name);
    if (!l) throw GeometryError("robot URDF '" + file + "': " + what + " '" + name + "' is not a link");
    return l;
  };
  urdf::LinkConstSharedPtr base = link_of(base_link, "base_link");
  urdf::LinkConstSharedPtr tool = link_of(tool_link, "tool_link");
  for (const auto& [name, value] : options.fixed_joints) {
    auto j = model->getJoint(name);
    if (!j) throw GeometryError("robot URDF '" + file + "': fixed_joints names unknown joint '" + name + "'");
    // NaN stands for "frozen at its default" (0 clamped, or its mimic's value).
    if (std::isinf(value))
      throw GeometryError("robot URDF '" + file + "': fixed_joints value for '" + name + "' is not finite");
  }
  // With a planning group, joints on the chain outside it are frozen too.
  std::map<std::string, double> fixed_joints = options.fixed_joints;
  std::set<std::string> group;
  if (options.group_joints) {
    for (const auto& name : *options.group_joints) {
      auto j = model->getJoint(name);
      if (!j) throw GeometryError("robot URDF '" + file + "': the planning group names unknown joint '" + name + "'");
      if (movable(*j)) group.insert(name);
      fixed_joints.erase(name);
    }
    std::set<std::string> on_path;
    for (urdf::LinkConstSharedPtr l = tool; l && l->name != base->name && l->parent_joint;) {
      on_path.insert(l->parent_joint->name);
      if (movable(*l->parent_joint) && !group.contains(l->parent_joint->name) &&
          !fixed_joints.contains(l->parent_joint->name))
        fixed_joints[l->parent_joint->name] = std::numeric_limits<double>::quiet_NaN();  // default value, below
      l = model->getLink(l->parent_joint->parent_link_name);
    }
    for (const auto& name : group)
      if (!on_path.contains(name))
        throw GeometryError("robot URDF '" + file + "': the planning group's joint '" + name +
                            "' is not on the chain from '" + base_link + "' to '" + tool_link + "'");
  }

  // Movable chain joints, base → tool.
  std::vector<urdf::JointConstSharedPtr> chain;
  for (urdf::LinkConstSharedPtr l = tool; l->name != base->name;) {
    urdf::JointConstSharedPtr j = l->parent_joint;
    if (!j) throw GeometryError("robot URDF '" + file + "': tool_link '" + tool_link +
                                "' is not below base_link '" + base_link + "'");
    if (movable(*j) && !fixed_joints.contains(j->name)) chain.push_back(j);
    else if (j->type == urdf::Joint::FLOATING || j->type == urdf::Joint::PLANAR)
      throw GeometryError("robot URDF '" + file + "': joint '" + j->name +
                          "' on the chain is floating/planar (unsupported)");
    l = model->getLink(j->parent_link_name);
  }
  std::reverse(chain.begin(), chain.end());
  std::unordered_map<std::string, std::size_t> chain_index;
  for (std::size_t i = 0; i < chain.size(); ++i) chain_index[chain[i]->name] = i;

  // Transform from the root to the base, with everything above it frozen.
  Eigen::Isometry3d root_to_base = Eigen::Isometry3d::Identity();
  for (urdf::LinkConstSharedPtr l = base; l->parent_joint;) {
    const auto& j = *l->parent_joint;
    root_to_base = to_eigen(j.parent_to_joint_origin_transform) *
                   frozen_motion(j, frozen_value(j, fixed_joints, model.get())) * root_to_base;
    l = model->getLink(j.parent_link_name);
  }
  const Eigen::Isometry3d base_from_root = root_to_base.inverse();

  // Attachment of every link to a chain frame.
  std::unordered_map<std::string, std::pair<std::size_t, Eigen::Isometry3d>> memo;
  auto attach = [&](auto&& self, const urdf::Link& l) -> std::pair<std::size_t, Eigen::Isometry3d> {
    if (auto it = memo.find(l.name); it != memo.end()) return it->second;
    std::pair<std::size_t, Eigen::Isometry3d> r{0, Eigen::Isometry3d::Identity()};
    if (l.name == base->name) {
      // identity
    } else if (!l.parent_joint) {
      r.second = base_from_root;
    } else if (auto ci = chain_index.find(l.parent_joint->name); ci != chain_index.end()) {
      r.first = ci->second + 1;
    } else {
      const auto& j = *l.parent_joint;
      auto parent = model->getLink(j.parent_link_name);
      auto [f, t] = self(self, *parent);
      r = {f, t * to_eigen(j.parent_to_joint_origin_transform) *
                  frozen_motion(j, frozen_value(j, fixed_joints, model.get()))};
    }
    memo.emplace(l.name, r);
    return r;
  };

  RobotModel m;
  m.name_ = model->getName();
  m.base_link_ = base_link;
  m.tool_link_ = tool_link;
  for (std::size_t i = 0; i < chain.size(); ++i) {
    const auto& j = *chain[i];
    Joint out;
    out.name = j.name;
    out.type = j.type == urdf::Joint::PRISMATIC   ? Joint::Type::prismatic
               : j.type == urdf::Joint::CONTINUOUS ? Joint::Type::continuous
                                                   : Joint::Type::revolute;
    auto [f, t] = attach(attach, *model->getLink(j.parent_link_name));
    if (f != i) throw GeometryError("robot URDF '" + file + "': chain broken at joint '" + j.name + "'");
    out.origin = t * to_eigen(j.parent_to_joint_origin_transform);
    out.axis = Eigen::Vector3d(j.axis.x, j.axis.y, j.axis.z);
    if (out.axis.norm() < 1e-9) throw GeometryError("robot URDF '" + file + "': joint '" + j.name + "' has a zero axis");
    out.axis.normalize();
    if (out.type == Joint::Type::continuous) {
      out.lower = -std::numbers::pi;
      out.upper = std::numbers::pi;
    } else {
      if (!j.limits) throw GeometryError("robot URDF '" + file + "': joint '" + j.name + "' has no <limit>");
      out.lower = j.limits->lower;
      out.upper = j.limits->upper;
      if (!(out.lower < out.upper))
        throw GeometryError("robot URDF '" + file + "': joint '" + j.name + "' has empty limits");
    }
    m.joints_.push_back(out);
  }
  {
    auto [f, t] = attach(attach, *tool);
    m.tool_offset_ = t * options.tool_offset;
    (void)f;
  }

  std::vector<urdf::LinkSharedPtr> links;
  model->getLinks(links);
  std::sort(links.begin(), links.end(), [](const auto& a, const auto& b) { return a->name < b->name; });
  for (const auto& l : links) {
    if (l->collision_array.empty()) continue;
    auto [f, t] = attach(attach, *l);
    Body b;
    b.link = l->name;
    b.frame = f;
    for (const auto& c : l->collision_array) {
      if (!c || !c->geometry) continue;
      Shape s;
      switch (c->geometry->type) {
        case urdf::Geometry::BOX: {
          const auto& g = dynamic_cast<const urdf::Box&>(*c->geometry);
          s = Shape::box(g.dim.x, g.dim.y, g.dim.z);
          break;
        }
        case urdf::Geometry::CYLINDER: {
          const auto& g = dynamic_cast<const urdf::Cylinder&>(*c->geometry);
          s = Shape::cylinder(g.radius, g.length);
          break;
        }
        case urdf::Geometry::SPHERE: {
          const auto& g = dynamic_cast<const urdf::Sphere&>(*c->geometry);
          s = Shape::sphere(g.radius);
          break;
        }
        case urdf::Geometry::MESH: {
          const auto& g = dynamic_cast<const urdf::Mesh&>(*c->geometry);
          const Eigen::Vector3d scale(g.scale.x, g.scale.y, g.scale.z);
          try {
            s = Shape::from_mesh(load_mesh(resolve_resource(g.filename, urdf_path, options.packages), scale));
          } catch (const GeometryError& e) {
            throw GeometryError("robot URDF '" + file + "': link '" + l->name + "': mesh " + e.what());
          }
          break;
        }
        default:
          throw GeometryError("robot URDF '" + file + "': link '" + l->name + "' has unsupported collision geometry");
      }
      if (!(s.size.minCoeff() >= 0.0) || !(s.size.maxCoeff() > 0.0))
        throw GeometryError("robot URDF '" + file + "': link '" + l->name + "' has a degenerate shape");
      s.pose = t * to_eigen(c->origin);
      b.shapes.push_back(s);
    }
    if (!b.shapes.empty()) m.bodies_.push_back(std::move(b));
  }
  for (const auto& l : links) {
    auto [f, t] = attach(attach, *l);
    m.link_frames_[l->name] = {f, t};
  }
  if (!options.base_joints.empty()) {
    const std::size_t n = options.base_joints.size();
    m.joints_.insert(m.joints_.begin(), options.base_joints.begin(), options.base_joints.end());
    for (auto& b : m.bodies_) b.frame += n;
    for (auto& [name, lf] : m.link_frames_) lf.frame += n;
  }
  return m;
}

std::optional<RobotModel::LinkFrame> RobotModel::link_frame(const std::string& link) const {
  const auto it = link_frames_.find(link);
  if (it == link_frames_.end()) return std::nullopt;
  return it->second;
}

std::vector<std::string> RobotModel::link_names() const {
  std::vector<std::string> out;
  for (const auto& [name, lf] : link_frames_) out.push_back(name);
  return out;
}

UrdfInfo RobotModel::inspect(const std::filesystem::path& urdf_path) {
  urdf::ModelInterfaceSharedPtr model = parse(urdf_path);
  UrdfInfo info;
  info.file = urdf_path;
  info.name = model->getName();
  if (auto root = model->getRoot()) info.root = root->name;
  std::vector<urdf::LinkSharedPtr> links;
  model->getLinks(links);
  std::sort(links.begin(), links.end(), [](const auto& a, const auto& b) { return a->name < b->name; });
  for (const auto& l : links) {
    UrdfLinkInfo li;
    li.name = l->name;
    if (l->parent_joint) li.parent_joint = l->parent_joint->name;
    for (const auto& c : l->collision_array) {
      if (!c || !c->geometry) continue;
      UrdfCollisionInfo ci;
      switch (c->geometry->type) {
        case urdf::Geometry::BOX: {
          const auto& g = dynamic_cast<const urdf::Box&>(*c->geometry);
          ci.kind = "box";
          ci.size = Eigen::Vector3d(g.dim.x, g.dim.y, g.dim.z);
          break;
        }
        case urdf::Geometry::CYLINDER: {
          const auto& g = dynamic_cast<const urdf::Cylinder&>(*c->geometry);
          ci.kind = "cylinder";
          ci.size = Eigen::Vector3d(g.radius, g.length, 0);
          break;
        }
        case urdf::Geometry::SPHERE:
          ci.kind = "sphere";
          ci.size = Eigen::Vector3d(dynamic_cast<const urdf::Sphere&>(*c->geometry).radius, 0, 0);
          break;
        case urdf::Geometry::MESH: {
          const auto& g = dynamic_cast<const urdf::Mesh&>(*c->geometry);
          ci.kind = "mesh";
          ci.uri = g.filename;
          if (const std::string_view scheme = "package:///"; ci.uri.rfind(scheme, 0) == 0) {
            const std::string fixed = "package://" + ci.uri.substr(ci.uri.find_first_not_of('/', scheme.size() - 1));
            info.warnings.push_back(urdf_path.string() + ": link '" + l->name + "': <mesh filename='" + ci.uri +
                                    "'>: no package name after 'package://'; read as '" + fixed +
                                    "' (as Pinocchio reads it)");
          }
          ci.scale = Eigen::Vector3d(g.scale.x, g.scale.y, g.scale.z);
          break;
        }
      }
      li.collisions.push_back(std::move(ci));
    }
    info.links.push_back(std::move(li));
  }
  for (const auto& [name, j] : model->joints_) {
    UrdfJointInfo ji;
    ji.name = name;
    ji.type = type_name(*j);
    ji.parent = j->parent_link_name;
    ji.child = j->child_link_name;
    if (j->limits) {
      ji.has_limits = true;
      ji.lower = j->limits->lower;
      ji.upper = j->limits->upper;
    }
    if (j->mimic) {
      ji.mimic = j->mimic->joint_name;
      ji.multiplier = j->mimic->multiplier;
      ji.offset = j->mimic->offset;
    }
    info.joints.push_back(std::move(ji));
  }
  return info;
}

const UrdfJointInfo* UrdfInfo::joint(const std::string& n) const {
  for (const auto& j : joints)
    if (j.name == n) return &j;
  return nullptr;
}

const UrdfLinkInfo* UrdfInfo::link(const std::string& n) const {
  for (const auto& l : links)
    if (l.name == n) return &l;
  return nullptr;
}

std::vector<std::string> UrdfInfo::link_names() const {
  std::vector<std::string> out;
  for (const auto& l : links) out.push_back(l.name);
  return out;
}

std::vector<std::string> UrdfInfo::joint_names() const {
  std::vector<std::string> out;
  for (const auto& j : joints) out.push_back(j.name);
  return out;
}

std::optional<std::vector<std::string>> UrdfInfo::path(const std::string& from, const std::string& to) const {
  std::vector<std::string> up;
  for (const UrdfLinkInfo* l = link(to); l; ) {
    if (l->name == from) {
      std::reverse(up.begin(), up.end());
      return up;
    }
    if (l->parent_joint.empty()) break;
    const UrdfJointInfo* j = joint(l->parent_joint);
    up.push_back(j->name);
    l = link(j->parent);
  }
  return std::nullopt;
}

std::pair<std::string, std::string> UrdfInfo::chain_of(const std::vector<std::string>& names,
                                                       const std::string& what) const {
  if (names.empty()) throw GeometryError(what + ": no joints");
  std::vector<const UrdfJointInfo*> js;
  for (const auto& n : names) {
    const UrdfJointInfo* j = joint(n);
    if (!j) throw GeometryError(what + ": unknown joint '" + n + "'");
    js.push_back(j);
  }
  // The deepest joint is the one every other joint is above.
  auto depth = [&](const UrdfJointInfo* j) {
    std::size_t d = 0;
    for (const UrdfLinkInfo* l = link(j->parent); l && !l->parent_joint.empty(); l = link(joint(l->parent_joint)->parent)) ++d;
    return d;
  };
  std::sort(js.begin(), js.end(), [&](auto* a, auto* b) { return depth(a) < depth(b); });
  const std::string base = js.front()->parent, tip = js.back()->child;
  const auto p = path(base, tip);
  for (const auto* j : js)
    if (!p || std::find(p->begin(), p->end(), j->name) == p->end())
      throw GeometryError(what + ": joints are not a chain: '" + j->name + "' is not on the path from '" + base +
                          "' to '" + tip + "'");
  return {base, tip};
}

std::size_t RobotModel::body_index(const std::string& link) const {
  for (std::size_t i = 0; i < bodies_.size(); ++i)
    if (bodies_[i].link == link) return i;
  return bodies_.size();
}

double wrap_angle(double a) {
  constexpr double two_pi = 2.0 * std::numbers::pi;
  double r = std::fmod(a + std::numbers::pi, two_pi);
  if (r < 0.0) r += two_pi;
  r -= std::numbers::pi;
  // fmod's rounding may land on +pi itself.
  return r >= std::numbers::pi ? -std::numbers::pi : r;
}

double Joint::clamp(double v) const { return wraps() ? wrap_angle(v) : std::clamp(v, lower, upper); }

double Joint::difference(double a, double b) const {
  if (!wraps()) return b - a;
  const double d = wrap_angle(b - a);
  // -pi and pi are the same half turn; keep the sign of the plain difference.
  return d == -std::numbers::pi && b > a ? std::numbers::pi : d;
}

double Joint::interpolate(double a, double b, double t) const {
  if (!wraps()) return a + t * (b - a);
  if (t <= 0.0) return a;
  if (t >= 1.0) return b;
  return wrap_angle(a + t * difference(a, b));
}

bool RobotModel::within_limits(std::span<const double> q, double tol) const {
  if (q.size() != joints_.size()) return false;
  for (std::size_t i = 0; i < q.size(); ++i)
    if (!joints_[i].within_limits(q[i], tol)) return false;
  return true;
}

void RobotModel::clamp(std::span<double> q) const {
  for (std::size_t i = 0; i < q.size() && i < joints_.size(); ++i) q[i] = joints_[i].clamp(q[i]);
}

void RobotModel::difference(std::span<const double> a, std::span<const double> b, std::span<double> out) const {
  for (std::size_t i = 0; i < out.size() && i < joints_.size(); ++i) out[i] = joints_[i].difference(a[i], b[i]);
}

double RobotModel::max_difference(std::span<const double> a, std::span<const double> b) const {
  double d = 0.0;
  for (std::size_t i = 0; i < a.size() && i < b.size() && i < joints_.size(); ++i)
    d = std::max(d, std::abs(joints_[i].difference(a[i], b[i])));
  return d;
}

double RobotModel::distance(std::span<const double> a, std::span<const double> b) const {
  double sq = 0.0;
  for (std::size_t i = 0; i < a.size() && i < b.size() && i < joints_.size(); ++i) {
    const double d = joints_[i].difference(a[i], b[i]);
    sq += d * d;
  }
  return std::sqrt(sq);
}

void RobotModel::interpolate(std::span<const double> a, std::span<const double> b, double t,
                             std::span<double> out) const {
  for (std::size_t i = 0; i < out.size() && i < joints_.size(); ++i) out[i] = joints_[i].interpolate(a[i], b[i], t);
}

void RobotModel::wrap(std::span<double> q) const {
  for (std::size_t i = 0; i < q.size() && i < joints_.size(); ++i)
    if (joints_[i].wraps()) q[i] = wrap_angle(q[i]);
}

void RobotModel::forward(std::span<const double> q, std::span<Eigen::Isometry3d> frames) const {
  frames[0].setIdentity();
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    const Joint& j = joints_[i];
    Eigen::Isometry3d f = frames[i] * j.origin;
    if (j.type == Joint::Type::prismatic) {
      f.translation() += f.linear() * (q[i] * j.axis);
    } else {
      f.linear() = f.linear() * Eigen::AngleAxisd(q[i], j.axis).toRotationMatrix();
    }
    frames[i + 1] = f;
  }
}

Eigen::Isometry3d RobotModel::tool_pose(std::span<const double> q) const {
  Eigen::Isometry3d f = Eigen::Isometry3d::Identity();
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    const Joint& j = joints_[i];
    f = f * j.origin;
    if (j.type == Joint::Type::prismatic) f.translation() += f.linear() * (q[i] * j.axis);
    else f.linear() = f.linear() * Eigen::AngleAxisd(q[i], j.axis).toRotationMatrix();
  }
  return f * tool_offset_;
}

Eigen::Isometry3d RobotModel::tool_jacobian(std::span<const double> q,
                                            std::span<Eigen::Isometry3d> frames,
                                            Eigen::Ref<Eigen::MatrixXd> jac) const {
  forward(q, frames);
  const Eigen::Isometry3d tool = frames[joints_.size()] * tool_offset_;
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    const Eigen::Vector3d z = frames[i + 1].linear() * joints_[i].axis;
    const auto c = static_cast<Eigen::Index>(i);
    if (joints_[i].type == Joint::Type::prismatic) {
      jac.block<3, 1>(0, c) = z;
      jac.block<3, 1>(3, c).setZero();
    } else {
      // The joint's axis passes through frames[i+1]'s origin before the
      // prismatic shift; for revolute joints that origin does not move.
      jac.block<3, 1>(0, c) = z.cross(tool.translation() - frames[i + 1].translation());
      jac.block<3, 1>(3, c) = z;
    }
  }
  return tool;
}

}  // namespace ltlmp::motion
