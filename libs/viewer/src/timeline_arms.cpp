// The 3D replay of a several-arm plan (docs/viewer.md, "Several arms"): the
// motions in their order, as the planner executes them (two at once, in
// lockstep, where a motion runs with the previous one)
// (docs/plan-format.md "Motions of several arms"); a GRASP/PLACE drawn as
// for one arm, a handoff as the receiver closing in on the object and the
// giver backing off. The robot is one set of chain frames: every arm's
// frames, fingers and tool one after the other (robot.tools names each
// arm's tool frame); samples hold, per arm, the object it holds.
#include <algorithm>
#include <cmath>
#include <fmt/core.h>

#include "parts.hpp"
#include "scene_json.hpp"

namespace ltlmp::viewer::detail {
namespace {

using motion::Configuration;

// The largest joint change (max norm), the short way round for a continuous
// joint of the arm's robot.
double joint_distance(const motion::RobotModel& robot, const Configuration& a, const Configuration& b) {
  return robot.max_difference(a, b);
}

struct ArmSampler {
  const PageOptions& opt;
  std::size_t arms;
  std::vector<const motion::RobotModel*> robots;  // per arm
  std::vector<double> t;
  std::vector<int> step;
  std::vector<int> held;                        // arms per sample
  std::vector<std::vector<Configuration>> q;    // per sample, per arm
  std::vector<Configuration> now;
  std::vector<int> holding;
  std::vector<int> grasp_now = {};  // per arm: the grasp it holds with
  std::vector<int> grasp = {};      // arms per sample

  void emit(double dt, int st) {
    t.push_back(t.empty() ? 0.0 : t.back() + dt);
    step.push_back(st);
    held.insert(held.end(), holding.begin(), holding.end());
    for (std::size_t k = 0; k < holding.size(); ++k) grasp.push_back(holding[k] >= 0 ? grasp_now[k] : 0);
    q.push_back(now);
  }
  // Arm k from where it is to `to`, in pieces of at most max_sample_step.
  void go(std::size_t k, const Configuration& to, int st) {
    const Configuration from = now[k];
    const double d = joint_distance(*robots[k], from, to);
    const auto pieces = static_cast<std::size_t>(std::max(1.0, std::ceil(d / opt.max_sample_step)));
    const double dt = d / opt.joint_speed / static_cast<double>(pieces);
    for (std::size_t p = 1; p <= pieces; ++p) {
      const double a = static_cast<double>(p) / static_cast<double>(pieces);
      robots[k]->interpolate(from, to, a, now[k]);
      if (p == pieces) now[k] = to;
      emit(dt, st);
    }
  }
  // Arms k and j at once to their targets, the slower one setting the pace.
  void go_both(std::size_t k, const Configuration& to_k, std::size_t j, const Configuration& to_j, int st) {
    const Configuration fk = now[k], fj = now[j];
    const double d = std::max(joint_distance(*robots[k], fk, to_k), joint_distance(*robots[j], fj, to_j));
    const auto pieces = static_cast<std::size_t>(std::max(1.0, std::ceil(d / opt.max_sample_step)));
    const double dt = d / opt.joint_speed / static_cast<double>(pieces);
    for (std::size_t p = 1; p <= pieces; ++p) {
      const double a = static_cast<double>(p) / static_cast<double>(pieces);
      robots[k]->interpolate(fk, to_k, a, now[k]);
      robots[j]->interpolate(fj, to_j, a, now[j]);
      if (p == pieces) now[k] = to_k, now[j] = to_j;
      emit(dt, st);
    }
  }
  void pause(double seconds, int st) { emit(seconds, st); }
};

// What happens at step e for arm k's motion: a GRASP or PLACE of an object
// at a location, or a side of a handoff.
struct Event {
  bool grasp = false, place = false, handoff = false, giver = false;
  std::size_t object = 0, location = 0, partner = 0;
};

}  // namespace

Timeline motion_timeline_arms(const motion::World& w, const planner::PlanFile& plan, const PageOptions& opt) {
  Timeline out;
  const std::size_t n = plan.steps.size(), K = w.arms.size();
  auto& sc = out.scene;
  MeshTable meshes{opt.mesh_triangles, nlohmann::json::array(), {}};
  auto& robot = sc["robot"];
  robot["name"] = w.robot.name();
  // Frames: per arm its chain frames, one per finger, its tool.
  std::vector<std::size_t> offset(K), fingers(K);
  std::size_t frames = 0;
  for (std::size_t k = 0; k < K; ++k) {
    const motion::World& a = *w.arms[k];
    offset[k] = frames;
    fingers[k] = a.fingers ? a.fingers->bodies.size() : 0;
    frames += a.robot.dof() + 2 + fingers[k];
  }
  robot["frames"] = frames;
  auto& tools = robot["tools"] = nlohmann::json::array();
  for (std::size_t k = 0; k < K; ++k) tools.push_back(offset[k] + w.arms[k]->robot.dof() + 1 + fingers[k]);
  auto& bodies = robot["bodies"] = nlohmann::json::array();
  for (std::size_t k = 0; k < K; ++k) {
    const motion::World& a = *w.arms[k];
    // The parts that do not move are the first arm's (the same links in
    // every arm of one URDF); another robot's are its own.
    const bool own_static = k == 0 || a.robot.name() != w.arms[0]->robot.name();
    for (std::size_t b = 0; b < a.robot.bodies().size(); ++b) {
      const auto& body = a.robot.bodies()[b];
      if (b < a.foreign_body.size() && a.foreign_body[b]) continue;
      if (body.frame == 0 && !own_static) continue;
      std::size_t frame = offset[k] + body.frame;
      for (std::size_t f = 0; f < fingers[k]; ++f)
        if (a.fingers->bodies[f] == b) frame = offset[k] + a.robot.dof() + 1 + f;
      nlohmann::json jb{{"link", body.link}, {"frame", frame},
                        {"gripper", b < a.gripper_body.size() && a.gripper_body[b]}};
      auto& shapes = jb["shapes"] = nlohmann::json::array();
      for (const auto& sh : body.shapes) {
        auto js = shape_json(sh, meshes);
        if (a.capsules && sh.kind == motion::Shape::Kind::cylinder) js["kind"] = "capsule";
        shapes.push_back(std::move(js));
      }
      bodies.push_back(std::move(jb));
    }
  }
  add_world_parts(sc, w, meshes);
  for (std::size_t o = 0; o < w.objects.size(); ++o) {
    auto& per_arm = sc["objects"][o]["held_arms"] = nlohmann::json::array();
    for (std::size_t k = 0; k < K; ++k) per_arm.push_back(pose_json(w.arms[k]->held_offset(o)));
    auto& grasps_arms = sc["objects"][o]["grasps_arms"] = nlohmann::json::array();
    for (std::size_t k = 0; k < K; ++k) {
      auto& gs = grasps_arms.emplace_back(nlohmann::json::array());
      for (std::size_t g = 0; g < w.arms[k]->objects[o].grasps.size(); ++g) gs.push_back(pose_json(w.arms[k]->held_offset(o, g)));
    }
  }
  sc["meshes"] = std::move(meshes.entries);

  ArmSampler s{opt, K, {}, {}, {}, {}, {}, {}, std::vector<int>(K, -1), std::vector<int>(K, 0), {}};
  for (std::size_t k = 0; k < K; ++k) {
    s.robots.push_back(&w.arms[k]->robot);
    s.now.push_back(w.arms[k]->home);
  }
  s.emit(0, 0);
  auto arm_of = [&](const std::string& name) { return w.arm_index_of(name); };
  auto object_of = [&](const std::optional<std::string>& name) -> std::optional<std::size_t> {
    return name ? w.object_index(*name) : std::nullopt;
  };
  // The event after each motion, from the steps (what the planner does, docs/plan-format.md).
  auto event_of = [&](std::size_t k, std::size_t e) -> std::optional<Event> {
    if (e == 0 || e >= n || plan.steps[e].arms.size() != K || plan.steps[e - 1].arms.size() != K) return std::nullopt;
    const auto& st = plan.steps[e];
    const auto& pv = plan.steps[e - 1];
    Event ev;
    for (std::size_t j = 0; j < K; ++j)
      if (pv.arms[j].action == "HOLD" && st.arms[j].action == "MOVE" && pv.arms[j].holding && !st.arms[j].holding) {
        const auto r = arm_of(st.arm);
        const auto o = object_of(pv.arms[j].holding);
        if (!r || !o) return std::nullopt;
        ev.handoff = true;
        ev.giver = j == k;
        ev.partner = j == k ? *r : j;
        ev.object = *o;
        return ev;
      }
    const auto& a = st.arms[k];
    const auto loc = w.location_index(a.ee);
    if (!loc) return std::nullopt;
    ev.location = *loc;
    if (a.action == "GRASP") {
      std::optional<std::size_t> there;
      for (const auto& [o, l] : st.objects)
        if (l == a.ee) there = w.object_index(o);
      if (!there) return std::nullopt;  // nothing to grasp: no action
      ev.object = *there;
      ev.grasp = true;
    } else if (a.action == "PLACE") {
      const auto o = object_of(a.holding);
      if (!o) return std::nullopt;
      for (const auto& [name, l] : st.objects)
        if (l == a.ee) return std::nullopt;  // occupied: no action
      ev.object = *o;
      ev.place = true;
    } else {
      return std::nullopt;
    }
    return ev;
  };
  std::vector<double> first_t(n, -1.0), last_t(n, -1.0);
  auto mark = [&](std::size_t step) {
    if (step >= n) return;
    if (first_t[step] < 0) first_t[step] = s.t.back();
    last_t[step] = s.t.back();
  };
  // The controller at step e after arm k's motion: a GRASP/PLACE as for
  // one arm; the receiver's side of a handoff draws both arms' lines.
  auto controller = [&](std::size_t k0, std::size_t e) {
    const auto ev = event_of(k0, e);
    if (!ev || e >= n) return;
    const std::optional<std::size_t> k = k0;
    const motion::World& a = *w.arms[*k];
    const int at = static_cast<int>(e);
    if (ev->grasp || ev->place) {
      const auto act = ev->grasp ? motion::Action::grasp : motion::Action::place;
      const Configuration pre = s.now[*k];
      Configuration post = pre;
      const auto& pres = a.pre_images(act, ev->location, ev->object);
      const auto& posts = a.post_images(act, ev->location, ev->object);
      std::size_t best = 0;
      for (std::size_t i = 1; i < pres.size(); ++i)
        if (joint_distance(a.robot, pres[i], pre) < joint_distance(a.robot, pres[best], pre)) best = i;
      if (best < posts.size()) post = posts[best];
      const Configuration mid = contact(a, ev->grasp, pre, post);
      mark(e);
      s.go(*k, mid, at);
      if (ev->grasp && best < pres.size()) s.grasp_now[*k] = static_cast<int>(a.image_grasp(ev->location, ev->object, best));
      s.holding[*k] = ev->grasp ? static_cast<int>(ev->object) : -1;
      s.pause(0.15, at);
      s.go(*k, post, at);
      mark(e);
    } else if (ev->handoff && !ev->giver) {
      // The receiver closes in (its approach line), takes the object; the
      // giver backs off (its retreat line): the images paired with where
      // the two arms are.
      const auto site = w.handoff_site(plan.steps[e].arms[*k].ee);
      const auto* h = site ? w.handoff(*site, ev->object, ev->partner, *k) : nullptr;
      if (!h) return;
      std::size_t i = 0;
      for (std::size_t c = 1; c < h->receiver.size(); ++c)
        if (joint_distance(*s.robots[*k], h->receiver[c], s.now[*k]) < joint_distance(*s.robots[*k], h->receiver[i], s.now[*k])) i = c;
      mark(e);
      for (const auto& c : h->approach[i]) s.go(*k, c, at);
      s.grasp_now[*k] = static_cast<int>(a.side_grasp(ev->object).value_or(0));
      s.holding[*k] = static_cast<int>(ev->object);
      s.holding[ev->partner] = -1;
      s.pause(0.15, at);
      for (const auto& c : h->retreat[i]) s.go(ev->partner, c, at);
      mark(e);
    }
  };
  for (std::size_t mi = 0; mi < plan.motions.size(); ++mi) {
    const auto& m = plan.motions[mi];
    const auto k = arm_of(m.arm);
    if (!k) continue;
    const std::size_t e = m.last_step + 1;
    const int before = static_cast<int>(m.last_step);
    mark(m.last_step);
    // Two arms at once: the next motion (with_previous) in lockstep,
    // waypoint for waypoint; then this arm's controller, then the other's.
    const bool paired = mi + 1 < plan.motions.size() && plan.motions[mi + 1].with_previous &&
                        arm_of(plan.motions[mi + 1].arm) && plan.motions[mi + 1].path.size() == m.path.size();
    if (paired) {
      const std::size_t kb = *arm_of(plan.motions[mi + 1].arm);
      for (std::size_t wp = 0; wp < m.path.size(); ++wp) s.go_both(*k, m.path[wp], kb, plan.motions[mi + 1].path[wp], before);
    } else {
      for (const auto& c : m.path) s.go(*k, c, before);
    }
    mark(m.last_step);
    controller(*k, e);
    if (paired) {
      ++mi;
      controller(*arm_of(plan.motions[mi].arm), plan.motions[mi].last_step + 1);
    }
  }
  out.duration = s.t.back();
  // Step intervals from the samples: a step no sample shows takes no time,
  // right after the one before it.
  out.step_t0.assign(n, 0);
  out.step_t1.assign(n, 0);
  double t = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (first_t[i] >= 0) {
      out.step_t0[i] = std::max(t, first_t[i]);
      out.step_t1[i] = std::max(out.step_t0[i], last_t[i]);
    } else {
      out.step_t0[i] = out.step_t1[i] = t;
    }
    t = out.step_t1[i];
  }
  if (n > 0) out.step_t1[n - 1] = std::max(out.step_t1[n - 1], out.duration);
  // Samples: t, step, held (the first arm's, for older pages), held_by (every arm's), poses.
  std::string& js = out.samples;
  auto list = [&](const char* key, const auto& v) {
    js += fmt::format("\"{}\":[", key);
    for (std::size_t p = 0; p < v.size(); ++p) {
      if (p) js += ',';
      if constexpr (std::is_floating_point_v<std::decay_t<decltype(v[p])>>) append_number(js, v[p]);
      else js += std::to_string(v[p]);
    }
    js += "],";
  };
  js += '{';
  list("t", s.t);
  list("step", s.step);
  std::vector<int> first_arm;
  for (std::size_t p = 0; p < s.t.size(); ++p) first_arm.push_back(s.held[p * K]);
  list("held", first_arm);
  list("held_by", s.held);
  list("grasp_by", s.grasp);
  js += "\"poses\":[";
  bool first = true;
  auto put = [&](const Eigen::Isometry3d& p) {
    const Eigen::Quaterniond q(p.rotation());
    for (double v : {p.translation().x(), p.translation().y(), p.translation().z(), q.x(), q.y(), q.z(), q.w()}) {
      if (!first) js += ',';
      first = false;
      append_number(js, v);
    }
  };
  for (std::size_t p = 0; p < s.q.size(); ++p)
    for (std::size_t k = 0; k < K; ++k) {
      const motion::World& a = *w.arms[k];
      const std::size_t dof = a.robot.dof();
      std::vector<Eigen::Isometry3d> fr(dof + 1);
      a.robot.forward(s.q[p][k], fr);
      for (const auto& f : fr) put(a.base_pose * f);
      if (fingers[k] > 0) {
        const int h = s.held[p * K + k];
        const double open = h >= 0 ? a.holding_opening(static_cast<std::size_t>(h),
                                                       static_cast<std::size_t>(s.grasp[p * K + k]))
                                   : a.fingers->rest_opening;
        const double shift = 0.5 * (open - a.fingers->rest_opening);
        const Eigen::Vector3d closing = a.robot.tool_offset().linear() * Eigen::Vector3d::Unit(a.grasp.closing_axis);
        for (std::size_t f = 0; f < fingers[k]; ++f)
          put(a.base_pose * fr[dof] * Eigen::Translation3d(a.fingers->side[f] * shift * closing));
      }
      put(a.base_pose * fr[dof] * a.robot.tool_offset());
    }
  js += "]}";
  return out;
}

}  // namespace ltlmp::viewer::detail
