// A simulated depth camera (depth_camera.hpp): rays against each shape in
// its own frame (slabs for a box, quadratics for cylinders, spheres and
// capsules, Moller-Trumbore for a mesh's triangles).
#include "ltlmp/motion/depth_camera.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>

#include "ltlmp/motion/mesh.hpp"

namespace ltlmp::motion {
namespace {

constexpr double kNone = -1.0;

// Smallest t in (0, max] with |o + t d - c|^2 = r^2 restricted to the xy
// components when `planar` (a cylinder's side).
double quadratic_hit(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& c, double r,
                     bool planar, double max) {
  Eigen::Vector3d oc = o - c, dd = d;
  if (planar) {
    oc.z() = 0;
    dd.z() = 0;
  }
  const double a = dd.squaredNorm(), b = 2 * oc.dot(dd), k = oc.squaredNorm() - r * r;
  if (a < 1e-18) return kNone;
  const double disc = b * b - 4 * a * k;
  if (disc < 0) return kNone;
  const double s = std::sqrt(disc);
  for (double t : {(-b - s) / (2 * a), (-b + s) / (2 * a)})
    if (t > 1e-9 && t <= max) return t;
  return kNone;
}

double box_hit(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& half, double max) {
  double lo = 1e-9, hi = max;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(d[i]) < 1e-15) {
      if (std::abs(o[i]) > half[i]) return kNone;
      continue;
    }
    double t0 = (-half[i] - o[i]) / d[i], t1 = (half[i] - o[i]) / d[i];
    if (t0 > t1) std::swap(t0, t1);
    lo = std::max(lo, t0);
    hi = std::min(hi, t1);
    if (lo > hi) return kNone;
  }
  return lo;
}

double first(double a, double b) {
  if (a < 0) return b;
  if (b < 0) return a;
  return std::min(a, b);
}

}  // namespace

double ray_hit(const Shape& s, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double max) {
  const Eigen::Isometry3d inv = s.pose.inverse();
  const Eigen::Vector3d o = inv * origin, d = inv.linear() * direction;
  switch (s.kind) {
    case Shape::Kind::box: return box_hit(o, d, s.size / 2, max);
    case Shape::Kind::sphere: return quadratic_hit(o, d, Eigen::Vector3d::Zero(), s.size.x(), false, max);
    case Shape::Kind::cylinder: {
      const double r = s.size.x(), h = s.size.y() / 2;
      double best = kNone;
      const double side = quadratic_hit(o, d, Eigen::Vector3d::Zero(), r, true, max);
      if (side > 0 && std::abs(o.z() + side * d.z()) <= h) best = side;
      if (std::abs(d.z()) > 1e-15)
        for (double zc : {-h, h}) {
          const double t = (zc - o.z()) / d.z();
          if (t > 1e-9 && t <= max) {
            const Eigen::Vector3d p = o + t * d;
            if (p.x() * p.x() + p.y() * p.y() <= r * r) best = first(best, t);
          }
        }
      return best;
    }
    case Shape::Kind::capsule: {
      const double r = s.size.x(), h = s.size.y() / 2;
      double best = kNone;
      const double side = quadratic_hit(o, d, Eigen::Vector3d::Zero(), r, true, max);
      if (side > 0 && std::abs(o.z() + side * d.z()) <= h) best = side;
      for (double zc : {-h, h}) best = first(best, quadratic_hit(o, d, Eigen::Vector3d(0, 0, zc), r, false, max));
      return best;
    }
    case Shape::Kind::mesh: {
      const Mesh& m = *s.mesh;
      double best = kNone;
      for (const auto& t : m.triangles) {
        const Eigen::Vector3d &a = m.vertices[t[0]], &b = m.vertices[t[1]], &c = m.vertices[t[2]];
        const Eigen::Vector3d e1 = b - a, e2 = c - a, p = d.cross(e2);
        const double det = e1.dot(p);
        if (std::abs(det) < 1e-15) continue;
        const double inv_det = 1.0 / det;
        const Eigen::Vector3d tv = o - a;
        const double u = tv.dot(p) * inv_det;
        if (u < 0 || u > 1) continue;
        const Eigen::Vector3d q = tv.cross(e1);
        const double v = d.dot(q) * inv_det;
        if (v < 0 || u + v > 1) continue;
        const double tt = e2.dot(q) * inv_det;
        if (tt > 1e-9 && tt <= max) best = first(best, tt);
      }
      return best;
    }
    case Shape::Kind::points: return kNone;  // a scan does not see another scan
  }
  return kNone;
}

std::vector<Eigen::Vector3d> depth_scan(std::span<const Obstacle> obstacles, const DepthCamera& cam) {
  if (cam.width <= 0 || cam.height <= 0) throw std::invalid_argument("depth camera: it has no pixels");
  if (!(cam.fov_deg > 0 && cam.fov_deg < 180)) throw std::invalid_argument("depth camera: the field of view must be in (0, 180) degrees");
  const Eigen::Vector3d forward = cam.look_at - cam.position;
  if (forward.norm() < 1e-9) throw std::invalid_argument("depth camera: it looks at its own position");
  const Eigen::Vector3d f = forward.normalized();
  Eigen::Vector3d right = f.cross(cam.up);
  if (right.norm() < 1e-9) throw std::invalid_argument("depth camera: its up direction is along its view");
  right.normalize();
  const Eigen::Vector3d up = right.cross(f);
  const double tan_h = std::tan(cam.fov_deg * std::numbers::pi / 360.0);
  const double tan_v = tan_h * cam.height / cam.width;
  std::mt19937_64 rng(cam.seed);
  std::normal_distribution<double> noise(0.0, cam.noise > 0 ? cam.noise : 1.0);
  std::vector<Eigen::Vector3d> out;
  for (int v = 0; v < cam.height; ++v)
    for (int u = 0; u < cam.width; ++u) {
      const double x = (2.0 * (u + 0.5) / cam.width - 1.0) * tan_h;
      const double y = (1.0 - 2.0 * (v + 0.5) / cam.height) * tan_v;
      const Eigen::Vector3d d = (f + x * right + y * up).normalized();
      double best = -1.0;
      for (const auto& ob : obstacles) best = first(best, ray_hit(ob.shape, cam.position, d, cam.max_range));
      if (best < 0) continue;
      if (cam.noise > 0) best += noise(rng);
      out.push_back(cam.position + best * d);
    }
  return out;
}

}  // namespace ltlmp::motion
