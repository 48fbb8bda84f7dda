// Conservative sphere sets (spheres.hpp): pieces split best-first at the
// middle of their longest extent, each covered by a sphere that holds every
// point the piece is the hull of.
#include "ltlmp/motion/spheres.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <queue>
#include <stdexcept>
#include <utility>

#include "ltlmp/motion/mesh.hpp"

namespace ltlmp::motion {
namespace {

using Points = std::vector<Eigen::Vector3d>;
using Polygon = std::vector<Eigen::Vector3d>;  // convex, in order

// A piece of a shape: a convex solid (the hull of `points`) or a set of
// convex polygons (a mesh's triangles, clipped), whose vertices are `points`.
struct Piece {
  bool solid = true;
  Points points;
  std::vector<Polygon> polygons;  // surface pieces only
  Sphere sphere;
  double overshoot = 0;
  // A solid's piece: the whole solid's points (its hull is the whole). What
  // a sphere reaches beyond the whole is its overshoot; what it reaches into
  // the neighbouring pieces is inside the shape and costs nothing.
  const Points* whole = nullptr;
  const std::vector<double>* whole_support = nullptr;  // its support in directions()
};

// 256 directions spread over the unit sphere (a Fibonacci lattice).
const std::vector<Eigen::Vector3d>& directions() {
  static const std::vector<Eigen::Vector3d> dirs = [] {
    constexpr int n = 256;
    std::vector<Eigen::Vector3d> d;
    const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
    for (int i = 0; i < n; ++i) {
      const double z = 1.0 - (2.0 * i + 1.0) / n;
      const double r = std::sqrt(1.0 - z * z);
      d.emplace_back(r * std::cos(golden * i), r * std::sin(golden * i), z);
    }
    return d;
  }();
  return dirs;
}

double farthest(const Points& ps, const Eigen::Vector3d& c) {
  double r = 0;
  for (const auto& p : ps) r = std::max(r, (p - c).norm());
  return r;
}

// A sphere holding every point: Ritter's, or the bounding box's centre with
// the farthest point, whichever is smaller; the radius is measured last, so
// containment does not rest on the updates' rounding.
Sphere bounding_sphere(const Points& ps) {
  Eigen::AlignedBox3d box;
  for (const auto& p : ps) box.extend(p);
  Sphere best{box.center(), farthest(ps, box.center())};
  auto far_from = [&](const Eigen::Vector3d& x) {
    std::size_t k = 0;
    for (std::size_t i = 1; i < ps.size(); ++i)
      if ((ps[i] - x).squaredNorm() > (ps[k] - x).squaredNorm()) k = i;
    return ps[k];
  };
  const Eigen::Vector3d y = far_from(ps.front());
  const Eigen::Vector3d z = far_from(y);
  Eigen::Vector3d c = (y + z) / 2;
  double r = (y - z).norm() / 2;
  for (const auto& p : ps) {
    const double d = (p - c).norm();
    if (d > r) {
      const double nr = (r + d) / 2;
      c += (d - nr) / d * (p - c);
      r = nr;
    }
  }
  const double rr = farthest(ps, c);
  if (rr < best.radius) best = {c, rr};
  return best;
}

// A pattern search: x moved by +-step along each axis while f falls, the
// step halved down to min_step; `project` puts a trial point back where x
// lives (a direction on the unit sphere). Returns f at the x it leaves.
template <class F, class P>
double descend(Eigen::Vector3d& x, F&& f, double step, double min_step, P&& project) {
  double best = f(x);
  for (; step > min_step; step /= 2) {
    bool moved = true;
    while (moved) {
      moved = false;
      for (int axis = 0; axis < 3; ++axis)
        for (double sign : {-1.0, 1.0}) {
          Eigen::Vector3d y = x;
          y[axis] += sign * step;
          project(y);
          if (const double fy = f(y); fy < best) best = fy, x = y, moved = true;
        }
    }
  }
  return best;
}

// max over directions u of (c.u + r) - max_p p.u: the Hausdorff distance from
// the sphere to the points' convex hull (the support functions' largest
// difference), sampled over 256 directions and refined around the best by
// hill-climbing (a box's worst direction is an axis, which no lattice point
// is).
// The points' support in each of directions().
std::vector<double> support(const Points& ps) {
  const auto& dirs = directions();
  std::vector<double> h(dirs.size(), -std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < dirs.size(); ++i)
    for (const auto& p : ps) h[i] = std::max(h[i], p.dot(dirs[i]));
  return h;
}

double overshoot_of(const Sphere& s, const Points& ps, const std::vector<double>& h_lattice) {
  auto gap = [&](const Eigen::Vector3d& u) {
    double h = -std::numeric_limits<double>::infinity();
    for (const auto& p : ps) h = std::max(h, p.dot(u));
    return s.center.dot(u) + s.radius - h;
  };
  // Climb from the four best lattice directions (a piece off its
  // enclosing sphere's centre has several local maxima).
  const auto& dirs = directions();
  std::vector<std::pair<double, Eigen::Vector3d>> starts;
  starts.reserve(dirs.size());
  for (std::size_t i = 0; i < dirs.size(); ++i)
    starts.emplace_back(s.center.dot(dirs[i]) + s.radius - h_lattice[i], dirs[i]);
  std::partial_sort(starts.begin(), starts.begin() + 4, starts.end(),
                    [](const auto& a, const auto& b) { return a.first > b.first; });
  double worst = 0;
  for (std::size_t k = 0; k < 4; ++k) {
    Eigen::Vector3d u = starts[k].second;
    worst = std::max(worst, -descend(
                                u, [&](const Eigen::Vector3d& v) { return -gap(v); }, 0.1, 1e-3,
                                [](Eigen::Vector3d& v) { v.normalize(); }));
  }
  return worst;
}

// The centre that overshoots least: the smallest enclosing sphere is centred
// on a piece's middle, so a piece at the surface (a wedge of the hull) bulges
// out by about half its thickness; a centre moved inwards, with the radius
// that still holds every point, bulges less. Overshoot at c is R(c) +
// max_u (c.u - h(u)), h the piece's support in the sampled directions; a
// pattern search from the enclosing sphere's centre.
// The bulge is measured against `outer` (the whole solid for a solid's
// piece, the piece itself for a surface piece): a centre deep inside a long
// link covers a thin slab of it with little beyond its surface.
Sphere least_overshoot(const Points& ps, const std::vector<double>& h, Sphere start) {
  const auto& dirs = directions();
  auto cost = [&](const Eigen::Vector3d& c) {
    double bulge = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < dirs.size(); ++i) bulge = std::max(bulge, c.dot(dirs[i]) - h[i]);
    return farthest(ps, c) + bulge;
  };
  Eigen::Vector3d c = start.center;
  descend(c, cost, std::max(start.radius / 2, 1e-6), 1e-4, [](Eigen::Vector3d&) {});
  return {c, farthest(ps, c)};
}

void finish(Piece& p) {
  const bool in_whole = p.solid && p.whole && p.whole_support;
  const Points& outer = in_whole ? *p.whole : p.points;
  std::vector<double> own;
  if (!in_whole) own = support(p.points);
  const std::vector<double>& h = in_whole ? *p.whole_support : own;
  p.sphere = least_overshoot(p.points, h, bounding_sphere(p.points));
  p.overshoot = std::max(0.0, overshoot_of(p.sphere, outer, h));
}

// The crossing of segment a-b (a[axis] < m < b[axis] or the reverse) with x[axis] = m.
Eigen::Vector3d crossing(const Eigen::Vector3d& a, const Eigen::Vector3d& b, int axis, double m) {
  const double t = (m - a[axis]) / (b[axis] - a[axis]);
  Eigen::Vector3d x = a + t * (b - a);
  x[axis] = m;
  return x;
}

// One side of a convex polygon (side < 0: x[axis] <= m; > 0: >= m), Sutherland-Hodgman.
Polygon clip(const Polygon& poly, int axis, double m, int side) {
  Polygon out;
  auto inside = [&](const Eigen::Vector3d& p) { return side < 0 ? p[axis] <= m : p[axis] >= m; };
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const auto& a = poly[i];
    const auto& b = poly[(i + 1) % poly.size()];
    if (inside(a)) out.push_back(a);
    if (inside(a) != inside(b)) out.push_back(crossing(a, b, axis, m));
  }
  return out;
}

// The two halves of a piece at the middle of its extent along `axis`; false
// when it has no extent there to split.
bool split_at(const Piece& p, int axis, Piece& lo, Piece& hi) {
  Eigen::AlignedBox3d box;
  for (const auto& q : p.points) box.extend(q);
  if (box.sizes()[axis] < 1e-6) return false;
  const double m = box.center()[axis];
  lo = Piece{p.solid, {}, {}, {}, 0, p.whole, p.whole_support};
  hi = Piece{p.solid, {}, {}, {}, 0, p.whole, p.whole_support};
  if (p.solid) {
    // A convex polytope cut by a plane: its vertices on each side and its
    // edges' crossings (the hull's triangles give every edge, and diagonals
    // whose crossings lie on its faces: inside the piece, harmless).
    Points hv;
    std::vector<std::array<std::uint32_t, 3>> ht;
    try {
      convex_hull(p.points, hv, ht, "a sphere set's piece", true);
    } catch (const std::exception&) {
      return false;  // too few points to be a solid: leave it whole
    }
    for (const auto& q : hv) {
      if (q[axis] <= m) lo.points.push_back(q);
      if (q[axis] >= m) hi.points.push_back(q);
    }
    for (const auto& t : ht)
      for (int e = 0; e < 3; ++e) {
        const auto& a = hv[t[e]];
        const auto& b = hv[t[(e + 1) % 3]];
        if (t[e] < t[(e + 1) % 3] && ((a[axis] < m && b[axis] > m) || (a[axis] > m && b[axis] < m))) {
          const auto x = crossing(a, b, axis, m);
          lo.points.push_back(x);
          hi.points.push_back(x);
        }
      }
  } else {
    for (const auto& poly : p.polygons) {
      for (auto* half : {&lo, &hi}) {
        Polygon c = clip(poly, axis, m, half == &lo ? -1 : 1);
        if (c.empty()) continue;
        half->points.insert(half->points.end(), c.begin(), c.end());
        half->polygons.push_back(std::move(c));
      }
    }
  }
  if (lo.points.empty() || hi.points.empty()) return false;
  finish(lo);
  finish(hi);
  return true;
}

// At the middle of the longest extent (trying every axis and keeping the
// halves that overshoot least gained little on the Panda's links, at three
// times the cost).
bool split(const Piece& p, Piece& lo, Piece& hi) {
  Eigen::AlignedBox3d box;
  for (const auto& q : p.points) box.extend(q);
  int axis = 0;
  box.sizes().maxCoeff(&axis);
  return split_at(p, axis, lo, hi);
}

// Best-first: the piece that overshoots most is split, until none
// overshoots by more than the options allow or there are max_spheres.
SphereSet cover(Piece whole, const SphereOptions& o) {
  const Points outline = whole.points;  // the solid's hull, which every piece's sphere is measured against
  const std::vector<double> outline_support = support(outline);
  if (whole.solid) {
    whole.whole = &outline;
    whole.whole_support = &outline_support;
  }
  finish(whole);
  auto worse = [](const Piece& a, const Piece& b) { return a.overshoot < b.overshoot; };
  std::priority_queue<Piece, std::vector<Piece>, decltype(worse)> open(worse);
  std::vector<Piece> done;
  open.push(std::move(whole));
  while (!open.empty()) {
    Piece p = open.top();
    open.pop();
    Piece lo, hi;
    if (p.overshoot > o.max_overshoot && open.size() + done.size() + 2 <= std::max<std::size_t>(o.max_spheres, 1) &&
        split(p, lo, hi)) {
      open.push(std::move(lo));
      open.push(std::move(hi));
    } else {
      done.push_back(std::move(p));
    }
  }
  SphereSet out;
  for (const auto& p : done) {
    out.spheres.push_back({p.sphere.center, p.sphere.radius + o.padding});
    out.overshoot = std::max(out.overshoot, p.overshoot);
  }
  return out;
}

Points placed(const Points& ps, const Eigen::Isometry3d& pose) {
  Points out;
  out.reserve(ps.size());
  for (const auto& p : ps) out.push_back(pose * p);
  return out;
}

// A capsule (radius r, segment length L along z) by spheres centred on its
// segment, spaced s apart: each point of it is within r of a segment point
// and that within s/2 of a centre, so radius sqrt(r^2 + (s/2)^2) holds it.
SphereSet capsule_spheres(const Shape& s, const SphereOptions& o) {
  const double r = s.size.x(), len = s.size.y();
  const double eps = std::max(o.max_overshoot, 1e-6);
  const double spacing = 2 * std::sqrt((r + eps) * (r + eps) - r * r);
  std::size_t n = len > 0 ? static_cast<std::size_t>(std::ceil(len / spacing)) + 1 : 1;
  n = std::clamp<std::size_t>(n, 1, std::max<std::size_t>(o.max_spheres, 1));
  const double step = n > 1 ? len / static_cast<double>(n - 1) : 0.0;
  const double radius = std::sqrt(r * r + step * step / 4);
  SphereSet out;
  for (std::size_t i = 0; i < n; ++i) {
    const double z = n > 1 ? -len / 2 + step * static_cast<double>(i) : 0.0;
    out.spheres.push_back({s.pose * Eigen::Vector3d(0, 0, z), radius + o.padding});
  }
  out.overshoot = radius - r;
  return out;
}

}  // namespace

SphereSet sphere_set(const Shape& s, const SphereOptions& o) {
  if (!(o.max_overshoot > 0) || !(o.padding >= 0))
    throw std::invalid_argument("sphere set: the overshoot must be positive and the padding not negative");
  Piece whole;
  switch (s.kind) {
    case Shape::Kind::sphere: {
      SphereSet out;
      out.spheres.push_back({s.pose.translation(), s.size.x() + o.padding});
      return out;
    }
    case Shape::Kind::capsule:
      return capsule_spheres(s, o);
    case Shape::Kind::box: {
      const Eigen::Vector3d h = s.size / 2;
      for (int k = 0; k < 8; ++k)
        whole.points.emplace_back((k & 1) ? h.x() : -h.x(), (k & 2) ? h.y() : -h.y(), (k & 4) ? h.z() : -h.z());
      whole.points = placed(whole.points, s.pose);
      break;
    }
    case Shape::Kind::cylinder: {
      // The circumscribed 16-gon: its sides touch the circle, so it holds it.
      constexpr int n = 16;
      const double rc = s.size.x() / std::cos(std::numbers::pi / n);
      for (int k = 0; k < n; ++k) {
        const double a = (k + 0.5) * 2 * std::numbers::pi / n;
        for (double z : {-s.size.y() / 2, s.size.y() / 2}) whole.points.emplace_back(rc * std::cos(a), rc * std::sin(a), z);
      }
      whole.points = placed(whole.points, s.pose);
      break;
    }
    case Shape::Kind::mesh: {
      if (!s.mesh) throw std::invalid_argument("sphere set: a mesh shape without its mesh");
      if (o.meshes == MeshCheck::convex) {
        whole.points = placed(s.mesh->hull_vertices, s.pose);
      } else {
        whole.solid = false;
        for (const auto& t : s.mesh->triangles) {
          Polygon poly{s.pose * s.mesh->vertices[t[0]], s.pose * s.mesh->vertices[t[1]],
                       s.pose * s.mesh->vertices[t[2]]};
          whole.points.insert(whole.points.end(), poly.begin(), poly.end());
          whole.polygons.push_back(std::move(poly));
        }
      }
      break;
    }
  }
  if (whole.points.empty()) throw std::invalid_argument("sphere set: an empty shape");
  return cover(std::move(whole), o);
}

SphereSet sphere_set(std::span<const Shape> shapes, const SphereOptions& o) {
  SphereSet out;
  for (const auto& s : shapes) {
    SphereSet one = sphere_set(s, o);
    out.spheres.insert(out.spheres.end(), one.spheres.begin(), one.spheres.end());
    out.overshoot = std::max(out.overshoot, one.overshoot);
  }
  return out;
}

bool covers(const SphereSet& set, const Eigen::Vector3d& p, double tolerance) {
  return std::any_of(set.spheres.begin(), set.spheres.end(),
                     [&](const Sphere& s) { return (p - s.center).norm() <= s.radius + tolerance; });
}

}  // namespace ltlmp::motion
