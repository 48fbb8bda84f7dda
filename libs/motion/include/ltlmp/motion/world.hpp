#pragma once
// The geometric world of a scenario: robot, static obstacles, location poses,
// object shapes, the grasp convention and the pre-/post-images of GRASP and
// PLACE (thesis Sec. 4.2.1). Loaded from a scenario file's `geometry:` key
// (docs/geometry.md).
#include <Eigen/Geometry>
#include <cstddef>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "ltlmp/motion/grasps.hpp"
#include "ltlmp/motion/ik.hpp"
#include "ltlmp/motion/robot_model.hpp"
#include "ltlmp/motion/shapes.hpp"

namespace ltlmp::motion {

// Where every object is: placement[o] is a location index, or
// WorldState::nowhere for an object that is not resting anywhere (the held
// one, or one left out of the scene); `held` is the object in the gripper.
// Cheap to copy and compare.
// Another arm of a several-arm robot (World::arms) where it stands: its
// configuration and the object it holds. CollisionScene checks the acting
// arm and its held object against that arm's moving links and held object.
struct ArmPose {
  std::size_t arm = 0;  // index in World::arms
  std::vector<double> q;
  std::optional<std::size_t> held;
  std::size_t held_grasp = 0;  // how it holds it (index in that arm's ObjectModel::grasps)
  friend bool operator==(const ArmPose&, const ArmPose&) = default;
};

struct WorldState {
  static constexpr int nowhere = -1;
  std::vector<int> placement;
  std::optional<std::size_t> held;
  // How the held object is held: an index in its ObjectModel::grasps (the
  // grasp of the GRASP pre-image it was taken with).
  std::size_t held_grasp = 0;
  std::vector<ArmPose> others;  // several arms: the arms that do not act, where they stand

  friend bool operator==(const WorldState&, const WorldState&) = default;
};

struct Obstacle {
  std::string name;
  Shape shape;  // pose in the world frame
  // Its own safety padding (m), e.g. 0 for a floor the base rolls on; none:
  // World::padding. An obstacle with padding 0 is left out of clearance().
  std::optional<double> padding;
};

struct Location {
  std::string name;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // on the supporting surface; z up
};

struct ObjectModel {
  std::string name;
  Shape shape;  // centred on the object's frame, local z up
  // Height of the grasp (tool point) above the object's bottom; none: half
  // its height. A short object is held above mid-height so that the wrist
  // clears the surface it stands on.
  std::optional<double> grasp_height;
  GraspSpec spec;             // which grasps to try (geometry.grasp.grasps, the object's own over it)
  std::vector<Grasp> grasps;  // the ways it can be held (object_grasps): side first, then top
};

struct GraspConvention {
  int approach_axis = 2;  // tool axis (0 x, 1 y, 2 z) pointing into the object
  int closing_axis = 1;   // tool axis along which the fingers close
  double pregrasp_distance = 0.10;  // m back along the approach: GRASP pre-image
  double lift = 0.05;               // m up from the resting pose: GRASP post-image
  double clearance = 0.005;         // objects rest this far above the surface
  std::vector<double> yaw_offsets{0.0, 0.2618, -0.2618, 0.5236, -0.5236};  // rad
  // The horizontal approach direction: away from this world xy point, or
  // along a fixed world direction when approach_direction is set.
  Eigen::Vector2d approach_from = Eigen::Vector2d::Zero();
  std::optional<Eigen::Vector2d> approach_direction;
  std::size_t max_solutions = 4;  // pre-images kept per (location, object, grasp)
  int restarts = 20;  // IK restarts per candidate
  double min_separation = 0.3;
  // Where the tool point is in a grasp: on the object's axis (`centre`, a
  // gripper closing around it) or on the surface facing the tool
  // (`surface`: a gripper without fingers that holds what it touches).
  bool surface = false;
  GraspSpec spec;  // the default of every object's ObjectModel::spec
};

// The gripper's two fingers (geometry.robot.fingers): links on the tool's
// chain frame, one on each side of the closing axis, that CollisionScene
// slides apart or together along it so that the gap between their inner
// faces is the current opening: the object's width while it is held,
// `rest_opening` (the URDF's) while travelling empty, and the object's width
// plus twice `approach_margin` (at most max_opening) on the approach and
// retreat lines of GRASP and PLACE.
struct Fingers {
  std::vector<std::size_t> bodies;  // robot body indices of the two fingers
  std::vector<int> side;            // +1 / -1: which side of the tool's closing axis
  double rest_opening = 0.0;        // the gap modelled in the URDF (m)
  double max_opening = 0.0;         // the widest gap (m): wider objects cannot be grasped
  double approach_margin = 0.01;    // gap each side of the object while approaching (m)
  // How far the fingers reach back from the tool point along the approach
  // axis (m): the deepest a top grasp can hold below an object's top.
  double reach = 0.0;
  std::vector<std::string> driving_joints;  // the joints the opening was measured on (none: max_opening given)
};

enum class Action { grasp, place };

// Pre-/post-images for one (location, object), paired by index: the GRASP
// controller started at grasp_pre[i] ends at grasp_post[i]; PLACE is the
// reverse (place pre-image i = grasp_post[i], place post-image i = grasp_pre[i]).
struct GraspImages {
  std::vector<Configuration> grasp_pre;   // gripper empty, object resting at the location
  std::vector<Configuration> grasp_post;  // object held, lifted by `lift`
  // The controller's straight tool lines, by IK every 1 cm (both ends
  // included): approach[i] from grasp_pre[i] to the grasp (fingers open,
  // object resting; PLACE retreats along it backwards), lift[i] from the
  // grasp to grasp_post[i] (object held; PLACE lowers along it).
  std::vector<std::vector<Configuration>> approach;
  std::vector<std::vector<Configuration>> lift;
  // grasp[i]: how image i holds the object (its grasp, the yaw and
  // approach direction of its candidate). A PLACE pre-image of grasp g
  // places an object held with grasp g.
  std::vector<ImageGrasp> grasp;
};

// A handoff of an object from one arm (the giver) to another (the
// receiver) at a handoff site (geometry.handoffs, docs/geometry.md "Arms"),
// paired by index: the giver holds the object at the site (giver[i], the
// object upright with its bottom at the site's point); the receiver comes
// from receiver[i] (empty, its tool pregrasp_distance back along its
// approach) along approach[i] (fingers open) to receiver_post[i], where it
// holds the object; the giver opens and retreats along retreat[i] to
// giver_post[i]. Each arm grasps at its own height (robot.arms[].grasp_shift)
// so that the two grippers do not meet; the receiver grasps from across the
// object (a box only turned by a symmetry of it: a half turn, a quarter for a
// square one; a mesh is never handed over).
struct HandoffImages {
  std::vector<Configuration> giver, giver_post, receiver, receiver_post;
  std::vector<std::vector<Configuration>> approach, retreat;
};

class World {
 public:
  std::string scenario_name;
  std::filesystem::path source;  // the scenario file
  // The files the world was read from, each once in the order read: the
  // scenario, its geometry include, each arm's URDF and SRDF (a sweep
  // record's provenance hashes them; meshes are not listed).
  std::vector<std::filesystem::path> inputs;
  // What load_world read leniently or left out of the robot description (the
  // SRDF's names that the URDF lacks, a group_state without a group, ...;
  // Srdf::warnings, docs/robots.md "SRDF"), one line each
  // ("FILE: line N: <element ...>: what; what was done"), each once, in the
  // order found. Commands print them on stderr and go on.
  std::vector<std::string> warnings;

  RobotModel robot;
  Eigen::Isometry3d base_pose = Eigen::Isometry3d::Identity();  // robot base in the world
  std::vector<std::pair<std::size_t, std::size_t>> disabled_pairs;  // robot body indices
  std::vector<bool> gripper_body;  // per robot body: not checked against the held object
  Configuration home;              // the robot's start configuration
  // Robot link cylinders checked as FCL capsules of the same radius and
  // segment length (conservative: rounded ends reach r further).
  bool capsules = false;
  std::optional<Fingers> fingers;  // none: the gripper is rigid (no opening modelled)
  // Safety padding (m): planning keeps the robot and the held object this far
  // from obstacles and resting objects (CollisionScene inflates them);
  // geometry key `padding`, LoadOptions::padding overrides it.
  double padding = 0.01;
  // How the planner checks mesh geometry (geometry key `collision`,
  // LoadOptions::collision overrides it); validate always checks exact.
  MeshCheck collision = MeshCheck::convex;

  std::vector<Obstacle> obstacles;
  std::vector<Location> locations;
  std::vector<ObjectModel> objects;
  GraspConvention grasp;
  WorldState initial;  // from the task-level `objects: [{name, at}]`

  // images[location][object]; empty for an unreachable pair.
  std::vector<std::vector<GraspImages>> images;
  // (location, object) pairs with no collision-free GRASP pre-image, in
  // (location, object) order: GRASP and PLACE of that object there are
  // impossible (the planner leaves them out of the product). Not an error
  // unless a location has no pre-image for any object.
  std::vector<std::pair<std::size_t, std::size_t>> unreachable;
  // Grasp candidates (turns of a grasp) the images were sought at: the
  // unit of their cost (bench_motion's BM_ImagesPerCandidate).
  std::size_t candidates_tried = 0;

  // Several arms (geometry.robot.arms, docs/geometry.md "Arms"). The World
  // load_world returns lists one World per arm in `arms` (robot.arms'
  // order); its own robot, home, images and the rest are the first arm's.
  // An arm's World has the arm's chain as its robot, its own home, fingers
  // and images, and `peers` (every arm's World, itself included, valid while
  // the World listing them lives: hold it, or arm_world()). Its robot bodies
  // that are another arm's moving links are `foreign`: left out of its own
  // checks, that arm is checked where it stands (WorldState::others).
  std::string arm_name;   // this arm's name; empty for a one-arm robot
  std::size_t arm_index = 0;
  std::vector<std::shared_ptr<World>> arms;
  std::vector<const World*> peers;
  std::vector<bool> foreign_body;  // per robot body; empty: none
  // This arm's grasps are this far above every object's grasp_height (m).
  double grasp_shift = 0.0;
  // Handoff sites (geometry.handoffs): scenario node names (a location or an
  // intermediate node) and the pose of a handed object's bottom there.
  std::vector<Location> handoff_sites;
  // handoffs[site][object][giver * arms + receiver]; empty where none was
  // found (also giver == receiver). Filled in the World listing the arms.
  std::vector<std::vector<std::vector<HandoffImages>>> handoffs;
  [[nodiscard]] std::optional<std::size_t> arm_index_of(const std::string& name) const;
  [[nodiscard]] std::optional<std::size_t> handoff_site(const std::string& node) const;
  [[nodiscard]] const HandoffImages* handoff(std::size_t site, std::size_t object, std::size_t giver,
                                             std::size_t receiver) const;
  // Pose of `object` held over handoff site `site`, its x axis at `yaw`.
  [[nodiscard]] Eigen::Isometry3d handoff_pose(std::size_t site, std::size_t object, double yaw) const;

  [[nodiscard]] std::optional<std::size_t> location_index(const std::string& name) const;
  [[nodiscard]] std::optional<std::size_t> object_index(const std::string& name) const;

  // Resting pose of `object` at `location`; the held object's pose in the
  // tool frame when held with grasp g (ObjectModel::grasps; 0: its first).
  [[nodiscard]] Eigen::Isometry3d resting_pose(std::size_t location, std::size_t object) const;
  [[nodiscard]] Eigen::Isometry3d held_offset(std::size_t object, std::size_t grasp = 0) const;
  // The object's extent across the closing axis in grasp g (the gap the
  // fingers close to).
  [[nodiscard]] double object_width(std::size_t object, std::size_t grasp = 0) const;
  // The finger gap: holding `object` with grasp g, or approaching it.
  [[nodiscard]] double holding_opening(std::size_t object, std::size_t grasp = 0) const;
  [[nodiscard]] double approach_opening(std::size_t object, std::size_t grasp = 0) const;
  // Whether grasp g of the object fits between the open fingers.
  [[nodiscard]] bool fits(std::size_t object, std::size_t grasp) const;
  // The side grasp point in the object's frame (on its axis, at grasp_height).
  [[nodiscard]] Eigen::Vector3d grasp_point(std::size_t object) const;
  // The first side grasp of the object (handoffs hold objects from the side), if any.
  [[nodiscard]] std::optional<std::size_t> side_grasp(std::size_t object) const;
  // The grasp of image i at (location, object).
  [[nodiscard]] std::size_t image_grasp(std::size_t location, std::size_t object, std::size_t image) const;
  // World pose to robot base frame (IK targets are in the base frame).
  [[nodiscard]] Eigen::Isometry3d to_base(const Eigen::Isometry3d& world_pose) const {
    return base_pose.inverse() * world_pose;
  }

  [[nodiscard]] const std::vector<Configuration>& pre_images(Action a, std::size_t location,
                                                             std::size_t object) const;
  [[nodiscard]] const std::vector<Configuration>& post_images(Action a, std::size_t location,
                                                              std::size_t object) const;
};

struct LoadOptions {
  bool compute_images = true;  // false: skip the IK pre-images (fast, for tools that only inspect)
  // false: a start configuration in collision is no error (scene init loads
  // drafts whose home it has yet to move clear).
  bool check_home = true;
  std::optional<double> padding;  // overrides geometry.padding (m, >= 0)
  std::optional<MeshCheck> collision;  // overrides geometry.collision
  // Folders holding ROS packages (--package-path), searched after
  // geometry.packages and before ROS_PACKAGE_PATH.
  std::vector<std::filesystem::path> package_paths;
};

// Loads the scenario file's `geometry:` (inline or `geometry: {include: F}`),
// the task-level location and object names and initial placement, and
// computes every pre-image. Throws GeometryError (one line, naming the file
// and the key or location) on any problem, including a location that no
// object can be grasped at; a (location, object) pair without a pre-image is
// recorded in World::unreachable instead.
[[nodiscard]] std::shared_ptr<const World> load_world(const std::filesystem::path& scenario_file,
                                                      const LoadOptions& options = {});
// The same for a scenario's YAML text (Scenario.from_dict in Python):
// `source` names it in messages, and relative file names (geometry
// include, URDF, meshes) are read from its folder.
[[nodiscard]] std::shared_ptr<const World> load_world_string(std::string_view yaml,
                                                             const std::filesystem::path& source,
                                                             const LoadOptions& options = {});

// Arm k's World of a several-arm `world`, sharing its ownership (peers stay valid).
[[nodiscard]] std::shared_ptr<const World> arm_world(const std::shared_ptr<const World>& world, std::size_t k);

}  // namespace ltlmp::motion
