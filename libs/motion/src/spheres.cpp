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
  bool refined = false;  // overshoot measured by hill-climbing, not only the lattice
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

// The largest of f(i) for i < n, four running maxima at once: a single
// running maximum is a chain of dependent max instructions, and these
// loops are where a sphere set's time goes.
template <class F>
double max_of(std::size_t n, F&& f) {
  double m0 = -std::numeric_limits<double>::infinity(), m1 = m0, m2 = m0, m3 = m0;
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4) {
    m0 = std::max(m0, f(i));
    m1 = std::max(m1, f(i + 1));
    m2 = std::max(m2, f(i + 2));
    m3 = std::max(m3, f(i + 3));
  }
  for (; i < n; ++i) m0 = std::max(m0, f(i));
  return std::max(std::max(m0, m1), std::max(m2, m3));
}

double farthest(const Points& ps, const Eigen::Vector3d& c) {
  const double r2 = max_of(ps.size(), [&](std::size_t i) { return (ps[i] - c).squaredNorm(); });
  return ps.empty() ? 0.0 : std::sqrt(r2);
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

// The lattice's estimate alone (a little low: the worst direction lies
// between lattice points), what the split order and its stop go by.
double lattice_overshoot(const Sphere& s, const std::vector<double>& h_lattice) {
  const auto& dirs = directions();
  return max_of(dirs.size(), [&](std::size_t i) { return s.center.dot(dirs[i]) + s.radius - h_lattice[i]; });
}

double overshoot_of(const Sphere& s, const Points& ps, const std::vector<double>& h_lattice) {
  auto gap = [&](const Eigen::Vector3d& u) {
    const double h = max_of(ps.size(), [&](std::size_t i) { return ps[i].dot(u); });
    return s.center.dot(u) + s.radius - h;
  };
  // Climb from the two best lattice directions (a piece off its
  // enclosing sphere's centre has several local maxima).
  const auto& dirs = directions();
  std::size_t first = 0, second = 1;  // the two largest lattice gaps
  auto lattice = [&](std::size_t i) { return s.center.dot(dirs[i]) + s.radius - h_lattice[i]; };
  if (lattice(second) > lattice(first)) std::swap(first, second);
  for (std::size_t i = 2; i < dirs.size(); ++i) {
    if (lattice(i) > lattice(first)) {
      second = first;
      first = i;
    } else if (lattice(i) > lattice(second)) {
      second = i;
    }
  }
  double worst = 0;
  for (std::size_t k : {first, second}) {
    Eigen::Vector3d u = dirs[k];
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
    const double bulge = max_of(dirs.size(), [&](std::size_t i) { return c.dot(dirs[i]) - h[i]; });
    return farthest(ps, c) + bulge;
  };
  Eigen::Vector3d c = start.center;
  descend(c, cost, std::max(start.radius / 2, 1e-6), 1e-4, [](Eigen::Vector3d&) {});
  return {c, farthest(ps, c)};
}

// A piece's sphere and its overshoot: the lattice's estimate while
// splitting, refined by hill-climbing (`refine`) for the set's report.
void finish(Piece& p, bool refine = false) {
  const bool in_whole = p.solid && p.whole && p.whole_support;
  const Points& outer = in_whole ? *p.whole : p.points;
  std::vector<double> own;
  if (!in_whole) own = support(p.points);
  const std::vector<double>& h = in_whole ? *p.whole_support : own;
  if (!refine) p.sphere = least_overshoot(p.points, h, bounding_sphere(p.points));
  p.overshoot = std::max(0.0, refine ? overshoot_of(p.sphere, outer, h) : lattice_overshoot(p.sphere, h));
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
  lo = Piece{p.solid, {}, {}, {}, 0, p.whole, p.whole_support, false};
  hi = Piece{p.solid, {}, {}, {}, 0, p.whole, p.whole_support, false};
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
    const bool room = open.size() + done.size() + 2 <= std::max<std::size_t>(o.max_spheres, 1);
    if (p.overshoot <= o.max_overshoot && !p.refined) {
      // Good enough by the lattice: measured properly before it is kept
      // (a box's worst direction is an axis, between lattice points).
      finish(p, true);
      p.refined = true;
      if (p.overshoot > o.max_overshoot && room) {
        open.push(std::move(p));
        continue;
      }
    }
    Piece lo, hi;
    if (p.overshoot > o.max_overshoot && room && split(p, lo, hi)) {
      open.push(std::move(lo));
      open.push(std::move(hi));
    } else {
      done.push_back(std::move(p));
    }
  }
  SphereSet out;
  for (auto& p : done) {
    if (!p.refined) finish(p, true);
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
  if (s.kind == Shape::Kind::points)
    throw std::invalid_argument("sphere set: a point cloud is an obstacle and is not covered by spheres");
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
    case Shape::Kind::points: break;  // refused above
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
