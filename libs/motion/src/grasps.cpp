#include "ltlmp/motion/grasps.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "ltlmp/motion/mesh.hpp"
#include "ltlmp/motion/point_cloud.hpp"
#include "ltlmp/motion/world.hpp"

namespace ltlmp::motion {

const char* to_string(GraspKind kind) { return kind == GraspKind::top ? "top" : "side"; }

const char* to_string(Approach a) {
  switch (a) {
    case Approach::side: return "side";
    case Approach::top: return "top";
    case Approach::any: return "any";
  }
  return "?";
}

Eigen::Isometry3d candidate_pose(const GraspCandidate& c, double back, double up) {
  Eigen::Isometry3d t = c.tool;
  t.pretranslate(-back * c.approach + up * Eigen::Vector3d::UnitZ());
  return t;
}

namespace {

constexpr double kPi = std::numbers::pi;

double wrap(double a) { return std::remainder(a, 2.0 * kPi); }
double angle_between(double a, double b) { return std::abs(wrap(a - b)); }

// How far the shape reaches along unit direction d (object frame) from the
// object frame's origin: the support function of the shape.
double support(const Shape& s, const Eigen::Vector3d& d) {
  const Eigen::Matrix3d& r = s.pose.linear();
  const double at = s.pose.translation().dot(d);
  switch (s.kind) {
    case Shape::Kind::box: {
      double h = 0.0;
      for (int i = 0; i < 3; ++i) h += std::abs(r.col(i).dot(d)) * 0.5 * s.size[i];
      return at + h;
    }
    case Shape::Kind::cylinder:
    case Shape::Kind::capsule: {
      const double along = std::abs(r.col(2).dot(d));
      double h = along * 0.5 * s.size.y() + s.size.x() * std::sqrt(std::max(0.0, 1.0 - along * along));
      if (s.kind == Shape::Kind::capsule) h += along * s.size.x();
      return at + h;
    }
    case Shape::Kind::sphere: return at + s.size.x();
    case Shape::Kind::points: {
      // Its voxels' bounding box (an obstacle's: objects are never clouds).
      const Eigen::AlignedBox3d& b = s.cloud->bounds;
      double h = (s.pose * b.center()).dot(d);
      for (int i = 0; i < 3; ++i) h += std::abs(r.col(i).dot(d)) * 0.5 * b.sizes()[i];
      return h;
    }
    case Shape::Kind::mesh: {
      double best = -std::numeric_limits<double>::infinity();
      const auto& vs = s.mesh->hull_vertices.empty() ? s.mesh->vertices : s.mesh->hull_vertices;
      for (const auto& v : vs) best = std::max(best, (s.pose * v).dot(d));
      return best;
    }
  }
  return 0.0;
}

double extent(const Shape& s, const Eigen::Vector3d& d) { return support(s, d) + support(s, -d); }

// The rotation taking the tool's axes (approach a, closing c, a x c) onto
// the object-frame directions A, C, A x C: the object's frame in the tool
// frame is its transpose.
Eigen::Matrix3d object_from_tool(const GraspConvention& g, const Eigen::Vector3d& A, const Eigen::Vector3d& C) {
  const Eigen::Vector3d a = Eigen::Vector3d::Unit(g.approach_axis), c = Eigen::Vector3d::Unit(g.closing_axis);
  Eigen::Matrix3d tool, obj;
  tool.col(0) = a;
  tool.col(1) = c;
  tool.col(2) = a.cross(c);
  obj.col(0) = A;
  obj.col(1) = C;
  obj.col(2) = A.cross(C);
  return obj * tool.transpose();
}

// A mesh's horizontal principal axes (of its hull's vertices, the object
// frame): u the major one (its x component >= 0), v = z x u.
std::pair<Eigen::Vector3d, Eigen::Vector3d> principal_axes(const Shape& s) {
  const auto& vs = s.mesh->hull_vertices.empty() ? s.mesh->vertices : s.mesh->hull_vertices;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& v : vs) mean += (s.pose * v).head<2>();
  mean /= std::max<double>(1.0, static_cast<double>(vs.size()));
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (const auto& v : vs) {
    const Eigen::Vector2d p = (s.pose * v).head<2>() - mean;
    cov += p * p.transpose();
  }
  Eigen::Vector3d u = Eigen::Vector3d::UnitX();
  // A round footprint (equal eigenvalues) keeps the frame's own x.
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(cov);
  if (es.info() == Eigen::Success && es.eigenvalues()(1) > 1.0001 * es.eigenvalues()(0)) {
    const Eigen::Vector2d e = es.eigenvectors().col(1);
    u = Eigen::Vector3d(e.x(), e.y(), 0.0).normalized();
  }
  if (u.x() < -1e-9 || (std::abs(u.x()) <= 1e-9 && u.y() < 0.0)) u = -u;
  return {u, Eigen::Vector3d::UnitZ().cross(u)};
}

}  // namespace

std::vector<Grasp> object_grasps(const World& w, std::size_t o) {
  const ObjectModel& m = w.objects.at(o);
  const Shape& s = m.shape;
  const GraspConvention& g = w.grasp;
  const double h = s.height();
  const bool side_ok = m.spec.approach != Approach::top, top_ok = m.spec.approach != Approach::side;
  constexpr double kGap = 0.001;  // a surface grasp's tool point this far off the surface
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();

  auto make = [&](std::string name, GraspKind kind, const Eigen::Vector3d& A, const Eigen::Vector3d& C,
                  std::vector<double> turns) {
    Grasp gr;
    gr.name = std::move(name);
    gr.kind = kind;
    gr.approach = A;
    gr.closing = C;
    gr.turns = std::move(turns);
    gr.width = extent(s, C);
    Eigen::Vector3d p;
    if (kind == GraspKind::side) {
      p = w.grasp_point(o);
      if (g.surface) p -= (support(s, -A) + kGap) * A;
    } else if (g.surface) {
      p = Eigen::Vector3d(0.0, 0.0, support(s, z) + kGap);
    } else {
      double depth = 0.5 * h;
      if (m.spec.top_depth) depth = std::min(*m.spec.top_depth, h);
      else if (w.fingers && w.fingers->reach > 0.02) depth = std::min(0.5 * h, w.fingers->reach - 0.01);
      else if (w.fingers) depth = std::min(0.5 * h, 0.01);
      p = Eigen::Vector3d(0.0, 0.0, support(s, z) - depth);
    }
    const Eigen::Matrix3d r = object_from_tool(g, A, C);  // tool in the object frame: (r, p)
    gr.held.linear() = r.transpose();
    gr.held.translation() = -(r.transpose() * p);
    return gr;
  };

  std::vector<Grasp> out;
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY();
  switch (s.kind) {
    case Shape::Kind::box: {
      const bool square = std::abs(s.size.x() - s.size.y()) < 1e-9;
      const std::vector<double> turns =
          square ? std::vector<double>{0.0, 0.5 * kPi, kPi, -0.5 * kPi} : std::vector<double>{0.0, kPi};
      if (side_ok) {
        out.push_back(make("side", GraspKind::side, x, z.cross(x), turns));
        if (!square) out.push_back(make("side-y", GraspKind::side, y, z.cross(y), turns));
      }
      if (top_ok) {
        out.push_back(make("top", GraspKind::top, -z, y, turns));
        if (!square) out.push_back(make("top-x", GraspKind::top, -z, x, turns));
      }
      break;
    }
    case Shape::Kind::cylinder:
    case Shape::Kind::capsule:
    case Shape::Kind::sphere:
      if (side_ok) out.push_back(make("side", GraspKind::side, x, z.cross(x), {}));
      if (top_ok) out.push_back(make("top", GraspKind::top, -z, y, {}));
      break;
    case Shape::Kind::points: break;  // an obstacle only: never grasped
    case Shape::Kind::mesh: {
      // No symmetry is known: the object is never turned, and each
      // direction along a principal axis is its own grasp.
      const auto [u, v] = principal_axes(s);
      if (side_ok)
        for (const auto& [name, A] : {std::pair{"side+u", u}, {"side-u", Eigen::Vector3d(-u)}, {"side+v", v},
                                      {"side-v", Eigen::Vector3d(-v)}})
          out.push_back(make(name, GraspKind::side, A, z.cross(A), {0.0}));
      if (top_ok)
        for (const auto& [name, C] : {std::pair{"top+u", u}, {"top-u", Eigen::Vector3d(-u)}, {"top+v", v},
                                      {"top-v", Eigen::Vector3d(-v)}})
          out.push_back(make(name, GraspKind::top, -z, C, {0.0}));
      break;
    }
  }
  return out;
}

std::vector<GraspCandidate> grasp_candidates(const World& w, std::size_t l, std::size_t o) {
  const ObjectModel& m = w.objects.at(o);
  const Eigen::Isometry3d rest = w.resting_pose(l, o);
  const Eigen::Vector3d centre = rest.translation();
  Eigen::Vector2d ray = w.grasp.approach_direction ? *w.grasp.approach_direction
                                                   : Eigen::Vector2d(centre.head<2>() - w.grasp.approach_from);
  if (ray.norm() < 1e-9) ray = Eigen::Vector2d::UnitX();
  const double nominal = std::atan2(ray.y(), ray.x());
  const Eigen::Matrix3d& rl = rest.linear();
  const double loc_yaw = std::atan2(rl(1, 0), rl(0, 0));
  auto yaw_of = [](const Eigen::Vector3d& v) { return std::atan2(v.y(), v.x()); };

  std::vector<GraspCandidate> out;
  for (std::size_t gi = 0; gi < m.grasps.size(); ++gi) {
    const Grasp& gr = m.grasps[gi];
    const bool side = gr.kind == GraspKind::side;
    // The horizontal direction that should point along the ray: a side
    // grasp's approach, a top grasp's tool axis across its closing axis.
    const Eigen::Vector3d lead = side ? gr.approach : gr.approach.cross(gr.closing);
    auto candidate = [&](double turn) {
      GraspCandidate c;
      c.grasp = gi;
      c.turn = wrap(turn);
      const Eigen::Isometry3d obj = rest * Eigen::AngleAxisd(c.turn, Eigen::Vector3d::UnitZ());
      c.tool = obj * gr.held.inverse();
      c.approach = (obj.linear() * gr.approach).normalized();
      c.yaw = yaw_of(obj.linear() * (side ? gr.approach : gr.closing));
      return c;
    };
    auto lead_yaw = [&](double turn) { return loc_yaw + turn + yaw_of(lead); };
    std::vector<double> turns;
    if (gr.turns.empty()) {
      // Any turn: from the one that points `lead` along the ray, outwards.
      const double t0 = nominal - loc_yaw - yaw_of(lead);
      if (side && !m.spec.side_offsets.empty()) {
        for (double d : m.spec.side_offsets) turns.push_back(t0 + d);
      } else {
        const double step = side ? m.spec.side_step : m.spec.top_step;
        turns.push_back(t0);
        for (int k = 1;; ++k) {
          const double d = k * step;
          if (d < kPi - 1e-9) {
            turns.push_back(t0 + d);
            turns.push_back(t0 - d);
          } else {
            if (std::abs(d - kPi) < 1e-9) turns.push_back(t0 + kPi);
            break;
          }
        }
      }
    } else if (side && !m.spec.side_offsets.empty()) {
      // The earlier convention: for each offset, the symmetry turn whose
      // approach is nearest it (several offsets may pick the same one).
      for (double d : m.spec.side_offsets) {
        const auto best = std::min_element(gr.turns.begin(), gr.turns.end(), [&](double a, double b) {
          return angle_between(lead_yaw(a), nominal + d) < angle_between(lead_yaw(b), nominal + d);
        });
        if (std::none_of(turns.begin(), turns.end(), [&](double t) { return angle_between(t, *best) < 1e-9; }))
          turns.push_back(*best);
      }
    } else {
      turns = gr.turns;
      std::stable_sort(turns.begin(), turns.end(), [&](double a, double b) {
        return angle_between(lead_yaw(a), nominal) < angle_between(lead_yaw(b), nominal) - 1e-12;
      });
    }
    for (double t : turns) out.push_back(candidate(t));
  }
  return out;
}

}  // namespace ltlmp::motion
