#include "preimages.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "ltlmp/motion/collision.hpp"
#include "ltlmp/motion/errors.hpp"
#include "ltlmp/motion/ik.hpp"

namespace ltlmp::motion::detail {

namespace {
// Whether the pairs recorded so far include (l, o) for every object.
bool unreachable_for_all(const World& w, std::size_t l) {
  std::size_t n = 0;
  for (const auto& [loc, obj] : w.unreachable) n += loc == l ? 1 : 0;
  return n == w.objects.size();
}
// Largest joint change between two configurations (max norm; the short way
// round for a continuous joint).
double jump(const RobotModel& robot, const Configuration& a, const Configuration& b) {
  return robot.max_difference(a, b);
}

// Why a tool line could not be followed: where along it (0 .. 1) and how.
struct LineFailure {
  double fraction = 0.0;
  std::string how;  // "blocked", "no IK", "a joint jumps"
  std::optional<Contact> contact;
};

// The tool's straight line from `from` (configuration q0) through the poses
// pose(t), t = 1/n ... 1, by IK continued from the previous configuration;
// every configuration (q0 included) must be accepted. Empty when IK fails,
// the arm jumps (a wrist flip is not a straight tool line) or a
// configuration is rejected; `why` then says which, and where. With `free`
// (base frame), each pose may turn about that line (an arm of fewer than six
// joints following a round object's grasp: the turn drifts as it must).
template <class Pose>
std::vector<Configuration> tool_line(const World& w, const Configuration& q0, double length, Pose&& pose,
                                     CollisionScene& scene, const IkOptions& near, LineFailure* why = nullptr,
                                     const FreeTurn* free = nullptr) {
  const auto n = static_cast<std::size_t>(std::max(1.0, std::ceil(length / 0.01)));
  std::vector<Configuration> line{q0};
  auto blocked = [&](const Configuration& q, std::size_t t) {
    if (!scene.in_collision(q)) return false;
    if (why) *why = {static_cast<double>(t) / static_cast<double>(n), "blocked", scene.first_contact(q)};
    return true;
  };
  if (blocked(q0, 0)) return {};
  double turn = 0.0;  // with a free turn: how far the line has turned so far
  for (std::size_t t = 1; t <= n; ++t) {
    const Eigen::Isometry3d target = w.to_base(pose(static_cast<double>(t) / static_cast<double>(n)));
    std::optional<Configuration> q;
    if (free) {
      if (auto s = ik_descend_turn(w.robot, turned(target, *free, turn), *free, line.back(), near)) {
        turn += s->turn;
        q = std::move(s->q);
      }
    } else {
      q = ik_descend(w.robot, target, line.back(), near);
    }
    if (!q || jump(w.robot, *q, line.back()) > 0.25) {
      if (why) *why = {static_cast<double>(t) / static_cast<double>(n), q ? "a joint jumps" : "no IK", std::nullopt};
      return {};
    }
    if (blocked(*q, t)) return {};
    line.push_back(std::move(*q));
  }
  return line;
}

// A record that got further replaces one that got less far.
void keep_furthest(ReachRecord& best, const ReachRecord& r) {
  if (static_cast<int>(r.cause) > static_cast<int>(best.cause) || best.cause == ReachCause::none) best = r;
}

void contact_into(ReachRecord& r, const std::optional<Contact>& c) {
  if (!c) return;
  r.first = c->first;
  r.second = c->second;
}

// Candidate c of object o at location l: up to `want` distinct pre-images
// whose approach and lift lines are free, appended to im. With `why`, the
// furthest cause among the IK solutions that were not kept.
// An arm of fewer than six joints reaches a grasp of a body of revolution
// (one of any turn) only at the turns its kinematics allow, which a grid of
// turns misses: the candidate is turned to the nearest such turn (IK over
// the joints and the turn about the object's axis), nothing when none
// converges. Six joints or more, or a grasp of a few turns: c as it is.
// The object's axis (base frame) when candidate c may turn about it.
std::optional<FreeTurn> free_turn(const World& w, std::size_t l, std::size_t o, const GraspCandidate& c) {
  if (w.robot.dof() >= 6 || !w.objects[o].grasps[c.grasp].turns.empty()) return std::nullopt;
  const Eigen::Isometry3d rest = w.resting_pose(l, o);
  const Eigen::Isometry3d to_base = w.base_pose.inverse();
  return FreeTurn{to_base * rest.translation(), to_base.linear() * rest.linear().col(2)};
}

GraspCandidate reachable_turn(const World& w, std::size_t l, std::size_t o, const GraspCandidate& c,
                              const IkOptions& ik, std::span<const double> seed) {
  const auto free = free_turn(w, l, o, c);
  if (!free) return c;
  const Eigen::Isometry3d rest = w.resting_pose(l, o);
  IkOptions one = ik;
  one.max_solutions = 1;
  const auto found = solve_ik_turn(w.robot, w.to_base(candidate_pose(c, w.grasp.pregrasp_distance, 0.0)), *free, one, seed);
  if (found.empty()) return c;
  const double d = found.front().turn;
  const FreeTurn world_free{rest.translation(), rest.linear().col(2)};
  GraspCandidate t = c;
  t.turn = std::remainder(c.turn + d, 2.0 * std::numbers::pi);
  t.tool = turned(c.tool, world_free, d);
  t.approach = Eigen::AngleAxisd(d, world_free.axis.normalized()) * c.approach;
  t.yaw = std::remainder(c.yaw + d, 2.0 * std::numbers::pi);
  return t;
}

std::size_t try_candidate(const World& w, ImageScenes& s, std::size_t l, std::size_t o, const GraspCandidate& given,
                          IkOptions ik, std::size_t want, GraspImages& im, ReachRecord* why) {
  const auto& g = w.grasp;
  const std::size_t n_obj = w.objects.size();
  const GraspCandidate c = reachable_turn(
      w, l, o, given, ik, im.grasp_pre.empty() ? std::span<const double>(w.home) : std::span<const double>(im.grasp_pre.front()));
  const std::optional<FreeTurn> about = free_turn(w, l, o, c);
  ReachRecord rec;
  rec.yaw = c.yaw;
  rec.approach = c.approach;
  auto fail = [&](ReachCause cause) {
    rec.cause = cause;
    if (why) keep_furthest(*why, rec);
    return std::size_t{0};
  };
  if (!w.fits(o, c.grasp)) {
    rec.width = w.object_width(o, c.grasp);
    rec.opening = w.fingers->max_opening;
    return fail(ReachCause::too_wide);
  }
  // Checked with only this object in the scene: the other objects move,
  // so a query re-checks its goals against the actual world state.
  WorldState resting, holding;
  resting.placement.assign(n_obj, WorldState::nowhere);
  resting.placement[o] = static_cast<int>(l);
  holding.placement.assign(n_obj, WorldState::nowhere);
  holding.held = o;
  holding.held_grasp = c.grasp;
  const Eigen::Isometry3d pre = w.to_base(candidate_pose(c, g.pregrasp_distance, 0.0));
  s.padded.set_state(resting);
  std::optional<Contact> rejected;
  IkTrace trace;
  ik.max_solutions = want;
  const std::span<const double> seed =
      im.grasp_pre.empty() ? std::span<const double>(w.home) : std::span<const double>(im.grasp_pre.front());
  auto pres = solve_ik(
      w.robot, pre, ik, seed,
      [&](std::span<const double> q) {
        if (!s.padded.in_collision(q)) return true;
        if (why && !rejected) rejected = s.padded.first_contact(q);
        return false;
      },
      why ? &trace : nullptr);
  if (pres.empty()) {
    if (!why) return 0;
    if (rejected) {
      contact_into(rec, rejected);
      const bool self = rejected->first.rfind("robot:", 0) == 0 && rejected->second.rfind("robot:", 0) == 0;
      return fail(self ? ReachCause::self_collision : ReachCause::collision);
    }
    // Nothing converged: out of reach, or only out of the limits?
    IkOptions free = ik;
    free.respect_limits = false;
    free.max_solutions = 1;
    free.restarts = std::min(ik.restarts, 10);
    const auto outside = solve_ik(w.robot, pre, free, seed);
    if (!outside.empty()) {
      for (std::size_t j = 0; j < w.robot.dof(); ++j) {
        const Joint& jt = w.robot.joints()[j];
        const double v = outside.front()[j];
        if (v < jt.lower - 1e-9 || v > jt.upper + 1e-9) rec.limits.push_back({jt.name, v, jt.lower, jt.upper});
      }
      if (!rec.limits.empty()) return fail(ReachCause::joint_limits);
    }
    rec.position_error = trace.position_error;
    rec.orientation_error = trace.orientation_error;
    return fail(ReachCause::ik);
  }
  IkOptions near = ik;
  near.restarts = 0;
  std::size_t kept = 0;
  for (auto& q_pre : pres) {
    bool distinct = true;
    for (std::size_t i = 0; i < im.grasp_pre.size() && distinct; ++i)
      distinct = im.grasp[i].grasp != c.grasp || jump(w.robot, im.grasp_pre[i], q_pre) > g.min_separation;
    if (!distinct) continue;
    // The controller: approach along the tool's axis with the fingers
    // open, close, lift; each a straight tool line that must be free with
    // exact shapes (a concave gripper's hull would fill its own jaws).
    LineFailure lf;
    s.contact.set_state(resting);
    s.contact.set_opening(w.approach_opening(o, c.grasp));
    auto approach = tool_line(
        w, q_pre, g.pregrasp_distance, [&](double t) { return candidate_pose(c, g.pregrasp_distance * (1.0 - t), 0.0); },
        s.contact, near, why ? &lf : nullptr, about ? &*about : nullptr);
    if (approach.empty()) {
      rec.fraction = lf.fraction;
      rec.how = lf.how;
      contact_into(rec, lf.contact);
      fail(ReachCause::approach_line);
      continue;
    }
    s.contact.set_state(holding);
    auto lift = tool_line(
        w, approach.back(), g.lift, [&](double t) { return candidate_pose(c, 0.0, g.lift * t); }, s.contact, near,
        why ? &lf : nullptr, about ? &*about : nullptr);
    if (lift.empty()) {
      rec.fraction = lf.fraction;
      rec.how = lf.how;
      contact_into(rec, lf.contact);
      fail(ReachCause::lift_line);
      continue;
    }
    // The post-image (lifted) keeps the padding like every planning state.
    s.padded.set_state(holding);
    const bool ok = !s.padded.in_collision(lift.back());
    if (!ok && why) {
      rec.fraction = 1.0;
      rec.how = "padding";
      contact_into(rec, s.padded.first_contact(lift.back()));
    }
    s.padded.set_state(resting);
    if (!ok) {
      fail(ReachCause::lift_line);
      continue;
    }
    im.grasp_post.push_back(lift.back());
    im.grasp_pre.push_back(std::move(q_pre));
    im.approach.push_back(std::move(approach));
    im.lift.push_back(std::move(lift));
    im.grasp.push_back({c.grasp, c.yaw, c.approach});
    ++kept;
  }
  return kept;
}
}  // namespace

// The lines: the world's mesh check (hulls by default, as planning checks)
// but the gripper's own links exact; the planner and validate recheck them
// exactly everywhere, which only accepts more.
ImageScenes::ImageScenes(const World& w) : padded(w), contact(w, 0.0, line_check(w.collision), true) {}

std::size_t images_at(const World& w, ImageScenes& s, std::size_t l, std::size_t o, GraspImages& im,
                      std::vector<ReachRecord>* records) {
  const auto& g = w.grasp;
  im = GraspImages{};
  IkOptions ik;
  ik.restarts = g.restarts;
  ik.min_separation = g.min_separation;
  const auto candidates = grasp_candidates(w, l, o);
  const std::size_t n_grasps = w.objects[o].grasps.size();
  std::vector<std::size_t> kept(n_grasps, 0), tried(n_grasps, 0), first(n_grasps, 0);
  std::vector<ReachRecord> best(n_grasps);
  std::size_t k_in_grasp = 0;
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    const GraspCandidate& c = candidates[k];
    k_in_grasp = (k > 0 && candidates[k - 1].grasp == c.grasp) ? k_in_grasp + 1 : 0;
    if (kept[c.grasp] >= g.max_solutions) continue;
    // Fixed seeds: the same scene gives the same images (the first grasp's
    // as before grasps had kinds).
    ik.seed = 1 + 1000 * l + 10 * o + k_in_grasp + 100000 * c.grasp;
    ++tried[c.grasp];
    const std::size_t before = im.grasp_pre.size();
    const std::size_t n = try_candidate(w, s, l, o, c, ik, g.max_solutions - kept[c.grasp], im,
                                        records ? &best[c.grasp] : nullptr);
    if (n > 0 && kept[c.grasp] == 0) {
      first[c.grasp] = before;
      best[c.grasp] = ReachRecord{};
      best[c.grasp].yaw = c.yaw;
      best[c.grasp].approach = c.approach;
    }
    kept[c.grasp] += n;
  }
  std::size_t n_tried = 0;
  for (auto t : tried) n_tried += t;
  if (!records) return n_tried;
  for (std::size_t gi = 0; gi < n_grasps; ++gi) {
    ReachRecord r = best[gi];
    r.location = l;
    r.object = o;
    r.grasp = gi;
    r.arm = w.arm_index;
    r.candidates = tried[gi];
    r.images = kept[gi];
    if (kept[gi] > 0) r.cause = ReachCause::none;
    records->push_back(std::move(r));
  }
  return n_tried;
}

void compute_images(World& w, const std::string& file, bool every_location) {
  ImageScenes scenes(w);
  const std::size_t n_obj = w.objects.size();
  w.images.assign(w.locations.size(), std::vector<GraspImages>(n_obj));
  w.unreachable.clear();
  w.candidates_tried = 0;
  for (std::size_t l = 0; l < w.locations.size(); ++l) {
    for (std::size_t o = 0; o < n_obj; ++o) {
      w.candidates_tried += images_at(w, scenes, l, o, w.images[l][o], nullptr);
      if (w.images[l][o].grasp_pre.empty()) w.unreachable.emplace_back(l, o);
    }
    // One object that cannot be grasped here only removes GRASP/PLACE of it
    // here (the planner works around that); a location no object can be
    // grasped at is a mistake in the geometry, so it stays an error, which
    // says what killed the grasps there and which came nearest.
    if (every_location && n_obj > 0 && unreachable_for_all(w, l)) {
      std::string objects;
      for (std::size_t o = 0; o < n_obj; ++o) objects += (o ? ", '" : "'") + w.objects[o].name + "'";
      std::vector<ReachRecord> records;
      GraspImages scratch;
      for (std::size_t o = 0; o < n_obj; ++o) images_at(w, scenes, l, o, scratch, &records);
      std::string why;
      if (const auto d = dominant_cause(records)) {
        why = ": " + std::to_string(d->count) + " of " + std::to_string(d->failed) + " grasps fail by " +
              to_string(d->cause);
        for (std::size_t i = 1; i < d->causes.size(); ++i)
          why += ", " + std::to_string(d->causes[i].second) + " by " + to_string(d->causes[i].first);
        why += "; the nearest: " + describe(w, *d->nearest) + " (`ltlmp reach` lists every one)";
      }
      throw GeometryError(file + ": geometry.locations." + w.locations[l].name + ": location '" +
                          w.locations[l].name + "' is not reachable: no collision-free GRASP pre-image for " +
                          (n_obj == 1 ? "object " : "any object (") + objects + (n_obj == 1 ? "" : ")") + why);
    }
  }
}

void compute_handoffs(World& owner, const std::vector<std::shared_ptr<World>>& arms, const std::string& /*file*/) {
  const std::size_t K = arms.size();
  const std::size_t n_obj = owner.objects.size();
  owner.handoffs.assign(owner.handoff_sites.size(),
                        std::vector<std::vector<HandoffImages>>(n_obj, std::vector<HandoffImages>(K * K)));
  for (std::size_t s = 0; s < owner.handoff_sites.size(); ++s)
    for (std::size_t o = 0; o < n_obj; ++o) {
      const Shape& shape = owner.objects[o].shape;
      if (shape.kind == Shape::Kind::mesh) continue;  // no symmetry known: never handed over
      // The receiver grasps from across the object, turned by a symmetry of it.
      std::vector<double> turns;
      const auto& offsets = owner.grasp.yaw_offsets;
      if (shape.kind == Shape::Kind::box) {
        turns.push_back(std::numbers::pi);
        if (std::abs(shape.size.x() - shape.size.y()) < 1e-9) {
          turns.push_back(0.5 * std::numbers::pi);
          turns.push_back(-0.5 * std::numbers::pi);
        }
      } else {
        for (double d : offsets) turns.push_back(std::numbers::pi + d);
      }
      WorldState none;
      none.placement.assign(n_obj, WorldState::nowhere);
      for (std::size_t g = 0; g < K; ++g)
        for (std::size_t r = 0; r < K; ++r) {
          if (g == r) continue;
          const World& G = *arms[g];
          const World& R = *arms[r];
          HandoffImages& im = owner.handoffs[s][o][g * K + r];
          // Both hold it from the side (the giver's tool horizontal, the
          // receiver's across from it): the side grasp, of the same index in
          // both arms (the same object, the same spec).
          const auto sg = G.side_grasp(o);
          if (!sg || R.side_grasp(o) != sg || !G.fits(o, *sg) || !R.fits(o, *sg)) continue;
          CollisionScene gscene(G), rscene(R), gcontact(G, 0.0, line_check(G.collision), true),
              rcontact(R, 0.0, line_check(R.collision), true);
          const auto& gc = G.grasp;
          IkOptions ik;
          ik.restarts = gc.restarts;
          ik.min_separation = gc.min_separation;
          IkOptions near = ik;
          near.restarts = 0;
          // The arms face each other: the giver's tool points from its
          // approach_from towards the receiver's (else from its own towards
          // the site), the receiver's back along it.
          const Eigen::Vector3d site = owner.handoff_sites[s].pose.translation();
          Eigen::Vector2d d0 = R.grasp.approach_from - gc.approach_from;
          if (d0.norm() < 1e-9) d0 = site.head<2>() - gc.approach_from;
          const double yaw0 = d0.norm() < 1e-9 ? 0.0 : std::atan2(d0.y(), d0.x());
          for (std::size_t k = 0; k < offsets.size() && im.giver.size() < gc.max_solutions; ++k) {
            const double yaw = yaw0 + offsets[k];
            const Eigen::Isometry3d object = owner.handoff_pose(s, o, yaw);
            const Eigen::Isometry3d gtool = object * G.held_offset(o, *sg).inverse();
            const Eigen::Vector3d ga = object.linear().col(0);  // the giver's approach: the object's x
            WorldState gholding = none;
            gholding.held = o;
            gholding.held_grasp = *sg;
            gscene.set_state(gholding);
            ik.seed = 7 + 1000 * s + 10 * o + k + 100000 * (g * K + r);
            ik.max_solutions = 2;
            auto gqs = solve_ik(G.robot, G.to_base(gtool), ik, G.home,
                                [&](std::span<const double> q) { return !gscene.in_collision(q); });
            for (const auto& qg : gqs) {
              bool found = false;
              for (std::size_t t = 0; t < turns.size() && !found; ++t) {
                const Eigen::Isometry3d turned = object * Eigen::AngleAxisd(turns[t], Eigen::Vector3d::UnitZ());
                const Eigen::Isometry3d rtool = R.held_offset(o, *sg).inverse();
                const Eigen::Vector3d ra = turned.linear().col(0);  // the receiver's approach
                auto rpose = [&](double back) {
                  Eigen::Isometry3d p = turned * rtool;
                  p.pretranslate(-back * ra);
                  return p;
                };
                // The receiver empty, the giver holding the object at the site.
                WorldState rstate = none;
                rstate.others.push_back({g, qg, o, *sg});
                rscene.set_state(rstate);
                IkOptions rik = ik;
                rik.max_solutions = 1;
                rik.seed = ik.seed * 31 + t;
                auto rqs = solve_ik(R.robot, R.to_base(rpose(R.grasp.pregrasp_distance)), rik, R.home,
                                    [&](std::span<const double> q) { return !rscene.in_collision(q); });
                for (const auto& qr : rqs) {
                  rcontact.set_state(rstate);
                  rcontact.set_opening(R.approach_opening(o, *sg));
                  auto approach = tool_line(
                      R, qr, R.grasp.pregrasp_distance,
                      [&](double u) { return rpose(R.grasp.pregrasp_distance * (1.0 - u)); }, rcontact, near);
                  if (approach.empty()) continue;
                  // The giver lets go and backs off, the receiver holding it.
                  WorldState gstate = none;
                  gstate.others.push_back({r, approach.back(), o, *sg});
                  gcontact.set_state(gstate);
                  gcontact.set_opening(G.approach_opening(o, *sg));
                  auto retreat = tool_line(
                      G, qg, gc.pregrasp_distance,
                      [&](double u) {
                        Eigen::Isometry3d p = gtool;
                        p.pretranslate(-gc.pregrasp_distance * u * ga);
                        return p;
                      },
                      gcontact, near);
                  if (retreat.empty()) continue;
                  // Both post-images keep the padding, each with the other where it ends.
                  gscene.set_state(gstate);
                  const bool gfree = !gscene.in_collision(retreat.back());
                  WorldState rhold = none;
                  rhold.held = o;
                  rhold.held_grasp = *sg;
                  rhold.others.push_back({g, retreat.back(), std::nullopt});
                  rscene.set_state(rhold);
                  const bool rfree = !rscene.in_collision(approach.back());
                  gscene.set_state(gholding);
                  if (!gfree || !rfree) continue;
                  im.giver.push_back(qg);
                  im.giver_post.push_back(retreat.back());
                  im.receiver.push_back(qr);
                  im.receiver_post.push_back(approach.back());
                  im.approach.push_back(std::move(approach));
                  im.retreat.push_back(std::move(retreat));
                  found = true;
                  break;
                }
              }
            }
          }
        }
    }
}

}  // namespace ltlmp::motion::detail
