// The reachability map of the supporting surfaces (reach_map.hpp): a grid
// on every box obstacle's top face, each point checked as a location with
// the planner's own pre-image checks (detail::images_at, what
// motion::reach runs) on a copy of the World whose locations are the points.
#include "ltlmp/motion/reach_map.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "ltlmp/motion/world.hpp"
#include "preimages.hpp"

namespace ltlmp::motion {

bool MapPoint::side() const {
  return std::any_of(arms.begin(), arms.end(), [](const ArmReach& a) { return a.side.reachable; });
}
bool MapPoint::top() const {
  return std::any_of(arms.begin(), arms.end(), [](const ArmReach& a) { return a.top.reachable; });
}

const char* map_class(const MapPoint& p) {
  const bool s = p.side(), t = p.top();
  if (s && t) return "both";
  if (t) return "top";
  if (s) return "side";
  return "neither";
}

Eigen::Vector3d arm_shoulder(const World& arm) {
  const auto& joints = arm.robot.joints();
  if (joints.empty()) return arm.base_pose.translation();
  return arm.base_pose * joints.front().origin.translation();
}

double reach_radius(const World& arm) {
  const auto& joints = arm.robot.joints();
  double r = arm.robot.tool_offset().translation().norm();
  for (std::size_t j = 0; j < joints.size(); ++j) {
    if (j > 0) r += joints[j].origin.translation().norm();
    if (joints[j].type == Joint::Type::prismatic)
      r += std::max(std::abs(joints[j].lower), std::abs(joints[j].upper));
  }
  return r;
}

namespace {

std::vector<const World*> arm_worlds(const World& w) {
  std::vector<const World*> out;
  if (w.arms.empty()) out.push_back(&w);
  for (const auto& a : w.arms) out.push_back(a.get());
  return out;
}

// The probe's footprint radius: how far its side reaches from its axis.
double footprint(const Shape& s) {
  switch (s.kind) {
    case Shape::Kind::box:
    case Shape::Kind::mesh:
    case Shape::Kind::points: return 0.5 * std::hypot(s.size.x(), s.size.y());
    case Shape::Kind::cylinder:
    case Shape::Kind::capsule:
    case Shape::Kind::sphere: return s.size.x();
  }
  return 0.0;
}

std::size_t probe_of(const World& w, const ReachMapOptions& o) {
  if (w.objects.empty()) throw std::invalid_argument("reach map: the world has no object to probe with");
  const std::size_t p = o.object.value_or(0);
  if (p >= w.objects.size())
    throw std::invalid_argument("reach map: object " + std::to_string(p) + " out of range (" +
                                std::to_string(w.objects.size()) + " objects)");
  if (!(o.spacing > 0) || !std::isfinite(o.spacing)) throw std::invalid_argument("reach map: spacing must be positive");
  if (o.margin && (!(*o.margin >= 0) || !std::isfinite(*o.margin)))
    throw std::invalid_argument("reach map: margin must be >= 0");
  if (o.max_points == 0) throw std::invalid_argument("reach map: max_points must be positive");
  return p;
}

struct Reach {
  Eigen::Vector3d shoulder;
  double radius;
};

// Within some arm's reach (radius plus the probe's height: the tool point
// of a grasp is at most that high above the surface).
bool within(const std::vector<Reach>& reach, const Eigen::Vector3d& p, double height) {
  return std::any_of(reach.begin(), reach.end(),
                     [&](const Reach& r) { return (p - r.shoulder).norm() <= r.radius + height; });
}

// A grid point: where, and its column and row.
struct GridPoint {
  Eigen::Vector3d xyz;
  std::size_t i = 0, j = 0;
};

// The face's grid at `spacing`: points along u, then v, centred on the face.
std::vector<GridPoint> grid(const SupportSurface& s, double spacing, double margin) {
  std::vector<GridPoint> out;
  const double fu = s.length_u - 2.0 * margin, fv = s.length_v - 2.0 * margin;
  if (fu < -1e-12 || fv < -1e-12) return out;
  const auto nu = static_cast<std::size_t>(std::floor(std::max(0.0, fu) / spacing + 1e-9)) + 1;
  const auto nv = static_cast<std::size_t>(std::floor(std::max(0.0, fv) / spacing + 1e-9)) + 1;
  for (std::size_t j = 0; j < nv; ++j)
    for (std::size_t i = 0; i < nu; ++i) {
      const double a = (static_cast<double>(i) - 0.5 * static_cast<double>(nu - 1)) * spacing;
      const double b = (static_cast<double>(j) - 0.5 * static_cast<double>(nv - 1)) * spacing;
      out.push_back({s.centre + a * s.u + b * s.v, i, j});
    }
  return out;
}

struct Surfaces {
  std::vector<SupportSurface> surfaces;
  std::vector<std::vector<GridPoint>> points;  // per surface
  double margin = 0.0;
};

// Whether some arm's base stands on the face: above its rectangle, not below it.
bool stands_on(const World& w, const SupportSurface& s) {
  for (const World* a : arm_worlds(w)) {
    const Eigen::Vector3d d = a->base_pose.translation() - s.centre;
    if (std::abs(d.dot(s.u)) <= 0.5 * s.length_u + 1e-9 && std::abs(d.dot(s.v)) <= 0.5 * s.length_v + 1e-9 &&
        a->base_pose.translation().z() >= s.centre.z() - 0.01)
      return true;
  }
  return false;
}

Surfaces find_surfaces(const World& w, const ReachMapOptions& o) {
  const std::size_t probe = probe_of(w, o);
  const Shape& shape = w.objects[probe].shape;
  Surfaces out;
  out.margin = o.margin.value_or(footprint(shape));
  const double height = shape.height();
  std::vector<Reach> reach;
  for (const World* a : arm_worlds(w)) reach.push_back({arm_shoulder(*a), reach_radius(*a)});
  for (std::size_t k = 0; k < w.obstacles.size(); ++k) {
    const Obstacle& ob = w.obstacles[k];
    if (ob.shape.kind != Shape::Kind::box) continue;
    const Eigen::Matrix3d R = ob.shape.pose.linear();
    for (int up = 0; up < 3; ++up) {
      const double c = R(2, up);
      if (std::abs(c) < 1.0 - 1e-6) continue;
      const int i = up == 0 ? 1 : 0, j = up == 2 ? 1 : 2;
      SupportSurface s;
      s.obstacle = k;
      s.name = ob.name;
      s.centre = ob.shape.pose.translation() + (c > 0 ? 1.0 : -1.0) * 0.5 * ob.shape.size[up] * R.col(up);
      s.u = R.col(i);
      s.v = R.col(j);
      s.length_u = ob.shape.size[i];
      s.length_v = ob.shape.size[j];
      // The spacing: as asked, coarsened until the points in reach fit the cap.
      double spacing = o.spacing;
      std::vector<GridPoint> kept;
      for (int tries = 0; tries < 400; ++tries) {
        kept.clear();
        for (const auto& p : grid(s, spacing, out.margin))
          if (within(reach, p.xyz, height)) kept.push_back(p);
        if (kept.size() <= o.max_points) break;
        spacing *= 1.05;
      }
      if (kept.empty()) break;  // the probe does not fit on it, or no arm reaches it
      s.spacing = spacing;
      s.points = kept.size();
      s.stands_on = stands_on(w, s);
      out.surfaces.push_back(std::move(s));
      out.points.push_back(std::move(kept));
      break;
    }
  }
  return out;
}

// Whether record r got further than `best` (the ReachCause order; among IK
// failures, the closer pose).
bool further(const ReachRecord& r, const ReachRecord& best) {
  if (r.cause != best.cause) return static_cast<int>(r.cause) > static_cast<int>(best.cause);
  return r.cause == ReachCause::ik && r.position_error < best.position_error;
}

double yaw_at(const World& w, const Eigen::Vector3d& p) {
  if (w.grasp.approach_direction) return std::atan2(w.grasp.approach_direction->y(), w.grasp.approach_direction->x());
  const Eigen::Vector2d ray = p.head<2>() - w.grasp.approach_from;
  return ray.norm() < 1e-9 ? 0.0 : std::atan2(ray.y(), ray.x());
}

// Points evaluated for every arm into points[k].arms: each arm's World with
// every point as a location (a point's IK seeds follow from its index
// alone: the same answer whichever points are evaluated together, on
// however many threads).
class Evaluator {
 public:
  Evaluator(const World& world, std::size_t probe, std::vector<MapPoint>& points, unsigned threads)
      : probe_(probe), points_(points) {
    threads_ = threads ? threads : std::max(1u, std::thread::hardware_concurrency());
    for (const World* arm : arm_worlds(world)) arms_.push_back({arm, probe_world(*arm)});
    for (auto& p : points_) p.arms.assign(arms_.size(), ArmReach{});
  }
  void run(const std::vector<std::size_t>& which);

 private:
  struct Arm {
    const World* source;
    World w;
  };
  World probe_world(const World& arm) const;
  std::size_t probe_;
  std::vector<MapPoint>& points_;
  unsigned threads_ = 1;
  std::vector<Arm> arms_;
};

World Evaluator::probe_world(const World& arm) const {
  // The arm's World with the points as its locations and the probe's
  // grasps of both kinds.
  World w = arm;
  w.locations.clear();
  for (const auto& p : points_) {
    Location l;
    l.name = p.name;
    l.pose = Eigen::Translation3d(p.xyz) * Eigen::AngleAxisd(yaw_at(arm, p.xyz), Eigen::Vector3d::UnitZ());
    w.locations.push_back(std::move(l));
  }
  w.images.assign(points_.size(), std::vector<GraspImages>(w.objects.size()));
  w.unreachable.clear();
  w.initial = WorldState{};
  w.initial.placement.assign(w.objects.size(), WorldState::nowhere);
  w.objects[probe_].spec.approach = Approach::any;
  w.objects[probe_].grasps = object_grasps(w, probe_);
  return w;
}

void Evaluator::run(const std::vector<std::size_t>& which) {
  const std::size_t n = which.size();
  if (n == 0) return;
  const std::size_t probe = probe_;
  const auto t = static_cast<unsigned>(std::min<std::size_t>(threads_, n));
  for (std::size_t ai = 0; ai < arms_.size(); ++ai) {
    const World* arm = arms_[ai].source;
    const World& w = arms_[ai].w;
    const Approach own = arm->objects[probe].spec.approach;
    std::vector<std::vector<ReachRecord>> records(n);
    std::atomic<std::size_t> next{0};
    std::exception_ptr error;
    std::mutex error_mutex;
    auto work = [&] {
      try {
        detail::ImageScenes scenes(w);
        GraspImages scratch;
        for (std::size_t k = next++; k < n; k = next++)
          detail::images_at(w, scenes, which[k], probe, scratch, &records[k]);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
        next = n;
      }
    };
    std::vector<std::thread> pool;
    for (unsigned k = 1; k < t; ++k) pool.emplace_back(work);
    work();
    for (auto& th : pool) th.join();
    if (error) std::rethrow_exception(error);

    for (std::size_t m = 0; m < n; ++m) {
      const std::size_t l = which[m];
      ArmReach a;
      a.arm = arm->arm_name;
      a.yaw = yaw_at(*arm, points_[l].xyz);
      a.side.allowed = own != Approach::top;
      a.top.allowed = own != Approach::side;
      for (const auto& r : records[m]) {
        KindReach& k = w.objects[probe].grasps.at(r.grasp).kind == GraspKind::side ? a.side : a.top;
        if (k.reachable) continue;
        if (r.cause == ReachCause::none) {
          k.reachable = true;
          k.record = r;
        } else if (!k.offered || further(r, k.record)) {
          k.record = r;
        }
        k.offered = true;
      }
      for (KindReach* k : {&a.side, &a.top}) {
        k->cause = k->reachable || !k->offered ? ReachCause::none : k->record.cause;
        if (!k->offered) continue;
        k->grasp = w.objects[probe].grasps.at(k->record.grasp).name;
        k->text = describe(w, k->record);
      }
      points_[l].arms[ai] = std::move(a);
    }
  }
}

}  // namespace

std::vector<SupportSurface> support_surfaces(const World& world, const ReachMapOptions& options) {
  return find_surfaces(world, options).surfaces;
}

ReachMap reach_map(const World& world, const ReachMapOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  Surfaces found = find_surfaces(world, options);
  ReachMap map;
  map.object = options.object.value_or(0);
  for (const World* a : arm_worlds(world)) map.arms.push_back(a->arm_name);
  map.margin = found.margin;
  std::vector<MapPoint> points;
  std::vector<std::size_t> first;  // per surface: its first point
  for (std::size_t s = 0; s < found.surfaces.size(); ++s) {
    first.push_back(points.size());
    for (std::size_t k = 0; k < found.points[s].size(); ++k) {
      MapPoint p;
      p.xyz = found.points[s][k].xyz;
      p.surface = s;
      p.name = found.surfaces[s].name + "." + std::to_string(k);
      points.push_back(std::move(p));
    }
  }
  first.push_back(points.size());
  Evaluator eval(world, map.object, points, options.threads);
  // A face the robot stands on (a floor, or the table it is mounted on):
  // every third point along u and v first; none reachable, the face is
  // left out (ReachMap::skipped) and its other points are not checked.
  std::vector<bool> done(points.size(), false), keep(found.surfaces.size(), true);
  std::vector<std::size_t> probe;
  for (std::size_t s = 0; s < found.surfaces.size(); ++s) {
    if (!found.surfaces[s].stands_on) continue;
    std::vector<std::size_t> some;
    for (std::size_t k = first[s]; k < first[s + 1]; ++k) {
      const GridPoint& g = found.points[s][k - first[s]];
      if (g.i % 3 == 1 && g.j % 3 == 1) some.push_back(k);
    }
    if (some.empty())
      for (std::size_t k = first[s]; k < first[s + 1]; ++k) some.push_back(k);
    found.surfaces[s].probed = some.size();
    probe.insert(probe.end(), some.begin(), some.end());
  }
  eval.run(probe);
  for (std::size_t k : probe) done[k] = true;
  for (std::size_t s = 0; s < found.surfaces.size(); ++s) {
    if (!found.surfaces[s].stands_on) continue;
    bool any = false;
    for (std::size_t k = first[s]; k < first[s + 1] && !any; ++k)
      any = done[k] && (points[k].side() || points[k].top());
    keep[s] = any;
  }
  std::vector<std::size_t> rest;
  for (std::size_t k = 0; k < points.size(); ++k)
    if (!done[k] && keep[points[k].surface]) rest.push_back(k);
  eval.run(rest);
  // The map: the faces kept, renumbered, with their points.
  std::vector<std::size_t> renumber(found.surfaces.size(), 0);
  for (std::size_t s = 0; s < found.surfaces.size(); ++s) {
    if (!keep[s]) {
      map.skipped.push_back(found.surfaces[s]);
      continue;
    }
    renumber[s] = map.surfaces.size();
    map.surfaces.push_back(found.surfaces[s]);
  }
  for (auto& p : points) {
    if (!keep[p.surface]) continue;
    p.surface = renumber[p.surface];
    map.points.push_back(std::move(p));
  }
  map.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return map;
}

std::vector<MapPoint> reach_points(const World& world, const std::vector<Eigen::Vector3d>& xyz,
                                   const ReachMapOptions& options) {
  const std::size_t probe = probe_of(world, options);
  std::vector<MapPoint> points(xyz.size());
  for (std::size_t k = 0; k < xyz.size(); ++k) {
    points[k].xyz = xyz[k];
    points[k].name = "p." + std::to_string(k);
  }
  std::vector<std::size_t> all(points.size());
  for (std::size_t k = 0; k < all.size(); ++k) all[k] = k;
  Evaluator(world, probe, points, options.threads).run(all);
  return points;
}

}  // namespace ltlmp::motion
