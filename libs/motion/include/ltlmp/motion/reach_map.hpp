#pragma once
// A reachability map of the supporting surfaces (docs/viewer.md, "The
// reachability map"; `ltlmp reach --html`): where on the scene's tables a
// location would work, per arm and per grasp kind, so that a user sees
// where to put locations before planning.
//
// The supporting surfaces are the top faces of the World's box obstacles:
// a box one of whose local axes is vertical (to 1e-6) has a face pointing
// up; it is kept when the probe object fits on it (both sides at least
// twice the margin) and some grid point of it is within an arm's reach
// radius (below). Other obstacle shapes (cylinders, spheres, meshes) are
// not surfaces.
//
// Each face is sampled on a grid of `spacing` (default 0.05 m), centred on
// the face, `margin` in from its edges (default: the probe's footprint
// radius, so that the probe stands wholly on the face). Points farther
// than every arm's reach radius (plus the probe's height) from that arm's
// shoulder are left out: nothing there can be reached. When more than
// `max_points` (default 400) would remain on one face, its spacing is
// coarsened (by 5 % steps) until they fit; SupportSurface::spacing says
// what was used. A face some arm's base stands on (a floor, the table the
// arm is mounted on) is probed first at every third point along each edge;
// when none of those is reachable, the face is left out (ReachMap::skipped)
// and its other points are not checked: a floor far below the arms costs a
// ninth of its grid, not all of it.
//
// At every point, a probe object (default: the World's first object)
// resting there, turned so that its x faces away from
// geometry.grasp.approach_from (as a scene's locations usually are; along
// approach_direction when set), gets the SAME checks as the planner's
// pre-images (motion::reach: IK, joint limits, self-collision, collision
// with the padding, the approach and lift lines with exact shapes, the
// lifted post-image): the probe's grasps of each kind, side and top, are
// tried — both kinds, even where the probe's own `approach:` admits only
// one (KindReach::allowed says whether the planner would use that kind for
// it). Like the planner's images, only the probe is in the scene: the
// other objects move, so they are left out.
//
// Cost: one `ltlmp reach` record per point, arm and grasp. A reachable
// point stops at its first few pre-images (Panda, the cup, both kinds:
// 7 to 14 ms on one core); an unreachable one runs every candidate's IK
// restarts (60 to 80 ms). The Panda table's map (375 points) takes 6.8 s
// on one core, 3.8 s on two. Points are shared among `threads` threads;
// the result does not depend on how many (a point's IK seeds follow from
// its index).
#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "ltlmp/motion/reach.hpp"

namespace ltlmp::motion {

class World;

// The top face of a box obstacle.
struct SupportSurface {
  std::size_t obstacle = 0;  // index in World::obstacles
  std::string name;          // the obstacle's name
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // the face's centre (world)
  Eigen::Vector3d u = Eigen::Vector3d::UnitX(), v = Eigen::Vector3d::UnitY();  // its edges' directions (unit)
  double length_u = 0.0, length_v = 0.0;  // its full extents along u and v (m)
  double spacing = 0.0;       // the grid spacing used (m): ReachMapOptions::spacing, or coarser when capped
  std::size_t points = 0;     // its grid points (in ReachMap::points unless skipped)
  // Some arm's base stands on it (over its rectangle, not below its top):
  // a floor, or the table the arm is mounted on. Such a face is probed
  // first at `probed` points (every third along u and v); none reachable,
  // it is skipped (ReachMap::skipped) and its other points not checked.
  bool stands_on = false;
  std::size_t probed = 0;
};

// One grasp kind at one point for one arm.
struct KindReach {
  bool offered = false;    // the probe has a grasp of this kind (else: not reachable, no record)
  bool allowed = false;    // the probe's own approach: admits this kind (the planner would use it)
  bool reachable = false;  // some grasp of this kind has a pre-image
  // Not reachable: the cause of the grasp of this kind that got furthest
  // (ReachCause order; ik: the closest pose); reachable: none.
  ReachCause cause = ReachCause::none;
  ReachRecord record;  // that grasp's record (reachable: the first grasp of the kind with images)
  std::string grasp;   // that grasp's name ("side", "top-x", ...; the probe's grasps of both kinds)
  std::string text;    // describe() of the record ("table.17 cup side: ik: ...")
};

struct ArmReach {
  std::string arm;   // World::arm_name (empty for a one-arm robot)
  double yaw = 0.0;  // the probe's turn about z there for this arm (rad; away from its approach_from)
  KindReach side, top;
};

struct MapPoint {
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero();  // on the surface (world): where the probe's bottom rests
  std::size_t surface = 0;    // index in ReachMap::surfaces
  std::string name;           // "<surface>.<k>": the point's location name in the records' text
  std::vector<ArmReach> arms;  // per arm (one for a one-arm robot), World::arms order

  // Whether some arm reaches it with a grasp of that kind.
  [[nodiscard]] bool side() const;
  [[nodiscard]] bool top() const;
};

// "both", "top" (top only), "side" (side only), "neither": the colour class
// of the map's disc (docs/viewer.md).
[[nodiscard]] const char* map_class(const MapPoint& p);

struct ReachMapOptions {
  double spacing = 0.05;          // m between grid points (before capping)
  std::optional<double> margin;   // m in from each edge; default: the probe's footprint radius
  std::size_t max_points = 400;   // per surface; a denser grid is coarsened until it fits
  std::optional<std::size_t> object;  // the probe (World::objects index); default 0
  unsigned threads = 0;           // 0: std::thread::hardware_concurrency()
};

struct ReachMap {
  std::size_t object = 0;              // the probe
  std::vector<std::string> arms;       // World::arm_name per arm ({""} for one arm)
  std::vector<SupportSurface> surfaces;
  std::vector<SupportSurface> skipped;  // faces the robot stands on where no probed point is reachable
  std::vector<MapPoint> points;        // surface by surface, each row by row along u, then v
  double margin = 0.0;                 // m, as used
  double seconds = 0.0;                // wall time of the evaluation
};

// The arm's shoulder (its first joint's origin, world) and reach radius:
// the lengths of its links end to end (every chain frame's offset from the
// previous one after the first joint, the tool offset, a prismatic joint's
// travel): no tool point is farther from the shoulder.
[[nodiscard]] Eigen::Vector3d arm_shoulder(const World& arm);
[[nodiscard]] double reach_radius(const World& arm);

// The supporting surfaces by the rule above, with their grid spacing and
// points counted (each point within some arm's reach). Throws
// std::invalid_argument for a World without objects, an object index out
// of range, a spacing or margin that is not positive (margin: >= 0), or
// max_points 0.
[[nodiscard]] std::vector<SupportSurface> support_surfaces(const World& world, const ReachMapOptions& options = {});

// The map: every surface's grid points evaluated.
[[nodiscard]] ReachMap reach_map(const World& world, const ReachMapOptions& options = {});

// The same checks at any points (no surface needed; MapPoint::surface 0,
// names "p.<k>"): the probe resting with its bottom at each xyz.
[[nodiscard]] std::vector<MapPoint> reach_points(const World& world, const std::vector<Eigen::Vector3d>& xyz,
                                                 const ReachMapOptions& options = {});

}  // namespace ltlmp::motion
