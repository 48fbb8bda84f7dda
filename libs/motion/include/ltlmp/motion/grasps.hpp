#pragma once
// Grasps: every way the gripper can hold an object (docs/geometry.md,
// "Grasps"), as MoveIt Task Constructor's GenerateGraspPose offers them —
// side grasps about the object's axis, top grasps from straight above, and
// for a mesh grasps along the principal axes of its hull.
//
// A *grasp* here is a class of grasps that hold the object the same way: its
// pose in the tool frame while held. Candidates that differ only by a
// symmetry of the object (a cylinder turned about its axis, a box by a half
// turn, a square box by a quarter) are one grasp, tried at several turns. A
// PLACE must use a pre-image of the grasp that holds the object — then the
// object comes to rest exactly as the location's resting pose says, up to its
// symmetry — so the planner carries the held grasp from GRASP to PLACE
// (WorldState::held_grasp), and the images of a (location, object) record
// their grasp (GraspImages::grasp).
#include <Eigen/Geometry>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace ltlmp::motion {

class World;

enum class GraspKind { side, top };
[[nodiscard]] const char* to_string(GraspKind kind);

// Which kinds of grasp an object may be held with (geometry key `approach`).
enum class Approach { side, top, any };
[[nodiscard]] const char* to_string(Approach a);

// The candidates to try, per object (geometry.objects.O.grasps) over a
// default (geometry.grasp.grasps).
struct GraspSpec {
  Approach approach = Approach::any;
  double side_step = 0.2617993877991494;  // rad between side candidates of a cylinder or sphere (15 deg)
  double top_step = 1.5707963267948966;   // rad between top candidates of a cylinder or sphere (90 deg)
  // How far below the object's top the tool point is in a top grasp (m);
  // none: the fingers' reach (Fingers::reach) less 1 cm, at most half the
  // object's height.
  std::optional<double> top_depth;
  // geometry.grasp.yaw_offsets_deg (the earlier key): side candidates at
  // these offsets from the nominal direction, in this order, instead of
  // every side_step.
  std::vector<double> side_offsets;
};

// One way of holding an object.
struct Grasp {
  std::string name;  // "side", "side-y", "top", "top-x"; a mesh's "side+u", "side-v", "top-u", ...
  GraspKind kind = GraspKind::side;
  Eigen::Isometry3d held = Eigen::Isometry3d::Identity();  // the object's frame in the tool frame
  double width = 0.0;  // the object's extent across the closing axis: the gap the fingers close to (m)
  Eigen::Vector3d approach = Eigen::Vector3d::UnitX();  // the tool's approach axis, in the object's frame
  Eigen::Vector3d closing = Eigen::Vector3d::UnitY();   // the tool's closing axis, in the object's frame
  // Turns about the object's z that are symmetries of it (radians); empty:
  // every turn is (a cylinder, a sphere), tried at the spec's step.
  std::vector<double> turns;
};

// A grasp of one object at one location to try: grasp `grasp` with the
// object turned by `turn` (a symmetry of it).
struct GraspCandidate {
  std::size_t grasp = 0;  // index in ObjectModel::grasps
  double turn = 0.0;
  // World yaw of the approach direction (side) or of the closing axis (top).
  double yaw = 0.0;
  Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();  // tool pose (world) at the grasp
  Eigen::Vector3d approach = Eigen::Vector3d::UnitX();      // unit, world: the way the tool moves to grasp
};

// What an image records of its grasp (plan files, validate, the viewer).
struct ImageGrasp {
  std::size_t grasp = 0;  // index in ObjectModel::grasps
  double yaw = 0.0;
  Eigen::Vector3d approach = Eigen::Vector3d::Zero();
};

// The tool pose of candidate c moved `back` along its approach (away from
// the object) and `up` along the world's z.
[[nodiscard]] Eigen::Isometry3d candidate_pose(const GraspCandidate& c, double back, double up);

// The grasps of object o in World w (its shape, the grasp convention, the
// fingers, the arm's grasp_shift and the object's spec): side grasps first,
// then top grasps, those of kinds the spec's `approach` excludes left out.
// Grasps wider than the fingers open are kept (compute_images skips them,
// and `ltlmp reach` says why).
[[nodiscard]] std::vector<Grasp> object_grasps(const World& w, std::size_t o);

// Every candidate of object o at location l, grasp by grasp in
// ObjectModel::grasps order, each grasp's turns nearest the nominal
// direction first (side: the approach away from geometry.grasp.approach_from,
// or along approach_direction; top: the closing axis across that ray).
[[nodiscard]] std::vector<GraspCandidate> grasp_candidates(const World& w, std::size_t l, std::size_t o);

}  // namespace ltlmp::motion
