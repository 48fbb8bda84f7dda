#include "sphere_scene.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <stdexcept>
#include <tuple>

#include "ltlmp/motion/mesh.hpp"
#include "ltlmp/motion/point_cloud.hpp"
#include "ltlmp/motion/spheres.hpp"

namespace ltlmp::motion::detail {
namespace {

// How finely links and held objects are covered: a piece is split while its
// sphere reaches more than 1 cm beyond it, up to 32 spheres per shape (the
// bounding sphere of a link is what most checks look at, so the count costs
// little; the overshoot is what makes spheres call free space blocked).
constexpr double kOvershoot = 0.01;
constexpr std::size_t kMaxSpheres = 32;
// Radii grown by a micrometre: rounding in the transforms never makes a
// covered point fall outside.
constexpr double kSlack = 1e-6;

struct Ball {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  double r = 0;
};

// A shape's spheres in its own frame (its pose not applied), computed once
// per process for each mesh (file and scale: load_mesh shares the Mesh) and
// each primitive size: every SphereScene of a world (one per query and
// thread) shares them. Handed out shared: a mesh freed and another loaded
// at its address replaces the entry while a scene may still read the old.
struct Covered {
  std::vector<Ball> balls;
  double overshoot = 0;
};
std::shared_ptr<const Covered> shape_spheres(const Shape& shape, MeshCheck meshes) {
  static std::mutex mutex;
  using Key = std::tuple<const Mesh*, int, int, double, double, double>;
  static std::map<Key, std::pair<std::weak_ptr<const Mesh>, std::shared_ptr<const Covered>>> cache;
  const bool mesh = shape.kind == Shape::Kind::mesh;
  const Key key{mesh ? shape.mesh.get() : nullptr, static_cast<int>(shape.kind),
                mesh ? static_cast<int>(meshes) : 0, mesh ? 0.0 : shape.size.x(), mesh ? 0.0 : shape.size.y(),
                mesh ? 0.0 : shape.size.z()};
  std::lock_guard lock(mutex);
  if (auto it = cache.find(key); it != cache.end() && (!mesh || it->second.first.lock() == shape.mesh))
    return it->second.second;
  Shape s = shape;
  s.pose = Eigen::Isometry3d::Identity();
  SphereOptions o;
  o.max_overshoot = kOvershoot;
  o.max_spheres = kMaxSpheres;
  o.meshes = meshes == MeshCheck::exact ? MeshCheck::exact : MeshCheck::convex;
  const SphereSet set = sphere_set(s, o);
  auto c = std::make_shared<Covered>();
  c->overshoot = set.overshoot;
  for (const auto& sp : set.spheres) c->balls.push_back({sp.center, sp.radius + kSlack});
  auto& slot = cache[key];
  slot = {mesh ? std::weak_ptr<const Mesh>(shape.mesh) : std::weak_ptr<const Mesh>(), std::move(c)};
  return slot.second;
}

Ball bounding(const std::vector<Ball>& balls) {
  Eigen::AlignedBox3d box;
  for (const auto& b : balls) {
    box.extend(b.c - Eigen::Vector3d::Constant(b.r));
    box.extend(b.c + Eigen::Vector3d::Constant(b.r));
  }
  Ball out{box.center(), 0};
  for (const auto& b : balls) out.r = std::max(out.r, (b.c - out.c).norm() + b.r);
  return out;
}

// The hot loops run in single precision over arrays (x, y, z, r apart), so
// that the compiler fills SIMD lanes; every radius is grown by kFloatSlack,
// far more than single precision's rounding over a few metres (1e-6 m).
constexpr float kFloatSlack = 2e-5F;

// A rigid transform in single precision, row-major [R | t].
struct Pose3f {
  float m[12] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0};
  static Pose3f of(const Eigen::Isometry3d& p) {
    Pose3f out;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) out.m[4 * r + c] = static_cast<float>(p.linear()(r, c));
      out.m[4 * r + 3] = static_cast<float>(p.translation()[r]);
    }
    return out;
  }
};

// Spheres as arrays: x, y, z, r.
struct Balls {
  std::vector<float> x, y, z, r;
  [[nodiscard]] std::size_t size() const { return x.size(); }
  void resize(std::size_t n) {
    x.resize(n);
    y.resize(n);
    z.resize(n);
    r.resize(n);
  }
  void push(const Eigen::Vector3d& c, double radius) {
    x.push_back(static_cast<float>(c.x()));
    y.push_back(static_cast<float>(c.y()));
    z.push_back(static_cast<float>(c.z()));
    r.push_back(static_cast<float>(radius) + kFloatSlack);
  }
};

// One ball in single precision.
struct Ball4 {
  float x = 0, y = 0, z = 0, r = 0;
};

// Runtime dispatch of the array loops to the widest vector unit the machine
// has (AVX-512, AVX2 with FMA, else SSE2): GCC's function clones, one per
// target, chosen when the library loads. Not under the sanitizers (their
// runtime starts after the resolvers run) nor with other compilers.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && !defined(__SANITIZE_ADDRESS__) && \
    !defined(__SANITIZE_THREAD__)
#define LTLMP_SIMD_CLONES __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define LTLMP_SIMD_CLONES
#endif

// The loops below read every array through restrict pointers and the
// transform's entries as local values, and reduce to an int, which is what
// GCC needs to vectorize them (a bool reduction or a possible alias of the
// matrix with the output keeps them scalar).
#define LTLMP_POSE_ENTRIES(m)                                                                       \
  const float m0 = (m)[0], m1 = (m)[1], m2 = (m)[2], m3 = (m)[3], m4 = (m)[4], m5 = (m)[5], m6 = (m)[6], \
              m7 = (m)[7], m8 = (m)[8], m9 = (m)[9], m10 = (m)[10], m11 = (m)[11]

// out = pose * in, every sphere's centre (restrict parameters: GCC ignores
// restrict on local pointers).
LTLMP_SIMD_CLONES void transform_points(const float* __restrict m, std::size_t n, const float* __restrict x,
                                        const float* __restrict y, const float* __restrict z, float* __restrict ox,
                                        float* __restrict oy, float* __restrict oz) {
  LTLMP_POSE_ENTRIES(m);
  for (std::size_t i = 0; i < n; ++i) {
    ox[i] = m0 * x[i] + m1 * y[i] + m2 * z[i] + m3;
    oy[i] = m4 * x[i] + m5 * y[i] + m6 * z[i] + m7;
    oz[i] = m8 * x[i] + m9 * y[i] + m10 * z[i] + m11;
  }
}
void transform(const Pose3f& p, const Balls& in, Balls& out) {
  transform_points(p.m, in.size(), in.x.data(), in.y.data(), in.z.data(), out.x.data(), out.y.data(), out.z.data());
}

// The spheres of `a` that reach ball `c`, copied into out (x, y, z, r
// arrays of a's size at least); returns how many.
LTLMP_SIMD_CLONES std::size_t within(const Balls& a, const Ball4& c, float* __restrict ox, float* __restrict oy,
                                     float* __restrict oz, float* __restrict orad) {
  const std::size_t n = a.size();
  const float* __restrict x = a.x.data();
  const float* __restrict y = a.y.data();
  const float* __restrict z = a.z.data();
  const float* __restrict r = a.r.data();
  std::size_t k = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const float dx = x[i] - c.x, dy = y[i] - c.y, dz = z[i] - c.z, rr = r[i] + c.r;
    ox[k] = x[i];
    oy[k] = y[i];
    oz[k] = z[i];
    orad[k] = r[i];
    k += static_cast<std::size_t>(dx * dx + dy * dy + dz * dz < rr * rr);
  }
  return k;
}

// Whether some of the first na spheres of (ax, ay, az, ar) meets some of nb.
LTLMP_SIMD_CLONES bool any_pair(std::size_t na, const float* __restrict ax, const float* __restrict ay,
                                const float* __restrict az, const float* __restrict ar, std::size_t nb,
                                const float* __restrict bx, const float* __restrict by, const float* __restrict bz,
                                const float* __restrict br) {
  for (std::size_t i = 0; i < na; ++i) {
    int hit = 0;
    for (std::size_t j = 0; j < nb; ++j) {
      const float dx = bx[j] - ax[i], dy = by[j] - ay[i], dz = bz[j] - az[i], rr = br[j] + ar[i];
      hit |= static_cast<int>(dx * dx + dy * dy + dz * dz < rr * rr);
    }
    if (hit) return true;
  }
  return false;
}

// Scratch for pair tests: the spheres of each side inside the other's
// bounding sphere (only they can meet).
struct PairScratch {
  std::vector<float> a[4], b[4];
  void fit(std::size_t na, std::size_t nb) {
    for (auto& v : a)
      if (v.size() < na) v.resize(na);
    for (auto& v : b)
      if (v.size() < nb) v.resize(nb);
  }
};

bool pair_meets(const Balls& a, const Ball4& a_bound, const Balls& b, const Ball4& b_bound, PairScratch& s) {
  s.fit(a.size(), b.size());
  const std::size_t na = within(a, b_bound, s.a[0].data(), s.a[1].data(), s.a[2].data(), s.a[3].data());
  if (na == 0) return false;
  const std::size_t nb = within(b, a_bound, s.b[0].data(), s.b[1].data(), s.b[2].data(), s.b[3].data());
  if (nb == 0) return false;
  return any_pair(na, s.a[0].data(), s.a[1].data(), s.a[2].data(), s.a[3].data(), nb, s.b[0].data(), s.b[1].data(),
                  s.b[2].data(), s.b[3].data());
}

// An obstacle or resting object as itself, grown by its padding at check
// time: the gap loops compute a lower bound of a point's distance to it
// (negative inside), exact for primitives.
struct Prim {
  Shape::Kind kind = Shape::Kind::box;
  Pose3f to_local;
  float hx = 0, hy = 0, hz = 0;  // box: half extents; cylinder, capsule: radius, half length; sphere: radius
  std::vector<Eigen::Vector4f> planes;  // mesh: its hull's faces (unit normal, offset), local frame
  const DistanceField* field = nullptr;  // points: the cloud's, in its local frame
  Ball4 bound;                          // holds the primitive (not its padding)
  float pad = 0;
  Who who;
};

Prim make_prim(const Shape& s, const Eigen::Isometry3d& world_pose, double pad, Who who) {
  Prim p;
  p.kind = s.kind;
  p.pad = static_cast<float>(pad);
  p.who = who;
  const Eigen::Isometry3d pose = world_pose * s.pose;
  p.to_local = Pose3f::of(pose.inverse());
  Eigen::Vector3d centre = pose.translation();
  double bound = 0;
  switch (s.kind) {
    case Shape::Kind::box:
      p.hx = static_cast<float>(s.size.x() / 2);
      p.hy = static_cast<float>(s.size.y() / 2);
      p.hz = static_cast<float>(s.size.z() / 2);
      bound = s.size.norm() / 2;
      break;
    case Shape::Kind::cylinder:
    case Shape::Kind::capsule:
      p.hx = static_cast<float>(s.size.x());
      p.hy = static_cast<float>(s.size.y() / 2);
      bound = s.kind == Shape::Kind::capsule ? s.size.x() + s.size.y() / 2 : std::hypot(s.size.x(), s.size.y() / 2);
      break;
    case Shape::Kind::sphere:
      p.hx = static_cast<float>(s.size.x());
      bound = s.size.x();
      break;
    case Shape::Kind::points: {
      const PointCloud& c = *s.cloud;
      p.field = &c.field;
      bound = 0.5 * c.bounds.sizes().norm();
      centre = pose * c.bounds.center();
      break;
    }
    case Shape::Kind::mesh: {
      const Mesh& m = *s.mesh;
      for (const auto& t : m.hull_triangles) {
        const Eigen::Vector3d& a = m.hull_vertices[t[0]];
        Eigen::Vector3d n = (m.hull_vertices[t[1]] - a).cross(m.hull_vertices[t[2]] - a);
        if (n.norm() < 1e-15) continue;  // a sliver: its neighbours bound the hull
        n.normalize();
        p.planes.emplace_back(static_cast<float>(n.x()), static_cast<float>(n.y()), static_cast<float>(n.z()),
                              static_cast<float>(n.dot(a)));
      }
      Eigen::AlignedBox3d box;
      for (const auto& v : m.hull_vertices) box.extend(v);
      for (const auto& v : m.hull_vertices) bound = std::max(bound, (v - box.center()).norm());
      centre = pose * box.center();
      break;
    }
  }
  p.bound = {static_cast<float>(centre.x()), static_cast<float>(centre.y()), static_cast<float>(centre.z()),
             static_cast<float>(bound) + kFloatSlack};
  return p;
}

// Whether a point (in the primitive's frame) is nearer than `reach` to a
// box of half extents h, a cylinder or a capsule of radius r and half length
// hl along z: gap = |outside| + inside < reach, and as inside <= 0,
// |outside| < reach - inside. Pure arithmetic, so that the loops below
// vectorize them.
inline bool box_near(float lx, float ly, float lz, float hx, float hy, float hz, float reach) {
  const float dx = std::abs(lx) - hx, dy = std::abs(ly) - hy, dz = std::abs(lz) - hz;
  const float ox = std::max(dx, 0.0F), oy = std::max(dy, 0.0F), oz = std::max(dz, 0.0F);
  const float lim = reach - std::min(std::max(dx, std::max(dy, dz)), 0.0F);
  return ox * ox + oy * oy + oz * oz < lim * lim;
}
inline bool cylinder_near(float lx, float ly, float lz, float r, float hl, float reach) {
  const float dr = std::sqrt(lx * lx + ly * ly) - r, dz = std::abs(lz) - hl;
  const float outr = std::max(dr, 0.0F), outz = std::max(dz, 0.0F);
  const float lim = reach - std::min(std::max(dr, dz), 0.0F);
  return outr * outr + outz * outz < lim * lim;
}
inline bool capsule_near(float lx, float ly, float lz, float r, float hl, float reach) {
  const float dz = lz - std::min(std::max(lz, -hl), hl);
  const float rr = reach + r;
  return lx * lx + ly * ly + dz * dz < rr * rr;
}
inline bool planes_near(const std::vector<Eigen::Vector4f>& planes, float lx, float ly, float lz, float reach) {
  // A hull's faces: a point is farther than its reach when some face's
  // plane is (a lower bound of the distance to the hull).
  float best = -std::numeric_limits<float>::infinity();
  for (const auto& pl : planes) best = std::max(best, pl.x() * lx + pl.y() * ly + pl.z() * lz - pl.w());
  return best < reach;
}

// Whether some sphere of `a` comes nearer to the primitive than its radius
// plus the primitive's padding (a sphere's gap below its reach).
LTLMP_SIMD_CLONES bool any_hits(const Prim& p, const Balls& a) {
  const std::size_t n = a.size();
  const float* __restrict x = a.x.data();
  const float* __restrict y = a.y.data();
  const float* __restrict z = a.z.data();
  const float* __restrict r = a.r.data();
  LTLMP_POSE_ENTRIES(p.to_local.m);
  const float hx = p.hx, hy = p.hy, hz = p.hz, pad = p.pad, cx = p.bound.x, cy = p.bound.y, cz = p.bound.z;
  // Sphere i's centre in the primitive's frame.
#define LTLMP_LOCAL(i)                                         \
  const float lx = m0 * x[i] + m1 * y[i] + m2 * z[i] + m3; \
  const float ly = m4 * x[i] + m5 * y[i] + m6 * z[i] + m7; \
  const float lz = m8 * x[i] + m9 * y[i] + m10 * z[i] + m11
  int hit = 0;
  switch (p.kind) {
    case Shape::Kind::sphere:
      for (std::size_t i = 0; i < n; ++i) {
        const float dx = x[i] - cx, dy = y[i] - cy, dz = z[i] - cz;
        const float rr = r[i] + pad + hx;
        hit |= static_cast<int>(dx * dx + dy * dy + dz * dz < rr * rr);
      }
      break;
    case Shape::Kind::box:
      for (std::size_t i = 0; i < n; ++i) {
        LTLMP_LOCAL(i);
        hit |= static_cast<int>(box_near(lx, ly, lz, hx, hy, hz, r[i] + pad));
      }
      break;
    case Shape::Kind::cylinder:
      for (std::size_t i = 0; i < n; ++i) {
        LTLMP_LOCAL(i);
        hit |= static_cast<int>(cylinder_near(lx, ly, lz, hx, hy, r[i] + pad));
      }
      break;
    case Shape::Kind::capsule:
      for (std::size_t i = 0; i < n; ++i) {
        LTLMP_LOCAL(i);
        hit |= static_cast<int>(capsule_near(lx, ly, lz, hx, hy, r[i] + pad));
      }
      break;
    case Shape::Kind::points:
      // The cloud's distance field: a lower bound of each centre's distance
      // to its voxels.
      for (std::size_t i = 0; i < n && !hit; ++i) {
        LTLMP_LOCAL(i);
        hit = static_cast<int>(p.field->lower_bound(lx, ly, lz) < r[i] + pad);
      }
      break;
    case Shape::Kind::mesh:
      for (std::size_t i = 0; i < n && !hit; ++i) {
        LTLMP_LOCAL(i);
        hit = static_cast<int>(planes_near(p.planes, lx, ly, lz, r[i] + pad));
      }
      break;
  }
#undef LTLMP_LOCAL
  return hit != 0;
}

// a * b for [R | t] poses.
Pose3f compose(const Pose3f& a, const Pose3f& b) {
  Pose3f out;
  for (int r = 0; r < 3; ++r) {
    const float a0 = a.m[4 * r], a1 = a.m[4 * r + 1], a2 = a.m[4 * r + 2];
    for (int c = 0; c < 4; ++c) out.m[4 * r + c] = a0 * b.m[c] + a1 * b.m[4 + c] + a2 * b.m[8 + c];
    out.m[4 * r + 3] += a.m[4 * r + 3];
  }
  return out;
}

// Forward kinematics in single precision with every joint turned into a
// rotation about (or a slide along) its frame's z: frame i+1 of the chain is
// kept as F'(i+1) = F(i+1) Q(i), Q(i) taking z to joint i's axis, so that
// F'(i+1) = F'(i) O'(i) Rz(q_i) with O'(i) = Q(i-1)^T O(i) Q(i) fixed; the
// rotation by q is then two columns mixed by its sine and cosine. The
// spheres of a link on frame i+1 are stored as Q(i)^T times RobotModel's.
// Frame 0 is the base's pose in the world.
struct Chain {
  std::vector<Pose3f> origin;          // O'(i)
  std::vector<bool> slides;            // prismatic joint i
  std::vector<Eigen::Matrix3d> q_inv;  // per frame: Q(frame-1)^T (frame 0: identity)
  Pose3f base;

  Chain(const RobotModel& robot, const Eigen::Isometry3d& base_pose) {
    base = Pose3f::of(base_pose);
    q_inv.push_back(Eigen::Matrix3d::Identity());
    Eigen::Matrix3d prev = Eigen::Matrix3d::Identity();  // Q(i-1)
    for (const Joint& j : robot.joints()) {
      const Eigen::Matrix3d qi =
          Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), j.axis.normalized()).toRotationMatrix();
      Eigen::Isometry3d o = Eigen::Isometry3d::Identity();
      o.linear() = prev.transpose() * j.origin.linear() * qi;
      o.translation() = prev.transpose() * j.origin.translation();
      origin.push_back(Pose3f::of(o));
      slides.push_back(j.type == Joint::Type::prismatic);
      q_inv.push_back(qi.transpose());
      prev = qi;
    }
  }

  // frames[0..dof]: each frame's pose in the world.
  void forward(std::span<const double> q, std::span<Pose3f> frames) const {
    frames[0] = base;
    for (std::size_t i = 0; i < origin.size(); ++i) {
      Pose3f m = origin[i];
      if (slides[i]) {
        const auto d = static_cast<float>(q[i]);
        for (int r = 0; r < 3; ++r) m.m[4 * r + 3] += d * m.m[4 * r + 2];
      } else {
        const auto a = static_cast<float>(q[i]);
        const float c = std::cos(a), sn = std::sin(a);
        for (int r = 0; r < 3; ++r) {
          const float x = m.m[4 * r], y = m.m[4 * r + 1];
          m.m[4 * r] = c * x + sn * y;
          m.m[4 * r + 1] = c * y - sn * x;
        }
      }
      frames[i + 1] = compose(frames[i], m);
    }
  }
};

// One link's (or a held object's) spheres, rigid in one frame: local
// spheres, their bounding sphere, and where the current check put them.
struct Group {
  Who who;
  std::size_t body = 0;
  std::size_t frame = 0;
  int finger_side = 0;
  Balls local;
  Ball local_bound;
  // Placed by the current check:
  Pose3f pose;
  Ball4 bound;
  Balls placed;
  bool fine = false;  // `placed` is up to date

  void place(const Pose3f& p) {
    pose = p;
    const auto& m = p.m;
    const auto lx = static_cast<float>(local_bound.c.x()), ly = static_cast<float>(local_bound.c.y()),
               lz = static_cast<float>(local_bound.c.z());
    bound = {m[0] * lx + m[1] * ly + m[2] * lz + m[3], m[4] * lx + m[5] * ly + m[6] * lz + m[7],
             m[8] * lx + m[9] * ly + m[10] * lz + m[11], static_cast<float>(local_bound.r) + kFloatSlack};
    fine = false;
  }
  // Its spheres turned by r (Chain's Q(i)^T), once at construction.
  void turn(const Eigen::Matrix3d& r) {
    for (std::size_t i = 0; i < local.size(); ++i) {
      const Eigen::Vector3d v = r * Eigen::Vector3f(local.x[i], local.y[i], local.z[i]).cast<double>();
      local.x[i] = static_cast<float>(v.x());
      local.y[i] = static_cast<float>(v.y());
      local.z[i] = static_cast<float>(v.z());
    }
    local_bound.c = r * local_bound.c;
  }
  void place(const Eigen::Isometry3d& p) {
    pose = Pose3f::of(p);
    const Eigen::Vector3d c = p * local_bound.c;
    bound = {static_cast<float>(c.x()), static_cast<float>(c.y()), static_cast<float>(c.z()),
             static_cast<float>(local_bound.r) + kFloatSlack};
    fine = false;
  }
  const Balls& balls() {
    if (!fine) {
      if (placed.size() != local.size()) {
        placed.resize(local.size());
        placed.r = local.r;  // rigid: the radii stay
      }
      transform(pose, local, placed);
      fine = true;
    }
    return placed;
  }
};

// Group of spheres covering `shapes` (poses in the group's frame).
Group make_group(std::span<const Shape> shapes, bool capsules, MeshCheck meshes, Who who, double& overshoot) {
  Group g;
  g.who = who;
  std::vector<Ball> all;
  for (Shape s : shapes) {
    if (capsules && s.kind == Shape::Kind::cylinder) s.kind = Shape::Kind::capsule;
    const auto c = shape_spheres(s, meshes);
    overshoot = std::max(overshoot, c->overshoot);
    for (const auto& b : c->balls) all.push_back({s.pose * b.c, b.r});
  }
  for (const auto& b : all) g.local.push(b.c, b.r);
  if (!all.empty()) g.local_bound = bounding(all);
  return g;
}

bool balls_meet(const Ball4& a, const Ball4& b) {
  const float dx = a.x - b.x, dy = a.y - b.y, dz = a.z - b.z, r = a.r + b.r;
  return dx * dx + dy * dy + dz * dz < r * r;
}

// Whether some sphere of a meets some sphere of b.
bool groups_meet(Group& a, Group& b, PairScratch& s) {
  if (!balls_meet(a.bound, b.bound)) return false;
  return pair_meets(a.balls(), a.bound, b.balls(), b.bound, s);
}

// Whether ball b comes nearer to the primitive than its radius plus the
// primitive's padding: any_hits for one ball, inline.
bool ball_hits(const Prim& p, const Ball4& b) {
  const float* m = p.to_local.m;
  const float reach = b.r + p.pad;
  if (p.kind == Shape::Kind::sphere) {
    const float dx = b.x - p.bound.x, dy = b.y - p.bound.y, dz = b.z - p.bound.z, rr = reach + p.hx;
    return dx * dx + dy * dy + dz * dz < rr * rr;
  }
  const float lx = m[0] * b.x + m[1] * b.y + m[2] * b.z + m[3];
  const float ly = m[4] * b.x + m[5] * b.y + m[6] * b.z + m[7];
  const float lz = m[8] * b.x + m[9] * b.y + m[10] * b.z + m[11];
  switch (p.kind) {
    case Shape::Kind::box: return box_near(lx, ly, lz, p.hx, p.hy, p.hz, reach);
    case Shape::Kind::cylinder: return cylinder_near(lx, ly, lz, p.hx, p.hy, reach);
    case Shape::Kind::capsule: return capsule_near(lx, ly, lz, p.hx, p.hy, reach);
    case Shape::Kind::points: return p.field->lower_bound(lx, ly, lz) < reach;
    case Shape::Kind::mesh: return planes_near(p.planes, lx, ly, lz, reach);
    case Shape::Kind::sphere: break;
  }
  return true;
}

// The group's bounding sphere against the primitive's bounding sphere, then
// against the primitive itself (a table's bounding sphere holds everything
// near it), then its spheres.
bool group_hits(Group& g, const Prim& p) {
  Ball4 reach = p.bound;
  reach.r += p.pad;
  if (!balls_meet(g.bound, reach)) return false;
  if (!ball_hits(p, g.bound)) return false;
  return any_hits(p, g.balls());
}

}  // namespace

struct SphereScene::Impl {
  const World& world;
  double padding;
  double worst = 0;  // largest overshoot of the robot's and objects' covers
  std::vector<Group> moving, fixed;
  std::vector<std::vector<bool>> skip, cross_skip;  // robot body x robot body
  std::vector<std::pair<std::size_t, std::size_t>> self_pairs;  // indices into moving
  std::vector<std::size_t> held_vs_moving;
  std::vector<Prim> obstacles;  // static, padded
  std::vector<Prim> objects;    // per object, placed by set_state
  std::vector<std::size_t> resting;  // objects resting now
  std::vector<Group> held_groups;    // per object, in its own frame
  std::optional<std::size_t> held;
  std::size_t held_grasp = 0;
  Chain chain;
  std::vector<Pose3f> frames;
  Eigen::Vector3d closing_dir = Eigen::Vector3d::UnitY();  // in the tool's chain frame
  std::vector<Eigen::Vector3f> finger_dir;                  // per moving group: its slide direction (Chain's frame)
  Pose3f held_in_tool;  // the held object's frame in the tool's chain frame (Chain's), set by set_state
  PairScratch scratch;

  // Another arm where it stands: its moving links and what it holds.
  struct Other {
    std::size_t arm = 0;
    std::vector<Group> links;
    std::vector<std::size_t> mine;  // per peer body: this robot's body of the same link, or none
    std::optional<Group> held;
  };
  std::vector<Other> others;

  Impl(const World& w, double pad, bool exact_gripper)
      : world(w), padding(pad), chain(w.robot, w.base_pose), frames(w.robot.dof() + 1) {
    const auto& bodies = w.robot.bodies();
    const std::size_t nb = bodies.size();
    skip.assign(nb, std::vector<bool>(nb, false));
    cross_skip.assign(nb, std::vector<bool>(nb, false));
    for (std::size_t i = 0; i < nb; ++i)
      for (std::size_t j = 0; j < nb; ++j) {
        const auto fi = bodies[i].frame, fj = bodies[j].frame;
        if (fi == fj || fi + 1 == fj || fj + 1 == fi) skip[i][j] = true;  // rigid or adjacent
      }
    for (auto [a, b] : w.disabled_pairs) skip[a][b] = skip[b][a] = cross_skip[a][b] = cross_skip[b][a] = true;
    const MeshCheck hulls = w.collision == MeshCheck::exact ? MeshCheck::exact : MeshCheck::convex;
    for (std::size_t b = 0; b < nb; ++b) {
      if (b < w.foreign_body.size() && w.foreign_body[b]) continue;
      if (bodies[b].shapes.empty()) continue;
      const bool gripper = exact_gripper && b < w.gripper_body.size() && w.gripper_body[b];
      Group g = make_group(bodies[b].shapes, w.capsules, gripper ? MeshCheck::exact : hulls, {Role::robot, b}, worst);
      g.body = b;
      g.frame = bodies[b].frame;
      if (w.fingers)
        for (std::size_t f = 0; f < w.fingers->bodies.size(); ++f)
          if (b == w.fingers->bodies[f]) g.finger_side = w.fingers->side[f];
      if (g.frame == 0) {
        g.place(w.base_pose);
        fixed.push_back(std::move(g));
      } else {
        g.turn(chain.q_inv[g.frame]);
        moving.push_back(std::move(g));
      }
    }
    if (w.fingers) closing_dir = w.robot.tool_offset().linear() * Eigen::Vector3d::Unit(w.grasp.closing_axis);
    for (const auto& g : moving) finger_dir.push_back((chain.q_inv[g.frame] * closing_dir).cast<float>());
    for (std::size_t i = 0; i < moving.size(); ++i) {
      for (std::size_t j = i + 1; j < moving.size(); ++j)
        if (!skip[moving[i].body][moving[j].body]) self_pairs.emplace_back(i, j);
      // The held object against the arm, not the gripper, and not the links
      // rigid with the tool (the hand): they never move relative to it, and
      // whether they touch it was settled by the grasp's lift line (FCL,
      // line_check), where sphere overshoot would refuse every grasp.
      if (!w.gripper_body[moving[i].body] && moving[i].frame != w.robot.dof()) held_vs_moving.push_back(i);
    }
    for (std::size_t i = 0; i < w.obstacles.size(); ++i) {
      const double pad_i = padding > 0.0 ? w.obstacles[i].padding.value_or(padding) : 0.0;
      obstacles.push_back(make_prim(w.obstacles[i].shape, Eigen::Isometry3d::Identity(), pad_i, {Role::obstacle, i}));
    }
    objects.resize(w.objects.size());
    for (std::size_t o = 0; o < w.objects.size(); ++o) {
      // An object's own frame: its shape's pose is applied when placed.
      Shape s = w.objects[o].shape;
      s.pose = Eigen::Isometry3d::Identity();
      held_groups.push_back(make_group(std::span(&s, 1), false, hulls, {Role::held, o}, worst));
    }
  }

  void set_state(const WorldState& s) {
    resting.clear();
    for (std::size_t o = 0; o < s.placement.size() && o < world.objects.size(); ++o) {
      const int p = s.placement[o];
      if (p < 0 || (s.held && *s.held == o)) continue;
      objects[o] = make_prim(world.objects[o].shape, world.resting_pose(static_cast<std::size_t>(p), o), padding,
                             {Role::object, o});
      resting.push_back(o);
    }
    held = s.held;
    held_grasp = s.held_grasp;
    if (held) {
      const std::size_t dof = world.robot.dof();
      Eigen::Isometry3d turn = Eigen::Isometry3d::Identity();
      turn.linear() = chain.q_inv[dof];
      held_in_tool = Pose3f::of(turn * world.robot.tool_offset() * world.held_offset(*held, held_grasp) *
                                world.objects[*held].shape.pose);
    }
    others.clear();
    for (const ArmPose& a : s.others) {
      others.push_back(make_other(a.arm));
      place_other(others.back(), a);
    }
  }

  Other make_other(std::size_t k) {
    const World& p = *world.peers[k];
    Other oa;
    oa.arm = k;
    const auto& bodies = p.robot.bodies();
    const MeshCheck hulls = p.collision == MeshCheck::exact ? MeshCheck::exact : MeshCheck::convex;
    double ignored = 0;
    for (std::size_t b = 0; b < bodies.size(); ++b)
      oa.mine.push_back(world.robot.name() == p.robot.name() ? world.robot.body_index(bodies[b].link)
                                                              : world.robot.bodies().size());
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      if (bodies[b].frame == 0 || (b < p.foreign_body.size() && p.foreign_body[b]) || bodies[b].shapes.empty()) continue;
      Group g = make_group(bodies[b].shapes, p.capsules, hulls, {Role::other_arm, b, k}, ignored);
      g.body = b;
      g.frame = bodies[b].frame;
      if (p.fingers)
        for (std::size_t f = 0; f < p.fingers->bodies.size(); ++f)
          if (b == p.fingers->bodies[f]) g.finger_side = p.fingers->side[f];
      oa.links.push_back(std::move(g));
    }
    return oa;
  }

  void place_other(Other& oa, const ArmPose& a) {
    const World& p = *world.peers[a.arm];
    std::vector<Eigen::Isometry3d> f(p.robot.dof() + 1);
    p.robot.forward(a.q, f);
    const double open = a.held ? p.holding_opening(*a.held, a.held_grasp) : (p.fingers ? p.fingers->rest_opening : 0.0);
    const double shift = p.fingers ? 0.5 * (open - p.fingers->rest_opening) : 0.0;
    const Eigen::Vector3d dir =
        p.fingers ? Eigen::Vector3d(p.robot.tool_offset().linear() * Eigen::Vector3d::Unit(p.grasp.closing_axis))
                  : Eigen::Vector3d::UnitY();
    for (auto& g : oa.links) {
      if (g.finger_side != 0)
        g.place(p.base_pose * f[g.frame] * Eigen::Translation3d(g.finger_side * shift * dir));
      else
        g.place(p.base_pose * f[g.frame]);
      g.balls();  // placed once, checked against many configurations
    }
    oa.held.reset();
    if (a.held) {
      Group g = held_groups[*a.held];
      g.who = {Role::other_held, *a.held, a.arm};
      const Eigen::Isometry3d tool = p.base_pose * f[p.robot.dof()] * p.robot.tool_offset();
      g.place(tool * p.held_offset(*a.held, a.held_grasp) * p.objects[*a.held].shape.pose);
      g.balls();
      oa.held = std::move(g);
    }
  }

  void move_other(const ArmPose& a) {
    for (auto& oa : others)
      if (oa.arm == a.arm) place_other(oa, a);
  }

  std::string name(const Who& w) const {
    switch (w.role) {
      case Role::robot: return "robot:" + world.robot.bodies()[w.index].link;
      case Role::obstacle: return "obstacle:" + world.obstacles[w.index].name;
      case Role::object: return "object:" + world.objects[w.index].name;
      case Role::held: return "held:" + world.objects[w.index].name;
      case Role::other_arm:
        return "arm:" + world.peers[w.arm]->arm_name + ":" + world.peers[w.arm]->robot.bodies()[w.index].link;
      case Role::other_held: return "arm:" + world.peers[w.arm]->arm_name + ":held:" + world.objects[w.index].name;
    }
    return "?";
  }

  // Whether `g` meets an obstacle, a resting object (other than `except`),
  // the static robot parts it is not skipped against, or another arm.
  // Whether `g` meets an obstacle, a resting object (other than `except`),
  // the static robot parts it is not skipped against, or another arm, in a
  // pair that `ok` confirms.
  template <class Ok>
  std::optional<Who> against_world(Group& g, bool robot_link, std::optional<std::size_t> except, Ok&& ok) {
    for (const Prim& p : obstacles)
      if (group_hits(g, p) && ok(g.who, p.who)) return p.who;
    for (std::size_t o : resting)
      if (o != except && group_hits(g, objects[o]) && ok(g.who, objects[o].who)) return objects[o].who;
    for (auto& f : fixed)
      if (!(robot_link && skip[g.body][f.body]) && groups_meet(g, f, scratch) && ok(g.who, f.who)) return f.who;
    for (auto& oa : others) {
      for (auto& l : oa.links) {
        if (robot_link) {
          const std::size_t m = oa.mine[l.body];
          if (m < cross_skip.size() && cross_skip[g.body][m]) continue;
        }
        if (groups_meet(g, l, scratch) && ok(g.who, l.who)) return l.who;
      }
      if (oa.held && groups_meet(g, *oa.held, scratch) && ok(g.who, oa.held->who)) return oa.held->who;
    }
    return std::nullopt;
  }

  std::optional<std::pair<Who, Who>> check(std::span<const double> q, double opening, Confirm confirm, void* context) {
    chain.forward(q, frames);
    const auto shift = static_cast<float>(world.fingers ? 0.5 * (opening - world.fingers->rest_opening) : 0.0);
    for (std::size_t k = 0; k < moving.size(); ++k) {
      Group& g = moving[k];
      if (g.finger_side != 0) {
        // Slid along the closing axis: the frame moved by R d.
        Pose3f f = frames[g.frame];
        const Eigen::Vector3f d = static_cast<float>(g.finger_side) * shift * finger_dir[k];
        for (int r = 0; r < 3; ++r) f.m[4 * r + 3] += f.m[4 * r] * d.x() + f.m[4 * r + 1] * d.y() + f.m[4 * r + 2] * d.z();
        g.place(f);
      } else {
        g.place(frames[g.frame]);
      }
    }
    auto ok = [&](const Who& a, const Who& b) { return !confirm || confirm(context, a, b); };
    for (auto [i, j] : self_pairs)
      if (groups_meet(moving[i], moving[j], scratch) && ok(moving[i].who, moving[j].who))
        return std::pair{moving[i].who, moving[j].who};
    for (auto& g : moving)
      if (auto w = against_world(g, true, std::nullopt, ok)) return std::pair{g.who, *w};
    if (held) {
      Group& h = held_groups[*held];
      h.place(compose(frames[world.robot.dof()], held_in_tool));
      if (auto w = against_world(h, false, *held, ok)) return std::pair{h.who, *w};
      for (std::size_t i : held_vs_moving)
        if (groups_meet(h, moving[i], scratch) && ok(h.who, moving[i].who)) return std::pair{h.who, moving[i].who};
    }
    return std::nullopt;
  }
};

SphereScene::SphereScene(const World& world, double padding, bool exact_gripper)
    : impl_(std::make_unique<Impl>(world, padding, exact_gripper)) {}
SphereScene::~SphereScene() = default;
SphereScene::SphereScene(SphereScene&&) noexcept = default;
SphereScene& SphereScene::operator=(SphereScene&&) noexcept = default;

void SphereScene::set_state(const WorldState& state) { impl_->set_state(state); }
void SphereScene::move_other(const ArmPose& arm) { impl_->move_other(arm); }

std::optional<std::pair<Who, Who>> SphereScene::check(std::span<const double> q, double opening, Confirm confirm,
                                                     void* context) {
  return impl_->check(q, opening, confirm, context);
}

std::string SphereScene::name(const Who& who) const { return impl_->name(who); }

std::size_t SphereScene::robot_spheres() const {
  std::size_t n = 0;
  for (const auto& g : impl_->moving) n += g.local.size();
  for (const auto& g : impl_->fixed) n += g.local.size();
  return n;
}
double SphereScene::overshoot() const { return impl_->worst; }

}  // namespace ltlmp::motion::detail
