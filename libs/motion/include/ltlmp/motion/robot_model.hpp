#pragma once
// A robot as one kinematic chain from a base link to a tool link, loaded from
// URDF. Joints off the chain (and chain joints named in fixed_joints) are
// frozen, so every link is rigidly attached to one chain frame: frame 0 is
// the base, frame i+1 follows movable joint i.
#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "ltlmp/motion/resources.hpp"
#include "ltlmp/motion/shapes.hpp"

namespace ltlmp::motion {

// An angle wrapped into [-pi, pi).
[[nodiscard]] double wrap_angle(double a);

struct Joint {
  enum class Type { revolute, continuous, prismatic };
  std::string name;
  Type type = Type::revolute;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // from previous chain frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();           // unit, in the joint frame
  // A continuous joint has no limits: [-pi, pi] is only where random values
  // are drawn (IK restarts, samplers); every angle is valid, and angles
  // 2 pi apart are one configuration (wraps()).
  double lower = 0.0;
  double upper = 0.0;

  // Whether the joint turns without limits (continuous): its values are
  // angles, compared and interpolated the short way round.
  [[nodiscard]] bool wraps() const { return type == Type::continuous; }
  [[nodiscard]] bool within_limits(double v, double tol = 1e-9) const {
    return wraps() ? std::isfinite(v) : v >= lower - tol && v <= upper + tol;
  }
  // Into the limits; a continuous joint's angle wrapped into [-pi, pi).
  [[nodiscard]] double clamp(double v) const;
  // b - a; for a continuous joint the shortest angle from a to b, in [-pi, pi].
  [[nodiscard]] double difference(double a, double b) const;
  // a + t (b - a), the short way round for a continuous joint (wrapped into
  // [-pi, pi) for 0 < t < 1; t = 0 and t = 1 give a and b themselves).
  [[nodiscard]] double interpolate(double a, double b, double t) const;
};

// What a URDF file holds, as names: for checks against an SRDF, choosing a
// chain from a group's joints, and `ltlmp robot`.
struct UrdfJointInfo {
  std::string name, type, parent, child;  // type: revolute, continuous, prismatic, fixed, floating, planar
  bool has_limits = false;
  double lower = 0.0, upper = 0.0;
  std::string mimic;  // the joint it follows, or empty
  double multiplier = 1.0, offset = 0.0;
};
struct UrdfCollisionInfo {
  std::string kind;    // box, cylinder, sphere, mesh
  std::string uri;     // mesh only: as written
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();
  // Primitives: as Shape::size (box extents; cylinder radius, length; sphere radius).
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
};
struct UrdfLinkInfo {
  std::string name, parent_joint;  // parent_joint empty for the root
  std::vector<UrdfCollisionInfo> collisions;
};
struct UrdfInfo {
  std::filesystem::path file;
  std::string name, root;
  std::vector<UrdfLinkInfo> links;
  std::vector<UrdfJointInfo> joints;
  // What is read leniently, one line each ("FILE: link 'x': <mesh
  // filename='package:///...'>: ..."), as World::warnings lists them.
  std::vector<std::string> warnings;
  [[nodiscard]] const UrdfJointInfo* joint(const std::string& name) const;
  [[nodiscard]] const UrdfLinkInfo* link(const std::string& name) const;
  [[nodiscard]] std::vector<std::string> link_names() const;
  [[nodiscard]] std::vector<std::string> joint_names() const;
  // The joints from link `from` down to its descendant `to`, top first;
  // nullopt when `to` is not below `from`.
  [[nodiscard]] std::optional<std::vector<std::string>> path(const std::string& from, const std::string& to) const;
  // Base and tip of the chain that a set of joints forms (the parent link of
  // the topmost, the child link of the deepest); throws GeometryError
  // ("joints ... are not a chain: ...") when some joint is not on the path
  // between them or a joint is unknown.
  [[nodiscard]] std::pair<std::string, std::string> chain_of(const std::vector<std::string>& joints,
                                                             const std::string& what) const;
};

struct RobotLoadOptions {
  // Joints frozen at a value (chain or not); other off-chain joints freeze at
  // 0 clamped into their limits, mimic joints follow the joint they mimic.
  std::map<std::string, double> fixed_joints;
  // Where package:// mesh URIs are found.
  PackagePaths packages;
  // The planning group's joints: when set, exactly these joints move (every
  // other joint on the base-tool path is frozen); each must be on that path.
  std::optional<std::vector<std::string>> group_joints;
  // Joints before the base (a rail the robot slides on): they come first in
  // the configuration, and the base and everything rigid to it move with them.
  std::vector<Joint> base_joints;
  // The tool point relative to the tool link (a grasp point between fingers
  // that the description names no frame for).
  Eigen::Isometry3d tool_offset = Eigen::Isometry3d::Identity();
};

// One URDF link's collision geometry, rigidly attached to a chain frame.
struct Body {
  std::string link;
  std::size_t frame = 0;  // 0: base (static), i+1: after movable joint i
  std::vector<Shape> shapes;  // poses in the chain frame (not the link frame)
};

class RobotModel {
 public:
  // Loads base_link → tool_link from a URDF file. fixed_joints freezes joints
  // (chain or not) at a value; other off-chain joints freeze at 0 clamped into
  // their limits. Throws GeometryError naming the file and link/joint.
  static RobotModel load(const std::filesystem::path& urdf, const std::string& base_link,
                         const std::string& tool_link,
                         const std::map<std::string, double>& fixed_joints = {});
  static RobotModel load(const std::filesystem::path& urdf, const std::string& base_link,
                         const std::string& tool_link, const RobotLoadOptions& options);
  // The URDF's links, joints and collision elements, without loading meshes.
  static UrdfInfo inspect(const std::filesystem::path& urdf);

  [[nodiscard]] std::size_t dof() const { return joints_.size(); }
  [[nodiscard]] const std::vector<Joint>& joints() const { return joints_; }
  [[nodiscard]] const std::vector<Body>& bodies() const { return bodies_; }
  [[nodiscard]] const std::string& name() const { return name_; }
  [[nodiscard]] const std::string& base_link() const { return base_link_; }
  [[nodiscard]] const std::string& tool_link() const { return tool_link_; }
  // Index of a body by link name, or bodies().size() when there is none.
  [[nodiscard]] std::size_t body_index(const std::string& link) const;
  [[nodiscard]] const Eigen::Isometry3d& tool_offset() const { return tool_offset_; }
  // Where a link of the URDF is (any link, with or without geometry): the
  // chain frame it is rigidly attached to (as Body::frame) and its pose in
  // that frame; nullopt for a name the URDF has no link of. Its pose in the
  // base frame at q is frames[frame] * pose (forward()).
  struct LinkFrame {
    std::size_t frame = 0;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  };
  [[nodiscard]] std::optional<LinkFrame> link_frame(const std::string& link) const;
  // Every link's name, sorted (what link_frame knows).
  [[nodiscard]] std::vector<std::string> link_names() const;

  // Every value inside its joint's limits (a continuous joint: any finite angle).
  [[nodiscard]] bool within_limits(std::span<const double> q, double tol = 1e-9) const;
  // Into the limits; continuous joints' angles wrapped into [-pi, pi).
  void clamp(std::span<double> q) const;

  // Configuration differences and interpolation, the one place that knows
  // continuous joints go the short way round (Joint::difference,
  // Joint::interpolate): validate, the viewer, the sweep's metrics and the
  // planner's checks all measure and interpolate paths with these.
  // out[i] = b[i] - a[i] (shortest angle for a continuous joint).
  void difference(std::span<const double> a, std::span<const double> b, std::span<double> out) const;
  // The largest |difference| over the joints (max norm), and its Euclidean norm.
  [[nodiscard]] double max_difference(std::span<const double> a, std::span<const double> b) const;
  [[nodiscard]] double distance(std::span<const double> a, std::span<const double> b) const;
  // out = a + t (b - a) joint by joint (Joint::interpolate).
  void interpolate(std::span<const double> a, std::span<const double> b, double t, std::span<double> out) const;
  // Continuous joints' angles wrapped into [-pi, pi); the others unchanged.
  void wrap(std::span<double> q) const;

  // Forward kinematics, allocation-free: frames.size() must be dof() + 1;
  // frames[0] is the base (identity), frames[i+1] the frame after joint i.
  void forward(std::span<const double> q, std::span<Eigen::Isometry3d> frames) const;
  // Tool pose in the base frame (allocation-free).
  [[nodiscard]] Eigen::Isometry3d tool_pose(std::span<const double> q) const;
  // Tool pose and the 6 x dof geometric Jacobian (rows: linear, angular; base
  // frame). frames.size() must be dof() + 1; jac must be 6 x dof().
  Eigen::Isometry3d tool_jacobian(std::span<const double> q, std::span<Eigen::Isometry3d> frames,
                                  Eigen::Ref<Eigen::MatrixXd> jac) const;

 private:
  std::string name_, base_link_, tool_link_;
  std::vector<Joint> joints_;
  std::vector<Body> bodies_;
  Eigen::Isometry3d tool_offset_ = Eigen::Isometry3d::Identity();  // from last chain frame
  std::map<std::string, LinkFrame> link_frames_;
};

}  // namespace ltlmp::motion
